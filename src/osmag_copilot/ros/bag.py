"""A recorded mission read back from a bag (``record:=true`` on copilot_sim.launch): the
driven path, the approved routes, the areas avoided and tried to avoid, the instruction
and the result, ready for :func:`osmag_copilot.harness.figures.draw_driven_path`."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import List, Optional, Set, Tuple

import rosbag
from shapely.geometry import Polygon

from ..harness.figures import shorten
from ..map.elevation import level_at_elevation
from ..map.osmag_map import OsmAgMap

TOPICS = ("/base_pose_ground_truth", "/level", "/copilot/planned_path", "/copilot/markers",
          "/notifications", "/copilot/navigate/goal", "/copilot/navigate/feedback",
          "/copilot/navigate/result", "/diagnostics", "/copilot/instruction")
OUTCOME_CHARS = 300      # of the result's message in ``outcome`` (cut at a word, "…")


@dataclass
class RecordedMission:
    trace: List[Tuple[float, float, str]] = field(default_factory=list)
    route: List[Tuple[float, float, str]] = field(default_factory=list)
    avoid: Set[str] = field(default_factory=set)
    soft: Set[str] = field(default_factory=set)
    instruction: str = ""
    notices: List[str] = field(default_factory=list)
    goal_area: Optional[str] = None
    outcome: str = ""


def read_mission(path: str, osm_map: OsmAgMap, floor_height: float) -> RecordedMission:
    """Everything of one or more missions in a bag, in the map's terms (way ids)."""
    out = RecordedMission()
    level = osm_map.levels[0]
    with rosbag.Bag(path) as bag:
        for topic, msg, _t in bag.read_messages(topics=list(TOPICS)):
            if topic == "/level" and msg.data in osm_map.levels:
                level = msg.data
            elif topic == "/base_pose_ground_truth":
                p = msg.pose.pose.position
                out.trace.append((p.x, p.y, level))
            elif topic == "/copilot/planned_path":
                out.route = [(ps.pose.position.x, ps.pose.position.y, level)
                             for ps in msg.poses]
            elif topic == "/copilot/markers":
                _areas_of_markers(osm_map, msg, floor_height, out)
            elif topic == "/notifications":
                out.notices.append(msg.subject or msg.body[:60])
            elif topic == "/copilot/navigate/goal":
                out.instruction = msg.goal.instruction or msg.goal.goal_area
            elif topic == "/copilot/instruction":       # latched: also a late recorder's
                out.instruction = msg.data
            elif topic == "/copilot/navigate/result":
                r = msg.result
                out.outcome = (f"arrived in {r.goal_area}" if r.success else
                               f"failed (code {r.error_code}): "
                               f"{shorten(r.message, OUTCOME_CHARS)}") + \
                    f", {r.path_length:.0f} m driven"
                try:
                    out.goal_area = osm_map.resolve_area(r.goal_area) if r.goal_area \
                        else out.goal_area
                except Exception:                  # noqa: BLE001 - a name from the bag
                    pass
    return out


def _areas_of_markers(osm_map: OsmAgMap, msg: object, floor_height: float,
                      out: RecordedMission) -> None:
    """The copilot's ``avoid`` and ``soft`` outlines back to areas (the outline's centre,
    on the floor its height names)."""
    for m in getattr(msg, "markers", []):
        if m.ns not in ("avoid", "soft") or not m.points:
            continue
        lv = level_at_elevation(osm_map.levels, m.points[0].z - 0.1, floor_height)
        ring = [(p.x, p.y) for p in m.points]
        if lv is None or len(ring) < 3:
            continue
        inside = Polygon(ring).buffer(0).representative_point()
        area = osm_map.area_at(inside.x, inside.y, lv)
        if area is not None:
            (out.avoid if m.ns == "avoid" else out.soft).add(area)
