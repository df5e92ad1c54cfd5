"""The stage-style simulator: robots, their LiDAR and move_base, stepped on one clock.

Everything runs in-process; the ``stage_sim`` node only converts messages. Time is
simulated: :meth:`Simulator.step` advances one physics tick, so the simulator runs as
fast as the computation allows unless a caller paces it.
"""
from __future__ import annotations

import functools
import math
import time
from dataclasses import dataclass, field, replace
from typing import Callable, Dict, Iterable, List, Optional, Tuple

import numpy as np
from shapely.geometry import Point

from ..map.area import VerticalKind
from ..errors import OsmAgError
from ..planning.occupancy_grid import OccupancyGrid
from ..map.osmag_map import OsmAgMap
from .lidar import add_noise, cast
from .move_base import Goal, GoalStatus, MoveBase, MoveBaseParams
from .robot import RobotState, footprint_free, step
from .world import RobotSpec, TrueWorld, WorldConfig


_EPS = 1e-9                 # clock comparisons: periods are sums of physics ticks
ELEVATOR_REACH = 1.0        # m: a robot at an elevator's door may step in and ride


class SimError(OsmAgError):
    """A simulator request cannot be carried out (unknown robot, pose in a wall)."""


@dataclass
class SimRobot:
    """One simulated robot: ground truth, last scan, its move_base and its bookkeeping."""

    spec: RobotSpec
    state: RobotState
    move_base: MoveBase
    rng: np.random.Generator
    cmd: Tuple[float, float] = (0.0, 0.0)
    cmd_time: float = -math.inf
    scan: Optional[np.ndarray] = None
    scan_time: float = -math.inf
    clean_scan: Optional[Tuple[tuple, np.ndarray]] = None   # the last pose's noiseless scan
    next_scan: float = 0.0
    next_control: float = 0.0
    distance: float = 0.0
    collisions: int = 0
    area: Optional[str] = None
    area_key: Optional[Tuple[int, int, str]] = None
    riding: Optional[Tuple[float, str]] = None
    restriction: Optional[Tuple[frozenset, frozenset]] = None
    scan_ms: List[float] = field(default_factory=list)
    trace: List[Tuple[float, float, str]] = field(default_factory=list)


@dataclass(frozen=True)
class DriveOutcome:
    """What one move_base goal came to (the ``simulate`` CLI's JSON)."""

    reached: bool
    reason: str
    length_m: float
    sim_s: float
    wall_s: float


