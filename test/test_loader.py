"""Parsing osmAG: the shared public maps, hand-made quirks, generated buildings."""
import glob

import numpy as np
import pytest
from conftest import PAPER_MAP, SHARED, build_xml, osm, rect, shared

from shapely.geometry import Point

from osmag_copilot import AreaType, MapLoadError, PassageType, VerticalKind, load, parse
from osmag_copilot.errors import UnknownNameError

PUBLIC_MAPS = sorted(glob.glob(str(SHARED / "maps" / "*.osm")))


@pytest.mark.parametrize("path", PUBLIC_MAPS + [str(PAPER_MAP)],
                         ids=lambda p: p.split("/")[-1][:40])
def test_every_shared_map_loads_or_says_why(path):
    shared(PAPER_MAP)
    try:
        m = load(path)
    except MapLoadError as err:
        assert err.defects, "a map that cannot be used must say why"
        assert any(d.code == "xml-malformed" for d in err.defects) or \
            all(d.element for d in err.defects)
        return
    assert m.leaf_ids
    for d in m.defects:
        assert d.code and d.element and d.message.endswith(("", "."))
    for p in m.passages.values():
        assert p.from_area in m.areas and p.to_area in m.areas and p.from_area != p.to_area


def test_truncated_file_is_reported_not_raised_through():
    path = shared(SHARED / "maps" / "STAR-Center__osmAG__test1.osm")
    with pytest.raises(MapLoadError, match="no navigable area") as info:
        load(path)
    assert any(d.code == "xml-malformed" for d in info.value.defects)


def test_paper_building_model(paper_map):
    m = paper_map
    assert len(m.areas) == 150 and len(m.passages) == 186
    assert m.levels == ["1", "2"]
    # structures with children are not leaves; the empty building outline is not either
    assert len(m.leaf_ids) == 142
    lab = m.resolve_area("E1c-F1-08")
    assert m.areas[lab].occupant == "robotics training lab"
    assert m.areas[m.areas[lab].parent].name == "E1c-F1"
    assert m.areas[m.resolve_area("E1-P1")].vertical is VerticalKind.ELEVATOR
    assert m.levels_of(m.resolve_area("E1-P1")) == ["1", "2"]
    kinds = {p.passage_type for p in m.passages.values()}
    assert {PassageType.HANDLE, PassageType.AUTOMATIC, PassageType.SLIDING} <= kinds
    assert m.areas[m.resolve_area("outside")].area_type is AreaType.OUTSIDE


def test_paper_duplicates_are_reported_and_need_a_way_id(paper_map):
    m = paper_map
    dups = [d for d in m.defects if d.code == "duplicate-name"]
    assert {d.name for d in dups} >= {"E1a-F2-PF2"}
    with pytest.raises(UnknownNameError, match="2 areas are named") as info:
        m.resolve_area("E1a-F2-PF2")
    assert all(c.startswith("way") for c in info.value.candidates)
    for c in info.value.candidates:
        assert m.areas[m.resolve_area(c)].name == "E1a-F2-PF2"


def test_utm_and_latlon_versions_agree():
    a = load(shared(PAPER_MAP))
    b = load(shared(SHARED / "maps" / ("xiexiexiaoxiexie__Intelligent-LiDAR-Navigation-LLM-"
                                       "as-Copilot__2F_ShanghaiTech_merge_utm.osm")))
    pa, pb = a.areas[a.resolve_area("E1c-F1-08")], b.areas[b.resolve_area("E1c-F1-08")]
    # the UTM file rounds to cm and carries UTM's scale factor (~0.9996): agree to 0.1 %
    assert pb.polygon.area == pytest.approx(pa.polygon.area, rel=2e-3)
    ca, cb = pa.polygon.centroid, pb.polygon.centroid
    assert (ca.x ** 2 + ca.y ** 2) ** 0.5 == pytest.approx((cb.x ** 2 + cb.y ** 2) ** 0.5,
                                                           rel=1e-3)


def test_names_resolve_unique_name_level_and_room_numbers(paper_map):
    m = paper_map
    a1 = m.resolve_area("E1d-F1-04@1")
    assert m.areas[a1].name == "E1d-F1-04"
    number = m.areas[m.resolve_area("E1d-F1-04")].room_number
    assert number
    for spelling in (number, number.replace("-", ""), number.lower().replace("-", " ")):
        assert m.resolve_area(spelling) == a1
    with pytest.raises(UnknownNameError, match="no area"):
        m.resolve_area("E9-nowhere")


TWO_ROOMS = [("A", rect(0, 0, 4, 4), {}), ("B", rect(4, 0, 8, 4), {})]


def test_quirks_unclosed_ring_lowercase_tags_missing_level():
    xml = build_xml([("A", rect(0, 0, 4, 4), {}), ("B", rect(4, 0, 8, 4), {})],
                    [("d", (4, 1), (4, 2), "A", "B", {})], close=False)
    xml = xml.replace("osmAG:areaType", "osmag:areatype", 1)
    xml = xml.replace("<tag k='level' v='1'/>", "", 1)
    m = parse(xml)
    codes = [d.code for d in m.defects]
    assert codes.count("unclosed-ring") == 2
    assert "tag-spelling" in codes and "missing-level" in codes
    assert len(m.leaf_ids) == 2 and len(m.passages) == 1
    assert all(a.level == "1" for a in m.areas.values())


@pytest.mark.parametrize("nodes, code, kept", [
    (0, "passage-nodes", 0), (1, "passage-nodes", 1), (3, "passage-nodes", 1)])
