"""bench-startup: how long a copilot takes to serve on a map it has never seen.

Both sides start from an empty d_ij cache and are timed once each, from the map file to
the event named, on the wall clock:

- ``offered_s``: what a node does before it offers its services and ``navigate`` (load
  the map, build the monitor and the experience store, start the background build);
- ``ready_s``: until the planner is built (d_ij computed and cached);
- ``sync_offered_s`` (the baseline, the old start-up): the whole copilot built before
  anything is offered, as the node did before it built the planner in the background;
- ``warm_ready_s``: the same start with the cache the cold start left.

``--ros`` (ROS installed, the workspace sourced) also times the real node: a private
roscore on a free loopback port, ``rosrun osmag_copilot copilot_node`` cold and then
warm, watched through the master's XML-RPC API (no rospy here) and the node's log.
"""
from __future__ import annotations

import os
import socket
import subprocess
import tempfile
import time
import xmlrpc.client
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Dict, Iterator, Optional

from ..copilot.builder import build_copilot, build_monitor, build_planner, build_store
from ..copilot.settings import Settings
from ..copilot.mission.startup import Startup
from ..map.loader import load

READY_LINE = "copilot: planner ready"


@contextmanager
def _cache(path: Path) -> Iterator[None]:
    old = os.environ.get("OSMAG_COPILOT_CACHE")
    os.environ["OSMAG_COPILOT_CACHE"] = str(path)
    try:
        yield
    finally:
        if old is None:
            os.environ.pop("OSMAG_COPILOT_CACHE", None)
        else:
            os.environ["OSMAG_COPILOT_CACHE"] = old


def _in_process(map_path: str, settings: Settings) -> Dict[str, float]:
    """Offered and ready times of the background start-up, from the map file on."""
    t0 = time.monotonic()
    m = load(map_path)
    monitor = build_monitor(m, settings)
    store = build_store(m, settings)
    startup = Startup(lambda p: build_copilot(m, settings, monitor=monitor, store=store,
                                              planner=build_planner(m, settings,
                                                                    progress=p)))
    offered = time.monotonic() - t0
    startup.wait(600.0)
    return {"offered_s": offered, "ready_s": time.monotonic() - t0,
            "areas": float(len(m.leaf_ids))}


def _synchronous(map_path: str, settings: Settings) -> float:
    t0 = time.monotonic()
    build_copilot(load(map_path), settings)
    return time.monotonic() - t0


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _master(uri: str, method: str) -> Any:
    """One call of the ROS master's XML-RPC API: its value, or None if it is not up."""
    try:
        code, _msg, value = getattr(xmlrpc.client.ServerProxy(uri), method)("/bench")
    except (OSError, xmlrpc.client.Error):
        return None
    return value if code == 1 else None


def _navigate_offered(master: str) -> bool:
    state = _master(master, "getSystemState")
    return state is not None and any(t.endswith("/navigate/status") for t, _ in state[0])


def _node_start(map_path: str, env: Dict[str, str], timeout: float) -> Dict[str, float]:
    """Wall time from ``rosrun`` to ``navigate`` at the master and to the ready line."""
    t0 = time.monotonic()
    log = tempfile.TemporaryFile(mode="w+")
    node = subprocess.Popen(["rosrun", "osmag_copilot", "copilot_node", f"_map:={map_path}",
                             "_experience_file:=", "_events_file:="], env=env, stdout=log,
                            stderr=subprocess.STDOUT, start_new_session=True)
    out: Dict[str, float] = {}
    try:
        while time.monotonic() - t0 < timeout and node.poll() is None:
            if "offered_s" not in out and _navigate_offered(env["ROS_MASTER_URI"]):
                out["offered_s"] = time.monotonic() - t0
            log.seek(0)
            if READY_LINE in log.read():
                out["ready_s"] = time.monotonic() - t0
                if "offered_s" in out:
                    break
            time.sleep(0.05)
        log.seek(0)
        text = log.read()
        if node.poll() is not None:
            raise RuntimeError(f"copilot_node ended ({node.returncode}): {text[-1500:]}")
    finally:
        _stop(node)
        log.close()
    return out


def _stop(proc: "subprocess.Popen[bytes]") -> None:
    try:
        os.killpg(proc.pid, 2)
    except ProcessLookupError:
        pass
    try:
        proc.wait(30)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, 9)
        proc.wait(10)


def _ros(map_path: str, timeout: float) -> Dict[str, float]:
    with tempfile.TemporaryDirectory() as tmp:
        port = _free_port()
        env = dict(os.environ, ROS_HOSTNAME="localhost", HOME=tmp, ROS_HOME=tmp,
                   ROS_MASTER_URI=f"http://127.0.0.1:{port}",
                   OSMAG_COPILOT_CACHE=str(Path(tmp) / "cache"))
        core = subprocess.Popen(["roscore", "-p", str(port)], env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                start_new_session=True)
        try:
            deadline = time.monotonic() + 30.0
            while not _master_up(env["ROS_MASTER_URI"]):
                if time.monotonic() > deadline:
                    raise RuntimeError("roscore did not come up in 30 s")
                time.sleep(0.2)
            cold = _node_start(map_path, env, timeout)
            warm = _node_start(map_path, env, timeout)
        finally:
            _stop(core)
    doc = {f"node_cold_{k}": v for k, v in cold.items()}
    doc.update({f"node_warm_{k}": v for k, v in warm.items()})
    return doc


def _master_up(uri: str) -> bool:
    return _master(uri, "getPid") is not None


def bench_startup(map_path: str, ros: bool = False,
                  timeout: float = 120.0) -> Dict[str, Optional[float]]:
    """The figures of the module docstring (seconds, wall clock), rounded."""
    settings = Settings(experience_file="", events_file="")
    with tempfile.TemporaryDirectory() as tmp:
        with _cache(Path(tmp) / "a"):
            doc: Dict[str, float] = _in_process(map_path, settings)
            warm = _in_process(map_path, settings)
        with _cache(Path(tmp) / "b"):
            doc["sync_offered_s"] = _synchronous(map_path, settings)
    doc["warm_ready_s"] = warm["ready_s"]
    doc["offered_speedup"] = doc["sync_offered_s"] / max(doc["offered_s"], 1e-9)
    if ros:
        doc.update(_ros(map_path, timeout))
    return {k: round(v, 3) for k, v in doc.items()}
