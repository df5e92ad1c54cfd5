"""The passage planner: routes, constraints, no-path reasons, floors, optimality."""
import heapq
import math
import random
from dataclasses import replace

import pytest

from osmag_copilot.map.area import VerticalKind
from osmag_copilot.map.elevation import DEFAULT_FLOOR_HEIGHT, floor_change
from osmag_copilot.planning.d_ij import DijConfig
from osmag_copilot.planning.distance_table import ANCHOR
from osmag_copilot.planning.passage_graph import GraphConfig
from osmag_copilot.planning.passage_planner import PassagePlanner, PlanRequest


def plan(planner, start, goal, **kw):
    m = planner.map
    return planner.plan(PlanRequest(goal_area=m.resolve_area(goal),
                                    start_area=m.resolve_area(start), **kw))


def names(planner, res):
    return [planner.map.display(a) for a in res.areas]


def test_route_across_a_floor(demo_planner):
    res = plan(demo_planner, "SBa-F1-02", "SBc-F1-07")
    assert res.found
    n = names(demo_planner, res)
    assert n[0] == "SBa-F1-02" and n[-1] == "SBc-F1-07"
    assert n[1:-1] == ["SBa-F1-COR", "SBb-F1-COR", "SBc-F1-COR"]
    m = demo_planner.map
    straight = math.dist(m.areas[res.areas[0]].anchor(), m.areas[res.areas[-1]].anchor())
    assert straight < res.length_m < 1.5 * straight
    assert len(res.waypoints) == len(res.passages) + 1
    first = res.waypoints[0]                 # leaving a north room: face south
    assert first.passage == res.passages[0]
    assert math.sin(first.yaw) == pytest.approx(-1.0, abs=1e-6)
    assert res.waypoints[-1].passage is None


def test_areas_to_avoid_force_a_detour_outside(demo_planner):
    m = demo_planner.map
    base = plan(demo_planner, "SBa-F1-02", "SBc-F1-07")
    res = plan(demo_planner, "SBa-F1-02", "SBc-F1-07",
               avoid=frozenset([m.resolve_area("SBb-F1-COR")]))
    assert res.found and "SBb-F1-COR" not in names(demo_planner, res)
    assert "SB-STA-F2" in names(demo_planner, res)        # over floor 2 by the stairs
    res = plan(demo_planner, "SBa-F1-02", "SBc-F1-07", no_stairs=True,
               avoid=frozenset([m.resolve_area("SBb-F1-COR")]))
    assert "outside" in names(demo_planner, res)
    assert res.length_m > base.length_m


def test_soft_avoid_adds_d_soft_or_detours(demo_planner):
    m = demo_planner.map
    b = frozenset([m.resolve_area("SBb-F1-COR")])
    base = plan(demo_planner, "SBa-F1-02", "SBc-F1-07")
    soft = plan(demo_planner, "SBa-F1-02", "SBc-F1-07", soft_avoid=b)
    assert soft.areas == base.areas
    assert soft.cost == pytest.approx(base.cost + 10.0)
    far = plan(demo_planner, "SBa-F1-02", "SBc-F1-07", soft_avoid=b, d_soft=1000.0)
    assert "SBb-F1-COR" not in names(demo_planner, far)


def test_infeasible_passage_is_not_used(demo_planner):
    m = demo_planner.map
    door = m.resolve_passage("SBa-F1-COR_to_SBb-F1-COR")
    res = plan(demo_planner, "SBa-F1-02", "SBc-F1-07", infeasible=frozenset([door]))
    assert res.found and door not in res.passages


def test_passage_costs_choose_the_other_door(demo_planner):
    m = demo_planner.map
    lab = m.areas[m.resolve_area("SBc-F1-02")]
    doors = sorted(m.passages_of(lab.id), key=lambda p: m.passages[p].midpoint[0])
    res = plan(demo_planner, "SBc-F1-02", "SBc-F1-07")
    assert res.passages[0] == doors[1]                   # the east door is nearer
    res = plan(demo_planner, "SBc-F1-02", "SBc-F1-07", passage_costs={doors[1]: 100.0})
    assert res.passages[0] == doors[0]


