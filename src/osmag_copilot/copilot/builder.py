"""The one place that wires a copilot from :class:`~.settings.Settings`.

The node, the CLI, the experiment and the benchmarks build settings and call these; no
other module chooses a backend, a cost scheme, a floor height or a clearance.
"""
from __future__ import annotations

from datetime import datetime
from pathlib import Path
from typing import Optional

from ..map.elevation import floor_height_of
from ..map.osmag_map import OsmAgMap
from ..planning.d_ij import DijConfig
from ..planning.distance_table import DistanceTable, Progress, load_or_compute
from ..planning.passage_graph import GraphConfig
from ..planning.passage_planner import PassagePlanner
from .clock import Clock
from .memory.event_book import EventBook
from .notices.event_judge import EventJudge
from .memory.experience import Experience
from .memory.experience_store import ExperienceSource, ExperienceStore
from .llm.backend import LLMError, make_backend
from .llm.llm_copilot import (LLMCopilot, LLMGoalGrounder, LLMMessageJudge, LLMPathJudge,
                              missing_prompts, prompts_dir)
from .judges import MessageJudge, PathJudge
from .notices.mentions import PlaceLexicon
from .mission.loop import Copilot
from .navigation_event_monitor import NavigationEventMonitor, RulePathJudge
from .passage_cost import OfflineGoalGrounder, PassageCostEvaluator
from .settings import Settings, SettingsError


def floor_height(osm_map: OsmAgMap, settings: Settings) -> float:
    """The floor height in force: the map's own ``height`` tags, else the setting."""
    return floor_height_of(osm_map, settings.floor_height)


def dij_config(settings: Settings) -> DijConfig:
    return DijConfig(clearance=settings.clearance)


def graph_config(osm_map: OsmAgMap, settings: Settings) -> GraphConfig:
    return GraphConfig(floor_height(osm_map, settings), settings.elevator_penalty)


def build_llm(osm_map: OsmAgMap, settings: Settings) -> Optional[LLMCopilot]:
    """The checked LLM copilot the ``llm`` setting names; None offline."""
    try:
        backend = make_backend(settings.llm, settings.record or None)
    except LLMError as err:
        raise SettingsError(str(err)) from err
    if backend is None:
        return None
    try:
        prompts = prompts_dir(settings.prompts_dir)
    except FileNotFoundError as err:
        raise SettingsError(str(err)) from err
    missing = missing_prompts(prompts)
    if missing:
        raise SettingsError(f"prompts_dir {prompts} lacks {', '.join(missing)} (.txt)")
    return LLMCopilot(backend, osm_map, settings.llm_config(), prompts)


def build_planner(osm_map: OsmAgMap, settings: Settings,
                  table: Optional[DistanceTable] = None,
                  progress: Optional[Progress] = None) -> PassagePlanner:
    """The passage planner with the settings' clearance (d_ij) and floor height; without
    ``table``, the cached d_ij (computed on a first start, ``progress`` told)."""
    if table is None and progress is not None:
        table = load_or_compute(osm_map, dij_config(settings), progress=progress)
    return PassagePlanner(osm_map, table, graph_config(osm_map, settings),
                          dij_config(settings))


def build_monitor(osm_map: OsmAgMap, settings: Settings,
                  llm: Optional[LLMCopilot] = None, now: Optional[datetime] = None,
                  clock: Optional[Clock] = None) -> NavigationEventMonitor:
    """The NavigationEventMonitor: offline rules, wrapped by the LLM when there is one;
    its clock is ``clock`` (else a scripted clock at ``now``); its events are kept in
    ``events_file`` (reloaded here)."""
    offline_judge = EventJudge(PlaceLexicon(osm_map), settings.robot_profile())
    offline_path = RulePathJudge(osm_map, settings.stairs_ok)
    judge: MessageJudge = offline_judge
    path_judge: PathJudge = offline_path
    if llm is not None:
        judge = LLMMessageJudge(llm, offline_judge, settings.trust_llm_alone,
                                settings.robot_profile())
        path_judge = LLMPathJudge(llm, offline_path)
    return NavigationEventMonitor(osm_map, judge, path_judge, stairs_ok=settings.stairs_ok,
                                  now=now, clock=clock,
                                  book=EventBook(settings.events_file, osm_map=osm_map,
                                                 clear=settings.clear_events))


def build_evaluator(osm_map: OsmAgMap, settings: Settings,
                    llm: Optional[LLMCopilot] = None,
                    experience: Optional[Experience] = None) -> PassageCostEvaluator:
    """The PassageCostEvaluator: pc_i from the settings' cost scheme."""
    grounder = OfflineGoalGrounder(osm_map)
    return PassageCostEvaluator(osm_map, experience,
                                grounder if llm is None else LLMGoalGrounder(llm, grounder),
                                settings.cost_params())


def build_store(osm_map: OsmAgMap, settings: Settings) -> Optional[ExperienceStore]:
    """The experience store at ``experience_file`` (None: experience kept in memory)."""
    if not settings.experience_file:
        return None
    return ExperienceStore(str(Path(settings.experience_file).expanduser()), osm_map)


def build_copilot(osm_map: OsmAgMap, settings: Settings = Settings(), *,
                  llm: Optional[LLMCopilot] = None,
                  planner: Optional[PassagePlanner] = None,
                  monitor: Optional[NavigationEventMonitor] = None,
                  store: Optional[ExperienceSource] = None,
                  now: Optional[datetime] = None, clock: Optional[Clock] = None) -> Copilot:
    """A wired copilot. ``llm`` defaults to what the settings name; ``planner``,
    ``monitor`` and ``store`` may be shared or prebuilt (they must match ``settings``)."""
    if llm is None:
        llm = build_llm(osm_map, settings)
    return Copilot(osm_map,
                   planner or build_planner(osm_map, settings),
                   monitor or build_monitor(osm_map, settings, llm, now, clock),
                   build_evaluator(osm_map, settings, llm),
                   store if store is not None else build_store(osm_map, settings),
                   settings.mission_config(), settings.robot_name)
