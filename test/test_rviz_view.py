"""What rviz shows (config/copilot.rviz and the markers of the core): the robot, its scan
and readable area labels at the default view."""
import math

import pytest
import yaml

from conftest import ROOT
from osmag_copilot.planning.map_server import (COLOURS, LABEL_MIN_HEIGHT, MapServerCore,
                                               label_height, robot_markers, route_markers)

RVIZ = ROOT / "config" / "copilot.rviz"
READABLE_PX = 10.0       # cap height of a room's label on screen at the default view
SMALLEST_PX = 6.0        # no label smaller (elevators, stairs)


@pytest.fixture(scope="module")
def rviz():
    return yaml.safe_load(RVIZ.read_text(encoding="utf-8"))["Visualization Manager"]


def display(rviz, cls, topic_key, topic):
    found = [d for d in rviz["Displays"] if d["Class"] == cls and d.get(topic_key) == topic]
    assert found, f"no {cls} display on {topic} in {RVIZ.name}"
    assert found[0].get("Enabled") is True, f"the {cls} display on {topic} is disabled"
    return found[0]


def rgb(text):
    return tuple(int(v) / 255.0 for v in str(text).split(";"))


def near(a, b, tol=0.15):
    return all(abs(x - y) <= tol for x, y in zip(a[:3], b[:3]))


def test_rviz_shows_the_scan_of_stage_sim_large_enough(rviz):
    scan = display(rviz, "rviz/LaserScan", "Topic", "/base_scan")   # stage_sim's base_scan
    assert float(scan["Size (m)"]) >= 0.1, "1 cm squares vanish at the default view"
    assert scan["Color Transformer"] == "FlatColor"
    assert not near(rgb(scan["Color"]), COLOURS["robot"])


def test_rviz_shows_the_robot_markers_and_the_map_behind_them(rviz):
    display(rviz, "rviz/MarkerArray", "Marker Topic", "/robot_markers")
    grid = display(rviz, "rviz/Map", "Topic", "/map")
    # the map lies at its floor's elevation (z 3 m on level 1), the scan at z 0: drawn
    # in depth order the map would hide the scan
    assert grid["Draw Behind"] is True
    for d in rviz["Displays"]:
        if "Color" in d and d["Class"] != "rviz/LaserScan":
            assert not near(rgb(d["Color"]), COLOURS["robot"]), d["Name"]


def test_robot_marker_is_the_footprint_and_a_heading_pointer():
    radius = 0.25
    foot, pointer = robot_markers(radius, z=3.3)
    assert foot.ns == pointer.ns == "robot" and foot.id != pointer.id
    for m in (foot, pointer):
        assert m.kind == "triangle_list" and len(m.points) % 3 == 0 and m.points
    assert max(math.hypot(x, y) for x, y in foot.points) == pytest.approx(radius)
    assert foot.z > pointer.z >= 3.3                      # the footprint on top
    tip = max(pointer.points, key=lambda p: p[0])
    assert tip[1] == pytest.approx(0.0) and tip[0] > 2 * radius   # ahead: +x of base_link
    ys = [y for _x, y in pointer.points]
    assert max(ys) == pytest.approx(-min(ys)) and max(ys) > radius   # symmetric, wide
    only = robot_markers(radius, size=0.0)
    assert len(only) == 1 and only[0].points == foot.points
    with pytest.raises(ValueError):
        robot_markers(0.0)
    with pytest.raises(ValueError):
        robot_markers(radius, size=-1.0)


def test_robot_colour_is_used_by_no_route_area_or_passage(demo_map):
    robot = COLOURS["robot"]
    others = [c for k, c in COLOURS.items() if not k.startswith("robot")]
    assert all(not near(robot, c, 0.3) for c in others)
    core = MapServerCore(demo_map, level="1", closed=["SBa-F1-08_to_SBa-F1-COR"])
    core.restrict(["SBa-F1-COR", "SBa-F1-08"])
    route = route_markers(demo_map, "1", ["SBa-F1-COR"], ["SBb-F1-COR"], ["SB-F1-LOBBY"],
                          ["SBa-F1-08_to_SBa-F1-COR"])
    for m in core.markers() + route:
        assert not near(m.colour, robot, 0.3), m.ns


def test_area_labels_are_readable_at_the_default_view(rviz, demo_map):
    view = rviz["Views"]["Current"]
    assert view["Class"] == "rviz/TopDownOrtho"
    px_per_m = float(view["Scale"])
    for level in demo_map.levels:
        core = MapServerCore(demo_map, level=level)
        areas = {demo_map.display(a): demo_map.areas[a] for a in demo_map.leaves_on_level(level)}
        for m in core.markers():
            if m.kind != "text":
                continue
            x0, y0, x1, y1 = areas[m.text].polygon.bounds
            px = m.width * px_per_m
            assert px >= SMALLEST_PX, (m.text, px)
            if x1 - x0 >= 5.0 and y1 - y0 >= 3.0:            # rooms, corridors, halls
                assert px >= READABLE_PX, (m.text, px)
                assert 0.5 * len(m.text) * m.width <= x1 - x0, m.text   # fits across


def test_label_height_follows_the_area_size_or_the_parameter(demo_map):
    room, hall = label_height("SBa-F1-06", 5.0, 8.0), label_height("SB-F1-LOBBY", 25.0, 8.0)
    assert LABEL_MIN_HEIGHT <= room < hall
    assert label_height("SBa-F1-COR", 25.0, 3.0) <= 0.4 * 3.0       # a corridor's depth
    assert label_height("x" * 40, 1.0, 1.0) == LABEL_MIN_HEIGHT
    fixed = MapServerCore(demo_map, level="1", label_height=0.8)
    assert {m.width for m in fixed.markers() if m.kind == "text"} == {0.8}
    for bad in (-1.0, math.nan, math.inf):
        with pytest.raises(ValueError, match="label_height"):
            MapServerCore(demo_map, label_height=bad)
