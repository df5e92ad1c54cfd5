"""The robot profile: what a robot needs, so that a notice's relevance can depend on it.

- ``networked``: the robot needs the network (the fleet link, the LLM); network or Wi-Fi
  works in named areas make those areas soft (try to avoid);
- ``wheeled``: the robot is on wheels; cleaning, wet or slippery floors are soft (off:
  they do not restrict it);
- ``carries_payload``: the robot carries things; crowds are soft (off: they do not
  restrict it).

All default to true (``Settings.networked``, ``wheeled``, ``carries_payload``).
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class RobotProfile:
    """What the robot needs (see the module text)."""

    networked: bool = True
    wheeled: bool = True
    carries_payload: bool = True


__all__ = ["RobotProfile"]
