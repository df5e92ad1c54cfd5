"""copilot_node: the LLM copilot over ROS (run as /copilot by the launch files).

Notifications in, a `navigate` action out: a thin shell over
osmag_copilot.copilot.mission.loop.Copilot
that drives the map server (restrict_map) and move_base. Interfaces in docs/ROS.md.
"""
import json
import time
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional

import actionlib
from dateutil import parser as dateparser
import rospy
import tf2_ros
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Path as PathMsg
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

from ..map.loader import load
from ..copilot.builder import (build_copilot, build_llm, build_monitor, build_planner,
                               build_store, floor_height)
from ..copilot.clock import AnchoredClock
from ..copilot.memory.fleet import FleetMember
from ..copilot.messages import MAX_MESSAGE_CHARS, log_safe, parse_message
from ..copilot.memory.experience_store import ExperienceSource
from ..copilot.mission.loop import Copilot, Progress, RouteUpdate
from ..copilot.mission.startup import Startup, StartupError, StartupState
from ..planning.distance_table import Progress as DijProgress
from ..copilot.settings import DEFAULT_EXPERIENCE_FILE, Settings, settings_from
from ..errors import OsmAgError
from ..msg import NavigateAction, NavigateFeedback, NavigateResult, Notification
from ..planning.map_server import route_markers
from ..srv import (GetExperience, GetExperienceResponse, ListEvents, ListEventsResponse,
                   PlanRoute, PlanRouteResponse, ResetExperience, ResetExperienceResponse)
from . import checks
from .checks import guarded
from .convert import markers_to_msg, pose
from .diagnostics import CopilotDiagnostics
from .executor import NodeSettings, RosExecutor
from .fleet_link import FleetLink


MAX_LISTED = 100            # events in one list_events reply (the JSON says how many more)
MAX_FEEDBACK_EVENTS = 20    # event names in one feedback
LLM_DEGRADED = "the LLM was unavailable: the offline copilot answered"


def read_params() -> "tuple[Settings, NodeSettings]":
    """The copilot's settings and the node's own, every default from the dataclasses."""
    def get(name: str, default: Any) -> Any:
        return rospy.get_param("~" + name, default)
    node = settings_from(NodeSettings, {k: get(k, v) for k, v in
                                        NodeSettings().__dict__.items()})
    return Settings.from_params(get), node


