"""The simulator's move_base: costmap, global planner, controller, aborts, elevators."""
import json
import math

import numpy as np
import pytest

from conftest import DEMO_MAP, ROOT, build_xml, rect
from osmag_copilot import parse
from osmag_copilot.cli import main
from osmag_copilot.planning.occupancy_grid import render_level
from osmag_copilot.sim import Goal, GoalStatus, Simulator, load_world, parse_world
from osmag_copilot.sim import clearance as clearance_module
from osmag_copilot.sim.costmap import (INSCRIBED, LETHAL, Costmap, CostmapParams, cost_of,
                                       inflate)
from osmag_copilot.sim.local_controller import ControllerParams, LocalController
from osmag_copilot.sim.global_planner import PlannerParams, make_plan

CLOSED_DOOR_WORLD = str(ROOT / "test" / "worlds" / "closed_door.yaml")
ROOM_08 = (17.0, 8.0)            # inside SBa-F2-08, behind its locked west door


@pytest.fixture(scope="module")
def hall_map():
    return parse(build_xml([("hall", rect(0, 0, 20, 8), {})], []))


def test_costmap_marks_clears_and_inflates(hall_map):
    cm = Costmap(render_level(hall_map, "1"), CostmapParams(robot_radius=0.25,
                                                            inflation_radius=0.55))
    angles = np.array([0.0, math.pi / 2])
    assert not cm.update(5.0, 4.0, 0.0, angles, np.array([np.inf, 3.9]))  # north wall: known
    assert cm.obstacle_count == 0
    assert cm.update(5.0, 4.0, 0.0, angles, np.array([2.0, 3.9]))         # a new obstacle
    assert cm.cost_at(7.0, 4.0)[0] == LETHAL
    assert cm.cost_at(7.0, 4.2)[0] == INSCRIBED                            # within radius
    assert 0 < cm.cost_at(7.0, 4.45)[0] < INSCRIBED                        # decaying
    assert cm.cost_at(7.0, 4.7)[0] == 0
    assert cm.update(5.0, 4.0, 0.0, angles, np.array([np.inf, 3.9]))      # ray passes: clear
    assert cm.obstacle_count == 0 and cm.cost_at(7.0, 4.0)[0] == 0
    cm.update(5.0, 4.0, 0.0, angles, np.array([2.0, 3.9]))
    cm.clear_obstacles()
    assert cm.obstacle_count == 0 and cm.cost_at(7.0, 4.0)[0] == 0
    off = Costmap(render_level(hall_map, "1"), CostmapParams(clearing=False))
    off.update(5.0, 4.0, 0.0, angles, np.array([2.0, 3.9]))
    off.update(5.0, 4.0, 0.0, angles, np.array([np.inf, 3.9]))
    assert off.obstacle_count == 1                                         # clearing off


def test_conservative_reset_keeps_near_obstacles(hall_map):
    cm = Costmap(render_level(hall_map, "1"), CostmapParams())
    cm.update(5.0, 4.0, 0.0, np.array([0.0, math.pi]), np.array([1.0, 4.0]))
    assert cm.obstacle_count == 2
    cm.clear_obstacles(5.0, 4.0, keep_within=2.0)
    assert cm.obstacle_count == 1 and cm.cost_at(6.0, 4.0)[0] == LETHAL


def test_global_planner_coarse_to_fine_matches_the_fine_search(demo_map):
    cm = Costmap(render_level(demo_map, "2"), CostmapParams())
    for a, b in [((4.0, 11.5), ROOM_08), ((2.0, 11.5), (70.0, 11.5)), ((7.0, 16.0), (61.0, 5.0))]:
        fast, fine = make_plan(cm, a, b, 0.25), make_plan(cm, a, b, 0.25, coarse=False)
        assert fast.ok and fine.ok
        assert fast.length_m == pytest.approx(fine.length_m, rel=0.03)
        assert fast.length_m >= math.dist(a, b) - 1e-6
        costs = cm.cost_at(fast.path[:, 0], fast.path[:, 1])
        assert (costs < INSCRIBED).all()
        assert tuple(fast.path[0]) == a and tuple(fast.path[-1]) == b


