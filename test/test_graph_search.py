"""The compiled search gives exactly the reference A*'s costs, on every kind of request."""
import random

import numpy as np
import pytest

from conftest import SHARED, shared
from osmag_copilot.copilot.builder import build_planner
from osmag_copilot.copilot.settings import Settings
from osmag_copilot.harness import campus
from osmag_copilot.map.loader import load, parse
from osmag_copilot.planning.passage_planner import PlanRequest

PAPER = SHARED / "shanghaitech" / "2F_ShanghaiTech_merge.osm"


def random_requests(m, n, seed):
    """``n`` requests of every kind: plain, hard and soft avoids, infeasible passages,
    pc_i, start points inside an area, no stairs, several at once."""
    rng = random.Random(seed)
    leaves = [a for a in m.leaf_ids if m.passages_of(a)]
    pids = sorted(m.passages)
    costs = {p: rng.choice([0.0, 10.0, 10.0, 40.0, 100.0]) for p in pids}
    out = []
    for i in range(n):
        s, g = rng.sample(leaves, 2)
        kw = {}
        kind = i % 8
        if kind in (1, 7):
            kw["avoid"] = frozenset(rng.sample(leaves, 6)) - {g}
        if kind in (2, 7):
            kw["soft_avoid"] = frozenset(rng.sample(leaves, 8))
        if kind in (3, 7):
            kw["infeasible"] = frozenset(rng.sample(pids, 8))
        if kind in (4, 7):
            kw["passage_costs"] = costs if rng.random() < 0.7 else \
                {p: rng.uniform(0, 100) for p in pids}
        if kind == 5:
            area = m.areas[s]
            x, y = area.anchor()
            kw.update(start_area=None, start_xy=(x, y), start_level=area.level)
        if kind == 6:
            kw["no_stairs"] = True
        kw.setdefault("start_area", s)
        out.append(PlanRequest(goal_area=g, **kw))
    return out


def compare(planner, requests):
    found = 0
    for r in requests:
        a, b = planner.plan(r), planner.plan_reference(r)
        assert a.found == b.found, (r, a.reason, b.reason)
        if a.found:
            found += 1
            assert abs(a.cost - b.cost) <= 1e-9, (r, a.cost, b.cost)
            assert a.areas[0] == b.areas[0] and a.areas[-1] == b.areas[-1]
        else:
            assert a.reason == b.reason
    return found


def test_the_paper_building_1000_requests():
    m = load(shared(PAPER))
    planner = build_planner(m, Settings())
    found = compare(planner, random_requests(m, 1000, seed=3))
    assert found > 800                   # the comparison covered real routes


@pytest.fixture(scope="module")
def campus_planner():
    m = parse(campus.build(), "campus")              # 8 x 8 buildings, 5 floors
    return build_planner(m, Settings())


def test_a_campus_1000_requests(campus_planner):
    found = compare(campus_planner, random_requests(campus_planner.map, 1000, seed=4))
    assert found > 800


def test_campus_searches_on_building_shortcuts(campus_planner):
    """The campus is too large for a table: each building's entrances are joined by
    shortcuts. A route through a building (on a shortcut) that must avoid an area of it
    has to search that building raw, and still cost what the A* finds."""
    ov, m, g = campus_planner.search.overlay, campus_planner.map, campus_planner.graph
    assert ov is not None and len(ov.regions) == 64            # the buildings
    pcv = campus_planner.search.pc_vector({})
    sc = ov.shortcuts(pcv, False, lambda: campus_planner.search._base_weights(pcv, False)[
        campus_planner.search.graph_pos])
    rng = random.Random(8)
    leaves = [a for a in m.leaf_ids if m.passages_of(a)]
    region = {a: int(ov.region_of_area[g.area_index[a]]) for a in m.leaf_ids}
    requests = []
    while len(requests) < 12:
        s, goal = rng.sample(leaves, 2)
        route = campus_planner.plan(PlanRequest(goal_area=goal, start_area=s))
        through = [a for a in route.areas if region[a] in sc.areas and
                   region[a] not in (region[s], region[goal])]
        if through:                              # crosses a building on its shortcut
            avoid = frozenset({rng.choice(through)})
            assert region[next(iter(avoid))] in ov.dirty(
                sc, (g.area_index[s], g.area_index[goal]),
                {g.area_index[a] for a in avoid}, set())
            requests.append(PlanRequest(goal_area=goal, start_area=s, avoid=avoid))
    compare(campus_planner, requests)
    for r in requests:
        assert not set(campus_planner.plan(r).areas) & r.avoid


