"""Figures a person reads without the code: a driven path over the map, per floor, with
metres on the axes, the start and the goal marked, closed and avoided areas shaded and
named in a legend outside the map, and a title saying what was asked and what happened."""
from __future__ import annotations

import textwrap
from pathlib import Path
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple

from ..errors import UnknownNameError
from ..map.osmag_map import OsmAgMap
from ..planning.occupancy_grid import FREE, render_level

TracePoint = Tuple[float, float, str]          # x, y, level
CLOSED_COLOUR, SOFT_COLOUR, ROUTE_COLOUR = "#d62728", "#ff7f0e", "#1f77b4"
TITLE_WIDTH = 110        # characters per title line
TITLE_LINES = 4          # lines per title paragraph (then cut at a word with "…")


def shorten(text: str, width: int) -> str:
    """``text`` on one line within ``width`` characters, cut at a word or list-item
    boundary and ended with "…" when it is longer (never in the middle of a name)."""
    text = " ".join(str(text).split())
    if len(text) <= width:
        return text
    cut = text[:width - 1]
    space = cut.rfind(" ")
    if space > width // 2:
        cut = cut[:space]
    return cut.rstrip(" ,;:") + "…"


def wrap_title(title: str, width: int = TITLE_WIDTH, lines: int = TITLE_LINES) -> str:
    """Each paragraph of ``title`` wrapped at words, at most ``lines`` lines of it, the
    last cut with "…" when there is more."""
    out: List[str] = []
    for para in title.split("\n"):
        out += textwrap.wrap(para, width, max_lines=lines, placeholder=" …",
                             break_long_words=False, break_on_hyphens=False) or [""]
    return "\n".join(out)


def draw_driven_path(osm_map: OsmAgMap, trace: Sequence[TracePoint], out: Path,
                     title: str, closed: Iterable[str] = (), soft: Iterable[str] = (),
                     goal_area: Optional[str] = None,
                     route: Optional[Sequence[TracePoint]] = None,
                     closed_label: str = "closed") -> Path:
    """One panel per floor the robot drove on (or the goal's floor); returns ``out``."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    closed, soft = sorted(set(closed)), sorted(set(soft) - set(closed))
    levels = sorted({lv for _, _, lv in trace} |
                    ({osm_map.areas[goal_area].level} if goal_area else set()),
                    key=osm_map.levels.index) or [osm_map.levels[0]]
    fig, axes = plt.subplots(len(levels), 1, figsize=(13, 4.2 * len(levels) + 0.8),
                             squeeze=False)
    for ax, level in zip(axes[:, 0], levels):
        draw_floor(ax, osm_map, level, 0.1)
        handles: List[object] = []
        for ids, colour, what in ((closed, CLOSED_COLOUR, closed_label),
                                  (soft, SOFT_COLOUR, "try to avoid")):
            on = [a for a in ids if level in osm_map.levels_of(a)]
            shade(ax, osm_map, on, colour)
            if on:
                names = ", ".join(osm_map.display(a) for a in on[:4]) + \
                    (f" +{len(on) - 4}" if len(on) > 4 else "")
                handles.append(Patch(fc=colour, alpha=0.35, label=f"{what}: {names}"))
        if route:
            pts = [(x, y) for x, y, lv in route if lv == level]
            if pts:
                handles += ax.plot(*zip(*pts), "--", color=ROUTE_COLOUR, lw=1.2,
                                   label="planned route (doors)")
        pts = [(x, y) for x, y, lv in trace if lv == level]
        if pts:
            handles += ax.plot(*zip(*pts), "-", color="black", lw=2, label="driven path")
            if trace and trace[0][2] == level:
                handles += ax.plot(*pts[0], "o", ms=10, color="#2ca02c", label="start")
            if trace and trace[-1][2] == level:
                handles += ax.plot(*pts[-1], "s", ms=9, color="black", label="end")
        if goal_area and osm_map.areas[goal_area].level == level:
            gx, gy = osm_map.areas[goal_area].anchor()
            handles += ax.plot(gx, gy, "*", ms=18, color="gold", mec="black",
                               label=f"goal: {osm_map.display(goal_area)}")
        ax.set_title(f"floor {level}", loc="left")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_aspect("equal")
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0),
                  fontsize=8, frameon=False)
    title = wrap_title(title)
    fig.suptitle(title, fontsize=11)
    height = fig.get_size_inches()[1]                   # room for every title line
    fig.tight_layout(rect=(0, 0, 1, 1 - min(0.3, (0.1 + 0.2 * (title.count("\n") + 1))
                                            / height)))
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=90, bbox_inches="tight")
    plt.close(fig)
    return out


def draw_floor(ax: Any, osm_map: OsmAgMap, level: str, resolution: float) -> None:
    """One floor as free (light) and occupied (dark) cells, in metres."""
    grid = render_level(osm_map, level, resolution=resolution)
    ext = (grid.origin[0], grid.origin[0] + grid.width * grid.resolution,
           grid.origin[1], grid.origin[1] + grid.height * grid.resolution)
    ax.imshow(grid.data == FREE, origin="lower", extent=ext, cmap="gray", vmin=0, vmax=1.6)


def shade(ax: Any, osm_map: OsmAgMap, areas: Iterable[str], colour: str,
          alpha: float = 0.35) -> None:
    """Fill the areas' polygons."""
    from matplotlib.patches import Polygon as MplPolygon
    for a in areas:
        ax.add_patch(MplPolygon(list(osm_map.areas[a].polygon.exterior.coords),
                                closed=True, fc=colour, ec=colour, alpha=alpha))


def areas_named(osm_map: OsmAgMap, names: Iterable[str]) -> List[str]:
    """Way ids of area names (names that resolve to nothing are left out)."""
    out: List[str] = []
    for n in names:
        try:
            out.append(osm_map.resolve_area(n))
        except UnknownNameError:                   # a name from a message or a bag
            continue
    return out


def event_areas(events: Iterable[Dict[str, Any]]) -> Tuple[List[str], List[str]]:
    """(areas to avoid, areas to try to avoid) of list_events' JSON events."""
    hard: List[str] = []
    soft: List[str] = []
    for e in events:
        hard += [str(a) for a in e.get("areas") or []]
        soft += [str(a) for a in e.get("soft_areas") or []]
    return hard, soft
