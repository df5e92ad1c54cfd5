#!/usr/bin/python3
"""rostest node: reach a goal; abort behind a closed door on the restricted map; detour
on the full map after seeing the door; clear_costmaps forgets it."""
import math
import threading
import time
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import Pose2D, PoseStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from nav_msgs.srv import GetPlan
from std_srvs.srv import Empty
from visualization_msgs.msg import MarkerArray

from osmag_copilot.srv import ResetMap, RestrictMap, Teleport

START = (4.0, 11.5)
ROOM_08 = (17.0, 8.0)              # behind the locked west door of SBa-F2-08
TIMEOUT = rospy.Duration(120.0)    # wall time: this node does not use /clock


def pose(x, y, frame="map@2"):
    ps = PoseStamped()
    ps.header.frame_id = frame
    ps.pose.position.x, ps.pose.position.y = x, y
    ps.pose.orientation.w = 1.0
    return ps


def path_length(path: Path) -> float:
    pts = [(p.pose.position.x, p.pose.position.y) for p in path.poses]
    return sum(math.dist(a, b) for a, b in zip(pts, pts[1:]))


class Odometer:
    """Distance driven, from base_pose_ground_truth."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.last = None
        self.distance = 0.0
        rospy.Subscriber("base_pose_ground_truth", Odometry, self.on_pose)

    def on_pose(self, msg: Odometry) -> None:
        p = (msg.pose.pose.position.x, msg.pose.pose.position.y)
        with self.lock:
            if self.last is not None:
                self.distance += math.dist(self.last, p)
            self.last = p

    def reset(self) -> None:
        with self.lock:
            self.distance, self.last = 0.0, None


class SimNavigation(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        rospy.init_node("sim_navigation_test")
        cls.client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        assert cls.client.wait_for_server(rospy.Duration(60.0)), "no move_base server"
        for srv in ("restrict_map", "reset_map", "teleport", "move_base/make_plan",
                    "move_base/clear_costmaps"):
            rospy.wait_for_service(srv, 60.0)
        cls.restrict = rospy.ServiceProxy("restrict_map", RestrictMap)
        cls.reset = rospy.ServiceProxy("reset_map", ResetMap)
        cls.teleport = rospy.ServiceProxy("teleport", Teleport)
        cls.make_plan = rospy.ServiceProxy("move_base/make_plan", GetPlan)
        cls.clear = rospy.ServiceProxy("move_base/clear_costmaps", Empty)
        cls.odometer = Odometer()
        deadline = time.monotonic() + 60.0          # the map server follows the robot
        while time.monotonic() < deadline:
            grid = rospy.wait_for_message("map", OccupancyGrid, 30.0)
            if grid.info.origin.position.z == 6.0:
                break
            time.sleep(0.2)
        assert grid.info.origin.position.z == 6.0, "map of level 2 never published"
        time.sleep(1.0)

    def go(self, x, y):
        self.client.send_goal(MoveBaseGoal(target_pose=pose(x, y)))
        self.assertTrue(self.client.wait_for_result(TIMEOUT), "no result in time")
        return self.client.get_state(), self.client.get_goal_status_text()

    def plan_length(self, a, b) -> float:
        path = self.make_plan(pose(*a), pose(*b), 0.0).plan
        self.assertTrue(path.poses, "make_plan found no path")
        return path_length(path)

    def restart(self, clear: bool = True) -> None:
        resp = self.teleport(Pose2D(START[0], START[1], 0.0), "2", clear)
        self.assertTrue(resp.success, resp.message)
        self.odometer.reset()

    def test_1_reaches_a_goal(self) -> None:
        state, text = self.go(20.0, 11.5)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        seen = []
        for _ in range(5):
            truth = rospy.wait_for_message("base_pose_ground_truth", Odometry, 10.0)
            seen.append((round(truth.pose.pose.position.x, 3),
                         round(truth.pose.pose.position.y, 3),
                         round(truth.twist.twist.linear.x, 3), truth.header.stamp.to_sec()))
            time.sleep(0.1)
        where = seen[-1][:2]
        self.assertLess(math.dist(where, (20.0, 11.5)), 0.3, seen)
        plan = rospy.wait_for_message("move_base/GlobalPlanner/plan", Path, 10.0)
        self.assertGreater(len(plan.poses), 10)

    def test_2_restricted_map_behind_a_closed_door_aborts(self) -> None:
        self.restart()
        resp = self.restrict(["SBa-F2-COR", "SBa-F2-08"], ["SBa-F2-08_to_SBa-F2-COR"], [])
        self.assertTrue(resp.success, resp.message)
        self.assertEqual(resp.level, "2")
        markers = rospy.wait_for_message("osmag_markers", MarkerArray, 10.0)
        chosen = {m.ns for m in markers.markers if m.points} & {"passages/chosen"}
        self.assertEqual(chosen, {"passages/chosen"})
        bad = self.restrict(["no such room"], [], [])
        self.assertFalse(bad.success)
        self.assertIn("no such room", bad.message)
        time.sleep(1.0)                               # the simulator takes the new map
        state, text = self.go(*ROOM_08)
        self.assertEqual(state, GoalStatus.ABORTED, text)
        self.assertIn("not connected", text)
        self.assertGreater(self.odometer.distance, 5.0)   # it drove until it saw the door

    def test_3_full_map_detour_then_clear_costmaps_forgets(self) -> None:
        self.assertTrue(self.reset().success)
        self.clear()
        time.sleep(1.0)
        self.restart()
        direct = self.plan_length(START, ROOM_08)
        state, text = self.go(*ROOM_08)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.assertGreater(self.odometer.distance, direct + 5.0)
        self.restart(clear=False)                     # out of the LiDAR's sight of the door
        time.sleep(0.5)
        self.assertGreater(self.plan_length(START, ROOM_08), direct + 5.0)   # remembers
        self.clear()
        self.assertAlmostEqual(self.plan_length(START, ROOM_08), direct, delta=0.3)

    def test_4_teleport_refuses_walls_and_simple_goals_drive(self) -> None:
        resp = self.teleport(Pose2D(0.0, 0.0, 0.0), "2", False)
        self.assertFalse(resp.success)
        self.assertIn("overlaps a wall", resp.message)
        self.restart()
        pub = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
        pub.publish(pose(10.0, 11.5))
        deadline = time.monotonic() + 60.0
        where = START
        while time.monotonic() < deadline and math.dist(where, (10.0, 11.5)) > 0.3:
            truth = rospy.wait_for_message("base_pose_ground_truth", Odometry, 10.0)
            where = (truth.pose.pose.position.x, truth.pose.pose.position.y)
        self.assertLess(math.dist(where, (10.0, 11.5)), 0.3)


if __name__ == "__main__":
    rostest.rosrun("osmag_copilot", "sim_navigation", SimNavigation)
