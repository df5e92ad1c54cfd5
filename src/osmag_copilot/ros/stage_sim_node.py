"""stage_sim: the stage-style simulator with a move_base-compatible action per robot.

A thin shell over osmag_copilot.sim.Simulator: it steps the simulator, publishes /clock,
odometry, scans and tf, and serves move_base's action and services. Interfaces in
docs/ROS.md.
"""
import collections
import math
import threading
import time
import warnings
from typing import Dict, Optional, Sequence

import actionlib
import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped, TransformStamped, Twist
from move_base_msgs.msg import MoveBaseAction, MoveBaseFeedback, MoveBaseResult
from nav_msgs.msg import OccupancyGrid, Odometry, Path as PathMsg
from nav_msgs.srv import GetPlan, GetPlanResponse
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from std_msgs.msg import String
from std_srvs.srv import Empty, EmptyResponse
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import MarkerArray

from osmag_copilot.map.loader import load
from osmag_copilot.errors import OsmAgError, WorldError
from osmag_copilot.map.elevation import (DEFAULT_FLOOR_HEIGHT, elevation, floor_height_of,
                                         level_at_elevation)
from osmag_copilot.planning.d_ij import ROBOT_CLEARANCE
from osmag_copilot.planning.map_server import ROBOT_MARKER_SIZE, robot_markers
from osmag_copilot.copilot.messages import log_safe
from osmag_copilot.ros import checks, node_start
from osmag_copilot.ros.checks import guarded
from osmag_copilot.ros.convert import (grid_from_msg, markers_to_msg, path_to_msg, pose,
                                       quaternion_to_yaw, yaw_to_quaternion)
from osmag_copilot.sim import Goal, GoalStatus, SimError, Simulator, load_world
from osmag_copilot.sim.global_planner import PlanOutcome
from osmag_copilot.sim.move_base import params_from
from osmag_copilot.map.osmag_map import level_value
from osmag_copilot.map.passage import PassageType
from osmag_copilot.msg import (DoorState, RideElevatorAction, RideElevatorFeedback,
                               RideElevatorGoal,
                               RideElevatorResult)
from osmag_copilot.srv import Teleport, TeleportResponse


