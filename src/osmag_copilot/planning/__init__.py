"""Planning on the map: d_ij inside areas, the passage graph AG', A*, occupancy grids.

Imports only :mod:`osmag_copilot.map` (and the errors).
"""
from .d_ij import ROBOT_CLEARANCE, DijConfig
from .passage_graph import GraphConfig, PassageGraph
from .passage_planner import PassagePlanner, PlanRequest, PlanResult, Waypoint

__all__ = ["ROBOT_CLEARANCE", "DijConfig", "GraphConfig", "PassageGraph", "PassagePlanner",
           "PlanRequest", "PlanResult", "Waypoint"]
