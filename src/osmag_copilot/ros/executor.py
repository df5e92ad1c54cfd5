"""The robot as the mission loop sees it over ROS: tf pose, the map server, move_base."""
import math
import threading
import time
from dataclasses import dataclass
from typing import Callable, Optional, Tuple

import actionlib
import rospy
import tf2_ros
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid, Odometry
from std_msgs.msg import String

from ..copilot.mission import Drive
from ..errors import OsmAgError
from ..map.osmag_map import OsmAgMap
from ..planning.passage_planner import Waypoint
from ..srv import RestrictMap
from .convert import pose


@dataclass(frozen=True)
class NodeSettings:
    """The copilot node's ROS-side parameters (``~name``; config/copilot.yaml)."""

    map_frame: str = "map"
    base_frame: str = "base_link"
    move_base: str = "move_base"            # the move_base action to drive
    restrict_service: str = "restrict_map"  # the map server's restriction service
    map_topic: str = "map"                  # where the restricted map is seen published
    waypoint_timeout: float = 300.0         # s (ROS time) per passage before giving it up
    map_settle: float = 0.2                 # s (wall) after the restricted map is published
    nominal_speed: float = 0.6              # m/s for the ETA in the feedback
    level: str = ""                         # the robot's floor until /level says ("": first)


class RosExecutor:
    """The robot as the mission sees it: tf pose, the map server and move_base."""

    def __init__(self, osm_map: OsmAgMap, settings: NodeSettings,
                 cancel_requested: Callable[[], bool]) -> None:
        self.map, self.settings, self.cancel_requested = osm_map, settings, cancel_requested
        self.client = actionlib.SimpleActionClient(settings.move_base, MoveBaseAction)
        self.restrict_srv = rospy.ServiceProxy(settings.restrict_service, RestrictMap)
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

    def _on_map(self, _msg: OccupancyGrid) -> None:
        self.maps_seen += 1

    def _on_level(self, msg: String) -> None:
        self.level = msg.data

    def _on_odom(self, msg: Odometry) -> None:
        p = (msg.pose.pose.position.x, msg.pose.pose.position.y)
        with self.odom_lock:
            if self._last is not None:
                step = math.dist(self._last, p)
                if step < 2.0:                     # a teleport or an elevator is no drive
                    self.driven += step
            self._last = p

    def wait_ready(self, timeout: float) -> bool:
        """Wait for move_base on the wall clock (simulated time may run far faster)."""
        deadline = time.monotonic() + timeout
        while not rospy.is_shutdown() and time.monotonic() < deadline:
            if self.client.wait_for_server(rospy.Duration(0.1)):
                return True
            time.sleep(0.05)
        return False

    def pose(self) -> Tuple[float, float, str]:
        t = self.tf.lookup_transform(self.settings.map_frame, self.settings.base_frame,
                                     rospy.Time(0), rospy.Duration(5.0))
        tr = t.transform.translation
        return tr.x, tr.y, self.level

    def restrict(self, areas: Tuple[str, ...], passages: Tuple[str, ...]) -> None:
        m = self.map
        seen = self.maps_seen
        resp = self.restrict_srv([m.display(a) for a in areas],
                                 [m.display_passage(p) for p in passages], [])
        if not resp.success:
            raise OsmAgError(f"restrict_map refused: {resp.message}")
        # The restricted map must reach move_base before the first goal of the route:
        # wait (wall clock) until it has been published, then a little for move_base.
        deadline = time.monotonic() + 5.0
        while self.maps_seen == seen and time.monotonic() < deadline:
            time.sleep(0.01)
        time.sleep(self.settings.map_settle)

    def go(self, wp: Waypoint) -> Drive:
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
        while not rospy.is_shutdown():
            if self.client.wait_for_result(rospy.Duration(0.2)):
                break
            if self.cancel_requested() or rospy.Time.now() > deadline:
                self.client.cancel_goal()
                self.client.wait_for_result(rospy.Duration(5.0))
                with self.odom_lock:
                    driven = self.driven - start
                why = "cancelled" if self.cancel_requested() else "waypoint timeout"
                return Drive(False, why, driven)
        with self.odom_lock:
            driven = self.driven - start
        state = self.client.get_state()
        text = self.client.get_goal_status_text()
        return Drive(state == actionlib.GoalStatus.SUCCEEDED, text or f"state {state}",
                     driven)
