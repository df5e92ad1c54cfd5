"""The osmAG map model: areas, passages, hierarchy, floors and the semantic index."""
from __future__ import annotations

import re
from collections import Counter, defaultdict
from typing import Any, Dict, List, Mapping, Optional, Sequence, Set

from .area import Area, AreaType
from .defects import Defect, Severity
from ..errors import UnknownNameError
from .passage import Passage
from .semantic_index import SemanticIndex

_WAY_ID_RE = re.compile(r"^(?:way\s*[/#]?\s*)?(-?\d+)$", re.IGNORECASE)


def level_value(level: str) -> float:
    """Numeric value of a level tag ('2' -> 2.0, '-1' -> -1.0, 'B1' -> -1.0, '1.5')."""
    text = level.strip().lower()
    try:
        return float(text)
    except ValueError:
        pass
    m = re.match(r"^b(\d+)$", text)
    if m:
        return -float(m.group(1))
    m = re.search(r"-?\d+(?:\.\d+)?", text)
    return float(m.group(0)) if m else 0.0


class OsmAgMap:
    """A loaded osmAG map. Areas and passages are keyed by way id (str)."""

    def __init__(self, areas: Mapping[str, Area], passages: Mapping[str, Passage],
                 defects: Sequence[Defect] = (), content_hash: str = "",
                 source: str = "") -> None:
        self.areas: Dict[str, Area] = dict(areas)
        self.passages: Dict[str, Passage] = dict(passages)
        self.defects: List[Defect] = list(defects)
        self.content_hash = content_hash
        self.source = source
        self.children: Dict[str, List[str]] = defaultdict(list)
        for area in self.areas.values():
            if area.parent is not None and area.parent in self.areas:
                self.children[area.parent].append(area.id)
        self._passages_of: Dict[str, List[str]] = defaultdict(list)
        for p in self.passages.values():
            self._passages_of[p.from_area].append(p.id)
            self._passages_of[p.to_area].append(p.id)
        self.index = SemanticIndex(self.areas)
        self._leaf_ids = sorted(a for a in self.areas if self.is_leaf(a))
        self._levels_of = {a: self._compute_levels_of(a) for a in self.areas}
        self._area_names = Counter(a.name for a in self.areas.values())
        self._area_names_at = Counter((a.name, a.level) for a in self.areas.values())
        self._passage_names = Counter(p.name for p in self.passages.values())
        self._passage_names_at = Counter((p.name, p.from_level) for p in self.passages.values())

    # --- hierarchy -------------------------------------------------------------------
    def is_leaf(self, area_id: str) -> bool:
        """Leaf areas are the navigable ones: no children, and not an empty structure
        (a childless structure counts only if passages lead into it)."""
        area = self.areas.get(area_id)
        if area is None or self.children.get(area_id):
            return False
        return area.area_type is not AreaType.STRUCTURE or bool(self._passages_of.get(area_id))

    @property
    def leaf_ids(self) -> List[str]:
        return list(self._leaf_ids)

    def ancestors(self, area_id: str) -> List[str]:
        """Parent, grandparent, ... of an area (nearest first)."""
        out: List[str] = []
        seen = {area_id}
        parent = self.areas[area_id].parent
        while parent is not None and parent in self.areas and parent not in seen:
            out.append(parent)
            seen.add(parent)
            parent = self.areas[parent].parent
        return out

    def leaves_under(self, area_id: str) -> List[str]:
        """The leaf areas of a subtree (the area itself if it is a leaf)."""
        out: List[str] = []
        stack = [area_id]
        seen: Set[str] = set()
        while stack:
            a = stack.pop()
            if a in seen:
                continue
            seen.add(a)
            kids = self.children.get(a)
            if kids:
                stack.extend(kids)
            elif self.is_leaf(a):
                out.append(a)
        return sorted(out)

    def lowest_common_ancestor(self, a: str, b: str) -> Optional[str]:
        """The deepest area both lie in (one of them if it contains the other), else None."""
        chain_b = set([b] + self.ancestors(b))
        for x in [a] + self.ancestors(a):
            if x in chain_b:
                return x
        return None

    # --- passages and floors --------------------------------------------------------
    def passages_of(self, area_id: str) -> List[str]:
        return list(self._passages_of.get(area_id, ()))

    def levels_of(self, area_id: str) -> List[str]:
        """Floors an area serves: its own level and the levels of its passages."""
        return list(self._levels_of[area_id])

    def _compute_levels_of(self, area_id: str) -> List[str]:
        levels = {self.areas[area_id].level}
        for pid in self._passages_of.get(area_id, ()):
            levels.add(self.passages[pid].level_in(area_id))
        return sorted(levels, key=level_value)

    @property
    def levels(self) -> List[str]:
        found: Set[str] = set()
        for a in self.areas.values():
            found.add(a.level)
        for p in self.passages.values():
            found.update((p.from_level, p.to_level))
        return sorted(found, key=level_value)

    def leaves_on_level(self, level: str) -> List[str]:
        return [a for a in self._leaf_ids if level in self._levels_of[a]]

    def area_at(self, x: float, y: float, level: str) -> Optional[str]:
        """The leaf area on ``level`` that contains (x, y); the smallest if several do."""
        hits = [a for a in self.leaves_on_level(level) if self.areas[a].contains_xy(x, y)]
        if not hits:
            return None
        return min(hits, key=lambda a: self.areas[a].polygon.area)

    # --- names ------------------------------------------------------------------------
    def display(self, area_id: str) -> str:
        """A name that resolves back to this area: 'name', or 'name@level' if needed,
        else 'way<id>' (every name it gives, :meth:`resolve_area` takes back)."""
        area = self.areas[area_id]
        if area.name and self._area_names[area.name] == 1 and \
                _plain_name(area.name, self.areas):
            return area.name
        at = f"{area.name}@{area.level}"
        if area.name and self._area_names_at[(area.name, area.level)] == 1 and \
                _plain_name(at, self.areas) and self._area_names[at] == 0:
            return at
        return f"way{area.id}"

    def display_passage(self, passage_id: str) -> str:
        """Like :meth:`display`, for a passage (its level: the ``from`` side's)."""
        p = self.passages[passage_id]
        if p.name and self._passage_names[p.name] == 1 and \
                _plain_name(p.name, self.passages):
            return p.name
        at = f"{p.name}@{p.from_level}"
        if p.name and self._passage_names_at[(p.name, p.from_level)] == 1 and \
                _plain_name(at, self.passages) and self._passage_names[at] == 0:
            return at
        return f"way{p.id}"

    def resolve_area(self, text: str) -> str:
        """A typed area name to its way id: way id, unique name, ``name@level``, or a
        room number in any spelling ('1D-104', '1d104') that only one area carries."""
        try:
            return _resolve(text, "area", self.areas,
                            lambda a: a.name, lambda a: {a.level} | set(self.levels_of(a.id)),
                            self.display, lambda a: a.level)
        except UnknownNameError as err:
            if err.candidates:
                raise
            hits = {m.area_id for m in self.index.exact(text, ("room_number",))}
            if len(hits) == 1:
                return hits.pop()
            raise

    def leaves_named(self, names: Sequence[str]) -> Set[str]:
        """The leaf areas that typed area names stand for (a structure: all its leaves)."""
        out: Set[str] = set()
        for n in names:
            aid = self.resolve_area(n)
            out |= set(self.leaves_under(aid)) or {aid}
        return out

    def resolve_passage(self, text: str) -> str:
        return _resolve(text, "passage", self.passages,
                        lambda p: p.name, lambda p: {p.from_level, p.to_level},
                        self.display_passage, lambda p: p.from_level)

    def duplicate_names(self) -> Dict[str, List[str]]:
        """Names carried by more than one area, with the way ids carrying them."""
        by_name: Dict[str, List[str]] = defaultdict(list)
        for a in self.areas.values():
            if a.name:
                by_name[a.name].append(a.id)
        return {n: sorted(ids) for n, ids in by_name.items() if len(ids) > 1}

    @property
    def errors(self) -> List[Defect]:
        return [d for d in self.defects if d.severity is Severity.ERROR]

    @property
    def warnings(self) -> List[Defect]:
        return [d for d in self.defects if d.severity is Severity.WARNING]

    def summary(self) -> Dict[str, Any]:
        return {"areas": len(self.areas), "leaf_areas": len(self.leaf_ids),
                "passages": len(self.passages), "levels": self.levels}


