"""The benches time both sides of every ratio: slowing one side's function down (a wrapper
that sleeps FACTOR times the call's own duration) must move the reported ratio, down for
the target and up for the baseline. A figure whose timer missed the function it claims to
time, or timed it on other work than the other side, would not move."""
import time

import numpy as np
import pytest

from osmag_copilot.harness import bench, bench_sim
from osmag_copilot.planning.passage_planner import PassagePlanner

FACTOR = 9          # the slowed side takes 1 + FACTOR times as long (margin for a loaded machine)
MOVED = 2.0         # the ratio must move by at least this factor (1 + FACTOR expected)
PLAN_KW = dict(routes=3, seed=1, repeats=2, missions=3, grid_repeats=2)
SIM_KW = dict(seconds=10.0, plans=3)


def slowed(fn, when=lambda *a, **k: True):
    def wrapper(*args, **kwargs):
        t = time.perf_counter()
        out = fn(*args, **kwargs)
        if when(*args, **kwargs):
            time.sleep(FACTOR * (time.perf_counter() - t))
        return out
    return wrapper


def plan_ratios(doc):
    return {"warm": doc["warm"]["speedup_p50"], "cold": doc["cold"]["speedup_p50"],
            "stream": doc["mission_stream"]["speedup_p50"],
            "stream_total": doc["mission_stream"]["speedup_total"],
            "headline": doc["speedup_p50"],
            **{f"astar_{k}": v["speedup_vs_astar_p50"] for k, v in doc["kinds"].items()}}


@pytest.fixture(scope="module")
def plan_doc(demo_map):
    return bench.bench_plan(demo_map, **PLAN_KW)


def _moved(before, after, keys, down):
    for k in keys:
        assert before[k] and after[k], k
        if down:
            assert after[k] < before[k] / MOVED, (k, before[k], after[k])
        else:
            assert after[k] > before[k] * MOVED, (k, before[k], after[k])


def test_bench_plan_ratios_fall_with_a_slower_planner(demo_map, plan_doc, monkeypatch):
    monkeypatch.setattr(PassagePlanner, "plan", slowed(PassagePlanner.plan))
    before, after = plan_ratios(plan_doc), plan_ratios(bench.bench_plan(demo_map, **PLAN_KW))
    _moved(before, after, before, down=True)


def test_bench_plan_ratios_rise_with_a_slower_grid(demo_map, plan_doc, monkeypatch):
    monkeypatch.setattr(bench.GridPlanner, "plan", slowed(bench.GridPlanner.plan))
    before, after = plan_ratios(plan_doc), plan_ratios(bench.bench_plan(demo_map, **PLAN_KW))
    _moved(before, after, ["warm", "cold", "stream", "stream_total", "headline"], down=False)


def test_bench_plan_ratios_to_the_a_star_rise_with_a_slower_a_star(
        demo_map, plan_doc, monkeypatch):
    monkeypatch.setattr(PassagePlanner, "plan_reference",
                        slowed(PassagePlanner.plan_reference))
    before, after = plan_ratios(plan_doc), plan_ratios(bench.bench_plan(demo_map, **PLAN_KW))
    _moved(before, after, [k for k in before if k.startswith("astar_")], down=False)


def test_bench_distances_cache_ratio_follows_both_sides(demo_map, monkeypatch):
    monkeypatch.setenv("OSMAG_DIJ_PROCESSES", "1")
    normal = bench.bench_distances(demo_map, grid=False, repeats=2)["cache_speedup"]
    with monkeypatch.context() as m:
        m.setattr(bench, "read_table", slowed(bench.read_table))
        assert bench.bench_distances(demo_map, grid=False, repeats=2)["cache_speedup"] < \
            normal / MOVED
    with monkeypatch.context() as m:
        m.setattr(bench, "compute_table", slowed(bench.compute_table))
        assert bench.bench_distances(demo_map, grid=False, repeats=2)["cache_speedup"] > \
            normal * MOVED


@pytest.fixture(scope="module")
def sim_doc(demo_map):
    return bench_sim.bench_sim(demo_map, **SIM_KW)


def _compiled(*_a, **k):
    return k.get("compiled", True)


def test_bench_sim_lidar_ratios_follow_each_side(demo_map, sim_doc, monkeypatch):
    with monkeypatch.context() as m:        # the compiled cast: both LiDAR ratios fall
        m.setattr(bench_sim, "cast", slowed(bench_sim.cast, when=_compiled))
        doc = bench_sim.bench_sim(demo_map, **SIM_KW)
    _moved(sim_doc, doc, ["scan_speedup", "scan_compiled_speedup"], down=True)
    with monkeypatch.context() as m:        # the numpy cast: the compiled ratio rises
        m.setattr(bench_sim, "cast", slowed(bench_sim.cast,
                                            when=lambda *a, **k: not _compiled(*a, **k)))
        doc = bench_sim.bench_sim(demo_map, **SIM_KW)
    _moved(sim_doc, doc, ["scan_compiled_speedup"], down=False)
    with monkeypatch.context() as m:        # plain marching: the baseline
        m.setattr(bench_sim, "cast_marching", slowed(bench_sim.cast_marching))
        doc = bench_sim.bench_sim(demo_map, **SIM_KW)
    _moved(sim_doc, doc, ["scan_speedup"], down=False)


def test_bench_sim_global_plan_ratio_follows_each_side(demo_map, sim_doc, monkeypatch):
    assert sim_doc["global_plan_length_within_bound"] is True
    assert abs(sim_doc["global_plan_length_excess_max"]) <= bench_sim.COARSE_LENGTH_BOUND
    fine = slowed(bench_sim.make_plan, when=lambda *a, **k: k.get("coarse") is False)
    with monkeypatch.context() as m:
        m.setattr(bench_sim, "make_plan", fine)
        doc = bench_sim.bench_sim(demo_map, **SIM_KW)
    _moved(sim_doc, doc, ["global_plan_speedup"], down=False)
    coarse = slowed(bench_sim.make_plan, when=lambda *a, **k: k.get("coarse") is True)
    with monkeypatch.context() as m:
        m.setattr(bench_sim, "make_plan", coarse)
        doc = bench_sim.bench_sim(demo_map, **SIM_KW)
    _moved(sim_doc, doc, ["global_plan_speedup"], down=True)


def test_at_rest_shortcut_ratio_follows_each_side(demo_map, monkeypatch):
    """The at-rest figure on the same poses: a fresh cast and noise against the kept
    scan's noise alone (timed by ``_time_scans``, as the bench does)."""
    from osmag_copilot.sim import Simulator, parse_world
    sim = Simulator(demo_map, parse_world({"robot": {"start": {"area": "SB-F1-LOBBY"}}},
                                          demo_map))
    r = sim.robots["robot0"]
    s = r.state
    poses = [(s.x + 0.1 * i, s.y, 0.3 * i, s.level) for i in range(10)]
    truth, spec = sim.truth.level(s.level), r.spec.lidar

    def ratio():
        out = {k: [] for k in ("march", "numpy", "compiled", "fresh", "kept")}
        bench_sim._time_scans(truth, spec, [], poses, out)
        return np.median(out["fresh"]) / np.median(out["kept"])
    normal = ratio()
    with monkeypatch.context() as m:
        m.setattr(bench_sim, "cast", slowed(bench_sim.cast))
        assert ratio() > normal * MOVED
    with monkeypatch.context() as m:
        m.setattr(bench_sim, "add_noise", slowed(bench_sim.add_noise))
        assert ratio() < normal * 1.5        # both sides add noise: it cannot rise much
