"""A first start on a map: d_ij is computed without forking a threaded process, with
progress, while a node could already serve (copilot/mission/startup.py)."""
import os
import subprocess
import sys
import textwrap
import threading
import time

import pytest

from conftest import DEMO_MAP, ROOT
from osmag_copilot.copilot.builder import build_copilot, build_planner
from osmag_copilot.copilot.settings import Settings
from osmag_copilot.copilot.mission.startup import Startup, StartupError
from osmag_copilot.planning import distance_table as dt


def _no_fork(*_args, **_kwargs):
    raise AssertionError("os.fork called while the process has threads")


def test_a_cold_table_never_forks_a_threaded_process(demo_map, monkeypatch, tmp_path):
    """The hang of a cold copilot_node: a forked d_ij worker inherited a lock another
    thread held. Building the copilot with an empty cache, two workers and a thread
    running must not call os.fork (today's spawned workers exec a fresh interpreter)."""
    monkeypatch.setenv(dt.DIJ_PROCESSES_ENV, "2")
    monkeypatch.setattr(os, "fork", _no_fork)
    stop = threading.Event()
    busy = threading.Thread(target=stop.wait, daemon=True)
    busy.start()
    try:
        copilot = build_copilot(demo_map, Settings(experience_file="", events_file=""))
    finally:
        stop.set()
    assert list((tmp_path / "cache").glob("dij-*.json")), "the table was not cached"
    assert len(copilot.planner.table.areas) == len(demo_map.leaf_ids)


def test_workers_give_the_table_of_one_process(demo_map):
    one = dt.compute_table(demo_map, processes=1)
    two = dt.compute_table(demo_map, processes=2)
    assert one.areas.keys() == two.areas.keys()
    for a, d in one.areas.items():
        assert d.keys == two.areas[a].keys
        assert (d.lengths == two.areas[a].lengths).all()


def test_progress_counts_every_area_once(demo_map):
    seen = []
    dt.compute_table(demo_map, processes=2, progress=lambda d, n: seen.append((d, n)))
    n = len(demo_map.leaf_ids)
    assert seen[0] == (0, n) and seen[-1] == (n, n)
    assert [d for d, _ in seen] == list(range(n + 1))


def test_a_cached_table_reports_no_progress(demo_map, tmp_path):
    dt.load_or_compute(demo_map, cache_dir=tmp_path)
    seen = []
    dt.load_or_compute(demo_map, cache_dir=tmp_path, progress=lambda d, n: seen.append(d))
    assert seen == []


def test_a_threaded_process_builds_a_cold_copilot_in_time(tmp_path):
    """End to end in a fresh interpreter with busy threads (as rospy's): the build ends."""
    script = textwrap.dedent(f"""
        import sys, threading, logging
        sys.path.insert(0, {str(ROOT / 'src')!r})
        from osmag_copilot import load
        from osmag_copilot.copilot.builder import build_copilot
        from osmag_copilot.copilot.settings import Settings
        log = logging.getLogger("busy")
        def churn():
            while True:
                log.debug("x" * 100)
                bytearray(1 << 16)
        for _ in range(4):
            threading.Thread(target=churn, daemon=True).start()
        c = build_copilot(load({str(DEMO_MAP)!r}), Settings(experience_file="", events_file=""))
        print("built", len(c.planner.table.areas))
    """)
    env = dict(os.environ, OSMAG_COPILOT_CACHE=str(tmp_path / "c"), OSMAG_DIJ_PROCESSES="2")
    out = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True,
                         text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("built ")


def test_startup_serves_while_building_and_reports_progress():
    gate = threading.Event()
    states = []

    def build(progress):
        progress(0, 3)
        gate.wait(10)
        for k in range(1, 4):
            progress(k, 3)
        return "copilot"
    s = Startup(build, lambda st: states.append((st.done, st.total)))
    with pytest.raises(StartupError, match="still starting.*computing d_ij: 0 of 3"):
        s.wait(0.05)
    assert not s.ready
    gate.set()
    assert s.wait(5.0) == "copilot" and s.ready
    assert states == [(0, 3), (1, 3), (2, 3), (3, 3)]
    assert s.state.describe().startswith("ready after")


def test_startup_reports_a_failed_build():
    def build(_progress):
        raise ValueError("broken polygon")
    s = Startup(build)
    with pytest.raises(StartupError, match="could not start: broken polygon"):
        s.wait(5.0)
    assert not s.ready


def test_startup_waits_on_the_wall_clock():
    s = Startup(lambda _p: time.sleep(5) or "late")
    t0 = time.monotonic()
    with pytest.raises(StartupError):
        s.wait(0.2)
    assert time.monotonic() - t0 < 2.0


def test_build_planner_reports_a_first_start(demo_map):
    seen = []
    planner = build_planner(demo_map, Settings(), progress=lambda d, n: seen.append((d, n)))
    assert seen[0] == (0, len(demo_map.leaf_ids)) and planner.table is not None


def test_bench_startup_times_both_starts_from_an_empty_cache():
    from osmag_copilot.harness.bench_startup import bench_startup
    doc = bench_startup(str(DEMO_MAP))
    assert doc["areas"] == len(__import__("osmag_copilot").load(DEMO_MAP).leaf_ids)
    assert doc["offered_s"] < doc["ready_s"]           # offered before d_ij is done
    assert doc["warm_ready_s"] < doc["ready_s"]        # the cold start left its cache
    assert doc["sync_offered_s"] > doc["offered_s"] and doc["offered_speedup"] > 1


def test_a_used_map_still_goes_to_spawned_workers(tmp_path):
    """A map whose areas have answered contains_xy (a prepared polygon cached) pickles."""
    import pickle
    from osmag_copilot import load
    m = load(DEMO_MAP)
    for a in m.leaf_ids:
        x, y = m.areas[a].anchor()
        assert m.areas[a].contains_xy(x, y)
    back = pickle.loads(pickle.dumps(m))
    a = m.leaf_ids[0]
    assert back.areas[a].contains_xy(*m.areas[a].anchor())
    table = dt.compute_table(m, processes=2)
    assert len(table.areas) == len(m.leaf_ids)


def _explode():
    raise RuntimeError("this worker cannot start")


class _Unloadable(dt.DijConfig):
    """A config a spawned worker cannot unpickle: its initializer never runs."""

    def __reduce__(self):
        return (_explode, ())


def test_workers_that_cannot_start_fall_back_instead_of_hanging(demo_map):
    import signal
    signal.signal(signal.SIGALRM, lambda *_: (_ for _ in ()).throw(TimeoutError("hung")))
    signal.alarm(120)
    try:
        ids = sorted(demo_map.leaf_ids)
        with pytest.warns(RuntimeWarning, match="d_ij workers failed"):
            done = dt._in_workers(demo_map, _Unloadable(), ids, 2, lambda d, n: None)
    finally:
        signal.alarm(0)
    assert set(done) == set(ids)
    ref = dt.compute_table(demo_map, processes=1)
    assert all((done[a].lengths == ref.areas[a].lengths).all() for a in ids)