@pytest.mark.parametrize("kind", ["goal-avoided", "avoid", "infeasible", "stairs", "together",
                                  "avoid-with-a-door-closed"])
def test_no_path_names_the_constraint(kind, demo_planner, paper_planner):
    dm = demo_planner.map
    if kind == "goal-avoided":
        res = plan(demo_planner, "SBa-F1-02", "SBc-F1-07",
                   avoid=frozenset([dm.resolve_area("SBc-F1-07")]))
        assert "is in the areas to avoid" in res.reason
    elif kind == "avoid":
        res = plan(demo_planner, "SBa-F1-02", "SBc-F1-07",
                   avoid=frozenset([dm.resolve_area("SBa-F1-COR")]))
        assert "areas to avoid" in res.reason and "SBa-F1-COR" in res.reason
    elif kind == "infeasible":
        door = dm.passages_of(dm.resolve_area("SBa-F1-02"))
        res = plan(demo_planner, "SBa-F1-02", "SBc-F1-07", infeasible=frozenset(door))
        assert "closed or infeasible passages" in res.reason
    elif kind == "stairs":
        res = plan(paper_planner, "E1c-F1-08", "E1c-F2-08", no_stairs=True)
        assert "exclusion of stairs" in res.reason
    else:                      # the room's two doors and the corridor both lead out
        doors = frozenset(dm.passages_of(dm.resolve_area("SBc-F1-02")))
        corridor = frozenset([dm.resolve_area("SBc-F1-COR")])
        one = frozenset(sorted(doors)[:1])
        res = plan(demo_planner, "SBc-F1-02", "SBa-F1-02", avoid=corridor,
                   infeasible=doors if kind == "together" else one)
        if kind == "together":
            assert "together" in res.reason, res.reason
        else:
            assert "cut off by the areas to avoid" in res.reason, res.reason
            assert "closed or infeasible" not in res.reason
    assert not res.found and res.passages == () and math.isinf(res.length_m)


def test_wheeled_robot_takes_the_elevator(demo_planner):
    with_stairs = plan(demo_planner, "SBa-F1-02", "SBa-F2-02")
    assert any("STA" in a for a in names(demo_planner, with_stairs))
    res = plan(demo_planner, "SBa-F1-02", "SBa-F2-02", no_stairs=True)
    n = names(demo_planner, res)
    assert res.found and not any("ST" in a for a in n)
    assert any(a.startswith("SB-E") for a in n)
    levels = [w.level for w in res.waypoints]
    assert levels[0] == "1" and levels[-1] == "2"


def test_floor_change_costs_its_height_and_elevator_penalty(demo_map, demo_planner):
    tall = PassagePlanner(demo_map, demo_planner.table, GraphConfig(floor_height=10.0))
    a = plan(demo_planner, "SBb-F1-02", "SBb-F2-02", no_stairs=True)
    b = plan(tall, "SBb-F1-02", "SBb-F2-02", no_stairs=True)
    assert b.length_m - a.length_m == pytest.approx(7.0)
    pen = PassagePlanner(demo_map, demo_planner.table, GraphConfig(elevator_penalty=500.0))
    c = plan(pen, "SBb-F1-02", "SBb-F2-02", no_stairs=True)
    assert c.length_m == pytest.approx(a.length_m) and c.cost == pytest.approx(a.cost + 500.0)
    d = plan(pen, "SBb-F1-02", "SBb-F2-02")
    assert any("ST" in x for x in names(pen, d))      # stairs now cheaper than the lift


