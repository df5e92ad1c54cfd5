"""The ROS demo: a notification, an instruction, the mission, a summary and a PNG.

Run by launch/demo.launch (``make demo``) next to the simulator, map server and copilot:
publishes a notification closing the B sector main corridor on floor 1, sends
"bring this document to Lena Hoffmann" to /copilot/navigate, records the robot's
ground-truth poses, prints the result and writes the driven path over the map to a PNG.
"""
import sys
import time
from pathlib import Path

import actionlib
import rospy
from nav_msgs.msg import Odometry

from osmag_copilot.map.loader import load
from osmag_copilot.msg import NavigateAction, NavigateGoal, Notification
from osmag_copilot.planning.occupancy_grid import FREE, render_level

NOTICE = ("Dear all, the B sector main corridor on the first floor is closed today for "
          "floor painting. Please use the other entrances.")


def plot(osm_map, trace, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    levels = sorted({lv for _, _, lv in trace}) or [osm_map.levels[0]]
    fig, axes = plt.subplots(len(levels), 1, figsize=(12, 4 * len(levels)), squeeze=False)
    for ax, level in zip(axes[:, 0], levels):
        grid = render_level(osm_map, level, resolution=0.1)
        ext = (grid.origin[0], grid.origin[0] + grid.width * grid.resolution,
               grid.origin[1], grid.origin[1] + grid.height * grid.resolution)
        ax.imshow(grid.data == FREE, origin="lower", extent=ext, cmap="gray")
        pts = [(x, y) for x, y, lv in trace if lv == level]
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "r-", lw=2)
            ax.plot(*pts[0], "go") if level == trace[0][2] else None
        ax.set_title(f"level {level}")
        ax.set_aspect("equal")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=80)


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
    client = actionlib.SimpleActionClient("/copilot/navigate", NavigateAction)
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
    plot(osm_map, trace, png)
    print(f"demo: {'SUCCESS' if res.success else 'FAILED'} (code {res.error_code}) "
          f"goal {res.goal_area}, {res.path_length:.1f} m driven in "
          f"{time.time() - t0:.1f} s wall{', degraded' if res.degraded else ''}")
    print(f"demo: passages: {' -> '.join(res.passages)}")
    print(f"demo: {res.message}")
    inside = sum(1 for x, y, lv in trace if osm_map.area_at(x, y, lv) ==
                 osm_map.resolve_area("SBb-F1-COR"))
    print(f"demo: odometry samples inside the closed corridor: {inside}")
    print(f"demo: driven path: {png}")
    return 0 if res.success and inside == 0 else 1
