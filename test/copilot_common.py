"""Helpers of the copilot rostest nodes (not a test module)."""
import json
import math
import threading
import time
from pathlib import Path

import actionlib
import rospy
from geometry_msgs.msg import Pose2D
from nav_msgs.msg import Odometry
from std_msgs.msg import String

from osmag_copilot import load
from osmag_copilot.msg import NavigateAction, NavigateGoal, Notification
from osmag_copilot.srv import GetExperience, ListEvents, PlanRoute, Teleport
from osmag_copilot.ros.action_client import GoalClient


def log_problems(skip: "tuple[str, ...]" = ()) -> "list[str]":
    """Every ERROR/FATAL line and Traceback that any node of this launch logged so far
    (the rospy log files of the run: every rosout message of every node, from its start,
    and the captured output of nodes that log to files); ``skip``: lines to ignore."""
    import rospkg
    run = rospy.get_param("/run_id")
    found = []
    for path in sorted((Path(rospkg.get_log_dir()) / run).glob("*.log")):
        for line in path.read_text(encoding="utf-8", errors="replace").splitlines():
            bad = "][ERROR]" in line or "][FATAL]" in line or line.startswith("Traceback")
            if bad and not any(s in line for s in skip):
                found.append(f"{path.name}: {line}")
    return found


def wall_wait(predicate, timeout: float, what: str) -> None:
    """Wait for ``predicate`` on the wall clock (sim time may run far faster or stop)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return
        time.sleep(0.1)
    raise AssertionError(f"timed out after {timeout:g} s waiting for {what}")


def wait_for_server(client: actionlib.SimpleActionClient, timeout: float) -> bool:
    """``client.wait_for_server`` bounded on the wall clock (sim time may run 50x faster,
    or stand still before the first /clock)."""
    deadline = time.monotonic() + timeout
    while not client.wait_for_server(rospy.Duration(0.1)):
        if time.monotonic() >= deadline:
            return False
        time.sleep(0.05)
    return True


def wait_for_result(client: actionlib.SimpleActionClient, timeout: float) -> bool:
    """``client.wait_for_result`` bounded on the wall clock."""
    deadline = time.monotonic() + timeout
    while not client.wait_for_result(rospy.Duration(0.05)):
        if time.monotonic() >= deadline:
            return False
    return True


class CopilotClient:
    def __init__(self, map_path: str) -> None:
        self.map = load(map_path)
        self.client = GoalClient("/copilot/navigate", NavigateAction)
        assert wait_for_server(self.client, 90.0), "no /copilot/navigate"
        for srv in ("/copilot/plan", "/copilot/list_events", "/copilot/get_experience",
                    "/teleport"):
            rospy.wait_for_service(srv, 60.0)
        self.plan = rospy.ServiceProxy("/copilot/plan", PlanRoute)
        self.events = rospy.ServiceProxy("/copilot/list_events", ListEvents)
        self.experience = rospy.ServiceProxy("/copilot/get_experience", GetExperience)
        self.teleport_srv = rospy.ServiceProxy("/teleport", Teleport)
        self.pub = rospy.Publisher("/notifications", Notification, queue_size=None)
        self.lock = threading.Lock()
        self.trace = []
        self.level = "2"
        self.feedback = []
        rospy.Subscriber("/level", String, self._on_level)
        rospy.Subscriber("/base_pose_ground_truth", Odometry, self._on_pose)
        deadline = time.monotonic() + 10.0
        while self.pub.get_num_connections() == 0 and time.monotonic() < deadline:
            time.sleep(0.1)

    def _on_level(self, msg):
        self.level = msg.data

    def _on_pose(self, msg):
        with self.lock:
            self.trace.append((msg.pose.pose.position.x, msg.pose.pose.position.y,
                               self.level))

    def areas_visited(self):
        with self.lock:
            pts = list(self.trace)
        return {self.map.area_at(x, y, lv) for x, y, lv in pts} - {None}

    def reset_trace(self):
        with self.lock:
            self.trace = []

    def teleport(self, x, y, level):
        resp = self.teleport_srv(Pose2D(x, y, 0.0), level, True)
        assert resp.success, resp.message
        time.sleep(1.0)                      # the map server follows the level
        self.reset_trace()

    def notify(self, body, subject="", source="test", send_time=""):
        """A notice; without a send time it is received now, on the copilot's clock."""
        self.pub.publish(Notification(source=source, subject=subject, body=body,
                                      send_time=send_time))

    def navigate(self, instruction, timeout=240.0, cancel_after=None):
        self.feedback = []
        self.client.send_goal(NavigateGoal(instruction=instruction),
                              feedback_cb=self.feedback.append)
        if cancel_after is not None:
            deadline = time.monotonic() + 60.0
            while time.monotonic() < deadline and not any(
                    f.current_passage for f in self.feedback):
                time.sleep(0.05)
            time.sleep(cancel_after)
            self.client.cancel_goal()
        assert self.wait(timeout), "no result in time"
        return self.client.get_state(), self.client.get_result()

    def wait(self, timeout: float) -> bool:
        """Wait for the result on the wall clock (simulated time runs far faster)."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.client.wait_for_result(rospy.Duration(0.1)):
                return True
            time.sleep(0.05)
        return False

    def experience_summary(self):
        return json.loads(self.experience().json)


def dist(a, b):
    return math.dist(a, b)
