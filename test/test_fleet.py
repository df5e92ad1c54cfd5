"""The fleet core (ROS-free): shared records once, a robot's local copy, door states."""
from datetime import datetime, timedelta

import pytest

from conftest import ROOT
from osmag_copilot.copilot.builder import build_copilot, build_planner
from osmag_copilot.copilot.memory.fleet import (DOOR_CLOSED, DOOR_OPEN, DoorBoard, FleetError,
                                                FleetLedger, FleetMember, NoticeLedger,
                                                notice_key, recent_failures)
from osmag_copilot.copilot.settings import Settings
from osmag_copilot.errors import UnknownNameError
from osmag_copilot.harness.sim_executor import SimExecutor
from osmag_copilot.sim import Simulator, load_world

NOW = datetime(2025, 3, 3, 9)
DOOR = "SBa-F2-08_to_SBa-F2-COR"


@pytest.fixture(scope="module")
def planner(demo_map):
    return build_planner(demo_map, Settings())


def sync(ledger, member):
    """What the ROS link does: send the outbox, take the acknowledgement and snapshot."""
    member.acknowledged(ledger.add(member.unsent()))
    member.on_fleet_state(ledger.records(), [])


def test_records_are_kept_once_and_survive_restarts(tmp_path, demo_map):
    pid = demo_map.resolve_passage(DOOR)
    a = FleetMember("robot0", str(tmp_path / "r0.json"))
    a.record(pid, False, NOW, "locked")
    ledger = FleetLedger(str(tmp_path / "fleet.json"))
    ids = ledger.add(a.unsent())
    assert ledger.add(a.unsent()) == ids and len(ledger.records()) == 1   # sent twice
    a.acknowledged(ids)
    assert a.unsent() == []
    again = FleetLedger(str(tmp_path / "fleet.json"))                    # a restart
    assert [r.id for r in again.records()] == ids
    a2 = FleetMember("robot0", str(tmp_path / "r0.json"))                # robot restart
    r = a2.record(pid, True, NOW + timedelta(minutes=1))
    assert r.id not in ids and len(a2.experience().records[pid]) == 2
    assert len(again.add(a2.unsent())) == 1 and len(again.records()) == 2


def test_an_experience_store_is_never_taken_for_an_outbox(tmp_path, demo_map):
    from osmag_copilot.copilot.memory.experience_store import ExperienceStore
    path = tmp_path / "experience.json"
    ExperienceStore(str(path)).record(demo_map.resolve_passage(DOOR), False, NOW)
    before = path.read_text()
    with pytest.raises(FleetError, match="not a fleet outbox"):
        FleetMember("robot0", str(path))
    assert path.read_text() == before                         # nothing overwritten


def test_a_member_navigates_on_its_copy_while_the_fleet_is_away(tmp_path, demo_map):
    pid = demo_map.resolve_passage(DOOR)
    ledger = FleetLedger()
    a, b = FleetMember("robot0"), FleetMember("robot1")
    a.record(pid, False, NOW)
    sync(ledger, a)
    sync(ledger, b)
    assert b.experience().records[pid][-1].success is False            # a's record, at b
    b.record(pid, True, NOW + timedelta(minutes=5))                     # fleet away
    assert b.experience().records[pid][-1].success is True              # b's own copy
    assert len(b.unsent()) == 1
    sync(ledger, b)                                                     # back: handed over
    assert len(ledger.records()) == 2 and b.unsent() == []
    with pytest.raises(FleetError, match="reset_experience"):
        b.reset()


def test_recent_failures_and_door_states(demo_map):
    pid = demo_map.resolve_passage(DOOR)
    m = FleetMember("r")
    m.record(pid, False, NOW)
    assert recent_failures(m.experience(), NOW + timedelta(seconds=30), 600) == {pid}
    assert recent_failures(m.experience(), NOW + timedelta(seconds=700), 600) == set()
    assert recent_failures(m.experience(), NOW, 0) == set()
    board = DoorBoard(demo_map)
    assert board.update(DOOR, DOOR_CLOSED, NOW) == pid and board.closed() == {pid}
    board.update(DOOR, DOOR_OPEN, NOW - timedelta(seconds=1))            # older: ignored
    assert board.closed() == {pid}
    board.update(DOOR, DOOR_OPEN, NOW + timedelta(seconds=1))
    assert board.closed() == set()
    with pytest.raises(UnknownNameError):
        board.update("no such door", DOOR_CLOSED, NOW)
    with pytest.raises(FleetError):
        board.update(DOOR, 7, NOW)


def test_notices_are_judged_once(tmp_path):
    key = notice_key("Kitchen closed", "The kitchen is closed.", "2025-03-03 08:00")
    ledger = NoticeLedger(str(tmp_path / "n.json"))
    assert ledger.first_time(key) and not ledger.first_time(key)
    assert not NoticeLedger(str(tmp_path / "n.json")).first_time(key)   # persisted
    assert key != notice_key("Kitchen closed", "The kitchen is open.", "2025-03-03 08:00")


def test_a_door_one_robot_found_locked_is_avoided_by_the_next(demo_map, planner):
    world = load_world(str(ROOT / "test" / "worlds" / "closed_door.yaml"), demo_map)
    ledger = FleetLedger()
    settings = Settings(experience_file="", events_file="", failure_validity_s=600)
    robots = []
    for name in ("robot0", "robot1"):
        member = FleetMember(name)
        cp = build_copilot(demo_map, settings, planner=planner, store=member, now=NOW)
        robots.append((member, cp))
    (m0, cp0), (m1, cp1) = robots
    res = cp0.run("bring this to room 2A-208", SimExecutor(Simulator(demo_map, world)))
    assert res.success and res.replans == 1                   # robot0 met the locked door
    pid = demo_map.resolve_passage(DOOR)
    before, *_ = cp1.plan("bring this to room 2A-208", (4.0, 11.5, "2"))
    assert pid not in m1.experience().records                 # not shared yet
    sync(ledger, m0)
    sync(ledger, m1)
    after, *_ = cp1.plan("bring this to room 2A-208", (4.0, 11.5, "2"))
    assert pid in before.plan.passages and pid not in after.plan.passages
    m1.on_fleet_state(ledger.records(), [pid])                 # the building says closed
    assert pid in cp1.standing_infeasible()


def test_the_fleet_experiment_meets_a_locked_door_once_when_sharing(tmp_path, capsys):
    import json
    from osmag_copilot.cli import main
    rc = main(["experiment", "--map", str(ROOT / "maps" / "demo_building.osm"), "--cases",
               str(ROOT / "config" / "cases" / "demo_fleet.yaml"), "--fleet", "2",
               "--trials", "4", "--processes", "1", "--out", str(tmp_path), "--json"])
    doc = json.loads(capsys.readouterr().out)
    assert rc == 0
    cfg = doc["cases"]["demo_fleet"]["configs"]
    assert cfg["fleet_shared"]["door_failures"] == 1          # robot1 never tries it
    assert cfg["fleet_alone"]["door_failures"] == 2           # each robot once
    assert cfg["fleet_shared"]["failures"] == cfg["fleet_alone"]["failures"] == 0
    assert "| demo_fleet |" in (tmp_path / "report.md").read_text()
