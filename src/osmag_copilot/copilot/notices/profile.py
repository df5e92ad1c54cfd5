"""The robot profile: what a robot needs, so that a notice's relevance can depend on it.

- ``networked``: the robot needs the network (the fleet link, the LLM); network or Wi-Fi
  works in named areas make those areas soft (try to avoid);
- ``wheeled``: the robot is on wheels; cleaning, wet or slippery floors are soft (off:
  they do not restrict it);
- ``carries_payload``: the robot carries things; crowds are soft (off: they do not
  restrict it).
- ``stairs``: the robot takes stairs (``Settings.stairs_ok``, false by default); a closure
  of stairs still restricts them (the map's people say so), and the judgement says that
  no route of a robot that takes none changes, since its planner never uses stairs.

All default to true (``Settings.networked``, ``wheeled``, ``carries_payload``).

- ``site_names``: the names the campus gives the building the map covers (its school's
  name or short name, ``Settings.site_names``, comma-separated); a place qualified by the
  building of another school ('生命科学与技术学院（SLST）大楼', 'School of Life Science
  building') is elsewhere. The default names the paper's building, ShanghaiTech's School
  of Information Science and Technology (SIST).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Tuple

SITE_NAMES: Tuple[str, ...] = ("SIST", "信息", "information science")


@dataclass(frozen=True)
class RobotProfile:
    """What the robot needs (see the module text)."""

    networked: bool = True
    wheeled: bool = True
    carries_payload: bool = True
    stairs: bool = False
    site_names: Tuple[str, ...] = SITE_NAMES

    def describe(self) -> str:
        """The profile in words (the LLM prompt's robot line)."""
        parts = ["wheeled (no stairs; wet or slippery floors slow it)" if self.wheeled
                 else "not on wheels",
                 "networked (it needs Wi-Fi for its fleet link and its LLM: network works "
                 "in an area make that area one to try to avoid)" if self.networked
                 else "needs no network",
                 "carries payloads (crowds are to be avoided if possible)"
                 if self.carries_payload else "carries nothing"]
        return "; ".join(parts)


__all__ = ["RobotProfile", "SITE_NAMES"]
