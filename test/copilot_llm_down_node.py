#!/usr/bin/python3
"""rostest node: with the LLM unreachable the mission completes, flagged degraded."""
import sys
import unittest
from pathlib import Path

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus

sys.path.insert(0, str(Path(__file__).resolve().parent))
from copilot_common import CopilotClient  # noqa: E402

MAP = str(Path(__file__).resolve().parents[1] / "maps" / "demo_building.osm")


class CopilotLLMDown(unittest.TestCase):
    def test_mission_completes_degraded(self):
        rospy.init_node("copilot_llm_down_test")
        c = CopilotClient(MAP)
        state, res = c.navigate("bring this to room 2A-208")
        self.assertEqual(state, GoalStatus.SUCCEEDED, res.message)
        self.assertTrue(res.success and res.degraded)
        self.assertEqual(res.goal_area, "SBa-F2-08")
        self.assertIn("offline", res.message)


if __name__ == "__main__":
    rostest.rosrun("osmag_copilot", "copilot_llm_down", CopilotLLMDown)
