"""Property tests: random generated buildings load cleanly and are fully navigable."""
import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from osmag_copilot import parse
from osmag_copilot.planning.d_ij import DijConfig
from osmag_copilot.planning.distance_table import compute_table
from osmag_copilot.map.writer import OsmAgWriter
from osmag_copilot.planning.passage_planner import PassagePlanner, PlanRequest
from osmag_copilot.map.projection import LocalFrame

building = st.fixed_dictionaries({
    "lat": st.floats(-60, 60), "lon": st.floats(-179, 179),
    "widths": st.lists(st.floats(2.5, 8.0), min_size=2, max_size=8),
    "depth": st.floats(3.0, 9.0), "corridor": st.floats(1.6, 4.0),
    "door": st.floats(0.0, 1.0), "two_doors": st.lists(st.booleans(), min_size=8, max_size=8),
})


def make(spec) -> bytes:
    w = OsmAgWriter(LocalFrame(spec["lat"], spec["lon"]))
    total = sum(spec["widths"])
    c = spec["corridor"]
    w.area([(0, 0), (total, 0), (total, c), (0, c)],
           {"name": "COR", "level": "1", "osmAG:areaType": "room"})
    x = 0.0
    for i, width in enumerate(spec["widths"]):
        name = f"R{i}"
        w.area([(x, c), (x + width, c), (x + width, c + spec["depth"]), (x, c + spec["depth"])],
               {"name": name, "level": "1", "osmAG:areaType": "room",
                "osmAG:room_number": f"1X-{100 + i}"})
        d0 = x + 0.3 + spec["door"] * (width - 1.5)
        w.passage((d0, c), (d0 + 0.9, c), {"name": f"{name}_to_COR", "osmAG:from": name,
                                           "osmAG:to": "COR", "level": "1"})
        if spec["two_doors"][i] and width > 2.6:
            w.passage((x + width - 1.1, c), (x + width - 0.2, c),
                      {"name": f"{name}_to_COR", "osmAG:from": name, "osmAG:to": "COR",
                       "level": "1"})
        x += width
    return w.to_bytes()


@settings(max_examples=25, deadline=None)
@given(building)
def test_generated_buildings_load_and_route(spec):
    m = parse(make(spec))
    assert m.defects == []
    assert len(m.leaf_ids) == len(spec["widths"]) + 1
    widths = spec["widths"]
    for i, width in enumerate(widths):               # projection keeps the geometry
        area = m.areas[m.resolve_area(f"R{i}")]
        # the writer shares nodes on a 0.1 mm grid
        assert math.isclose(area.polygon.area, width * spec["depth"], rel_tol=1e-4)
    table = compute_table(m, DijConfig())
    assert table.unreachable() == {}
    for d in table.areas.values():
        assert np.allclose(d.lengths, d.lengths.T)
    planner = PassagePlanner(m, table)
    first, last = m.resolve_area("R0"), m.resolve_area(f"R{len(widths) - 1}")
    res = planner.plan(PlanRequest(goal_area=last, start_area=first))
    assert res.found and res.areas[1] == m.resolve_area("COR")
    straight = math.dist(m.areas[first].anchor(), m.areas[last].anchor())
    assert res.length_m >= straight - 1e-6
