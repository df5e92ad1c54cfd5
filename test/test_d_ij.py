"""d_ij on known geometry, narrow spots, unreachable pairs, and the cache."""
import json
import math
import os

import numpy as np
import pytest
from shapely.geometry import Polygon

from osmag_copilot.planning.d_ij import DijConfig, in_area_distances, point_distances
from osmag_copilot.planning.distance_table import (cache_path, compute_table, load_or_compute,
                                                   read_table)
from osmag_copilot.errors import CacheError

L_ROOM = Polygon([(0, 0), (10, 0), (10, 2), (2, 2), (2, 10), (0, 10)])


def wrap_length(p, q, corner, r):
    """Shortest path from p to q around a disc (corner, r) that lies on the short-way
    side between them, so the path sweeps the long way round."""
    def tangent(pt):
        d = math.dist(pt, corner)
        return math.sqrt(d * d - r * r), math.atan2(pt[1] - corner[1], pt[0] - corner[0]), \
            math.acos(r / d)
    t1, a1, b1 = tangent(p)
    t2, a2, b2 = tangent(q)
    short = abs((a2 - a1 + math.pi) % (2 * math.pi) - math.pi)
    return t1 + t2 + r * max(0.0, 2 * math.pi - short - b1 - b2)


def test_l_shaped_room_matches_the_exact_geodesic():
    r = 0.2
    res = in_area_distances(L_ROOM, [(10, 1), (1, 10)], DijConfig(clearance=r))
    # legs from the door midpoints on the walls into the eroded room, then around (2, 2)
    exact = 2 * r + wrap_length((9.8, 1.0), (1.0, 9.8), (2.0, 2.0), r)
    assert res.lengths[0, 1] == pytest.approx(exact, rel=2e-3)
    assert res.clearance[0, 1] == r


def test_u_shaped_corridor_goes_around_the_inner_wall():
    u = Polygon([(0, 0), (12, 0), (12, 8), (0, 8), (0, 6), (10, 6), (10, 2), (0, 2)])
    res = in_area_distances(u, [(0, 1), (0, 7)], DijConfig(clearance=0.0 + 0.01))
    # along the bottom to x=10, round both corners, back along the top: ~10+4+10
    assert 23.5 < res.lengths[0, 1] < 24.5
    straight = math.dist((0, 1), (0, 7))
    assert res.lengths[0, 1] > 3 * straight


def test_convex_room_is_straight_line_plus_legs():
    room = Polygon([(0, 0), (6, 0), (6, 4), (0, 4)])
    res = in_area_distances(room, [(0, 2), (6, 2), (3, 2)], DijConfig(clearance=0.2))
    assert res.lengths[0, 1] == pytest.approx(6.0)
    assert res.lengths[0, 2] == pytest.approx(3.0)
    assert np.allclose(res.lengths, res.lengths.T)


def test_narrow_spot_falls_back_to_less_clearance():
    # two rooms joined by a 0.3 m neck: a 0.2 m clearance cannot pass it, 0.1 m can
    neck = Polygon([(0, 0), (4, 0), (4, 1.85), (5, 1.85), (5, 0), (9, 0), (9, 4), (5, 4),
                    (5, 2.15), (4, 2.15), (4, 4), (0, 4)])
    res = in_area_distances(neck, [(0, 2), (9, 2)], DijConfig(clearance=0.2))
    assert math.isfinite(res.lengths[0, 1])
    assert res.clearance[0, 1] < 0.2
    assert res.lengths[0, 1] == pytest.approx(9.0, abs=0.05)


def test_unreachable_pairs_are_inf():
    two = Polygon([(0, 0), (2, 0), (2, 2), (4, 2), (4, 4), (2, 4), (2, 2), (0, 2)])
    res = in_area_distances(two.buffer(0) if two.is_valid else Polygon(
        [(0, 0), (2, 0), (2, 2), (0, 2)]), [(0, 1), (1, 0)], DijConfig())
    assert math.isfinite(res.lengths[0, 1])
    bow = Polygon([(0, 0), (2, 0), (2, 2.0), (2.0, 2.0), (4, 2), (4, 4), (2, 4), (2, 2.001),
                   (0, 2)])
    res = in_area_distances(bow, [(0, 1), (4, 3)], DijConfig(clearance=0.2))
    assert not math.isfinite(res.lengths[0, 1])


def test_point_distances_from_a_robot_position():
    d = point_distances(L_ROOM, (1, 1), [(10, 1), (1, 10)], DijConfig(clearance=0.2))
    assert d[0] == pytest.approx(9.0, abs=0.01) and d[1] == pytest.approx(9.0, abs=0.01)


