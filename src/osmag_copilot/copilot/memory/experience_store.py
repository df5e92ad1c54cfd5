"""The experience store: per passage, timestamped traversal records with the door type,
in one JSON file shared by every robot and process that uses it (locked, atomic writes:
:mod:`.json_file`). Given the map, the file records its content hash and is used only on
that map: a file of another map, or an older one naming passages this map lacks, is set
aside at start (:meth:`.json_file.LockedJsonFile.claim`).
"""
from __future__ import annotations

from datetime import datetime
from typing import Any, Dict, FrozenSet, List, Optional, Protocol

from ...map.osmag_map import OsmAgMap
from .experience import Experience, ExperienceError
from .json_file import Doc, LockedJsonFile, Restored


class ExperienceSource(Protocol):
    """Where a copilot reads and writes experience: a file of its own
    (:class:`ExperienceStore`) or a fleet's (:class:`~.fleet.FleetMember`)."""

    path: Any
    restored: Restored                  # what its file gave back at start

    def experience(self) -> Experience: ...

    def record(self, passage_id: str, success: bool, when: datetime, note: str = "",
               robot: str = "") -> Any: ...

    def summary(self) -> Dict[str, Dict[str, Any]]: ...

    def reset(self, passage_id: Optional[str] = None) -> int: ...

    def closed_doors(self) -> FrozenSet[str]: ...


class ExperienceStore:
    """File-backed experience; ``experience()`` is a fresh snapshot. Reading creates
    nothing; the file (and its folder) appear with the first record."""

    def __init__(self, path: str, osm_map: Optional[OsmAgMap] = None, bind: bool = True
                 ) -> None:
        """With ``osm_map`` and ``bind``, the file belongs to that map (checked here); an
        inspection (the CLI) passes ``bind=False``: the file is read as it is."""
        bound = osm_map is not None and bind
        self.file = LockedJsonFile(path, ExperienceError, "experience",
                                   osm_map.content_hash if bound and osm_map else "",
                                   osm_map.source if bound and osm_map else "")
        self.path = self.file.path
        self.map = osm_map
        claim = self.file.claim(lambda doc: _unknown_passages(doc, osm_map))
        exp = Experience.from_json(claim.doc)
        self.restored = experience_restored(exp, str(self.path), osm_map, claim.warning)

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


def _unknown_passages(doc: Doc, osm_map: Optional[OsmAgMap]) -> List[str]:
    """The passage ids an unstamped experience file names that ``osm_map`` lacks."""
    return [] if osm_map is None else sorted(p for p in doc if p not in osm_map.passages)


def experience_restored(exp: Experience, path: str, osm_map: Optional[OsmAgMap],
                        warning: str = "", what: str = "experience records") -> Restored:
    """``N experience records restored from FILE: PASSAGE (k ok, m failed), ...``."""
    items = []
    for pid, ts in sorted(exp.records.items(), key=lambda kv: -len(kv[1])):
        name = osm_map.display_passage(pid) if osm_map and pid in osm_map.passages else pid
        ok = sum(t.success for t in ts)
        items.append(f"{name} ({ok} ok, {len(ts) - ok} failed)")
    return Restored(what, path, sum(len(ts) for ts in exp.records.values()), tuple(items),
                    warning)
