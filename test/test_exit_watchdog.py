#!/usr/bin/python3
"""A node whose shutdown leaves a thread that never ends still exits (node_start.start_node
arms a watchdog on shutdown): no orphan outlives its launch."""
import subprocess
import sys
import textwrap
import time

import pytest

pytest.importorskip("rospy")

SCRIPT = textwrap.dedent("""
    import threading
    from osmag_copilot.ros import node_start
    node_start.EXIT_GRACE_S = 0.5
    threading.Thread(target=threading.Event().wait, name="stuck", daemon=False).start()
    node_start._exit_watchdog("probe")
    print("main returned", flush=True)
""")


def test_a_stuck_thread_after_shutdown_does_not_keep_the_process_alive():
    t0 = time.monotonic()
    run = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True,
                         timeout=30)
    assert time.monotonic() - t0 < 20                       # it ended; without: it hangs
    assert "main returned" in run.stdout
    assert "probe: still running" in run.stderr and "stuck" in run.stderr
