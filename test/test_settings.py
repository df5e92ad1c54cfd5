"""Settings and the one builder: defaults from one source, values checked, every number
reaching the module that uses it."""
from dataclasses import replace
from pathlib import Path

import pytest
import yaml

from osmag_copilot import parse
from osmag_copilot.copilot.builder import build_copilot, build_planner, floor_height
from osmag_copilot.copilot.llm.llm_copilot import prompts_dir
from osmag_copilot.copilot.settings import Settings, SettingsError, defaults_of
from osmag_copilot.map.elevation import tagged_floor_height
from osmag_copilot.planning.d_ij import ROBOT_CLEARANCE
from osmag_copilot.sim import parse_world

ROOT = Path(__file__).resolve().parents[1]


def test_copilot_yaml_documents_every_default():
    doc = yaml.safe_load((ROOT / "config" / "copilot.yaml").read_text(encoding="utf-8"))
    expected = defaults_of(Settings)
    try:
        from osmag_copilot.ros.executor import NodeSettings
    except ImportError:                       # without the built messages: the core only
        doc = {k: v for k, v in doc.items() if k in expected}
    else:
        expected.update(defaults_of(NodeSettings))
    assert doc == expected


def test_values_are_typed_and_in_range():
    s = Settings.from_mapping({"floor_height": "3.5", "max_replans": 3.0, "stairs_ok": "true"})
    assert s.floor_height == 3.5 and s.max_replans == 3 and s.stairs_ok is True
    for bad, match in [({"floor_height": -5}, "floor_height must be > 0"),
                       ({"elevator_penalty": -100}, "elevator_penalty must be >= 0"),
                       ({"d_soft": float("nan")}, "finite"),
                       ({"clearance": "wide"}, "must be a number"),
                       ({"max_replans": 2.5}, "whole number"),
                       ({"use_monitor": "maybe"}, "true or false"),
                       ({"no_such_setting": 1}, "unknown settings")]:
        with pytest.raises(SettingsError, match=match):
            Settings.from_mapping(bad)


def test_from_params_reads_every_name_with_its_default():
    asked = {}

    def get(name, default):
        asked[name] = default
        return 4.5 if name == "floor_height" else default
    s = Settings.from_params(get)
    assert asked == defaults_of(Settings) and s.floor_height == 4.5


def _untagged(demo_map_path):
    text = Path(demo_map_path).read_text(encoding="utf-8")
    return parse(text.replace('k="height"', 'k="ceiling"'))


def test_floor_height_comes_from_the_map_tags_else_the_setting(demo_map):
    assert tagged_floor_height(demo_map) == pytest.approx(3.0)
    s = Settings(floor_height=4.0)
    assert floor_height(demo_map, s) == pytest.approx(3.0)           # the map's own tags
    bare = _untagged(ROOT / "maps" / "demo_building.osm")
    assert tagged_floor_height(bare) is None
    planner = build_planner(bare, s)
    assert planner.graph.config.floor_height == pytest.approx(4.0)   # the setting
    z = {lv: planner.graph.z[i] for i, (_, lv) in enumerate(planner.graph.vertices)}
    assert z["2"] - z["1"] == pytest.approx(4.0)


def test_clearance_reaches_d_ij_and_the_simulated_robot(demo_map):
    assert Settings().clearance == ROBOT_CLEARANCE
    s = Settings(clearance=0.3, experience_file="")
    cp = build_copilot(demo_map, s)
    assert cp.planner.dij_config.clearance == pytest.approx(0.3)
    world = parse_world({"robot": {"start": {"area": "SB-F1-LOBBY"}}}, demo_map, s.clearance)
    assert world.robots[0].radius == pytest.approx(0.3)
    given = parse_world({"robot": {"radius": 0.2, "start": {"area": "SB-F1-LOBBY"}}},
                        demo_map, s.clearance)
    assert given.robots[0].radius == pytest.approx(0.2)              # the world file wins


def test_mission_and_cost_settings_reach_the_copilot(demo_map):
    s = replace(Settings(experience_file=""), approval_rounds=2, d_soft=7.0, stairs_ok=True,
                cost_base=12.0, use_cost_evaluator=False)
    cp = build_copilot(demo_map, s)
    assert cp.config.approval_rounds == 2 and cp.config.d_soft == 7.0
    assert cp.config.no_stairs is False and cp.config.use_cost_evaluator is False
    assert cp.evaluator.params.base == 12.0 and cp.store is None


def test_prompts_found_in_checkout_override_and_install_layout(tmp_path, monkeypatch):
    monkeypatch.delenv("OSMAG_COPILOT_PROMPTS", raising=False)
    assert prompts_dir() == ROOT / "prompts"
    assert prompts_dir(str(tmp_path)) == tmp_path
    monkeypatch.setenv("OSMAG_COPILOT_PROMPTS", str(tmp_path / "env"))
    assert prompts_dir() == tmp_path / "env"


@pytest.mark.parametrize("option", [["--floor-height", "-5"], ["--elevator-penalty", "-100"],
                                    ["--d-soft", "-50"], ["--clearance", "nan"]])
def test_cli_settings_options_are_checked(option, capsys):
    from osmag_copilot.cli import main
    code = main(["plan", str(ROOT / "maps" / "demo_building.osm"), "--from", "SB-F1-LOBBY",
                 "--to", "2C-206", "--json", *option])
    out = capsys.readouterr()
    assert code == 2 and '"exit_code": 2' in out.out
    assert len(out.err.strip().splitlines()) == 1


def test_a_prompts_dir_without_the_prompts_is_refused_or_falls_back(demo_map, tmp_path):
    from datetime import datetime

    from osmag_copilot.copilot.builder import build_llm, build_monitor
    from osmag_copilot.copilot.llm.backend import ChatCompletionsBackend
    from osmag_copilot.copilot.llm.llm_copilot import LLMCopilot
    from osmag_copilot.copilot.messages import parse_message
    s = Settings(llm="openai-compatible:http://127.0.0.1:9/v1:m", prompts_dir=str(tmp_path),
                 experience_file="")
    with pytest.raises(SettingsError, match="lacks passage_cost_evaluator"):
        build_llm(demo_map, s)
    llm = LLMCopilot(ChatCompletionsBackend("http://127.0.0.1:9/v1", "m", None), demo_map,
                     prompts=tmp_path)                   # emptied after the build
    mon = build_monitor(demo_map, s, llm, datetime(2025, 3, 3, 8))
    d = mon.receive(parse_message("n1", "The kitchen is closed today.", "2025-03-03 08:00"))
    assert d.degraded and d.relevant and "cannot read prompt" in d.reason
