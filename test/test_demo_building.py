"""The demo building meets its specification and is the committed file."""
from collections import Counter

from conftest import DEMO_MAP

from osmag_copilot import AreaType, PassageType, VerticalKind
from osmag_copilot.harness import demo_building


def test_committed_file_is_the_generator_output():
    assert DEMO_MAP.read_bytes() == demo_building.build()


def test_loads_without_defects(demo_map):
    assert demo_map.defects == []


def test_specification(demo_map):
    m = demo_map
    assert len(m.levels) >= 2
    sectors = [a for a in m.areas.values() if a.area_type is AreaType.STRUCTURE
               and "Sector" in (a.usage or "")]
    assert len({s.usage for s in sectors}) >= 3
    for s in sectors:
        assert s.parent is not None and m.leaves_under(s.id)
    usages = Counter(m.areas[a].usage for a in m.leaf_ids)
    assert usages["lobby"] >= 1 and any("corridor" in (u or "") for u in usages)
    rooms = [m.areas[a] for a in m.leaf_ids if m.areas[a].room_number]
    assert len(rooms) >= 40
    assert sum(1 for r in rooms if r.occupant) >= 20
    assert len({r.usage for r in rooms}) >= 6
    kinds = {p.passage_type for p in m.passages.values()}
    assert {PassageType.HANDLE, PassageType.AUTOMATIC, PassageType.SLIDING} <= kinds
    two_doors = [a for a in m.leaf_ids if m.areas[a].area_type is AreaType.ROOM
                 and m.areas[a].vertical is VerticalKind.NONE and len(m.passages_of(a)) == 2]
    assert len(two_doors) >= 4
    links = [p for p in m.passages.values() if p.inter_floor]
    link_kinds = {m.areas[p.from_area].vertical for p in links}
    assert {VerticalKind.ELEVATOR, VerticalKind.STAIRS} <= link_kinds
    assert any(a.area_type is AreaType.OUTSIDE for a in m.areas.values())
    room_numbers = [r.room_number for r in rooms]
    assert len(set(room_numbers)) == len(room_numbers)


def test_every_room_is_reachable_from_the_lobby_without_stairs(demo_planner):
    from osmag_copilot.planning.passage_planner import PlanRequest
    m = demo_planner.map
    lobby = m.resolve_area("SB-F1-LOBBY")
    for a in m.leaf_ids:
        if a == lobby or m.areas[a].vertical is VerticalKind.STAIRS:
            continue
        res = demo_planner.plan(PlanRequest(goal_area=a, start_area=lobby, no_stairs=True))
        assert res.found, (m.display(a), res.reason)
