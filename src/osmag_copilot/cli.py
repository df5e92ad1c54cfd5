"""Command-line interface: ``python3 -m osmag_copilot SUBCOMMAND ...``.

With ``--json`` every subcommand prints one JSON object on stdout. Exit codes: 0 success;
1 the request was understood but failed for the stated reason (no path, map unusable);
2 bad usage (malformed arguments, a name that resolves to no area or to several).
"""
from __future__ import annotations

import argparse
import json
from dataclasses import replace
import math
import os
import sys
import time
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Tuple

from .copilot.builder import (build_evaluator, build_llm, build_monitor, build_planner,
                              dij_config)
from .copilot.clock import ScriptedClock, replay
from .copilot.settings import Settings, SettingsError
from .errors import MapError, OsmAgError, UnknownNameError
from .harness import bench, campus, demo_building
from .harness.judgment_bench import SPLITS
from .map.defects import Severity
from .map.loader import MapLoadError, load
from .planning.d_ij import ROBOT_CLEARANCE, DijConfig
from .planning.distance_table import ANCHOR, load_or_compute
from .planning.occupancy_grid import render_level, write_map_server
from .planning.passage_planner import D_SOFT, PlanRequest

EXIT_OK, EXIT_FAILED, EXIT_USAGE = 0, 1, 2


class UsageError(OsmAgError):
    """Arguments that parse but make no sense (exit 2)."""


def _number(kind: type, low: float, high: float = math.inf, low_open: bool = False
            ) -> Any:
    """An argparse type: a finite number of ``kind`` in [low, high] ((low, high] when
    ``low_open``)."""
    def check(text: str) -> Any:
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a {kind.__name__}") from None
        if not math.isfinite(value) or value < low or (low_open and value == low) or \
                value > high:
            bound = f"> {low:g}" if low_open else f">= {low:g}"
            if math.isfinite(high):
                bound += f" and <= {high:g}"
            raise argparse.ArgumentTypeError(f"{text!r} must be a finite number {bound}")
        return value
    check.__name__ = kind.__name__
    return check


POSITIVE = _number(float, 0.0, low_open=True)
NON_NEGATIVE = _number(float, 0.0)
COUNT = _number(int, 1)
SEED = _number(int, 0)


class Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line (and the JSON error object under --json)
    with exit code 2."""

    json_errors = False                       # set by main() when --json is given

    def error(self, message: str) -> Any:
        if Parser.json_errors:
            print(json.dumps({"error": message, "exit_code": EXIT_USAGE}))
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        raise SystemExit(EXIT_USAGE)


def _clean(value: Any) -> Any:
    """JSON-safe: inf/nan become null."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    return value


def _emit(args: argparse.Namespace, doc: Dict[str, Any], text: str) -> None:
    if args.json:
        print(json.dumps(_clean(doc), ensure_ascii=False))
    else:
        print(text)


def _defect(d) -> Dict[str, str]:
    return {"code": d.code, "element": d.element, "name": d.name, "message": d.message}


def _start(text: str):
    parts = text.split(",")
    if len(parts) != 3:
        raise argparse.ArgumentTypeError("expected X,Y,LEVEL (metres in the map frame)")
    try:
        x, y = float(parts[0]), float(parts[1])
    except ValueError as err:
        raise argparse.ArgumentTypeError(f"bad X,Y,LEVEL {text!r}: {err}") from err
    if not (math.isfinite(x) and math.isfinite(y)):
        raise argparse.ArgumentTypeError(f"bad X,Y,LEVEL {text!r}: not finite")
    return x, y, parts[2].strip()


def _names(values: Optional[Sequence[str]]) -> List[str]:
    out: List[str] = []
    for v in values or ():
        out.extend(x for x in (s.strip() for s in v.split(",")) if x)
    return out


# --- subcommands ----------------------------------------------------------------------
def cmd_validate(args: argparse.Namespace) -> int:
    try:
        m = load(args.map)
    except MapLoadError as err:
        failed: Dict[str, Any] = {
            "ok": False, "areas": 0, "leaf_areas": 0, "passages": 0, "levels": [],
            "errors": [_defect(d) for d in err.defects if d.severity is Severity.ERROR]
            + [{"code": "not-navigable", "element": "file", "name": "", "message": str(err)}],
            "warnings": [_defect(d) for d in err.defects if d.severity is Severity.WARNING]}
        _emit(args, failed, f"NOT NAVIGABLE: {err}")
        return EXIT_FAILED
    doc: Dict[str, Any] = {"ok": True, **m.summary(),
                           "errors": [_defect(d) for d in m.errors],
                           "warnings": [_defect(d) for d in m.warnings],
                           "duplicates": m.duplicate_names(),
                           "connectivity": _connectivity_json(m)}
    lines = [f"ok: {doc['areas']} areas ({doc['leaf_areas']} leaf), {doc['passages']} "
             f"passages, levels {', '.join(doc['levels'])}"]
    lines += [f"error   {d.code:20s} {d.element} {d.name}: {d.message}" for d in m.errors]
    lines += [f"warning {d.code:20s} {d.element} {d.name}: {d.message}" for d in m.warnings]
    conn = doc["connectivity"]
    for lv, sizes in conn["parts_per_floor"].items():
        lines.append(f"floor {lv}: {len(sizes)} part(s) of {sizes} leaf areas")
    lines.append(f"floor links: {len(conn['floor_links'])}; unreachable from the largest "
                 f"part: {len(conn['unreachable'])} {conn['unreachable'][:10]}")
    _emit(args, doc, "\n".join(lines))
    return EXIT_OK