def test_paper_style_elevator(paper_planner):
    res = plan(paper_planner, "E1c-F1-08", "E1-F2-COR-01", no_stairs=True)
    n = names(paper_planner, res)
    m = paper_planner.map
    assert res.found
    assert any(m.areas[m.resolve_area(a)].vertical.value == "elevator" for a in n)
    assert not any(a.startswith("E1-ST") for a in n)


def test_start_position_inside_and_outside(demo_planner):
    m = demo_planner.map
    goal = m.resolve_area("SBc-F1-07")
    res = demo_planner.plan(PlanRequest(goal_area=goal, start_xy=(10.0, 11.5),
                                        start_level="1"))
    assert res.found and m.display(res.areas[0]) == "SBa-F1-COR"
    res = demo_planner.plan(PlanRequest(goal_area=goal, start_xy=(500.0, 500.0),
                                        start_level="1"))
    assert not res.found and "inside no area" in res.reason
    same = demo_planner.plan(PlanRequest(goal_area=goal, start_xy=(67.0, 5.0),
                                         start_level="1"))
    assert same.found and same.passages == () and same.length_m > 0


def _dijkstra(adj, sources, goals):
    """Plain Dijkstra (heapq): least cost from ``sources`` {vertex: cost} to the goal,
    ``goals`` {vertex: cost of the last leg}."""
    best = dict(sources)
    heap = [(c, v) for v, c in sources.items()]
    heapq.heapify(heap)
    top = math.inf
    while heap:
        c, v = heapq.heappop(heap)
        if c > best.get(v, math.inf) or c >= top:
            continue
        if v in goals:
            top = min(top, c + goals[v])
        for w, d in adj.get(v, ()):
            if c + d < best.get(w, math.inf):
                best[w] = c + d
                heapq.heappush(heap, (c + d, w))
    return top


def _map_graph(m, table, floor_height):
    """AG' built from the map alone (areas, passages and levels) with the d_ij table's
    lengths: a vertex per (passage, level), an edge per pair of an area's passages (across
    floors only in a stair or elevator area, plus the floor change), and the osmAG
    inter-floor passages; no array or index of the planner."""
    adj = {}

    def edge(a, b, d):
        adj.setdefault(a, []).append((b, d))
        adj.setdefault(b, []).append((a, d))
    for aid in m.leaf_ids:
        area, dist = m.areas[aid], table.areas.get(aid)
        pids = sorted(set(m.passages_of(aid)))
        for i, p in enumerate(pids):
            for q in pids[i + 1:]:
                d = dist.length(p, q) if dist is not None else math.inf
                lp, lq = m.passages[p].level_in(aid), m.passages[q].level_in(aid)
                if not math.isfinite(d) or (lp != lq and area.vertical is VerticalKind.NONE):
                    continue
                edge((p, lp), (q, lq), d + floor_change(lp, lq, floor_height))
    for p in m.passages.values():
        if p.inter_floor and p.from_area in m.areas and p.to_area in m.areas:
            edge((p.id, p.from_level), (p.id, p.to_level),
                 floor_change(p.from_level, p.to_level, floor_height))
    return adj


def _ends(m, table, area):
    """{vertex: d_ij between the area's anchor and the passage} of an area."""
    out = {}
    for p in set(m.passages_of(area)):
        d = table.areas[area].length(p, ANCHOR)
        if math.isfinite(d):
            out[(p, m.passages[p].level_in(area))] = d
    return out


def test_reference_a_star_equals_a_dijkstra_on_the_graph_built_from_the_map(paper_planner):
    """The Python A* (``plan_reference``, scoped and flat) against a plain Dijkstra on AG'
    built from the map's areas and passages: an error in the planner's graph, its
    heuristic or its scopes shows as a cost difference."""
    m, table = paper_planner.map, paper_planner.table
    adj = _map_graph(m, table, DEFAULT_FLOOR_HEIGHT)
    rng = random.Random(3)
    leaves = [a for a in m.leaf_ids if m.passages_of(a)]
    checked = 0
    for _ in range(60):
        s, g = rng.sample(leaves, 2)
        ref = _dijkstra(adj, _ends(m, table, s), _ends(m, table, g))
        for hierarchical in (True, False):
            res = paper_planner.plan_reference(PlanRequest(goal_area=g, start_area=s,
                                                           hierarchical=hierarchical))
            assert res.found == math.isfinite(ref), (s, g, res.reason)
            if res.found:
                assert res.cost == pytest.approx(ref, rel=1e-9, abs=1e-9)
        checked += math.isfinite(ref)
    assert checked > 40