def fast_publisher(name: str, data_class) -> rospy.Publisher:
    """A synchronous publisher (queue_size None). rospy's queued publisher yields the
    thread on every message, which cost a third of the node's time at max speed-up."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return rospy.Publisher(name, data_class, queue_size=None)


def goal_level(frame_id: str) -> Optional[str]:
    """'map@2' (or 'robot0/map@2') names level 2; plain 'map' means the current level."""
    return frame_id.rsplit("@", 1)[1].strip() if "@" in frame_id else None


class RobotIO:
    """The ROS face of one simulated robot, under ``prefix`` ('' or 'name/')."""

    def __init__(self, node: "StageSimNode", name: str, prefix: str) -> None:
        self.node, self.name, self.prefix = node, name, prefix
        self.frame = lambda f: (prefix + f) if prefix and f != "map" else f   # map: shared
        self.robot = node.sim.robot(name)
        self.odom_pub = fast_publisher(prefix + "odom", Odometry)
        self.truth_pub = fast_publisher(prefix + "base_pose_ground_truth", Odometry)
        self.scan_pub = fast_publisher(prefix + "base_scan", LaserScan)
        self.level_pub = rospy.Publisher(prefix + "level", String, queue_size=1, latch=True)
        self.area_pub = rospy.Publisher(prefix + "area", String, queue_size=1, latch=True)
        self.marker_pub = rospy.Publisher(prefix + "robot_markers", MarkerArray, queue_size=1,
                                          latch=True)
        self.cmd_pub = fast_publisher(prefix + "cmd_vel", Twist)
        self.plan_pub = rospy.Publisher(prefix + "move_base/GlobalPlanner/plan",
                                        PathMsg, queue_size=1,
                                        latch=True)
        self.server = actionlib.SimpleActionServer(prefix + "move_base", MoveBaseAction,
                                                   auto_start=False)
        self.server.register_goal_callback(self.on_goal)
        self.server.register_preempt_callback(self.on_preempt)
        rospy.Service(prefix + "move_base/clear_costmaps", Empty, self.on_clear)
        rospy.Service(prefix + "move_base/make_plan", GetPlan, self.on_make_plan)
        rospy.Service(prefix + "teleport", Teleport, self.on_teleport)
        rospy.Subscriber(prefix + "map", OccupancyGrid, self.on_map, queue_size=1)
        rospy.Subscriber(prefix + "move_base_simple/goal", PoseStamped, self.on_simple_goal,
                         queue_size=1)
        rospy.Subscriber(prefix + "cmd_vel", Twist, self.on_cmd_vel, queue_size=1)
        rospy.Subscriber(prefix + "initialpose", PoseWithCovarianceStamped,
                         self.on_initial_pose, queue_size=1)
        self.ride_server = actionlib.SimpleActionServer(prefix + "ride_elevator",
                                                        RideElevatorAction, auto_start=False)
        self.ride_server.register_goal_callback(self.on_ride_goal)
        self.ride_target: Optional[str] = None
        self.ride_lift = ""
        self.next_ride_feedback = 0.0
        self.action_goal = False
        self.goal_handle = None
        self.requests: collections.deque = collections.deque()
        self.replies: list = []
        self.last_plan: Optional[PlanOutcome] = None
        self.last_level: Optional[str] = None
        self.last_area: Optional[str] = None
        self.next_feedback = 0.0
        self.server.start()
        self.ride_server.start()

    # --- callbacks (rospy threads) ----------------------------------------------------
    def _goal_from(self, ps: PoseStamped) -> Goal:
        """The goal in the map frame. Finite numbers and a unit quaternion only; a goal in
        this robot's ``odom`` or ``base_link`` is transformed with tf2 (the transforms
        this node publishes); any other frame is refused (checks.InputError)."""
        q = ps.pose.orientation
        frame, x, y, yaw = checks.pose2d(ps.header.frame_id, ps.pose.position.x,
                                         ps.pose.position.y, (q.x, q.y, q.z, q.w))
        base = frame.lstrip("/").rsplit("@", 1)[0].strip()
        level = goal_level(frame)
        if level is not None and self.node.strict:
            raise checks.InputError(f"frame {frame!r}: strict mode takes goals in the global "
                                    f"frame only (ride with RideElevator to change floors)")
        if base == self.frame("map") or base == "map":
            return Goal(x, y, yaw, level)
        if level is not None:
            raise checks.InputError(f"frame {frame!r}: only the map frame takes @LEVEL")
        s = self.robot.state
        buf = tf2_ros.Buffer(debug=False)        # no tf2_frames service per goal
        stamp = rospy.Time(0)
        buf.set_transform(self._tf(stamp, "map", "odom", 0.0, 0.0, 0.0), "stage_sim")
        buf.set_transform(self._tf(stamp, "odom", "base_link", s.x, s.y, s.yaw), "stage_sim")
        try:
            tf = buf.lookup_transform(self.frame("map"), base, rospy.Time(0))
        except tf2_ros.TransformException as err:
            raise checks.InputError(f"unknown frame {frame!r} (this robot's frames: "
                                    f"{self.frame('map')}, {self.frame('odom')}, "
                                    f"{self.frame('base_link')}): "
                                    f"{str(err).splitlines()[0]}") from err
        tr, rot = tf.transform.translation, tf.transform.rotation
        theta = quaternion_to_yaw(rot)
        gx = tr.x + math.cos(theta) * x - math.sin(theta) * y
        gy = tr.y + math.sin(theta) * x + math.cos(theta) * y
        return Goal(gx, gy, theta + yaw, None)

    # Lock order: actionlib's callbacks hold the server's lock, the main loop holds the
    # simulator's. Callbacks therefore only queue requests, and the loop only queues
    # server calls, which run after it released the simulator lock.
    def on_goal(self) -> None:
        goal = self.server.accept_new_goal()
        self.requests.append(("goal", goal, self.server.current_goal))

    def on_ride_goal(self) -> None:
        goal = self.ride_server.accept_new_goal()
        self.requests.append(("ride", goal, self.ride_server.current_goal))

    @guarded()
    def on_initial_pose(self, msg: PoseWithCovarianceStamped) -> None:
        """AMCL's re-localisation topic. This simulator localises perfectly, so a pose is
        checked against the truth: agreeing, it is acknowledged; else warned about."""
        q = msg.pose.pose.orientation
        frame, x, y, _yaw = checks.pose2d(msg.header.frame_id, msg.pose.pose.position.x,
                                          msg.pose.pose.position.y, (q.x, q.y, q.z, q.w))
        level = level_at_elevation(self.node.sim.map.levels, msg.pose.pose.position.z,
                                   self.node.floor_height)
        s = self.robot.state
        off = math.hypot(x - s.x, y - s.y)
        if level == s.level and off < 1.0:
            rospy.loginfo(f"stage_sim {self.name}: re-localised on level {level} "
                          f"({off:.2f} m from the true pose)")
        else:
            rospy.logwarn(f"stage_sim {self.name}: initialpose ({x:.2f}, {y:.2f}, level "
                          f"{level}) disagrees with the true pose ({s.x:.2f}, {s.y:.2f}, "
                          f"level {s.level}); localisation here is perfect, so it is ignored")

    def on_preempt(self) -> None:
        if not self.server.is_new_goal_available():      # a new goal replaces it anyway
            self.requests.append(("cancel", None, self.server.current_goal))

    @guarded()
    def on_simple_goal(self, msg: PoseStamped) -> None:
        self.requests.append(("simple", msg, None))

    def handle_requests(self) -> None:
        """Apply queued action requests (under the simulator lock)."""
        while self.requests:
            kind, payload, handle = self.requests.popleft()
            if kind == "ride":
                self._start_ride(payload, handle)
                continue
            if kind == "goal":
                try:
                    goal = self._goal_from(payload.target_pose)
                except checks.InputError as err:
                    if self.action_goal:
                        self.robot.move_base.cancel()
                    self.action_goal, self.goal_handle = True, handle
                    self.action_goal = False
                    rospy.logwarn(f"stage_sim {self.name}: goal rejected: "
                                  f"{log_safe(str(err))}")
                    self._reply_now(handle, "aborted", f"goal rejected: {err}")
                    continue
                self.node.sim.send_goal(self.name, goal)
                self.action_goal, self.goal_handle = True, handle
            elif kind == "cancel":
                self.robot.move_base.cancel()
                if self.action_goal and handle == self.goal_handle:
                    self.action_goal = False
                    self._reply(handle, "preempted", "goal cancelled")
            else:
                try:
                    goal = self._goal_from(payload)
                except checks.InputError as err:
                    rospy.logwarn(f"stage_sim {self.name}: move_base_simple/goal ignored: "
                                  f"{log_safe(str(err))}")
                    continue
                if self.action_goal:
                    self.action_goal = False
                    self._reply(self.goal_handle, "preempted",
                                "preempted by move_base_simple/goal")
                self.node.sim.send_goal(self.name, goal)

    def _reply(self, handle, how: str, text: str) -> None:
        def call() -> None:
            if handle is None or self.server.current_goal != handle or \
                    not self.server.is_active():
                return
            getattr(self.server, f"set_{how}")(MoveBaseResult(), text)
        self.replies.append(call)

    def _start_ride(self, goal, handle) -> None:
        """A RideElevator goal (under the simulator lock)."""
        try:
            floor = checks.text("destination_floor", goal.destination_floor, 40)
            lift = checks.text("lift_name", goal.lift_name, 200)
            elevator = self.node.sim.ride(self.name, floor, lift or None)
        except (checks.InputError, SimError) as err:
            self._ride_reply(handle, "aborted", str(err))
            return
        self.ride_target, self.ride_lift = floor, self.node.sim.map.display(elevator)
        if self.action_goal:                       # a ride ends any move_base goal
            self.action_goal = False
            self._reply(self.goal_handle, "aborted", "the robot boarded an elevator")

    def _ride_reply(self, handle, how: str, text: str) -> None:
        level = self.robot.state.level

        def call() -> None:
            if handle is not None and self.ride_server.current_goal == handle and \
                    self.ride_server.is_active():
                getattr(self.ride_server, f"set_{how}")(
                    RideElevatorResult(success=how == "succeeded", message=text,
                                       current_floor=level), text)
        self.replies.append(call)

    def ride_progress(self) -> None:
        """Feedback while riding; the result on arrival (under the simulator lock)."""
        if self.ride_target is None:
            return
        m, s = self.node.sim.map, self.robot.state
        handle = self.ride_server.current_goal
        if self.node.sim.riding(self.name):
            if self.node.sim.time < self.next_ride_feedback:
                return
            self.next_ride_feedback = self.node.sim.time + 0.5
            up = level_value(self.ride_target) > level_value(s.level)
            fb = RideElevatorFeedback(
                lift_name=self.ride_lift, available_floors=m.levels, current_floor=s.level,
                destination_floor=self.ride_target, door_state=RideElevatorGoal.DOOR_CLOSED,
                motion_state=RideElevatorFeedback.MOTION_UP if up else
                RideElevatorFeedback.MOTION_DOWN)

            def call() -> None:
                if self.ride_server.is_active():
                    self.ride_server.publish_feedback(fb)
            self.replies.append(call)
            return
        target, self.ride_target = self.ride_target, None
        if s.level == target:
            self._ride_reply(handle, "succeeded", f"arrived on level {target} by "
                             f"{self.ride_lift}, doors open")
        else:
            self._ride_reply(handle, "aborted", f"the ride ended on level {s.level}")

    def _reply_now(self, handle, how: str, text: str) -> None:
        """Queue a reply to ``handle`` even though it is not the simulator's goal."""
        def call() -> None:
            if handle is not None and self.server.current_goal == handle and \
                    self.server.is_active():
                getattr(self.server, f"set_{how}")(MoveBaseResult(), text)
        self.replies.append(call)

    def flush_replies(self) -> None:
        """Run queued server calls (outside the simulator lock)."""
        while self.replies:
            self.replies.pop(0)()

    @guarded()
    def on_cmd_vel(self, msg: Twist) -> None:
        header = getattr(msg, "_connection_header", None) or {}
        if header.get("callerid") == rospy.get_name():
            return                 # our own move_base command, echoed back late
        with self.node.lock:
            self.node.sim.set_cmd_vel(self.name, msg.linear.x, msg.angular.z)

    @guarded()
    def on_map(self, msg: OccupancyGrid) -> None:
        level = level_at_elevation(self.node.sim.map.levels, msg.info.origin.position.z,
                                   self.node.floor_height)
        if level is None:
            rospy.logwarn(f"stage_sim {self.name}: map origin z "
                          f"{msg.info.origin.position.z} matches no level; ignored")
            return
        grid = grid_from_msg(msg, level)
        with self.node.lock:
            self.node.sim.set_static_map(self.name, grid)
        rospy.loginfo(f"stage_sim {self.name}: static map of level {level} "
                      f"({grid.width}x{grid.height})")

    @guarded(lambda why: EmptyResponse())
    def on_clear(self, _req) -> EmptyResponse:
        with self.node.lock:
            self.robot.move_base.clear_costmaps()
        return EmptyResponse()

    @guarded(lambda why: GetPlanResponse())
    def on_make_plan(self, req) -> GetPlanResponse:
        level = goal_level(req.goal.header.frame_id) or self.robot.state.level
        start = (req.start.pose.position.x, req.start.pose.position.y)
        goal = (req.goal.pose.position.x, req.goal.pose.position.y)
        checks.coordinates("make_plan start and goal", *start, *goal)
        if level not in self.node.sim.map.levels:
            raise checks.InputError(f"no level {level!r} in the map")
        with self.node.lock:
            out = self.robot.move_base.make_plan(start, goal, level, self.robot.spec.radius)
        resp = GetPlanResponse()
        resp.plan.header.frame_id = self.frame("map")
        if out.ok:
            resp.plan = path_to_msg(out.path, self.frame("map"), self.node.stamp())
        else:
            rospy.logwarn(f"stage_sim {self.name}: make_plan: {out.reason}")
        return resp

    @guarded(lambda why: TeleportResponse(False, why))
    def on_teleport(self, req) -> TeleportResponse:
        checks.finite("teleport pose", req.pose.x, req.pose.y, req.pose.theta)
        checks.coordinates("teleport position", req.pose.x, req.pose.y)
        try:
            with self.node.lock:
                self.node.sim.teleport(self.name, req.pose.x, req.pose.y, req.pose.theta,
                                       req.level or None, req.clear_costmaps)
                if self.action_goal:
                    self.action_goal = False
                    self._reply(self.goal_handle, "aborted", "robot teleported")
        except SimError as err:
            return TeleportResponse(False, str(err))
        return TeleportResponse(True, "")

    # --- publishing (main loop) -------------------------------------------------------
    def publish(self, now: float, stamp: rospy.Time, odom_due: bool) -> list:
        r, s = self.robot, self.robot.state
        transforms = []
        if odom_due:
            for pub, frame in ((self.odom_pub, "odom"), (self.truth_pub, "map")):
                msg = Odometry()
                msg.header.stamp, msg.header.frame_id = stamp, self.frame(frame)
                msg.child_frame_id = self.frame("base_link")
                msg.pose.pose = pose(s.x, s.y, s.yaw)
                msg.twist.twist.linear.x, msg.twist.twist.angular.z = s.v, s.w
                pub.publish(msg)
            transforms = [self._tf(stamp, "map", "odom", 0.0, 0.0, 0.0),
                          self._tf(stamp, "odom", "base_link", s.x, s.y, s.yaw)]
        if r.scan is not None and r.scan_time == now:
            self.scan_pub.publish(self._scan(stamp))
        if s.level != self.last_level:
            self.last_level = s.level
            self.level_pub.publish(String(s.level))
            self._publish_robot_markers(s.level)
        area = self.node.sim.map.display(r.area) if r.area else ""
        if area != self.last_area:
            self.last_area = area
            self.area_pub.publish(String(area))
        mb = r.move_base
        if mb.plan is not None and mb.plan is not self.last_plan and mb.plan.ok:
            self.last_plan = mb.plan
            self.plan_pub.publish(path_to_msg(mb.plan.path, self.frame("map"), stamp))
        if mb.status is GoalStatus.ACTIVE:
            cmd = Twist()
            cmd.linear.x, cmd.angular.z = r.cmd
            if r.cmd_time == now:
                self.cmd_pub.publish(cmd)
        self._report(now, stamp)
        return transforms

    def _publish_robot_markers(self, level: str) -> None:
        """The robot's footprint and heading (latched, in ``base_link``, frame-locked so
        rviz moves them with the tf), lifted to the floor's elevation as the map is."""
        z = elevation(level, self.node.floor_height) + 0.3
        specs = robot_markers(self.robot.spec.radius, z, self.node.robot_marker_size)
        self.marker_pub.publish(markers_to_msg(specs, self.frame("base_link"), rospy.Time(0),
                                               frame_locked=True))

    def _report(self, now: float, stamp: rospy.Time) -> None:
        if not self.action_goal:
            return
        mb, s = self.robot.move_base, self.robot.state
        handle = self.goal_handle
        if mb.status is GoalStatus.ACTIVE:
            if now >= self.next_feedback:
                self.next_feedback = now + 0.2
                fb = MoveBaseFeedback()
                fb.base_position.header.stamp = stamp
                fb.base_position.header.frame_id = self.frame("map")
                fb.base_position.pose = pose(s.x, s.y, s.yaw)

                def send() -> None:
                    if self.server.current_goal == handle and self.server.is_active():
                        self.server.publish_feedback(fb)
                self.replies.append(send)
            return
        self.action_goal = False
        if mb.status is GoalStatus.SUCCEEDED:
            self._reply(handle, "succeeded", mb.text)
        elif mb.status is GoalStatus.PREEMPTED:
            self._reply(handle, "preempted", mb.text)
        else:
            rospy.logwarn(f"stage_sim {self.name}: goal aborted: {mb.text}")
            self._reply(handle, "aborted", mb.text)

    def _tf(self, stamp, parent: str, child: str, x: float, y: float, yaw: float):
        t = TransformStamped()
        t.header.stamp, t.header.frame_id = stamp, self.frame(parent)
        t.child_frame_id = self.frame(child)
        t.transform.translation.x, t.transform.translation.y = x, y
        t.transform.rotation = yaw_to_quaternion(yaw)
        return t

    def laser_tf(self, stamp):
        return self._tf(stamp, "base_link", "base_laser", 0.0, 0.0, 0.0)

    def _scan(self, stamp) -> LaserScan:
        spec = self.robot.spec.lidar
        angles = spec.angles
        msg = LaserScan()
        msg.header.stamp, msg.header.frame_id = stamp, self.frame("base_laser")
        msg.angle_min, msg.angle_max = float(angles[0]), float(angles[-1])
        msg.angle_increment = float(angles[1] - angles[0]) if len(angles) > 1 else 0.0
        msg.scan_time = 1.0 / spec.rate
        msg.range_min, msg.range_max = spec.range_min, spec.range_max
        scan = self.robot.scan
        msg.ranges = scan.astype(np.float32).tolist() if scan is not None else []
        return msg