class CopilotNode:
    def __init__(self) -> None:
        self.map = load(rospy.get_param("~map"))
        self.map_name = Path(str(rospy.get_param("~map"))).name
        self.settings, self.node_settings = read_params()
        # ROS time (simulated time under /use_sim_time) on a calendar; no message moves it
        anchor = None
        if self.node_settings.clock_anchor:
            anchor = dateparser.parse(self.node_settings.clock_anchor)
        self.llm = build_llm(self.map, self.settings)
        self.member = self._fleet_member()
        clock = AnchoredClock(lambda: rospy.Time.now().to_sec(), anchor)
        self.monitor = build_monitor(self.map, self.settings, self.llm, clock=clock)
        self.store: Optional[ExperienceSource] = self.member if self.member is not None \
            else build_store(self.map, self.settings)
        self.fleet = FleetLink(self.node_settings.fleet, self.member, self.monitor,
                               self.node_settings.fleet_timeout) if self.member else None
        # the planner (and a first start's d_ij) in the background: every service and the
        # action are offered at once, and a request that needs the planner waits for it
        self._progress_logged = -1.0
        self.startup: Startup[Copilot] = Startup(self._build_copilot, self._log_progress)
        self.floor_height = floor_height(self.map, self.settings)
        self.counter = self.monitor.book.last_serial("n")   # ids n{N}: on after a restart
        self.executor = RosExecutor(self.map, self.node_settings, self.cancel_requested,
                                    self.floor_height)
        self.path_pub = rospy.Publisher("~planned_path", PathMsg, queue_size=1, latch=True)
        self.marker_pub = rospy.Publisher("~markers", MarkerArray, queue_size=1, latch=True)
        rospy.Subscriber("notifications", Notification, self.on_notification,
                         queue_size=None)
        rospy.Service("~plan", PlanRoute, self.on_plan)
        rospy.Service("~list_events", ListEvents, self.on_list_events)
        rospy.Service("~reset_experience", ResetExperience, self.on_reset_experience)
        rospy.Service("~get_experience", GetExperience, self.on_get_experience)
        self.server = actionlib.SimpleActionServer("~navigate", NavigateAction,
                                                   execute_cb=self.on_navigate,
                                                   auto_start=False)
        self.server.start()
        checks.wall_status_timer(self.server.action_server,     # survives time going back
                                 simple_server=self.server)
        self.diagnostics = CopilotDiagnostics(self, self.executor.server_alive,
                                              self._fallbacks if self.llm else None)
        where = self.store.path if self.store else "memory only"
        if self.fleet is not None:
            where = f"the fleet at {self.fleet.ns} (local copy {where})"
        rospy.loginfo(f"copilot: {len(self.map.areas)} areas, llm {self.settings.llm}, "
                      f"floor height {self.floor_height:g} m, clearance "
                      f"{self.settings.clearance:g} m, experience {where}")
        restored = [self.monitor.restored()] + ([self.store.restored] if self.store else [])
        for r in restored:                 # what the files gave back, or why set aside
            if r.warning:
                rospy.logwarn(f"copilot: {log_safe(r.warning, 600)}")
            rospy.loginfo(f"copilot: {log_safe(r.line(), 1000)}")
        if self.settings.clear_events:     # once: a respawned node restores again
            rospy.set_param("~clear_events", False)

    def _build_copilot(self, progress: DijProgress) -> Copilot:
        copilot = build_copilot(self.map, self.settings, llm=self.llm, monitor=self.monitor,
                                store=self.store, planner=build_planner(
                                    self.map, self.settings, progress=progress))
        state = self.startup.state if hasattr(self, "startup") else StartupState()
        how = "computed" if state.computing else "from the cache"
        rospy.loginfo(f"copilot: planner ready, d_ij {how} "
                      f"({time.monotonic() - state.started:.1f} s)")
        return copilot

    def _log_progress(self, state: StartupState) -> None:
        """The first start on a map: say what is computed, then every ~2 s of wall time."""
        if state.done == 0:
            rospy.loginfo(f"copilot: computing d_ij for {state.total} areas of "
                          f"{self.map_name} (first start on this map; cached for the next)")
        elif state.done == state.total or time.monotonic() - self._progress_logged >= 2.0:
            rospy.loginfo(f"copilot: d_ij {state.done}/{state.total} areas "
                          f"({time.monotonic() - state.started:.1f} s)")
        else:
            return
        self._progress_logged = time.monotonic()

    def planner_ready(self, feedback: Optional[Callable[[str], None]] = None) -> Copilot:
        """The copilot once built; waits (wall clock, ``~startup_timeout``) on a first
        start, telling ``feedback`` how far d_ij is every second."""
        deadline = time.monotonic() + self.node_settings.startup_timeout
        while not self.startup.ready and feedback is not None and \
                time.monotonic() < deadline and not rospy.is_shutdown():
            feedback(f"starting: {self.startup.state.describe()}")
            try:
                return self.startup.wait(min(1.0, deadline - time.monotonic()))
            except StartupError:
                if self.startup.state.finished is not None:
                    raise
        return self.startup.wait(max(0.0, deadline - time.monotonic()))

    def _fleet_member(self) -> Optional[FleetMember]:
        """With ``~fleet``: the fleet's experience, a local copy kept in
        ``~experience_file`` (the robot's outbox)."""
        if not self.node_settings.fleet:
            return None
        name = self.settings.robot_name or rospy.get_namespace().strip("/") or "robot"
        path = self.settings.experience_file
        if path == DEFAULT_EXPERIENCE_FILE:          # never the lone robot's store
            path = str(Path(path).parent / f"{name}_fleet_outbox.json")
        return FleetMember(name, str(Path(path).expanduser()) if path else "", self.map)

    def fleet_degraded(self) -> str:
        """Why the robot navigates on its local copy ("" when the fleet is reachable)."""
        return self.fleet.degraded_reason() if self.fleet is not None else ""

    def _fallbacks(self) -> float:
        return self.llm.stats["fallbacks"] if self.llm is not None else 0.0

    # --- notifications ------------------------------------------------------------------
    @guarded()
    def on_notification(self, msg: Notification) -> None:
        self.counter += 1                  # rospy runs one subscriber callback at a time
        source = checks.text("source", msg.source, 30) or "notice"
        mid = f"n{self.counter}:{source}"
        m = parse_message(mid, checks.text("body", msg.body, MAX_MESSAGE_CHARS),
                          checks.text("send_time", msg.send_time, 100) or None,
                          checks.text("subject", msg.subject, 300))
        d = self.monitor.receive(m)
        if self.fleet is not None and not self.fleet.alive():
            self.fleet.hold(msg)           # the fleet judges it too when it is back
        rospy.loginfo(f"copilot: notification {log_safe(mid, 60)}: "
                      f"{'relevant' if d.relevant else 'irrelevant'}: {log_safe(d.reason)}")

    # --- services -----------------------------------------------------------------------
    @guarded(lambda why: PlanRouteResponse(success=False, error_code=NavigateResult.
                                           GOAL_NOT_UNDERSTOOD, message=why))
    def on_plan(self, req) -> PlanRouteResponse:
        try:
            copilot = self.planner_ready()
            pose_now = self.executor.pose()
            approval, goal, degraded, why = copilot.plan(
                checks.text("instruction", req.instruction),
                pose_now, checks.text("goal_area", req.goal_area, 200))
        except (OsmAgError, ValueError, tf2_ros.TransformException) as err:
            return PlanRouteResponse(success=False, error_code=NavigateResult.
                                     GOAL_NOT_UNDERSTOOD, message=str(err))
        m, plan = self.map, approval.plan
        return PlanRouteResponse(
            success=approval.found, error_code=int(approval.code), degraded=degraded,
            goal_area=m.display(goal),
            passages=[m.display_passage(p) for p in plan.passages] if plan else [],
            areas=[m.display(a) for a in plan.areas] if plan else [],
            areas_to_avoid=[m.display(a) for a in approval.avoid],
            areas_try_to_avoid=[m.display(a) for a in approval.soft],
            length=plan.length_m if plan and approval.found else 0.0,
            message=f"{approval.message}; {why}")

    @guarded(lambda why: ListEventsResponse(now="", json=json.dumps({"error": why})))
    def on_list_events(self, _req) -> ListEventsResponse:
        total = len(self.monitor.events)
        events = self.monitor.events_json(MAX_LISTED)
        now = self.monitor.clock().isoformat()
        return ListEventsResponse(now=now, names=[e["name"] for e in events],
                                  summaries=[e["summary"] for e in events],
                                  starts=[e["start"] for e in events],
                                  ends=[e["end"] for e in events],
                                  areas=[",".join(map(str, e["areas"])) for e in events],
                                  soft_areas=[",".join(map(str, e["soft_areas"]))
                                              for e in events],
                                  json=json.dumps({"now": now, "events": events,
                                                   "total": total,
                                                   "omitted": total - len(events)}),
                                  messages=self.counter)

    @guarded(lambda why: ResetExperienceResponse(False, 0, why))
    def on_reset_experience(self, req) -> ResetExperienceResponse:
        try:
            passage = checks.text("passage", req.passage, 200)
            pid = self.map.resolve_passage(passage) if passage else None
            if self.store is None:
                return ResetExperienceResponse(False, 0, "no experience store (the "
                                               "experience_file parameter is empty)")
            if self.fleet is not None:
                return ResetExperienceResponse(False, 0, "the fleet node owns the "
                                               f"experience: call "
                                               f"{self.fleet.ns}/reset_experience")
            n = self.store.reset(pid)
        except OsmAgError as err:
            return ResetExperienceResponse(False, 0, str(err))
        return ResetExperienceResponse(True, n, f"removed {n} records")

    @guarded(lambda why: GetExperienceResponse(json.dumps({"error": why})))
    def on_get_experience(self, _req) -> GetExperienceResponse:
        summary = self.store.summary() if self.store else {}
        return GetExperienceResponse(json.dumps(summary, default=str))

    # --- the action ---------------------------------------------------------------------
    def cancel_requested(self) -> bool:
        return self.server.is_preempt_requested() or rospy.is_shutdown()

    def preempt_reason(self) -> str:
        if rospy.is_shutdown():
            return "cancelled: the copilot node is shutting down"
        if self.server.is_new_goal_available():
            return "preempted by a new navigate goal"
        return "cancelled by the navigate action client"

    def on_navigate(self, goal) -> None:
        self._route_shown = False          # set when this mission publishes a route
        try:
            self._navigate(goal)
        except Exception as err:           # noqa: BLE001 - the action must end, not hang
            rospy.logerr(f"copilot: mission error: {log_safe(repr(err), 400)}")
            self.server.set_aborted(NavigateResult(
                success=False, error_code=NavigateResult.MOVE_BASE_FAILURE,
                message=f"internal error: {type(err).__name__}: {err}"))
        finally:
            problem = self.executor.release()          # the full map back for move_base
            if problem:
                rospy.logwarn(f"copilot: {log_safe(problem)}")
            if not self._route_shown:      # refused, or failed before a route: no stale one
                self._clear_route()

    def _navigate(self, goal) -> None:
        events: List[str] = []
        degraded: Dict[str, None] = {}    # why the mission ran degraded, at any point
        self._announce(goal)

        def degraded_now(llm: bool) -> str:
            reasons = [r for r in (LLM_DEGRADED if llm else "", self.fleet_degraded()) if r]
            degraded.update(dict.fromkeys(reasons))
            return "; ".join(reasons)

        def feedback(progress: Progress) -> None:
            fb = NavigateFeedback()
            fb.state = progress.state
            fb.current_passage = self.map.display_passage(progress.passage) \
                if progress.passage else ("" if progress.route else "goal")
            fb.remaining_distance = float(progress.remaining_m)
            speed = self.node_settings.nominal_speed
            fb.eta = fb.remaining_distance / speed if speed > 0 else 0.0
            fb.replans = progress.replans
            if progress.route is not None:
                names = list(progress.route.events)
                events[:] = names[:MAX_FEEDBACK_EVENTS] + (
                    [f"... and {len(names) - MAX_FEEDBACK_EVENTS} more"]
                    if len(names) > MAX_FEEDBACK_EVENTS else [])
                self._publish_route(progress.route)
            fb.events = list(events)
            fb.degraded_reason = degraded_now(progress.degraded)
            fb.degraded = bool(fb.degraded_reason)
            self.server.publish_feedback(fb)

        def starting(state: str) -> None:
            fb = NavigateFeedback()
            fb.state = state
            self.server.publish_feedback(fb)

        if not self.executor.wait_ready(30.0):
            self.server.set_aborted(NavigateResult(success=False, error_code=NavigateResult.
                                                   MOVE_BASE_FAILURE,
                                                   message="no move_base action server"))
            return
        try:
            instruction = checks.text("instruction", goal.instruction)
            goal_area = checks.text("goal_area", goal.goal_area, 200)
        except checks.InputError as err:
            self.server.set_aborted(NavigateResult(success=False, error_code=NavigateResult.
                                                   GOAL_NOT_UNDERSTOOD, message=str(err)))
            return
        try:
            copilot = self.planner_ready(starting)
            res = copilot.run(instruction, self.executor, goal_area, feedback,
                              self.cancel_requested)
        except (OsmAgError, tf2_ros.TransformException, rospy.ServiceException) as err:
            self.server.set_aborted(NavigateResult(success=False, error_code=NavigateResult.
                                                   MOVE_BASE_FAILURE, message=str(err)))
            return
        if res.error_code == NavigateResult.PREEMPTED:
            res.message = self.preempt_reason()
        degraded_now(res.degraded)
        if degraded:                       # as the feedback said, at any point
            res.message += f" [degraded: {'; '.join(degraded)}]"
        result = NavigateResult(success=res.success, error_code=int(res.error_code),
                                degraded=bool(degraded),
                                goal_area=self.map.display(res.goal_area)
                                if res.goal_area else "",
                                passages=[self.map.display_passage(p) for p in res.passages],
                                path_length=res.path_length, message=res.message)
        rospy.loginfo(f"copilot: mission {'succeeded' if res.success else 'failed'} "
                      f"({res.error_code.name}): {log_safe(res.message, 400)}")
        if res.success:
            self.server.set_succeeded(result, res.message)
        elif res.error_code == NavigateResult.PREEMPTED:
            self.server.set_preempted(result, res.message)
        else:
            self.server.set_aborted(result, res.message)

    def _publish_route(self, route: RouteUpdate) -> None:
        plan, frame = route.plan, self.node_settings.map_frame
        path = PathMsg()
        path.header.frame_id, path.header.stamp = frame, rospy.Time.now()
        for w in plan.waypoints:
            ps = PoseStamped()
            ps.header = path.header
            ps.pose = pose(w.x, w.y, w.yaw)
            path.poses.append(ps)
        self.path_pub.publish(path)
        specs = route_markers(self.map, self.executor.level, plan.areas, route.avoid,
                              route.soft, route.infeasible, self.floor_height)
        self.marker_pub.publish(markers_to_msg(specs, frame, rospy.Time.now()))
        self._route_shown = True

    def _clear_route(self) -> None:
        """An empty ``~planned_path`` and no ``~markers``: rviz shows no route of an
        earlier mission after a refused goal or a mission that failed before a route."""
        frame, stamp = self.node_settings.map_frame, rospy.Time.now()
        path = PathMsg()
        path.header.frame_id, path.header.stamp = frame, stamp
        self.path_pub.publish(path)
        self.marker_pub.publish(markers_to_msg([], frame, stamp))

    def _announce(self, goal) -> None:
        """The mission's instruction on the latched ``~instruction`` (its goal area when it
        has none), so a recorder that subscribes after the goal still learns it."""
        text = checks.text("instruction", goal.instruction) if isinstance(
            goal.instruction, str) else ""
        if not text and isinstance(goal.goal_area, str) and goal.goal_area:
            text = f"goal_area: {checks.text('goal_area', goal.goal_area, 200)}"
        if getattr(self, "_instruction_pub", None) is None:
            self._instruction_pub = rospy.Publisher("~instruction", String, queue_size=1,
                                                    latch=True)
        self._instruction_pub.publish(String(text))


def main() -> int:
    return checks.run_node("copilot", CopilotNode)
