#!/usr/bin/python3
"""rostest node: the fault suite (docs/RELIABILITY.md). Every check here is a count that
must stay zero: crashes, closures lifted, hung missions, poisoned stores."""
import json
import math
import os
import signal
import sys
import time
import unittest
import xmlrpc.client
from pathlib import Path

import actionlib
import rosgraph
import rosnode
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import Pose2D
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from rosgraph_msgs.msg import Clock, Log

sys.path.insert(0, str(Path(__file__).resolve().parent))
from copilot_common import CopilotClient, wait_for_server  # noqa: E402
from osmag_copilot.msg import (NavigateGoal, NavigateResult, Notification,  # noqa: E402
                               RideElevatorAction, RideElevatorGoal)

MAP = str(Path(__file__).resolve().parents[1] / "maps" / "demo_building.osm")
LOBBY = (37.5, 6.0, "1")
CLOSURE = "The B sector main corridor on the first floor is closed today for painting."
FLOOD = 20000
FLOOD_WAIT_S = 540.0     # wall: liveness only; on 2026-12-17 the flood took up to ~300 s
MAX_RSS_MB = 250.0


def pid_of(node: str) -> int:
    uri = rosnode.get_api_uri(rosgraph.Master("/copilot_faults"), node, skip_cache=True)
    return int(xmlrpc.client.ServerProxy(uri).getPid("/copilot_faults")[2])


def rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024.0
    return math.nan


def wall_wait(cond, timeout: float, step: float = 0.1) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            if cond():
                return True
        except (rospy.ServiceException, rospy.ROSException, rosnode.ROSNodeIOException,
                OSError):
            pass
        time.sleep(step)
    return False


