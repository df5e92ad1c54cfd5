"""fleet_node: one building's notification monitor and shared experience for a fleet.

Run as ``/fleet`` (launch/fleet_sim.launch). It judges every notification on
``/notifications`` once (and those robots forward after an outage, once), keeps every
robot's traversal records once, reads the building's door feed on ``/door_states``, and
publishes it all as ``~state`` (latched, every ``~publish_period`` s on the wall clock: the
robots' heartbeat). At start it logs what its files restored (those of another map are set
aside); ``~clear_events`` (a parameter at start, a service) sets its events and judged
notices aside. Interfaces in docs/FLEET.md.
"""
from __future__ import annotations

import json
import threading
import time
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path
from typing import Any, List

import rospy
from dateutil import parser as dateparser
from std_msgs.msg import Header
from std_srvs.srv import Trigger, TriggerResponse

from ..copilot.builder import build_llm, build_monitor
from ..copilot.clock import AnchoredClock
from ..copilot.memory.fleet import DoorBoard, FleetLedger, NoticeLedger, notice_key
from ..copilot.messages import MAX_MESSAGE_CHARS, log_safe, parse_message
from ..copilot.settings import Settings, settings_from
from ..errors import OsmAgError
from ..map.loader import load
from ..msg import DoorState, FleetState, Notification
from ..srv import (ForwardNotifications, ForwardNotificationsResponse, GetExperience,
                   GetExperienceResponse, RecordTraversals, RecordTraversalsResponse,
                   ResetExperience, ResetExperienceResponse)
from . import checks
from .checks import guarded
from .fleet_link import event_to_msg, record_from_msg, record_to_msg


@dataclass(frozen=True)
class FleetSettings:
    """The fleet node's own parameters (``~name``)."""

    publish_period: float = 1.0      # s (wall) between state messages (the heartbeat)
    max_records: int = 5000          # newest records in one state message
    door_states: str = "/door_states"
    notices_file: str = "~/.ros/osmag_copilot/fleet_notices.json"   # judged notices
    clock_anchor: str = ""           # simulated time's calendar start ("": wall now)


