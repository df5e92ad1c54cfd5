"""The copilot's mission loop, ROS-free: plan → approve → execute → replan.

An instruction → the PassageCostEvaluator's goal and pc_i → the passage planner → the
NavigationEventMonitor approves, or names areas to avoid and to try to avoid → replan
until approved (bounded) → drive passage by passage through an :class:`Executor` → each
passage's outcome goes to the experience store; a failed passage is infeasible for the
rest of the mission (with or without the cost evaluator, as move_base's obstacle layer
keeps a closed door it met) and the route is replanned from where the robot is. A replan
that follows a newly failed door has learned something and does not count against
``max_replans`` (the map's doors bound those); the others do.
"""
from __future__ import annotations

import math
import threading
from dataclasses import dataclass, field, replace
from enum import IntEnum
from typing import Callable, Dict, List, Optional, Protocol, Sequence, Set, Tuple

from ...errors import UnknownNameError
from ...map.osmag_map import OsmAgMap
from ...planning.passage_planner import (D_SOFT, PassagePlanner, PlanRequest, PlanResult,
                                         Waypoint)
from ..memory.experience import Experience
from ..memory.experience_store import ExperienceSource
from ..memory.fleet import recent_failures
from ..judges import PathCheck
from ..navigation_event_monitor import NavigationEventMonitor
from ..passage_cost import GroundingError, PassageCostEvaluator


class ErrorCode(IntEnum):
    """Navigate.action's result codes."""

    SUCCESS = 0
    GOAL_NOT_UNDERSTOOD = 1
    NO_APPROVABLE_PATH = 2
    ALL_ROUTES_BLOCKED = 3
    MOVE_BASE_FAILURE = 4
    PREEMPTED = 5
    CONFLICT = 6


# areas to try to avoid are left out of an approved route when a route without them costs
# at most this many times as much (0: d_soft alone decides)
SOFT_DETOUR = 1.5
MAX_SOFT_TRIES = 6       # areas to try to avoid left out one by one when not all can be


@dataclass(frozen=True)
class MissionConfig:
    approval_rounds: int = 6         # plans offered to the monitor per route
    max_replans: int = 12            # replans that learn no new failed door (see run)
    use_monitor: bool = True         # ablation: without NavigationEventMonitor
    use_cost_evaluator: bool = True  # ablation: distance-only costs
    no_stairs: bool = True
    d_soft: float = D_SOFT
    soft_detour: float = SOFT_DETOUR
    failure_validity_s: float = 0.0  # a failed door is infeasible this long (0: this mission)


@dataclass(frozen=True)
class Drive:
    """What the executor reports for one waypoint. ``fault``: the robot's navigation
    failed (move_base lost, a timeout), not the passage; no door failure is recorded."""

    reached: bool
    reason: str = ""
    length_m: float = 0.0
    fault: bool = False


class Executor(Protocol):
    """Where the plan meets the robot (the simulator in-process, move_base over ROS)."""

    def pose(self) -> Tuple[float, float, str]: ...

    def restrict(self, areas: Tuple[str, ...], passages: Tuple[str, ...]) -> None: ...

    def go(self, waypoint: Waypoint) -> Drive: ...


@dataclass(frozen=True)
class Approval:
    found: bool
    plan: Optional[PlanResult]
    code: ErrorCode
    message: str
    rounds: int
    avoid: Tuple[str, ...] = ()
    soft: Tuple[str, ...] = ()


@dataclass
class MissionResult:
    """How a mission ended; areas and passages are way ids (display them at the edge)."""

    success: bool
    error_code: ErrorCode
    goal_area: str = ""
    passages: List[str] = field(default_factory=list)
    path_length: float = 0.0
    message: str = ""
    degraded: bool = False
    replans: int = 0
    routes: List[Tuple[str, ...]] = field(default_factory=list)


@dataclass(frozen=True)
class RouteUpdate:
    """A newly approved route: the plan and what shaped it (way ids, event names)."""

    plan: PlanResult
    avoid: Tuple[str, ...]
    soft: Tuple[str, ...]
    infeasible: Tuple[str, ...]
    events: Tuple[str, ...]


@dataclass(frozen=True)
class Progress:
    """Mission feedback: a new route (``route`` set) or the next waypoint (ids)."""

    state: str
    remaining_m: float
    replans: int
    passage: Optional[str] = None            # passage driven to; None: the goal pose
    route: Optional[RouteUpdate] = None
    degraded: bool = False                   # the goal came from the offline fallback


