"""osmag_copilot: LiDAR navigation on osmAG maps with an LLM as copilot (ROS-free core).

Load a map, plan a passage route, build and run a copilot::

    import osmag_copilot as oc
    m = oc.load("maps/demo_building.osm")
    planner = oc.build_planner(m, oc.Settings())
    route = planner.plan(oc.PlanRequest(goal_area=m.resolve_area("SBc-F2-06"),
                                        start_area=m.resolve_area("SB-F1-LOBBY")))
    copilot = oc.build_copilot(m, oc.Settings(experience_file="", events_file=""))
    copilot.monitor.receive(oc.parse_message("n1", "Corridor B is closed today."))
    result = copilot.run("bring this to SBc-F2-06", executor)   # an oc.Executor

Layers (imports only go down): ``map`` ← ``planning`` ← ``copilot`` ← ``harness``, ``ros``,
``cli``; ``sim`` stands on ``map`` and ``planning``. docs/ARCHITECTURE.md has the picture.
"""
from .copilot.builder import build_copilot, build_monitor, build_planner
from .copilot.messages import Message, parse_message
from .copilot.mission import Copilot, Drive, ErrorCode, Executor, MissionResult, Progress
from .copilot.settings import Settings, SettingsError
from .errors import CacheError, MapError, OsmAgError, UnknownNameError
from .map import (Area, AreaType, Defect, MapLoadError, OsmAgMap, Passage, PassageType,
                  Severity, VerticalKind, load, parse)
from .planning.passage_planner import PassagePlanner, PlanRequest, PlanResult, Waypoint

__all__ = [
    "Area", "AreaType", "CacheError", "Copilot", "Defect", "Drive", "ErrorCode", "Executor",
    "MapError", "MapLoadError", "Message", "MissionResult", "OsmAgError", "OsmAgMap",
    "Passage", "PassagePlanner", "PassageType", "PlanRequest", "PlanResult", "Progress",
    "Settings", "SettingsError", "Severity", "UnknownNameError", "VerticalKind", "Waypoint",
    "build_copilot", "build_monitor", "build_planner", "load", "parse", "parse_message",
]
__version__ = "0.1.0"
