"""The copilot: notifications to events, PassageCostEvaluator, NavigationEventMonitor,
experience, LLM backends, the mission loop, settings and the one builder.

Imports :mod:`osmag_copilot.map` and :mod:`osmag_copilot.planning`; never the simulator.
"""
from .builder import build_copilot, build_evaluator, build_llm, build_monitor, build_planner
from .mission.loop import Copilot, MissionResult, Progress
from .settings import Settings, SettingsError

__all__ = ["Copilot", "MissionResult", "Progress", "Settings", "SettingsError",
           "build_copilot", "build_evaluator", "build_llm", "build_monitor",
           "build_planner"]
