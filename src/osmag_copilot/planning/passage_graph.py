"""The passage graph AG': passages are vertices, d_ij inside each leaf area are edges.

A vertex is a passage seen on one floor: a door is one vertex; an osmAG-standard
inter-floor passage (one elevator area per floor) is two, joined by a floor-change edge.
An edge between two vertices of different floors inside one area (the paper's single
elevator polygon with a door per floor) costs the floor height per floor plus, for
elevators, a configurable penalty.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Dict, List, Tuple

from ..map.area import VerticalKind
from .distance_table import DistanceTable
from ..map.elevation import DEFAULT_FLOOR_HEIGHT, elevation, floor_change
from ..map.osmag_map import OsmAgMap

Vertex = Tuple[str, str]          # (passage id, level)


@dataclass(frozen=True)
class GraphConfig:
    floor_height: float = DEFAULT_FLOOR_HEIGHT   # metres charged per floor changed
    elevator_penalty: float = 0.0      # extra cost (not length) per elevator ride


@dataclass(frozen=True)
class Edge:
    u: int
    v: int
    areas: Tuple[int, ...]             # area indices the edge runs through
    length: float                      # metres (d_ij plus floor height)
    penalty: float                     # cost on top of the length (elevator)
    stairs: bool                       # changes floor by stairs


class PassageGraph:
    """Vertices, edges and per-area vertex lists, with integer indices for A*."""

    def __init__(self, osm_map: OsmAgMap, table: DistanceTable,
                 config: GraphConfig = GraphConfig()) -> None:
        self.map = osm_map
        self.table = table
        self.config = config
        self.area_ids: List[str] = osm_map.leaf_ids
        self.area_index: Dict[str, int] = {a: i for i, a in enumerate(self.area_ids)}
        self.vertices: List[Vertex] = []
        self.vertex_index: Dict[Vertex, int] = {}
        self.xy: List[Tuple[float, float]] = []
        self.z: List[float] = []
        self.area_vertices: Dict[int, List[int]] = {}
        self.edges: List[Edge] = []
        self.adj: List[List[Tuple[int, int]]] = []
        self._build()

    def vertex_of(self, passage_id: str, level: str) -> int:
        key = (passage_id, level)
        if key not in self.vertex_index:
            self.vertex_index[key] = len(self.vertices)
            self.vertices.append(key)
            p = self.map.passages[passage_id]
            self.xy.append(p.midpoint)
            self.z.append(elevation(level, self.config.floor_height))
            self.adj.append([])
        return self.vertex_index[key]

    def _add_edge(self, u: int, v: int, areas: Tuple[int, ...], length: float,
                  penalty: float, stairs: bool) -> None:
        e = len(self.edges)
        self.edges.append(Edge(u, v, areas, length, penalty, stairs))
        self.adj[u].append((v, e))
        self.adj[v].append((u, e))

    def floor_change(self, level_a: str, level_b: str) -> float:
        return floor_change(level_a, level_b, self.config.floor_height)

    def _build(self) -> None:
        m = self.map
        for aid in self.area_ids:
            ai = self.area_index[aid]
            area = m.areas[aid]
            dist = self.table.areas.get(aid)
            pids = sorted(set(m.passages_of(aid)))
            verts = [self.vertex_of(p, m.passages[p].level_in(aid)) for p in pids]
            self.area_vertices[ai] = verts
            if dist is None:
                continue
            for i in range(len(pids)):
                for j in range(i + 1, len(pids)):
                    d = dist.length(pids[i], pids[j])
                    if not math.isfinite(d):
                        continue
                    la = self.vertices[verts[i]][1]
                    lb = self.vertices[verts[j]][1]
                    penalty, stairs = 0.0, False
                    if la != lb:
                        if area.vertical is VerticalKind.NONE:
                            continue
                        d += self.floor_change(la, lb)
                        stairs = area.vertical is VerticalKind.STAIRS
                        if area.vertical is VerticalKind.ELEVATOR:
                            penalty = self.config.elevator_penalty
                    self._add_edge(verts[i], verts[j], (ai,), d, penalty, stairs)
        for p in m.passages.values():            # osmAG-standard inter-floor passages
            if not p.inter_floor:
                continue
            ia, ib = self.area_index.get(p.from_area), self.area_index.get(p.to_area)
            if ia is None or ib is None:
                continue
            kinds = {m.areas[p.from_area].vertical, m.areas[p.to_area].vertical}
            penalty = self.config.elevator_penalty if VerticalKind.ELEVATOR in kinds else 0.0
            self._add_edge(self.vertex_of(p.id, p.from_level), self.vertex_of(p.id, p.to_level),
                           (ia, ib), self.floor_change(p.from_level, p.to_level), penalty,
                           VerticalKind.STAIRS in kinds)