class CopilotFaults(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("copilot_faults")
        cls.c = CopilotClient(MAP)
        cls.mb = actionlib.SimpleActionClient("/move_base", MoveBaseAction)
        assert wait_for_server(cls.mb, 30.0)
        cls.clock = 0.0
        cls.errors = []
        rospy.Subscriber("/clock", Clock, cls._on_clock, queue_size=1)
        rospy.Subscriber("/rosout_agg", Log, cls._on_log, queue_size=1000)

    @classmethod
    def _on_clock(cls, msg):
        cls.clock = msg.clock.to_sec()

    @classmethod
    def _on_log(cls, msg):
        if msg.name == "/copilot" and msg.level >= Log.ERROR:
            cls.errors.append(msg.msg)

    def move_base(self, frame, x, y, q=(0.0, 0.0, 0.0, 1.0), timeout=60.0):
        g = MoveBaseGoal()
        g.target_pose.header.frame_id = frame
        g.target_pose.pose.position.x, g.target_pose.pose.position.y = x, y
        o = g.target_pose.pose.orientation
        o.x, o.y, o.z, o.w = q
        self.mb.send_goal(g)
        self.assertTrue(wall_wait(lambda: self.mb.get_state() not in
                                  (GoalStatus.PENDING, GoalStatus.ACTIVE), timeout))
        return self.mb.get_state(), self.mb.get_goal_status_text()

    def pose(self):
        with self.c.lock:
            return self.c.trace[-1] if self.c.trace else None

    def test_1_bad_inputs_are_refused_and_crash_nothing(self):
        resp = self.c.teleport_srv(Pose2D(37.5, 6.0, float("nan")), "1", True)
        self.assertFalse(resp.success)
        self.assertIn("finite", resp.message)
        t0 = self.clock
        self.assertTrue(wall_wait(lambda: self.clock > t0 + 1.0, 10.0), "stage_sim died")
        self.c.teleport(*LOBBY)
        for frame, q, why in [("nosuch_frame", (0, 0, 0, 1), "unknown frame"),
                              ("", (0, 0, 0, 1), "unknown frame"),
                              ("map", (0, 0, 0, 0), "not a unit quaternion"),
                              ("map", (0, 0, 5, 5), "not a unit quaternion"),
                              ("map@2", (0, 0, 0, 1), "strict mode")]:
            state, text = self.move_base(frame, 38.5, 6.0, q)
            self.assertEqual(state, GoalStatus.ABORTED, (frame, q, text))
            self.assertIn(why, text)
        start = self.pose()
        state, text = self.move_base("base_link", 1.0, 0.0)     # 1 m ahead, not map (1, 0)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        time.sleep(0.5)
        end = self.pose()
        self.assertLess(math.dist(start[:2], end[:2]), 1.6)
        self.assertGreater(math.dist(start[:2], end[:2]), 0.5)
        state, _ = self.move_base("map", 38.0, 6.0, (0, 0, 0.0, 1.02))   # near-unit: ok
        self.assertEqual(state, GoalStatus.SUCCEEDED)
        ride = actionlib.SimpleActionClient("/ride_elevator", RideElevatorAction)
        self.assertTrue(wait_for_server(ride, 10.0))
        ride.send_goal(RideElevatorGoal(lift_name="", destination_floor="2"))
        self.assertTrue(wall_wait(lambda: ride.get_state() not in
                                  (GoalStatus.PENDING, GoalStatus.ACTIVE), 20.0))
        self.assertEqual(ride.get_state(), GoalStatus.ABORTED)         # not in a lift
        self.assertIn("not inside", ride.get_result().message)
        odd = "\x1b[31m\x00" + "x" * 100000
        resp = self.c.plan(odd, odd)
        self.assertFalse(resp.success)
        self.c.pub.publish(Notification(source=odd, subject=odd, body=odd, send_time=odd))
        self.assertTrue(wall_wait(lambda: self.c.events() is not None, 10.0))

    def test_2_a_clock_attack_lifts_no_closure(self):
        self.c.notify("The kitchen is closed today.", send_time="2099-01-01 00:00")
        self.c.notify("Date: [Jan 1, 2099]\nTime: [9:00 AM]\nWeather: [Sunny]")
        self.c.notify(CLOSURE, subject="Corridor closed")
        self.c.notify("The A sector main corridor on the second floor is busy today.",
                      send_time="not a date at all")
        self.assertTrue(wall_wait(lambda: len(json.loads(self.c.events().json)["events"])
                                  >= 3, 20.0))
        doc = json.loads(self.c.events().json)
        self.assertTrue(doc["now"].startswith("2030-01-"), doc["now"])     # not 2099
        flags = {f for e in doc["events"] for f in e.get("flags", [])}
        self.assertIn("future-send-time", flags)
        self.assertIn("bad-send-time", flags)
        self.c.teleport(*LOBBY)
        resp = self.c.plan("bring this to Lena Hoffmann", "")
        self.assertTrue(resp.success, resp.message)
        self.assertNotIn("SBb-F1-COR", resp.areas)

    def test_3_a_flood_stays_bounded(self):
        n0 = self.c.events().messages
        m = self.c.map
        used = {"SBa-F1-01", "SBc-F1-01", "SBc-F2-06", "SBa-F2-08"}
        rooms = sorted(m.display(a) for a in m.leaf_ids if len(m.passages_of(a)) == 1
                       and m.display(a) not in used and m.areas[a].usage != "elevator"
                       and "F" in m.display(a))[:30]
        for i in range(FLOOD):
            room = rooms[i % len(rooms)]
            body = [CLOSURE, f"Reminder {i}: {CLOSURE}",
                    f"Room {room} is closed today for works.",
                    f"Room {room} is closed on January {1 + i % 28}, 2031 for works.",
                    f"Menu of day {i}: noodles."][i % 5]
            self.c.pub.publish(Notification(source=f"flood{i % 7}", body=body))
        self.assertTrue(wall_wait(lambda: self.c.events().messages >= n0 + FLOOD, FLOOD_WAIT_S,
                                  1.0),
                        "the flood was not consumed")
        reply = self.c.events()
        doc = json.loads(reply.json)
        self.assertLessEqual(doc["total"], 256)
        self.assertLessEqual(len(reply.names), 100)
        self.assertLess(len(reply.json), 300_000)
        rss = rss_mb(pid_of("/copilot"))
        print(f"copilot RSS after {FLOOD} notifications: {rss:.0f} MB, "
              f"{doc['total']} events", flush=True)
        self.assertLess(rss, MAX_RSS_MB)

    def test_4_a_killed_copilot_comes_back_with_its_events(self):
        before = set(self.c.events().names)
        self.assertTrue(before)
        os.kill(pid_of("/copilot"), signal.SIGKILL)
        self.assertTrue(wall_wait(lambda: self.c.events().names is not None and
                                  pid_of("/copilot") > 0, 90.0, 0.5))
        self.assertTrue(wall_wait(lambda: self.c.client.wait_for_server(
            rospy.Duration(0.1)), 60.0))
        after = set(self.c.events().names)
        self.assertTrue(before & after, (before, after))
        self.c.teleport(*LOBBY)
        resp = self.c.plan("bring this to Lena Hoffmann", "")
        self.assertTrue(resp.success, resp.message)
        self.assertNotIn("SBb-F1-COR", resp.areas)               # the closure survived

    def test_5_a_lost_move_base_is_a_failure_not_a_closed_door(self):
        self.errors.clear()
        self.c.teleport(*LOBBY)
        state, res = self.c.navigate("bring this to Priya Raman")          # a normal one
        self.assertEqual(state, GoalStatus.SUCCEEDED, res.message)
        time.sleep(1.0)
        self.assertEqual(self.errors, [])                                   # no ERROR line
        # the map is given back: a plain move_base goal outside the route works
        state, text = self.move_base("map", 37.5, 11.5)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        exp0 = self.c.experience_summary()
        self.c.teleport(*LOBBY)
        self.c.feedback = []
        self.c.client.send_goal(NavigateGoal(instruction="bring this to Priya Raman"),
                                feedback_cb=self.c.feedback.append)
        self.assertTrue(wall_wait(lambda: any(f.current_passage for f in self.c.feedback),
                                  60.0))
        os.kill(pid_of("/stage_sim"), signal.SIGKILL)
        t0 = time.monotonic()
        self.assertTrue(self.c.wait(30.0), "the mission hung")
        waited = time.monotonic() - t0
        res = self.c.client.get_result()
        print(f"move_base lost: mission ended after {waited:.1f} s wall: {res.message}",
              flush=True)
        self.assertLess(waited, 15.0 + 2.0)
        self.assertEqual(res.error_code, NavigateResult.MOVE_BASE_FAILURE)
        self.assertIn("move_base lost", res.message)
        exp1 = self.c.experience_summary()
        self.assertEqual({k: v["failures"] for k, v in exp1.items()},
                         {k: v["failures"] for k, v in exp0.items()}
                         | {k: 0 for k in exp1 if k not in exp0})      # no door blamed
        # stage_sim respawns with its clock at 0: the copilot goes on
        self.assertTrue(wall_wait(lambda: self.mb.wait_for_server(rospy.Duration(0.1)),
                                  90.0))
        self.assertTrue(wall_wait(lambda: pid_of("/stage_sim") > 0, 30.0))
        time.sleep(3.0)
        self.c.teleport(*LOBBY)
        state, res = self.c.navigate("bring this to Lena Hoffmann")
        self.assertEqual(state, GoalStatus.SUCCEEDED,
                         f"{res.message if res else None}: "
                         f"{self.c.client.get_goal_status_text()}")


if __name__ == "__main__":
    rostest.rosrun("osmag_copilot", "copilot_faults", CopilotFaults)