def _settings(args: argparse.Namespace) -> Settings:
    """The settings the options of this subcommand name (the rest default)."""
    names = {"llm": "llm", "record": "record", "temperature": "temperature",
             "max_tokens": "max_tokens", "llm_timeout": "llm_timeout",
             "stairs_ok": "stairs_ok", "clearance": "clearance",
             "floor_height": "floor_height", "elevator_penalty": "elevator_penalty",
             "d_soft": "d_soft", "soft_detour": "soft_detour"}
    values: Dict[str, Any] = {key: getattr(args, opt) for opt, key in names.items()
                              if getattr(args, opt, None) is not None}
    values.update(experience_file="", events_file="")   # the CLI keeps nothing it is not told to
    try:
        return Settings.from_mapping(values)
    except SettingsError as err:
        raise UsageError(str(err)) from err


def _connectivity_json(m: Any) -> Dict[str, Any]:
    """Parts per floor, the passages (or areas) joining floors, leaves no route reaches."""
    from .map.connectivity import connectivity
    c = connectivity(m)

    def via(x: str) -> str:
        return m.display_passage(x) if x in m.passages else m.display(x)
    return {"parts_per_floor": {lv: [len(g) for g in parts]
                                for lv, parts in c.floor_parts.items()},
            "parts": {lv: [[m.display(a) for a in g] for g in parts]
                      for lv, parts in c.floor_parts.items()},
            "floor_links": [{"via": via(x), "levels": [la, lb]}
                            for x, la, lb in c.floor_links],
            "unreachable": [m.display(a) for a in c.unreachable]}


def _dij(args: argparse.Namespace) -> DijConfig:
    return DijConfig(clearance=dij_config(_settings(args)).clearance, method=args.method,
                     resolution=args.resolution)


def _llm(args: argparse.Namespace, m):
    """The LLM copilot the --llm setting names, or None (offline)."""
    try:
        return build_llm(m, _settings(args))
    except (SettingsError, FileNotFoundError) as err:
        raise UsageError(str(err)) from err


def cmd_distances(args: argparse.Namespace) -> int:
    m = load(args.map)
    table = load_or_compute(m, _dij(args), use_cache=not args.no_cache)
    areas: Dict[str, List[Dict[str, Any]]] = {}
    unreachable: Dict[str, List[List[str]]] = {}
    for aid, d in sorted(table.areas.items(), key=lambda kv: m.display(kv[0])):
        name = m.display(aid)
        label = {k: (m.display_passage(k) if k != ANCHOR else ANCHOR) for k in d.keys}
        rows = []
        for i, a in enumerate(d.keys):
            for j in range(i + 1, len(d.keys)):
                b = d.keys[j]
                if b == ANCHOR and not args.anchor:
                    continue
                rows.append({"from": label[a], "to": label[b],
                             "length_m": round(float(d.lengths[i, j]), 4),
                             "clearance_m": round(float(d.clearance[i, j]), 4)})
        areas[name] = rows
        bad = d.unreachable_pairs()
        if bad:
            unreachable[name] = [[label[a], label[b]] for a, b in bad]
    doc = {"areas": areas, "unreachable": unreachable,
           "config": {"method": args.method, "clearance": args.clearance,
                      "resolution": args.resolution}}
    text = "\n".join(f"{a}: {r['from']} -> {r['to']}: {r['length_m']:.2f} m"
                     for a, rows in areas.items() for r in rows)
    _emit(args, doc, text)
    return EXIT_OK


def cmd_plan(args: argparse.Namespace) -> int:
    m = load(args.map)
    settings = _settings(args)
    planner = build_planner(m, settings,
                            load_or_compute(m, _dij(args), use_cache=not args.no_cache))
    start_area = m.resolve_area(args.from_area) if args.from_area else \
        m.area_at(args.start[0], args.start[1], args.start[2])
    goal, why = _goal_area(m, args.to, start_area)
    req = PlanRequest(
        goal_area=goal,
        start_area=m.resolve_area(args.from_area) if args.from_area else None,
        start_xy=(args.start[0], args.start[1]) if args.start else None,
        start_level=args.start[2] if args.start else None,
        avoid=frozenset(m.resolve_area(a) for a in _names(args.avoid)),
        soft_avoid=frozenset(m.resolve_area(a) for a in _names(args.soft_avoid)),
        infeasible=frozenset(m.resolve_passage(p) for p in _names(args.closed)),
        no_stairs=args.no_stairs, d_soft=args.d_soft, hierarchical=not args.flat)
    t = time.perf_counter()
    res = planner.plan(req)
    plan_ms = (time.perf_counter() - t) * 1000
    doc: Dict[str, Any] = {
        "found": res.found, "reason": res.reason, "goal_area": m.display(goal),
        "goal_explanation": why,
        "passages": [m.display_passage(p) for p in res.passages],
        "areas": [m.display(a) for a in res.areas],
        "length_m": round(res.length_m, 3) if res.found else None,
        "cost": round(res.cost, 3) if res.found else None, "plan_ms": round(plan_ms, 3),
        "waypoints": [{"x": round(w.x, 3), "y": round(w.y, 3), "yaw": round(w.yaw, 4),
                       "level": w.level,
                       "passage": m.display_passage(w.passage) if w.passage else None}
                      for w in res.waypoints],
        "scope": m.display(res.scope) if res.scope else None}
    if res.found:
        text = (f"{res.reason}: {res.length_m:.1f} m, cost {res.cost:.1f}, {plan_ms:.2f} ms\n"
                "areas:    " + " -> ".join(doc["areas"]) + "\n"
                "passages: " + " -> ".join(doc["passages"]))
    else:
        text = f"no path: {res.reason}"
    _emit(args, doc, text)
    return EXIT_OK if res.found else EXIT_FAILED


