"""Settings: every number and choice that shapes a copilot, in one frozen dataclass.

The node's parameters, the CLI's options, the experiment and the benchmarks all build a
:class:`Settings`; :func:`osmag_copilot.copilot.builder.build_copilot` turns it into a
wired copilot. Defaults come from the modules that own each number (the d_ij clearance,
the floor height, d_soft, the cost scheme, the LLM options, the mission limits), so a
default is written once. ``config/copilot.yaml`` documents the same names.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields
from typing import Any, Callable, Dict, Mapping, Type, TypeVar

from ..errors import OsmAgError
from ..map.elevation import DEFAULT_FLOOR_HEIGHT
from ..planning.d_ij import ROBOT_CLEARANCE
from ..planning.passage_graph import GraphConfig
from ..planning.passage_planner import D_SOFT
from .llm.backend import LLMConfig
from .mission.loop import SOFT_DETOUR, MissionConfig
from .notices.profile import SITE_NAMES, RobotProfile
from .passage_cost import CostParams

DEFAULT_EXPERIENCE_FILE = "~/.ros/osmag_copilot/experience.json"
DEFAULT_EVENTS_FILE = "~/.ros/osmag_copilot/events.json"


class SettingsError(OsmAgError):
    """A setting of the wrong type or out of its range."""


@dataclass(frozen=True)
class Settings:
    """One copilot's configuration (names as the node's ``~parameters``)."""

    # the LLM backend and its options
    llm: str = "offline"                  # offline | openai:M | ollama:M | ... | replay:F
    record: str = ""                      # cassette file recording every exchange
    temperature: float = LLMConfig.temperature
    max_tokens: int = LLMConfig.max_tokens
    llm_timeout: float = LLMConfig.timeout_s
    llm_retries: int = LLMConfig.retries
    prompts_dir: str = ""                 # "" : found beside the package
    trust_llm_alone: bool = False         # false: what the offline rules close stays closed
    # the robot and the building
    clearance: float = ROBOT_CLEARANCE    # m kept from walls: d_ij, grids, simulated robot
    floor_height: float = DEFAULT_FLOOR_HEIGHT   # m per floor unless the map's tags say
    elevator_penalty: float = GraphConfig.elevator_penalty
    stairs_ok: bool = False               # a wheeled robot never takes stairs
    # the robot profile: what the robot needs, for reading notices (docs/COPILOT.md)
    networked: bool = True                # needs the network: Wi-Fi works there are soft
    wheeled: bool = True                  # on wheels: wet or slippery floors are soft
    carries_payload: bool = True          # carries things: crowds are soft
    site_names: str = ",".join(SITE_NAMES)   # the building's own names (comma-separated)
    # passage costs pc_i and d_soft
    d_soft: float = D_SOFT
    soft_detour: float = SOFT_DETOUR      # route around areas to try to avoid up to this ratio
    cost_base: float = CostParams.base
    cost_likely_open: float = CostParams.likely_open
    cost_failure: float = CostParams.failure
    cost_max: float = CostParams.max_cost
    failure_half_life_h: float = CostParams.half_life_h
    # the mission loop
    approval_rounds: int = MissionConfig.approval_rounds
    max_replans: int = MissionConfig.max_replans
    use_monitor: bool = MissionConfig.use_monitor
    use_cost_evaluator: bool = MissionConfig.use_cost_evaluator
    failure_validity_s: float = MissionConfig.failure_validity_s
    # experience
    experience_file: str = DEFAULT_EXPERIENCE_FILE   # "" : kept in memory only
    events_file: str = DEFAULT_EVENTS_FILE           # tracked events; "" : in memory only
    clear_events: bool = False            # true: set the events file aside at start
    robot_name: str = ""

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, float) and not math.isfinite(value):
                raise SettingsError(f"{f.name} must be a finite number, got {value}")
        positive = ("clearance", "floor_height", "llm_timeout", "max_tokens",
                    "approval_rounds")
        non_negative = ("elevator_penalty", "d_soft", "soft_detour", "cost_base",
                        "cost_likely_open",
                        "cost_failure", "cost_max", "failure_half_life_h", "max_replans",
                        "failure_validity_s",
                        "llm_retries", "temperature")
        for name in positive:
            if getattr(self, name) <= 0:
                raise SettingsError(f"{name} must be > 0, got {getattr(self, name)}")
        for name in non_negative:
            if getattr(self, name) < 0:
                raise SettingsError(f"{name} must be >= 0, got {getattr(self, name)}")

    # --- building from outside ------------------------------------------------------
    @classmethod
    def from_mapping(cls, values: Mapping[str, Any]) -> "Settings":
        """Settings from names and values (YAML, ROS parameters); unknown names and
        values of the wrong type are errors."""
        return settings_from(cls, values)

    @classmethod
    def from_params(cls, get: Callable[[str, Any], Any]) -> "Settings":
        """Settings read one by one through ``get(name, default)`` (``rospy.get_param``
        with a ``~`` prefix); the defaults are this class's."""
        return settings_from(cls, {name: get(name, value)
                                   for name, value in defaults_of(cls).items()})

    # --- what the modules take ------------------------------------------------------
    def llm_config(self) -> LLMConfig:
        return LLMConfig(temperature=self.temperature, max_tokens=self.max_tokens,
                         timeout_s=self.llm_timeout, retries=self.llm_retries)

    def cost_params(self) -> CostParams:
        return CostParams(base=self.cost_base, likely_open=self.cost_likely_open,
                          failure=self.cost_failure, max_cost=self.cost_max,
                          half_life_h=self.failure_half_life_h)

    def robot_profile(self) -> RobotProfile:
        return RobotProfile(networked=self.networked, wheeled=self.wheeled,
                            carries_payload=self.carries_payload, stairs=self.stairs_ok,
                            site_names=tuple(n.strip() for n in self.site_names.split(",")
                                             if n.strip()))

    def mission_config(self) -> MissionConfig:
        return MissionConfig(approval_rounds=self.approval_rounds,
                             max_replans=self.max_replans, use_monitor=self.use_monitor,
                             use_cost_evaluator=self.use_cost_evaluator,
                             no_stairs=not self.stairs_ok, d_soft=self.d_soft,
                             soft_detour=self.soft_detour,
                             failure_validity_s=self.failure_validity_s)


