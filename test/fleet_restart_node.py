#!/usr/bin/python3
"""rostest node (issue 20): a closure the fleet restored after a crash still closes.

The fleet judges a kitchen closure, is killed (SIGKILL: a crash) and respawned by
roslaunch, reloads the closure from its files, then judges a second notice. The second
notice's event must not take the restored event's name (a counter restarting at 1 named
it ``f1:office`` and the kitchen closure vanished), robot1's plan to the kitchen must still
fail, and ``/fleet/state`` must count both notices. Every wait is on the wall clock."""
import json
import os
import signal
import sys
import threading
import time
import unittest
import xmlrpc.client
from pathlib import Path

import rosgraph
import rospy
import rostest

from osmag_copilot.msg import FleetState, NavigateResult, Notification
from osmag_copilot.srv import PlanRoute

sys.path.insert(0, str(Path(__file__).resolve().parent))
from copilot_common import wall_wait  # noqa: E402

KITCHEN_ID = "-188"                        # SBc-F1-08, room 1C-108
ROOM_208_ID = "-228"                       # SBa-F2-08, room 2A-208 (floor 2, off the way)
TO_KITCHEN = "bring this to the kitchen"


def fleet_pid():
    """The fleet node's process id, None while it is not registered."""
    master = rosgraph.Master("/fleet_restart_test")
    try:
        uri = master.lookupNode("/fleet")
        code, _msg, pid = xmlrpc.client.ServerProxy(uri).getPid("/fleet_restart_test")
    except (rosgraph.MasterError, OSError, xmlrpc.client.Error):
        return None
    return pid if code == 1 else None


class FleetRestart(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("fleet_restart_test")
        cls.lock = threading.Lock()
        cls.states = []                                  # (wall time, FleetState)
        rospy.Subscriber("/fleet/state", FleetState, cls._on_state)
        cls.notices = rospy.Publisher("/notifications", Notification, queue_size=10)
        rospy.wait_for_service("/robot1/copilot/plan", 120)
        cls.plan_srv = rospy.ServiceProxy("/robot1/copilot/plan", PlanRoute)
        wall_wait(lambda: cls.state() is not None, 60, "/fleet/state")
        wall_wait(lambda: cls.notices.get_num_connections() >= 3, 30,
                  "the fleet and both robots on /notifications")

    @classmethod
    def _on_state(cls, msg):
        with cls.lock:
            cls.states.append((time.monotonic(), msg))
            del cls.states[:-50]

    @classmethod
    def state(cls, since=-1.0):
        with cls.lock:
            fresh = [m for t, m in cls.states if t > since]
        return fresh[-1] if fresh else None

    def plan_to_kitchen(self, timeout=150.0):
        """The plan (a first start's planner may still be computing d_ij: it waits)."""
        res = self.plan_srv(instruction=TO_KITCHEN, goal_area="")
        self.assertNotEqual(res.error_code, NavigateResult.GOAL_NOT_UNDERSTOOD, res.message)
        return res

    def publish(self, subject, body):
        self.notices.publish(Notification(source="office", subject=subject, body=body))

    def events_with(self, area, state):
        return [e for e in state.events if area in e.areas]

    def test_a_restored_closure_survives_a_crash_and_a_new_notice(self):
        free = self.plan_to_kitchen()
        self.assertTrue(free.success, free.message)                # it can fail below
        # 1. the fleet judges the kitchen closure and writes it, with the map's hash
        self.publish("Kitchen closed", "The kitchen 1C-108 is closed today.")
        wall_wait(lambda: self.events_with(KITCHEN_ID, self.state()), 20,
                  "the kitchen closure at the fleet")
        kitchen = self.events_with(KITCHEN_ID, self.state())[0].name
        self.assertEqual(self.state().notifications, 1)
        events_file = Path(rospy.get_param("/fleet/events_file"))
        wall_wait(events_file.exists, 10, f"{events_file}")
        self.assertTrue(json.loads(events_file.read_text())["map_hash"])
        wall_wait(lambda: not self.plan_to_kitchen().success, 20, "robot1's closed kitchen")
        # 2. the fleet node crashes (SIGKILL); roslaunch respawns it (fleet_respawn)
        pid = fleet_pid()
        self.assertIsNotNone(pid)
        os.kill(pid, signal.SIGKILL)
        wall_wait(lambda: fleet_pid() not in (None, pid), 60, "the respawned fleet node")
        killed_at = time.monotonic()
        wall_wait(lambda: self.state(killed_at) is not None, 30, "the new fleet's state")
        after = self.state(killed_at)
        self.assertEqual([e.name for e in self.events_with(KITCHEN_ID, after)], [kitchen])
        self.assertEqual(after.notifications, 1, "the restored count")
        # 3. a second notice after the restart: a new event beside the restored one
        self.publish("Room closed", "Room 2A-208 is closed today.")
        wall_wait(lambda: self.events_with(ROOM_208_ID, self.state()), 20,
                  "the second closure at the fleet")
        time.sleep(2.0)                             # a few heartbeats: nothing else comes
        final = self.state()
        names = [e.name for e in final.events]
        self.assertEqual(len(names), len(set(names)), names)        # no name twice
        self.assertEqual([e.name for e in self.events_with(KITCHEN_ID, final)], [kitchen])
        room = self.events_with(ROOM_208_ID, final)[0]
        self.assertNotEqual(room.name, kitchen)
        self.assertNotIn(KITCHEN_ID, room.areas)
        self.assertEqual(len(final.events), 2, names)
        self.assertEqual(final.notifications, 2, "restored 1 + new 1")
        # 4. the restored closure still closes the kitchen for robot1
        wall_wait(lambda: any(ROOM_208_ID in e.areas for e in self.state().events), 10,
                  "the state at robot1")
        time.sleep(1.5)                              # robot1's copy follows the state
        res = self.plan_to_kitchen()
        self.assertFalse(res.success, f"planned through the closed kitchen: {res}")
        self.assertEqual(res.error_code, NavigateResult.CONFLICT, res.message)
        self.assertIn(kitchen, res.message)


if __name__ == "__main__":
    rostest.rosrun("osmag_copilot", "fleet_restart", FleetRestart)
