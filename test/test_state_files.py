"""State files belong to their map, and names survive restarts (issue 20).

A file made on another map is set aside beside itself (both map hashes named, the data
still on disk), never applied; the same map's file is restored; an older file without a
hash is applied only when this map has every id it names. After a restart a new event
never takes a restored event's name, and the fleet's notice count goes on."""
import json
from datetime import datetime

import pytest

from conftest import DEMO_MAP
from osmag_copilot import parse
from osmag_copilot.copilot.builder import build_monitor
from osmag_copilot.copilot.clock import ScriptedClock
from osmag_copilot.copilot.memory.event_book import EventBook
from osmag_copilot.copilot.memory.experience import Experience
from osmag_copilot.copilot.memory.experience_store import ExperienceStore
from osmag_copilot.copilot.memory.fleet import FleetLedger, FleetMember, NoticeLedger
from osmag_copilot.copilot.memory.json_file import MAP_KEY, short
from osmag_copilot.copilot.messages import parse_message
from osmag_copilot.copilot.settings import Settings

NOW = datetime(2030, 1, 7, 9)
KITCHEN = "The kitchen 1C-108 is closed today."
CORRIDOR = "The B sector main corridor on the first floor is closed today."
DOOR = "SBa-F2-08_to_SBa-F2-COR"


@pytest.fixture(scope="module")
def other_map():
    """Another map: the demo building's text with one more comment (same ids, new hash)."""
    return parse(DEMO_MAP.read_bytes() + b"\n<!-- another building -->\n", "other.osm")


def monitor(osm_map, path, **settings):
    return build_monitor(osm_map, Settings(events_file=str(path), experience_file="",
                                           **settings), clock=ScriptedClock(NOW))


def asides(path):
    return sorted(p.name for p in path.parent.iterdir()
                  if p.name.startswith(path.name + ".") and not p.name.endswith(".lock"))


def test_the_maps_differ(demo_map, other_map):
    assert demo_map.content_hash and other_map.content_hash != demo_map.content_hash
    assert set(other_map.areas) == set(demo_map.areas)     # ids alone cannot tell them


def test_events_are_restored_on_their_own_map(tmp_path, demo_map):
    path = tmp_path / "events.json"
    monitor(demo_map, path).receive(parse_message("n1:office", KITCHEN))
    assert json.loads(path.read_text())[MAP_KEY] == demo_map.content_hash
    again = monitor(demo_map, path)
    assert list(again.events) == ["n1:office"]
    r = again.restored()
    assert r.warning == "" and r.count == 1
    assert r.line().startswith(f"1 events restored from {path}: n1:office until 2030-01-07")


def test_events_of_another_map_are_set_aside_not_applied(tmp_path, demo_map, other_map):
    path = tmp_path / "events.json"
    monitor(demo_map, path).receive(parse_message("n1:office", KITCHEN))
    before = path.read_text()
    elsewhere = monitor(other_map, path)
    assert elsewhere.events == {}                                  # not applied
    r = elsewhere.restored()
    assert short(demo_map.content_hash) in r.warning            # both maps named
    assert short(other_map.content_hash) in r.warning
    aside = path.with_name(f"events.json.map-{short(demo_map.content_hash)}")
    assert str(aside) in r.warning and not path.exists()
    assert aside.read_text() == before                          # every byte still there
    # the other map's events go to a new file; a second foreign file never overwrites
    elsewhere.receive(parse_message("n1:office", CORRIDOR))
    assert json.loads(path.read_text())[MAP_KEY] == other_map.content_hash
    assert monitor(demo_map, path).events == {}
    assert set(asides(path)) == {aside.name,
                                 f"events.json.map-{short(other_map.content_hash)}"}


def test_an_unstamped_events_file_is_applied_only_when_this_map_has_its_areas(
        tmp_path, demo_map):
    path = tmp_path / "events.json"
    monitor(demo_map, path).receive(parse_message("n1:office", KITCHEN))
    doc = json.loads(path.read_text())
    del doc[MAP_KEY]                                              # an older file
    path.write_text(json.dumps(doc))
    assert list(monitor(demo_map, path).events) == ["n1:office"]   # every id is here
    doc["events"][0]["areas"].append("-188424")                   # the paper's building
    path.write_text(json.dumps(doc))
    mon = monitor(demo_map, path)
    assert mon.events == {}
    assert "-188424" in mon.restored().warning and "no map hash" in mon.restored().warning
    assert json.loads((tmp_path / "events.json.map-unknown").read_text()) == doc


def test_clear_events_sets_the_file_aside(tmp_path, demo_map):
    path = tmp_path / "events.json"
    monitor(demo_map, path).receive(parse_message("n1:office", KITCHEN))
    before = path.read_text()
    mon = monitor(demo_map, path, clear_events=True)
    assert mon.events == {} and not path.exists()
    r = mon.restored()
    assert r.cleared and "cleared at start" in r.line() and "n1:office" not in r.line()
    (aside,) = asides(path)
    assert aside.startswith("events.json.cleared-") and r.cleared.endswith(aside)
    assert (tmp_path / aside).read_text() == before
    assert monitor(demo_map, path).events == {}                   # cleared stays cleared
    live = monitor(demo_map, path)
    live.receive(parse_message("n1:office", KITCHEN))
    assert live.clear_events() == str(path) + "." + asides(path)[-1].split(".", 2)[2]
    assert live.events == {} and len(asides(path)) == 2


