"""The package's data folders (prompts/, maps/, config/) in a source checkout or an
install space, found without ROS."""
from __future__ import annotations

import os
from pathlib import Path
from typing import List

PACKAGE = "osmag_copilot"


def candidates(folder: str) -> List[Path]:
    """Where ``folder`` may be: beside a checkout's ``src/`` (walking up from this file),
    in ``<prefix>/share/osmag_copilot/`` of an install space above this file, and in
    ``share/osmag_copilot/`` of every $CMAKE_PREFIX_PATH entry (a sourced workspace)."""
    here = Path(__file__).resolve()
    out: List[Path] = []
    for parent in here.parents:
        out.append(parent / folder)
        out.append(parent / "share" / PACKAGE / folder)
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
        if prefix:
            out.append(Path(prefix) / "share" / PACKAGE / folder)
    return out


def find(folder: str, marker: str) -> Path:
    """The first candidate of ``folder`` that holds the file ``marker``."""
    cands = candidates(folder)
    for cand in cands:
        if (cand / marker).is_file():
            return cand
    raise FileNotFoundError(f"no {folder}/ with {marker} found (looked in "
                            f"{', '.join(str(c) for c in cands[:6])}, ...)")
