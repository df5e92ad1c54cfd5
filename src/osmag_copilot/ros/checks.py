"""Checks at the node boundary: what a message or a service request may carry.

Every number must be finite, an orientation a unit quaternion (a near-unit one is
normalised, a zero or far-off one rejected), a frame one the node can resolve. Every
handler runs under :func:`guarded`, so nothing a request carries can crash a node: an
unexpected error becomes a failure response with a reason, and a log line.
"""
from __future__ import annotations

import functools
import math
import threading
import time
import traceback
from typing import Any, Callable, Optional, Tuple, TypeVar

import rospy

from ..copilot.messages import log_safe
from ..copilot.settings import SettingsError
from ..errors import OsmAgError
from .node_start import start_node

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