# A floor of convex rooms along a corridor: every d_ij is a straight line between the
# door midpoints moved CLEARANCE inward, plus the two CLEARANCE legs, so this test
# computes every edge itself, without the d_ij module.
CLEARANCE = 0.25
ROOMS = [("COR", (0, 0, 30, 3)), ("R1", (0, 3, 10, 10)), ("R2", (10, 3, 20, 10)),
         ("R3", (20, 3, 30, 10)), ("R4", (0, -7, 15, 0)), ("R5", (15, -7, 30, 0))]
DOORS = [("d1", (4, 3), (5, 3), "R1", "COR"), ("d2", (14, 3), (15, 3), "R2", "COR"),
         ("d3", (26, 3), (27, 3), "R3", "COR"), ("d4", (2, 0), (3, 0), "R4", "COR"),
         ("d5", (20, 0), (21, 0), "R5", "COR"), ("d12", (10, 8), (10, 9), "R1", "R2"),
         ("d23", (20, 5), (20, 6), "R2", "R3"), ("d45", (15, -4), (15, -3), "R4", "R5")]


def _inward(point, box):
    """A door midpoint on a wall of ``box`` moved CLEARANCE into it."""
    x, y = point
    x0, y0, x1, y1 = box
    if x in (x0, x1):
        return (x + CLEARANCE if x == x0 else x - CLEARANCE, y)
    return (x, y + CLEARANCE if y == y0 else y - CLEARANCE)


def _hand_graph():
    boxes = dict(ROOMS)
    mids = {name: ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2) for name, a, b, _, _ in DOORS}
    inside = {room: {name: _inward(mids[name], boxes[room]) for name, _, _, r1, r2 in DOORS
                     if room in (r1, r2)} for room in boxes}
    adj = {}
    for room, doors in inside.items():
        for p, pp in doors.items():
            for q, qq in doors.items():
                if p != q:
                    adj.setdefault(p, []).append((q, math.dist(pp, qq) + 2 * CLEARANCE))

    def ends(room):
        x0, y0, x1, y1 = boxes[room]
        centre = ((x0 + x1) / 2, (y0 + y1) / 2)
        return {p: math.dist(centre, pp) + CLEARANCE for p, pp in inside[room].items()}
    return adj, ends


def test_planners_equal_a_dijkstra_on_hand_computed_distances():
    """Both searches (compiled and A*) on a map whose every d_ij is worked out here: an
    error in d_ij, the graph or either search shows."""
    from conftest import build_xml, rect
    from osmag_copilot import parse
    m = parse(build_xml([(n, rect(*box), {}) for n, box in ROOMS],
                        [(n, a, b, r1, r2, {}) for n, a, b, r1, r2 in DOORS]))
    planner = PassagePlanner(m, dij_config=DijConfig(clearance=CLEARANCE))
    adj, ends = _hand_graph()
    name = {pid: p.name for pid, p in m.passages.items()}
    rooms = [n for n, _ in ROOMS]
    for s in rooms:
        for g in rooms:
            if s == g:
                continue
            ref = _dijkstra(adj, ends(s), ends(g))
            req = PlanRequest(goal_area=m.resolve_area(g), start_area=m.resolve_area(s))
            for res in (planner.plan(req), planner.plan_reference(req)):
                assert res.found, (s, g, res.reason)
                assert res.cost == pytest.approx(ref, rel=1e-9), (s, g)
                hops = [name[p] for p in res.passages]
                walked = sum(dict(adj[a])[b] for a, b in zip(hops, hops[1:]))
                assert ends(s)[hops[0]] + walked + ends(g)[hops[-1]] == \
                    pytest.approx(ref, rel=1e-9)               # the route is the one costed


