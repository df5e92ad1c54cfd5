#!/usr/bin/python3
"""rostest node: a door the building reports closed is avoided by every robot's plan."""
import time
import unittest

import rosnode
import rospy
import rostest

from osmag_copilot.msg import DoorState, FleetState
from osmag_copilot.srv import PlanRoute

WEST_DOOR, WEST_DOOR_ID = "SBa-F2-08_to_SBa-F2-COR", "-229"


class FleetDoors(unittest.TestCase):
    def test_the_door_feed_closes_a_door_for_every_robot(self):
        rospy.init_node("fleet_doors_test")
        states = []
        rospy.Subscriber("/fleet/state", FleetState, states.append)
        doors = []
        rospy.Subscriber("/door_states", DoorState, doors.append)
        deadline = time.monotonic() + 90.0

        def heard() -> bool:                      # our own subscription may connect later
            names = {d.door_name for d in list(doors)}
            return bool(states and WEST_DOOR_ID in states[-1].closed_doors
                        and WEST_DOOR_ID in names)
        while time.monotonic() < deadline and not heard():
            time.sleep(0.2)
        self.assertTrue(states and WEST_DOOR_ID in states[-1].closed_doors)
        modes = {d.door_name: d.current_mode for d in list(doors)}
        self.assertIn(WEST_DOOR_ID, modes, "the door feed never reached this test")
        self.assertEqual(modes[WEST_DOOR_ID], DoorState.MODE_CLOSED)
        self.assertIn(DoorState.MODE_OPEN, modes.values())
        for robot in ("robot0", "robot1"):
            rospy.wait_for_service(f"/{robot}/copilot/plan", 60)
            plan = rospy.ServiceProxy(f"/{robot}/copilot/plan", PlanRoute)
            deadline = time.monotonic() + 20.0
            res = plan(instruction="bring this to room 2A-208", goal_area="")
            while WEST_DOOR in res.passages and time.monotonic() < deadline:
                time.sleep(0.5)                   # the copilot's copy of the state
                res = plan(instruction="bring this to room 2A-208", goal_area="")
            self.assertTrue(res.success, res.message)
            self.assertNotIn(WEST_DOOR, res.passages)
        pub = rospy.Publisher("/door_states", DoorState, queue_size=10)
        time.sleep(1.0)
        pub.publish(DoorState(door_time=rospy.Time.now(), door_name="no such door",
                              current_mode=DoorState.MODE_CLOSED))
        time.sleep(1.0)
        self.assertIn("/fleet", rosnode.get_node_names())   # a bad name: ignored


if __name__ == "__main__":
    rostest.rosrun("osmag_copilot", "fleet_doors", FleetDoors)
