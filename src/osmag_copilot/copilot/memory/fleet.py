"""Fleet: several robots share one building's events, experience and door states.

ROS-free. The fleet side keeps a :class:`FleetLedger` (every robot's traversal records,
each once, by id), a :class:`DoorBoard` (the building's door-state feed) and a
:class:`NoticeLedger` (which notifications it has judged). A robot keeps a
:class:`FleetMember`: the fleet's last snapshot plus its own records the fleet has not yet
acknowledged (an outbox kept on disk), so it navigates on a local copy while the fleet is
unreachable and hands everything over, exactly once, when it is back.

Record ids are ``ROBOT:SESSION:SERIAL`` (a random session per start, a serial the outbox
file keeps), unique across restarts, so a record sent twice (a lost acknowledgement, a
restarted fleet node) is still counted once.

Given the map, every file here records its content hash and is restored only on that map
(:meth:`.json_file.LockedJsonFile.claim`: a file of another map is set aside, not applied);
each keeps a :class:`~.json_file.Restored` for the node to log.
"""
from __future__ import annotations

import hashlib
import threading
import uuid
from dataclasses import dataclass
from datetime import datetime, timedelta
from typing import Any, Dict, FrozenSet, Iterable, List, Optional, Sequence

from dateutil import parser as dateparser

from ...errors import OsmAgError
from ...map.osmag_map import OsmAgMap
from .experience import Experience, ExperienceError
from .experience_store import experience_restored
from .json_file import Doc, LockedJsonFile, Restored

MAX_NOTICE_KEYS = 10000         # notifications remembered as judged (oldest forgotten)
DOOR_CLOSED, DOOR_MOVING, DOOR_OPEN = 0, 1, 2     # Open-RMF's DoorMode values
OUTBOX_KEYS = {"robot", "serial", "pending", "fleet", "closed_doors"}


def _bound(path: str, error: Any, what: str, osm_map: Optional[OsmAgMap]) -> LockedJsonFile:
    """A state file bound to ``osm_map`` (unbound without one)."""
    return LockedJsonFile(path, error, what, osm_map.content_hash if osm_map else "",
                          osm_map.source if osm_map else "")


def _unknown_passages(records: Iterable[Dict[str, Any]], osm_map: Optional[OsmAgMap],
                      extra: Iterable[str] = ()) -> List[str]:
    """The passage ids an unstamped file's records name that ``osm_map`` lacks."""
    if osm_map is None:
        return []
    ids = {str(d.get("passage", "")) for d in records if isinstance(d, dict)} | set(extra)
    return sorted(p for p in ids if p not in osm_map.passages)


class FleetError(OsmAgError):
    """A fleet record or state that cannot be used."""


@dataclass(frozen=True)
class TraversalRecord:
    """One robot's attempt at one passage."""

    id: str
    robot: str
    passage: str
    success: bool
    time: datetime
    note: str = ""

    def to_json(self) -> Dict[str, Any]:
        return {"id": self.id, "robot": self.robot, "passage": self.passage,
                "success": self.success, "time": self.time.isoformat(), "note": self.note}

    @staticmethod
    def from_json(d: Dict[str, Any]) -> "TraversalRecord":
        try:
            return TraversalRecord(str(d["id"]), str(d.get("robot", "")), str(d["passage"]),
                                   bool(d["success"]), dateparser.isoparse(str(d["time"])),
                                   str(d.get("note", "")))
        except (KeyError, TypeError, ValueError) as err:
            raise FleetError(f"a bad traversal record: {err}") from err


def experience_of(records: Iterable[TraversalRecord]) -> Experience:
    exp = Experience()
    for r in records:
        exp.record(r.passage, r.success, r.time, r.note)
    return exp


def recent_failures(experience: Experience, now: datetime, validity_s: float
                    ) -> FrozenSet[str]:
    """Passages whose last record is a failure younger than ``validity_s``: infeasible
    for every robot that shares the experience (0: none)."""
    if validity_s <= 0:
        return frozenset()
    limit = now - timedelta(seconds=validity_s)
    return frozenset(pid for pid, ts in experience.records.items()
                     if ts and not ts[-1].success and ts[-1].time >= limit)


def _summary(records: Iterable[TraversalRecord], osm_map: Optional[OsmAgMap]
             ) -> Dict[str, Dict[str, Any]]:
    by: Dict[str, List[TraversalRecord]] = {}
    for r in sorted(records, key=lambda r: r.time):
        by.setdefault(r.passage, []).append(r)
    out: Dict[str, Dict[str, Any]] = {}
    for pid, rs in by.items():
        name = osm_map.display_passage(pid) if osm_map and pid in osm_map.passages else pid
        out[name] = {"successes": sum(r.success for r in rs),
                     "failures": sum(not r.success for r in rs),
                     "robots": sorted({r.robot for r in rs}), "last": rs[-1].to_json()}
    return out


