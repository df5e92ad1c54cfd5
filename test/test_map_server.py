"""The map server's core: floors, restriction to a route, reset, markers, elevation."""
import pytest

from osmag_copilot.errors import UnknownNameError
from osmag_copilot.map.elevation import level_at_elevation
from osmag_copilot.planning.map_server import MapServerCore, PassageState
from osmag_copilot.planning.occupancy_grid import FREE, OCCUPIED


def test_restrict_frees_only_the_route_and_reset_restores(demo_map):
    core = MapServerCore(demo_map, level="2", closed=["SBa-F2-08_to_SBa-F2-COR"])
    full = core.grid()
    assert full.value_at(17.0, 8.0) == FREE and full.value_at(36.0, 16.0) == FREE
    r = core.restrict(["SBa-F2-COR", "SBa-F2-08"], infeasible=["SBa-F2-08_to_SBa-F2-COR_2"])
    assert len(r.areas) == 2 and len(r.passages) == 2       # both doors join the two areas
    grid = core.grid()
    assert grid.value_at(17.0, 8.0) == FREE and grid.value_at(10.0, 11.5) == FREE
    assert grid.value_at(36.0, 16.0) == OCCUPIED              # a room off the route
    assert core.passage_state(demo_map.resolve_passage("SBa-F2-08_to_SBa-F2-COR")) \
        is PassageState.CLOSED
    assert core.passage_state(demo_map.resolve_passage("SBa-F2-08_to_SBa-F2-COR_2")) \
        is PassageState.INFEASIBLE
    core.reset()
    assert core.grid().value_at(36.0, 16.0) == FREE


def test_restrict_with_an_unknown_name_keeps_the_served_map(demo_map):
    core = MapServerCore(demo_map, level="1")
    core.restrict(["SB-F1-LOBBY"])
    before = core.grid()
    with pytest.raises(UnknownNameError):
        core.restrict(["SB-F1-LOBBY", "no such room"])
    assert core.grid() is before
    with pytest.raises(ValueError, match="at least one area"):
        core.restrict([])


def test_levels_and_elevation_round_trip(demo_map):
    core = MapServerCore(demo_map, floor_height=3.5)
    assert core.level == "1" and not core.set_level("1") and core.set_level("2")
    assert core.grid().level == "2" and core.elevation() == pytest.approx(7.0)
    assert level_at_elevation(demo_map.levels, 7.0, 3.5) == "2"
    assert level_at_elevation(demo_map.levels, 5.2, 3.5) is None
    with pytest.raises(ValueError, match="no level"):
        core.set_level("9")


def test_markers_colour_passages_by_state(demo_map):
    core = MapServerCore(demo_map, level="2", closed=["SBa-F2-08_to_SBa-F2-COR"])
    core.restrict(["SBa-F2-COR", "SBb-F2-COR"])
    ms = core.markers()
    kinds = {m.ns for m in ms}
    assert {"areas", "labels", "passages/open", "passages/chosen", "passages/closed"} <= kinds
    labels = {m.text for m in ms if m.kind == "text"}
    assert "SBa-F2-08" in labels
    assert all(m.z == pytest.approx(core.elevation()) for m in ms if m.ns == "areas")
