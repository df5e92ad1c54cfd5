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


class CopilotLLMDown(unittest.TestCase):
    def test_mission_completes_degraded(self):
        rospy.init_node("copilot_llm_down_test")
        c = CopilotClient(MAP)
        state, res = c.navigate("bring this to room 2A-208")
        self.assertEqual(state, GoalStatus.SUCCEEDED, res.message)
        self.assertTrue(res.success and res.degraded)
        self.assertEqual(res.goal_area, "SBa-F2-08")
        self.assertIn("offline", res.message)
        diag = wait_for_diagnostics()
        self.assertEqual(diag.level, DiagnosticStatus.WARN, diag.message)
        self.assertIn("LLM degraded", diag.message)
        values = {kv.key: kv.value for kv in diag.values}
        self.assertEqual(values["llm degraded"], "true")
        self.assertTrue(values["llm backend"].startswith("openai-compatible:"))


if __name__ == "__main__":
    rostest.rosrun("osmag_copilot", "copilot_llm_down", CopilotLLMDown)
