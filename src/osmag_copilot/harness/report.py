"""The reproduction's report: results.json, report.md (Table II beside the paper) and PNGs."""
from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Dict, List

from .experiment import CONFIGS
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
    paths["report"].write_text("\n".join(lines) + "\n", encoding="utf-8")
    if figures:
        for c in cases:
            paths[f"{c}_paths"] = out / f"{c}_paths.png"
            paths[f"{c}_lengths"] = out / f"{c}_lengths.png"
            _figures(results["cases"][c], osm_map, paths[f"{c}_paths"],
                     paths[f"{c}_lengths"], c)
    return paths


def _figures(doc: Dict[str, Any], osm_map: OsmAgMap, paths_png: Path, lengths_png: Path,
             title: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon as MplPolygon

    from ..planning.occupancy_grid import FREE, render_level
    cfg = doc["configs"]
    any_cfg = next(iter(cfg.values()))
    closed = any_cfg.get("closed_areas", [])
    level = (any_cfg["trials"][0]["path"] or [[0, 0, osm_map.levels[0]]])[0][2]
    grid = render_level(osm_map, level, resolution=0.2)
    ext = (grid.origin[0], grid.origin[0] + grid.width * grid.resolution,
           grid.origin[1], grid.origin[1] + grid.height * grid.resolution)
    fig, ax = plt.subplots(figsize=(12, 6))
    ax.imshow(grid.data == FREE, origin="lower", extent=ext, cmap="gray")
    for name in closed:
        for a in osm_map.leaves_under(osm_map.resolve_area(name)) or \
                [osm_map.resolve_area(name)]:
            poly = osm_map.areas[a].polygon
            ax.add_patch(MplPolygon(list(poly.exterior.coords), color="red", alpha=0.3))
    for key, colour in (("ours", "tab:blue"), ("move_base_cleared", "tab:orange")):
        for t in cfg.get(key, {}).get("trials", []):
            pts = [(x, y) for x, y, lv in t["path"] if lv == level]
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], color=colour, lw=1,
                        alpha=0.7)
        ax.plot([], [], color=colour, label=key)
    ax.legend(loc="upper right")
    ax.set_title(f"{title}: driven paths, restricted areas shaded")
    ax.set_aspect("equal")
    fig.tight_layout()
    fig.savefig(paths_png, dpi=80)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(8, 4))
    for key in CONFIGS:
        if key in cfg:
            ax.plot([t["length_m"] for t in cfg[key]["trials"]], marker="o", label=key)
    ax.set_xlabel("trial")
    ax.set_ylabel("path length (m)")
    ax.set_title(f"{title}: path length per trial")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(lengths_png, dpi=80)
    plt.close(fig)
