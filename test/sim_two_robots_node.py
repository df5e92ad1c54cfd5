#!/usr/bin/python3
"""rostest node: two namespaced robots navigate at once in one stage_sim."""
import sys
import time
import unittest
from pathlib import Path

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

sys.path.insert(0, str(Path(__file__).resolve().parent))
from copilot_common import wait_for_result, wait_for_server  # noqa: E402
from osmag_copilot.srv import RestrictMap  # noqa: E402

ROBOTS = ("copilot", "baseline")


def goal(x, y):
    ps = PoseStamped()
    ps.header.frame_id = "map"
    ps.pose.position.x, ps.pose.position.y = x, y
    ps.pose.orientation.w = 1.0
    return MoveBaseGoal(target_pose=ps)


class TwoRobots(unittest.TestCase):
    def test_both_robots_reach_their_goals_at_once(self) -> None:
        rospy.init_node("sim_two_robots_test")
        clients = {}
        for ns in ROBOTS:
            clients[ns] = actionlib.SimpleActionClient(f"/{ns}/move_base", MoveBaseAction)
            self.assertTrue(wait_for_server(clients[ns], 60.0))
            scan = rospy.wait_for_message(f"/{ns}/base_scan", LaserScan, 30.0)
            self.assertEqual(scan.header.frame_id, f"{ns}/base_laser")
            odom = rospy.wait_for_message(f"/{ns}/odom", Odometry, 30.0)
            self.assertEqual(odom.child_frame_id, f"{ns}/base_link")
        rospy.wait_for_service("/copilot/restrict_map", 30.0)
        restrict = rospy.ServiceProxy("/copilot/restrict_map", RestrictMap)
        self.assertTrue(restrict(["SBa-F2-COR", "SBa-F2-08"],
                                 ["SBa-F2-08_to_SBa-F2-COR_2"], []).success)
        frames = set()
        deadline = time.monotonic() + 20.0
        while len(frames) < 4 and time.monotonic() < deadline:
            tf = rospy.wait_for_message("/tf", TFMessage, 10.0)
            frames |= {t.child_frame_id for t in tf.transforms}
        self.assertTrue({"copilot/base_link", "baseline/base_link"} <= frames, frames)
        time.sleep(1.0)
        for ns in ROBOTS:                       # both at once, before waiting on either
            clients[ns].send_goal(goal(17.0, 8.0))
        for ns in ROBOTS:
            self.assertTrue(wait_for_result(clients[ns], 120.0))
            self.assertEqual(clients[ns].get_state(), GoalStatus.SUCCEEDED,
                             f"{ns}: {clients[ns].get_goal_status_text()}")


if __name__ == "__main__":
    rostest.rosrun("osmag_copilot", "sim_two_robots", TwoRobots)
