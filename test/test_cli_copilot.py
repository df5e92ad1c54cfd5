"""CLI contract of goal, monitor, check-path and bench-copilot (JSON fields, exit codes)."""
import json


from conftest import DEMO_MAP, PAPER_MAP, SHARED, shared
from osmag_copilot.cli import main

NOTES = SHARED / "shanghaitech" / "notifications.md"
CASES = SHARED / "shanghaitech" / "cases"


def run(capsys, *argv):
    rc = main([*map(str, argv), "--json"])
    return rc, json.loads(capsys.readouterr().out)


def test_goal(capsys):
    rc, doc = run(capsys, "goal", DEMO_MAP, "bring this to the networking lab")
    assert rc == 0 and doc["goal_area"] == "SBc-F2-02" and doc["degraded"] is False
    assert "networking lab" in doc["explanation"]
    rc, doc = run(capsys, "goal", DEMO_MAP, "to the same room on floor 2", "--from",
                  "SBa-F1-02")
    assert rc == 0 and doc["goal_area"] == "SBa-F2-02"
    rc, doc = run(capsys, "goal", DEMO_MAP, "to the bottom of the sea")
    assert rc == 1 and "no area" in doc["error"]
    rc, doc = run(capsys, "goal", DEMO_MAP, "to the lab", "--llm", "gpt-9")
    assert rc == 2 and "unknown LLM setting" in doc["error"]


def test_monitor_then_check_path(capsys, tmp_path):
    rc, doc = run(capsys, "monitor", PAPER_MAP, "--messages", shared(NOTES))
    assert rc == 0
    relevant = {d["id"] for d in doc["decisions"] if d["relevant"]}
    # a network upgrade in named areas concerns a networked robot (the default profile):
    # its fleet link and LLM need the network there (issue 22; case 4's closed_area)
    assert relevant >= {"lobby6_7", "class_room_renovation", "fire_drill_7",
                        "wireless_access_upgrade"}
    wifi = next(e for e in doc["events"] if e["source"].startswith("wireless_access"))
    assert wifi["soft_areas"] and not wifi["areas"]      # soft, never closed
    for e in doc["events"]:
        assert {"name", "start", "end", "areas", "soft_areas", "source"} <= set(e)
    events = tmp_path / "events.json"
    events.write_text(json.dumps(doc))
    rc, chk = run(capsys, "check-path", PAPER_MAP, "--areas", "E1c-F1-07", "E1-F1-COR-01",
                  "E1c-F1-COR-01", "E1c-F1-08", "--events", events)
    assert rc == 0 and chk["is_valid"] is False and "E1-F1-COR-01" in chk["areas_to_avoid"]
    assert {"is_valid", "areas_to_avoid", "areas_try_to_avoid", "reason"} <= set(chk)
    rc, chk = run(capsys, "check-path", PAPER_MAP, "--areas", "E1c-F1-07", "E1c-F1-COR-01",
                  "E1c-F1-08", "--events", events)
    assert chk["is_valid"] is True
    rc, chk = run(capsys, "check-path", PAPER_MAP, "--areas", "E1c-F1-07", "E1c-F1-COR-01",
                  "E1c-F1-08", "--events", events, "--now", "2024-10-01T10:00")
    assert chk["is_valid"] is True and "E1d-F1-COR-01" not in chk["areas_to_avoid"]
    rc, chk = run(capsys, "check-path", PAPER_MAP, "--areas", "E1c-F1-07", "--events",
                  tmp_path / "missing.json")
    assert rc == 1 and "cannot read events" in chk["error"]


def test_monitor_rejects_a_file_without_messages(capsys, tmp_path):
    bad = tmp_path / "m.md"
    bad.write_text("just text, no headers\n")
    rc, doc = run(capsys, "monitor", DEMO_MAP, "--messages", bad)
    assert rc == 1 and "### id" in doc["error"]


def test_bench_copilot_reports_the_path_checks(capsys):
    rc, doc = run(capsys, "bench-copilot", PAPER_MAP, "--cases", shared(CASES),
                  "--messages", NOTES)
    assert rc == 0 and doc["first_plans"] == 37 and doc["false_positives"] == 0
    cases = doc["cases"]
    # the fire drill closes what the world closes: no approved path enters it
    assert cases["case2"]["closed_recall"] == 1.0 and cases["case2"]["approved_entering"] == 0
    # a party makes the lobby soft and a network upgrade restricts nothing: paths through
    # the world's closures there are approved (the robot meets them by driving)
    assert cases["case1"]["closed_recall"] == 0.0 and cases["case1"]["approved_entering"] > 0
    assert cases["case4"]["closed_recall"] == 0.0 and cases["case4"]["approved_entering"] > 0
    assert doc["compact_map_bytes"] <= 32 * 1024 / 3


def test_experience_inspect_and_reset(capsys, tmp_path):
    from datetime import datetime

    from osmag_copilot import load
    from osmag_copilot.copilot.memory.experience_store import ExperienceStore
    m = load(DEMO_MAP)
    path = tmp_path / "exp.json"
    store = ExperienceStore(str(path), m)
    door = m.resolve_passage("SBa-F2-08_to_SBa-F2-COR")
    store.record(door, False, datetime(2025, 1, 1, 9), "aborted")
    store.record(door, True, datetime(2025, 1, 1, 10))
    rc, doc = run(capsys, "experience", path, "--map", DEMO_MAP)
    assert rc == 0 and doc["records"] == 2
    assert doc["passages"]["SBa-F2-08_to_SBa-F2-COR"]["failures"] == 1
    rc, doc = run(capsys, "experience", path, "--map", DEMO_MAP, "--reset",
                  "SBa-F2-08_to_SBa-F2-COR")
    assert rc == 0 and doc["removed"] == 2
    path.write_text("{broken")
    rc, doc = run(capsys, "experience", path)
    assert rc == 1 and "unreadable" in doc["error"]