def test_global_planner_reasons(hall_map):
    grid = render_level(hall_map, "1")
    cm = Costmap(grid, CostmapParams())
    out = make_plan(cm, (2.0, 4.0), (0.02, 4.0), 0.25)
    assert not out.ok and "lies in an obstacle" in out.reason
    tol = make_plan(cm, (2.0, 4.0), (0.3, 4.0), 0.25, PlannerParams(default_tolerance=0.5))
    assert tol.ok and tol.path[-1][0] > 0.3
    data = grid.data.copy()
    data[:, grid.cell(10.0, 0)[1]] = 100                       # a wall across the hall
    cut = Costmap(type(grid)(data, grid.resolution, grid.origin, grid.level), CostmapParams())
    out = make_plan(cut, (2.0, 4.0), (18.0, 4.0), 0.25)
    assert not out.ok and "not connected" in out.reason
    assert "off the map" in make_plan(cm, (2.0, 4.0), (99.0, 4.0), 0.25).reason


def test_reaches_a_goal_within_tolerance(demo_map):
    sim = Simulator(demo_map, load_world(CLOSED_DOOR_WORLD, demo_map))
    out = sim.drive("robot0", Goal(20.0, 11.5, 0.0, "2"))     # heading as it arrives
    r = sim.robots["robot0"]
    assert out.reached and out.reason == "goal reached"
    sim.run(lambda: False, 3.0)                   # it stops there, it does not coast on
    assert r.state.v == 0.0
    assert math.dist((r.state.x, r.state.y), (20.0, 11.5)) <= 0.2 + 0.05   # at rest
    assert abs(r.state.yaw) <= 0.3
    assert 15.5 < out.length_m < 18.0 and out.sim_s > out.length_m / 0.8
    assert r.collisions == 0


def test_full_map_sees_the_closed_door_and_detours(demo_map):
    sim = Simulator(demo_map, load_world(CLOSED_DOOR_WORLD, demo_map))
    mb = sim.robots["robot0"].move_base
    direct = mb.make_plan((4.0, 11.5), ROOM_08, "2", 0.25)
    out = sim.drive("robot0", Goal(*ROOM_08, None, "2"))
    assert out.reached
    assert mb.plans_made >= 2                         # replanned once the door was seen
    assert out.length_m > direct.length_m + 5.0       # round by the east door
    seen = mb.make_plan((4.0, 11.5), ROOM_08, "2", 0.25)
    assert seen.length_m > direct.length_m + 5.0
    mb.clear_costmaps()                               # forgets the door
    again = mb.make_plan((4.0, 11.5), ROOM_08, "2", 0.25)
    assert again.length_m == pytest.approx(direct.length_m, rel=0.01)


def test_restricted_map_behind_a_closed_door_aborts_with_a_reason(demo_map):
    sim = Simulator(demo_map, load_world(CLOSED_DOOR_WORLD, demo_map))
    areas = [demo_map.resolve_area("SBa-F2-COR"), demo_map.resolve_area("SBa-F2-08")]
    sim.restrict("robot0", areas, [demo_map.resolve_passage("SBa-F2-08_to_SBa-F2-COR")])
    out = sim.drive("robot0", Goal(*ROOM_08, None, "2"))
    assert not out.reached
    assert "not connected" in out.reason and "planner_patience" in out.reason
    assert out.length_m > 5.0                         # it drove until it saw the door
    assert sim.robots["robot0"].move_base.status is GoalStatus.ABORTED


def test_stalled_progress_aborts(hall_map):
    world = parse_world({"robot": {"start": {"x": 2, "y": 4, "level": "1"}}}, hall_map)
    sim = Simulator(hall_map, world)
    mb = sim.robots["robot0"].move_base
    sim.send_goal("robot0", Goal(18.0, 4.0, None, "1"))
    sim.run(lambda: False, 1.0)
    robot = sim.robots["robot0"]
    robot.spec = type(robot.spec)(**{**robot.spec.__dict__, "max_vel_x": 0.01})
    done = sim.run(lambda: mb.status is not GoalStatus.ACTIVE, 120)
    assert done and mb.status is GoalStatus.ABORTED
    assert "oscillation_timeout" in mb.text


