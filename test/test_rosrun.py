"""The README's `rosrun` lines work in the workspace `make build` makes: each finds one
executable (the workspace is not inside the package's source folder) and starts its node."""
import os
import re
import shlex
import socket
import subprocess
import time

import pytest

from conftest import DEMO_MAP, NOT_SOURCED, ROOT, ros_package_dir


PACKAGE = ros_package_dir()
pytestmark = pytest.mark.skipif(PACKAGE is None, reason=NOT_SOURCED)


def readme_rosrun_lines():
    lines = re.findall(r"^(rosrun osmag_copilot [^\n#]+)", (ROOT / "README.md").read_text(),
                       re.MULTILINE)
    assert lines, "README.md has no rosrun line"
    return [line.strip() for line in lines]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _signal(proc, sig: int) -> None:
    try:
        os.killpg(proc.pid, sig)
    except ProcessLookupError:
        pass


@pytest.fixture(scope="module")
def master(tmp_path_factory):
    home = tmp_path_factory.mktemp("ros")
    env = dict(os.environ, ROS_HOSTNAME="localhost", ROS_HOME=str(home),
               ROS_MASTER_URI=f"http://127.0.0.1:{_free_port()}")
    port = env["ROS_MASTER_URI"].rsplit(":", 1)[1]
    proc = subprocess.Popen(["roscore", "-p", port], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.monotonic() + 30
    while subprocess.run(["rosnode", "list"], env=env, capture_output=True,
                         check=False).returncode != 0:
        assert time.monotonic() < deadline, "roscore did not come up"
        time.sleep(0.5)
    yield env
    os.killpg(proc.pid, 15)
    proc.wait(10)


def test_no_workspace_inside_the_package_folder():
    pkg = PACKAGE.resolve()
    inside = [p for p in pkg.rglob("devel") if (p / "setup.bash").exists()]
    assert not inside, f"a catkin workspace inside the package folder: {inside}"


@pytest.mark.parametrize("line", readme_rosrun_lines())
def test_readme_rosrun_line_starts_its_node(line, master, tmp_path):
    args = [re.sub(r"^_map:=.*", f"_map:={DEMO_MAP}", a) for a in shlex.split(line)]
    env = dict(master, HOME=str(tmp_path), OSMAG_COPILOT_CACHE=str(tmp_path / "cache"))
    proc = subprocess.Popen(args, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL, text=True, start_new_session=True)
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and proc.poll() is None:
            nodes = set(subprocess.run(["rosnode", "list"], env=env, capture_output=True,
                                       text=True, check=False).stdout.split()) - {"/rosout"}
            if nodes:
                break
            time.sleep(0.5)
        assert proc.poll() is None, f"{line!r} ended: {proc.communicate()[0][-2000:]}"
        assert nodes, f"{line!r}: its node never registered with the master"
    finally:
        _signal(proc, 2)
        try:
            out = proc.communicate(timeout=20)[0]
        except subprocess.TimeoutExpired:
            _signal(proc, 9)
            out = proc.communicate()[0]
    assert "non-unique" not in out and "loop detected" not in out, out[-2000:]
