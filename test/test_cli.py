"""The CLI contract: subcommands, JSON fields, exit codes 0 / 1 / 2."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import DEMO_MAP, SHARED, shared

ROOT = Path(__file__).resolve().parents[1]


def run(*args, cache=None):
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    if cache:
        env["OSMAG_COPILOT_CACHE"] = str(cache)
    out = subprocess.run([sys.executable, "-m", "osmag_copilot", *map(str, args)],
                         capture_output=True, text=True, env=env, check=False)
    doc = json.loads(out.stdout) if "--json" in args and out.stdout.strip() else None
    return out.returncode, doc, out


def test_validate(tmp_path):
    code, doc, _ = run("validate", DEMO_MAP, "--json", cache=tmp_path)
    assert code == 0
    assert set(doc) >= {"ok", "areas", "leaf_areas", "passages", "levels", "errors",
                        "warnings"}
    assert doc["ok"] is True and doc["leaf_areas"] == 63 and doc["levels"] == ["1", "2"]


def test_validate_broken_maps(tmp_path):
    path = shared(SHARED / "maps" / "STAR-Center__osmAG__test1.osm")
    code, doc, _ = run("validate", path, "--json", cache=tmp_path)
    assert code == 1 and doc["ok"] is False
    assert any(e["code"] == "xml-malformed" for e in doc["errors"])
    path = shared(SHARED / "maps" / "STAR-Center__osmAG__SIST_1.osm")
    code, doc, _ = run("validate", path, "--json", cache=tmp_path)
    assert code == 0 and doc["ok"] is True and doc["warnings"]
    assert all({"code", "element", "message"} <= set(w) for w in doc["warnings"])


def test_distances(tmp_path):
    code, doc, _ = run("distances", DEMO_MAP, "--json", cache=tmp_path)
    assert code == 0
    rows = doc["areas"]["SBc-F1-02"]
    assert len(rows) == 1 and rows[0]["length_m"] > 5
    assert set(rows[0]) >= {"from", "to", "length_m"}


def test_plan_and_no_path(tmp_path):
    code, doc, _ = run("plan", DEMO_MAP, "--from", "SBa-F1-02", "--to", "SBc-F2-05",
                       "--no-stairs", "--json", cache=tmp_path)
    assert code == 0 and doc["found"] is True
    assert set(doc) >= {"found", "reason", "passages", "areas", "length_m", "cost", "plan_ms"}
    assert doc["areas"][0] == "SBa-F1-02" and doc["areas"][-1] == "SBc-F2-05"
    code, doc, _ = run("plan", DEMO_MAP, "--start", "10,11.5,1", "--to", "2c-203",
                       "--avoid", "SBb-F1-COR", "--soft-avoid", "SBa-F1-COR",
                       "--closed", "SBa-F1-COR_to_outside", "--json", cache=tmp_path)
    assert code == 0 and "SBb-F1-COR" not in doc["areas"]
    code, doc, _ = run("plan", DEMO_MAP, "--from", "SBa-F1-02", "--to", "SBc-F1-07",
                       "--avoid", "SBa-F1-COR", "--json", cache=tmp_path)
    assert code == 1 and doc["found"] is False and "areas to avoid" in doc["reason"]


@pytest.mark.parametrize("args", [
    ["plan", DEMO_MAP, "--from", "nowhere", "--to", "SBc-F1-07"],
    ["plan", DEMO_MAP, "--start", "1,2", "--to", "SBc-F1-07"],
    ["plan", DEMO_MAP, "--to", "SBc-F1-07"],
    ["render", DEMO_MAP, "--level", "9", "--out", "/tmp/x"],
    ["frobnicate"],
])
def test_bad_usage_exits_2(args, tmp_path):
    code, _, out = run(*args, "--json", cache=tmp_path) if args[0] != "frobnicate" \
        else run(*args, cache=tmp_path)
    assert code == 2, out.stderr


def test_missing_file_exits_1(tmp_path):
    code, doc, out = run("validate", tmp_path / "none.osm", "--json")
    assert code == 1 and "cannot read map" in doc["error"]


def test_render(tmp_path):
    code, doc, _ = run("render", DEMO_MAP, "--level", "1", "--areas",
                       "SBa-F1-02,SBa-F1-COR", "--passages", "SBa-F1-02_to_SBa-F1-COR",
                       "--out", tmp_path / "r", "--json", cache=tmp_path)
    assert code == 0
    assert Path(doc["pgm"]).exists() and Path(doc["yaml"]).exists()
    assert doc["resolution"] == 0.05


def test_bench_plan_fields(tmp_path):
    code, doc, _ = run("bench-plan", DEMO_MAP, "--routes", "4", "--seed", "1", "--json",
                       cache=tmp_path)
    assert code == 0
    assert set(doc) >= {"routes", "graph_plan_ms_p50", "graph_plan_ms_p95",
                        "grid_plan_ms_p50", "speedup_p50", "length_overhead_p50"}
    assert doc["routes"] == 4 and doc["speedup_p50"] > 1
