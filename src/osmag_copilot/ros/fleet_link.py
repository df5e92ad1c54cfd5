"""The fleet over ROS: message conversions and a robot's link to the fleet node.

A robot's copilot (``~fleet`` set) subscribes to ``FLEET/state`` (events, every robot's
traversal records, doors the building reports closed), hands its own records to
``FLEET/record_traversals`` and, after an outage, forwards the notifications it judged
alone to ``FLEET/forward_notifications``. Liveness is the wall-clock age of the last state
(the fleet republishes it every ``~publish_period``), so a stopped simulator clock cannot
hide a dead fleet node. docs/FLEET.md.
"""
from __future__ import annotations

import threading
import time
from typing import Callable, List, Optional

import rospy
from dateutil import parser as dateparser

from ..copilot.memory.events import Event
from ..copilot.memory.fleet import FleetMember, TraversalRecord
from ..copilot.messages import log_safe
from ..copilot.navigation_event_monitor import NavigationEventMonitor
from ..msg import FleetState, NavigationEvent, Notification
from ..msg import TraversalRecord as RecordMsg
from ..srv import ForwardNotifications, RecordTraversals

MAX_HELD = 500              # notifications held for the fleet while it is away


def event_to_msg(e: Event) -> NavigationEvent:
    return NavigationEvent(name=e.name, summary=e.summary, start=e.start.isoformat(),
                           end=e.end.isoformat(), areas=list(e.areas),
                           soft_areas=list(e.soft_areas), source=e.source, reason=e.reason,
                           count=e.count, flags=list(e.flags))


def event_from_msg(m: NavigationEvent) -> Event:
    return Event(m.name, m.summary, dateparser.isoparse(m.start), dateparser.isoparse(m.end),
                 tuple(m.areas), tuple(m.soft_areas), m.source, m.reason, int(m.count),
                 tuple(m.flags))


def record_to_msg(r: TraversalRecord) -> RecordMsg:
    return RecordMsg(id=r.id, robot=r.robot, passage=r.passage, success=r.success,
                     time=r.time.isoformat(), note=r.note)


def record_from_msg(m: RecordMsg) -> TraversalRecord:
    return TraversalRecord.from_json({"id": m.id, "robot": m.robot, "passage": m.passage,
                                      "success": m.success, "time": m.time, "note": m.note})


SERVICE_WAIT_S = 1.0      # wall seconds a hand-over waits for the fleet's services


class FleetLink:
    """A robot's side: the fleet's state in, its records and held notifications out."""

    def __init__(self, fleet_ns: str, member: FleetMember, monitor: NavigationEventMonitor,
                 timeout_s: float = 3.0, period_s: float = 0.5,
                 on_state: Optional[Callable[[], None]] = None) -> None:
        self.ns = fleet_ns.rstrip("/")
        self.member, self.monitor, self.timeout_s = member, monitor, timeout_s
        self.on_state = on_state
        self._last = -1e9                       # monotonic time of the last state
        self._held: List[Notification] = []
        self._lock = threading.Lock()
        self.record_srv = rospy.ServiceProxy(f"{self.ns}/record_traversals", RecordTraversals)
        self.forward_srv = rospy.ServiceProxy(f"{self.ns}/forward_notifications",
                                              ForwardNotifications)
        rospy.Subscriber(f"{self.ns}/state", FleetState, self._on_state, queue_size=1)
        threading.Thread(target=self._loop, args=(period_s,), name="fleet-link",
                         daemon=True).start()

    # --- state in ------------------------------------------------------------------------
    def _on_state(self, msg: FleetState) -> None:
        try:
            records = [record_from_msg(r) for r in msg.records]
            events = [event_from_msg(e) for e in msg.events]
        except (ValueError, TypeError, OverflowError) as err:
            rospy.logwarn_throttle(10.0, f"copilot: a bad fleet state ignored: "
                                         f"{log_safe(str(err))}")
            return
        self.member.on_fleet_state(records, msg.closed_doors)
        self.monitor.set_events(events)
        self._last = time.monotonic()
        if self.on_state:
            self.on_state()

    def alive(self) -> bool:
        return time.monotonic() - self._last < self.timeout_s

    def degraded_reason(self) -> str:
        if self.alive():
            return ""
        age = time.monotonic() - self._last
        return "no fleet state ever received" if age > 1e8 else \
            f"fleet node unreachable for {age:.0f} s: navigating on the local copy"

    # --- records and notifications out ---------------------------------------------------
    def hold(self, msg: Notification) -> None:
        """A notification received while the fleet is away, for forwarding on its return."""
        with self._lock:
            self._held.append(msg)
            del self._held[:-MAX_HELD]

    def held(self) -> int:
        with self._lock:
            return len(self._held)

    def _loop(self, period_s: float) -> None:
        while not rospy.is_shutdown():
            time.sleep(period_s)
            if self.alive():
                try:
                    self.flush()
                except (rospy.ServiceException, rospy.ROSException, OSError) as err:
                    rospy.logwarn_throttle(10.0, f"copilot: fleet hand-over failed, "
                                                 f"retrying: {log_safe(str(err))}")

    def flush(self) -> None:
        """Hand over unacknowledged records and held notifications (each once). A fleet
        node that has just gone away raises ROSException from the wait (retried, warned
        once in 10 s) instead of rospy's ERROR line for a service with no provider."""
        pending = self.member.unsent()
        if pending:
            rospy.wait_for_service(self.record_srv.resolved_name, timeout=SERVICE_WAIT_S)
            res = self.record_srv(records=[record_to_msg(r) for r in pending])
            self.member.acknowledged(res.accepted)
        with self._lock:
            held = list(self._held)
        if held:
            rospy.wait_for_service(self.forward_srv.resolved_name, timeout=SERVICE_WAIT_S)
            self.forward_srv(notifications=held)
            with self._lock:
                self._held = self._held[len(held):]
