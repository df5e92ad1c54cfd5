"""The ROS demo: a notification, an instruction, the mission, a summary and a PNG.

Run by launch/demo.launch (``make demo``) next to the simulator, map server and copilot:
publishes a notification closing the B sector main corridor on floor 1, sends
"bring this document to Lena Hoffmann" to /copilot/navigate, records the robot's
ground-truth poses, prints the result and writes the driven path over the map to a PNG.
"""
import json
import sys
import time
from pathlib import Path

import rospy
from nav_msgs.msg import Odometry

from osmag_copilot.map.loader import load
from osmag_copilot.harness.figures import areas_named, draw_driven_path, event_areas
from osmag_copilot.msg import NavigateAction, NavigateGoal, Notification
from osmag_copilot.srv import ListEvents
from osmag_copilot.ros.action_client import GoalClient

NOTICE = ("Dear all, the B sector main corridor on the first floor is closed today for "
          "floor painting. Please use the other entrances.")


def main() -> int:
    rospy.init_node("copilot_demo")
    osm_map = load(rospy.get_param("~map"))
    out = Path(rospy.get_param("~out", "demo_out")).expanduser()
    instruction = rospy.get_param("~instruction", "please bring this document to Lena "
                                                  "Hoffmann")
    trace = []
    level = {"now": osm_map.levels[0]}
    rospy.Subscriber("level", __import__("std_msgs.msg", fromlist=["String"]).String,
                     lambda m: level.__setitem__("now", m.data))
    rospy.Subscriber("base_pose_ground_truth", Odometry, lambda m: trace.append(
        (m.pose.pose.position.x, m.pose.pose.position.y, level["now"])))
    client = GoalClient("/copilot/navigate", NavigateAction)
    deadline = time.monotonic() + 120.0               # wall clock: sim time runs faster
    while not client.wait_for_server(rospy.Duration(0.1)):
        if time.monotonic() > deadline or rospy.is_shutdown():
            print("demo: the copilot did not come up", file=sys.stderr)
            return 1
        time.sleep(0.1)
    pub = rospy.Publisher("notifications", Notification, queue_size=1, latch=True)
    note = Notification(source="Public Service Office", subject="Corridor closed",
                        body=NOTICE, send_time="")     # "": received now, on the copilot's clock
    pub.publish(note)
    print(f"demo: published notification: {NOTICE}")
    time.sleep(1.0)
    print(f"demo: instruction: {instruction!r}")
    t0 = time.time()
    client.send_goal(NavigateGoal(instruction=instruction))
    deadline = time.monotonic() + 600.0
    while not client.wait_for_result(rospy.Duration(0.1)) and time.monotonic() < deadline:
        time.sleep(0.05)
    res = client.get_result()
    if res is None:
        print("demo: no result", file=sys.stderr)
        return 1
    png = out / "driven_path.png"
    try:
        listed = rospy.ServiceProxy("/copilot/list_events", ListEvents)()
        hard, soft = event_areas(json.loads(listed.json).get("events", []))
    except (rospy.ServiceException, ValueError):
        hard, soft = [], []
    goal = areas_named(osm_map, [res.goal_area])
    print(f"demo: {'SUCCESS' if res.success else 'FAILED'} (code {res.error_code}) "
          f"goal {res.goal_area}, {res.path_length:.1f} m driven in "
          f"{time.time() - t0:.1f} s wall{', degraded' if res.degraded else ''}")
    print(f"demo: passages: {' -> '.join(res.passages)}")
    print(f"demo: {res.message}")
    inside = sum(1 for x, y, lv in trace if osm_map.area_at(x, y, lv) ==
                 osm_map.resolve_area("SBb-F1-COR"))
    outcome = f"{'arrived' if res.success else 'FAILED'}" + \
        (f" in {res.goal_area}" if res.goal_area else "") + \
        f", {res.path_length:.0f} m driven, {inside} samples in the closed corridor"
    draw_driven_path(osm_map, trace, png, f"asked: '{instruction}' after the notice "
                     f"'{note.subject}'\n{outcome}", areas_named(osm_map, hard),
                     areas_named(osm_map, soft), goal[0] if goal else None)
    print(f"demo: odometry samples inside the closed corridor: {inside}")
    print(f"demo: driven path: {png}")
    return 0 if res.success and inside == 0 else 1
