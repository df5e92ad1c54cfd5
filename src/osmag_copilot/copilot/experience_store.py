"""The experience store: per passage, timestamped traversal records with the door type,
in one JSON file shared by every robot and process that uses it (locked, atomic writes:
:mod:`.json_file`).
"""
from __future__ import annotations

from datetime import datetime
from typing import Any, Dict, FrozenSet, Optional, Protocol

from ..map.osmag_map import OsmAgMap
from .experience import Experience, ExperienceError
from .json_file import Doc, LockedJsonFile


class ExperienceSource(Protocol):
    """Where a copilot reads and writes experience: a file of its own
    (:class:`ExperienceStore`) or a fleet's (:class:`~.fleet.FleetMember`)."""

    path: Any

    def experience(self) -> Experience: ...

    def record(self, passage_id: str, success: bool, when: datetime, note: str = "",
               robot: str = "") -> Any: ...

    def summary(self) -> Dict[str, Dict[str, Any]]: ...

    def reset(self, passage_id: Optional[str] = None) -> int: ...

    def closed_doors(self) -> FrozenSet[str]: ...


class ExperienceStore:
    """File-backed experience; ``experience()`` is a fresh snapshot. Reading creates
    nothing; the file (and its folder) appear with the first record."""

    def __init__(self, path: str, osm_map: Optional[OsmAgMap] = None) -> None:
        self.file = LockedJsonFile(path, ExperienceError, "experience")
        self.path = self.file.path
        self.map = osm_map

    def experience(self) -> Experience:
        return Experience.from_json(self.file.read())

    def record(self, passage_id: str, success: bool, when: datetime, note: str = "",
               robot: str = "") -> None:
        """Append one traversal (read-modify-replace under the lock)."""
        entry: Dict[str, object] = {"time": when.isoformat(), "success": bool(success),
                                    "note": note}
        if robot:
            entry["robot"] = robot
        if self.map is not None and passage_id in self.map.passages:
            entry["door_type"] = self.map.passages[passage_id].passage_type.value

        def add(doc: Doc) -> Doc:
            doc.setdefault(passage_id, []).append(entry)
            doc[passage_id].sort(key=lambda e: str(e["time"]))
            return doc
        self.file.update(add)

    def reset(self, passage_id: Optional[str] = None) -> int:
        """Forget one passage's records (or all); returns how many were removed."""
        removed = 0

        def forget(doc: Doc) -> Doc:
            nonlocal removed
            if passage_id is None:
                removed = sum(len(v) for v in doc.values())
                return {}
            removed = len(doc.pop(passage_id, []))
            return doc
        self.file.update(forget)
        return removed

    def closed_doors(self) -> FrozenSet[str]:
        """A lone robot has no building door feed."""
        return frozenset()

    def summary(self) -> Dict[str, Dict[str, Any]]:
        """Per passage: successes, failures, last record (for the service and the CLI)."""
        out: Dict[str, Dict[str, object]] = {}
        for pid, entries in self.file.read().items():
            name = self.map.display_passage(pid) if self.map and pid in self.map.passages \
                else pid
            out[name] = {"successes": sum(1 for e in entries if e.get("success")),
                         "failures": sum(1 for e in entries if not e.get("success")),
                         "last": entries[-1] if entries else None}
        return out
