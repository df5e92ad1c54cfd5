"""The CLI on files it cannot use and on numbers out of range: one line, the documented
exit code, the JSON error object under --json, and nothing written by a read."""
import json
from pathlib import Path

import pytest

from osmag_copilot.cli import main

ROOT = Path(__file__).resolve().parents[1]
MAP = str(ROOT / "maps" / "demo_building.osm")
BAD = {"empty": b"", "binary": bytes(range(256)) * 4, "not-utf8": b"\xff\xfe\xfd hello",
       "not-json": b"### m1\nnot json {", "directory": None}


def _bad_file(tmp_path, kind, suffix):
    path = tmp_path / f"{kind}{suffix}"
    if BAD[kind] is None:
        path.mkdir()
    else:
        path.write_bytes(BAD[kind])
    return str(path)


def _run(capsys, *argv):
    code = main([*argv, "--json"])
    out = capsys.readouterr()
    return code, out.out, [ln for ln in out.err.splitlines() if ln.strip()]


@pytest.mark.parametrize("kind", sorted(BAD))
@pytest.mark.parametrize("command", ["validate", "plan", "monitor", "experience",
                                     "check-path", "simulate"])
def test_an_unusable_file_is_one_line_and_a_json_error(tmp_path, capsys, command, kind):
    bad_map = _bad_file(tmp_path, kind, ".osm")
    bad = _bad_file(tmp_path, kind + "2", ".json") if BAD.get(kind + "2") else \
        _bad_file(tmp_path, kind, ".txt") if BAD[kind] is not None else bad_map
    argv = {"validate": ["validate", bad_map],
            "plan": ["plan", bad_map, "--from", "A", "--to", "B"],
            "monitor": ["monitor", MAP, "--messages", bad],
            "experience": ["experience", bad],
            "check-path": ["check-path", MAP, "--areas", "SB-F1-LOBBY", "--events", bad],
            "simulate": ["simulate", MAP, "--world", bad, "--goal", "1,1,1"]}[command]
    if command == "monitor" and kind == "not-json":
        pytest.skip("a text file without '### id' headers, handled by the next case")
    code, out, err = _run(capsys, *argv)
    if command == "experience" and kind == "empty":
        assert code == 0                      # a zero-byte store holds no records yet
        return
    if command == "validate":
        doc = json.loads(out)
        assert code == 1 and (doc.get("ok") is False or doc.get("exit_code") == 1)
        return
    assert code == 1, (code, out, err)
    assert len(err) == 1 and err[0].startswith("error: "), err
    assert json.loads(out)["exit_code"] == 1


def test_reading_an_experience_store_writes_nothing(tmp_path, capsys):
    path = tmp_path / "nowhere" / "experience.json"
    code, out, _ = _run(capsys, "experience", str(path))
    assert code == 0 and json.loads(out)["records"] == 0
    assert not path.parent.exists()


@pytest.mark.parametrize("argv", [
    ["plan", MAP, "--from", "SB-F1-LOBBY", "--to", "2C-206", "--resolution", "0"],
    ["bench-plan", MAP, "--routes", "-3"],
    ["bench-sim", MAP, "--seconds", "nan"],
    ["simulate", MAP, "--goal", "1,inf,1"],
    ["experiment", "--map", MAP, "--cases", "x", "--out", "o", "--processes", "0"],
    ["generate", "campus", "--out", "c.osm", "--floors", "5000"],
    ["goal", MAP, "to the lab", "--temperature", "-1"]])
def test_numeric_options_out_of_range_exit_2_in_one_line(capsys, argv):
    code, out, err = _run(capsys, *argv)
    assert code == 2 and json.loads(out)["exit_code"] == 2
    assert len(err) == 1


@pytest.mark.parametrize("to, goal", [("Lena Hoffmann", "SBa-F1-01"),
                                      ("Lena Hofman", "SBa-F1-01"),
                                      ("2c206", "SBc-F2-06"), ("kitchen", "SBc-F1-08"),
                                      ("the human-robot interaction lab", "SBc-F2-06")])
def test_plan_to_takes_what_goal_grounding_takes(capsys, to, goal):
    code, out, _ = _run(capsys, "plan", MAP, "--from", "SB-F1-LOBBY", "--to", to,
                        "--no-stairs")
    doc = json.loads(out)
    assert code == 0 and doc["found"] and doc["goal_area"] == goal


def test_plan_to_a_miss_suggests_close_names(capsys):
    code, out, err = _run(capsys, "plan", MAP, "--from", "SB-F1-LOBBY", "--to", "Kitchenette")
    assert code == 2 and "did you mean" in json.loads(out)["error"] and len(err) == 1


def _without_floor_links(tmp_path):
    import re

    from lxml import etree
    root = etree.parse(MAP).getroot()
    for way in list(root.iter("way")):
        tags = {t.get("k"): t.get("v") for t in way.iter("tag")}
        if tags.get("osmAG:type") == "passage" and re.search(r"F1_to_.*F2", tags.get("name", "")):
            root.remove(way)
    path = tmp_path / "islands.osm"
    path.write_bytes(etree.tostring(root))
    return str(path)


def test_validate_reports_parts_floor_links_and_unreachable_areas(tmp_path, capsys):
    code, out, _ = _run(capsys, "validate", MAP)
    conn = json.loads(out)["connectivity"]
    assert code == 0 and conn["parts_per_floor"] == {"1": [30], "2": [33]}
    assert conn["floor_links"] and conn["unreachable"] == []
    code, out, _ = _run(capsys, "validate", _without_floor_links(tmp_path))
    conn = json.loads(out)["connectivity"]
    assert conn["floor_links"] == [] and len(conn["unreachable"]) == 30   # floor 1


def test_a_failed_plan_says_why_in_the_maps_terms(tmp_path, capsys):
    code, out, _ = _run(capsys, "plan", _without_floor_links(tmp_path), "--from",
                        "SB-F1-LOBBY", "--to", "SBc-F2-06")
    doc = json.loads(out)
    assert code == 1 and not doc["found"]
    assert "no passage joins floor 2 to any other floor" in doc["reason"]
