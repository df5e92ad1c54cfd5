#!/usr/bin/python3
"""rostest node: stage_sim publishes the robot's markers where rviz looks for them (in
base_link, frame-locked, at the served floor's elevation, again after a floor change),
the scan on the rviz config's topic, and the map server labels sized by the area."""
import math
import threading
import time
import unittest
from pathlib import Path

import rospy
import rostest
import yaml
from geometry_msgs.msg import Pose2D
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import LaserScan
from visualization_msgs.msg import Marker, MarkerArray

from osmag_copilot.planning.d_ij import ROBOT_CLEARANCE
from osmag_copilot.planning.map_server import (COLOURS, LABEL_MAX_HEIGHT, LABEL_MIN_HEIGHT)
from osmag_copilot.srv import Teleport

RVIZ = Path(__file__).resolve().parents[1] / "config" / "copilot.rviz"
TIMEOUT = 60.0                       # s, wall clock: sim time runs at max speed-up


class Latest:
    """The last message of a topic, waited for on the wall clock."""

    def __init__(self, topic: str, cls) -> None:
        self.msgs: list = []
        self.cond = threading.Condition()
        rospy.Subscriber(topic, cls, self.on_msg, queue_size=1)

    def on_msg(self, msg) -> None:
        with self.cond:
            self.msgs.append(msg)
            self.cond.notify_all()

    def wait(self, check=lambda m: True, timeout: float = TIMEOUT):
        end = time.monotonic() + timeout
        with self.cond:
            while time.monotonic() < end:
                for m in reversed(self.msgs):
                    if check(m):
                        return m
                self.cond.wait(0.2)
        return None


def displays(cls: str) -> list:
    rviz = yaml.safe_load(RVIZ.read_text(encoding="utf-8"))["Visualization Manager"]
    return [d for d in rviz["Displays"] if d["Class"] == cls and d.get("Enabled")]


class RvizView(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        rospy.init_node("rviz_view_test")
        cls.robot = Latest("/robot_markers", MarkerArray)
        cls.grid = Latest("/map", OccupancyGrid)
        cls.scan = Latest("/base_scan", LaserScan)
        cls.labels = Latest("/osmag_markers", MarkerArray)

    def robot_markers(self, level_z: float) -> list:
        msg = self.robot.wait(lambda m: any(
            k.action == Marker.ADD and abs(min(p.z for p in k.points) - level_z - 0.3) < 1e-6
            for k in m.markers))
        self.assertIsNotNone(msg, f"no robot_markers at z {level_z} + 0.3")
        self.assertEqual(msg.markers[0].action, Marker.DELETEALL)
        return [k for k in msg.markers if k.action == Marker.ADD]

    def test_1_robot_markers_in_base_link_at_the_floor(self) -> None:
        topics = {d["Marker Topic"] for d in displays("rviz/MarkerArray")}
        self.assertIn("/robot_markers", topics)
        grid = self.grid.wait()
        self.assertIsNotNone(grid, "no map")
        markers = self.robot_markers(grid.info.origin.position.z)
        self.assertGreaterEqual(len(markers), 2)
        for m in markers:
            self.assertEqual((m.ns, m.header.frame_id, m.type, m.frame_locked),
                             ("robot", "base_link", Marker.TRIANGLE_LIST, True))
            self.assertEqual(len(m.points) % 3, 0)
            self.assertEqual((m.scale.x, m.scale.y, m.scale.z), (1.0, 1.0, 1.0))
            self.assertEqual((m.color.r, m.color.g, m.color.b), COLOURS["robot"][:3])
        foot = max(math.hypot(p.x, p.y) for p in markers[0].points)
        self.assertAlmostEqual(foot, ROBOT_CLEARANCE, places=6)    # the world's radius
        tip = max((p for p in markers[1].points), key=lambda p: p.x)
        self.assertGreater(tip.x, foot)                            # heading: +x ahead
        self.assertAlmostEqual(tip.y, 0.0, places=6)

    def test_2_scan_on_the_rviz_topic(self) -> None:
        topics = {d["Topic"] for d in displays("rviz/LaserScan")}
        self.assertEqual(topics, {"/base_scan"})
        scan = self.scan.wait()
        self.assertIsNotNone(scan, "no scan on /base_scan")
        self.assertEqual(scan.header.frame_id, "base_laser")
        self.assertTrue(any(math.isfinite(r) for r in scan.ranges))

    def test_3_labels_sized_by_their_area(self) -> None:
        msg = self.labels.wait()
        self.assertIsNotNone(msg, "no osmag_markers")
        heights = {m.text: m.scale.z for m in msg.markers if m.ns == "labels"}
        self.assertTrue(heights)
        self.assertTrue(all(LABEL_MIN_HEIGHT <= h <= LABEL_MAX_HEIGHT
                            for h in heights.values()), heights)
        self.assertGreater(heights["SB-F1-LOBBY"], heights["SB-E1-F1"])

    def test_4_markers_follow_the_robot_to_another_floor(self) -> None:
        rospy.wait_for_service("teleport", TIMEOUT)
        resp = rospy.ServiceProxy("teleport", Teleport)(Pose2D(4.0, 11.5, 0.0), "2", False)
        self.assertTrue(resp.success, resp.message)
        grid = self.grid.wait(lambda g: g.info.origin.position.z > 3.5)
        self.assertIsNotNone(grid, "the map of level 2 never came")
        self.robot_markers(grid.info.origin.position.z)


if __name__ == "__main__":
    rostest.rosrun("osmag_copilot", "rviz_view", RvizView)
