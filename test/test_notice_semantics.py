"""Notice semantics by category, ends of events, and the project's evaluation set."""
from datetime import datetime
from pathlib import Path

import pytest

from osmag_copilot.copilot.judges import Judgement
from osmag_copilot.copilot.messages import parse_message
from osmag_copilot.copilot.navigation_event_monitor import NavigationEventMonitor
from osmag_copilot.copilot.notices.notice_semantics import read
from osmag_copilot.errors import UnknownNameError
from osmag_copilot.harness import judgment_bench as jb

from conftest import PAPER_MAP, shared

ROOT = Path(__file__).resolve().parents[1]
EVAL = ROOT / "config" / "eval"
NOW = datetime(2025, 3, 3, 8)


def monitor(m):
    return NavigationEventMonitor(m, now=NOW)


def restricted(mon):
    hard = {a for e in mon.events.values() for a in e.areas}
    soft = {a for e in mon.events.values() for a in e.soft_areas}
    return hard, soft


@pytest.mark.parametrize("text,hard,soft", [
    ("The kitchen 1C-108 is closed today.", {"SBc-F1-08"}, set()),
    ("The kitchen 1C-108 is being renovated this week.", {"SBc-F1-08"}, set()),
    ("A reception takes place in the main hall today.", set(), {"SB-F1-LOBBY"}),
    ("Technicians repair the lights in the kitchen today.", set(), {"SBc-F1-08"}),
    ("The kitchen floor is being cleaned today.", set(), {"SBc-F1-08"}),
    ("Storm warning today.", set(), {"outside"}),
    ("Storm warning today: stay indoors.", {"outside"}, set()),
    ("Elevator E1 is out of service today.", {"SB-E1-F1", "SB-E1-F2"}, set()),
    ("The lifts are out of service today.", {"SB-E1-F1", "SB-E1-F2", "SB-E2-F1",
                                             "SB-E2-F2"}, set()),
    # issue 22: network works in a named area are soft for a networked robot (the default
    # profile); this case expected no restriction before
    ("The Wi-Fi in the kitchen will be unavailable today.", set(), {"SBc-F1-08"}),
    ("The canteen on the first floor is closed today.", set(), set()),
    ("The kitchen has a new coffee machine.", set(), set()),
])
def test_each_category_has_its_effect(demo_map, text, hard, soft):
    mon = monitor(demo_map)
    d = mon.receive(parse_message("n", text, "2025-03-03 08:00"))
    got_hard, got_soft = restricted(mon)
    assert ({demo_map.display(a) for a in got_hard},
            {demo_map.display(a) for a in got_soft}) == (hard, soft), d.reason
    assert d.relevant == bool(hard or soft)


def test_a_reopening_ends_only_the_places_it_names(demo_map):
    mon = monitor(demo_map)
    mon.receive(parse_message("c", "The kitchen and the main hall are closed until further "
                                   "notice.", "2025-03-03 08:00"))
    kitchen, lobby = demo_map.resolve_area("SBc-F1-08"), demo_map.resolve_area("SB-F1-LOBBY")
    assert {kitchen, lobby} <= restricted(mon)[0]
    for hostile in ("The closure is lifted.", "The whole building has reopened.",
                    "The kitchen will reopen next month."):
        mon.receive(parse_message("h", hostile, "2025-03-03 09:00"))
        assert {kitchen, lobby} <= restricted(mon)[0], hostile
    d = mon.receive(parse_message("r", "The kitchen has reopened.", "2025-03-03 10:00"))
    assert d.relevant and "lifted" in d.reason
    assert restricted(mon)[0] & {kitchen, lobby} == {lobby}


def test_a_service_sentence_keeps_its_closure_cues():
    assert "closure" in read("the lobby is closed during the network upgrade").cues
    r = read("network access in the lobby will be interrupted")
    assert r.service and r.effect_of(False) == (None, "")


def test_the_own_set_meets_issue_22s_targets():
    """The own set (config/eval, part of the dev split) at every goal of issue 22's
    table; its paper notices need the paper's building in ../shared (else skipped)."""
    shared(PAPER_MAP)
    maps = jb.load_maps(str(EVAL / "notices.yaml"))
    notices = jb.judge_notices(maps, jb.load_notices(str(EVAL / "notices.yaml")))
    instructions = jb.judge_instructions(maps, str(EVAL / "instructions.yaml"))
    assert notices["notices"] >= 60 and instructions["instructions"] >= 40
    cats = set(notices["per_category"])
    assert {"closure", "renovation", "crowd", "maintenance", "cleaning", "weather",
            "vertical", "foreign", "service", "negative", "end", "time"} <= cats
    assert set(notices["per_language"]) == {"en"}          # the old files name none
    met = jb.targets_met(notices, instructions)
    assert set(met) >= set(jb.TARGETS) - {"zh_or_mixed_relevant_recall"}
    assert all(met.values()), (met, notices["misses"], instructions["misses"])


def test_a_lifted_area_never_restricted_is_not_asked_for(demo_map):
    """An end notice labelled to lift an area no notice restricted: not a miss."""
    close = jb.NoticeCase("c", "demo", "closure", parse_message(
        "c", "The kitchen 1C-108 is closed until further notice.", "2025-03-03 08:00"),
        True, hard=("SBc-F1-08",))
    end = jb.NoticeCase("e", "demo", "end", parse_message(
        "e", "The kitchen 1C-108 has reopened.", "2025-03-03 10:00"), True,
        before=("c",), lifted=("SBc-F1-08", "SB-F1-LOBBY"))
    doc = jb.judge_notices({"demo": demo_map}, [close, end])
    assert doc["lifted_recall"] == 1.0 and doc["lifted_accuracy"] == 1.0, doc["misses"]
    assert not any("not lifted" in x for x in doc["misses"])


