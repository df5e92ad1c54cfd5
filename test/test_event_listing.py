"""An event past its end is never listed: the monitor prunes on read (list_events asks
``events_json``; the diagnostics count ``events``), and the pruning is saved."""
import json
from datetime import datetime, timedelta

from osmag_copilot.copilot.builder import build_monitor
from osmag_copilot.copilot.clock import ScriptedClock
from osmag_copilot.copilot.messages import parse_message
from osmag_copilot.copilot.settings import Settings

NOW = datetime(2025, 3, 3, 9)
KITCHEN = "The kitchen is closed from 9:00 to 10:00 today."
CORRIDOR = "The B sector main corridor on the first floor is closed today."


def test_an_expired_event_is_not_listed(demo_map, tmp_path):
    clock = ScriptedClock(NOW)
    path = tmp_path / "events.json"
    mon = build_monitor(demo_map, Settings(events_file=str(path), experience_file=""),
                        clock=clock)
    mon.receive(parse_message("k", KITCHEN))
    mon.receive(parse_message("c", CORRIDOR))
    clock.set(NOW + timedelta(minutes=30))
    assert {e["name"] for e in mon.events_json(100)} == {"k", "c"}
    clock.set(NOW + timedelta(hours=1, minutes=30))     # the kitchen's window has passed
    listed = mon.events_json(100)
    assert [e["name"] for e in listed] == ["c"]
    assert all(datetime.fromisoformat(e["end"]) >= clock.now() for e in listed)
    assert set(mon.events) == {"c"}
    saved = json.loads(path.read_text(encoding="utf-8"))
    assert [e["name"] for e in saved["events"]] == ["c"]


def test_an_event_at_its_last_moment_is_still_listed(demo_map):
    clock = ScriptedClock(NOW)
    mon = build_monitor(demo_map, Settings(events_file="", experience_file=""), clock=clock)
    mon.receive(parse_message("k", KITCHEN))
    end = datetime.fromisoformat(mon.events_json()[0]["end"])
    clock.set(end)
    assert [e["name"] for e in mon.events_json()] == ["k"]
    clock.set(end + timedelta(seconds=1))
    assert mon.events_json() == [] and mon.events == {}
