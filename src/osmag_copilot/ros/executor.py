"""The robot as the mission loop sees it over ROS: tf pose, the map server, move_base."""
import math
import threading
import time
from dataclasses import dataclass
from typing import Callable, Optional, Tuple

import actionlib
from actionlib.action_client import CommState
import rospy
import tf2_ros
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from actionlib_msgs.msg import GoalStatusArray
from nav_msgs.msg import OccupancyGrid, Odometry
from std_msgs.msg import String

from ..copilot.messages import log_safe
from ..copilot.mission import Drive
from ..errors import OsmAgError
from ..map.osmag_map import OsmAgMap
from ..planning.passage_planner import Waypoint
from ..srv import ResetMap, RestrictMap
from .convert import pose


@dataclass(frozen=True)
class NodeSettings:
    """The copilot node's ROS-side parameters (``~name``; config/copilot.yaml)."""

    map_frame: str = "map"
    base_frame: str = "base_link"
    move_base: str = "move_base"            # the move_base action to drive
    restrict_service: str = "restrict_map"  # the map server's restriction service
    reset_service: str = "reset_map"        # the map server's service giving the map back
    keep_restricted: bool = False           # true: leave the route's map after a mission
    map_topic: str = "map"                  # where the restricted map is seen published
    waypoint_timeout: float = 300.0         # s (ROS time) per passage before giving it up
    map_settle: float = 0.2                 # s (wall) after the restricted map is published
    nominal_speed: float = 0.6              # m/s for the ETA in the feedback
    level: str = ""                         # the robot's floor until /level says ("": first)
    move_base_silence: float = 10.0         # s (wall) without move_base status: it is lost
    clock_anchor: str = ""                  # simulated time's calendar start ("": wall now)


TERMINAL = {actionlib.GoalStatus.SUCCEEDED, actionlib.GoalStatus.ABORTED,
            actionlib.GoalStatus.REJECTED, actionlib.GoalStatus.PREEMPTED,
            actionlib.GoalStatus.RECALLED, actionlib.GoalStatus.LOST}
STATE_NAMES = {v: k for k, v in vars(actionlib.GoalStatus).items()
               if k.isupper() and isinstance(v, int)}