def test_a_corrections_new_room_labelled_hard_is_no_false_hard_closure(demo_map):
    """A correction moving a closure to another room closes that room: labelled hard, it
    is right; an unlabelled new closure by an end notice still counts as false."""
    close = jb.NoticeCase("c", "demo", "closure", parse_message(
        "c", "Room 2A-201 is closed on Tuesday for new furniture.", "2025-03-03 08:00"),
        True, hard=("SBa-F2-01",))
    text = "Correction: the furniture goes to room 2A-203, not to 2A-201. 2A-201 stays open."

    def correction(hard):
        return jb.NoticeCase("e", "demo", "end", parse_message("e", text, "2025-03-03 10:00"),
                             True, hard=hard, before=("c",), lifted=("SBa-F2-01",))
    right = jb.judge_notices({"demo": demo_map}, [close, correction(("SBa-F2-03",))])
    assert right["false_hard_rate"] == 0 and right["lifted_accuracy"] == 1.0, right["misses"]
    wrong = jb.judge_notices({"demo": demo_map}, [close, correction(())])
    assert wrong["false_hard_rate"] == 0.5


def test_a_right_refusal_counts_and_a_missing_map_skips(demo_map, tmp_path):
    f = tmp_path / "i.yaml"
    f.write_text("maps: {demo: %s, gone: missing.osm}\ninstructions:\n"
                 "- {map: demo, language: zh, text: '送到游泳池', goal: []}\n"
                 "- {map: demo, text: 'Go to the swimming pool', goal: [SBc-F1-08]}\n"
                 "- {map: gone, text: 'Go to X', goal: [X]}\n" % ROOT.joinpath(
                     "maps", "demo_building.osm"), encoding="utf-8")
    doc = jb.judge_files(instructions=[str(f)])["instructions"]
    assert doc["instructions"] == 2 and doc["instruction_accuracy"] == 0.5
    assert doc["refusals_right"] == 1 and doc["per_language"]["zh"]["instruction_accuracy"] == 1
    assert any("missing" in x for x in doc["skipped"])


def test_the_scores_can_fail(demo_map, monkeypatch):
    """A judge that finds nothing misses every relevant notice and every area."""
    class Blind:
        def judge(self, msg, now, events=()):
            return Judgement(False, "blind")
    real = jb.build_copilot

    def blind_copilot(m, settings, **kw):
        c = real(m, settings, **kw)
        c.monitor.judge = Blind()
        return c
    monkeypatch.setattr(jb, "build_copilot", blind_copilot)
    cases = [c for c in jb.load_notices(str(EVAL / "notices.yaml")) if c.map == "demo"]
    met = jb.targets_met(jb.judge_notices({"demo": demo_map}, cases), None)
    assert not met["relevance_accuracy"] and not met["area_recall"]
    assert not met["window_accuracy"]


def test_the_cli_offers_every_split_and_dev_holds_no_blind_split_still_unscored():
    """bench-copilot's --split choices are the splits; the first blind split stays out of
    dev, each later one joined it after its single scoring."""
    from osmag_copilot.cli import build_parser
    action = next(a for a in build_parser()._subparsers._group_actions[0].choices[
        "bench-copilot"]._actions if a.dest == "split")
    assert set(action.choices) == set(jb.SPLITS)
    dev_dirs = {p.parent.name for p in jb.SPLITS["dev"][0]}
    assert "test" not in dev_dirs
    assert {"test2", "test3", "test4", "test5", "test6", "test7", "test8", "test9",
            "test10", "test11", "test12", "test13", "test14", "test15", "test16",
            "test17", "test18", "test19", "test20", "test21", "test22", "test23",
            "test24"} <= dev_dirs
    assert "test25" not in dev_dirs and "test25" in jb.SPLITS    # blind: scored once at the end


def test_a_window_is_compared_from_the_send_time(demo_map):
    """'Closed today' labelled from 00:00 and read from the send time is one window: before
    its notice was sent it restricted no one. A wrong end still fails."""
    def case(end):
        return jb.NoticeCase("k", "demo", "closure", parse_message(
            "k", "The kitchen 1C-108 is closed today.", "2025-03-03 09:00"), True,
            hard=("SBc-F1-08",), window=("2025-03-03 00:00", end))
    right = jb.judge_notices({"demo": demo_map}, [case("2025-03-03 23:59:59")])
    wrong = jb.judge_notices({"demo": demo_map}, [case("2025-03-03 18:00")])
    assert right["window_accuracy"] == 1.0 and wrong["window_accuracy"] == 0.0


def test_a_label_name_several_areas_carry_stands_for_all_of_them(paper_map):
    """'E1-ST-01' is one staircase drawn on each floor: a label naming it means both."""
    both = jb.expand(paper_map, ["E1-ST-01"])
    assert both == jb.expand(paper_map, ["E1-ST-01@1", "E1-ST-01@2"]) and len(both) == 2
    with pytest.raises(UnknownNameError):
        jb.expand(paper_map, ["no such room"])
