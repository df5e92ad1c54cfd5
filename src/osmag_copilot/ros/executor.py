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
from geometry_msgs.msg import PoseWithCovarianceStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from actionlib_msgs.msg import GoalStatusArray
from nav_msgs.msg import OccupancyGrid, Odometry
from std_msgs.msg import String

from ..copilot.messages import log_safe
from ..copilot.mission.loop import Drive
from ..errors import OsmAgError
from ..map.osmag_map import OsmAgMap
from ..planning.passage_planner import Waypoint
from ..map.elevation import elevation
from ..msg import RideElevatorAction, RideElevatorGoal
from ..srv import ResetMap, RestrictMap, SetLevel
from .action_client import GoalClient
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
    ride_elevator: str = "ride_elevator"    # the RideElevator action (stage_sim, a bridge)
    set_level_service: str = "set_level"    # the map server's floor switch
    initialpose_topic: str = "initialpose"  # re-localisation after a ride (AMCL)
    ride_timeout: float = 120.0             # s (wall) for one elevator ride
    clock_anchor: str = ""                  # simulated time's calendar start ("": wall now)
    fleet: str = ""                         # the fleet node's namespace ("": a lone robot)
    fleet_timeout: float = 3.0              # s (wall) without a fleet state: degraded
    startup_timeout: float = 120.0          # s (wall) a request waits for a first start's d_ij


TERMINAL = {actionlib.GoalStatus.SUCCEEDED, actionlib.GoalStatus.ABORTED,
            actionlib.GoalStatus.REJECTED, actionlib.GoalStatus.PREEMPTED,
            actionlib.GoalStatus.RECALLED, actionlib.GoalStatus.LOST}
STATE_NAMES = {v: k for k, v in vars(actionlib.GoalStatus).items()
               if k.isupper() and isinstance(v, int)}