def _goal_area(m: Any, text: str, start_area: Optional[str]) -> Any:
    """(way id, explanation) of what ``--to`` names: an area's name, way id or room number,
    else what ``goal`` grounds (occupants, usages, spellings); on a miss, close names."""
    from .copilot.passage_cost import GroundingError, ground_goal
    try:
        return m.resolve_area(text), "named"
    except UnknownNameError as err:
        if err.candidates:
            raise                                   # ambiguous: the choices are listed
    try:
        g = ground_goal(m, text, start_area)
        return g.goal_area, g.explanation
    except GroundingError:
        close = list(dict.fromkeys(m.display(x.area_id)
                                   for _, x in m.index.fuzzy(text, cutoff=0.6)))[:5]
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise UnknownNameError(f"no area is named or described by {text!r}{hint}",
                               close) from None


def cmd_render(args: argparse.Namespace) -> int:
    m = load(args.map)
    if args.level not in m.levels:
        raise UsageError(f"level {args.level!r} is not in the map (levels: {m.levels})")
    areas = [m.resolve_area(a) for a in _names(args.areas)] if args.areas else None
    passages = [m.resolve_passage(p) for p in _names(args.passages)] if args.passages else None
    grid = render_level(m, args.level, args.resolution, areas, passages)
    pgm, yml = write_map_server(grid, args.out)
    doc = {"pgm": str(pgm), "yaml": str(yml), "width": grid.width, "height": grid.height,
           "resolution": grid.resolution, "origin": list(grid.origin), "level": grid.level}
    _emit(args, doc, f"wrote {pgm} and {yml} ({grid.width}x{grid.height} cells)")
    return EXIT_OK


def cmd_bench_plan(args: argparse.Namespace) -> int:
    m = load(args.map)
    doc = bench.bench_plan(m, args.routes, args.seed, grid=not args.no_grid,
                           settings=_settings(args))
    _emit(args, doc, "\n".join(f"{k}: {v}" for k, v in doc.items()))
    return EXIT_OK


def cmd_bench_distances(args: argparse.Namespace) -> int:
    m = load(args.map)
    doc = bench.bench_distances(m, args.clearance, grid=not args.no_grid)
    _emit(args, doc, "\n".join(f"{k}: {v}" for k, v in doc.items()))
    return EXIT_OK


def cmd_generate(args: argparse.Namespace) -> int:
    if args.what == "building":
        path = demo_building.write(Path(args.out))
    else:
        path = campus.write(Path(args.out), args.columns, args.rows, args.floors)
    m = load(path)
    doc = {"path": str(path), **m.summary(), "defects": len(m.defects)}
    _emit(args, doc, f"wrote {path}: {m.summary()}")
    return EXIT_OK


def _goal(text: str):
    parts = text.split(",")
    if len(parts) not in (3, 4):
        raise argparse.ArgumentTypeError("expected X,Y,LEVEL[,YAW] (metres, radians)")
    try:
        yaw = float(parts[3]) if len(parts) == 4 else None
        x, y = float(parts[0]), float(parts[1])
    except ValueError as err:
        raise argparse.ArgumentTypeError(f"bad X,Y,LEVEL[,YAW] {text!r}: {err}") from err
    if not all(math.isfinite(v) for v in (x, y, 0.0 if yaw is None else yaw)):
        raise argparse.ArgumentTypeError(f"bad X,Y,LEVEL[,YAW] {text!r}: not finite")
    return x, y, parts[2].strip(), yaw


def cmd_simulate(args: argparse.Namespace) -> int:
    from .sim import Goal, Simulator, load_world
    m = load(args.map)
    world = load_world(args.world, m)
    for warning in world.warnings:                 # a fallback start, a foreign world
        print(f"warning: {warning}", file=sys.stderr)
    x, y, level, yaw = args.goal
    if level not in m.levels:
        raise UsageError(f"goal level {level!r} is not in the map (levels: {m.levels})")
    sim = Simulator(m, world)
    name = args.robot or world.robots[0].name
    if name not in sim.robots:
        raise UsageError(f"no robot {name!r} in the world (robots: {sorted(sim.robots)})")
    if args.restricted_areas or args.restricted_passages:
        areas = [m.resolve_area(a) for a in _names(args.restricted_areas)]
        if args.restricted_passages:
            passages = [m.resolve_passage(p) for p in _names(args.restricted_passages)]
        else:
            chosen = set(areas)
            passages = [p.id for p in m.passages.values()
                        if p.from_area in chosen and p.to_area in chosen]
        sim.restrict(name, areas, passages)
    out = sim.drive(name, Goal(x, y, yaw, level), timeout_s=args.timeout)
    robot = sim.robots[name]
    doc = {"reached": out.reached, "reason": out.reason, "length_m": out.length_m,
           "sim_s": out.sim_s, "wall_s": out.wall_s, "robot": name,
           "final_pose": [round(robot.state.x, 3), round(robot.state.y, 3),
                          round(robot.state.yaw, 3), robot.state.level],
           "collisions": robot.collisions, "global_plans": robot.move_base.plans_made}
    _emit(args, doc, ("reached" if out.reached else "not reached") +
          f": {out.reason}; drove {out.length_m:.1f} m in {out.sim_s:.1f} s simulated "
          f"({out.wall_s:.2f} s wall)")
    return EXIT_OK if out.reached else EXIT_FAILED


