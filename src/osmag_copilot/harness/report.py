"""The reproduction's report: results.json, report.md (Table II beside the paper) and PNGs."""
from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Dict, List

from .experiment import CONFIGS
from .figures import areas_named, draw_floor, shade
from .paper import PAPER_TABLE
from ..map.osmag_map import OsmAgMap


TRIAL_FIELDS = ("start", "goal", "length_m", "restricted_entries", "failed", "replans",
                "llm_calls", "llm_latency_s", "sim_s", "wall_s")


def summary_json(results: Dict[str, Any]) -> Dict[str, Any]:
    """The CLI's --json document (no driven paths)."""
    out: Dict[str, Any] = {"cases": {}, "wall_s": results["wall_s"], "seed": results["seed"]}
    for case, doc in results["cases"].items():
        cfgs = {}
        for cfg, r in doc["configs"].items():
            cfgs[cfg] = {"mean_length_m": r["mean_length_m"],
                         "restricted_entries": r["restricted_entries"],
                         "failures": r["failures"], "replans": r["replans"],
                         "wall_s": r["wall_s"],
                         "trials": [{k: t[k] for k in TRIAL_FIELDS} for t in r["trials"]]}
        out["cases"][case] = {"configs": cfgs}
    return out


def _explain(case: str, doc: Dict[str, Any]) -> List[str]:
    """Differences from the paper, from what was measured."""
    cfg = doc["configs"]
    notes = []
    ours = cfg.get("ours")
    paper = PAPER_TABLE["ours"].get(case)
    if ours and paper:
        d = ours["mean_length_m"] - paper
        notes.append(f"ours {ours['mean_length_m']:.1f} m vs the paper's {paper:.1f} m "
                     f"({d:+.1f} m); {ours['replans']} replans over "
                     f"{len(ours['trials'])} trials (doors found closed on the way)")
    for key in ("move_base_cleared", "move_base_kept"):
        r = cfg.get(key)
        if r and PAPER_TABLE[key].get(case):
            notes.append(f"{key}: {r['mean_length_m']:.1f} m vs {PAPER_TABLE[key][case]:.1f}"
                         f" m; {r['replans']} global replans (closed doors seen by the "
                         f"6 m LiDAR), {r['restricted_entries']} restricted entries, "
                         f"{r['failures']} failures")
    if ours and not paper:
        notes.append(f"ours {ours['mean_length_m']:.1f} m, {ours['restricted_entries']} "
                     f"restricted entries, {ours['failures']} failures over "
                     f"{len(ours['trials'])} trials")
    if ours and cfg.get("move_base_cleared"):
        mb = cfg["move_base_cleared"]["mean_length_m"]
        rel = "shorter" if ours["mean_length_m"] < mb else "NOT shorter"
        notes.append(f"ours is {rel} than move_base_cleared ({ours['mean_length_m']:.1f} vs "
                     f"{mb:.1f} m)")
    return notes


def _length_cell(r: Dict[str, Any], cfg: str, case: str) -> str:
    paper = PAPER_TABLE.get(cfg, {}).get(case)
    return f"{r['mean_length_m']:.1f}" + (f" ({paper:.1f})" if paper else "")


def _table(results: Dict[str, Any], cases: List[str], cell) -> List[str]:
    """A markdown table: configurations down, cases across, ``cell(r, cfg, case)``."""
    lines = ["| configuration | " + " | ".join(cases) + " |", "|---|" + "---|" * len(cases)]
    for cfg in CONFIGS:
        row = []
        for c in cases:
            r = results["cases"][c]["configs"].get(cfg)
            row.append(cell(r, cfg, c) if r else "")
        lines.append(f"| {cfg} | " + " | ".join(row) + " |")
    return lines


def _trial_table(doc: Dict[str, Any]) -> List[str]:
    """Trials down (start -> goal), configurations across."""
    cfgs = [c for c in CONFIGS if c in doc["configs"]]
    lines = ["| trial | start | goal | " + " | ".join(cfgs) + " |",
             "|---|---|---|" + "---|" * len(cfgs)]
    first = doc["configs"][cfgs[0]]["trials"] if cfgs else []
    for i, t in enumerate(first):
        cells = []
        for cfg in cfgs:
            trials = doc["configs"][cfg]["trials"]
            r = trials[i] if i < len(trials) else None
            cells.append("" if r is None else
                         f"{r['length_m']:.1f} / {r['replans']} / {r['restricted_entries']}"
                         + (" F" if r["failed"] else ""))
        lines.append(f"| {i + 1} | {t['start']} | {t['goal']} | " + " | ".join(cells) + " |")
    return lines