def test_passages_with_0_1_3_nodes(nodes, code, kept):
    pts = [(4, 1), (4, 2), (4, 1.5)][:nodes]
    xml = build_xml(TWO_ROOMS, [])
    extra = "".join(f"<node id='{900 + i}' x='{x}' y='{y}'/>" for i, (x, y) in enumerate(pts))
    refs = "".join(f"<nd ref='{900 + i}'/>" for i in range(nodes))
    way = (f"<way id='999'>{refs}<tag k='osmAG:type' v='passage'/><tag k='name' v='p'/>"
           "<tag k='osmAG:from' v='A'/><tag k='osmAG:to' v='B'/><tag k='level' v='1'/></way>")
    m = parse(xml.replace("</osm>", extra + way + "</osm>"))
    assert len(m.passages) == kept
    assert any(d.code == code and d.element == "way 999" for d in m.defects)
    if nodes == 3:
        p = m.passages["999"]
        assert p.width == pytest.approx(1.0)


def test_references_by_id_by_name_and_dangling():
    xml = build_xml(TWO_ROOMS + [("C", rect(8, 0, 12, 4), {})],
                    [("ab", (4, 1), (4, 2), "A", "B", {}),
                     ("bc", (8, 1), (8, 2), "B", "nowhere", {})])
    m = parse(xml)
    b_id = m.resolve_area("B")
    xml2 = xml.replace("v='A'/><tag k='osmAG:to' v='B'", f"v='A'/><tag k='osmAG:to' v='{b_id}'")
    m2 = parse(xml2)
    ab = m2.passages[m2.resolve_passage("ab")]
    assert ab.to_area == b_id
    bc = m.passages[m.resolve_passage("bc")]
    assert {m.areas[bc.from_area].name, m.areas[bc.to_area].name} == {"B", "C"}
    assert any(d.code == "dangling-ref" for d in m.defects)
    assert any(d.code == "inferred-ref" for d in m.defects)


def test_passage_to_a_structure_attaches_to_the_touching_leaf():
    xml = build_xml(TWO_ROOMS + [("S", rect(4, 0, 12, 4), {"osmAG:areaType": "structure"}),
                                 ("C", rect(4, 0, 8, 4), {"osmAG:parent": "S"}),
                                 ("D", rect(8, 0, 12, 4), {"osmAG:parent": "S"})],
                    [("ad", (8, 1), (8, 2), "B", "S", {})])
    m = parse(xml)
    p = m.passages[m.resolve_passage("ad")]
    assert m.areas[p.to_area].name in ("C", "D")
    assert any(d.code == "non-leaf-ref" for d in m.defects)


def test_nothing_navigable_is_an_error():
    with pytest.raises(MapLoadError, match="no navigable"):
        parse(osm({1: (0.0, 0.0), 2: (0.0, 0.001)}, [(5, [1, 2], {"highway": "path"})]))
    with pytest.raises(MapLoadError):
        parse(b"<osm><node id='1'")


def test_self_intersecting_polygon_is_repaired():
    bow = [(0, 0), (4, 4), (4, 0), (0, 4)]
    m = parse(build_xml([("bow", bow, {}), ("B", rect(4, 0, 8, 4), {})], []))
    assert any(d.code == "invalid-polygon" for d in m.defects)
    assert m.areas[m.resolve_area("bow")].polygon.is_valid


def test_standard_and_paper_style_floor_links():
    areas = [("C1", rect(0, 0, 10, 3), {}), ("C2", rect(0, 0, 10, 3), {"level": "2"}),
             ("E1", rect(0, 3, 2, 5), {"osmAG:area_usage": "elevator"}),
             ("E2", rect(0, 3, 2, 5), {"osmAG:area_usage": "elevator", "level": "2"}),
             ("L", rect(5, 3, 7, 5), {"osmAG:area_usage": "elevator"})]
    passages = [("c1e1", (0.5, 3), (1.5, 3), "C1", "E1", {}),
                ("c2e2", (0.5, 3), (1.5, 3), "C2", "E2", {"level": "2"}),
                ("e1e2", (0.5, 4), (1.5, 4), "E1", "E2", {"level": "1;2"}),
                ("c1l", (5.5, 3), (6.5, 3), "C1", "L", {}),
                ("c2l", (5.5, 3), (6.5, 3), "C2", "L", {"level": "2"})]
    m = parse(build_xml(areas, passages))
    link = m.passages[m.resolve_passage("e1e2")]
    assert link.inter_floor and (link.from_level, link.to_level) == ("1", "2")
    c2l = m.passages[m.resolve_passage("c2l")]
    assert not c2l.inter_floor and c2l.from_level == "2"
    assert m.levels_of(m.resolve_area("L")) == ["1", "2"]


def test_point_in_area_is_the_polygon_covering_it(paper_map):
    """The prepared, bounds-checked point test agrees with ``polygon.covers``, boundary
    points and points outside every bounding box included."""
    rng = np.random.default_rng(6)
    for aid in list(paper_map.areas)[:60]:
        area = paper_map.areas[aid]
        x0, y0, x1, y1 = area.polygon.bounds
        pts = list(zip(rng.uniform(x0 - 2, x1 + 2, 40), rng.uniform(y0 - 2, y1 + 2, 40)))
        pts += list(area.polygon.exterior.coords)[:10]
        for x, y in pts:
            assert area.contains_xy(x, y) == area.polygon.covers(Point(x, y))
    assert not paper_map.areas[aid].contains_xy(float("nan"), 0.0)
