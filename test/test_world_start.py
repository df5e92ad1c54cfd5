"""Where a robot starts when its world names no start, or a start the map lacks (the demo
world used with another map): a navigable area, chosen the same way each time, warned."""
import pytest

from conftest import DEMO_MAP, PAPER_MAP, ROOT, build_xml, rect, shared
from osmag_copilot import load, parse
from osmag_copilot.errors import WorldError
from osmag_copilot.map.area import AreaType
from osmag_copilot.sim import Simulator, load_world, parse_world
from osmag_copilot.sim.world import default_start_areas

DEMO_WORLD = str(ROOT / "config" / "demo_world.yaml")


@pytest.fixture(scope="module")
def flat():
    """A hall, a long corridor with three doors, an office and a store (one floor)."""
    return parse(build_xml(
        [("hall", rect(0, 0, 10, 6), {}),
         ("COR", rect(10, 0, 40, 2), {"osmAG:areaType": "corridor"}),
         ("office", rect(10, 2, 20, 8), {}), ("store", rect(20, 2, 30, 8), {})],
        [("d1", (10, 0.5), (10, 1.5), "hall", "COR", {}),
         ("d2", (14, 2), (15, 2), "office", "COR", {}),
         ("d3", (24, 2), (25, 2), "store", "COR", {})]))


def test_no_start_puts_the_robot_in_the_corridor_and_says_so(flat):
    w = parse_world({}, flat)
    cor = flat.resolve_area("COR")
    assert default_start_areas(flat)[0] == cor
    s = w.robots[0].start
    assert flat.area_at(s.x, s.y, s.level) == cor
    assert len(w.warnings) == 1 and "names no start" in w.warnings[0]
    assert "COR" in w.warnings[0]
    Simulator(flat, w)                                    # a free pose: no collision
    assert parse_world({}, flat) == w                     # the same start every time


def test_robots_without_start_get_different_areas(flat):
    w = parse_world({"robots": [{"name": "a"}, {"name": "b"}]}, flat)
    a, b = (flat.area_at(r.start.x, r.start.y, r.start.level) for r in w.robots)
    assert a != b and len(w.warnings) == 2
    Simulator(flat, w)


def test_a_start_area_the_map_lacks_falls_back_with_a_warning(flat):
    w = parse_world({"robot": {"start": {"area": "SB-F1-LOBBY", "yaw": 1.0}},
                     "closed_passages": ["d2"]}, flat)
    s = w.robots[0].start
    assert flat.area_at(s.x, s.y, s.level) == flat.resolve_area("COR") and s.yaw == 1.0
    assert w.closed_passages == (flat.resolve_passage("d2"),)     # a world of this map
    assert any("no area is named 'SB-F1-LOBBY'" in m and "another map" in m and
               "COR" in m for m in w.warnings), w.warnings


def test_bad_names_of_a_world_of_this_map_stay_errors(flat):
    with pytest.raises(WorldError, match="closed_passages.*no such door.*another map"):
        parse_world({"robot": {"start": {"area": "office"}},
                     "closed_passages": ["no such door"]}, flat)


def test_the_demo_world_on_another_map_starts_and_closes_nothing(flat):
    w = load_world(DEMO_WORLD, flat)
    assert w.closed_passages == () and w.obstacles == ()
    assert "world of another map" in w.warnings[0] and "SB-F1-LOBBY" in w.warnings[0]
    s = w.robots[0].start
    assert flat.area_at(s.x, s.y, s.level) == flat.resolve_area("COR")
    assert w.robots[0].max_vel_x == 0.8                   # the rest of the world is kept
    Simulator(flat, w)


def test_the_demo_world_on_its_own_map_is_unchanged():
    demo = load(DEMO_MAP)
    w = load_world(DEMO_WORLD, demo)
    assert w.warnings == () and len(w.closed_passages) == 1 and len(w.obstacles) == 1
    assert demo.area_at(w.robots[0].start.x, w.robots[0].start.y, "1") == \
        demo.resolve_area("SB-F1-LOBBY")


def test_the_demo_world_on_the_papers_map():
    m = load(shared(PAPER_MAP))
    w = load_world(DEMO_WORLD, m)
    s = w.robots[0].start
    aid = m.area_at(s.x, s.y, s.level)
    assert aid == default_start_areas(m)[0] and m.areas[aid].area_type is not \
        AreaType.OUTSIDE and s.level == m.levels[0]
    assert m.display(aid) in w.warnings[-1]
    Simulator(m, w)
