"""The experience store: per passage, timestamped traversal records with the door type,
in one JSON file shared by every robot and process that uses it.

Writes take an exclusive lock (fcntl.flock on FILE.lock), re-read the file, add the new
records and replace the file atomically (write to a temporary file, fsync, os.replace):
a crash or kill -9 at any moment leaves the old or the new file, never a corrupt one, and
two writers at once lose no record.
"""
from __future__ import annotations

import fcntl
import json
import os
import tempfile
from contextlib import contextmanager
from datetime import datetime
from pathlib import Path
from typing import Any, Dict, Iterator, List, Optional

from .experience import Experience, ExperienceError
from ..map.osmag_map import OsmAgMap


class ExperienceStore:
    """File-backed experience; ``experience()`` is a fresh snapshot."""

    def __init__(self, path: str, osm_map: Optional[OsmAgMap] = None) -> None:
        self.path = Path(path)
        self.map = osm_map
        self.path.parent.mkdir(parents=True, exist_ok=True)

    @contextmanager
    def _locked(self) -> Iterator[None]:
        with open(str(self.path) + ".lock", "a+") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            try:
                yield
            finally:
                fcntl.flock(lock, fcntl.LOCK_UN)

    def _read(self) -> Dict[str, List[Dict[str, object]]]:
        if not self.path.exists():
            return {}
        try:
            doc = json.loads(self.path.read_text(encoding="utf-8") or "{}")
        except (OSError, json.JSONDecodeError) as err:
            raise ExperienceError(f"experience file {self.path} is unreadable: {err}") from err
        if not isinstance(doc, dict):
            raise ExperienceError(f"experience file {self.path}: expected an object")
        return doc

    def _write(self, doc: Dict[str, List[Dict[str, object]]]) -> None:
        fd, tmp = tempfile.mkstemp(prefix=self.path.name + ".", suffix=".tmp",
                                   dir=str(self.path.parent))
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                json.dump(doc, fh, indent=1, sort_keys=True)
                fh.flush()
                os.fsync(fh.fileno())
            os.replace(tmp, self.path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise

    def experience(self) -> Experience:
        with self._locked():
            return Experience.from_json(self._read())

    def record(self, passage_id: str, success: bool, when: datetime, note: str = "",
               robot: str = "") -> None:
        """Append one traversal (read-modify-replace under the lock)."""
        entry: Dict[str, object] = {"time": when.isoformat(), "success": bool(success),
                                    "note": note}
        if robot:
            entry["robot"] = robot
        if self.map is not None and passage_id in self.map.passages:
            entry["door_type"] = self.map.passages[passage_id].passage_type.value
        with self._locked():
            doc = self._read()
            doc.setdefault(passage_id, []).append(entry)
            doc[passage_id].sort(key=lambda e: str(e["time"]))
            self._write(doc)

    def reset(self, passage_id: Optional[str] = None) -> int:
        """Forget one passage's records (or all); returns how many were removed."""
        with self._locked():
            doc = self._read()
            if passage_id is None:
                removed = sum(len(v) for v in doc.values())
                doc = {}
            else:
                removed = len(doc.pop(passage_id, []))
            self._write(doc)
        return removed

    def summary(self) -> Dict[str, Dict[str, Any]]:
        """Per passage: successes, failures, last record (for the service and the CLI)."""
        out: Dict[str, Dict[str, object]] = {}
        for pid, entries in self._read_locked().items():
            name = self.map.display_passage(pid) if self.map and pid in self.map.passages \
                else pid
            out[name] = {"successes": sum(1 for e in entries if e.get("success")),
                         "failures": sum(1 for e in entries if not e.get("success")),
                         "last": entries[-1] if entries else None}
        return out

    def _read_locked(self) -> Dict[str, List[Dict[str, object]]]:
        with self._locked():
            return self._read()
