"""Simulator world: world files, the true world, LiDAR ray casting, kinematics."""
import importlib.util
import math
import sys

import numpy as np
import pytest

from conftest import build_xml, rect
from osmag_copilot import parse
from osmag_copilot.errors import WorldError
from osmag_copilot.sim import SimError, Simulator, parse_world
from osmag_copilot.sim import lidar as lidar_module
from osmag_copilot.sim.lidar import cast, cast_marching
from osmag_copilot.sim.robot import RobotState, footprint_free, step
from osmag_copilot.sim.world import LidarSpec, TrueWorld

HALL = rect(0, 0, 10, 6)
EAST = rect(10, 0, 14, 6)


@pytest.fixture(scope="module")
def box_map():
    return parse(build_xml([("hall", HALL, {}), ("east", EAST, {})],
                           [("door", (10, 2.5), (10, 3.5), "hall", "east", {})]))


def world(box_map, **doc):
    doc.setdefault("robot", {"start": {"x": 2.0, "y": 3.0, "level": "1"}})
    return parse_world(doc, box_map)


def test_world_file_errors_name_the_problem(box_map):
    with pytest.raises(WorldError, match="lidar/beams"):
        world(box_map, lidar={"beams": 0})
    with pytest.raises(WorldError, match="closed_passages"):
        world(box_map, closed_passages=["no such door"])
    with pytest.raises(WorldError, match="no level '7'"):
        world(box_map, robot={"start": {"x": 1, "y": 1, "level": 7}})
    with pytest.raises(WorldError, match="unique"):
        world(box_map, robots=[{"name": "a"}, {"name": "a"}])
    with pytest.raises(SimError, match="overlaps a wall"):
        Simulator(box_map, world(box_map, robot={"start": {"x": 0.05, "y": 3, "level": "1"}}))


def test_start_by_area_name(box_map):
    w = world(box_map, robot={"start": {"area": "east", "yaw": 1.0}})
    assert (w.robots[0].start.x, w.robots[0].start.y) == pytest.approx((12.0, 3.0))
    assert w.robots[0].start.level == "1" and w.robots[0].start.yaw == 1.0


def test_closed_door_and_boxes_are_solid_in_the_true_world(box_map):
    open_ = TrueWorld(box_map, world(box_map)).level("1")
    shut = TrueWorld(box_map, world(box_map, closed_passages=["door"],
                                    obstacles=[{"level": "1", "x": 5, "y": 3}])).level("1")
    assert open_.clearance_at(10.0, 3.0) > 0.3       # the door gap is free
    assert shut.clearance_at(10.0, 3.0) == 0.0       # closed: wall
    assert shut.clearance_at(5.0, 3.0) == 0.0 and open_.clearance_at(5.0, 3.0) > 2.0


def test_lidar_ranges_against_known_geometry(box_map):
    truth = TrueWorld(box_map, world(box_map)).level("1")
    spec = LidarSpec(beams=4, fov_deg=360, range_max=6.0)     # angles -pi, -pi/2, 0, pi/2
    r = cast(truth, 7.0, 3.0, 0.0, spec)
    wall = 0.075                                              # half the drawn wall
    assert math.isinf(r[0])                                   # 6.9 m west: beyond range
    assert r[1] == pytest.approx(3.0 - wall, abs=0.06)        # south wall
    assert r[3] == pytest.approx(3.0 - wall, abs=0.06)        # north wall
    assert math.isinf(r[2])                        # east through the door: 7 m, too far
    assert cast(truth, 7.0, 1.0, 0.0, spec)[2] == pytest.approx(3.0 - wall, abs=0.06)
    r = cast(truth, 7.0, 1.0, math.pi / 2, spec)               # turned: beam 2 points north
    assert r[2] == pytest.approx(5.0 - wall, abs=0.06)


def test_sphere_tracing_agrees_with_plain_marching(box_map):
    truth = TrueWorld(box_map, world(box_map, obstacles=[
        {"level": "1", "x": 4, "y": 2, "width": 1, "depth": 0.4, "yaw": 0.5}])).level("1")
    spec = LidarSpec(beams=360, noise_std=0.0)
    rng = np.random.default_rng(3)
    for _ in range(20):
        x, y = rng.uniform(0.5, 13.5), rng.uniform(0.5, 5.5)
        if truth.clearance_at(x, y) < 0.2:
            continue
        yaw = rng.uniform(-math.pi, math.pi)
        fast, slow = cast(truth, x, y, yaw, spec), cast_marching(truth, x, y, yaw, spec)
        with np.errstate(invalid="ignore"):           # inf - inf
            same = (np.isinf(fast) & np.isinf(slow)) | (np.abs(fast - slow) <= 0.08)
        # Only rays grazing a corner may differ: the two sample it at other points.
        assert np.mean(same) >= 0.97


