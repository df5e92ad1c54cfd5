"""move_base in-process: goal handling, global planning, control, patience and abort reasons.

Driven by the simulator clock: :meth:`MoveBase.on_scan` feeds the obstacle layer and
:meth:`MoveBase.tick` (controller_frequency) returns the velocity command. Results mirror
move_base_msgs/MoveBaseAction: SUCCEEDED within the goal tolerance, ABORTED with a reason,
PREEMPTED on cancel.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from enum import Enum
from typing import Any, Callable, Dict, Optional, Tuple

import numpy as np

from ..planning.occupancy_grid import OccupancyGrid
from .costmap import INSCRIBED, Costmap, CostmapParams
from .global_planner import PlannerParams, PlanOutcome, make_plan
from .local_controller import ControllerParams, LocalController


class GoalStatus(Enum):
    """actionlib_msgs/GoalStatus values that the simulator produces."""

    PENDING = 0
    ACTIVE = 1
    PREEMPTED = 2
    SUCCEEDED = 3
    ABORTED = 4


@dataclass(frozen=True)
class Goal:
    x: float
    y: float
    yaw: Optional[float]
    level: Optional[str] = None        # None: the robot's current level


@dataclass(frozen=True)
class MoveBaseParams:
    """move_base's own parameters (same names) plus its plugins' parameter groups."""

    planner_frequency: float = 0.0
    planner_patience: float = 5.0
    controller_frequency: float = 10.0
    controller_patience: float = 15.0
    oscillation_timeout: float = 20.0
    oscillation_distance: float = 0.5
    recovery_behavior_enabled: bool = True
    conservative_reset_dist: float = 3.0
    blocked_check_distance: float = 4.0
    costmap: CostmapParams = field(default_factory=CostmapParams)
    planner: PlannerParams = field(default_factory=PlannerParams)
    controller: ControllerParams = field(default_factory=ControllerParams)


MapSource = Callable[[str], Optional[OccupancyGrid]]
ParamGetter = Callable[[str, Any], Any]

#: Where each parameter group lives under the move_base namespace (as in a ROS config).
PARAM_GROUPS = {"costmap": "global_costmap/", "planner": "GlobalPlanner/",
                "controller": "TrajectoryPlannerROS/"}


def _read(cls, get: ParamGetter, prefix: str):
    values = {}
    for f in fields(cls):
        default = getattr(cls(), f.name)
        if f.name in PARAM_GROUPS:
            values[f.name] = _read(type(default), get, prefix + PARAM_GROUPS[f.name])
            continue
        value = get(prefix + f.name, default)
        values[f.name] = type(default)(value) if default is not None else value
    return cls(**values)


def params_from(get: ParamGetter, prefix: str = "") -> "MoveBaseParams":
    """MoveBaseParams from a getter such as ``rospy.get_param`` (move_base's layout:
    ``planner_patience``, ``global_costmap/inflation_radius``,
    ``TrajectoryPlannerROS/max_vel_x``, ``GlobalPlanner/default_tolerance``)."""
    return _read(MoveBaseParams, get, prefix)


class MoveBase:
    """One robot's navigation stack."""

    def __init__(self, params: MoveBaseParams, static_map: MapSource) -> None:
        self.p = params
        self._static_map = static_map
        self._costmaps: Dict[str, Costmap] = {}
        self.controller = LocalController(params.controller)
        self.goal: Optional[Goal] = None
        self.status = GoalStatus.PENDING
        self.text = ""
        self.plan: Optional[PlanOutcome] = None
        self.ride_request: Optional[str] = None
        self.plans_made = 0
        self._next_update = -math.inf
        self._reset_timers(0.0)

    def _reset_timers(self, now: float) -> None:
        self._plan_fail_since: Optional[float] = None
        self._control_fail_since: Optional[float] = None
        self._progress_pose: Optional[Tuple[float, float]] = None
        self._progress_time = now
        self._last_plan_time = -math.inf
        self._recovered = False
        self._need_plan = True

    # --- maps -------------------------------------------------------------------------
    def costmap(self, level: str) -> Optional[Costmap]:
        """The costmap of ``level``, built from the static map on first use."""
        if level not in self._costmaps:
            grid = self._static_map(level)
            if grid is None:
                return None
            self._costmaps[level] = Costmap(grid, self.p.costmap)
        return self._costmaps[level]

    @property
    def levels_loaded(self) -> Tuple[str, ...]:
        """Levels whose costmap exists (their static map has been used)."""
        return tuple(self._costmaps)

    def set_static_map(self, grid: OccupancyGrid) -> None:
        """A new static map for its level (obstacle observations there are kept)."""
        old = self._costmaps.get(grid.level)
        new = Costmap(grid, self.p.costmap)
        if old is not None and old.shape == new.shape and old.origin == new.origin:
            new.set_obstacles(old.obstacles)
        self._costmaps[grid.level] = new
        self._need_plan = True

    def clear_costmaps(self) -> None:
        """Forget every obstacle observation (move_base/clear_costmaps)."""
        for cm in self._costmaps.values():
            cm.clear_obstacles()
        self._need_plan = True

    # --- goals ------------------------------------------------------------------------
    def set_goal(self, goal: Goal, now: float) -> None:
        """Accept a new goal, preempting any active one (a malformed one aborts at once)."""
        self.goal, self.status, self.text = goal, GoalStatus.ACTIVE, ""
        self.plan, self.ride_request = None, None
        self._reset_timers(now)
        coords = (goal.x, goal.y) + (() if goal.yaw is None else (goal.yaw,))
        if not all(math.isfinite(v) for v in coords):
            self.abort(f"the goal has non-finite coordinates {coords}")

    def cancel(self) -> None:
        if self.status is GoalStatus.ACTIVE:
            self.status, self.text = GoalStatus.PREEMPTED, "goal cancelled"
        self.ride_request = None

    def abort(self, reason: str) -> None:
        self.status, self.text, self.ride_request = GoalStatus.ABORTED, reason, None

    def make_plan(self, start: Tuple[float, float], goal: Tuple[float, float],
                  level: str, radius: float) -> PlanOutcome:
        """A plan without executing it (move_base/make_plan)."""
        cm = self.costmap(level)
        if cm is None:
            return PlanOutcome(False, np.zeros((0, 2)), f"no static map for level {level}")
        return make_plan(cm, start, goal, radius, self.p.planner)

    # --- the loop ---------------------------------------------------------------------
    def on_scan(self, x: float, y: float, yaw: float, level: str, angles: np.ndarray,
                ranges: np.ndarray, now: float) -> None:
        """Feed a scan; the costmap takes one at most every 1/update_frequency s."""
        if now < self._next_update:
            return
        self._next_update = now + 1.0 / self.p.costmap.update_frequency
        cm = self.costmap(level)
        if cm is not None and cm.update(x, y, yaw, angles, ranges):
            self._check_blocked(cm, x, y)

    def _check_blocked(self, cm: Costmap, x: float, y: float) -> None:
        if self.plan is None or not self.plan.ok:
            return
        i = self.controller.progress_index(x, y)
        ahead = self.plan.path[i:]
        if len(ahead) == 0:
            return
        step = np.hypot(*np.diff(ahead, axis=0).T) if len(ahead) > 1 else np.zeros(0)
        n = int(np.searchsorted(np.cumsum(step), self.p.blocked_check_distance)) + 1
        pts = ahead[:n]
        if (cm.cost_at(pts[:, 0], pts[:, 1]) >= INSCRIBED).any():
            self._need_plan = True

    def tick(self, now: float, x: float, y: float, yaw: float, v: float, w: float,
             level: str, radius: float) -> Tuple[float, float]:
        """One controller cycle; returns (v, w) to command."""
        if self.status is not GoalStatus.ACTIVE or self.goal is None:
            return 0.0, 0.0
        goal = self.goal
        if goal.level is not None and goal.level != level:
            self.ride_request = goal.level
            return 0.0, 0.0
        cm = self.costmap(level)
        if cm is None:
            return self._plan_failed(now, f"no static map for level {level}")
        dt = 1.0 / self.p.controller_frequency
        if self.p.planner_frequency > 0 and \
                now - self._last_plan_time >= 1.0 / self.p.planner_frequency:
            self._need_plan = True
        if self._need_plan:
            outcome = make_plan(cm, (x, y), (goal.x, goal.y), radius, self.p.planner)
            self._last_plan_time = now
            self.plans_made += 1
            if not outcome.ok:
                return self._plan_failed(now, outcome.reason, cm, x, y)
            self.plan, self._need_plan, self._plan_fail_since = outcome, False, None
            self.controller.set_plan(outcome.path, goal.yaw)
        cmd = self.controller.compute(x, y, yaw, v, w, cm, dt)
        if cmd.reached:
            self.status, self.text = GoalStatus.SUCCEEDED, "goal reached"
            return 0.0, 0.0
        if not cmd.ok:
            if self._control_fail_since is None:
                self._control_fail_since = now
            self._need_plan = True
            if now - self._control_fail_since > self.p.controller_patience:
                self.abort(f"the local controller found no admissible velocity for "
                           f"{self.p.controller_patience:.1f} s (controller_patience)")
            return 0.0, 0.0
        self._control_fail_since = None
        return self._watch_progress(now, x, y, cm, cmd.v, cmd.w)

    def _watch_progress(self, now: float, x: float, y: float, cm: Costmap, v: float,
                        w: float) -> Tuple[float, float]:
        if self._progress_pose is None or \
                math.dist(self._progress_pose, (x, y)) >= self.p.oscillation_distance:
            self._progress_pose, self._progress_time = (x, y), now
        elif self.p.oscillation_timeout > 0 and \
                now - self._progress_time > self.p.oscillation_timeout:
            if self._recover(cm, x, y):
                self._progress_time = now
            else:
                self.abort(f"no progress of {self.p.oscillation_distance:.2f} m in "
                           f"{self.p.oscillation_timeout:.1f} s (oscillation_timeout)")
                return 0.0, 0.0
        return v, w

    def _recover(self, cm: Optional[Costmap], x: float, y: float) -> bool:
        """Conservative reset once per goal: forget obstacles beyond a radius, replan."""
        if not self.p.recovery_behavior_enabled or self._recovered or cm is None:
            return False
        self._recovered = True
        cm.clear_obstacles(x, y, keep_within=self.p.conservative_reset_dist)
        self._need_plan = True
        return True

    def _plan_failed(self, now: float, reason: str, cm: Optional[Costmap] = None,
                     x: float = 0.0, y: float = 0.0) -> Tuple[float, float]:
        if self._plan_fail_since is None:
            self._plan_fail_since = now
        if now - self._plan_fail_since > self.p.planner_patience:
            if self._recover(cm, x, y):
                self._plan_fail_since = now
            else:
                self.abort(f"{reason} (no valid plan for {self.p.planner_patience:.1f} s, "
                           "planner_patience, after recovery)")
        return 0.0, 0.0