class FleetLedger:
    """The fleet's experience: every record once, by id; persisted when given a path."""

    def __init__(self, path: str = "", osm_map: Optional[OsmAgMap] = None) -> None:
        self.file = _bound(path, ExperienceError, "fleet experience", osm_map) if path \
            else None
        self.map = osm_map
        self._lock = threading.RLock()
        self._records: Dict[str, TraversalRecord] = {}
        warning = ""
        if self.file is not None:
            claim = self.file.claim(lambda doc: _unknown_passages(doc.get("records", []),
                                                                  osm_map))
            for d in claim.doc.get("records", []):
                r = TraversalRecord.from_json(d)
                self._records[r.id] = r
            warning = claim.warning
        self.restored = experience_restored(self.experience(), path, osm_map, warning,
                                            "fleet records")

    def add(self, records: Sequence[TraversalRecord]) -> List[str]:
        """Keep the new records; returns every id now held (the acknowledgement)."""
        with self._lock:
            new = [r for r in records if r.id not in self._records]
            for r in new:
                self._records[r.id] = r
            if new:
                self._save()
            return [r.id for r in records if r.id in self._records]

    def records(self) -> List[TraversalRecord]:
        with self._lock:
            return sorted(self._records.values(), key=lambda r: (r.time, r.id))

    def experience(self) -> Experience:
        return experience_of(self.records())

    def reset(self, passage_id: Optional[str] = None) -> int:
        with self._lock:
            gone = [k for k, r in self._records.items()
                    if passage_id is None or r.passage == passage_id]
            for k in gone:
                del self._records[k]
            if gone:
                self._save()
            return len(gone)

    def summary(self) -> Dict[str, Dict[str, Any]]:
        return _summary(self.records(), self.map)

    def _save(self) -> None:
        if self.file is not None:
            doc = {"records": [r.to_json() for r in self.records()]}
            self.file.update(lambda _old: doc)


class FleetMember:
    """A robot's view: the fleet's snapshot plus its own unacknowledged records.

    It stands in for the experience store of a lone robot (``experience``, ``record``,
    ``summary``, ``reset``) and adds ``closed_doors`` from the building's feed."""

    def __init__(self, robot: str, outbox: str = "", osm_map: Optional[OsmAgMap] = None
                 ) -> None:
        self.robot, self.map = robot or "robot", osm_map
        self.file = _bound(outbox, ExperienceError, "fleet outbox", osm_map) if outbox \
            else None
        self.path = outbox or "memory only"
        self._lock = threading.RLock()
        self._fleet: Dict[str, TraversalRecord] = {}
        self._pending: Dict[str, TraversalRecord] = {}
        self._closed: FrozenSet[str] = frozenset()
        self._serial = 0
        self._session = uuid.uuid4().hex[:6]
        warning = ""
        if self.file is not None:
            doc = self.file.read()
            if doc and not OUTBOX_KEYS >= set(doc):
                raise FleetError(f"{outbox} is not a fleet outbox (a robot's own experience "
                                 "store?): give the fleet copilot another experience_file")
            claim = self.file.claim(lambda d: _unknown_passages(
                list(d.get("pending", [])) + list(d.get("fleet", [])), osm_map,
                d.get("closed_doors", [])))
            doc, warning = claim.doc, claim.warning
            self._serial = int(doc.get("serial", 0))
            for d in doc.get("pending", []):
                r = TraversalRecord.from_json(d)
                self._pending[r.id] = r
            for d in doc.get("fleet", []):
                r = TraversalRecord.from_json(d)
                self._fleet[r.id] = r
            self._closed = frozenset(doc.get("closed_doors", []))
        self.restored = experience_restored(self.experience(), self.path, osm_map, warning,
                                            f"records ({len(self._pending)} not yet "
                                            f"acknowledged by the fleet)")

    # --- the experience store's interface ----------------------------------------------
    def record(self, passage_id: str, success: bool, when: datetime, note: str = "",
               robot: str = "") -> TraversalRecord:
        with self._lock:
            self._serial += 1
            rid = f"{self.robot}:{self._session}:{self._serial}"
            r = TraversalRecord(rid, robot or self.robot, passage_id, bool(success), when,
                                note)
            self._pending[rid] = r
            self._save()
            return r

    def experience(self) -> Experience:
        with self._lock:
            return experience_of(list(self._fleet.values()) + list(self._pending.values()))

    def summary(self) -> Dict[str, Dict[str, Any]]:
        with self._lock:
            return _summary(list(self._fleet.values()) + list(self._pending.values()),
                            self.map)

    def reset(self, passage_id: Optional[str] = None) -> int:
        raise FleetError("the fleet node owns the experience: call its reset_experience")

    # --- the fleet link ----------------------------------------------------------------
    def unsent(self) -> List[TraversalRecord]:
        with self._lock:
            return sorted(self._pending.values(), key=lambda r: r.time)

    def acknowledged(self, ids: Iterable[str]) -> int:
        with self._lock:
            gone = [i for i in ids if i in self._pending]
            for i in gone:
                self._fleet[i] = self._pending.pop(i)
            if gone:
                self._save()
            return len(gone)

    def on_fleet_state(self, records: Sequence[TraversalRecord],
                       closed_doors: Iterable[str]) -> None:
        """The fleet's snapshot replaces the last one; own records it holds are done."""
        with self._lock:
            fleet, closed = {r.id: r for r in records}, frozenset(closed_doors)
            done = [i for i in self._pending if i in fleet]
            if fleet == self._fleet and closed == self._closed and not done:
                return                         # the heartbeat repeats: nothing to write
            self._fleet, self._closed = fleet, closed
            for rid in done:
                del self._pending[rid]
            self._save()

    def closed_doors(self) -> FrozenSet[str]:
        with self._lock:
            return self._closed

    def _save(self) -> None:
        if self.file is None:
            return
        doc: Doc = {"robot": self.robot, "serial": self._serial,
                    "pending": [r.to_json() for r in self.unsent()],
                    "fleet": [r.to_json() for r in self._fleet.values()],
                    "closed_doors": sorted(self._closed)}
        self.file.update(lambda _old: doc)


