"""Every launch file parses and starts the nodes it says (roslaunch --nodes, no master)."""
import shutil
import subprocess

import pytest

from conftest import ROOT

EXPECTED = {"sim.launch": {"/osmag_map_server", "/stage_sim"},
            "sim_two_robots.launch": {"/copilot/osmag_map_server",
                                      "/baseline/osmag_map_server", "/stage_sim"},
            "copilot_sim.launch": {"/osmag_map_server", "/stage_sim", "/copilot"},
            "baseline_sim.launch": {"/copilot/osmag_map_server", "/baseline/osmag_map_server",
                                    "/stage_sim", "/copilot"},
            "demo.launch": {"/osmag_map_server", "/stage_sim", "/copilot", "/copilot_demo"},
            # fleet_robots starts stage_sim, the map servers and copilots of the world file
            "fleet_sim.launch": {"/fleet", "/fleet_robots"}}


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_launch_file_lists_its_nodes(name):
    rospkg = pytest.importorskip("rospkg")
    try:
        rospkg.RosPack().get_path("osmag_copilot")
    except rospkg.ResourceNotFound:
        pytest.skip("needs the built workspace sourced (make test does)")
    assert shutil.which("roslaunch"), "roslaunch is not installed"
    out = subprocess.run(["roslaunch", "--nodes", str(ROOT / "launch" / name)],
                         capture_output=True, text=True, timeout=60, check=False)
    assert out.returncode == 0, out.stderr
    assert set(out.stdout.split()) == EXPECTED[name]


def test_every_launch_file_is_covered():
    assert {p.name for p in (ROOT / "launch").glob("*.launch")} == set(EXPECTED)