def _plain_weights(gs, pcv, q):
    """A request's arc weights by masks over every graph arc (the form before the kept
    base vectors): base + pc, stairs, soft, avoid (start exempt), infeasible."""
    a0, a1, s, d = gs.g_area0, gs.g_area1, gs.g_src, gs.g_dst
    w = gs.g_base + pcv[s] + pcv[d]
    if q.no_stairs:
        w = np.where(gs.g_stairs, np.inf, w)
    if q.soft:
        soft = np.zeros(gs.n_areas + 1, dtype=bool)
        soft[list(q.soft)] = True
        w = w + np.where(soft[a0] | soft[a1], q.d_soft, 0.0)
    if q.avoid:
        bad = np.zeros(gs.n_areas + 1, dtype=bool)
        bad[[a for a in q.avoid if a != q.start_area]] = True
        w[bad[a0] | bad[a1]] = np.inf
    if q.infeasible:
        bad_v = np.zeros(gs.n, dtype=bool)
        for p in q.infeasible:
            bad_v[gs.pid_vertices.get(p, [])] = True
        w[bad_v[s] | bad_v[d]] = np.inf
    out = np.full(len(gs.kind), np.inf)
    out[gs.graph_pos] = w
    return out


def test_kept_arc_weights_equal_the_weights_of_each_request(monkeypatch):
    """The search's weights (a kept base vector per pc vector, the request's areas and
    passages applied on their own arcs) are the plain masks' to the bit."""
    m = load(shared(PAPER))
    planner = build_planner(m, Settings())
    gs = type(planner.search)
    fresh = gs._arc_weights
    seen = []

    def checked(self, pcv, q):
        w = fresh(self, pcv, q)
        assert np.array_equal(w, _plain_weights(self, pcv, q))
        seen.append(bool(q.avoid or q.soft or q.infeasible))
        return w
    monkeypatch.setattr(gs, "_arc_weights", checked)
    for r in random_requests(m, 400, seed=9):
        planner.plan(r)
    assert sum(seen) > 50                 # requests with areas and passages were checked


def test_campus_hops_are_the_cheapest_arc_of_each_step(campus_planner, monkeypatch):
    """The overlay's path reconstruction picks, per step u -> v, the cheapest selected
    arc (the first on ties), as a plain loop over the steps does."""
    from osmag_copilot.planning.region_overlay import RegionOverlay
    fast = RegionOverlay._hops
    checked = []

    def both(self, pred, sel, src, dst, w):
        got = fast(self, pred, sel, src, dst, w)
        path = [self.G]
        while path[-1] != self.S:
            path.append(int(pred[path[-1]]))
        path.reverse()
        want = []
        for u, v in zip(path, path[1:]):
            cand = np.flatnonzero((src == u) & (dst == v))
            best = int(cand[np.argmin(w[cand])])
            want.append((u, v, int(self.kind[sel[best]]), int(self.ref[sel[best]])))
        assert got == want
        checked.append(len(got))
        return got
    monkeypatch.setattr(RegionOverlay, "_hops", both)
    for r in random_requests(campus_planner.map, 120, seed=12):
        campus_planner.plan(r)
    assert len(checked) > 60 and max(checked) > 5