Feedback = Callable[[Progress], None]
RoundObserver = Callable[[int, PlanResult, Optional[PathCheck]], None]


class Copilot:
    """The orchestration the node, the CLI and the experiments share (built by
    :func:`osmag_copilot.copilot.builder.build_copilot`).

    Planning (grounding, pc_i, approval rounds) is serialised by the copilot's own lock,
    so a plan request may arrive while a mission drives; the monitor guards itself.
    """

    def __init__(self, osm_map: OsmAgMap, planner: PassagePlanner,
                 monitor: NavigationEventMonitor, evaluator: PassageCostEvaluator,
                 store: Optional[ExperienceSource] = None,
                 config: MissionConfig = MissionConfig(), robot: str = "") -> None:
        self.map, self.planner, self.monitor = osm_map, planner, monitor
        self.evaluator, self.store, self.config, self.robot = evaluator, store, config, robot
        self._plan_lock = threading.RLock()

    def experience(self) -> Experience:
        """The experience the next plan is costed with (the store's, or in memory)."""
        return self.store.experience() if self.store else self.evaluator.experience

    def standing_infeasible(self) -> Set[str]:
        """Passages no plan may use now: doors the building reports closed, and doors
        that failed (for any robot sharing the experience) within
        ``failure_validity_s``."""
        closed = set(self.store.closed_doors()) if self.store else set()
        return closed | set(recent_failures(self.experience(), self.monitor.clock(),
                                            self.config.failure_validity_s))

    def ground(self, instruction: str, goal_area: str, start_area: Optional[str]
               ) -> Tuple[str, Dict[str, float], bool, str]:
        """Goal area, pc_i, degraded, explanation."""
        with self._plan_lock:
            self.evaluator.experience = self.experience()
            now = self.monitor.clock()
            if goal_area:
                goal = self.map.resolve_area(goal_area)
                try:        # the text's pc_i; the goal stands even if it names no area
                    costs = self.evaluator.evaluate(instruction or goal_area, start_area,
                                                    now).costs
                except GroundingError:
                    costs = self.evaluator.costs(now)
                degraded = False
                why = f"goal given: {self.map.display(goal)}"
            else:
                ev = self.evaluator.evaluate(instruction, start_area, now)
                goal, costs, degraded, why = (ev.goal.goal_area, ev.costs, ev.degraded,
                                              ev.goal.explanation)
        if not self.config.use_cost_evaluator:
            costs = {}
        return goal, costs, degraded, why

    def approve(self, goal: str, start_xy: Optional[Tuple[float, float]], level: str,
                costs: Dict[str, float], infeasible: Set[str], *,
                start_area: Optional[str] = None,
                observe: Optional[RoundObserver] = None) -> Approval:
        """Plan and ask the monitor until it approves (bounded rounds).

        The start is a pose (``start_xy`` on ``level``) or, without one, ``start_area``'s
        anchor. ``observe(round, plan, check)`` sees every planned round (check None
        without a monitor).
        """
        with self._plan_lock:
            return self._approve(goal, start_xy, level, costs, infeasible, start_area,
                                 observe)

    def _approve(self, goal: str, start_xy: Optional[Tuple[float, float]], level: str,
                 costs: Dict[str, float], infeasible: Set[str], start_area: Optional[str],
                 observe: Optional[RoundObserver]) -> Approval:
        avoid: Set[str] = set()
        soft: Set[str] = set()
        last_reason = ""
        for rnd in range(1, self.config.approval_rounds + 1):
            res = self.planner.plan(PlanRequest(
                goal_area=goal, start_area=start_area, start_xy=start_xy,
                start_level=level, avoid=frozenset(avoid), soft_avoid=frozenset(soft),
                infeasible=frozenset(infeasible), passage_costs=costs,
                no_stairs=self.config.no_stairs, d_soft=self.config.d_soft))
            if not res.found:
                code = ErrorCode.ALL_ROUTES_BLOCKED if infeasible and not avoid else \
                    ErrorCode.NO_APPROVABLE_PATH
                msg = res.reason + (f"; the monitor had rejected: {last_reason}"
                                    if last_reason else "")
                return Approval(False, None, code, msg, rnd, tuple(avoid), tuple(soft))
            if not self.config.use_monitor:
                if observe:
                    observe(rnd, res, None)
                return Approval(True, res, ErrorCode.SUCCESS, "approved (no monitor)", rnd)
            check = self.monitor.check_path(res.areas)
            if observe:
                observe(rnd, res, check)
            if check.conflicts:
                return Approval(False, res, ErrorCode.CONFLICT, check.reason, rnd,
                                tuple(avoid), tuple(soft))
            if check.is_valid:
                soft |= set(check.areas_try_to_avoid)
                around = self._around_soft(res, goal, start_xy, level, costs, infeasible,
                                           start_area, avoid, soft)
                if around is not None:
                    res, check = around
                return Approval(True, res, ErrorCode.SUCCESS, check.reason, rnd,
                                tuple(avoid), tuple(soft))
            grew = set(check.areas_to_avoid) - avoid
            soft |= set(check.areas_try_to_avoid)
            if not grew:
                return Approval(False, res, ErrorCode.NO_APPROVABLE_PATH,
                                f"the monitor rejects the path without naming new areas "
                                f"to avoid: {check.reason}", rnd, tuple(avoid), tuple(soft))
            avoid |= grew
            last_reason = check.reason
        return Approval(False, None, ErrorCode.NO_APPROVABLE_PATH,
                        f"no path approved in {self.config.approval_rounds} rounds: "
                        f"{last_reason}", self.config.approval_rounds, tuple(avoid),
                        tuple(soft))

    def _around_soft(self, res: PlanResult, goal: str,
                     start_xy: Optional[Tuple[float, float]], level: str,
                     costs: Dict[str, float], infeasible: Set[str],
                     start_area: Optional[str], avoid: Set[str], soft: Set[str]
                     ) -> Optional[Tuple[PlanResult, PathCheck]]:
        """The approved route around the areas to try to avoid it crosses (not its start
        or goal area), when one costs at most ``soft_detour`` times as much and the
        monitor approves it; else None (the route through them stands)."""
        crossed = [a for a in res.areas[1:-1] if a in soft]
        if not crossed or self.config.soft_detour <= 0:
            return None
        for left_out in [set(crossed)] + [{a} for a in crossed][:MAX_SOFT_TRIES]:
            alt = self.planner.plan(PlanRequest(
                goal_area=goal, start_area=start_area, start_xy=start_xy,
                start_level=level, avoid=frozenset(avoid | left_out),
                soft_avoid=frozenset(soft - left_out), infeasible=frozenset(infeasible),
                passage_costs=costs, no_stairs=self.config.no_stairs,
                d_soft=self.config.d_soft))
            if alt.found and alt.cost <= self.config.soft_detour * res.cost:
                check = self.monitor.check_path(alt.areas)
                if check.is_valid and not check.conflicts:
                    break
        else:
            return None
        names = ", ".join(sorted(self.map.display(a) for a in left_out))
        return alt, replace(check, reason=f"{check.reason} (around the areas to try to "
                                          f"avoid: {names}; {alt.cost:.0f} against "
                                          f"{res.cost:.0f} through them)")

    def plan(self, instruction: str, pose: Tuple[float, float, str], goal_area: str = ""
             ) -> Tuple[Approval, str, bool, str]:
        """The approved plan without moving: (approval, goal, degraded, explanation)."""
        start_area = self.map.area_at(*pose)
        goal, costs, degraded, why = self.ground(instruction, goal_area, start_area)
        return self.approve(goal, (pose[0], pose[1]), pose[2], costs,
                            self.standing_infeasible()), goal, degraded, why

    def run(self, instruction: str, executor: Executor, goal_area: str = "",
            feedback: Optional[Feedback] = None,
            cancelled: Callable[[], bool] = lambda: False) -> MissionResult:
        """One mission, to the goal area or to a stated failure."""
        say: Feedback = feedback or (lambda _progress: None)
        x, y, level = executor.pose()
        start_area = self.map.area_at(x, y, level)
        try:
            goal, costs, degraded, why = self.ground(instruction, goal_area, start_area)
        except (GroundingError, UnknownNameError, ValueError) as err:
            return MissionResult(False, ErrorCode.GOAL_NOT_UNDERSTOOD, message=str(err))
        result = MissionResult(False, ErrorCode.SUCCESS, goal, degraded=degraded,
                               message=why)
        infeasible: Set[str] = set()          # doors failed in this mission: never retried
        fruitless = 0                         # replans that learned no new failed door
        seen_decisions = self.monitor.decision_count()
        while True:
            if cancelled():
                return self._end(result, ErrorCode.PREEMPTED, "cancelled")
            x, y, level = executor.pose()
            approval = self.approve(goal, (x, y), level, costs,
                                    infeasible | self.standing_infeasible())
            if not approval.found or approval.plan is None:
                return self._end(result, approval.code, approval.message)
            plan = approval.plan
            result.routes.append(plan.passages)
            executor.restrict(plan.areas, plan.passages)
            touched = set(approval.avoid) | set(approval.soft)
            say(Progress("driving", plan.length_m, result.replans, route=RouteUpdate(
                plan, approval.avoid, approval.soft, tuple(sorted(infeasible)),
                tuple(self._events_touching(touched))), degraded=result.degraded))
            failed: Optional[Tuple[str, str]] = None
            replan = False
            for i, wp in enumerate(plan.waypoints):
                if cancelled():
                    return self._end(result, ErrorCode.PREEMPTED, "cancelled")
                if self.config.use_monitor and \
                        self.monitor.decision_count() != seen_decisions:
                    seen_decisions = self.monitor.decision_count()
                    ahead = _areas_ahead(self.map, plan, executor.pose())
                    if not self.monitor.check_path(ahead).is_valid:
                        replan = True               # a new event closed the route ahead
                        break
                say(Progress("driving", _remaining(plan.waypoints, i, executor.pose()),
                             result.replans, passage=wp.passage, degraded=result.degraded))
                drive = executor.go(wp)
                result.path_length += drive.length_m
                if cancelled():
                    return self._end(result, ErrorCode.PREEMPTED, "cancelled")
                if drive.fault:
                    return self._end(result, ErrorCode.MOVE_BASE_FAILURE,
                                     f"navigation failed on the way to "
                                     f"{self._where(wp.passage)}: {drive.reason}")
                if wp.passage is None:
                    if not drive.reached:
                        failed = ("goal", drive.reason)
                    break
                self._record(wp.passage, drive.reached, drive.reason)
                if not drive.reached:
                    failed = (wp.passage, drive.reason)
                    break
                if not result.passages or result.passages[-1] != wp.passage:
                    result.passages.append(wp.passage)
            if failed is None and not replan:
                result.success, result.error_code = True, ErrorCode.SUCCESS
                result.message = f"arrived in {self.map.display(goal)}: {why}"
                return result
            if failed is not None:
                if failed[0] == "goal":
                    return self._end(result, ErrorCode.MOVE_BASE_FAILURE,
                                     f"move_base could not reach the goal pose: {failed[1]}")
            learned = failed is not None and failed[0] not in infeasible
            if failed is not None:
                infeasible.add(failed[0])
            result.replans += 1
            fruitless += not learned
            if fruitless > self.config.max_replans or \
                    result.replans > self.config.max_replans + len(self.map.passages):
                return self._end(result, ErrorCode.ALL_ROUTES_BLOCKED,
                                 f"gave up after {result.replans} replans")

    def _where(self, passage: Optional[str]) -> str:
        return self.map.display_passage(passage) if passage else "the goal pose"

    def _events_touching(self, areas: Set[str]) -> List[str]:
        return sorted(e.name for e in self.monitor.active()
                      if areas & (set(e.areas) | set(e.soft_areas)))

    def _record(self, passage: str, ok: bool, note: str) -> None:
        now = self.monitor.clock()
        if self.store is not None:
            self.store.record(passage, ok, now, note, self.robot)
        else:
            self.evaluator.experience.record(passage, ok, now, note)

    @staticmethod
    def _end(result: MissionResult, code: ErrorCode, message: str) -> MissionResult:
        result.success, result.error_code = False, code
        result.message = message
        return result


def _areas_ahead(osm_map: OsmAgMap, plan: PlanResult, pose: Tuple[float, float, str]
                 ) -> List[str]:
    """The route's areas from the one the robot stands in."""
    here = osm_map.area_at(pose[0], pose[1], pose[2])
    areas = list(plan.areas)
    return areas[areas.index(here):] if here in areas else areas


def _remaining(wps: Sequence[Waypoint], i: int, pose: Tuple[float, float, str]
               ) -> float:
    pts = [(pose[0], pose[1])] + [(w.x, w.y) for w in wps[i:]]
    return sum(math.dist(a, b) for a, b in zip(pts, pts[1:]))