def test_the_reference_a_star_s_scope_is_reported_and_widened(demo_planner):
    m = demo_planner.map
    req = PlanRequest(goal_area=m.resolve_area("SBc-F1-07"),
                      start_area=m.resolve_area("SBa-F1-02"))
    res = demo_planner.plan_reference(req)
    assert m.display(res.scope) == "SB-F1"
    wide = demo_planner.plan_reference(replace(req, avoid=frozenset([m.resolve_area(
        "SBb-F1-COR")])))
    assert wide.found and wide.scope is None          # needed floor 2 or the outside
    assert demo_planner.plan(req).cost == pytest.approx(res.cost)   # compiled: flat


def test_hierarchical_equals_flat_under_constraints(demo_planner):
    m = demo_planner.map
    rng = random.Random(5)
    leaves = [a for a in m.leaf_ids if m.passages_of(a)]
    corridors = [a for a in leaves if "COR" in m.areas[a].name]
    for _ in range(40):
        s, g = rng.sample(leaves, 2)
        kw = dict(goal_area=g, start_area=s, soft_avoid=frozenset(rng.sample(corridors, 2)),
                  d_soft=rng.choice([10.0, 200.0]), no_stairs=rng.random() < 0.5)
        h = demo_planner.plan_reference(PlanRequest(**kw))
        f = demo_planner.plan_reference(PlanRequest(hierarchical=False, **kw))
        assert h.found == f.found
        if f.found:
            assert h.cost == pytest.approx(f.cost)


def test_area_lookup_is_the_maps(demo_planner):
    """The planner's area lookup (bounding boxes first) answers as ``map.area_at``."""
    m = demo_planner.map
    rng = random.Random(2)
    for level in m.levels:
        x0 = min(m.areas[a].polygon.bounds[0] for a in m.leaves_on_level(level))
        x1 = max(m.areas[a].polygon.bounds[2] for a in m.leaves_on_level(level))
        y0 = min(m.areas[a].polygon.bounds[1] for a in m.leaves_on_level(level))
        y1 = max(m.areas[a].polygon.bounds[3] for a in m.leaves_on_level(level))
        pts = [(rng.uniform(x0 - 2, x1 + 2), rng.uniform(y0 - 2, y1 + 2)) for _ in range(300)]
        pts += [m.passages[p].midpoint for p in m.passages]          # on the walls
        for x, y in pts:
            assert demo_planner._area_containing(x, y, level) == m.area_at(x, y, level)


def test_a_pc_vector_s_table_is_built_once_it_pays(demo_map, demo_planner):
    """A vector asked for fewer than ``table_after`` times is searched in full each time
    (one mission's plans build no table); at the table_after-th request its table is
    built and answers with the same plans."""
    planner = PassagePlanner(demo_map, demo_planner.table)
    search = planner.search
    pc = {p: 10.0 + (i % 3) for i, p in enumerate(sorted(demo_map.passages))}
    req = PlanRequest(goal_area=demo_map.resolve_area("SBc-F1-07"),
                      start_area=demo_map.resolve_area("SBa-F1-02"), passage_costs=pc)
    first = planner.plan(req)
    for _ in range(search.table_after - 2):
        assert planner.plan(req).waypoints == first.waypoints
    assert not search._tables                            # not yet: full searches
    assert planner.plan(req).waypoints == first.waypoints
    assert len(search._tables) == 1                      # the table_after-th: built
    assert planner.plan(req).cost == pytest.approx(first.cost, rel=1e-12)
    assert 2 <= search.table_after <= search.n
