"""A recorded mission drawn from its bag: driven path, route, avoided areas, request and
result, by the bag-plot command."""
import json
from pathlib import Path

import pytest

rosbag = pytest.importorskip("rosbag")
pytest.importorskip("osmag_copilot.msg")

from geometry_msgs.msg import PoseStamped  # noqa: E402
from nav_msgs.msg import Odometry, Path as PathMsg  # noqa: E402
from std_msgs.msg import String  # noqa: E402

from osmag_copilot.cli import main  # noqa: E402
from osmag_copilot.msg import (NavigateActionGoal, NavigateActionResult,  # noqa: E402
                               Notification)
from osmag_copilot.planning.map_server import route_markers  # noqa: E402
from osmag_copilot.ros.convert import markers_to_msg  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
MAP = str(ROOT / "maps" / "demo_building.osm")


def _bag(path, demo_map):
    import rospy
    t = rospy.Time(1)
    cor = demo_map.resolve_area("SBb-F1-COR")
    with rosbag.Bag(str(path), "w") as bag:
        bag.write("/level", String("1"), t)
        bag.write("/notifications", Notification(subject="Corridor closed", body="x"), t)
        g = NavigateActionGoal()
        g.goal.instruction = "bring this to Lena Hoffmann"
        bag.write("/copilot/navigate/goal", g, t)
        route = PathMsg()
        for x, y in ((37.5, 6.0), (37.5, 1.0), (2.0, 1.0), (7.5, 17.0)):
            ps = PoseStamped()
            ps.pose.position.x, ps.pose.position.y = x, y
            route.poses.append(ps)
        bag.write("/copilot/planned_path", route, t)
        bag.write("/copilot/markers", markers_to_msg(
            route_markers(demo_map, "1", [], [cor], []), "map", t), t)
        for i in range(50):
            o = Odometry()
            o.pose.pose.position.x, o.pose.pose.position.y = 37.5 - 0.6 * i, 1.0
            bag.write("/base_pose_ground_truth", o, rospy.Time(1 + i))
        r = NavigateActionResult()
        r.result.success, r.result.goal_area, r.result.path_length = True, "SBa-F1-01", 63.0
        bag.write("/copilot/navigate/result", r, rospy.Time(60))


def test_bag_plot_draws_the_recorded_mission(tmp_path, demo_map, capsys):
    bag = tmp_path / "mission.bag"
    _bag(bag, demo_map)
    out = tmp_path / "mission.png"
    assert main(["bag-plot", str(bag), "--map", MAP, "--out", str(out), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert out.stat().st_size > 10_000
    assert doc["samples"] == 50 and doc["route_waypoints"] == 4
    assert doc["avoid"] == ["SBb-F1-COR"] and "Lena Hoffmann" in doc["instruction"]
    assert doc["outcome"].startswith("arrived in SBa-F1-01")


def test_bag_plot_on_a_file_that_is_no_bag(tmp_path, capsys):
    bad = tmp_path / "x.bag"
    bad.write_bytes(b"not a bag")
    assert main(["bag-plot", str(bad), "--map", MAP, "--out", str(tmp_path / "x.png"),
                 "--json"]) == 1
    assert "cannot read bag" in json.loads(capsys.readouterr().out)["error"]


def test_the_instruction_comes_from_the_latched_topic_when_the_goal_was_missed(
        tmp_path, demo_map, capsys):
    """The recorder subscribed after the goal went out: the copilot's latched
    ~instruction still names what was asked."""
    import rospy
    bag = tmp_path / "late.bag"
    with rosbag.Bag(str(bag), "w") as b:
        b.write("/copilot/instruction", String("bring this to Lena Hoffmann"), rospy.Time(2))
        o = Odometry()
        o.pose.pose.position.x, o.pose.pose.position.y = 37.5, 6.0
        b.write("/base_pose_ground_truth", o, rospy.Time(3))
    out = tmp_path / "late.png"
    assert main(["bag-plot", str(bag), "--map", MAP, "--out", str(out), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["instruction"] == "bring this to Lena Hoffmann"


def test_a_long_failure_is_cut_at_an_item_with_an_ellipsis(tmp_path, demo_map, capsys):
    import rospy
    areas = [f"SBb-F1-ROOM-{i:02d}" for i in range(60)]
    bag = tmp_path / "failed.bag"
    with rosbag.Bag(str(bag), "w") as b:
        r = NavigateActionResult()
        r.result.success, r.result.error_code = False, 2
        r.result.message = f"no path: the monitor had rejected: avoid {', '.join(areas)}"
        b.write("/copilot/navigate/result", r, rospy.Time(5))
    out = tmp_path / "failed.png"
    assert main(["bag-plot", str(bag), "--map", MAP, "--out", str(out), "--json"]) == 0
    outcome = json.loads(capsys.readouterr().out)["outcome"]
    assert outcome.startswith("failed (code 2): no path") and "…" in outcome
    head = outcome.split("…")[0]
    assert head.rstrip(", ").rsplit(" ", 1)[-1] in areas       # a whole name, then "…"
    assert outcome.endswith(" m driven") and len(outcome) < 400
