"""The passage planner: routes, constraints, no-path reasons, floors, optimality."""
import math
import random
from dataclasses import replace

import numpy as np
import pytest
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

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


def _dijkstra_cost(planner, start, goal):
    """Reference: scipy Dijkstra over the same AG' with virtual start/goal vertices."""
    g = planner.graph
    n = len(g.vertices)
    rows, cols, vals = [], [], []
    for e in g.edges:
        rows += [e.u, e.v]
        cols += [e.v, e.u]
        vals += [e.length + e.penalty] * 2
    S, G = n, n + 1
    sa, ga = g.area_index[start], g.area_index[goal]
    ds, dg = planner.table.areas[start], planner.table.areas[goal]
    for v in g.area_vertices[sa]:
        rows.append(S), cols.append(v), vals.append(ds.length(g.vertices[v][0], ANCHOR))
    for v in g.area_vertices[ga]:
        rows.append(v), cols.append(G), vals.append(dg.length(g.vertices[v][0], ANCHOR))
    mat = coo_matrix((np.maximum(vals, 1e-12), (rows, cols)), shape=(n + 2, n + 2)).tocsr()
    return dijkstra(mat, indices=S)[G]


def test_astar_is_optimal_against_dijkstra(paper_planner):
    m = paper_planner.map
    rng = random.Random(3)
    leaves = [a for a in m.leaf_ids if m.passages_of(a)]
    checked = 0
    for _ in range(60):
        s, g = rng.sample(leaves, 2)
        res = paper_planner.plan(PlanRequest(goal_area=g, start_area=s, hierarchical=False))
        ref = _dijkstra_cost(paper_planner, s, g)
        if math.isinf(ref):
            assert not res.found
            continue
        assert res.cost == pytest.approx(ref, rel=1e-9, abs=1e-9)
        checked += 1
    assert checked > 40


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