def test_elevator_ride_to_another_floor(demo_map):
    e1 = demo_map.areas[demo_map.resolve_area("SB-E1-F1")]
    x, y = e1.anchor()
    world = parse_world({"robot": {"start": {"x": x, "y": y, "level": "1"}},
                         "elevator_ride_time": 7.0}, demo_map)
    sim = Simulator(demo_map, world)
    out = sim.drive("robot0", Goal(20.0, 11.5, None, "2"))
    r = sim.robots["robot0"]
    assert out.reached and r.state.level == "2"
    assert out.sim_s >= 7.0 + math.dist((x, y), (20.0, 11.5)) / 0.8
    assert demo_map.areas[r.area].name == "SBa-F2-COR"


def test_goal_on_another_floor_outside_an_elevator_aborts(demo_map):
    world = parse_world({"robot": {"start": {"area": "SB-F1-LOBBY"}}}, demo_map)
    out = Simulator(demo_map, world).drive("robot0", Goal(20.0, 11.5, None, "2"))
    assert not out.reached and "not inside an elevator" in out.reason


def test_two_robots_run_at_once_independently(demo_map):
    world = parse_world({"robots": [
        {"name": "copilot", "start": {"x": 4.0, "y": 11.5, "level": "2"}},
        {"name": "baseline", "start": {"x": 4.0, "y": 11.5, "level": "2"}}],
        "closed_passages": ["SBa-F2-08_to_SBa-F2-COR"]}, demo_map)
    sim = Simulator(demo_map, world)
    sim.restrict("copilot", [demo_map.resolve_area("SBa-F2-COR"),
                             demo_map.resolve_area("SBa-F2-08")],
                 [demo_map.resolve_passage("SBa-F2-08_to_SBa-F2-COR_2")])
    for name in sim.robots:
        sim.send_goal(name, Goal(*ROOM_08, None, "2"))
    sim.run(lambda: all(r.move_base.status is not GoalStatus.ACTIVE
                        for r in sim.robots.values()), 300)
    c, b = sim.robots["copilot"], sim.robots["baseline"]
    assert c.move_base.status is b.move_base.status is GoalStatus.SUCCEEDED
    assert c.move_base.plans_made == 1 and b.move_base.plans_made >= 2
    assert c.distance < b.distance                  # the restricted map knew the way


def test_cli_simulate_contract(tmp_path, capsys):
    rc = main(["simulate", str(DEMO_MAP), "--world", CLOSED_DOOR_WORLD,
               "--goal", "20,11.5,2", "--json"])
    doc = json.loads(capsys.readouterr().out)
    assert rc == 0 and doc["reached"] is True
    assert {"reached", "reason", "length_m", "sim_s", "wall_s"} <= set(doc)
    rc = main(["simulate", str(DEMO_MAP), "--world", CLOSED_DOOR_WORLD, "--goal",
               f"{ROOM_08[0]},{ROOM_08[1]},2", "--restricted-areas", "SBa-F2-COR,SBa-F2-08",
               "--restricted-passages", "SBa-F2-08_to_SBa-F2-COR", "--json"])
    doc = json.loads(capsys.readouterr().out)
    assert rc == 1 and doc["reached"] is False and "not connected" in doc["reason"]
    assert main(["simulate", str(DEMO_MAP), "--goal", "1,2", "--json"]) == 2   # X,Y,LEVEL
    assert json.loads(capsys.readouterr().out)["exit_code"] == 2


def test_cli_simulate_usage_errors(capsys):
    assert main(["simulate", str(DEMO_MAP), "--goal", "20,11.5,9", "--json"]) == 2
    assert "level '9'" in json.loads(capsys.readouterr().out)["error"]
    assert main(["simulate", str(DEMO_MAP), "--goal", "20,11.5,2", "--restricted-areas",
                 "no such room", "--json"]) == 2
    assert "no such room" in json.loads(capsys.readouterr().out)["error"]
    bad = ROOT / "test" / "worlds" / "closed_door.yaml"
    assert main(["simulate", str(DEMO_MAP), "--world", str(bad) + ".missing",
                 "--goal", "20,11.5,2", "--json"]) == 1
    assert "cannot read world file" in json.loads(capsys.readouterr().out)["error"]