class RosExecutor:
    """The robot as the mission sees it: tf pose, the map server and move_base."""

    def __init__(self, osm_map: OsmAgMap, settings: NodeSettings,
                 cancel_requested: Callable[[], bool]) -> None:
        self.map, self.settings, self.cancel_requested = osm_map, settings, cancel_requested
        self.client = actionlib.SimpleActionClient(settings.move_base, MoveBaseAction)
        self.restrict_srv = rospy.ServiceProxy(settings.restrict_service, RestrictMap)
        self.reset_srv = rospy.ServiceProxy(settings.reset_service, ResetMap)
        self.restricted = False
        self.tf = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.tf)
        self.level = settings.level or osm_map.levels[0]
        self.odom_lock = threading.Lock()
        self.driven = 0.0
        self._last: Optional[Tuple[float, float]] = None
        self.maps_seen = 0
        rospy.Subscriber("level", String, self._on_level, queue_size=1)
        rospy.Subscriber("odom", Odometry, self._on_odom, queue_size=50)
        rospy.Subscriber(settings.map_topic, OccupancyGrid, self._on_map, queue_size=1)
        self.last_status = -math.inf              # wall time of move_base's last status
        rospy.Subscriber(settings.move_base.rstrip("/") + "/status", GoalStatusArray,
                         self._on_status, queue_size=1)

    def _on_status(self, _msg: GoalStatusArray) -> None:
        self.last_status = time.monotonic()

    def server_alive(self) -> bool:
        """move_base is there: it hears our goals and spoke within ``move_base_silence``
        seconds of wall time (ROS time stops with a dead simulator's /clock)."""
        ac = self.client.action_client
        return ac.pub_goal.get_num_connections() > 0 and \
            time.monotonic() - self.last_status < self.settings.move_base_silence

    def _on_map(self, _msg: OccupancyGrid) -> None:
        self.maps_seen += 1

    def _on_level(self, msg: String) -> None:
        if msg.data in self.map.levels:
            self.level = msg.data
        else:
            rospy.logwarn_throttle(10.0, f"copilot: level {log_safe(msg.data, 40)!r} is not "
                                   f"in the map (levels {self.map.levels}); ignored")

    def _on_odom(self, msg: Odometry) -> None:
        p = (msg.pose.pose.position.x, msg.pose.pose.position.y)
        with self.odom_lock:
            if self._last is not None:
                step = math.dist(self._last, p)
                if step < 2.0:                     # a teleport or an elevator is no drive
                    self.driven += step
            self._last = p

    def wait_ready(self, timeout: float) -> bool:
        """Wait for move_base on the wall clock (simulated time may run far faster, or
        stop)."""
        deadline = time.monotonic() + timeout
        while not rospy.is_shutdown() and time.monotonic() < deadline:
            if self.server_alive():
                return True
            time.sleep(0.05)
        return False

    def pose(self) -> Tuple[float, float, str]:
        """The robot in the map frame from tf, waiting at most 5 s of wall time (a wait
        on ROS time would never end once a dead simulator's /clock stops)."""
        frame, base = self.settings.map_frame, self.settings.base_frame
        deadline = time.monotonic() + 5.0
        while True:
            try:
                t = self.tf.lookup_transform(frame, base, rospy.Time(0))
                break
            except tf2_ros.TransformException:
                if time.monotonic() > deadline or rospy.is_shutdown():
                    raise
                time.sleep(0.02)
        tr = t.transform.translation
        return tr.x, tr.y, self.level

    def restrict(self, areas: Tuple[str, ...], passages: Tuple[str, ...]) -> None:
        m = self.map
        seen = self.maps_seen
        resp = self.restrict_srv([m.display(a) for a in areas],
                                 [m.display_passage(p) for p in passages], [])
        if not resp.success:
            raise OsmAgError(f"restrict_map refused: {resp.message}")
        self.restricted = True
        # The restricted map must reach move_base before the first goal of the route:
        # wait (wall clock) until it has been published, then a little for move_base.
        deadline = time.monotonic() + 5.0
        while self.maps_seen == seen and time.monotonic() < deadline:
            time.sleep(0.01)
        time.sleep(self.settings.map_settle)

    def release(self) -> str:
        """Give the full map back after a mission (unless ``keep_restricted``), so that a
        plain move_base goal works again; returns what happened, for the log."""
        if not self.restricted or self.settings.keep_restricted:
            return ""
        try:
            self.reset_srv.wait_for_service(2.0)
            resp = self.reset_srv()
        except (rospy.ServiceException, rospy.ROSException) as err:
            return f"the map could not be given back: {err}"
        self.restricted = not resp.success
        return "" if resp.success else f"reset_map refused: {resp.message}"

    def go(self, wp: Waypoint) -> Drive:
        """One MoveBase goal; watched on the wall clock. Only a move_base abort is a
        traversal failure; a lost server, a timeout or any other end is a fault."""
        x, y, level = self.pose()
        if level == wp.level and math.dist((x, y), (wp.x, wp.y)) < 0.2:
            return Drive(True, "already there")
        goal = MoveBaseGoal()
        ps = goal.target_pose
        ps.header.frame_id = self.settings.map_frame if wp.level == level else \
            f"{self.settings.map_frame}@{wp.level}"
        ps.header.stamp = rospy.Time.now()
        ps.pose = pose(wp.x, wp.y, wp.yaw)
        with self.odom_lock:
            start = self.driven
        self.client.send_goal(goal)
        deadline = rospy.Time.now() + rospy.Duration(self.settings.waypoint_timeout)
        why = ""
        while not rospy.is_shutdown():
            state = self.client.get_state()
            if state in TERMINAL:
                break
            if self.cancel_requested():
                why = "cancelled"
            elif not self.server_alive():
                why = (f"move_base lost: no status for {self.settings.move_base_silence:g} s "
                       "of wall time or nobody serves the action")
            elif rospy.Time.now() > deadline:
                why = f"waypoint timeout ({self.settings.waypoint_timeout:g} s)"
            if why:
                self._cancel()
                return Drive(False, why, self._driven_since(start), fault=True)
            time.sleep(0.02)
        self._settle()
        state = self.client.get_state()
        text = self.client.get_goal_status_text()
        name = STATE_NAMES.get(state, str(state))
        if state == actionlib.GoalStatus.SUCCEEDED:
            return Drive(True, text or "reached", self._driven_since(start))
        if state == actionlib.GoalStatus.ABORTED:
            return Drive(False, text or "aborted", self._driven_since(start))
        return Drive(False, f"move_base ended the goal {name}"
                     + (f": {text}" if text else ""), self._driven_since(start), fault=True)

    def _driven_since(self, start: float) -> float:
        with self.odom_lock:
            return self.driven - start

    def _cancel(self) -> None:
        """Cancel the goal and wait (wall clock, bounded) for move_base to say so."""
        self.client.cancel_goal()
        deadline = time.monotonic() + 3.0
        while time.monotonic() < deadline and self.client.get_state() not in TERMINAL and \
                self.server_alive():
            time.sleep(0.02)
        self._settle()

    def _settle(self, timeout: float = 2.0) -> None:
        """Wait (wall clock) until the goal's result has arrived, so that no transition of
        this goal reaches the client after the next goal is sent."""
        gh = self.client.gh
        deadline = time.monotonic() + timeout
        while gh is not None and gh.get_comm_state() != CommState.DONE and \
                time.monotonic() < deadline and self.server_alive():
            time.sleep(0.01)
