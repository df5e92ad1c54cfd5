"""Every name the map suggests resolves: an ambiguous name's choices, ``display`` of every
area and passage, and a copilot goal given as one of those choices."""
from datetime import datetime

import pytest

from conftest import metric_osm, rect
from osmag_copilot.copilot.builder import build_copilot
from osmag_copilot.copilot.mission.loop import ErrorCode
from osmag_copilot.copilot.settings import Settings
from osmag_copilot.errors import UnknownNameError
from osmag_copilot.map.loader import load


class _Map:
    """A tiny osmAG document: areas and passages by way id, metric coordinates."""

    def __init__(self):
        self.points = {-1: (0.0, 0.0)}
        self.ways = []
        self._ids = iter(range(-100, -100000, -1))

    def _node(self, p):
        k = next(self._ids)
        self.points[k] = p
        return k

    def area(self, wid, name, ring, level="1", kind="room"):
        refs = [self._node(p) for p in ring]
        self.ways.append((wid, refs + refs[:1], {"osmAG:type": "area", "name": name,
                                                 "level": level, "osmAG:areaType": kind}))

    def door(self, wid, a, b, p, q, level="1"):
        self.ways.append((wid, [self._node(p), self._node(q)],
                          {"osmAG:type": "passage", "level": level, "osmAG:from": a,
                           "osmAG:to": b, "osmAG:passage_type": "opening"}))

    def load(self, tmp_path):
        path = tmp_path / "map.osm"
        path.write_text(metric_osm(self.points, self.ways), encoding="utf-8")
        return load(str(path))


@pytest.fixture
def two_kitchens(tmp_path):
    """A corridor with two rooms named 开水间 (ways -1 and -7), one room whose name is a
    way id of the map ('-2', the corridor's) and one whose name holds an '@'."""
    b = _Map()
    b.area("-2", "COR", rect(0, 0, 30, 3), kind="corridor")
    b.area("-1", "开水间", rect(0, 3, 5, 8))
    b.area("-7", "开水间", rect(10, 3, 15, 8))
    b.area("-8", "-2", rect(20, 3, 25, 8))
    b.area("-9", "Lab@Home", rect(25, 3, 30, 8))
    b.door("-30", "-1", "-2", (1.5, 3), (3.5, 3))
    b.door("-31", "-7", "-2", (11.5, 3), (13.5, 3))
    b.door("-32", "-8", "-2", (21.5, 3), (23.5, 3))
    b.door("-33", "-9", "-2", (26.5, 3), (28.5, 3))
    return b.load(tmp_path)


def _choices(m, text):
    with pytest.raises(UnknownNameError) as info:
        m.resolve_area(text)
    return list(info.value.candidates)


def test_the_choices_of_an_ambiguous_name_each_resolve(two_kitchens):
    m = two_kitchens
    choices = _choices(m, "开水间")
    assert choices == ["way-1", "way-7"]
    assert sorted(m.resolve_area(c) for c in choices) == ["-1", "-7"]
    for spelling in ("-7", "way-7", "way -7", "way/-7", "WAY-7"):
        assert m.resolve_area(spelling) == "-7", spelling


def test_display_of_every_area_and_passage_resolves_back(two_kitchens):
    m = two_kitchens
    for aid in m.areas:
        assert m.resolve_area(m.display(aid)) == aid, m.display(aid)
    for pid in m.passages:
        assert m.resolve_passage(m.display_passage(pid)) == pid, m.display_passage(pid)
    assert m.display("-8") == "-2@1"           # its name '-2' is the corridor's way id
    assert m.resolve_area("-2") == "-2"
    assert m.display("-9") == "Lab@Home" and m.resolve_area("Lab@Home") == "-9"


def test_name_at_level_picks_the_area_of_that_level(tmp_path):
    """X@1 also serves level 2 (a floor link); X@2 must still name the level-2 room."""
    b = _Map()
    b.area("-2", "COR", rect(0, 0, 20, 3), kind="corridor")
    b.area("-3", "COR", rect(0, 0, 20, 3), level="2", kind="corridor")
    b.area("-4", "X", rect(0, 3, 5, 8))
    b.area("-5", "X", rect(0, 3, 5, 8), level="2")
    b.door("-30", "-4", "-2", (1.5, 3), (3.5, 3))
    b.door("-31", "-3", "-4", (1.5, 3), (3.5, 3), level="2")
    b.door("-32", "-5", "-3", (0.5, 3), (1.2, 3), level="2")
    m = b.load(tmp_path)
    assert m.levels_of("-4") == ["1", "2"]
    assert _choices(m, "X") == ["X@1", "X@2"]
    assert m.resolve_area("X@1") == "-4" and m.resolve_area("X@2") == "-5"
    for aid in m.areas:
        assert m.resolve_area(m.display(aid)) == aid


@pytest.mark.parametrize("instruction", ["", "take this there"])
def test_a_suggested_goal_area_is_planned_to(two_kitchens, instruction):
    """The copilot's plan refuses the ambiguous name with the choices, then takes each
    choice as the goal (an instruction naming no area does not undo a given goal)."""
    m = two_kitchens
    cp = build_copilot(m, Settings(experience_file="", events_file=""),
                       now=datetime(2025, 3, 3, 9))
    start = (2.0, 1.5, "1")
    with pytest.raises(UnknownNameError, match=r"say which with one of"):
        cp.plan(instruction, start, goal_area="开水间")
    for choice, aid in (("way-7", "-7"), ("-7", "-7"), ("way-1", "-1")):
        approval, goal, _degraded, why = cp.plan(instruction, start, goal_area=choice)
        assert goal == aid and approval.found, (choice, approval.message)
        assert approval.plan.areas[-1] == aid and why == f"goal given: way{aid}"


def test_a_suggested_goal_area_runs_a_mission(two_kitchens):
    m = two_kitchens
    cp = build_copilot(m, Settings(experience_file="", events_file=""),
                       now=datetime(2025, 3, 3, 9))

    class Here:
        def pose(self):
            return 2.0, 1.5, "1"

        def restrict(self, areas, passages):
            self.route = areas

        def go(self, waypoint):
            from osmag_copilot.copilot.mission.loop import Drive
            return Drive(True, length_m=1.0)

    res = cp.run("", Here(), goal_area="开水间")
    assert res.error_code is ErrorCode.GOAL_NOT_UNDERSTOOD and "way-7" in res.message
    res = cp.run("", Here(), goal_area="way-7")
    assert res.success and res.goal_area == "-7", res.message


def test_english_and_german_usage_names_ground_chinese_named_rooms(tmp_path):
    """'the lecture hall', 'Hörsaal', 'the boiled-water room': the kinds of the map's Chinese
    names (报告厅, 开水间), in any language the building uses (issue 22)."""
    from osmag_copilot.copilot.passage_cost import ground_goal
    b = _Map()
    b.area("-2", "COR", rect(0, 0, 30, 3), kind="corridor")
    b.area("-1", "开水间", rect(0, 3, 5, 8))
    b.area("-3", "E1a-F1-01 报告厅（363人）", rect(10, 3, 20, 8))
    b.door("-30", "-1", "-2", (1.5, 3), (3.5, 3))
    b.door("-31", "-3", "-2", (11.5, 3), (13.5, 3))
    m = b.load(tmp_path)
    for text, goal in (("Deliver the chairs to the lecture hall.", "-3"),
                       ("Bitte zum Hörsaal bringen.", "-3"),
                       ("Bring this kettle to the boiled-water room.", "-1"),
                       ("Bring the thermos to the boiling water room.", "-1")):
        assert ground_goal(m, text).goal_area == goal, text
