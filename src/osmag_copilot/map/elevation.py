"""Floors in metres: the one place that turns a level tag into a height.

The floor height comes from the map's own ``height`` tags where it has them (the median of
its areas' tags, so one odd room does not move a floor), else from the setting.
"""
from __future__ import annotations

import math
import statistics
from typing import Optional, Sequence

from .osmag_map import OsmAgMap, level_value

DEFAULT_FLOOR_HEIGHT = 3.0        # metres per floor where the map says nothing (the paper's)
_PLAUSIBLE = (1.5, 20.0)          # a height tag outside this is no floor-to-floor height


def tagged_floor_height(osm_map: OsmAgMap) -> Optional[float]:
    """The median plausible ``height`` tag of the map's areas, None when none has one."""
    heights = []
    for area in osm_map.areas.values():
        try:
            h = float(area.tags.get("height", "").split()[0])
        except (ValueError, IndexError):
            continue
        if math.isfinite(h) and _PLAUSIBLE[0] <= h <= _PLAUSIBLE[1]:
            heights.append(h)
    return float(statistics.median(heights)) if heights else None


def floor_height_of(osm_map: OsmAgMap, default: float = DEFAULT_FLOOR_HEIGHT) -> float:
    """The map's floor height (its tags), else ``default``."""
    tagged = tagged_floor_height(osm_map)
    return tagged if tagged is not None else float(default)


def elevation(level: str, floor_height: float) -> float:
    """A floor's height above level 0: the z of its map origin and of its passages."""
    return level_value(level) * floor_height


def floor_change(level_a: str, level_b: str, floor_height: float) -> float:
    """Metres climbed between two floors."""
    return abs(elevation(level_a, floor_height) - elevation(level_b, floor_height))


def level_at_elevation(levels: Sequence[str], z: float, floor_height: float
                       ) -> Optional[str]:
    """The level whose floor lies at height ``z`` (inverse of :func:`elevation`)."""
    if not levels:
        return None
    best = min(levels, key=lambda lv: abs(elevation(lv, floor_height) - z))
    return best if abs(elevation(best, floor_height) - z) < 0.25 * floor_height else None