def cmd_bench_sim(args: argparse.Namespace) -> int:
    from .harness.bench_sim import bench_sim
    m = load(args.map)
    doc = bench_sim(m, args.seconds, args.seed, baseline=not args.no_baseline,
                    controller_frequency=args.controller_frequency)
    _emit(args, doc, "\n".join(f"{k}: {v}" for k, v in doc.items()))
    return EXIT_OK


def cmd_bench_startup(args: argparse.Namespace) -> int:
    from .harness.bench_startup import bench_startup
    load(args.map)                                   # a broken map: one clear error first
    doc = bench_startup(args.map, ros=args.ros, timeout=args.timeout)
    _emit(args, doc, "\n".join(f"{k}: {v}" for k, v in doc.items()))
    return EXIT_OK


def _now(text: Optional[str]):
    from datetime import datetime

    from dateutil import parser as dateparser
    if not text:
        return None
    try:
        d = dateparser.parse(text)
    except (ValueError, OverflowError) as err:
        raise UsageError(f"bad --now {text!r}: {err}") from err
    return d.replace(tzinfo=None) if isinstance(d, datetime) and d.tzinfo else d


def cmd_goal(args: argparse.Namespace) -> int:
    from .copilot.memory.experience import Experience
    from .copilot.passage_cost import GroundingError
    m = load(args.map)
    current = m.resolve_area(args.from_area) if args.from_area else None
    exp = Experience.load(args.experience) if args.experience else Experience()
    evaluator = build_evaluator(m, _settings(args), _llm(args, m), exp)
    try:
        ev = evaluator.evaluate(args.instruction, current, _now(args.now))
    except GroundingError as err:
        return _fail(args, str(err), EXIT_FAILED)
    doc = {"goal_area": m.display(ev.goal.goal_area), "explanation": ev.goal.explanation,
           "degraded": ev.degraded, "alternatives": list(ev.goal.alternatives)}
    if args.costs:
        doc["passage_costs"] = {m.display_passage(k): v for k, v in sorted(ev.costs.items())}
    _emit(args, doc, f"{doc['goal_area']}: {ev.goal.explanation}")
    return EXIT_OK


def cmd_monitor(args: argparse.Namespace) -> int:
    from .copilot.messages import MessageError, load_messages
    m = load(args.map)
    try:
        messages = load_messages(args.messages)
    except MessageError as err:
        return _fail(args, str(err), EXIT_FAILED)
    clock = ScriptedClock(_now(args.now))     # a replay: the file's time messages move it
    mon = build_monitor(m, _settings(args), _llm(args, m), clock=clock)
    replay(clock, mon.receive, messages)
    doc = {"events": mon.events_json(),
           "decisions": [{"id": d.id, "relevant": d.relevant, "reason": d.reason,
                          "degraded": d.degraded,
                          "mentions": [r.to_json(m) for r in d.mentions]}
                         for d in mon.decisions],
           "now": mon.clock().isoformat()}
    text = "\n".join(f"{d.id}: {'relevant' if d.relevant else 'irrelevant'} - {d.reason}"
                     for d in mon.decisions)
    _emit(args, doc, text)
    return EXIT_OK


def cmd_check_path(args: argparse.Namespace) -> int:
    from .copilot.memory.events import Event
    m = load(args.map)
    try:
        doc = json.loads(Path(args.events).read_text(encoding="utf-8"))
        items = doc["events"] if isinstance(doc, dict) else doc
        events = []
        for e in items:
            ev = Event.from_json(e)
            resolve = lambda names: tuple(m.resolve_area(n) for n in names)   # noqa: E731
            events.append(Event(ev.name, ev.summary, ev.start, ev.end, resolve(ev.areas),
                                resolve(ev.soft_areas), ev.source, ev.reason))
    except (OSError, ValueError, KeyError, TypeError) as err:
        return _fail(args, f"cannot read events {args.events}: {err}", EXIT_FAILED)
    now = _now(args.now) or (_now(doc.get("now")) if isinstance(doc, dict) else None)
    mon = build_monitor(m, _settings(args), _llm(args, m), now)
    mon.set_events(events)
    areas = [m.resolve_area(a) for a in _names(args.areas)]
    res = mon.check_path(areas)
    out = res.to_json(m)
    _emit(args, out, ("valid" if res.is_valid else "invalid") + f": {res.reason}")
    return EXIT_OK


def cmd_bench_copilot(args: argparse.Namespace) -> int:
    if not (args.notices or args.instructions or args.split):
        if not (args.map and args.cases and args.messages):
            raise UsageError("bench-copilot needs MAP --cases DIR --messages FILE, or "
                             "--notices FILE... / --instructions FILE... / --split dev|test")
        from .harness.copilot_bench import bench_copilot
        m = load(args.map)
        doc = bench_copilot(m, args.cases, args.messages, _settings(args), _llm(args, m))
        _emit(args, doc, "\n".join(f"{k}: {v}" for k, v in doc.items()))
        return EXIT_OK
    doc = _bench_judgment(args)
    _emit(args, doc, _judgment_text(doc))
    return EXIT_OK if all(doc["targets_met"].values()) or args.llm != "offline" \
        else EXIT_FAILED