def test_lidar_noise_is_seeded(box_map):
    truth = TrueWorld(box_map, world(box_map)).level("1")
    spec = LidarSpec(noise_std=0.02)
    a = cast(truth, 7, 3, 0, spec, np.random.default_rng(5))
    b = cast(truth, 7, 3, 0, spec, np.random.default_rng(5))
    c = cast(truth, 7, 3, 0, spec, None)
    assert np.array_equal(a, b, equal_nan=True)
    finite = np.isfinite(a)
    assert 0.005 < np.std(a[finite] - c[finite]) < 0.04


def test_unicycle_respects_acceleration_and_integrates_arcs(box_map):
    truth = TrueWorld(box_map, world(box_map)).level("1")
    spec = world(box_map).robots[0]                  # acc_lim_x 1.0, max_vel_x 0.8
    s = RobotState(2.0, 3.0, 0.0, "1")
    for _ in range(100):                             # 2 s at 0.5 m/s, 0.5 s ramp
        assert step(s, 0.5, 0.0, 0.02, spec, truth)
    assert s.x == pytest.approx(2.0 + 0.5 * 2.0 - 0.5 * 0.5 * 0.5, abs=0.02)
    assert s.y == pytest.approx(3.0) and s.v == pytest.approx(0.5)
    s = RobotState(5.0, 2.0, 0.0, "1", v=0.5, w=0.5)     # radius 1 m circle
    for _ in range(int(round(math.pi / 0.5 / 0.01))):    # half a turn
        step(s, 0.5, 0.5, 0.01, spec, truth)
    assert (s.x, s.y) == pytest.approx((5.0, 4.0), abs=0.02)
    assert abs(abs(s.yaw) - math.pi) < 0.02
    s = RobotState(5.0, 3.0, 0.0, "1")
    step(s, 5.0, 9.0, 0.02, spec, truth)
    assert s.v == pytest.approx(spec.acc_lim_x * 0.02)
    assert s.w == pytest.approx(spec.acc_lim_theta * 0.02)


def test_collision_stops_the_robot_at_the_wall(box_map):
    sim = Simulator(box_map, world(box_map, robot={"start": {"x": 7.0, "y": 1.0, "level": "1",
                                                             "yaw": 0.0}}))
    r = sim.robots["robot0"]
    truth = sim.truth.level("1")
    for _ in range(600):                  # 12 s at full speed east, into the wall at x=10
        sim.set_cmd_vel("robot0", 0.8, 0.0)
        sim.step()
        assert footprint_free(truth, r.state.x, r.state.y, r.spec.radius)
    assert r.collisions > 0 and r.state.v == 0.0
    assert 9.5 < r.state.x < 10.0 - r.spec.radius


def test_watchdog_stops_when_commands_stop(box_map):
    sim = Simulator(box_map, world(box_map))
    r = sim.robots["robot0"]
    sim.set_cmd_vel("robot0", 0.5, 0.0)
    sim.run(lambda: False, 0.3)
    assert r.state.v > 0.2
    sim.run(lambda: False, 1.5)              # cmd_vel_timeout 0.5 s, then decelerate
    assert r.state.v == 0.0
    x = r.state.x
    sim.run(lambda: False, 1.0)
    assert r.state.x == x


def _cast_stepping(level, x, y, yaw, spec):
    """The ray march as it was before the per-floor step table: each step computed from
    the clearance at the ray's tip (no noise, no range clipping)."""
    angles = spec.angles + yaw
    inv = 1.0 / level.resolution
    cols = level.solid.shape[1]
    flat = level.clearance.ravel()
    fx, fy = (x - level.origin[0]) * inv, (y - level.origin[1]) * inv
    ddx, ddy = np.cos(angles), np.sin(angles)
    t, out, idx = np.zeros(len(angles)), np.full(len(angles), np.inf), np.arange(len(angles))
    while idx.size:
        cell = (fy + t * ddy).astype(np.intp) * cols + (fx + t * ddx).astype(np.intp)
        d = flat[cell]
        hit = d <= 0.0
        out[idx[hit]] = t[hit] * level.resolution
        idx, t, ddx, ddy, d = idx[~hit], t[~hit], ddx[~hit], ddy[~hit], d[~hit]
        d *= inv
        d -= 1.0
        t += np.maximum(d, 0.5)
        live = t <= spec.range_max * inv
        idx, t, ddx, ddy = idx[live], t[live], ddx[live], ddy[live]
    return out


