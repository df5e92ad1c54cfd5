"""Rendering: free areas, walls, door gaps; the restricted map; map_server files."""
import numpy as np
import yaml

from osmag_copilot.planning.occupancy_grid import (FREE, OCCUPIED, read_pgm,
                                                   render_level, write_map_server)


def _door_probe(m, pid):
    p = m.passages[pid]
    return p.midpoint


def test_full_map_opens_every_door(demo_map):
    grid = render_level(demo_map, "1")
    for p in demo_map.passages.values():
        if p.from_level == p.to_level == "1":
            assert grid.value_at(*p.midpoint) == FREE, p.name
    room = demo_map.areas[demo_map.resolve_area("SBa-F1-02")]
    assert grid.value_at(*room.anchor()) == FREE
    # a wall between two rooms without a door
    assert grid.value_at(10.0, 17.0) == OCCUPIED


def test_restricted_map_frees_only_the_route(demo_map):
    m = demo_map
    route_areas = [m.resolve_area(a) for a in ("SBa-F1-02", "SBa-F1-COR", "SBb-F1-COR")]
    door = m.resolve_passage("SBa-F1-02_to_SBa-F1-COR")
    link = m.resolve_passage("SBa-F1-COR_to_SBb-F1-COR")
    grid = render_level(m, "1", areas=route_areas, passages=[door, link])
    assert grid.value_at(*m.passages[door].midpoint) == FREE
    assert grid.value_at(*m.passages[link].midpoint) == FREE
    unchosen = m.resolve_passage("SBa-F1-03_to_SBa-F1-COR")
    assert grid.value_at(*m.passages[unchosen].midpoint) == OCCUPIED
    other = m.areas[m.resolve_area("SBa-F1-03")]
    assert grid.value_at(*other.anchor()) == OCCUPIED
    beyond = m.resolve_passage("SBb-F1-COR_to_SBc-F1-COR")
    assert grid.value_at(*m.passages[beyond].midpoint) == OCCUPIED


def test_map_server_files(demo_map, tmp_path):
    grid = render_level(demo_map, "2", resolution=0.1)
    pgm, yml = write_map_server(grid, str(tmp_path / "f2"))
    meta = yaml.safe_load(yml.read_text())
    assert meta["image"] == "f2.pgm" and meta["resolution"] == 0.1
    assert meta["origin"][:2] == [round(grid.origin[0], 4), round(grid.origin[1], 4)]
    img = read_pgm(str(pgm))
    assert img.shape == (grid.height, grid.width)
    # top image row is the highest y: flipped relative to the grid
    assert (img[::-1] == 254).sum() == (grid.data == FREE).sum()
    assert ((img[::-1] == 254) == (grid.data == FREE)).all()


def test_door_cuts_through_a_gap_between_mapped_walls():
    """Two rooms mapped 0.2 m apart (as in the paper's building): the door still opens."""
    from conftest import build_xml, rect
    from osmag_copilot import parse
    m = parse(build_xml([("west", rect(0, 0, 5, 4), {}), ("east", rect(5.2, 0, 9, 4), {})],
                        [("door", (5, 1.5), (5, 2.5), "west", "east", {})]))
    grid = render_level(m, "1")
    across = [grid.value_at(x, 2.0) for x in np.arange(4.6, 5.7, 0.025)]
    assert all(v == FREE for v in across)
    assert grid.value_at(5.1, 3.5) != FREE          # beside the door the gap stays shut


def test_an_outside_area_drawn_over_the_building_frees_only_the_outdoors():
    """osmAG outside polygons often enclose the building: its rooms stay rooms."""
    from conftest import build_xml, rect
    from osmag_copilot import parse
    m = parse(build_xml([("outside", rect(0, 0, 20, 20), {"osmAG:areaType": "outside"}),
                         ("hall", rect(5, 5, 15, 15), {})],
                        [("door", (5, 9), (5, 11), "hall", "outside", {})]))
    outside = m.resolve_area("outside")
    grid = render_level(m, "1", areas=[outside], passages=[])
    assert grid.value_at(2.0, 2.0) == FREE
    assert grid.value_at(10.0, 10.0) == OCCUPIED          # the hall is not outdoors