def test_cli_bench_sim_reports_its_figures(capsys):
    assert main(["bench-sim", str(DEMO_MAP), "--seconds", "20", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    for key in ("real_time_factor", "scan_ms_p50", "global_plan_ms_p50", "peak_rss_mb"):
        assert doc[key] is not None and doc[key] > 0
    assert doc["sim_s"] >= 20 and doc["global_plan_baseline_ms_p50"] > 0


def test_goes_round_a_box_the_map_does_not_show(hall_map):
    world = parse_world({"robot": {"start": {"x": 2, "y": 4, "level": "1"}},
                         "obstacles": [{"level": "1", "x": 10, "y": 4, "width": 1.0,
                                        "depth": 3.0}]}, hall_map)
    sim = Simulator(hall_map, world)
    out = sim.drive("robot0", Goal(18.0, 4.0, None, "1"))
    r = sim.robots["robot0"]
    assert out.reached and r.collisions == 0
    assert out.length_m > 16.0 + 0.5               # it went round, not through
    assert r.move_base.costmap("1").obstacle_count > 0


def test_malformed_goals_abort_at_once(hall_map):
    sim = Simulator(hall_map, parse_world({"robot": {"start": {"x": 2, "y": 4, "level": "1"}}},
                                          hall_map))
    out = sim.drive("robot0", Goal(float("nan"), 4.0, None, "1"))
    assert not out.reached and "non-finite" in out.reason and out.sim_s < 0.1
    out = sim.drive("robot0", Goal(5.0, 4.0, None, "B7"))
    assert not out.reached and "'B7' is not in the map" in out.reason
    out = sim.drive("robot0", Goal(99.0, 4.0, None, "1"))
    assert not out.reached and "off the map" in out.reason


def test_global_plan_within_one_coarse_block(hall_map):
    cm = Costmap(render_level(hall_map, "1"), CostmapParams())
    out = make_plan(cm, (5.0, 4.0), (5.05, 4.02), 0.25)
    assert out.ok and out.length_m < 0.2


@pytest.mark.parametrize("tile", [40, 256])
def test_restricted_static_layer_equals_the_full_inflation(demo_map, monkeypatch, tile):
    """The static layer of a restricted map computes distances only where the map is
    open, tile by tile; every cell's cost must equal the whole window's inflation."""
    from osmag_copilot.sim import costmap
    from osmag_copilot.sim.costmap import NO_INFORMATION, inflate
    monkeypatch.setattr(costmap, "STATIC_TILE", tile)
    p = CostmapParams()
    route = [a for a in demo_map.leaves_on_level("2")][:4]
    g = render_level(demo_map, "2", 0.05, areas=route)
    lethal, unknown = g.data >= 65, g.data == -1
    cm = Costmap(g, p)
    want = inflate(lethal, 0.05, p)                 # every cell's distance computed
    want[unknown] = NO_INFORMATION
    assert (~lethal & ~unknown).any() and (want > 0).any()
    assert np.array_equal(cm.static_cost, want)


def _reshape_block_min(cost, k):
    pr, pc = (-cost.shape[0]) % k, (-cost.shape[1]) % k
    padded = np.pad(cost, ((0, pr), (0, pc)), constant_values=np.inf)
    return padded.reshape(padded.shape[0] // k, k, padded.shape[1] // k, k).min(axis=(1, 3))


@pytest.mark.parametrize("shape,k", [((13, 7), 4), ((8, 8), 4), ((1, 5), 3), ((9, 9), 1)])
def test_block_min_is_the_padded_block_minimum(shape, k):
    from osmag_copilot.sim.costmap import block_min
    a = np.random.default_rng(1).random(shape).astype(np.float32)
    a[a < 0.2] = np.inf
    assert np.array_equal(block_min(a, k), _reshape_block_min(a, k))


def test_kept_block_minima_follow_scan_updates(hall_map):
    """The coarse grid the global planner reads is kept in the costmap; after marking,
    clearing and a reset it must equal a fresh block minimum of the traversal costs."""
    cm = Costmap(render_level(hall_map, "1"), CostmapParams())
    angles = np.linspace(-math.pi, math.pi, 90, endpoint=False)
    fresh = _reshape_block_min(cm.traversal(3.0, False), 4)
    assert np.array_equal(cm.block_minimum(4), fresh)
    for ranges in (np.full(90, 1.3), np.full(90, np.inf), np.full(90, 2.1)):
        assert cm.update(5.0, 4.0, 0.0, angles, ranges)           # marked or cleared
        now = _reshape_block_min(cm.traversal(3.0, False), 4)
        assert np.array_equal(cm.block_minimum(4), now)
    assert not np.array_equal(now, fresh)                           # the obstacles count
    cm.clear_obstacles()
    cm.traversal(3.0, False)
    assert np.array_equal(cm.block_minimum(4), fresh)


def test_successive_restricted_maps_reuse_distances_exactly(demo_map, monkeypatch):
    """Replans restrict the floor to overlapping sets of areas: the static layer of each
    must equal a fresh inflation, while the unchanged tiles are copied."""
    from osmag_copilot.sim import costmap
    from osmag_copilot.sim.costmap import NO_INFORMATION, inflate
    monkeypatch.setattr(costmap, "STATIC_TILE", 48)
    monkeypatch.setattr(costmap, "_MEMORY", costmap.OrderedDict())
    p = CostmapParams()
    leaves = demo_map.leaves_on_level("2")
    routes = [leaves[:6], leaves[:5], leaves[1:7], leaves[:6], leaves[3:9]]
    for route in routes:
        g = render_level(demo_map, "2", 0.05, areas=route)
        lethal, unknown = g.data >= 65, g.data == -1
        want = inflate(lethal, 0.05, p)
        want[unknown] = NO_INFORMATION
        assert np.array_equal(Costmap(g, p).static_cost, want), route
    mem = next(iter(costmap._MEMORY.values()))
    assert mem.reused > 0 and mem.computed > 0


@pytest.mark.parametrize("seed", range(4))
def test_stamped_distances_equal_the_transform_to_the_bit(seed):
    """Few obstacle cells: their distance discs stamped give the EDT's own values."""
    rng = np.random.default_rng(seed)
    for _ in range(40):
        shape = (int(rng.integers(3, 260)), int(rng.integers(3, 260)))
        solid = np.zeros(shape, dtype=bool)
        n = int(rng.integers(1, clearance_module.STAMP_MAX + 1))
        solid[rng.integers(0, shape[0], n), rng.integers(0, shape[1], n)] = True
        got, box = clearance_module.sparse_clearance(solid, 0.05, 0.6)
        want = clearance_module.clearance(solid, 0.05, 0.6)
        assert np.array_equal(got, want)
        outside = np.ones(shape, dtype=bool)
        outside[box] = False
        assert (got[outside] == np.float32(0.6)).all()
    crowded = rng.random((50, 50)) < 0.5           # too many cells: the transform itself
    got, box = clearance_module.sparse_clearance(crowded, 0.05, 0.6)
    assert box is None and np.array_equal(got, clearance_module.clearance(crowded, 0.05, 0.6))


def test_inflation_of_few_obstacles_equals_the_full_inflation():
    p = CostmapParams()
    rng = np.random.default_rng(3)
    for _ in range(30):
        lethal = np.zeros((120, 90), dtype=bool)
        k = int(rng.integers(1, 60))
        lethal[rng.integers(0, 120, k), rng.integers(0, 90, k)] = True
        want = cost_of(clearance_module.clearance(lethal, 0.05, p.inflation_radius + 0.05),
                       lethal, p)
        assert np.array_equal(inflate(lethal, 0.05, p), want)


def _no_jit(monkeypatch):
    """The numpy forms of the simulator's compiled loops (as without numba)."""
    from osmag_copilot.sim import lidar, local_controller
    for module, name in ((lidar, "_SPHERE_TRACE"), (local_controller, "_WORST_COSTS"),
                         (local_controller, "_NEAR_CANDIDATES")):
        monkeypatch.setattr(module, name, None)


def _jit_or_skip():
    from osmag_copilot.sim import jit
    if not jit.enabled():
        pytest.skip("numba is not installed (or OSMAG_NO_JIT is set)")


@pytest.mark.parametrize("compiled", [False, True])
def test_controller_path_distance_is_the_minimum_over_the_whole_window(monkeypatch,
                                                                       compiled):
    """Plan points the triangle inequality rules out are never the nearest one, and the
    compiled loop's near-ties give numpy's minimum to the bit (ends on plan points and
    exact ties included)."""
    if compiled:
        _jit_or_skip()
    else:
        _no_jit(monkeypatch)
    rng = np.random.default_rng(8)
    ctl = LocalController(ControllerParams())
    for trial in range(300):
        steps = rng.normal(0.0, 0.05, (300, 2)) + [0.05, 0.0]
        ctl.set_plan(np.cumsum(steps, axis=0), None)
        ctl._index = int(rng.integers(0, 250))
        x, y = ctl.path[ctl._index] + rng.normal(0.0, 0.1, 2)
        ex, ey = x + rng.normal(0.0, 0.8, 90), y + rng.normal(0.0, 0.8, 90)
        seg = ctl.path[ctl._index:ctl._index + 200]
        if trial % 3 == 0:                       # ends on plan points, and mirrored pairs
            pick = rng.integers(0, len(seg), 30)
            ex[:30], ey[:30] = seg[pick, 0], seg[pick, 1]
            ex[30:60] = 2 * seg[0, 0] - seg[pick, 0]
            ey[30:60] = seg[0, 1]
        want = np.min(np.hypot(ex[:, None] - seg[None, :, 0], ey[:, None] - seg[None, :, 1]),
                      axis=1)
        assert np.array_equal(ctl._path_distance(x, y, ex, ey), want)


@pytest.mark.parametrize("compiled", [False, True])
def test_worst_cost_of_each_trajectory_is_cost_ats_maximum(hall_map, monkeypatch, compiled):
    """Per rollout, the highest cost crossed, off-grid points NO_INFORMATION; rows at or
    over the limit only need to be known as such."""
    from osmag_copilot.sim import local_controller
    if compiled:
        _jit_or_skip()
    else:
        _no_jit(monkeypatch)
    cm = Costmap(render_level(hall_map, "1"), CostmapParams())
    rng = np.random.default_rng(6)
    for _ in range(100):
        cm.costs = rng.choice(np.array([0, 40, 200, INSCRIBED, LETHAL], dtype=np.uint8),
                              cm.shape, p=[0.6, 0.2, 0.19, 0.005, 0.005])
        px = rng.uniform(cm.origin[0] - 0.5, cm.origin[0] + cm.shape[1] * cm.resolution + 0.5,
                         (90, 15))
        py = rng.uniform(cm.origin[1] - 0.5, cm.origin[1] + 2.0, (90, 15))
        limit = int(rng.choice([INSCRIBED, LETHAL]))
        want = cm.cost_at(px.ravel(), py.ravel()).reshape(px.shape).max(axis=1)
        got = local_controller._worst_costs(cm, px, py, limit)
        assert np.array_equal(got < limit, want < limit)
        assert np.array_equal(got[want < limit], want[want < limit])


def test_a_drive_is_the_same_with_and_without_the_compiled_loops(demo_map, monkeypatch):
    """numba changes the speed, not the run: the same poses, scans and commands."""
    _jit_or_skip()

    def drive():
        sim = Simulator(demo_map, load_world(CLOSED_DOOR_WORLD, demo_map))
        sim.record_trace = True
        out = sim.drive("robot0", Goal(20.0, 11.5, 0.0, "2"))
        r = sim.robots["robot0"]
        return out, r.trace, r.scan.tolist(), (r.state.x, r.state.y, r.state.yaw)

    compiled = drive()
    _no_jit(monkeypatch)
    plain = drive()
    assert compiled[0].reached and compiled[0].length_m > 10.0
    assert compiled[1:] == plain[1:]
    assert (compiled[0].length_m, compiled[0].sim_s) == (plain[0].length_m, plain[0].sim_s)


def test_point_cost_is_cost_at(hall_map):
    cm = Costmap(render_level(hall_map, "1"), CostmapParams())
    rng = np.random.default_rng(2)
    xs = rng.uniform(cm.origin[0] - 1, cm.origin[0] + cm.shape[1] * cm.resolution + 1, 500)
    ys = rng.uniform(cm.origin[1] - 1, cm.origin[1] + cm.shape[0] * cm.resolution + 1, 500)
    assert [cm.point_cost(x, y) for x, y in zip(xs, ys)] == cm.cost_at(xs, ys).tolist()
    inside = (xs > cm.origin[0]) & (xs < cm.origin[0] + cm.shape[1] * cm.resolution) & \
        (ys > cm.origin[1]) & (ys < cm.origin[1] + cm.shape[0] * cm.resolution)
    got = cm.cost_at(xs[inside], ys[inside])              # all on the grid: the short way
    assert got.dtype == np.uint8
    assert got.tolist() == [cm.point_cost(x, y) for x, y in zip(xs[inside], ys[inside])]


def _cleared_by_every_beam(cm, x, y, world_angles, ranges):
    """The obstacle cells the clearing samples of all beams fall in (the march before
    beams were selected)."""
    p = cm.params
    reach = np.minimum(np.where(np.isfinite(ranges), ranges - cm.resolution,
                                p.raytrace_range), p.raytrace_range)
    t = np.arange(0.0, p.raytrace_range, 0.5 * cm.resolution)
    keep = t[None, :] < reach[:, None]
    px = (x + np.cos(world_angles)[:, None] * t[None, :])[keep]
    py = (y + np.sin(world_angles)[:, None] * t[None, :])[keep]
    r, c = cm.cells(px, py)
    ok = (r >= 0) & (r < cm.shape[0]) & (c >= 0) & (c < cm.shape[1])
    hit = np.zeros(cm.shape, dtype=bool)
    hit[r[ok], c[ok]] = True
    return hit & cm.obstacles


@pytest.mark.parametrize("beams", [360, 7, 90])
def test_clearing_along_the_selected_beams_clears_what_every_beam_clears(hall_map, beams):
    """Beams that see no obstacle cell are not marched; the cells cleared are the same,
    obstacles at the sensor, behind it, across the +-pi seam and out of range included."""
    rng = np.random.default_rng(beams)
    for trial in range(60):
        cm = Costmap(render_level(hall_map, "1"), CostmapParams(marking=False))
        x, y = rng.uniform(1.0, 19.0), rng.uniform(1.0, 7.0)
        k = int(rng.integers(1, 80))
        ox = np.concatenate([rng.uniform(0.5, 19.5, k), [x, x - 0.7, x + 0.03]])
        oy = np.concatenate([rng.uniform(0.5, 7.5, k), [y + 0.02, y, y]])
        r, c = cm.cells(ox[:k + (trial % 4)], oy[:k + (trial % 4)])
        mask = np.zeros(cm.shape, dtype=bool)
        mask[r, c] = True
        cm.set_obstacles(mask)
        yaw = rng.uniform(-math.pi, math.pi)
        angles = np.linspace(-math.pi, math.pi, beams, endpoint=beams == 7)
        ranges = rng.uniform(0.1, 8.0, beams)
        ranges[rng.random(beams) < 0.3] = np.inf
        before = cm.obstacles.copy()
        want = before & ~_cleared_by_every_beam(cm, x, y, angles + yaw, ranges)
        changed = cm.update(x, y, yaw, angles, ranges)
        assert np.array_equal(cm.obstacles, want)
        assert changed == bool((want != before).any())


def test_controller_linspace_is_numpys():
    from osmag_copilot.sim.local_controller import linspace
    rng = np.random.default_rng(1)
    cases = [(0.0, 0.0, 6), (1e-310, 3e-310, 15), (-1.5, 1.5, 15), (0.2, 0.2, 1),
             (0.3, 0.7, 2), (5e-324, 0.0, 4)]
    cases += [(float(a), float(b), int(n)) for a, b, n in
              zip(rng.normal(0, 1, 300), rng.normal(0, 1, 300), rng.integers(1, 30, 300))]
    for lo, hi, n in cases:
        assert np.array_equal(linspace(lo, hi, n), np.linspace(lo, hi, n)), (lo, hi, n)


def test_controller_target_is_the_first_plan_point_beyond_lookahead():
    rng = np.random.default_rng(5)
    ctl = LocalController(ControllerParams())
    for _ in range(200):
        n = int(rng.integers(1, 400))
        ctl.set_plan(np.cumsum(rng.normal(0.0, 0.04, (n, 2)) + [0.03, 0.0], axis=0), None)
        x, y = ctl.path[int(rng.integers(0, n))] + rng.normal(0.0, 0.3, 2)
        got = ctl._target(x, y)
        rest = ctl.path[ctl._index:]                    # from the progress it found
        far = np.nonzero(np.hypot(rest[:, 0] - x, rest[:, 1] - y) >= ctl.p.lookahead)[0]
        assert np.array_equal(got, rest[far[0]] if far.size else rest[-1])