def test_grid_method_is_close_but_not_exact():
    res_v = in_area_distances(L_ROOM, [(10, 1), (1, 10)], DijConfig())
    res_g = in_area_distances(L_ROOM, [(10, 1), (1, 10)], DijConfig(method="grid"))
    err = res_g.lengths[0, 1] / res_v.lengths[0, 1] - 1
    assert 0 <= err < 0.085        # the 8-connected metric overestimates, up to 8.2 %


def test_cache_round_trip_stale_and_damaged(demo_map, tmp_path):
    cfg = DijConfig()
    table = load_or_compute(demo_map, cfg, cache_dir=tmp_path)
    path = cache_path(demo_map, cfg, tmp_path)
    assert path.exists()
    assert [p for p in os.listdir(tmp_path) if p.endswith(".tmp")] == []
    again = read_table(path, demo_map, cfg)
    for aid, d in table.areas.items():
        assert d.keys == again.areas[aid].keys
        assert np.allclose(d.lengths, again.areas[aid].lengths, atol=1e-5)
    with pytest.raises(CacheError, match="another map"):
        read_table(path, demo_map, DijConfig(clearance=0.3))
    path.write_text("{ torn")
    with pytest.raises(CacheError, match="unreadable"):
        read_table(path, demo_map, cfg)
    fixed = load_or_compute(demo_map, cfg, cache_dir=tmp_path)   # recomputes, rewrites
    assert json.loads(path.read_text())["map_hash"] == demo_map.content_hash
    assert fixed.areas.keys() == table.areas.keys()


def test_paper_building_has_no_unreachable_pair(paper_map):
    table = compute_table(paper_map)
    assert table.unreachable() == {}
    corridor = table.areas[paper_map.resolve_area("E1-F1-COR-01")]
    assert len(corridor.keys) > 10
    assert np.all(corridor.lengths[np.isfinite(corridor.lengths)] >= 0)


def test_outside_d_ij_goes_round_the_building_it_encloses():
    """osmAG outside polygons often enclose the building: d_ij must not cut through it."""
    from conftest import build_xml, rect
    from osmag_copilot import parse
    from osmag_copilot.planning.distance_table import compute_area
    m = parse(build_xml([("outside", rect(0, 0, 30, 20), {"osmAG:areaType": "outside"}),
                         ("hall", rect(5, 5, 25, 15), {})],
                        [("west", (5, 9), (5, 11), "hall", "outside", {}),
                         ("east", (25, 9), (25, 11), "hall", "outside", {})]))
    d = compute_area(m, m.resolve_area("outside"), DijConfig())
    w, e = d.keys.index(m.resolve_passage("west")), d.keys.index(m.resolve_passage("east"))
    assert 29.0 < d.lengths[w, e] < 34.0           # round: 5 + 20 + 5 m, not 20 through
    assert np.isfinite(d.lengths).all()            # the anchor too (snapped outdoors)


def _random_points(poly, n, rng):
    from shapely.geometry import Point
    minx, miny, maxx, maxy = poly.bounds
    out = []
    while len(out) < n:
        x, y = rng.uniform(minx, maxx), rng.uniform(miny, maxy)
        if poly.contains(Point(x, y)) or len(out) % 4 == 3:   # some just outside/at walls
            out.append((x, y))
    return out


NECK = Polygon([(0, 0), (4, 0), (4, 1.8), (5, 1.8), (5, 0), (9, 0), (9, 4), (5, 4),
                (5, 2.2), (4, 2.2), (4, 4), (0, 4)])


@pytest.mark.parametrize("poly,targets", [
    (L_ROOM, [(10, 1), (1, 10), (1, 0)]),                     # reflex corner
    (Polygon([(0, 0), (6, 0), (6, 4), (0, 4)]), [(0, 2), (6, 2)]),   # convex
    (NECK, [(0, 2), (9, 2), (4.5, 4)]),                       # a neck: the ladder's rungs
])
@pytest.mark.parametrize("python_search", [True, False])
def test_point_solver_gives_point_distances_values_to_the_bit(poly, targets, python_search,
                                                              monkeypatch):
    """Both of the solver's searches (Python floats on small graphs, scipy's on large)
    give point_distances' values to the bit."""
    from osmag_copilot.planning import d_ij
    from osmag_copilot.planning.d_ij import PointSolver
    monkeypatch.setattr(d_ij, "_SMALL_GRAPH_EDGES", 10 ** 9 if python_search else -1)
    rng = np.random.default_rng(3)
    solver = PointSolver(poly, targets, DijConfig(clearance=0.25))
    for p in _random_points(poly, 25, rng):
        want = point_distances(poly, p, targets, DijConfig(clearance=0.25))
        got = solver.distances(p)
        assert np.array_equal(np.isfinite(want), np.isfinite(got))
        assert np.array_equal(want[np.isfinite(want)], got[np.isfinite(got)]), (p, want, got)


