"""The map as the LLM reads it: a compact text of leaf areas with their semantics.

One line per leaf area, grouped under its parent: name, room number, usage, occupant,
alias, level and the areas its passages lead to (door types in brackets when not plain).
Every semantic tag of the osmAG is kept; geometry and ids are left out (the planner has
them).
"""
from __future__ import annotations

from collections import defaultdict
from typing import Dict, List

from ...map.osmag_map import OsmAgMap, level_value
from ...map.passage import PassageType


def compact_map(osm_map: OsmAgMap) -> str:
    """The text the prompts embed as {map}."""
    by_parent: Dict[str, List[str]] = defaultdict(list)
    for a in osm_map.leaf_ids:
        by_parent[osm_map.areas[a].parent or ""].append(a)
    lines = ["# leaf areas by parent; fields: name | room number | usage | occupant | "
             "alias ; -> neighbours (door type if not a handle door)"]
    for parent in sorted(by_parent, key=lambda p: _parent_key(osm_map, p)):
        if parent and parent in osm_map.areas:
            pa = osm_map.areas[parent]
            head = f"[{osm_map.display(parent)}" + (f" = {pa.usage}" if pa.usage else "") + \
                f" level {pa.level}]"
        else:
            head = "[no parent]"
        lines.append(head)
        for a in sorted(by_parent[parent], key=osm_map.display):
            lines.append(_line(osm_map, a))
    return "\n".join(lines) + "\n"


def _parent_key(osm_map: OsmAgMap, p: str):
    if p in osm_map.areas:
        return (level_value(osm_map.areas[p].level), osm_map.display(p))
    return (1e9, "")


def _line(osm_map: OsmAgMap, aid: str) -> str:
    area = osm_map.areas[aid]
    fields = [osm_map.display(aid), area.room_number or "", area.usage or "",
              area.occupant or "", area.alias or ""]
    while fields and not fields[-1]:
        fields.pop()
    nbs = []
    for pid in osm_map.passages_of(aid):
        p = osm_map.passages[pid]
        other = osm_map.display(p.other(aid))
        kind = "" if p.passage_type in (PassageType.HANDLE, PassageType.UNKNOWN) else \
            f"({p.passage_type.value})"
        nbs.append(other + kind)
    return "|".join(fields) + " -> " + ",".join(sorted(set(nbs)))
