"""d_ij for every leaf area of a map, with a cache keyed by the map's content hash.

Per leaf area the table holds the driving distance between each pair of its passages and
from each passage to the area's anchor (centroid, or a point inside), which the planner
uses as the goal point. The cache is JSON written atomically (temp file, fsync, rename).
"""
from __future__ import annotations

import json
import math
import multiprocessing
import os
import pickle
import sys
import tempfile
import types
import warnings
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Callable, Dict, Iterator, List, Optional, Tuple

import numpy as np

from shapely.geometry import MultiPolygon
from shapely.ops import unary_union

from ..map.area import AreaType
from .d_ij import DijConfig, in_area_distances
from ..errors import CacheError
from ..map.osmag_map import OsmAgMap

ANCHOR = "anchor"
CACHE_VERSION = 2          # 2: outside areas less the building drawn over them


@dataclass(frozen=True)
class AreaDistances:
    """d_ij of one leaf area: ``keys`` are passage ids and finally ANCHOR."""

    area_id: str
    keys: Tuple[str, ...]
    lengths: np.ndarray
    clearance: np.ndarray

    def length(self, a: str, b: str) -> float:
        i, j = self.keys.index(a), self.keys.index(b)
        return float(self.lengths[i, j])

    def unreachable_pairs(self) -> List[Tuple[str, str]]:
        out = []
        for i in range(len(self.keys)):
            for j in range(i + 1, len(self.keys)):
                if not math.isfinite(self.lengths[i, j]):
                    out.append((self.keys[i], self.keys[j]))
        return out


@dataclass
class DistanceTable:
    """d_ij of a whole map."""

    map_hash: str
    config: DijConfig
    areas: Dict[str, AreaDistances]

    def unreachable(self) -> Dict[str, List[Tuple[str, str]]]:
        out = {a: d.unreachable_pairs() for a, d in self.areas.items()}
        return {a: pairs for a, pairs in out.items() if pairs}


def area_points(osm_map: OsmAgMap, area_id: str) -> Tuple[Tuple[str, ...], list]:
    """The keys and points whose distances d_ij holds for one area."""
    pids = sorted(set(osm_map.passages_of(area_id)))
    pts = [osm_map.passages[p].midpoint for p in pids] + [osm_map.areas[area_id].anchor()]
    return tuple(pids) + (ANCHOR,), pts


OUTSIDE_RESOLUTION = 0.25     # m: grid d_ij of outside areas less the building


def driving_polygon(osm_map: OsmAgMap, area_id: str):
    """Where a robot drives in an area; an outside area drawn over the building (common
    in osmAG) loses the building's areas, so its d_ij go round the building."""
    area = osm_map.areas[area_id]
    if area.area_type is not AreaType.OUTSIDE:
        return area.polygon
    levels = set(osm_map.levels_of(area_id))
    others = [osm_map.areas[a].polygon for a in osm_map.leaf_ids
              if a != area_id and osm_map.areas[a].area_type is not AreaType.OUTSIDE
              and levels & set(osm_map.levels_of(a))
              and osm_map.areas[a].polygon.intersects(area.polygon)]
    if not others:
        return area.polygon
    free = area.polygon.difference(unary_union(others))
    if free.is_empty:
        return area.polygon
    parts = list(getattr(free, "geoms", [free]))
    big = max(p.area for p in parts)
    kept = [p for p in parts if p.area >= max(0.05 * big, 1.0)]   # slivers between outlines
    return kept[0] if len(kept) == 1 else MultiPolygon(kept)


def compute_area(osm_map: OsmAgMap, area_id: str, config: DijConfig) -> AreaDistances:
    keys, pts = area_points(osm_map, area_id)
    polygon = driving_polygon(osm_map, area_id)
    if polygon is not osm_map.areas[area_id].polygon:
        # the carved outdoor polygon has hundreds of building vertices: a visibility graph
        # over it is slow, a coarse grid is fast and its few-percent excess is harmless
        config = DijConfig(config.clearance, "grid", max(config.resolution,
                                                         OUTSIDE_RESOLUTION))
    res = in_area_distances(polygon, pts, config)
    return AreaDistances(area_id, keys, res.lengths, res.clearance)


DIJ_PROCESSES_ENV = "OSMAG_DIJ_PROCESSES"    # worker processes for d_ij (default 2)
Progress = Callable[[int, int], None]        # (areas done, areas in all)
_WORK: Optional[Tuple[OsmAgMap, DijConfig]] = None


def _init_worker(osm_map: OsmAgMap, config: DijConfig) -> None:
    global _WORK
    _WORK = (osm_map, config)


def _work(area_id: str) -> Tuple[str, AreaDistances]:
    assert _WORK is not None
    return area_id, compute_area(_WORK[0], area_id, _WORK[1])


def dij_processes() -> int:
    """Processes for a cold d_ij table: $OSMAG_DIJ_PROCESSES, else 2 (1: in-process)."""
    try:
        n = int(os.environ.get(DIJ_PROCESSES_ENV, "2"))
    except ValueError:
        n = 1
    return max(1, min(n, os.cpu_count() or 1))


@contextmanager
def _core_only_main() -> Iterator[None]:
    """Hide the running script from ``spawn``: a worker then imports only this module
    (and the core it needs), never the node script that started it (rospy and all)."""
    main = sys.modules.get("__main__")
    sys.modules["__main__"] = types.ModuleType("__main__")
    try:
        yield
    finally:
        if main is not None:
            sys.modules["__main__"] = main


