"""Checks at the node boundary: what a message or a service request may carry.

Every number must be finite, an orientation a unit quaternion (a near-unit one is
normalised, a zero or far-off one rejected), a frame one the node can resolve. Every
handler runs under :func:`guarded`, so nothing a request carries can crash a node: an
unexpected error becomes a failure response with a reason, and a log line.
"""
from __future__ import annotations

import functools
import math
import os
import sys
import threading
import time
import traceback
import xmlrpc.client
from typing import Any, Callable, List, Optional, Tuple, TypeVar

import rospy
import rospy.names

from ..copilot.messages import log_safe
from ..copilot.settings import SettingsError
from ..errors import OsmAgError

QUATERNION_TOLERANCE = 0.1      # |q| within 1 ± this is normalised; beyond, rejected
MAX_TEXT_CHARS = 2000           # instruction, goal area, frame names
MAX_COORDINATE = 1e6            # m: no building is larger; beyond is a broken request

F = TypeVar("F", bound=Callable[..., Any])


class InputError(ValueError):
    """A request the node refuses; the message is the reason given back."""


def finite(name: str, *values: float) -> None:
    for v in values:
        if not isinstance(v, (int, float)) or not math.isfinite(v):
            raise InputError(f"{name} must be finite numbers, got {values}")


def coordinates(name: str, *values: float) -> None:
    """Finite positions within :data:`MAX_COORDINATE` metres of the origin."""
    finite(name, *values)
    if any(abs(v) > MAX_COORDINATE for v in values):
        raise InputError(f"{name} {values} lies beyond {MAX_COORDINATE:g} m")


def unit_yaw(x: float, y: float, z: float, w: float) -> float:
    """The yaw of an orientation quaternion, normalised when near unit length."""
    finite("orientation", x, y, z, w)
    norm = math.sqrt(x * x + y * y + z * z + w * w)
    if abs(norm - 1.0) > QUATERNION_TOLERANCE:
        raise InputError(f"orientation ({x}, {y}, {z}, {w}) is not a unit quaternion "
                         f"(length {norm:.3g})")
    x, y, z, w = x / norm, y / norm, z / norm, w / norm
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def text(name: str, value: Any, limit: int = MAX_TEXT_CHARS) -> str:
    """A string field, cut to ``limit`` characters."""
    if not isinstance(value, str):
        raise InputError(f"{name} must be text")
    return value[:limit]


def pose2d(frame: str, x: float, y: float, q: Tuple[float, float, float, float]
           ) -> Tuple[str, float, float, float]:
    """(frame, x, y, yaw) of a checked pose."""
    coordinates("position", x, y)
    return text("frame_id", frame, 200), float(x), float(y), unit_yaw(*q)


def guarded(fail: Optional[Callable[[str], Any]] = None) -> Callable[[F], F]:
    """Run a ROS callback so that no exception leaves it: ``fail(reason)`` builds the
    failure response (services); without it the error is only logged (subscribers)."""
    def wrap(fn: F) -> F:
        @functools.wraps(fn)
        def inner(*args: Any, **kwargs: Any) -> Any:
            try:
                return fn(*args, **kwargs)
            except InputError as err:
                reason = f"refused: {err}"
                rospy.logwarn(f"{fn.__name__}: {log_safe(reason)}")
            except Exception as err:       # noqa: BLE001 - a node must not die of a request
                reason = f"internal error: {type(err).__name__}: {err}"
                rospy.logerr(f"{fn.__name__}: {log_safe(reason, 400)}\n"
                             f"{log_safe(traceback.format_exc(), 2000)}")
            return fail(reason) if fail is not None else None
        return inner  # type: ignore[return-value]
    return wrap