class FleetNode:
    def __init__(self) -> None:
        self.map = load(rospy.get_param("~map"))
        get = lambda name, default: rospy.get_param("~" + name, default)  # noqa: E731
        self.settings = Settings.from_params(get)
        self.fs = settings_from(FleetSettings, {k: get(k, v) for k, v in
                                                FleetSettings().__dict__.items()})
        anchor = dateparser.parse(self.fs.clock_anchor) if self.fs.clock_anchor else None
        self.monitor = build_monitor(self.map, self.settings, build_llm(self.map,
                                                                        self.settings),
                                     clock=AnchoredClock(lambda: rospy.Time.now().to_sec(),
                                                         anchor))
        self.ledger = FleetLedger(_expand(self.settings.experience_file), self.map)
        self.notices = NoticeLedger(_expand(self.fs.notices_file), self.map,
                                    clear=self.settings.clear_events)
        self.doors = DoorBoard(self.map)
        # message ids f{N}:SOURCE go on after a restart: a new event never takes a restored
        # event's name (issue 20)
        self.counter = max(self.notices.count, self.monitor.book.last_serial("f"))
        self._lock = threading.Lock()
        self.pub = rospy.Publisher("~state", FleetState, queue_size=1, latch=True)
        rospy.Subscriber("notifications", Notification, self.on_notification,
                         queue_size=None)
        rospy.Subscriber(self.fs.door_states, DoorState, self.on_door_state, queue_size=100)
        rospy.Service("~record_traversals", RecordTraversals, self.on_record)
        rospy.Service("~forward_notifications", ForwardNotifications, self.on_forward)
        rospy.Service("~get_experience", GetExperience, self.on_get_experience)
        rospy.Service("~reset_experience", ResetExperience, self.on_reset_experience)
        rospy.Service("~clear_events", Trigger, self.on_clear_events)
        self._log_restored()
        threading.Thread(target=self._heartbeat, name="fleet-state", daemon=True).start()
        rospy.loginfo(f"fleet: {len(self.map.areas)} areas, {len(self.ledger.records())} "
                      f"records, {len(self.monitor.events)} events, llm {self.settings.llm}")

    def _log_restored(self) -> None:
        """What the files gave back (or why they were set aside); a start with
        ``~clear_events`` clears once: a respawn of this node restores again."""
        for r in (self.monitor.restored(), self.ledger.restored, self.notices.restored):
            if r.warning:
                rospy.logwarn(f"fleet: {log_safe(r.warning, 600)}")
            rospy.loginfo(f"fleet: {log_safe(r.line(), 1000)}")
        if self.settings.clear_events:
            rospy.set_param("~clear_events", False)

    # --- notifications --------------------------------------------------------------------
    def _judge(self, msg: Notification) -> bool:
        """Judge one notification unless it was judged before; True if it was new."""
        body = checks.text("body", msg.body, MAX_MESSAGE_CHARS)
        subject = checks.text("subject", msg.subject, 300)
        sent = checks.text("send_time", msg.send_time, 100)
        if not self.notices.first_time(notice_key(subject, body, sent)):
            return False
        with self._lock:
            self.counter += 1
            mid = f"f{self.counter}:{checks.text('source', msg.source, 30) or 'notice'}"
        d = self.monitor.receive(parse_message(mid, body, sent or None, subject))
        rospy.loginfo(f"fleet: notification {log_safe(mid, 60)}: "
                      f"{'relevant' if d.relevant else 'irrelevant'}: {log_safe(d.reason)}")
        return True

    @guarded()
    def on_notification(self, msg: Notification) -> None:
        if self._judge(msg):
            self.publish()

    @guarded(lambda why: ForwardNotificationsResponse(0, 0))
    def on_forward(self, req: Any) -> ForwardNotificationsResponse:
        judged = sum(1 for m in req.notifications[:500] if self._judge(m))
        if judged:
            self.publish()
        return ForwardNotificationsResponse(judged, len(req.notifications) - judged)

    # --- experience and doors -------------------------------------------------------------
    @guarded(lambda why: RecordTraversalsResponse([]))
    def on_record(self, req: Any) -> RecordTraversalsResponse:
        records = []
        for m in req.records[:1000]:
            try:
                r = record_from_msg(m)
            except OsmAgError as err:
                rospy.logwarn(f"fleet: a bad record skipped: {log_safe(str(err))}")
                continue
            if r.passage in self.map.passages:
                records.append(r)
        accepted = self.ledger.add(records)
        if accepted:
            self.publish()
        return RecordTraversalsResponse(accepted)

    @guarded()
    def on_door_state(self, msg: DoorState) -> None:
        when = datetime.fromtimestamp(msg.door_time.to_sec()) if msg.door_time else \
            datetime.now()
        before = self.doors.closed()
        try:
            self.doors.update(checks.text("door_name", msg.door_name, 200),
                              int(msg.current_mode), when)
        except OsmAgError as err:
            rospy.logwarn_throttle(30.0, f"fleet: door state ignored: {log_safe(str(err))}")
            return
        if self.doors.closed() != before:
            self.publish()

    @guarded(lambda why: GetExperienceResponse(json.dumps({"error": why})))
    def on_get_experience(self, _req: Any) -> GetExperienceResponse:
        return GetExperienceResponse(json.dumps(self.ledger.summary(), default=str))

    @guarded(lambda why: ResetExperienceResponse(False, 0, why))
    def on_reset_experience(self, req: Any) -> ResetExperienceResponse:
        try:
            passage = checks.text("passage", req.passage, 200)
            n = self.ledger.reset(self.map.resolve_passage(passage) if passage else None)
        except OsmAgError as err:
            return ResetExperienceResponse(False, 0, str(err))
        self.publish()
        return ResetExperienceResponse(True, n, f"removed {n} records")

    @guarded(lambda why: TriggerResponse(False, why))
    def on_clear_events(self, _req: Any) -> TriggerResponse:
        """Every event and judged notice set aside (files renamed, not deleted)."""
        n = len(self.monitor.events)
        events, notices = self.monitor.clear_events(), self.notices.clear()
        self.publish()
        moved = ", ".join(f"{p} set aside" for p in (events, notices) if p) or "no file"
        rospy.loginfo(f"fleet: clear_events: {n} events cleared ({moved})")
        return TriggerResponse(True, f"{n} events cleared, judged notices forgotten; "
                                     f"{moved}")

    # --- the state ------------------------------------------------------------------------
    def publish(self) -> None:
        self.monitor.expire()
        events = sorted(self.monitor.events.values(), key=lambda e: e.start)
        records: List[Any] = self.ledger.records()[-self.fs.max_records:]
        msg = FleetState(header=Header(stamp=rospy.Time.now()),
                         events=[event_to_msg(e) for e in events],
                         records=[record_to_msg(r) for r in records],
                         closed_doors=sorted(self.doors.closed()),
                         notifications=self.notices.count)     # restored + new
        self.pub.publish(msg)

    def _heartbeat(self) -> None:
        while not rospy.is_shutdown():
            try:
                self.publish()
            except Exception as err:            # noqa: BLE001 - the heartbeat must go on
                if checks.closed_by_shutdown(err):
                    return
                rospy.logwarn_throttle(30.0, f"fleet: state not published: "
                                             f"{log_safe(repr(err))}")
            time.sleep(self.fs.publish_period)


def _expand(path: str) -> str:
    return str(Path(path).expanduser()) if path else ""


def main() -> int:
    return checks.run_node("fleet", FleetNode)
