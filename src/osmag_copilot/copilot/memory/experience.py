"""Experience: per passage, the chronological successes and failures of traversals."""
from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path
from typing import Dict, List, Optional

from dateutil import parser as dateparser

from ...errors import OsmAgError
from .json_file import MAP_KEY


class ExperienceError(OsmAgError):
    """An experience file that cannot be read."""


@dataclass(frozen=True)
class Traversal:
    time: datetime
    success: bool
    note: str = ""


@dataclass
class Experience:
    """What the robot learnt of each passage (keyed by passage way id)."""

    records: Dict[str, List[Traversal]] = field(default_factory=dict)

    def record(self, passage_id: str, success: bool, when: datetime, note: str = "") -> None:
        self.records.setdefault(passage_id, []).append(Traversal(when, success, note))
        self.records[passage_id].sort(key=lambda t: t.time)

    def failure_weight(self, passage_id: str, now: datetime, half_life_h: float) -> float:
        """Failures since the last success, each weighted 0.5 ** (age / half-life)."""
        weight = 0.0
        for t in reversed(self.records.get(passage_id, [])):
            if t.success:
                break
            age_h = max((now - t.time).total_seconds() / 3600.0, 0.0)
            weight += math.pow(0.5, age_h / half_life_h) if half_life_h > 0 else 1.0
        return weight

    def last_success(self, passage_id: str) -> Optional[datetime]:
        ok = [t.time for t in self.records.get(passage_id, []) if t.success]
        return ok[-1] if ok else None

    def to_json(self) -> Dict[str, List[Dict[str, object]]]:
        return {pid: [{"time": t.time.isoformat(), "success": t.success, "note": t.note}
                      for t in ts] for pid, ts in sorted(self.records.items())}

    @staticmethod
    def from_json(doc: Dict[str, List[Dict[str, object]]]) -> "Experience":
        exp = Experience()
        try:
            for pid, ts in doc.items():
                if pid == MAP_KEY:             # the map the file was made on, not a passage
                    continue
                for t in ts:
                    exp.record(str(pid), bool(t["success"]), dateparser.isoparse(str(t["time"])),
                               str(t.get("note", "")))
        except (KeyError, TypeError, ValueError, AttributeError) as err:
            raise ExperienceError(f"malformed experience record: {err}") from err
        return exp

    def save(self, path: str) -> None:
        """Atomic write: a crash never leaves half a file."""
        target = Path(path)
        target.parent.mkdir(parents=True, exist_ok=True)
        tmp = target.with_suffix(target.suffix + ".tmp")
        tmp.write_text(json.dumps(self.to_json(), indent=1), encoding="utf-8")
        os.replace(tmp, target)

    @staticmethod
    def load(path: str) -> "Experience":
        p = Path(path)
        if not p.exists():
            return Experience()
        try:
            return Experience.from_json(json.loads(p.read_text(encoding="utf-8")))
        except (OSError, json.JSONDecodeError) as err:
            raise ExperienceError(f"cannot read experience {path}: {err}") from err