def test_experience_of_another_map_is_set_aside(tmp_path, demo_map, other_map):
    path = tmp_path / "experience.json"
    pid = demo_map.resolve_passage(DOOR)
    ExperienceStore(str(path), demo_map).record(pid, False, NOW, "locked")
    same = ExperienceStore(str(path), demo_map)
    assert same.restored.count == 1 and same.restored.warning == ""
    assert same.restored.line().startswith(f"1 experience records restored from {path}: ")
    assert same.experience().records[pid][0].success is False
    assert Experience.load(str(path)).records[pid]                # the CLI's reader
    before = path.read_text()
    other = ExperienceStore(str(path), other_map)
    assert other.experience().records == {} and other.restored.count == 0
    assert short(demo_map.content_hash) in other.restored.warning
    assert short(other_map.content_hash) in other.restored.warning
    aside = path.with_name(f"experience.json.map-{short(demo_map.content_hash)}")
    assert aside.read_text() == before


def test_an_unstamped_experience_file_naming_unknown_passages_is_set_aside(
        tmp_path, demo_map):
    path = tmp_path / "experience.json"
    entry = [{"time": NOW.isoformat(), "success": False, "note": ""}]
    path.write_text(json.dumps({demo_map.resolve_passage(DOOR): entry}))
    assert ExperienceStore(str(path), demo_map).restored.count == 1     # ids all here
    path.write_text(json.dumps({"-188500": entry}))
    store = ExperienceStore(str(path), demo_map)
    assert store.experience().records == {} and "-188500" in store.restored.warning
    assert (tmp_path / "experience.json.map-unknown").exists()


def test_the_fleets_files_of_another_map_are_set_aside(tmp_path, demo_map, other_map):
    pid = demo_map.resolve_passage(DOOR)
    member = FleetMember("robot0", str(tmp_path / "outbox.json"), demo_map)
    member.record(pid, False, NOW, "locked")
    ledger = FleetLedger(str(tmp_path / "fleet.json"), demo_map)
    ledger.add(member.unsent())
    notices = NoticeLedger(str(tmp_path / "notices.json"), demo_map)
    assert notices.first_time("k1")
    # the same map: all restored
    assert FleetLedger(str(tmp_path / "fleet.json"), demo_map).restored.count == 1
    assert FleetMember("robot0", str(tmp_path / "outbox.json"), demo_map).unsent()
    assert not NoticeLedger(str(tmp_path / "notices.json"), demo_map).first_time("k1")
    # another map: nothing applied, every file kept aside
    ledger2 = FleetLedger(str(tmp_path / "fleet.json"), other_map)
    member2 = FleetMember("robot0", str(tmp_path / "outbox.json"), other_map)
    notices2 = NoticeLedger(str(tmp_path / "notices.json"), other_map)
    assert ledger2.records() == [] and member2.unsent() == [] and notices2.count == 0
    assert notices2.first_time("k1")                    # judged again on this map
    for r in (ledger2.restored, member2.restored, notices2.restored):
        assert short(demo_map.content_hash) in r.warning
        assert short(other_map.content_hash) in r.warning
    tag = short(demo_map.content_hash)
    for name in ("fleet.json", "outbox.json", "notices.json"):
        assert (tmp_path / f"{name}.map-{tag}").stat().st_size > 0


def test_a_restarted_node_never_gives_a_new_event_a_restored_events_name(
        tmp_path, demo_map):
    """Issue 20 (b): the fleet named a new notice f1:office after a restart; the restored
    kitchen closure of that name vanished and plans went through the kitchen."""
    path = tmp_path / "events.json"
    monitor(demo_map, path).receive(parse_message("f1:office", KITCHEN))
    kitchen = set(monitor(demo_map, path).events["f1:office"].areas)
    again = monitor(demo_map, path)                                # the restart
    assert again.book.last_serial("f") == 1                        # numbering goes on
    again.receive(parse_message("f1:office", CORRIDOR))            # the counter reset
    assert len(again.events) == 2
    assert kitchen in [set(e.areas) for e in again.events.values()]
    assert sorted(again.events) == ["f1:office", "f1:office#2"]
    restarted = monitor(demo_map, path)
    assert len(restarted.events) == 2                              # both on disk
    hard = {a for e in restarted.active() for a in e.areas}
    assert kitchen <= hard


def test_last_serial_reads_names_and_merged_sources(tmp_path, demo_map):
    path = tmp_path / "events.json"
    mon = monitor(demo_map, path)
    mon.receive(parse_message("n2:office", KITCHEN))
    mon.receive(parse_message("n7:office", KITCHEN))               # merged into n2
    mon.receive(parse_message("weather", "time update"))
    assert list(mon.events) == ["n2:office"] and mon.book.last_serial("n") == 7
    assert mon.book.last_serial("f") == 0
    # a repeat is not written: the file's numbering is lower, and never of a held name
    assert EventBook(str(path), osm_map=demo_map).last_serial("n") == 2


def test_the_fleets_notice_count_goes_on_after_a_restart(tmp_path, demo_map):
    path = str(tmp_path / "notices.json")
    ledger = NoticeLedger(path, demo_map)
    assert ledger.first_time("a") and ledger.first_time("b") and not ledger.first_time("a")
    again = NoticeLedger(path, demo_map)
    assert again.count == 2 and "2 judged" in again.restored.line()
    assert again.first_time("c") and again.count == 3
    assert again.clear().startswith(path + ".cleared-")
    assert again.first_time("a") and again.count == 4        # judged again, count goes on
    assert NoticeLedger(path, demo_map).count == 4
