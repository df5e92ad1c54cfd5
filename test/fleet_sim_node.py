#!/usr/bin/python3
"""rostest node: a fleet of two robots shares what one of them learns, and survives the
fleet node's death and restart."""
import json
import sys
import threading
import time
import unittest
from pathlib import Path

import rosnode
import roslaunch
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus

from osmag_copilot.msg import FleetState, NavigateAction, NavigateGoal, Notification
from osmag_copilot.ros.action_client import GoalClient
from osmag_copilot.srv import GetExperience, PlanRoute

sys.path.insert(0, str(Path(__file__).resolve().parent))
from copilot_common import log_problems, wall_wait  # noqa: E402

WEST_DOOR = "SBa-F2-08_to_SBa-F2-COR"
WEST_DOOR_ID = "-229"


class Robot:
    def __init__(self, name):
        self.name = name
        self.client = GoalClient(f"/{name}/copilot/navigate", NavigateAction)
        wall_wait(lambda: self.client.wait_for_server(rospy.Duration(0.1)), 90,
                  f"/{name}/copilot/navigate")
        rospy.wait_for_service(f"/{name}/copilot/plan", 60)
        self.plan_srv = rospy.ServiceProxy(f"/{name}/copilot/plan", PlanRoute)
        self.feedback = []

    def plan(self, instruction):
        return self.plan_srv(instruction=instruction, goal_area="")

    def navigate(self, instruction, timeout=200):
        self.feedback = []
        self.client.send_goal(NavigateGoal(instruction=instruction),
                              feedback_cb=self.feedback.append)
        wall_wait(lambda: self.client.wait_for_result(rospy.Duration(0.05)), timeout,
                  f"{self.name}'s mission")
        return self.client.get_state(), self.client.get_result()


class FleetSim(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("fleet_sim_test")
        cls.lock = threading.Lock()
        cls.state = None
        rospy.Subscriber("/fleet/state", FleetState, cls._on_state)
        cls.r0, cls.r1 = Robot("robot0"), Robot("robot1")
        wall_wait(lambda: cls.state is not None, 30, "/fleet/state")

    @classmethod
    def _on_state(cls, msg):
        with cls.lock:
            cls.state = msg

    def records(self):
        with self.lock:
            return list(self.state.records) if self.state else []

    def test_fleet(self):
        # robot0 meets the unannounced closed door, records it, replans
        before = self.r1.plan("bring this to room 2A-208")
        self.assertTrue(before.success, before.message)
        self.assertIn(WEST_DOOR, before.passages, before)  # robot1 would try it too
        state, res = self.r0.navigate("bring this to room 2A-208")
        self.assertEqual(state, GoalStatus.SUCCEEDED, res.message)
        self.assertGreaterEqual(len([f for f in self.r0.feedback if f.state == "driving"]), 1)
        wall_wait(lambda: any(r.passage == WEST_DOOR_ID and not r.success
                              for r in self.records()), 15, "robot0's failure at the fleet")
        # robot1's plan avoids the door without trying it
        after = self.r1.plan("bring this to room 2A-208")
        self.assertTrue(after.success, after.message)
        self.assertNotIn(WEST_DOOR, after.passages)
        # the fleet node dies: both robots navigate on their local copies (degraded)
        known = {r.id for r in self.records()}
        rosnode.kill_nodes(["/fleet"])
        wall_wait(lambda: "/fleet" not in rosnode.get_node_names(), 20, "the fleet to die")
        time.sleep(4.0)                                        # > fleet_timeout (3 s)
        notices = rospy.Publisher("/notifications", Notification, queue_size=10)
        time.sleep(1.0)
        notices.publish(Notification(source="office", subject="Kitchen closed",
                                     body="The kitchen 1C-108 is closed today."))
        state, res1 = self.r1.navigate("go to room 2A-203")
        self.assertEqual(state, GoalStatus.SUCCEEDED, res1.message)
        self.assertTrue(any(f.degraded for f in self.r1.feedback))
        self.assertTrue(res1.degraded and "degraded: " in res1.message, res1)  # as it said
        self.assertNotIn(WEST_DOOR, res1.passages)
        state, res0 = self.r0.navigate("go to room 2A-201")
        self.assertEqual(state, GoalStatus.SUCCEEDED, res0.message)
        # restarted: the records made meanwhile reach it, each once
        launch = roslaunch.scriptapi.ROSLaunch()
        launch.start()
        launch.launch(roslaunch.core.Node("osmag_copilot", "fleet_node", name="fleet",
                                          namespace="/", output="screen"))
        wall_wait(lambda: len({r.id for r in self.records()} - known) >=
                  len(res1.passages) + len(res0.passages), 30, "the outage's records")
        time.sleep(3.0)                                         # more hand-over rounds
        ids = [r.id for r in self.records()]
        self.assertEqual(len(ids), len(set(ids)))               # nothing counted twice
        self.assertTrue(known <= set(ids))                      # nothing lost (persisted)
        new = [r for r in self.records() if r.id not in known]
        self.assertEqual({r.robot for r in new}, {"robot0", "robot1"})
        rospy.wait_for_service("/fleet/get_experience", 10)
        summary = json.loads(rospy.ServiceProxy("/fleet/get_experience", GetExperience)()
                             .json)
        self.assertGreaterEqual(summary[WEST_DOOR]["failures"], 1)
        # the notice both robots held during the outage is judged once, after the restart
        wall_wait(lambda: any(e.summary == "Kitchen closed" for e in self.state.events), 20,
                  "the held notice at the fleet")
        time.sleep(2.0)
        self.assertEqual(self.state.notifications, 1)
        # a fleet's normal missions, its death and restart included: no ERROR line
        self.assertEqual(log_problems(), [])
        launch.stop()


if __name__ == "__main__":
    rostest.rosrun("osmag_copilot", "fleet_sim", FleetSim)
