#!/usr/bin/python3
"""A node script checks its name before it imports the node (node_start.run): a refusal
does not wait for seconds of imports, and an interrupt while importing is one line."""
import sys

import pytest

pytest.importorskip("rosgraph")

from osmag_copilot.ros import node_start  # noqa: E402


def test_a_taken_name_refuses_before_the_node_module_is_imported(monkeypatch, capsys):
    monkeypatch.setattr(node_start, "running_node", lambda name: "http://localhost:1/")
    # a module that cannot be imported: reaching the import would raise
    assert node_start.run("copilot", "osmag_copilot.ros._no_such_node") == 1
    err = capsys.readouterr().err
    assert "copilot: a node named /copilot is already running on this master" in err
    assert "http://localhost:1/" in err


def test_an_interrupt_while_importing_is_one_line(monkeypatch, tmp_path, capsys):
    (tmp_path / "slow_node_probe.py").write_text("raise KeyboardInterrupt\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setattr(node_start, "running_node", lambda name: None)
    assert node_start.run("stage_sim", "slow_node_probe") == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "stage_sim: stopped while starting" in err


def test_a_free_name_runs_the_module_main(monkeypatch, tmp_path):
    (tmp_path / "main_probe.py").write_text("def main():\n    return 7\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setattr(node_start, "running_node", lambda name: None)
    assert node_start.run("probe", "main_probe") == 7
    sys.modules.pop("main_probe", None)
