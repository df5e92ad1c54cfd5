"""A node's start: its name checked before anything else, then the node.

A second launch on the same master would replace the first's nodes (rospy lets a
newcomer take a name), so a node whose name a live node holds refuses with one fatal
line. The check comes first, in :func:`run`, before the node's module is imported: those
imports take seconds on a cold machine, and a launch whose required node refused ends its
other nodes meanwhile. The check needs only rosgraph (a tenth of a second); rospy is
imported when the node starts.
"""
from __future__ import annotations

import importlib
import os
import sys
import threading
import time
import xmlrpc.client
from typing import Any, List, Optional

import rosgraph.names

REPLACED = "new node registered with same name"     # rospy's reason for the old node
LOOKUP_TIMEOUT = 2.0        # s (wall) for the master and the running node to answer


class _TimeoutTransport(xmlrpc.client.Transport):
    def make_connection(self, host: Any) -> Any:
        conn = super().make_connection(host)
        conn.timeout = LOOKUP_TIMEOUT
        return conn


def node_name(name: str, argv: Optional[List[str]] = None) -> str:
    """The global name ``rospy.init_node(name)`` will take (``__name``, ``__ns`` and
    ROS_NAMESPACE applied), found before the node starts."""
    argv = sys.argv if argv is None else argv
    base = rosgraph.names.load_mappings(argv).get("__name", name)
    return rosgraph.names.ns_join(rosgraph.names.get_ros_namespace(argv=argv), base)


def running_node(name: str, argv: Optional[List[str]] = None) -> Optional[str]:
    """``name``'s URI when a live node of that name is registered on the master (it
    answers, and it is not this process); None otherwise, or without a master."""
    argv = sys.argv if argv is None else argv
    caller = f"{node_name(name, argv)}_startup_check"
    master_uri = rosgraph.names.load_mappings(argv).get("__master") or \
        os.environ.get("ROS_MASTER_URI", "")
    try:
        master = xmlrpc.client.ServerProxy(master_uri, transport=_TimeoutTransport())
        found: Any = master.lookupNode(caller, node_name(name, argv))  # [code, msg, uri]
        code, _msg, uri = found
        if code != 1:
            return None
        answer: Any = xmlrpc.client.ServerProxy(
            str(uri), transport=_TimeoutTransport()).getPid(caller)        # [code, msg, pid]
        code, _msg, pid = answer
    except (OSError, xmlrpc.client.Error, ValueError, TypeError):
        return None                # no master yet (init_node waits), or a dead node
    return str(uri) if code == 1 and pid != os.getpid() else None


def start_node(name: str, **kwargs: Any) -> bool:
    """``rospy.init_node`` unless a live node already holds the name: a second launch on
    the same master would replace the first's nodes (and take its master down with it),
    so the newcomer refuses, with one fatal line, and returns False. A node that is
    replaced all the same (``rosrun`` in between, a race) says so in one line as it
    ends (:func:`note_replacement`)."""
    import rospy                   # here, not at the top: see the module's docstring
    uri = running_node(name)
    if uri is not None:
        refuse(name, uri)
        return False
    rospy.init_node(name, **kwargs)
    note_replacement(name)
    rospy.on_shutdown(lambda: _exit_watchdog(name))
    return True


EXIT_GRACE_S = 10.0     # wall seconds a node may take to end after its shutdown


def _exit_watchdog(name: str) -> None:
    """End the process if it is still alive ``EXIT_GRACE_S`` after rospy shut it down: a
    thread that never ends (a respawned node whose master went away) must not keep an
    orphan running, which no further signal reaches once rospy has shut down. Files are
    written atomically, so ending then loses no record."""
    def watch() -> None:
        time.sleep(EXIT_GRACE_S)
        alive = [t.name for t in threading.enumerate()
                 if t is not threading.current_thread() and not t.daemon]
        print(f"[WARN] [{time.time():.6f}]: {name}: still running {EXIT_GRACE_S:.0f} s "
              f"after shutdown (threads: {', '.join(alive) or 'none'}): exiting",
              file=sys.stderr, flush=True)
        os._exit(0)
    threading.Thread(target=watch, name="exit_watchdog", daemon=True).start()


def note_replacement(name: str) -> None:
    """When ROS shuts this node down because another took its name, log one line."""
    import rospy

    def hook(reason: str) -> None:
        if REPLACED in str(reason):
            rospy.logwarn(f"{name}: another node took the name {rospy.get_name()} on this "
                          f"master ({REPLACED}); this one ends")
    rospy.core.add_preshutdown_hook(hook)


def refuse(name: str, uri: str) -> None:
    """The one fatal line of a node whose name a live node holds (not a node yet: rospy's
    log format, on stderr)."""
    full = node_name(name)
    print(f"[FATAL] [{time.time():.6f}]: {name}: a node named {full} is already "
          f"running on this master ({uri}): this one does not replace it. Stop the "
          f"other one (rosnode kill {full}, or end its launch), or start this one "
          f"with another ROS_MASTER_URI", file=sys.stderr, flush=True)


def run(name: str, module: str) -> int:
    """A script's body: refuse at once when a live node holds ``name``, else import
    ``module`` and return its ``main()``. Interrupted while importing (the launch ends,
    Ctrl-C): one line and exit 1, not a traceback."""
    try:
        uri = running_node(name)
        if uri is not None:
            refuse(name, uri)
            return 1
        main = importlib.import_module(module).main
    except KeyboardInterrupt:
        print(f"[WARN] [{time.time():.6f}]: {name}: stopped while starting",
              file=sys.stderr, flush=True)
        return 1
    return int(main())