_TRACERS = {"numpy": None, "python": lidar_module.sphere_trace,
            "compiled": lidar_module._SPHERE_TRACE}


@pytest.mark.parametrize("tracer,vector_rays,sort_every", [
    ("numpy", 0, 1), ("numpy", 0, 3), ("numpy", 64, 3), ("numpy", 64, 5),
    ("numpy", 10_000, 1), ("python", 0, 1), ("compiled", 0, 1)])
def test_step_table_gives_the_same_ranges_to_the_bit(demo_map, monkeypatch, tracer,
                                                     vector_rays, sort_every):
    """Whether the rays are traced all in numpy (done rays sorted out at every step or
    every few), all one by one, the mix the simulator uses without numba, or in numba's
    compiled loop, the ranges are the old march's to the bit."""
    if tracer == "compiled" and _TRACERS[tracer] is None:
        pytest.skip("numba is not installed (or OSMAG_NO_JIT is set)")
    monkeypatch.setattr(lidar_module, "_SPHERE_TRACE", _TRACERS[tracer])
    monkeypatch.setattr(lidar_module, "VECTOR_RAYS", vector_rays)
    monkeypatch.setattr(lidar_module, "SORT_EVERY", sort_every)
    world = TrueWorld(demo_map, parse_world({}, demo_map))
    level = world.level("1")
    spec = LidarSpec(noise_std=0.0, range_min=0.0)
    free = np.argwhere(level.clearance > 0.3)
    rng = np.random.default_rng(4)
    for r, c in free[rng.choice(len(free), 60)]:
        x = level.origin[0] + (c + 0.5) * level.resolution
        y = level.origin[1] + (r + 0.5) * level.resolution
        yaw = rng.uniform(-math.pi, math.pi)
        want = _cast_stepping(level, x, y, yaw, spec)
        want[want > spec.range_max] = np.inf
        assert np.array_equal(cast(level, x, y, yaw, spec), want)


def test_a_robot_at_rest_scans_as_if_each_scan_were_cast_afresh(box_map):
    """The simulator keeps the noiseless scan of an unchanged pose: the scans it
    publishes must equal fresh casts drawing from the same noise stream."""
    sim = Simulator(box_map, world(box_map))
    robot = sim.robots["robot0"]
    rng = np.random.default_rng(robot.spec.lidar.seed)
    rng.bit_generator.state = robot.rng.bit_generator.state      # the same stream
    truth = sim.truth.level(robot.state.level)
    scans = []
    for _ in range(40):                       # 4 s at rest: 40 scans at 10 Hz and more
        before = robot.scan_time
        sim.step()
        if robot.scan_time != before:
            s = robot.state
            want = cast(truth, s.x, s.y, s.yaw, robot.spec.lidar, rng)
            assert np.array_equal(robot.scan, want, equal_nan=True)
            scans.append(robot.scan.copy())
    assert len(scans) >= 3 and not np.array_equal(scans[0], scans[1])   # fresh noise


def test_osmag_no_jit_switches_the_compiled_loops_off(monkeypatch):
    from osmag_copilot.sim import jit
    monkeypatch.setenv("OSMAG_NO_JIT", "1")
    assert not jit.enabled() and jit.compiled(lidar_module.sphere_trace) is None
    monkeypatch.setenv("OSMAG_NO_JIT", "0")
    assert jit.enabled() == (importlib.util.find_spec("numba") is not None)


def test_a_numba_that_does_not_import_leaves_the_plain_loop(monkeypatch, caplog):
    """A broken numba install is not a crash: the loop runs as plain Python, with the
    same values, and says so once."""
    from osmag_copilot.sim import jit
    monkeypatch.delenv("OSMAG_NO_JIT", raising=False)
    monkeypatch.setattr(jit, "enabled", lambda: True)
    kernel = jit.compiled(lidar_module.sphere_trace)
    monkeypatch.setitem(sys.modules, "numba", None)          # import numba fails
    clearance = np.full(100, np.float32(0.2))
    clearance[:10] = clearance[-10:] = 0.0
    ddx, ddy = np.ones(2), np.zeros(2)
    out = np.full(2, np.inf)
    with caplog.at_level("WARNING"):
        kernel(clearance, 100, 15.5, 0.5, 200.0, 0.05, np.float32(20.0), ddx, ddy, out)
    assert "numba does not import" in caplog.text
    want = np.full(2, np.inf)
    lidar_module.sphere_trace(clearance, 100, 15.5, 0.5, 200.0, 0.05, np.float32(20.0),
                              ddx, ddy, want)
    assert np.array_equal(out, want) and np.isfinite(out).all()