def write_report(results: Dict[str, Any], osm_map: OsmAgMap, out: Path,
                 figures: bool = True) -> Dict[str, Path]:
    out.mkdir(parents=True, exist_ok=True)
    paths = {"results": out / "results.json", "report": out / "report.md"}
    paths["results"].write_text(json.dumps(results, indent=1), encoding="utf-8")
    cases = sorted(results["cases"])
    lines = ["# Reproduction of the paper's experiments", "",
             f"Seed {results['seed']}, LLM `{results['llm']}`, wall time "
             f"{results['wall_s']:.0f} s. Mean driven path length per trial in metres "
             "(paper's Table II in brackets).", "",
             *_table(results, cases, _length_cell),
             "", "Restricted-area entries / failures (over all trials):", "",
             *_table(results, cases, lambda r, cfg, c: f"{r['restricted_entries']} / "
                                                       f"{r['failures']}")]
    lines += ["", "## Per case, from the measurements", ""]
    for c in cases:
        lines.append(f"- **{c}**: " + "; ".join(_explain(c, results["cases"][c])))
    lines += ["", "## Per trial", "",
              "Length in metres / replans / restricted-area entries (F: the trial failed).",
              ""]
    for c in cases:
        lines += [f"### {c}", "", *_trial_table(results["cases"][c]), ""]
    paths["report"].write_text("\n".join(lines) + "\n", encoding="utf-8")
    if figures:
        for c in cases:
            paths[f"{c}_paths"] = out / f"{c}_paths.png"
            paths[f"{c}_lengths"] = out / f"{c}_lengths.png"
            _figures(results["cases"][c], osm_map, paths[f"{c}_paths"],
                     paths[f"{c}_lengths"], c)
    return paths


MARKERS = {"ours": "o", "no_monitor": "s", "no_cost_evaluator": "^",
           "move_base_cleared": "D", "move_base_kept": "v"}


def _figures(doc: Dict[str, Any], osm_map: OsmAgMap, paths_png: Path, lengths_png: Path,
             title: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch
    from matplotlib.ticker import MaxNLocator

    cfg = doc["configs"]
    any_cfg = next(iter(cfg.values()))
    closed = any_cfg.get("closed_areas", [])
    first = any_cfg["trials"][0] if any_cfg["trials"] else {}
    level = (first.get("path") or [[0, 0, osm_map.levels[0]]])[0][2]
    fig, ax = plt.subplots(figsize=(13, 6))
    draw_floor(ax, osm_map, level, 0.2)
    handles: List[Any] = []
    shaded = [a for name in closed for a in (osm_map.leaves_under(osm_map.resolve_area(name))
                                             or [osm_map.resolve_area(name)])]
    shade(ax, osm_map, shaded, "red", 0.3)
    if shaded:
        names = ", ".join(closed[:4]) + (f" +{len(closed) - 4}" if len(closed) > 4 else "")
        handles.append(Patch(fc="red", alpha=0.3, label=f"restricted: {names}"))
    for key, colour in (("ours", "tab:blue"), ("move_base_cleared", "tab:orange")):
        for t in cfg.get(key, {}).get("trials", []):
            pts = [(x, y) for x, y, lv in t["path"] if lv == level]
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], color=colour, lw=1,
                        alpha=0.7)
        handles += ax.plot([], [], color=colour, label=f"{key} (driven)")
    starts = {t["start"] for c in cfg.values() for t in c["trials"]}
    goals = {t["goal"] for c in cfg.values() for t in c["trials"]}
    for places, marker, colour, what in ((starts, "o", "#2ca02c", "starts"),
                                         (goals, "*", "gold", "goal")):
        xy = [osm_map.areas[a].anchor() for a in areas_named(osm_map, places)
              if osm_map.areas[a].level == level]
        if xy:
            handles += ax.plot(*zip(*xy), marker, ms=12 if marker == "*" else 7,
                               color=colour, mec="black", ls="none", label=what)
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8,
              frameon=False)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{title}: driven paths of ours and move_base (cleared), floor {level}")
    ax.set_aspect("equal")
    fig.tight_layout()
    fig.savefig(paths_png, dpi=80, bbox_inches="tight")
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(10, 4.5))
    present = [k for k in CONFIGS if k in cfg]
    for i, key in enumerate(present):
        lengths = [t["length_m"] for t in cfg[key]["trials"]]
        offset = (i - (len(present) - 1) / 2) * 0.08        # identical series stay visible
        ax.plot([n + 1 + offset for n in range(len(lengths))], lengths,
                marker=MARKERS.get(key, "o"), ms=6, lw=1, label=key, alpha=0.85)
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel("trial")
    ax.set_ylabel("driven path length (m)")
    ax.set_title(f"{title}: driven path length per trial")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    fig.tight_layout()
    fig.savefig(lengths_png, dpi=80, bbox_inches="tight")
    plt.close(fig)
