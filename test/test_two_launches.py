"""Two `copilot_sim.launch` on one master: the second one's nodes refuse to replace the
running ones (one fatal line each, the launch ends; a node the ending launch stops
before its check says so in one line), the first goes on; and a node that
is replaced all the same ends in one clear line, without a traceback."""
import os
import re
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest


from conftest import NOT_SOURCED, ros_package_dir

pytestmark = pytest.mark.skipif(ros_package_dir() is None, reason=NOT_SOURCED)

NODES = ("/osmag_map_server", "/stage_sim", "/copilot")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _stop(proc) -> str:
    if proc.poll() is None:
        os.killpg(proc.pid, 2)
    try:
        return proc.communicate(timeout=30)[0]
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, 9)
        return proc.communicate()[0]


def _wait(predicate, timeout: float, what: str) -> None:
    deadline = time.monotonic() + timeout
    while not predicate():
        assert time.monotonic() < deadline, f"timed out waiting for {what}"
        time.sleep(0.5)


@pytest.fixture
def env(tmp_path):
    port = _free_port()
    env = dict(os.environ, ROS_HOSTNAME="localhost", ROS_MASTER_URI=f"http://127.0.0.1:{port}",
               ROS_HOME=str(tmp_path / "ros"), HOME=str(tmp_path / "home"),
               OSMAG_COPILOT_CACHE=str(tmp_path / "cache"), PYTHONUNBUFFERED="1")
    core = subprocess.Popen(["roscore", "-p", str(port)], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    _wait(lambda: _nodes(env) is not None, 30, "roscore")
    yield env
    _stop(core)


def _nodes(env):
    out = subprocess.run(["rosnode", "list"], env=env, capture_output=True, text=True,
                         check=False)
    return set(out.stdout.split()) if out.returncode == 0 else None


def _launch(env, log: Path):
    return subprocess.Popen(["roslaunch", "osmag_copilot", "copilot_sim.launch",
                             "speedup:=max"], env=env, stdout=log.open("w"),
                            stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                            start_new_session=True)


def _pid(env, node: str) -> str:
    out = subprocess.run(["rosnode", "info", "-q", node], env=env, capture_output=True,
                         text=True, check=False).stdout
    return next((line.split()[-1] for line in out.splitlines() if line.startswith("Pid:")),
                "")


def _ready(env, log: Path) -> None:
    """The launch's simulator has its map and its copilot plans."""
    _wait(lambda: "static map of level" in log.read_text(), 120, "stage_sim to take its map")

    def plans() -> bool:
        out = subprocess.run(["rosservice", "call", "/copilot/plan",
                              "{instruction: 'bring this to Lena Hoffmann', goal_area: ''}"],
                             env=env, capture_output=True, text=True, timeout=60, check=False)
        return "success: True" in out.stdout
    _wait(plans, 180, "the copilot to plan")


def test_a_second_launch_refuses_and_the_first_goes_on(env, tmp_path):
    first = _launch(env, tmp_path / "first.log")
    second = None
    try:
        _ready(env, tmp_path / "first.log")
        pids = {n: _pid(env, n) for n in NODES}
        second = _launch(env, tmp_path / "second.log")
        second.wait(90)                           # it ends: its required stage_sim refused
        out = (tmp_path / "second.log").read_text()
        refused = {n for n in NODES if f"a node named {n} is already running" in out}
        assert "/stage_sim" in refused, out            # the required node refused: the end
        for node in set(NODES) - refused:              # ended by the launch before its check
            assert f"{node[1:]}: stopped while starting" in out, out
        assert "Traceback" not in out, out
        assert first.poll() is None, (tmp_path / "first.log").read_text()[-3000:]
        assert {n: _pid(env, n) for n in NODES} == pids        # the very same processes
        ping = subprocess.run(["rostopic", "echo", "-n", "1", "/clock"], env=env,
                              capture_output=True, text=True, timeout=30, check=False)
        assert "secs" in ping.stdout, ping.stderr
    finally:
        first_out = _stop(first) if first.poll() is None else ""
        if second is not None:
            _stop(second)
    assert "Traceback" not in (tmp_path / "first.log").read_text() + (first_out or "")


def test_a_replaced_stage_sim_ends_in_one_line(env, tmp_path):
    first = _launch(env, tmp_path / "first.log")
    try:
        _ready(env, tmp_path / "first.log")
        subprocess.run([sys.executable, "-c", "import rospy, time\n"
                        "rospy.init_node('stage_sim')\ntime.sleep(3)"], env=env, timeout=60,
                       check=True, capture_output=True)
        first.wait(60)                       # stage_sim is required: the launch ends
    finally:
        _stop(first)
    out = (tmp_path / "first.log").read_text()
    assert "Traceback" not in out, out[-4000:]
    assert out.count("another node took the name /stage_sim on this master") == 1, out[-4000:]
    assert "publish() to a closed topic" not in out
    assert re.search(r"\[stage_sim-\d+\] has died!\s*process has finished cleanly", out), \
        out[-4000:]                                   # exit code 0, not 1