def _in_workers(osm_map: OsmAgMap, config: DijConfig, ids: List[str], n: int,
                progress: Progress) -> Dict[str, AreaDistances]:
    """d_ij of ``ids`` over ``n`` spawned workers. Never ``fork``: a process with threads
    (rospy's, any library's) may fork a child that blocks forever on a lock another
    thread held at the fork; ``spawn`` starts a fresh interpreter instead. A worker that
    cannot start or dies (a broken install, a crash in GEOS) ends the pool instead of
    hanging it: the areas left are computed here, with a warning."""
    done: Dict[str, AreaDistances] = {}
    ctx = multiprocessing.get_context("spawn")
    try:
        with ProcessPoolExecutor(n, mp_context=ctx, initializer=_init_worker,
                                 initargs=(osm_map, config)) as pool:
            with _core_only_main():         # the workers start at the first submit
                futures = [pool.submit(_work, a) for a in ids]
            for future in as_completed(futures):
                area_id, dist = future.result()
                done[area_id] = dist
                progress(len(done), len(ids))
    except (BrokenProcessPool, OSError, pickle.PicklingError) as err:
        warnings.warn(f"d_ij workers failed ({type(err).__name__}: {err}); computing the "
                      f"{len(ids) - len(done)} areas left in this process", RuntimeWarning)
        for area_id in ids:
            if area_id not in done:
                done[area_id] = compute_area(osm_map, area_id, config)
                progress(len(done), len(ids))
    return done


def _no_progress(_done: int, _total: int) -> None:
    return None


def compute_table(osm_map: OsmAgMap, config: DijConfig = DijConfig(),
                  processes: Optional[int] = None,
                  progress: Progress = _no_progress) -> DistanceTable:
    """d_ij for every leaf area (no cache); largest areas first, over ``processes``
    spawned workers (the results do not depend on how many); ``progress`` is called
    first with 0 done, then after each area."""
    n = dij_processes() if processes is None else processes
    ids = sorted(osm_map.leaf_ids, key=lambda a: -osm_map.areas[a].polygon.area)
    progress(0, len(ids))
    if n <= 1 or len(ids) < 8 or multiprocessing.current_process().daemon:  # a worker: here
        done: Dict[str, AreaDistances] = {}
        for area_id in ids:
            done[area_id] = compute_area(osm_map, area_id, config)
            progress(len(done), len(ids))
    else:
        done = _in_workers(osm_map, config, ids, min(n, len(ids)), progress)
    return DistanceTable(osm_map.content_hash, config,
                         {a: done[a] for a in osm_map.leaf_ids})


# --- cache ------------------------------------------------------------------------------
def default_cache_dir() -> Path:
    base = os.environ.get("OSMAG_COPILOT_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "osmag_copilot")
    return Path(base)


def cache_path(osm_map: OsmAgMap, config: DijConfig, cache_dir: Optional[Path] = None) -> Path:
    cfg = f"{config.method}-c{config.clearance:g}-r{config.resolution:g}"
    return Path(cache_dir or default_cache_dir()) / f"dij-{osm_map.content_hash[:24]}-{cfg}.json"


def _encode(m: np.ndarray) -> list:
    return [[None if not math.isfinite(v) else round(float(v), 6) for v in row] for row in m]


def _decode(rows: list) -> np.ndarray:
    return np.array([[np.nan if v is None else v for v in row] for row in rows], dtype=float)


def save_table(table: DistanceTable, path: Path) -> None:
    """Write atomically: readers see the old file or the new one, never a torn one."""
    doc = {"version": CACHE_VERSION, "map_hash": table.map_hash, "config": asdict(table.config),
           "areas": {a: {"keys": list(d.keys), "lengths": _encode(d.lengths),
                         "clearance": _encode(d.clearance)} for a, d in table.areas.items()}}
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=str(path.parent))
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            json.dump(doc, fh, separators=(",", ":"))
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    dir_fd = os.open(str(path.parent), os.O_RDONLY)
    try:
        os.fsync(dir_fd)
    finally:
        os.close(dir_fd)


def read_table(path: Path, osm_map: OsmAgMap, config: DijConfig) -> DistanceTable:
    """Read a cache file; CacheError if it is unreadable or for another map/config."""
    try:
        with open(path, "r", encoding="utf-8") as fh:
            doc = json.load(fh)
    except (OSError, ValueError) as err:
        raise CacheError(f"distance cache {path} is unreadable: {err}") from err
    if doc.get("version") != CACHE_VERSION or doc.get("map_hash") != osm_map.content_hash \
            or doc.get("config") != asdict(config):
        raise CacheError(f"distance cache {path} belongs to another map or configuration")
    areas = {}
    for aid, d in doc["areas"].items():
        lengths = _decode(d["lengths"])
        lengths[np.isnan(lengths)] = np.inf
        areas[aid] = AreaDistances(aid, tuple(d["keys"]), lengths, _decode(d["clearance"]))
    return DistanceTable(doc["map_hash"], config, areas)


def load_or_compute(osm_map: OsmAgMap, config: DijConfig = DijConfig(),
                    cache_dir: Optional[Path] = None, use_cache: bool = True,
                    progress: Progress = _no_progress) -> DistanceTable:
    """The cached table if valid, else compute it (and save it when caching);
    ``progress`` is only called when the table is computed (see :func:`compute_table`)."""
    if not use_cache:
        return compute_table(osm_map, config, progress=progress)
    path = cache_path(osm_map, config, cache_dir)
    if path.exists():
        try:
            return read_table(path, osm_map, config)
        except CacheError:
            pass                          # stale or damaged: recompute and overwrite
    table = compute_table(osm_map, config, progress=progress)
    try:
        save_table(table, path)
    except OSError:
        pass                              # a read-only cache dir only costs the next load
    return table
