"""Load osmAG XML (lxml) into an :class:`OsmAgMap`, reporting every defect found.

Loading never crashes on a bad element: the element is repaired (and a warning says how)
or skipped (and an error says why). Only a map with no navigable area raises MapError.
"""
from __future__ import annotations

import hashlib
import math
from collections import Counter, defaultdict
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Dict, List, Mapping, Optional, Tuple, Union

from lxml import etree
from shapely.geometry import MultiPolygon, Point, Polygon
from shapely.validation import explain_validity

from .area import Area, AreaType, VerticalKind, vertical_kind_of
from .defects import Defect, DefectLog
from ..errors import MapError
from .osmag_map import OsmAgMap, level_value
from .passage import Passage, PassageType
from .projection import LocalFrame

LOADER_VERSION = "1"

# canonical spellings of the tags this package reads; keys are matched case-insensitively
_CANONICAL_KEYS = {k.lower(): k for k in (
    "osmAG:type", "osmAG:areaType", "osmAG:parent", "osmAG:from", "osmAG:to",
    "osmAG:passage_type", "osmAG:room_number", "osmAG:area_usage", "osmAG:occupied_by",
    "level", "name", "alias", "indoor", "height")}
_KEY_ALIASES = {"osmag:area_type": "osmAG:areaType", "osmag:areatype": "osmAG:areaType",
                "osmag:passagetype": "osmAG:passage_type", "osmag:roomnumber":
                "osmAG:room_number", "osmag:usage": "osmAG:area_usage"}
_AREA_INDOOR = {"room", "area", "corridor", "level"}
_ATTACH_TOLERANCE_M = 0.5


class MapLoadError(MapError):
    """Nothing navigable in the map; ``defects`` says what was wrong."""

    def __init__(self, message: str, defects: List[Defect]) -> None:
        super().__init__(message)
        self.defects = defects


@dataclass
class _Way:
    id: str
    refs: List[str]
    tags: Dict[str, str]

    @property
    def name(self) -> str:
        return self.tags.get("name", "")

    @property
    def element(self) -> str:
        return f"way {self.id}"


@dataclass
class _AreaDraft:
    way: _Way
    polygon: Polygon
    area_type: AreaType
    level: Optional[str]
    vertical: VerticalKind = VerticalKind.NONE
    parent: Optional[str] = None


