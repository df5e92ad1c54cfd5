"""The reproduction harness: case files, a small run, the report and its JSON."""
import json

import pytest

from conftest import DEMO_MAP, ROOT, SHARED, shared
from osmag_copilot.cli import main
from osmag_copilot.harness.experiment import CaseError, load_case

DEMO_CASE = ROOT / "config" / "cases" / "demo_painting.yaml"
CASES = SHARED / "shanghaitech" / "cases"


def test_case_files_load():
    c = load_case(str(DEMO_CASE))
    assert c.name == "demo_painting" and len(c.trials) == 3 and c.messages[0].id == "painting"
    c5 = load_case(str(ROOT / "config" / "cases" / "shanghaitech_case5.yaml"))
    assert c5.extra["configs"] == ["ours", "no_monitor"]
    paper = [load_case(str(p)) for p in sorted(shared(CASES).glob("case*.json"))]
    assert [len(c.trials) for c in paper] == [13, 8, 8, 8]
    assert [m.id for m in paper[0].messages] == ["current_time_sun5", "lobby6_7",
                                                 "current_time_sun7"]


def test_bad_case_files(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\n")
    with pytest.raises(CaseError, match="instruction"):
        load_case(str(bad))
    with pytest.raises(CaseError, match="cannot read"):
        load_case(str(tmp_path / "missing.yaml"))


def test_a_small_experiment_and_its_report(tmp_path, capsys):
    rc = main(["experiment", "--map", str(DEMO_MAP), "--cases", str(DEMO_CASE),
               "--configs", "ours,move_base_cleared", "--trials", "2", "--processes", "1",
               "--out", str(tmp_path / "out"), "--json"])
    doc = json.loads(capsys.readouterr().out)
    assert rc == 0
    cfgs = doc["cases"]["demo_painting"]["configs"]
    assert set(cfgs) == {"ours", "move_base_cleared"}
    ours = cfgs["ours"]
    assert ours["restricted_entries"] == 0 and ours["failures"] == 0
    assert len(ours["trials"]) == 2
    for t in ours["trials"]:
        assert {"start", "goal", "length_m", "restricted_entries", "failed"} <= set(t)
        assert t["length_m"] > 10
    assert cfgs["move_base_cleared"]["restricted_entries"] >= 1   # it drives through
    report = (tmp_path / "out" / "report.md").read_text()
    assert "| ours |" in report
    assert ours["mean_length_m"] < cfgs["move_base_cleared"]["mean_length_m"]
    assert "NOT shorter" not in report                              # and the text agrees
    mb = cfgs["move_base_cleared"]["trials"]
    assert all(0 <= t["replans"] < 1000 for t in mb)                # per trial, not summed
    assert (tmp_path / "out" / "demo_painting_paths.png").stat().st_size > 1000
    full = json.loads((tmp_path / "out" / "results.json").read_text())
    assert full["cases"]["demo_painting"]["configs"]["ours"]["trials"][0]["path"]
    assert main(["experiment", "--map", str(DEMO_MAP), "--cases", str(DEMO_CASE),
                 "--configs", "best", "--out", str(tmp_path / "x"), "--json"]) == 2
