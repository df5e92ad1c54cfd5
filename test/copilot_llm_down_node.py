#!/usr/bin/python3
"""rostest node: with the LLM unreachable the mission completes, flagged degraded."""
import sys
import time
import unittest
from pathlib import Path

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from nav_msgs.msg import Path as PathMsg
from std_msgs.msg import String
from visualization_msgs.msg import Marker, MarkerArray

sys.path.insert(0, str(Path(__file__).resolve().parent))
from copilot_common import CopilotClient  # noqa: E402

MAP = str(Path(__file__).resolve().parents[1] / "maps" / "demo_building.osm")


def wait_for_diagnostics(timeout: float = 20.0):
    """The copilot's latest health status from /diagnostics (wall-clock wait)."""
    got = []

    def on(msg):
        got.extend(s for s in msg.status if "copilot" in s.name)
    sub = rospy.Subscriber("/diagnostics", DiagnosticArray, on)
    deadline = time.monotonic() + timeout
    while not got and time.monotonic() < deadline:
        time.sleep(0.1)
    sub.unregister()
    assert got, "no copilot status on /diagnostics"
    return got[-1]


def latched(topic: str, kind, timeout: float = 20.0):
    """The last message of a latched topic, subscribed now (wall-clock wait)."""
    got = []
    sub = rospy.Subscriber(topic, kind, got.append)
    deadline = time.monotonic() + timeout
    while not got and time.monotonic() < deadline:
        time.sleep(0.05)
    sub.unregister()
    assert got, f"nothing latched on {topic}"
    return got[-1]


class CopilotLLMDown(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("copilot_llm_down_test")
        cls.c = CopilotClient(MAP)

    def test_mission_completes_degraded(self):
        c = self.c
        state, res = c.navigate("bring this to room 2A-208")
        self.assertEqual(state, GoalStatus.SUCCEEDED, res.message)
        self.assertTrue(res.success and res.degraded)
        self.assertEqual(res.goal_area, "SBa-F2-08")
        self.assertIn("offline", res.message)
        # the feedback says so too, with the reason the result's message gives
        driving = [f for f in c.feedback if f.state == "driving"]
        self.assertTrue(driving and all(f.degraded for f in driving), c.feedback[-3:])
        self.assertIn("the LLM was unavailable", driving[0].degraded_reason)
        self.assertIn(f"[degraded: {driving[0].degraded_reason}]", res.message)
        route = latched("/copilot/planned_path", PathMsg)
        self.assertTrue(route.poses)                              # this mission's route
        self.assertEqual(latched("/copilot/instruction", String).data,
                         "bring this to room 2A-208")
        diag = wait_for_diagnostics()
        self.assertEqual(diag.level, DiagnosticStatus.WARN, diag.message)
        self.assertIn("LLM degraded", diag.message)
        values = {kv.key: kv.value for kv in diag.values}
        self.assertEqual(values["llm degraded"], "true")
        self.assertTrue(values["llm backend"].startswith("openai-compatible:"))

    def test_refused_goal_clears_the_route(self):
        """After a refused goal no route of the mission before it is shown."""
        state, res = self.c.navigate("bring this to the moon")
        self.assertEqual(state, GoalStatus.ABORTED, res.message)
        self.assertEqual(res.error_code, res.GOAL_NOT_UNDERSTOOD)
        self.assertEqual(latched("/copilot/planned_path", PathMsg).poses, [])
        markers = latched("/copilot/markers", MarkerArray).markers
        self.assertEqual([m.action for m in markers], [Marker.DELETEALL])
        self.assertEqual(latched("/copilot/instruction", String).data,
                         "bring this to the moon")


if __name__ == "__main__":
    rostest.rosrun("osmag_copilot", "copilot_llm_down", CopilotLLMDown)