T = TypeVar("T")


def settings_from(cls: Type[T], values: Mapping[str, Any]) -> T:
    """An instance of the frozen dataclass ``cls`` from names and values, each coerced
    to its default's type; unknown names are an error."""
    known = {f.name for f in fields(cls)}
    unknown = sorted(set(values) - known)
    if unknown:
        raise SettingsError(f"unknown settings {unknown}; known: {sorted(known)}")
    defaults = defaults_of(cls)
    return cls(**{k: _coerce(k, v, defaults[k]) for k, v in values.items()})


def defaults_of(cls: Type[Any]) -> Dict[str, Any]:
    """Every field of a settings dataclass with its default."""
    return asdict(cls())


def _coerce(name: str, value: Any, default: Any) -> Any:
    """``value`` as the type of ``default`` (ints are accepted for floats)."""
    if isinstance(default, bool):
        if isinstance(value, bool):
            return value
        if isinstance(value, str) and value.strip().lower() in ("true", "false"):
            return value.strip().lower() == "true"
        raise SettingsError(f"{name} must be true or false, got {value!r}")
    if isinstance(default, (int, float)):
        if isinstance(value, bool) or not isinstance(value, (int, float, str)):
            raise SettingsError(f"{name} must be a number, got {value!r}")
        try:
            number = float(value)
        except ValueError as err:
            raise SettingsError(f"{name} must be a number, got {value!r}") from err
        if isinstance(default, int):
            if not number.is_integer():
                raise SettingsError(f"{name} must be a whole number, got {value!r}")
            return int(number)
        return number
    if value is None:
        return ""
    return str(value)