class RosExecutor:
    """The robot as the mission sees it: tf pose, the map server and move_base."""

    def __init__(self, osm_map: OsmAgMap, settings: NodeSettings,
                 cancel_requested: Callable[[], bool], floor_height: float = 3.0) -> None:
        self.map, self.settings, self.cancel_requested = osm_map, settings, cancel_requested
        self.floor_height = floor_height
        self.client = GoalClient(settings.move_base, MoveBaseAction)
        self.restrict_srv = rospy.ServiceProxy(settings.restrict_service, RestrictMap)
        self.reset_srv = rospy.ServiceProxy(settings.reset_service, ResetMap)
        self.level_srv = rospy.ServiceProxy(settings.set_level_service, SetLevel)
        self.ride = GoalClient(settings.ride_elevator, RideElevatorAction)
        self.initialpose = rospy.Publisher(settings.initialpose_topic,
                                           PoseWithCovarianceStamped, queue_size=1,
                                           latch=True)
        self.restricted = False
        self.tf = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.tf)
        self.level = settings.level or osm_map.levels[0]
        self.odom_lock = threading.Lock()
        self.driven = 0.0
        self._last: Optional[Tuple[float, float]] = None
        self.maps_seen = 0
        self.level_heard = threading.Event()
        self.level_sub = rospy.Subscriber("level", String, self._on_level, queue_size=1)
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
            self.level_heard.set()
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
        self._await_level(deadline)
        tr = t.transform.translation
        return tr.x, tr.y, self.level

    def _await_level(self, deadline: float) -> None:
        """A floor that somebody publishes on ``level`` (latched) is heard before the
        first plan: until then ``level`` is only the ``~level`` parameter or the map's
        first floor. Without a publisher, or past the wall-clock deadline, it is kept."""
        while not self.level_heard.is_set() and self.level_sub.get_num_connections() > 0:
            if time.monotonic() > deadline or rospy.is_shutdown():
                rospy.logwarn(f"copilot: no message on level yet; planning on level "
                              f"{self.level}")
                return
            self.level_heard.wait(0.02)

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
        """One waypoint: a floor change first where it is on another floor, then one
        MoveBase goal in the global frame."""
        if wp.level != self.level:
            changed = self.change_floor(wp)
            if not changed.reached:
                return changed
        return self._drive_to(wp.x, wp.y, wp.yaw)

    def change_floor(self, wp: Waypoint) -> Drive:
        """As a real robot changes floors: into the elevator on this floor, ride it
        (RideElevator), switch the map server's floor (set_level), re-localise
        (initialpose), then go on in the global frame."""
        m, here = self.map, self.level
        p = m.passages.get(wp.passage) if wp.passage else None
        lifts = [a for a in ((p.from_area, p.to_area) if p else ())
                 if m.areas[a].vertical.value != "none" and here in m.levels_of(a)]
        if not lifts:
            return Drive(False, f"no elevator on level {here} leads to level {wp.level} "
                         f"at {m.display_passage(wp.passage) if wp.passage else 'the goal'}",
                         fault=True)
        lift = lifts[0]
        x, y, _ = self.pose()
        if not m.areas[lift].contains_xy(x, y):
            ax, ay = m.areas[lift].anchor()
            into = self._drive_to(ax, ay, 0.0)
            if not into.reached:
                return into
        if not self.ride.wait_for_server(rospy.Duration(0)) and not self._wait(
                lambda: self.ride.wait_for_server(rospy.Duration(0)), 10.0):
            return Drive(False, f"no {self.settings.ride_elevator} action server", fault=True)
        self.ride.send_goal(RideElevatorGoal(lift_name=m.display(lift),
                                             destination_floor=wp.level,
                                             door_state=RideElevatorGoal.DOOR_OPEN))
        done = self._wait(lambda: self.ride.get_state() in TERMINAL, self.settings.ride_timeout)
        state, res = self.ride.get_state(), self.ride.get_result()
        if not done or state != actionlib.GoalStatus.SUCCEEDED or res is None:
            if not done:
                self.ride.cancel_goal()
            why = res.message if res is not None and res.message else \
                f"the ride ended {STATE_NAMES.get(state, state)}"
            return Drive(False, f"elevator {m.display(lift)}: {why}")
        self.level = res.current_floor or wp.level
        try:
            self.level_srv.wait_for_service(5.0)
            self.level_srv(self.level)
        except (rospy.ServiceException, rospy.ROSException) as err:
            rospy.logwarn(f"copilot: set_level: {err}")   # a map server that follows /level
        x, y, _ = self.pose()
        self._relocalise(x, y)
        return Drive(True, f"rode {m.display(lift)} to level {self.level}")

    def _relocalise(self, x: float, y: float) -> None:
        msg = PoseWithCovarianceStamped()
        msg.header.frame_id, msg.header.stamp = self.settings.map_frame, rospy.Time.now()
        msg.pose.pose = pose(x, y, 0.0, elevation(self.level, self.floor_height))
        msg.pose.covariance = [0.05 if i in (0, 7) else 0.02 if i == 35 else 0.0
                               for i in range(36)]
        self.initialpose.publish(msg)
        time.sleep(self.settings.map_settle)

    @staticmethod
    def _wait(cond: "Callable[[], bool]", timeout: float) -> bool:
        deadline = time.monotonic() + timeout
        while not rospy.is_shutdown() and time.monotonic() < deadline:
            if cond():
                return True
            time.sleep(0.02)
        return False

    def _drive_to(self, x_goal: float, y_goal: float, yaw: float) -> Drive:
        """One MoveBase goal in the global frame; watched on the wall clock. Only a
        move_base abort is a traversal failure; a lost server, a timeout or any other end
        is a fault."""
        x, y, level = self.pose()
        if math.dist((x, y), (x_goal, y_goal)) < 0.2:
            return Drive(True, "already there")
        goal = MoveBaseGoal()
        ps = goal.target_pose
        ps.header.frame_id = self.settings.map_frame
        ps.header.stamp = rospy.Time.now()
        ps.pose = pose(x_goal, y_goal, yaw)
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
