"""Write osmAG XML from metric geometry (used by the building and campus generators)."""
from __future__ import annotations

from typing import Dict, List, Mapping, Optional, Protocol, Sequence, Tuple

from lxml import etree

from .projection import LocalFrame

Point2 = Tuple[float, float]


class WaySink(Protocol):
    """What writes areas and passages: an :class:`OsmAgWriter` or a wrapper of one."""

    def area(self, ring: Sequence[Point2], tags: Mapping[str, str]) -> int: ...

    def passage(self, a: Point2, b: Point2, tags: Mapping[str, str]) -> int: ...


class OsmAgWriter:
    """Collects nodes and ways in a local metric frame; writes WGS84 lat/lon."""

    def __init__(self, frame: LocalFrame) -> None:
        self.frame = frame
        self._nodes: Dict[Point2, int] = {}
        self._node_list: List[Tuple[int, Point2, Mapping[str, str]]] = []
        self._ways: List[Tuple[int, List[int], Mapping[str, str]]] = []
        self._next = -1
        self._passage_names: Dict[str, int] = {}
        self.node((0.0, 0.0), {"name": "root"})

    def _id(self) -> int:
        i = self._next
        self._next -= 1
        return i

    def node(self, xy: Point2, tags: Optional[Mapping[str, str]] = None) -> int:
        key = (round(xy[0], 4), round(xy[1], 4))
        if key in self._nodes and not tags:
            return self._nodes[key]
        nid = self._id()
        self._nodes.setdefault(key, nid)
        self._node_list.append((nid, key, dict(tags or {})))
        return nid

    def area(self, ring: Sequence[Point2], tags: Mapping[str, str]) -> int:
        refs = [self.node(p) for p in ring]
        refs.append(refs[0])
        wid = self._id()
        self._ways.append((wid, refs, {"osmAG:type": "area", **tags}))
        return wid

    def passage(self, a: Point2, b: Point2, tags: Mapping[str, str]) -> int:
        """Add a passage; a second door between the same areas gets the suffix _2, _3 ..."""
        tags = dict(tags)
        name = tags.get("name")
        if name:
            seen = self._passage_names.get(name, 0) + 1
            self._passage_names[name] = seen
            if seen > 1:
                tags["name"] = f"{name}_{seen}"
        wid = self._id()
        self._ways.append((wid, [self.node(a), self.node(b)], {"osmAG:type": "passage", **tags}))
        return wid

    def to_bytes(self) -> bytes:
        root = etree.Element("osm", version="0.6", generator="osmag_copilot")
        for nid, (x, y), tags in self._node_list:
            lat, lon = self.frame.to_wgs84(x, y)
            el = etree.SubElement(root, "node", id=str(nid), visible="true",
                                  lat=f"{lat:.11f}", lon=f"{lon:.11f}")
            for k, v in tags.items():
                etree.SubElement(el, "tag", k=k, v=v)
        for wid, refs, tags in self._ways:
            el = etree.SubElement(root, "way", id=str(wid), visible="true")
            for r in refs:
                etree.SubElement(el, "nd", ref=str(r))
            for k in sorted(tags):
                etree.SubElement(el, "tag", k=k, v=str(tags[k]))
        return etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8")