def _bench_judgment(args: argparse.Namespace) -> Dict[str, Any]:
    from .harness import judgment_bench as jb
    overrides = dict(_key_path(t) for t in args.eval_map or ())
    try:
        notices, instructions = jb.split_files(args.split) if args.split else ((), ())
        notices += tuple(args.notices or ())
        instructions += tuple(args.instructions or ())
        return jb.judge_files(notices, instructions, _settings(args), overrides,
                              lambda m: _llm(args, m))
    except jb.EvalSetError as err:
        raise UsageError(str(err)) from err


def _key_path(text: str) -> Tuple[str, str]:
    key, sep, path = text.partition("=")
    if not sep or not key or not path:
        raise UsageError(f"--eval-map wants KEY=PATH, not {text!r}")
    return key, path


def _pct(v: Optional[float]) -> str:
    return "-" if v is None else f"{100 * v:.1f}%"


_JUDGMENT_COLS = (("rel acc", "relevance_accuracy"), ("rel rec", "relevance_recall"),
                  ("area rec", "area_recall"), ("hard prec", "hard_precision"),
                  ("false hard", "false_hard_rate"), ("windows", "window_accuracy"),
                  ("lifted", "lifted_accuracy"))


def _judgment_rows(title: str, rows: List[Tuple[str, Dict[str, Any]]]) -> List[str]:
    lines = [f"{title:<12} {'n':>3} " + " ".join(f"{h:>10}" for h, _ in _JUDGMENT_COLS)]
    for name, f in rows:
        lines.append(f"{name:<12} {f['notices']:>3} " +
                     " ".join(f"{_pct(f[c]):>10}" for _, c in _JUDGMENT_COLS))
    return lines


def _judgment_text(doc: Dict[str, Any]) -> str:
    lines: List[str] = []
    n = doc.get("notices")
    if n:
        lines += _judgment_rows("category", list(n["per_category"].items()) + [("ALL", n)])
        lines += _judgment_rows("language", list(n["per_language"].items()))
        lines.append(f"relevance accuracy {_pct(n['relevance_accuracy'])} (recall "
                     f"{_pct(n['relevance_recall'])}), area recall "
                     f"{_pct(n['area_recall'])}, hard-area precision "
                     f"{_pct(n['hard_precision'])}, notices with a false hard closure "
                     f"{_pct(n['false_hard_rate'])}, windows right "
                     f"{_pct(n['window_accuracy'])} of {n['windows']}, lifted areas right "
                     f"{_pct(n['lifted_accuracy'])} of {n['lifted_notices']}, Chinese or "
                     f"mixed relevant notices judged relevant "
                     f"{n['zh_or_mixed_relevant_judged']} of {n['zh_or_mixed_relevant']}")
        lines += [f"  skipped: {x}" for x in n["skipped"]]
        lines += [f"  miss: {x}" for x in n["misses"]]
    i = doc.get("instructions")
    if i:
        lines.append(f"instructions {i['instructions']}: grounded "
                     f"{_pct(i['instruction_accuracy'])} (refusals right "
                     f"{i['refusals_right']} of {i['refusals']}); " +
                     ", ".join(f"{k} {_pct(v['instruction_accuracy'])} of "
                               f"{v['instructions']}" for k, v in i["per_language"].items()))
        lines += [f"  skipped: {x}" for x in i["skipped"]]
        lines += [f"  miss: {x}" for x in i["misses"]]
    lines.append("targets: " + ", ".join(f"{k} {'met' if v else 'MISSED'}"
                                         for k, v in doc["targets_met"].items()))
    return "\n".join(lines)


def cmd_experience(args: argparse.Namespace) -> int:
    from .copilot.memory.experience import ExperienceError
    from .copilot.memory.experience_store import ExperienceStore
    m = load(args.map) if args.map else None
    try:
        store = ExperienceStore(args.file, m, bind=False)     # inspected as it is
        if args.reset is not None:
            pid = args.reset
            if pid and m is not None:
                pid = m.resolve_passage(pid)
            removed = store.reset(pid or None)
            doc: Dict[str, Any] = {"removed": removed, "passage": args.reset or None}
            _emit(args, doc, f"removed {removed} records")
            return EXIT_OK
        summary = store.summary()
    except ExperienceError as err:
        return _fail(args, str(err), EXIT_FAILED)
    doc = {"passages": summary,
           "records": sum(v["successes"] + v["failures"] for v in summary.values())}
    _emit(args, doc, "\n".join(f"{k}: {v['successes']} ok, {v['failures']} failed"
                               for k, v in summary.items()) or "no experience yet")
    return EXIT_OK


