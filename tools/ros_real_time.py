#!/usr/bin/python3
"""The simulator's real-time factor through ROS beside the same drive in-process.

Run with a master and `roslaunch osmag_copilot sim.launch speedup:=max map:=MAP` up:

    /usr/bin/python3 tools/ros_real_time.py MAP --start AREA --goal AREA

(with the workspace sourced). It sends one move_base goal to the goal area's anchor,
times it on /clock against the wall clock, then drives the same goal from the same start
in the in-process simulator and prints both factors (docs/BENCHMARKS.md).
"""
import argparse
import json
import sys
import threading
import time

import actionlib
import rospy
from geometry_msgs.msg import Pose2D
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from rosgraph_msgs.msg import Clock

from osmag_copilot.map.loader import load
from osmag_copilot.sim import Goal, Simulator, parse_world
from osmag_copilot.srv import Teleport


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("map")
    ap.add_argument("--start", required=True, help="start area (its anchor)")
    ap.add_argument("--goal", required=True, help="goal area (its anchor), same floor")
    ap.add_argument("--timeout", type=float, default=600.0, help="wall seconds")
    args = ap.parse_args()
    m = load(args.map)
    area = m.areas[m.resolve_area(args.start)]
    sx, sy = area.anchor()
    gx, gy = m.areas[m.resolve_area(args.goal)].anchor()

    rospy.init_node("ros_real_time", anonymous=True)
    lock, latest = threading.Lock(), [0.0]

    def on_clock(msg):
        with lock:
            latest[0] = msg.clock.to_sec()
    rospy.Subscriber("/clock", Clock, on_clock)
    rospy.wait_for_service("/teleport", 60)
    rospy.ServiceProxy("/teleport", Teleport)(Pose2D(sx, sy, 0.0), area.level, True)
    client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
    deadline = time.monotonic() + 60
    while not client.wait_for_server(rospy.Duration(0.1)):
        if time.monotonic() > deadline:
            print("no move_base action server", file=sys.stderr)
            return 1
    goal = MoveBaseGoal()
    goal.target_pose.header.frame_id = "map"
    goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = gx, gy
    goal.target_pose.pose.orientation.w = 1.0
    time.sleep(1.0)
    with lock:
        sim0 = latest[0]
    wall0 = time.monotonic()
    client.send_goal(goal)
    while not client.wait_for_result(rospy.Duration(0.05)):
        if time.monotonic() - wall0 > args.timeout:
            print("timed out", file=sys.stderr)
            return 1
    wall = time.monotonic() - wall0
    with lock:
        sim = latest[0] - sim0

    world = parse_world({"robot": {"start": {"x": sx, "y": sy, "level": area.level}}}, m)
    simulator = Simulator(m, world)
    t0 = time.perf_counter()
    t_sim0 = simulator.time
    out = simulator.drive("robot0", Goal(gx, gy, None, area.level), 3600.0)
    in_wall = time.perf_counter() - t0
    in_sim = simulator.time - t_sim0
    print(json.dumps({"ros_sim_s": round(sim, 1), "ros_wall_s": round(wall, 2),
                      "ros_real_time_factor": round(sim / wall, 1),
                      "in_process_sim_s": round(in_sim, 1),
                      "in_process_wall_s": round(in_wall, 2),
                      "in_process_real_time_factor": round(in_sim / in_wall, 1),
                      "reached_in_process": out.reached,
                      "ros_state": client.get_state()}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