def load(path: Union[str, Path]) -> OsmAgMap:
    """Read an osmAG file; see :func:`parse`."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as err:
        raise MapError(f"cannot read map {path}: {err.strerror}") from err
    return parse(data, source=str(path))


def parse(data: Union[bytes, str], source: str = "<string>") -> OsmAgMap:
    """Parse osmAG XML text into a map; raise MapLoadError only if nothing is navigable."""
    if isinstance(data, str):
        data = data.encode("utf-8")
    log = DefectLog()
    root = _parse_xml(data, source, log)
    frame_xy = _read_nodes(root, log)
    ways = _read_ways(root, log)
    kinds = {w.id: _kind(w, log) for w in ways}
    drafts = _build_area_drafts([w for w in ways if kinds[w.id] == "area"], frame_xy, log)
    _resolve_parents(drafts, log)
    passage_drafts = _build_passages([w for w in ways if kinds[w.id] == "passage"],
                                     frame_xy, drafts, log)
    _assign_levels(drafts, passage_drafts, log)
    passages = _finish_passages(passage_drafts, drafts, log)
    areas = _finish_areas(drafts, passages, log)
    _report_duplicates(areas, passages, log)
    digest = hashlib.sha256(data + LOADER_VERSION.encode()).hexdigest()
    osm_map = OsmAgMap(areas, passages, log.items, digest, source)
    if not osm_map.leaf_ids:
        raise MapLoadError(f"{source}: no navigable area (no leaf area with a usable polygon)",
                           log.items)
    return osm_map


# --- XML and nodes ---------------------------------------------------------------------
def _parse_xml(data: bytes, source: str, log: DefectLog) -> etree._Element:
    if not data.strip():
        raise MapLoadError(f"{source}: the file is empty", log.items)
    try:
        return etree.fromstring(data, etree.XMLParser(huge_tree=True, resolve_entities=False,
                                                      no_network=True))
    except etree.XMLSyntaxError as err:
        log.error("xml-malformed", "file", "",
                  f"{source} is not well-formed XML ({err}); the elements before the "
                  "damage are used")
        parser = etree.XMLParser(recover=True, huge_tree=True, resolve_entities=False,
                                 no_network=True)
        try:
            root = etree.fromstring(data, parser)
        except etree.XMLSyntaxError:
            root = None
        if root is None:
            raise MapLoadError(f"{source}: no XML content could be recovered", log.items)
        return root


def _float(value: Optional[str]) -> Optional[float]:
    try:
        v = float(value) if value is not None else None
    except ValueError:
        return None
    return v if v is not None and math.isfinite(v) else None


def _read_nodes(root: etree._Element, log: DefectLog) -> Dict[str, Tuple[float, float]]:
    """Node id -> (x, y) in metres, anchored at the ``name=root`` node (else the first)."""
    raw: Dict[str, Tuple[Optional[float], ...]] = {}
    anchor_id: Optional[str] = None
    first_id: Optional[str] = None
    for node in root.iter("node"):
        nid = node.get("id")
        if nid is None:
            log.error("node-no-id", "node ?", "", "a node has no id and is skipped")
            continue
        coords = (_float(node.get("lat")), _float(node.get("lon")),
                  _float(node.get("x")), _float(node.get("y")))
        if nid in raw:
            if raw[nid] != coords:
                log.warn("duplicate-node", f"node {nid}", "",
                         "node id is defined twice with different coordinates; the first "
                         "definition is used")
            continue
        raw[nid] = coords
        first_id = first_id or nid
        is_root = node.get("root") == "true" or any(
            t.get("k") == "name" and t.get("v") == "root" for t in node.iter("tag"))
        if is_root and anchor_id is None:
            anchor_id = nid
    anchor_id = anchor_id or first_id
    if anchor_id is None:
        return {}
    n_geo = sum(1 for c in raw.values() if c[0] is not None and c[1] is not None)
    n_xy = sum(1 for c in raw.values() if c[2] is not None and c[3] is not None)
    use_geo = n_geo >= n_xy
    out: Dict[str, Tuple[float, float]] = {}
    if n_geo == 0 and n_xy == 0:
        log.error("node-no-coordinates", "file", "", "no node has usable coordinates")
        return out
    if use_geo:
        a = raw[anchor_id]
        if a[0] is None or a[1] is None:
            anchor_id = next(k for k, c in raw.items() if c[0] is not None and c[1] is not None)
            a = raw[anchor_id]
        assert a[0] is not None and a[1] is not None
        frame = LocalFrame(a[0], a[1])
        for nid, c in raw.items():
            if c[0] is None or c[1] is None or not (-90 <= c[0] <= 90):
                log.error("node-no-coordinates", f"node {nid}", "",
                          "node has no usable lat/lon and is skipped")
                continue
            out[nid] = frame.to_local(c[0], c[1])
    else:
        a = raw[anchor_id]
        if a[2] is None or a[3] is None:
            anchor_id = next(k for k, c in raw.items() if c[2] is not None and c[3] is not None)
            a = raw[anchor_id]
        ax, ay = a[2], a[3]
        assert ax is not None and ay is not None
        for nid, c in raw.items():
            if c[2] is None or c[3] is None:
                log.error("node-no-coordinates", f"node {nid}", "",
                          "node has no usable x/y and is skipped")
                continue
            out[nid] = (c[2] - ax, c[3] - ay)
    return out


# --- ways -------------------------------------------------------------------------------
def _read_ways(root: etree._Element, log: DefectLog) -> List[_Way]:
    ways: List[_Way] = []
    seen = set()
    for w in root.iter("way"):
        wid = w.get("id")
        if wid is None:
            log.error("way-no-id", "way ?", "", "a way has no id and is skipped")
            continue
        if wid in seen:
            log.error("duplicate-way", f"way {wid}", "", "way id is used twice; the second "
                      "way is skipped")
            continue
        seen.add(wid)
        tags: Dict[str, str] = {}
        for t in w.iter("tag"):
            k, v = t.get("k"), t.get("v")
            if k is None or v is None:
                continue
            canon = _CANONICAL_KEYS.get(k.lower()) or _KEY_ALIASES.get(k.lower())
            if canon and canon != k:
                log.warn("tag-spelling", f"way {wid}", "",
                         f"tag {k!r} is read as {canon!r}")
                k = canon
            tags[k] = v.strip()
        refs = [n.get("ref") for n in w.iter("nd") if n.get("ref") is not None]
        ways.append(_Way(wid, refs, tags))
    return ways


def _kind(way: _Way, log: DefectLog) -> Optional[str]:
    kind = way.tags.get("osmAG:type", "").lower()
    if kind in ("area", "passage"):
        return kind
    if kind:
        log.warn("unknown-type", way.element, way.name,
                 f"osmAG:type {kind!r} is neither area nor passage; the way is ignored")
        return None
    if "osmAG:from" in way.tags or "osmAG:to" in way.tags:
        log.warn("inferred-type", way.element, way.name,
                 "way has no osmAG:type but osmAG:from/to; it is read as a passage")
        return "passage"
    if "osmAG:areaType" in way.tags or way.tags.get("indoor") in _AREA_INDOOR:
        log.warn("inferred-type", way.element, way.name,
                 "way has no osmAG:type but area tags; it is read as an area")
        return "area"
    if any(k.startswith("osmAG:furniture") for k in way.tags):
        return None                       # furniture: not part of navigation
    log.warn("untyped-way", way.element, way.name,
             "way has no osmAG:type and is ignored")
    return None


def _points(way: _Way, xy: Dict[str, Tuple[float, float]], log: DefectLog
            ) -> List[Tuple[float, float]]:
    pts = []
    missing = [r for r in way.refs if r not in xy]
    if missing:
        log.warn("missing-node", way.element, way.name,
                 f"{len(missing)} referenced node(s) do not exist (e.g. {missing[0]}); "
                 "they are left out")
    for r in way.refs:
        if r in xy:
            pts.append(xy[r])
    return pts


def _first_level(text: Optional[str]) -> Optional[str]:
    if not text:
        return None
    return text.replace(",", ";").split(";")[0].strip() or None


def _build_area_drafts(ways: List[_Way], xy: Dict[str, Tuple[float, float]],
                       log: DefectLog) -> Dict[str, _AreaDraft]:
    drafts: Dict[str, _AreaDraft] = {}
    for way in ways:
        pts = _points(way, xy, log)
        if len(pts) >= 2 and pts[0] != pts[-1]:
            log.warn("unclosed-ring", way.element, way.name,
                     "area ring is not closed; it is closed from its last to its first node")
            pts.append(pts[0])
        if len(set(pts)) < 3:
            log.error("degenerate-area", way.element, way.name,
                      f"area has {len(set(pts))} distinct node(s), fewer than 3; skipped")
            continue
        poly = _valid_polygon(Polygon(pts), way, log)
        if poly is None:
            continue
        area_type = AreaType.parse(way.tags.get("osmAG:areaType"))
        if area_type is AreaType.UNKNOWN:
            given = way.tags.get("osmAG:areaType")
            area_type = AreaType.ROOM
            if given:
                log.warn("unknown-area-type", way.element, way.name,
                         f"osmAG:areaType {given!r} is unknown; read as room")
        drafts[way.id] = _AreaDraft(way, poly, area_type, _first_level(way.tags.get("level")),
                                    vertical_kind_of(way.tags))
    return drafts


def _valid_polygon(poly: Polygon, way: _Way, log: DefectLog) -> Optional[Polygon]:
    if poly.is_valid and poly.area > 1e-6:
        return poly
    why = explain_validity(poly) if not poly.is_valid else "zero area"
    fixed = poly.buffer(0)
    if isinstance(fixed, MultiPolygon):
        fixed = max(fixed.geoms, key=lambda g: g.area)
    if fixed.is_empty or fixed.area <= 1e-6 or not isinstance(fixed, Polygon):
        log.error("invalid-polygon", way.element, way.name,
                  f"area polygon is unusable ({why}); skipped")
        return None
    log.warn("invalid-polygon", way.element, way.name,
             f"area polygon was invalid ({why}); repaired, keeping "
             f"{fixed.area / poly.envelope.area:.0%} of its bounding box")
    return fixed


def _names(drafts: Dict[str, _AreaDraft]) -> Dict[str, List[str]]:
    out: Dict[str, List[str]] = defaultdict(list)
    for k, d in drafts.items():
        if d.way.name:
            out[d.way.name].append(k)
    return out


def _lookup_area(ref: str, drafts: Dict[str, _AreaDraft], names: Dict[str, List[str]],
                 level: Optional[str], near: Optional[Point] = None
                 ) -> Tuple[Optional[str], str]:
    """A reference (way id or name) to a draft id; the second value says how it resolved."""
    if ref in drafts:
        return ref, "id"
    named = list(names.get(ref, ()))
    if not named:
        return None, "dangling"
    if len(named) > 1 and level is not None:
        same = [k for k in named if drafts[k].level == level]
        named = same or named
    if len(named) > 1 and near is not None:
        named.sort(key=lambda k: drafts[k].polygon.distance(near))
    return named[0], "name" if len(named) == 1 else "ambiguous-name"


def _resolve_parents(drafts: Dict[str, _AreaDraft], log: DefectLog) -> None:
    names = _names(drafts)
    for d in drafts.values():
        ref = d.way.tags.get("osmAG:parent")
        if not ref:
            continue
        pid, how = _lookup_area(ref, drafts, names, d.level, d.polygon.representative_point())
        if pid is None or pid == d.way.id:
            log.warn("dangling-parent", d.way.element, d.way.name,
                     f"osmAG:parent {ref!r} names no other area; the area has no parent")
            continue
        if how == "ambiguous-name":
            log.warn("ambiguous-parent", d.way.element, d.way.name,
                     f"osmAG:parent {ref!r} names several areas; the nearest on its level "
                     f"(way {pid}) is used")
        d.parent = pid
    for d in drafts.values():                # break parent cycles
        seen, cur = {d.way.id}, d.parent
        while cur is not None:
            if cur in seen:
                log.warn("parent-cycle", d.way.element, d.way.name,
                         "the parent chain loops; this area's parent link is dropped")
                d.parent = None
                break
            seen.add(cur)
            cur = drafts[cur].parent


# --- passages ---------------------------------------------------------------------------
@dataclass
class _PassageDraft:
    way: _Way
    a: Tuple[float, float]
    b: Tuple[float, float]
    from_area: str
    to_area: str
    level: Optional[str]
    multi_level: bool


def _segment(way: _Way, xy: Dict[str, Tuple[float, float]], log: DefectLog
             ) -> Optional[Tuple[Tuple[float, float], Tuple[float, float]]]:
    pts = _points(way, xy, log)
    if not pts:
        log.error("passage-nodes", way.element, way.name,
                  "passage has no usable node; skipped")
        return None
    if len(pts) == 1:
        log.warn("passage-nodes", way.element, way.name,
                 "passage has a single node; it is read as a point door")
        return pts[0], pts[0]
    if len(pts) > 2:
        pair = max(((p, q) for i, p in enumerate(pts) for q in pts[i + 1:]),
                   key=lambda pq: math.dist(pq[0], pq[1]))
        log.warn("passage-nodes", way.element, way.name,
                 f"passage has {len(pts)} nodes; the segment between its two farthest "
                 "nodes is used")
        return pair
    return pts[0], pts[1]


def _leaf_drafts(drafts: Dict[str, _AreaDraft]) -> set:
    parents = {d.parent for d in drafts.values() if d.parent is not None}
    return {k for k in drafts if k not in parents}


def _nearest_leaves(mid: Point, candidates, drafts: Dict[str, _AreaDraft],
                    level: Optional[str]) -> List[str]:
    near = [(drafts[k].polygon.distance(mid), k) for k in sorted(candidates)
            if level is None or drafts[k].level in (level, None)
            or drafts[k].polygon.distance(mid) < 1e-3]
    near = [t for t in near if t[0] <= _ATTACH_TOLERANCE_M]
    return [k for _, k in sorted(near)]


def _build_passages(ways: List[_Way], xy: Dict[str, Tuple[float, float]],
                    drafts: Dict[str, _AreaDraft], log: DefectLog) -> List[_PassageDraft]:
    leaves = _leaf_drafts(drafts)
    names = _names(drafts)
    out: List[_PassageDraft] = []
    for way in ways:
        seg = _segment(way, xy, log)
        if seg is None:
            continue
        mid = Point((seg[0][0] + seg[1][0]) / 2, (seg[0][1] + seg[1][1]) / 2)
        level_tag = way.tags.get("level")
        level = _first_level(level_tag)
        multi = bool(level_tag and len(level_tag.replace(",", ";").split(";")) > 1)
        ends: List[Optional[str]] = []
        for side in ("osmAG:from", "osmAG:to"):
            ends.append(_passage_end(way, side, mid, drafts, names, leaves, level, log))
        if None in ends:
            ends = _infer_missing_ends(way, ends, mid, drafts, leaves, level, log)
        if ends[0] is None or ends[1] is None:
            log.error("passage-unattached", way.element, way.name,
                      "passage does not join two known areas; skipped")
            continue
        if ends[0] == ends[1]:
            log.error("passage-self", way.element, way.name,
                      f"passage joins area way {ends[0]} to itself; skipped")
            continue
        out.append(_PassageDraft(way, seg[0], seg[1], ends[0], ends[1], level, multi))
    return out


def _passage_end(way: _Way, side: str, mid: Point, drafts: Dict[str, _AreaDraft],
                 names: Dict[str, List[str]], leaves: set, level: Optional[str],
                 log: DefectLog) -> Optional[str]:
    ref = way.tags.get(side)
    if not ref:
        return None
    aid, how = _lookup_area(ref, drafts, names, level, mid)
    if aid is None:
        log.warn("dangling-ref", way.element, way.name,
                 f"{side} {ref!r} names no area")
        return None
    if how == "ambiguous-name":
        log.warn("ambiguous-ref", way.element, way.name,
                 f"{side} {ref!r} names several areas; the nearest (way {aid}) is used")
    if aid in leaves:
        return aid
    under = [k for k in leaves if _is_under(k, aid, drafts)]
    near = _nearest_leaves(mid, under, drafts, level)
    if not near:
        log.warn("non-leaf-ref", way.element, way.name,
                 f"{side} {ref!r} is a structure with no leaf area near the passage")
        return None
    log.warn("non-leaf-ref", way.element, way.name,
             f"{side} {ref!r} is a structure; the passage is attached to its leaf "
             f"{drafts[near[0]].way.name or near[0]!r}, which touches it")
    return near[0]


def _is_under(leaf: str, ancestor: str, drafts: Dict[str, _AreaDraft]) -> bool:
    cur = drafts[leaf].parent
    while cur is not None:
        if cur == ancestor:
            return True
        cur = drafts[cur].parent
    return False


def _infer_missing_ends(way: _Way, ends: List[Optional[str]], mid: Point,
                        drafts: Dict[str, _AreaDraft], leaves: set,
                        level: Optional[str], log: DefectLog) -> List[Optional[str]]:
    known = [e for e in ends if e is not None]
    near = [k for k in _nearest_leaves(mid, leaves, drafts, level) if k not in known]
    fill = iter(near)
    out: List[Optional[str]] = [e if e is not None else next(fill, "") or None
                                for e in ends]
    for side, before, after in zip(("osmAG:from", "osmAG:to"), ends, out):
        if before is None and after is not None:
            log.warn("inferred-ref", way.element, way.name,
                     f"{side} is missing or unusable; the area touching the passage "
                     f"({drafts[after].way.name or after!r}) is used")
    return out


# --- levels and final objects -----------------------------------------------------------
def _assign_levels(drafts: Dict[str, _AreaDraft], passages: List[_PassageDraft],
                   log: DefectLog) -> None:
    known = Counter(d.level for d in drafts.values() if d.level is not None)
    default = min(known, key=level_value) if known else "0"
    by_area: Dict[str, List[str]] = defaultdict(list)
    for p in passages:
        if p.level is not None:
            by_area[p.from_area].append(p.level)
            by_area[p.to_area].append(p.level)
    for d in drafts.values():
        if d.level is not None:
            continue
        level, why = None, ""
        cur = d.parent
        while cur is not None and level is None:
            level, why = drafts[cur].level, "its parent's"
            cur = drafts[cur].parent
        if level is None and by_area.get(d.way.id):
            level = Counter(by_area[d.way.id]).most_common(1)[0][0]
            why = "its passages'"
        if level is None:
            level, why = default, "the map's lowest"
        d.level = level
        if known:
            log.warn("missing-level", d.way.element, d.way.name,
                     f"area has no level tag; {why} level {level} is used")


def _side_levels(p: _PassageDraft, drafts: Dict[str, _AreaDraft]) -> Tuple[str, str]:
    fa, ta = drafts[p.from_area], drafts[p.to_area]
    fl, tl = fa.level or "0", ta.level or "0"
    if p.level is None or p.multi_level:
        return fl, tl
    vf = fa.vertical is not VerticalKind.NONE
    vt = ta.vertical is not VerticalKind.NONE
    if fl != tl and vf and vt:
        return fl, tl                  # osmAG standard: one elevator area per floor
    return p.level, p.level            # a door on its tagged floor (paper style included)


def _finish_passages(passages: List[_PassageDraft], drafts: Dict[str, _AreaDraft],
                     log: DefectLog) -> Dict[str, Passage]:
    out: Dict[str, Passage] = {}
    for p in passages:
        fl, tl = _side_levels(p, drafts)
        if p.level is None:
            log.warn("missing-level", p.way.element, p.way.name,
                     f"passage has no level tag; its areas' levels ({fl}, {tl}) are used")
        ptype_text = p.way.tags.get("osmAG:passage_type")
        ptype = PassageType.parse(ptype_text) if ptype_text else PassageType.UNKNOWN
        out[p.way.id] = Passage(p.way.id, p.way.name, p.from_area, p.to_area, p.a, p.b,
                                fl, tl, ptype, dict(p.way.tags))
    return out


def _finish_areas(drafts: Dict[str, _AreaDraft], passages: Dict[str, Passage],
                  log: DefectLog) -> Dict[str, Area]:
    levels: Dict[str, set] = defaultdict(set)
    for p in passages.values():
        levels[p.from_area].add(p.from_level)
        levels[p.to_area].add(p.to_level)
    out: Dict[str, Area] = {}
    for aid, d in drafts.items():
        vertical = d.vertical
        served = levels.get(aid, set()) | {d.level}
        if len(served) > 1 and vertical is VerticalKind.NONE:
            vertical = VerticalKind.OTHER
            log.warn("multi-level-area", d.way.element, d.way.name,
                     f"area has passages on levels {sorted(served, key=_level_key)} but is "
                     "tagged neither elevator nor stairs; it is treated as a floor link")
        out[aid] = Area(aid, d.way.name, d.area_type, d.level or "0", d.polygon, d.parent,
                        dict(d.way.tags), vertical)
    return out


def _level_key(level: Optional[str]) -> float:
    return level_value(level or "0")


def _report_duplicates(areas: Dict[str, Area], passages: Dict[str, Passage],
                       log: DefectLog) -> None:
    kinds: Tuple[Tuple[str, Mapping[str, Any], Callable[[Any], str]], ...] = (
        ("area", areas, lambda a: a.level), ("passage", passages, lambda p: p.from_level))
    for what, items, level_of in kinds:
        groups: Dict[Tuple[str, str], List[str]] = defaultdict(list)
        for k, v in items.items():
            if v.name:
                groups[(v.name, level_of(v))].append(k)
        for (name, level), ids in groups.items():
            if len(ids) > 1:
                for k in ids:
                    log.warn("duplicate-name", f"way {k}", name,
                             f"{len(ids)} {what}s on level {level} are named {name!r} "
                             f"(ways {', '.join(sorted(ids))}); use the way id to pick one")