def cmd_bag_plot(args: argparse.Namespace) -> int:
    """The driven path, routes and restricted areas of a recorded mission as a PNG."""
    try:
        from .ros.bag import read_mission
    except ImportError as err:
        raise UsageError(f"reading bags needs ROS's rosbag (python3-rosbag): {err}") from err
    from .harness.figures import draw_driven_path
    from .map.elevation import floor_height_of
    m = load(args.map)
    if not Path(args.bag).is_file():
        return _fail(args, f"cannot read bag {args.bag}: no such file", EXIT_FAILED)
    try:
        rec = read_mission(args.bag, m, floor_height_of(m, args.floor_height))
    except Exception as err:                 # noqa: BLE001 - rosbag raises many kinds
        return _fail(args, f"cannot read bag {args.bag}: {str(err).splitlines()[0]}",
                     EXIT_FAILED)
    title = f"asked: '{rec.instruction}'" if rec.instruction else "recorded mission"
    if rec.notices:
        title += f" after {len(rec.notices)} notice(s): '{rec.notices[0]}'"
    title += "\n" + (rec.outcome or "no result recorded")
    out = draw_driven_path(m, rec.trace, Path(args.out), title, rec.avoid, rec.soft,
                           rec.goal_area, rec.route, closed_label="avoided")
    doc = {"png": str(out), "samples": len(rec.trace), "route_waypoints": len(rec.route),
           "avoid": sorted(m.display(a) for a in rec.avoid),
           "soft": sorted(m.display(a) for a in rec.soft),
           "instruction": rec.instruction, "outcome": rec.outcome}
    _emit(args, doc, f"wrote {out}: {len(rec.trace)} poses, avoided {doc['avoid']}")
    return EXIT_OK


def cmd_experiment(args: argparse.Namespace) -> int:
    from .harness.experiment import CONFIGS, CaseError, load_case, run_experiment
    from .harness.report import summary_json, write_report
    m = load(args.map)
    files: List[Path] = []
    for item in args.cases:
        p = Path(item)
        files += sorted(list(p.glob("*.json")) + list(p.glob("*.yaml"))) if p.is_dir() else [p]
    try:
        cases = [load_case(str(f), args.messages) for f in files]
    except CaseError as err:
        return _fail(args, str(err), EXIT_FAILED)
    if not cases:
        raise UsageError("no case file found in --cases")
    if args.fleet:
        return _fleet_experiment(args, cases)
    configs = _names(args.configs) or list(CONFIGS)
    bad = [c for c in configs if c not in CONFIGS]
    if bad:
        raise UsageError(f"unknown configurations {bad}; choose from {list(CONFIGS)}")
    results = run_experiment(args.map, cases, configs, args.seed, _settings(args),
                             args.processes, progress=not args.json, trials=args.trials)
    paths = write_report(results, m, Path(args.out), figures=not args.no_figures)
    doc = summary_json(results)
    doc["outputs"] = {k: str(v) for k, v in paths.items()}
    _emit(args, doc, Path(paths["report"]).read_text(encoding="utf-8"))
    return EXIT_OK


def _fleet_experiment(args: argparse.Namespace, cases: List[Any]) -> int:
    """experiment --fleet N: fleet_shared beside fleet_alone (docs/FLEET.md)."""
    from .harness.fleet_experiment import fleet_report, run_fleet_experiment
    if args.configs:
        raise UsageError("--fleet runs fleet_shared and fleet_alone; --configs does not apply")
    if args.trials:
        cases = [replace(c, trials=c.trials[:args.trials]) for c in cases]
    results = run_fleet_experiment(args.map, cases, args.fleet, args.seed, _settings(args),
                                   args.processes)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "results.json").write_text(json.dumps(results, indent=1), encoding="utf-8")
    text = fleet_report(results)
    (out / "report.md").write_text(text, encoding="utf-8")
    doc = {"robots": results["robots"], "seed": results["seed"], "wall_s": results["wall_s"],
           "cases": {c: {"configs": {k: {f: r[f] for f in FLEET_FIELDS}
                                     for k, r in d["configs"].items()}}
                     for c, d in results["cases"].items()},
           "outputs": {"results": str(out / "results.json"),
                       "report": str(out / "report.md")}}
    _emit(args, doc, text)
    return EXIT_OK


FLEET_FIELDS = ("total_length_m", "mean_length_m", "door_failures", "restricted_entries",
                "failures", "replans", "robots")


def llm_opts(sp: argparse.ArgumentParser) -> None:
    sp.add_argument("--llm", default=None,
                    help="offline (default, or $OSMAG_COPILOT_LLM) | openai:MODEL | "
                         "deepseek:MODEL | openai-compatible:URL:MODEL | replay:FILE")
    sp.add_argument("--record", metavar="CASSETTE", help="append every exchange to FILE")
    sp.add_argument("--temperature", type=NON_NEGATIVE, default=Settings.temperature)
    sp.add_argument("--max-tokens", type=COUNT, default=Settings.max_tokens)
    sp.add_argument("--llm-timeout", type=POSITIVE, default=Settings.llm_timeout,
                    help="s per request")


