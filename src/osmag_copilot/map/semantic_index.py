"""Semantic index of a map: find areas by name, room number, occupant, usage, alias, sector."""
from __future__ import annotations

import difflib
import re
from collections import defaultdict
from dataclasses import dataclass
from typing import Dict, Iterable, List, Mapping, Set, Tuple

from .area import Area, AreaType

KINDS = ("name", "room_number", "occupant", "usage", "alias", "sector")

_SECTOR_RE = re.compile(r"^(?:sector\s+(\w+)|(\w+)\s+sector)\b")


def normalize_text(text: str) -> str:
    """Lower case, punctuation to spaces, single spaces: 'Mars  Lab!' -> 'mars lab'."""
    return " ".join(re.sub(r"[^0-9a-z\u00c0-\uffff]+", " ", text.lower()).split())


def room_key(text: str) -> str:
    """Room numbers in any spelling: '1D-104', '1D104', '1d 104' -> '1d104'."""
    return re.sub(r"[^0-9a-z]", "", text.lower())


def sector_key(text: str) -> str:
    """'B Sector', 'sector b', 'b-sector' -> 'sector b'; '' if the text names no sector."""
    m = _SECTOR_RE.match(normalize_text(text))
    if not m:
        return ""
    return "sector " + (m.group(1) or m.group(2))


@dataclass(frozen=True)
class Match:
    area_id: str
    kind: str
    key: str


class SemanticIndex:
    """Keys per kind to area ids; sectors map to structure areas (callers expand leaves)."""

    def __init__(self, areas: Mapping[str, Area]) -> None:
        self._keys: Dict[str, Dict[str, Set[str]]] = {k: defaultdict(set) for k in KINDS}
        for area in areas.values():
            self._add_area(area)

    def _add_area(self, area: Area) -> None:
        if area.name:
            self._keys["name"][normalize_text(area.name)].add(area.id)
            # names like "E1d-F1-04" are also looked up in the room-number spelling
            self._keys["name"][room_key(area.name)].add(area.id)
        if area.room_number:
            self._keys["room_number"][room_key(area.room_number)].add(area.id)
        if area.occupant:
            self._keys["occupant"][normalize_text(area.occupant)].add(area.id)
        if area.alias:
            self._keys["alias"][normalize_text(area.alias)].add(area.id)
        if area.usage:
            self._keys["usage"][normalize_text(area.usage)].add(area.id)
            skey = sector_key(area.usage)
            if skey and area.area_type is AreaType.STRUCTURE:
                self._keys["sector"][skey].add(area.id)

    def keys(self, kind: str) -> List[str]:
        return sorted(self._keys[kind])

    def exact(self, text: str, kinds: Iterable[str] = KINDS) -> List[Match]:
        """Every area whose key of one of ``kinds`` equals the text's key."""
        out: List[Match] = []
        for kind in kinds:
            for key in self._candidate_keys(kind, text):
                for area_id in sorted(self._keys[kind].get(key, ())):
                    out.append(Match(area_id, kind, key))
        return out

    def fuzzy(self, text: str, kinds: Iterable[str] = KINDS,
              cutoff: float = 0.85) -> List[Tuple[float, Match]]:
        """Close misspellings (difflib ratio >= cutoff), best first."""
        scored: List[Tuple[float, Match]] = []
        for kind in kinds:
            for query in self._candidate_keys(kind, text):
                if not query:
                    continue
                for key in difflib.get_close_matches(query, list(self._keys[kind]), n=5,
                                                     cutoff=cutoff):
                    ratio = difflib.SequenceMatcher(None, query, key).ratio()
                    for area_id in sorted(self._keys[kind][key]):
                        scored.append((ratio, Match(area_id, kind, key)))
        scored.sort(key=lambda t: -t[0])
        return scored

    @staticmethod
    def _candidate_keys(kind: str, text: str) -> List[str]:
        if kind == "room_number":
            return [room_key(text)]
        if kind == "name":
            return list(dict.fromkeys([normalize_text(text), room_key(text)]))
        if kind == "sector":
            return [sector_key(text)] if sector_key(text) else []
        return [normalize_text(text)]
