"""How a map hangs together: the parts of each floor, the passages that join floors, and
the leaf areas no route reaches. Public osmAG maps are often fragmentary; this says where.

A vertex is a leaf area on one of its levels; a passage joins its two areas (on its
levels); an area on several levels (an elevator or stairwell polygon) joins its own
levels. Components come from scipy's ``connected_components``.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, List, Optional, Tuple

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from .osmag_map import OsmAgMap, level_value

Node = Tuple[str, str]                  # (leaf area id, level)


@dataclass(frozen=True)
class Connectivity:
    """Per floor its parts (leaf ids, largest first); the passages joining floors; the
    leaves outside the largest connected part of the whole map."""

    floor_parts: Dict[str, List[List[str]]]
    floor_links: List[Tuple[str, str, str]]          # (passage or area id, level, level)
    unreachable: List[str]
    _part: Dict[Node, int]
    _whole: Dict[Node, int]

    def floor_part(self, area: str, level: str) -> Optional[int]:
        """Which part of its floor an area is in (0: the largest)."""
        return self._part.get((area, level))

    def joined(self, a: Node, b: Node) -> bool:
        """Whether any route at all (stairs included) joins two areas on their levels."""
        return a in self._whole and b in self._whole and self._whole[a] == self._whole[b]

    def linked_levels(self) -> Dict[str, List[str]]:
        out: Dict[str, List[str]] = {}
        for _pid, la, lb in self.floor_links:
            out.setdefault(la, []).append(lb)
            out.setdefault(lb, []).append(la)
        return {k: sorted(set(v), key=level_value) for k, v in out.items()}


def connectivity(m: OsmAgMap) -> Connectivity:
    nodes: Dict[Node, int] = {}
    for a in m.leaf_ids:
        for lv in m.levels_of(a) or [m.areas[a].level]:
            nodes.setdefault((a, lv), len(nodes))
    same: List[Tuple[int, int]] = []
    across: List[Tuple[int, int]] = []
    links: List[Tuple[str, str, str]] = []
    for p in m.passages.values():
        u, v = nodes.get((p.from_area, p.from_level)), nodes.get((p.to_area, p.to_level))
        if u is None or v is None:
            continue
        if p.from_level == p.to_level:
            same.append((u, v))
        else:
            across.append((u, v))
            links.append((p.id, p.from_level, p.to_level))
    for a in m.leaf_ids:                       # one polygon spanning floors joins them
        levels = m.levels_of(a)
        for la, lb in zip(levels, levels[1:]):
            across.append((nodes[(a, la)], nodes[(a, lb)]))
            links.append((a, la, lb))
    part = _labels(len(nodes), same)
    whole = _labels(len(nodes), same + across)
    by_node = {n: i for n, i in nodes.items()}
    floor_parts: Dict[str, List[List[str]]] = {}
    for lv in m.levels:
        groups: Dict[int, List[str]] = {}
        for (a, level), i in by_node.items():
            if level == lv:
                groups.setdefault(int(part[i]), []).append(a)
        floor_parts[lv] = sorted((sorted(g) for g in groups.values()), key=lambda g: -len(g))
    rank: Dict[int, int] = {}
    for lv, parts in floor_parts.items():
        for k, g in enumerate(parts):
            rank[int(part[by_node[(g[0], lv)]])] = k
    sizes = np.bincount(whole) if len(whole) else np.zeros(0, dtype=int)
    biggest = int(np.argmax(sizes)) if len(sizes) else -1
    unreachable = sorted({a for (a, _lv), i in by_node.items() if whole[i] != biggest})
    return Connectivity(floor_parts, links, unreachable,
                        {n: rank[int(part[i])] for n, i in by_node.items()},
                        {n: int(whole[i]) for n, i in by_node.items()})


def _labels(n: int, edges: List[Tuple[int, int]]) -> np.ndarray:
    if n == 0:
        return np.zeros(0, dtype=int)
    if edges:
        e = np.array(edges)
        g = coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(n, n))
    else:
        g = coo_matrix((n, n))
    return connected_components(g, directed=False)[1]


def why_unreachable(m: OsmAgMap, c: Connectivity, start: Node, goal: Node) -> str:
    """Why no route can join two areas, in the map's own terms ("" when one can)."""
    if c.joined(start, goal):
        return ""
    (sa, sl), (ga, gl) = start, goal
    if sl == gl:
        parts = len(c.floor_parts.get(gl, []))
        return (f"{m.display(ga)} is in part {(c.floor_part(ga, gl) or 0) + 1} of the "
                f"{parts} unconnected parts of floor {gl}, {m.display(sa)} in part "
                f"{(c.floor_part(sa, sl) or 0) + 1}")
    linked = c.linked_levels()
    if gl not in linked:
        return f"no passage joins floor {gl} to any other floor"
    if sl not in linked:
        return f"no passage joins floor {sl} to any other floor"
    return (f"the part of floor {gl} holding {m.display(ga)} is joined to no part that "
            f"reaches {m.display(sa)} on floor {sl} (floor {gl} links to floors "
            f"{', '.join(linked[gl])})")