# --- parser ---------------------------------------------------------------------------
def build_parser() -> argparse.ArgumentParser:
    p = Parser(prog="python3 -m osmag_copilot",
               description="osmAG maps: validate, d_ij, plan, render, bench")
    sub = p.add_subparsers(dest="command", required=True)

    def add(name: str, help_: str, func) -> argparse.ArgumentParser:
        sp = sub.add_parser(name, help=help_)
        sp.add_argument("--json", action="store_true", help="one JSON object on stdout")
        sp.set_defaults(func=func)
        return sp

    def dij_opts(sp: argparse.ArgumentParser) -> None:
        sp.add_argument("--clearance", type=POSITIVE, default=ROBOT_CLEARANCE,
                        help="distance kept from walls, m (robot radius; default "
                             f"{ROBOT_CLEARANCE})")
        sp.add_argument("--method", choices=("visibility", "grid"), default="visibility")
        sp.add_argument("--resolution", type=POSITIVE, default=0.05,
                        help="grid method cell size, m (default 0.05)")
        sp.add_argument("--no-cache", action="store_true", help="recompute d_ij")

    sp = add("validate", "load a map and report every defect", cmd_validate)
    sp.add_argument("map")
    sp = add("distances", "d_ij of every leaf area", cmd_distances)
    sp.add_argument("map")
    dij_opts(sp)
    sp.add_argument("--anchor", action="store_true", help="include passage-to-anchor rows")
    sp = add("plan", "plan a passage route", cmd_plan)
    sp.add_argument("map")
    g = sp.add_mutually_exclusive_group(required=True)
    g.add_argument("--from", dest="from_area", metavar="AREA")
    g.add_argument("--start", type=_start, metavar="X,Y,LEVEL")
    sp.add_argument("--to", required=True, metavar="AREA")
    sp.add_argument("--avoid", action="append", metavar="AREA", help="area to avoid")
    sp.add_argument("--soft-avoid", action="append", metavar="AREA",
                    help="area to try to avoid (adds --d-soft)")
    sp.add_argument("--closed", action="append", metavar="PASSAGE", help="infeasible passage")
    sp.add_argument("--no-stairs", action="store_true", help="wheeled robot: no stairs")
    sp.add_argument("--d-soft", type=NON_NEGATIVE, default=D_SOFT)
    sp.add_argument("--floor-height", type=POSITIVE, default=Settings.floor_height,
                    help="m per floor where the map has no height tags")
    sp.add_argument("--elevator-penalty", type=NON_NEGATIVE, default=Settings.elevator_penalty)
    sp.add_argument("--flat", action="store_true", help="no hierarchical (LCA) scoping")
    dij_opts(sp)
    sp = add("render", "occupancy grid of a level as PGM + YAML", cmd_render)
    sp.add_argument("map")
    sp.add_argument("--level", required=True)
    sp.add_argument("--areas", action="append", metavar="AREA[,AREA...]",
                    help="only these areas free (default all)")
    sp.add_argument("--passages", action="append", metavar="PASSAGE[,PASSAGE...]",
                    help="only these passages open (default all)")
    sp.add_argument("--resolution", type=POSITIVE, default=0.05)
    sp.add_argument("--out", required=True, metavar="PREFIX")
    sp = add("bench-plan", "passage planner vs grid planner", cmd_bench_plan)
    sp.add_argument("map")
    sp.add_argument("--routes", type=COUNT, default=50)
    sp.add_argument("--seed", type=SEED, default=0)
    sp.add_argument("--no-grid", action="store_true", help="skip the grid baseline")
    sp.add_argument("--clearance", type=POSITIVE, default=ROBOT_CLEARANCE,
                    help="robot clearance for d_ij and the grid baseline, m")
    sp = add("bench-distances", "d_ij: visibility vs grid, cache vs recompute",
             cmd_bench_distances)
    sp.add_argument("map")
    sp.add_argument("--clearance", type=POSITIVE, default=ROBOT_CLEARANCE)
    sp.add_argument("--no-grid", action="store_true")
    sp = add("simulate", "drive one move_base goal in the in-process simulator",
             cmd_simulate)
    sp.add_argument("map")
    sp.add_argument("--world", help="world file (YAML); default: one robot, all doors open")
    sp.add_argument("--goal", required=True, type=_goal, metavar="X,Y,LEVEL[,YAW]")
    sp.add_argument("--robot", help="robot name in the world file (default the first)")
    sp.add_argument("--restricted-areas", action="append", metavar="AREA[,AREA...]",
                    help="give move_base the restricted map: only these areas free")
    sp.add_argument("--restricted-passages", action="append",
                    metavar="PASSAGE[,PASSAGE...]",
                    help="only these passages open (default: those between the areas)")
    sp.add_argument("--timeout", type=POSITIVE, default=600.0, help="simulated seconds")
    sp = add("bench-sim", "simulator speed, LiDAR and global planner vs baselines",
             cmd_bench_sim)
    sp.add_argument("map")
    sp.add_argument("--seconds", type=POSITIVE, default=300.0, help="simulated seconds to drive")
    sp.add_argument("--seed", type=SEED, default=0)
    sp.add_argument("--no-baseline", action="store_true", help="skip the baselines")
    sp.add_argument("--controller-frequency", type=POSITIVE, default=10.0, help="Hz")
    sp = add("bench-startup", "a first start on a map: navigate offered, planner ready, "
             "against the synchronous start", cmd_bench_startup)
    sp.add_argument("map")
    sp.add_argument("--ros", action="store_true",
                    help="also time rosrun copilot_node under a private roscore")
    sp.add_argument("--timeout", type=POSITIVE, default=120.0, help="wall s per node start")
    sp = add("goal", "ground an instruction to its goal area (PassageCostEvaluator)",
             cmd_goal)
    sp.add_argument("map")
    sp.add_argument("instruction")
    sp.add_argument("--from", dest="from_area", metavar="AREA", help="the robot's area")
    sp.add_argument("--experience", metavar="FILE", help="experience JSON")
    sp.add_argument("--now", metavar="ISO")
    sp.add_argument("--costs", action="store_true", help="also print pc_i of every passage")
    llm_opts(sp)
    sp = add("monitor", "feed ### id messages to the NavigationEventMonitor", cmd_monitor)
    sp.add_argument("map")
    sp.add_argument("--messages", required=True, metavar="FILE")
    sp.add_argument("--now", metavar="ISO", help="the clock before any time update")
    sp.add_argument("--stairs-ok", action="store_true")
    llm_opts(sp)
    sp = add("check-path", "approve or reject a path given as its areas", cmd_check_path)
    sp.add_argument("map")
    sp.add_argument("--areas", nargs="+", required=True, metavar="AREA")
    sp.add_argument("--events", required=True, metavar="FILE", help="monitor --json output")
    sp.add_argument("--now", metavar="ISO")
    sp.add_argument("--stairs-ok", action="store_true", help="the robot can take stairs")
    llm_opts(sp)
    sp = add("bench-copilot", "path checks on the paper's 37 trials, compact map size",
             cmd_bench_copilot)
    sp.add_argument("map", nargs="?", help="the paper's map (with --cases/--messages)")
    sp.add_argument("--cases", metavar="DIR", help="case*.json directory")
    sp.add_argument("--messages", metavar="FILE", help="notifications.md")
    sp.add_argument("--notices", metavar="FILE", nargs="+",
                    help="labelled notices (config/eval/notices.yaml), several as one set")
    sp.add_argument("--instructions", metavar="FILE", nargs="+",
                    help="labelled instructions (config/eval/instructions.yaml), several "
                         "as one set")
    sp.add_argument("--split", choices=tuple(SPLITS),
                    help="the evaluation split's files (config/eval: dev = the own set, "
                         "dev/, test2/-test24/; test, test2-test25: blind, each scored once, "
                         "test2-test24 then joined dev)")
    sp.add_argument("--eval-map", action="append", metavar="KEY=PATH",
                    help="override a map the evaluation file names")
    llm_opts(sp)
    sp = add("experience", "inspect or reset an experience store", cmd_experience)
    sp.add_argument("file", help="experience JSON (copilot's ~experience_file)")
    sp.add_argument("--map", help="show passage names of this map")
    sp.add_argument("--reset", nargs="?", const="", default=None, metavar="PASSAGE",
                    help="forget one passage's records, or all without PASSAGE")
    sp = add("bag-plot", "draw a recorded mission (record:=true) as a PNG", cmd_bag_plot)
    sp.add_argument("bag")
    sp.add_argument("--map", required=True)
    sp.add_argument("--out", required=True, metavar="PNG")
    sp.add_argument("--floor-height", type=POSITIVE, default=Settings.floor_height,
                    help="m per floor where the map has no height tags")
    sp = add("experiment", "reproduce the paper's experiments in the simulator",
             cmd_experiment)
    sp.add_argument("--map", required=True)
    sp.add_argument("--cases", nargs="+", required=True, metavar="DIR_OR_FILE",
                    help="case*.json (the paper's) and/or *.yaml (docs/REPRODUCTION.md)")
    sp.add_argument("--messages", help="notifications.md for the paper's JSON cases "
                                       "(default: next to their cases/ directory)")
    sp.add_argument("--configs", action="append", metavar="CFG[,CFG...]",
                    help="ours, no_monitor, no_cost_evaluator, move_base_cleared, "
                         "move_base_kept (default all)")
    sp.add_argument("--trials", type=COUNT, help="only the first N trials of each case")
    sp.add_argument("--seed", type=SEED, default=0)
    sp.add_argument("--processes", type=_number(int, 1, 64), default=2)
    sp.add_argument("--no-figures", action="store_true")
    sp.add_argument("--fleet", type=_number(int, 1, 64), metavar="N",
                    help="spread each case's trials over N robots: sharing one fleet's "
                         "experience beside each learning alone (docs/FLEET.md)")
    sp.add_argument("--out", required=True, metavar="DIR")
    sp.add_argument("--soft-detour", type=NON_NEGATIVE, default=None,
                    help="route around areas to try to avoid when at most this many times "
                         f"as costly (default {Settings.soft_detour}; 0: d_soft alone)")
    llm_opts(sp)
    sp = add("generate", "write the demo building or a synthetic campus", cmd_generate)
    sp.add_argument("what", choices=("building", "campus"))
    sp.add_argument("--out", required=True)
    sp.add_argument("--columns", type=_number(int, 1, 50), default=8)
    sp.add_argument("--rows", type=_number(int, 1, 50), default=8)
    sp.add_argument("--floors", type=_number(int, 1, 50), default=5)
    return p


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = build_parser()
    Parser.json_errors = "--json" in (sys.argv[1:] if argv is None else list(argv))
    try:
        args = parser.parse_args(argv)
    except SystemExit as done:                # --help, or a usage error already printed
        return int(done.code or 0)
    if hasattr(args, "llm") and args.llm is None:
        args.llm = os.environ.get("OSMAG_COPILOT_LLM", "offline")
    try:
        return int(args.func(args))
    except (UnknownNameError, UsageError) as err:
        return _fail(args, str(err), EXIT_USAGE)
    except MapError as err:
        return _fail(args, str(err), EXIT_FAILED)
    except OsmAgError as err:
        return _fail(args, str(err), EXIT_FAILED)
    except (OSError, UnicodeDecodeError) as err:       # a file we could not read or write
        return _fail(args, f"{getattr(err, 'filename', '') or 'file'}: "
                           f"{str(err).splitlines()[0]}", EXIT_FAILED)


def _fail(args: argparse.Namespace, message: str, code: int) -> int:
    if getattr(args, "json", False):
        print(json.dumps({"error": message, "exit_code": code}))
    print(f"error: {message}", file=sys.stderr)
    return code