@pytest.mark.parametrize("python_search", [True, False])
def test_point_solver_on_the_paper_buildings_largest_areas(paper_map, python_search,
                                                           monkeypatch):
    from osmag_copilot.planning import d_ij
    from osmag_copilot.planning.d_ij import PointSolver
    from osmag_copilot.planning.distance_table import area_points
    monkeypatch.setattr(d_ij, "_SMALL_GRAPH_EDGES", 10 ** 9 if python_search else -1)
    rng = np.random.default_rng(5)
    leaves = sorted((paper_map.areas[i] for i in paper_map.leaf_ids
                     if paper_map.areas[i].polygon.area < 5000
                     and len(paper_map.passages_of(i)) >= 3),
                    key=lambda a: -len(a.polygon.exterior.coords))[:3]
    assert leaves
    for a in leaves:
        pts = area_points(paper_map, a.id)[1]
        solver = PointSolver(a.polygon, pts)
        for p in _random_points(a.polygon, 6, rng):
            assert np.array_equal(solver.distances(p), point_distances(a.polygon, p, pts))


def test_sight_lines_from_a_point_are_shapely_s(demo_map):
    """The vectorised sight lines of a new point (walls crossed or cleared beyond
    rounding, shapely for the rest) name the same nodes with the same lengths as
    shapely's test of every segment: on every rung of the demo building's areas, from
    random points, from the nodes themselves and from points on the walls."""
    from osmag_copilot.planning import d_ij
    from osmag_copilot.planning.distance_table import area_points
    rng = np.random.default_rng(11)
    checked = 0
    for aid in demo_map.leaf_ids:
        pts = area_points(demo_map, aid)[1]
        if not pts:
            continue
        solver = d_ij.PointSolver(demo_map.areas[aid].polygon, pts)
        for c in solver.config.ladder():
            rung = solver._rung(c)
            if rung is None or rung.convex:
                continue
            x0, y0, x1, y1 = rung.free.bounds
            sources = [(rng.uniform(x0, x1), rng.uniform(y0, y1)) for _ in range(20)]
            sources += [tuple(n) for n in rung.nodes[:8]]
            sources += [tuple(xy) for xy in rung.walls[:8, :2]]
            for src in sources:
                (sx, sy), _leg = rung._snap_source(src)
                _rows, cols, vals = d_ij._sight_lines(rung.inside, [(sx, sy), *rung.nodes],
                                                      only=0)
                assert d_ij._sight_lines_from(rung.inside, rung.walls, (sx, sy), rung.nodes,
                                              rung.node_xy) == (cols, vals), (aid, src)
                checked += 1
    assert checked > 100


def test_polygon_mask_is_skimage_polygon_cell_for_cell():
    """Row-wise crossing counts with skimage's own test near crossings and vertices: the
    same cells as skimage.draw.polygon, on random, rounded and degenerate outlines."""
    from skimage.draw import polygon as draw_polygon
    from osmag_copilot.planning.d_ij import polygon_mask
    rng = np.random.default_rng(0)
    for trial in range(300):
        n = int(rng.integers(3, 30))
        ang = np.sort(rng.uniform(0, 2 * np.pi, n))
        rad = rng.uniform(3, 50, n)
        cx, cy = rng.uniform(-10, 90, 2)
        r, c = cy + rad * np.sin(ang), cx + rad * np.cos(ang)
        if trial % 3 == 0:
            r, c = np.round(r), np.round(c)            # vertices and edges on cell centres
        elif trial % 3 == 1:
            r = np.round(r * 2) / 2                    # horizontal edges on rows
        shape = (80, 90)
        want = np.zeros(shape, dtype=bool)
        rr, cc = draw_polygon(r, c, shape)
        want[rr, cc] = True
        assert np.array_equal(polygon_mask(r, c, shape), want), trial


def test_outdoor_grid_distances_unchanged_by_the_fast_fill(paper_map, monkeypatch):
    """The outdoor area's grid d_ij with skimage's fill and with polygon_mask."""
    from skimage.draw import polygon as draw_polygon
    from osmag_copilot.map.area import AreaType
    from osmag_copilot.planning import d_ij
    from osmag_copilot.planning.distance_table import compute_area
    out = [a for a in paper_map.leaf_ids if paper_map.areas[a].area_type is AreaType.OUTSIDE]
    assert out
    fast = compute_area(paper_map, out[0], DijConfig())

    def skimage_mask(r, c, shape):
        m = np.zeros(shape, dtype=bool)
        rr, cc = draw_polygon(r, c, shape)
        m[rr, cc] = True
        return m
    monkeypatch.setattr(d_ij, "polygon_mask", skimage_mask)
    slow = compute_area(paper_map, out[0], DijConfig())
    assert np.array_equal(fast.lengths, slow.lengths)
