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
from importlib import import_module
from typing import Any

# name -> module: imported at first use (PEP 562), so a process that needs one layer (a
# spawned d_ij worker, the map server) does not load the copilot, its lexicons and LLMs
_WHERE = {
    **dict.fromkeys(("build_copilot", "build_monitor", "build_planner"), "copilot.builder"),
    **dict.fromkeys(("Message", "parse_message"), "copilot.messages"),
    **dict.fromkeys(("Copilot", "Drive", "ErrorCode", "Executor", "MissionResult",
                     "Progress"), "copilot.mission.loop"),
    **dict.fromkeys(("Settings", "SettingsError"), "copilot.settings"),
    **dict.fromkeys(("CacheError", "MapError", "OsmAgError", "UnknownNameError"), "errors"),
    **dict.fromkeys(("Area", "AreaType", "Defect", "MapLoadError", "OsmAgMap", "Passage",
                     "PassageType", "Severity", "VerticalKind", "load", "parse"), "map"),
    **dict.fromkeys(("PassagePlanner", "PlanRequest", "PlanResult", "Waypoint"),
                    "planning.passage_planner"),
}


def __getattr__(name: str) -> Any:
    if name not in _WHERE:
        raise AttributeError(f"module 'osmag_copilot' has no attribute {name!r}")
    value = getattr(import_module(f".{_WHERE[name]}", __name__), name)
    globals()[name] = value
    return value


def __dir__() -> "list[str]":
    return sorted(set(globals()) | set(_WHERE))


__all__ = [
    "Area", "AreaType", "CacheError", "Copilot", "Defect", "Drive", "ErrorCode", "Executor",
    "MapError", "MapLoadError", "Message", "MissionResult", "OsmAgError", "OsmAgMap",
    "Passage", "PassagePlanner", "PassageType", "PlanRequest", "PlanResult", "Progress",
    "Settings", "SettingsError", "Severity", "UnknownNameError", "VerticalKind", "Waypoint",
    "build_copilot", "build_monitor", "build_planner", "load", "parse", "parse_message",
]
__version__ = "0.1.0"