class DoorBoard:
    """The building's door states (Open-RMF style: name, mode, time) by passage."""

    def __init__(self, osm_map: OsmAgMap) -> None:
        self.map = osm_map
        self._lock = threading.Lock()
        self._modes: Dict[str, "tuple[int, datetime]"] = {}

    def update(self, door_name: str, mode: int, when: datetime) -> str:
        """Record one state; returns the passage id (UnknownNameError for no passage).
        An older state than the one held is ignored."""
        pid = self.map.resolve_passage(door_name)
        if mode not in (DOOR_CLOSED, DOOR_MOVING, DOOR_OPEN):
            raise FleetError(f"door {door_name!r}: mode {mode} is not 0, 1 or 2")
        with self._lock:
            held = self._modes.get(pid)
            if held is None or when >= held[1]:
                self._modes[pid] = (mode, when)
        return pid

    def closed(self) -> FrozenSet[str]:
        """Passages the building reports closed (moving doors count as open)."""
        with self._lock:
            return frozenset(p for p, (mode, _t) in self._modes.items()
                             if mode == DOOR_CLOSED)


def notice_key(subject: str, body: str, send_time: str) -> str:
    """One notification's identity: the same text from any robot is the same notice."""
    blob = "\x1f".join((subject.strip(), body.strip(), send_time.strip()))
    return hashlib.sha256(blob.encode("utf-8")).hexdigest()[:20]


class NoticeLedger:
    """Which notifications the fleet has judged (bounded, persisted when given a path), and
    how many it judged in all (``count``: it goes on across restarts).

    Bound to ``osm_map``, a file of another map is set aside; so is one with no map hash
    (its keys name no area to check), so a notice is judged again rather than missed."""

    def __init__(self, path: str = "", osm_map: Optional[OsmAgMap] = None,
                 clear: bool = False) -> None:
        """``clear``: the judged keys are set aside at start (the count goes on)."""
        self.file = _bound(path, FleetError, "fleet notices", osm_map) if path else None
        self._lock = threading.Lock()
        self._keys: Dict[str, None] = {}
        self.count = 0
        warning = cleared = ""
        if self.file is not None:
            claim = self.file.claim()          # keys name no area: no id check
            self._keys = dict.fromkeys(claim.doc.get("keys", []))
            try:
                self.count = max(int(claim.doc.get("count", 0)), len(self._keys))
            except (TypeError, ValueError) as err:
                raise FleetError(f"fleet notices file {path}: a bad count ({err})") from err
            warning = claim.warning
        self.restored = Restored("judged notices", path, len(self._keys),
                                 (f"{self.count} judged in all",) if self.count else (),
                                 warning)
        if clear and self.file is not None:
            cleared = self.clear() or "(no file)"
            self.restored = Restored("judged notices", path, self.restored.count,
                                     warning=warning, cleared=cleared)

    def first_time(self, key: str) -> bool:
        """True once per key: the notice is new and should be judged."""
        with self._lock:
            if key in self._keys:
                return False
            self._keys[key] = None
            self.count += 1
            while len(self._keys) > MAX_NOTICE_KEYS:
                self._keys.pop(next(iter(self._keys)))
            self._save()
            return True

    def clear(self) -> str:
        """Forget which notices were judged (they are judged again when they come); the
        file is set aside, the count goes on. Returns where the file went ("": none)."""
        with self._lock:
            self._keys = {}
            aside = self.file.set_aside() if self.file is not None else ""
            if self.count:
                self._save()
            return aside

    def _save(self) -> None:
        if self.file is not None:
            doc = {"keys": list(self._keys), "count": self.count}
            self.file.update(lambda _old: doc)

    def __len__(self) -> int:
        return len(self._keys)


__all__ = ["TraversalRecord", "FleetLedger", "FleetMember", "DoorBoard", "NoticeLedger",
           "recent_failures", "notice_key", "experience_of", "FleetError",
           "DOOR_CLOSED", "DOOR_MOVING", "DOOR_OPEN"]