def _by_id(text: str, items: Mapping[str, object]) -> Optional[str]:
    """The key ``text`` names as a way id ('-7', 'way-7', 'way 7', 'way/7', 'way#7')."""
    if text in items:
        return text
    m = _WAY_ID_RE.match(text)
    if m and m.group(1) in items:
        return m.group(1)
    if text[:3].lower() == "way" and text[3:].strip() in items:
        return text[3:].strip()
    return None


def _plain_name(name: str, items: Mapping[str, object]) -> bool:
    """A name that no way id shadows (an area named '12' beside way 12 is shown by id)."""
    return _by_id(name.strip(), items) is None and name == name.strip()


def _resolve(text: str, what: str, items: Mapping[str, object], name_of, levels_of,
             display, level_of) -> str:
    """Way id, exact name (even one with '@'), then ``name@level``: the item whose own
    level it is (``level_of``, as :meth:`OsmAgMap.display` writes it) before one that only
    serves that level. An ambiguous name lists choices that each resolve."""
    text = text.strip()
    key = _by_id(text, items)
    if key is not None:
        return key
    hits = [k for k, v in items.items() if name_of(v) == text]
    if not hits and "@" in text:
        name, _, level = text.rpartition("@")
        named = [k for k, v in items.items() if name_of(v) == name]
        own = [k for k in named if level_of(items[k]) == level]
        hits = named if not level else own if len(own) == 1 else \
            [k for k in named if level in levels_of(items[k])]
    if len(hits) == 1:
        return hits[0]
    if not hits:
        raise UnknownNameError(f"no {what} is named {text!r}")
    choices = sorted(display(k) for k in hits)
    raise UnknownNameError(
        f"{len(hits)} {what}s are named {text!r}: say which with one of {choices}", choices)


__all__ = ["OsmAgMap", "level_value"]