class StageSimNode:
    def __init__(self) -> None:
        osm_map = load(rospy.get_param("~map"))
        world_file: Optional[str] = str(rospy.get_param("~world", "") or "").strip()
        if str(world_file).lower() in ("", "none"):   # roslaunch drops an empty world:=
            world_file = None
        world = load_world(world_file, osm_map,
                           float(rospy.get_param("~clearance", ROBOT_CLEARANCE)))
        for warning in world.warnings:       # a fallback start, a world of another map
            rospy.logwarn(f"stage_sim: world {world_file or '(none)'}: {warning}")
        self.floor_height = floor_height_of(
            osm_map, float(rospy.get_param("~floor_height", DEFAULT_FLOOR_HEIGHT)))
        self.strict = bool(rospy.get_param("~strict", False))
        self.robot_marker_size = float(rospy.get_param("~robot_marker_size",
                                                       ROBOT_MARKER_SIZE))
        if not (math.isfinite(self.robot_marker_size) and self.robot_marker_size >= 0.0):
            raise ValueError(f"~robot_marker_size {self.robot_marker_size!r}: a length in m, "
                             f"0 or more (0: the footprint only)")
        speedup = str(rospy.get_param("~speedup", "1.0")).strip().lower()
        self.speedup = math.inf if speedup == "max" else float(speedup)
        self.odom_period = 1.0 / float(rospy.get_param("~odom_rate", 20.0))
        self.clock_period = 1.0 / float(rospy.get_param("~clock_rate", 20.0))
        many = len(world.robots) > 1
        self.namespaced = bool(rospy.get_param("~namespaced", many))
        if many and not self.namespaced:
            raise OsmAgError("several robots need ~namespaced true")
        prefixes = {r.name: (r.name + "/") if self.namespaced else "" for r in world.robots}
        params = {name: params_from(rospy.get_param, rospy.resolve_name(p + "move_base") + "/")
                  for name, p in prefixes.items()}
        self.sim = Simulator(osm_map, world, external_maps=True, robot_params=params)
        self.lock = threading.RLock()
        self.clock_pub = fast_publisher("/clock", Clock)
        self.tf_pub = fast_publisher("/tf", TFMessage)
        self.tf_static_pub = rospy.Publisher("/tf_static", TFMessage, queue_size=1, latch=True)
        self.io: Dict[str, RobotIO] = {n: RobotIO(self, n, p) for n, p in prefixes.items()}
        self.tf_static_pub.publish(TFMessage([io.laser_tf(self.stamp())
                                              for io in self.io.values()]))
        if bool(rospy.get_param("~door_feed", world.door_feed)):
            self._start_door_feed(osm_map, world.closed_passages,
                                  float(rospy.get_param("~door_feed_period", 1.0)))
        rospy.loginfo(f"stage_sim: {len(self.io)} robot(s) {sorted(self.io)}, speedup "
                      f"{speedup}, closed passages {len(world.closed_passages)}")

    def stamp(self) -> rospy.Time:
        return rospy.Time.from_sec(self.sim.time)

    def _start_door_feed(self, osm_map, closed: Sequence[str], period: float) -> None:
        """The true state of every door on ``/door_states`` (Open-RMF style), each
        ``period`` s on the wall clock: the world's closed passages closed, the rest open."""
        pub = rospy.Publisher("/door_states", DoorState, queue_size=200)
        doors = sorted(p for p, v in osm_map.passages.items()
                       if v.passage_type is not PassageType.OPENING and not v.inter_floor)
        shut = set(closed)

        def loop() -> None:
            while not rospy.is_shutdown():
                stamp = self.stamp()
                try:
                    for pid in doors:
                        pub.publish(DoorState(door_time=stamp, door_name=pid,
                                              current_mode=DoorState.MODE_CLOSED
                                              if pid in shut else DoorState.MODE_OPEN))
                except rospy.ROSException:
                    if checks.shutting_down():
                        return             # closed by the shutdown
                    raise
                time.sleep(period)
        threading.Thread(target=loop, name="door-feed", daemon=True).start()

    def spin(self) -> None:
        """Step and publish until shutdown; a publisher closed by the shutdown itself (the
        node replaced by another of its name, Ctrl-C) ends the loop quietly."""
        try:
            self._spin()
        except rospy.ROSException:
            if not checks.shutting_down():
                raise

    def _spin(self) -> None:
        wall0, sim0 = time.monotonic(), self.sim.time
        next_odom = next_clock = 0.0
        steps = 0
        while not rospy.is_shutdown():
            with self.lock:
                self.sim.step()
                now = self.sim.time
                stamp = self.stamp()
                odom_due = now >= next_odom - 1e-9
                if odom_due:
                    next_odom = max(next_odom + self.odom_period, now)
                transforms = []
                for io in self.io.values():
                    io.handle_requests()
                    try:
                        io.ride_progress()
                    except Exception as err:   # noqa: BLE001 - the simulator goes on
                        if checks.closed_by_shutdown(err):
                            return
                        io.ride_target = None
                        rospy.logerr(f"stage_sim {io.name}: ride: {log_safe(repr(err))}")
                    transforms += io.publish(now, stamp, odom_due)
            for io in self.io.values():
                io.flush_replies()
            if now >= next_clock - 1e-9:
                next_clock = max(next_clock + self.clock_period, now)
                self.clock_pub.publish(Clock(stamp))
            if transforms:
                self.tf_pub.publish(TFMessage(transforms))
            if math.isfinite(self.speedup):
                delay = wall0 + (now - sim0) / self.speedup - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
            elif steps % 20 == 0:
                time.sleep(0)      # let callback threads in now and then
            steps += 1


WORLD_HINT = ("; pass world:=<a world file of this map> (docs/SIMULATOR.md), or "
              "world:=none for one robot at a navigable area of the map, every door open")


def main() -> int:
    if not node_start.start_node("stage_sim"):     # its name is taken by a live node
        return 1
    try:
        node = StageSimNode()
    except (OsmAgError, ValueError, KeyError, OSError) as err:
        rospy.logfatal(f"stage_sim: {err}{WORLD_HINT if isinstance(err, WorldError) else ''}")
        return 1
    node.spin()
    return 0