def wall_status_timer(action_server: Any, hz: float = 5.0,
                      simple_server: Any = None) -> threading.Thread:
    """Publish an actionlib server's status on the wall clock. actionlib's own status
    timer is a rospy.Timer, which dies when ROS time moves backwards (a restarted
    simulator); then clients think the server is gone. This thread replaces it, and when
    ROS time jumps back it forgets the last cancel's stamp and (``simple_server`` idle)
    the finished goal's, either of which would otherwise cancel every new goal: their
    stamps now lie before them."""
    timer = getattr(action_server, "status_timer", None)
    if timer is not None:
        timer.shutdown()

    def loop() -> None:
        last = rospy.Time.now()
        while not rospy.is_shutdown():
            time.sleep(1.0 / hz)
            try:
                now = rospy.Time.now()
                if now < last:
                    with action_server.lock:
                        action_server.last_cancel = rospy.Time()
                    if simple_server is not None:
                        _forget_old_goals(simple_server)
                    rospy.logwarn("ROS time moved back: the action server goes on")
                last = now
                action_server.publish_status_async(None)
            except Exception as err:       # noqa: BLE001 - keep publishing
                if closed_by_shutdown(err):
                    return
                rospy.logwarn_throttle(10.0, f"status timer: {log_safe(repr(err))}")
    thread = threading.Thread(target=loop, name="wall_status_timer", daemon=True)
    thread.start()
    return thread


def _forget_old_goals(simple_server: Any) -> None:
    """An idle SimpleActionServer refuses goals stamped before its last one; after time
    went back every new goal is, so the finished handles are dropped."""
    from actionlib.server_goal_handle import ServerGoalHandle
    with simple_server.execute_condition:
        if not simple_server.is_active():
            simple_server.current_goal = ServerGoalHandle()
            simple_server.next_goal = ServerGoalHandle()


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
    base = rospy.names.load_mappings(argv).get("__name", name)
    return rospy.names.ns_join(rospy.names.get_ros_namespace(argv=argv), base)


def running_node(name: str, argv: Optional[List[str]] = None) -> Optional[str]:
    """``name``'s URI when a live node of that name is registered on the master (it
    answers, and it is not this process); None otherwise, or without a master."""
    argv = sys.argv if argv is None else argv
    caller = f"{node_name(name, argv)}_startup_check"
    master_uri = rospy.names.load_mappings(argv).get("__master") or \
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
    uri = running_node(name)
    if uri is not None:            # not a node yet: rospy's log format, on stderr
        full = node_name(name)
        print(f"[FATAL] [{time.time():.6f}]: {name}: a node named {full} is already "
              f"running on this master ({uri}): this one does not replace it. Stop the "
              f"other one (rosnode kill {full}, or end its launch), or start this one "
              f"with another ROS_MASTER_URI", file=sys.stderr, flush=True)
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


def shutting_down(wait: float = 2.0) -> bool:
    """True when rospy is shutting down, waiting up to ``wait`` s (wall) for it: rospy
    closes a replaced node's topics a moment before it raises the shutdown flag, so a
    publisher may fail first ("publish() to a closed topic")."""
    deadline = time.monotonic() + wait
    while not rospy.is_shutdown() and time.monotonic() < deadline:
        time.sleep(0.02)
    return rospy.is_shutdown()


def closed_by_shutdown(err: BaseException) -> bool:
    """A publish that failed because this node is shutting down (replaced, Ctrl-C): a
    background loop then ends quietly instead of logging it."""
    return isinstance(err, rospy.ROSException) and "closed" in str(err) and shutting_down()


def note_replacement(name: str) -> None:
    """When ROS shuts this node down because another took its name, log one line."""
    def hook(reason: str) -> None:
        if REPLACED in str(reason):
            rospy.logwarn(f"{name}: another node took the name {rospy.get_name()} on this "
                          f"master ({REPLACED}); this one ends")
    rospy.core.add_preshutdown_hook(hook)


def run_node(name: str, build: Callable[[], object]) -> int:
    """Start a node: ``build`` it (a bad map or setting is one fatal line and exit 1),
    then spin until shutdown. A live node of the same name: exit 1 (:func:`start_node`)."""
    if not start_node(name):
        return 1
    try:
        build()
    except (OsmAgError, SettingsError, KeyError, ValueError) as err:
        rospy.logfatal(f"{name}: {err}")
        return 1
    rospy.spin()
    return 0