class Simulator:
    """A building, its true state, and the robots in it."""

    def __init__(self, osm_map: OsmAgMap, world: WorldConfig,
                 params: Optional[MoveBaseParams] = None,
                 external_maps: bool = False,
                 robot_params: Optional[Dict[str, MoveBaseParams]] = None) -> None:
        """``external_maps`` True: static maps come only via :meth:`set_static_map`
        (the ROS node feeds them from the ``map`` topic)."""
        self.map, self.config = osm_map, world
        self.truth = TrueWorld(osm_map, world)
        self.dt = 1.0 / world.physics_rate
        self.time = 0.0
        self.external_maps = external_maps
        self.record_trace = False       # True: each robot's pose at every scan (odometry)
        self.robots: Dict[str, SimRobot] = {}
        for i, spec in enumerate(world.robots):
            p = (robot_params or {}).get(spec.name) or params or MoveBaseParams()
            self.add_robot(spec, p, seed=spec.lidar.seed + i)

    # --- robots -----------------------------------------------------------------------
    def add_robot(self, spec: RobotSpec, params: MoveBaseParams, seed: int = 0) -> SimRobot:
        if spec.name in self.robots:
            raise SimError(f"a robot named {spec.name!r} exists already")
        s = spec.start
        c = params.controller
        params = replace(params, costmap=replace(params.costmap, robot_radius=spec.radius),
                         controller=replace(c, max_vel_x=min(c.max_vel_x, spec.max_vel_x),
                                            max_vel_theta=min(c.max_vel_theta,
                                                              spec.max_vel_theta),
                                            acc_lim_x=min(c.acc_lim_x, spec.acc_lim_x),
                                            acc_lim_theta=min(c.acc_lim_theta,
                                                              spec.acc_lim_theta)))
        robot = SimRobot(spec, RobotState(s.x, s.y, s.yaw, s.level), None,  # type: ignore
                         np.random.default_rng(seed))
        robot.move_base = MoveBase(params, functools.partial(self._believed_map, robot))
        self.robots[spec.name] = robot
        self._check_pose(robot, s.x, s.y, s.level)
        robot.area = self._area_of(robot)
        return robot

    def robot(self, name: str) -> SimRobot:
        try:
            return self.robots[name]
        except KeyError:
            raise SimError(f"no robot {name!r}; robots: {sorted(self.robots)}") from None

    def _check_pose(self, robot: SimRobot, x: float, y: float, level: str) -> None:
        if level not in self.map.levels:
            raise SimError(f"no level {level!r} in the map (levels {self.map.levels})")
        if not footprint_free(self.truth.level(level), x, y, robot.spec.radius):
            raise SimError(f"robot {robot.spec.name}: pose ({x:.2f}, {y:.2f}) on level "
                           f"{level} overlaps a wall or obstacle")

    def teleport(self, name: str, x: float, y: float, yaw: float,
                 level: Optional[str] = None, clear_costmaps: bool = False) -> None:
        """Put a robot somewhere free, stopped, with no goal (for trials)."""
        robot = self.robot(name)
        if not all(math.isfinite(v) for v in (x, y, yaw)):
            raise SimError(f"teleport pose ({x}, {y}, {yaw}) is not finite")
        level = robot.state.level if level is None else level
        self._check_pose(robot, x, y, level)
        robot.move_base.cancel()
        robot.state = RobotState(x, y, yaw, level)
        robot.cmd, robot.riding = (0.0, 0.0), None
        robot.area = self._area_of(robot, force=True)
        if clear_costmaps:
            robot.move_base.clear_costmaps()

    # --- maps the robots believe --------------------------------------------------------
    def _believed_map(self, robot: SimRobot, level: str) -> Optional[OccupancyGrid]:
        if self.external_maps or level not in self.map.levels:
            return None
        raster = self.truth.raster(level)
        if robot.restriction is None:
            return raster.grid()
        areas, passages = robot.restriction
        return raster.grid(areas, passages)

    def restrict(self, name: str, areas: Iterable[str], passages: Iterable[str]) -> None:
        """Give a robot's move_base the restricted map: only these areas and passages."""
        robot = self.robot(name)
        robot.restriction = (frozenset(areas), frozenset(passages))
        self._refresh_maps(robot)

    def reset_map(self, name: str) -> None:
        robot = self.robot(name)
        robot.restriction = None
        self._refresh_maps(robot)

    def _refresh_maps(self, robot: SimRobot) -> None:
        for level in robot.move_base.levels_loaded:
            grid = self._believed_map(robot, level)
            if grid is not None:
                robot.move_base.set_static_map(grid)

    def set_static_map(self, name: str, grid: OccupancyGrid) -> None:
        self.robot(name).move_base.set_static_map(grid)

    # --- commands ---------------------------------------------------------------------
    def send_goal(self, name: str, goal: Goal) -> None:
        """A move_base goal (move_base aborts a non-finite one at once)."""
        robot = self.robot(name)
        robot.move_base.set_goal(goal, self.time)
        robot.next_control = self.time
        if goal.level is not None and goal.level not in self.map.levels:
            robot.move_base.abort(f"the goal's level {goal.level!r} is not in the map "
                                  f"(levels {self.map.levels})")

    def set_cmd_vel(self, name: str, v: float, w: float) -> None:
        """An external velocity command (teleoperation); ignored while a goal is active."""
        robot = self.robot(name)
        if not (math.isfinite(v) and math.isfinite(w)):
            return                                   # a NaN command is no command
        if robot.move_base.status is not GoalStatus.ACTIVE:
            robot.cmd, robot.cmd_time = (v, w), self.time

    # --- the clock --------------------------------------------------------------------
    def step(self) -> None:
        """Advance every robot by one physics tick."""
        self.time += self.dt
        for robot in self.robots.values():
            self._step_robot(robot)

    def _step_robot(self, robot: SimRobot) -> None:
        now = self.time
        if robot.riding is not None:
            arrive, level = robot.riding
            if now >= arrive:
                robot.state.level, robot.riding = level, None
                robot.move_base.ride_request = None
                robot.area = self._area_of(robot, force=True)
            return
        truth = self.truth.level(robot.state.level)
        if now - robot.cmd_time > self.config.cmd_vel_timeout:
            robot.cmd = (0.0, 0.0)         # the watchdog: no fresh command, stop
        x0, y0 = robot.state.x, robot.state.y
        if not step(robot.state, robot.cmd[0], robot.cmd[1], self.dt, robot.spec, truth):
            robot.collisions += 1
        robot.distance += math.hypot(robot.state.x - x0, robot.state.y - y0)
        if now >= robot.next_scan - _EPS:
            robot.next_scan = max(robot.next_scan + 1.0 / robot.spec.lidar.rate, now)
            self._scan(robot, truth)
        if now >= robot.next_control - _EPS and robot.move_base.status is GoalStatus.ACTIVE:
            mb = robot.move_base
            robot.next_control = max(robot.next_control + 1.0 / mb.p.controller_frequency,
                                     now)
            s = robot.state
            v, w = mb.tick(now, s.x, s.y, s.yaw, s.v, s.w, s.level, robot.spec.radius)
            robot.cmd, robot.cmd_time = (v, w), now
            if mb.ride_request is not None:
                self._start_ride(robot, mb.ride_request)

    def _scan(self, robot: SimRobot, truth) -> None:
        s = robot.state
        t0 = time.perf_counter()
        key = (id(truth), s.x, s.y, s.yaw)
        if robot.clean_scan is None or robot.clean_scan[0] != key:   # a robot at rest
            robot.clean_scan = (key, cast(truth, s.x, s.y, s.yaw, robot.spec.lidar))
        robot.scan = add_noise(robot.clean_scan[1].copy(), robot.spec.lidar, robot.rng)
        robot.scan_ms.append((time.perf_counter() - t0) * 1e3)
        robot.scan_time = self.time
        robot.area = self._area_of(robot)
        if self.record_trace:
            robot.trace.append((s.x, s.y, s.level))
        robot.move_base.on_scan(s.x, s.y, s.yaw, s.level, robot.spec.lidar.angles,
                                robot.scan, self.time)

    def _area_of(self, robot: SimRobot, force: bool = False) -> Optional[str]:
        """The area the robot stands in, re-checked once it moved 5 cm or changed floor."""
        s = robot.state
        key = (round(s.x / 0.05), round(s.y / 0.05), s.level)
        if not force and key == robot.area_key:
            return robot.area
        robot.area_key = key
        if robot.area is not None and s.level in self.map.levels_of(robot.area) and \
                self.map.areas[robot.area].contains_xy(s.x, s.y):
            return robot.area
        return self.map.area_at(s.x, s.y, s.level)

    def ride(self, name: str, level: str, lift: Optional[str] = None) -> str:
        """Start an elevator ride to ``level`` (the RideElevator action); returns the
        elevator's area id. SimError when the robot is in no elevator reaching ``level``
        (or not in ``lift``), or the car opens onto no free space there."""
        robot = self.robot(name)
        s = robot.state
        if level not in self.map.levels:
            raise SimError(f"no level {level!r} in the map (levels {self.map.levels})")
        if robot.riding is not None:
            raise SimError("the robot is already riding")
        if level == s.level:
            raise SimError(f"the robot is already on level {level}")
        elevator = self._elevator_at(s.x, s.y, s.level, level)
        if elevator is None or (lift and lift not in (elevator, self.map.display(elevator),
                                                      self.map.areas[elevator].name)):
            raise SimError(f"the robot on level {s.level} is not inside "
                           f"{'elevator ' + lift if lift else 'an elevator'} reaching "
                           f"level {level}")
        robot.move_base.cancel()
        why = self._board(robot, elevator, level)
        if why:
            raise SimError(why)
        return elevator

    def riding(self, name: str) -> bool:
        return self.robot(name).riding is not None

    def _start_ride(self, robot: SimRobot, level: str) -> None:
        """Ride the elevator the robot is in (or stands at the door of, within
        ``ELEVATOR_REACH``) to ``level``; it goes on from the same x, y there."""
        s = robot.state
        elevator = self._elevator_at(s.x, s.y, s.level, level)
        if elevator is None:
            robot.move_base.abort(f"the goal is on level {level}, the robot is on level "
                                  f"{s.level} and not inside an elevator that reaches it")
            return
        why = self._board(robot, elevator, level)
        if why:
            robot.move_base.abort(why)

    def _board(self, robot: SimRobot, elevator: str, level: str) -> str:
        """Step into the car and start riding; the reason when it cannot."""
        s = robot.state
        ax, ay = self.map.areas[elevator].anchor()      # it steps into the car
        if footprint_free(self.truth.level(s.level), ax, ay, robot.spec.radius) and \
                footprint_free(self.truth.level(level), ax, ay, robot.spec.radius):
            robot.distance += math.hypot(ax - s.x, ay - s.y)
            s.x, s.y = ax, ay
            if self.record_trace:
                robot.trace.append((s.x, s.y, s.level))
        if not footprint_free(self.truth.level(level), s.x, s.y, robot.spec.radius):
            return (f"elevator {self.map.display(elevator)} does not open onto free space "
                    f"at ({s.x:.2f}, {s.y:.2f}) on level {level}")
        robot.cmd, s.v, s.w = (0.0, 0.0), 0.0, 0.0
        robot.riding = (self.time + self.config.elevator_ride_time, level)
        return ""

    def _elevator_at(self, x: float, y: float, level: str, target: str) -> Optional[str]:
        point = Point(x, y)
        best, best_d = None, ELEVATOR_REACH
        for a in self.map.leaves_on_level(level):
            area = self.map.areas[a]
            if area.vertical is not VerticalKind.ELEVATOR:
                continue
            serves = target in self.map.levels_of(a) or any(
                self.map.areas[b].vertical is VerticalKind.ELEVATOR and
                self.map.areas[b].polygon.intersects(area.polygon)
                for b in self.map.leaves_on_level(target))
            d = area.polygon.distance(point)
            if serves and d <= best_d:
                best, best_d = a, d
        return best

    def run(self, until: Callable[[], bool], timeout_s: float) -> bool:
        """Step until ``until()`` holds or ``timeout_s`` of simulated time pass."""
        end = self.time + timeout_s
        while self.time < end:
            if until():
                return True
            self.step()
        return until()

    def drive(self, name: str, goal: Goal, timeout_s: float = 600.0) -> DriveOutcome:
        """Send one goal and run until move_base ends it (or the timeout)."""
        robot = self.robot(name)
        t0_wall, t0_sim, d0 = time.perf_counter(), self.time, robot.distance
        self.send_goal(name, goal)
        mb = robot.move_base
        done = self.run(lambda: mb.status is not GoalStatus.ACTIVE, timeout_s)
        if not done:
            mb.abort(f"timeout: goal not reached in {timeout_s:.0f} s of simulated time")
        return DriveOutcome(mb.status is GoalStatus.SUCCEEDED, mb.text,
                            round(robot.distance - d0, 3), round(self.time - t0_sim, 3),
                            round(time.perf_counter() - t0_wall, 3))
