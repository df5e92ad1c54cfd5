"""The copilot's health on ``/diagnostics`` (diagnostic_updater), published on the wall
clock once a second: the LLM backend and whether it is degraded, the events tracked, the
experience store, the move_base connection."""
from __future__ import annotations

import threading
import time
from collections import deque
from typing import Any, Callable, Deque, Optional, Tuple

import diagnostic_updater
import rospy
from diagnostic_msgs.msg import DiagnosticStatus

from ..copilot.messages import log_safe
from . import checks

DEGRADED_WINDOW_S = 60.0     # an LLM fallback within this long (wall) makes it degraded


def fell_back_within(seen: Deque[Tuple[float, float]], now: float, count: float,
                     window: float = DEGRADED_WINDOW_S) -> bool:
    """Whether the fallback ``count`` grew within ``window`` seconds before ``now``, given
    the earlier (time, count) samples ``seen`` (the first one taken at start, count 0);
    records this sample."""
    seen.append((now, count))
    old = [c for t, c in seen if now - t >= window]
    return count > (old[-1] if old else seen[0][1])


class CopilotDiagnostics:
    """One status task, ``copilot: health``; WARN while degraded or move_base is away."""

    def __init__(self, node: Any, move_base_alive: Callable[[], bool],
                 fallbacks: Optional[Callable[[], float]] = None, period: float = 1.0
                 ) -> None:
        self.node, self.move_base_alive, self.fallbacks = node, move_base_alive, fallbacks
        self.updater = diagnostic_updater.Updater()
        self.updater.setHardwareID(f"osmag_copilot {rospy.get_name()}")
        self.updater.add("health", self.run)
        # the fallback count at start is none: a fallback before the first sample stays
        # degraded for the whole window, not only for that first sample
        self._seen: Deque[Tuple[float, float]] = deque([(time.monotonic(), 0.0)], maxlen=600)
        self.period = period
        threading.Thread(target=self._loop, name="diagnostics", daemon=True).start()

    def _loop(self) -> None:
        while not rospy.is_shutdown():
            time.sleep(self.period)
            try:
                self.updater.force_update()
            except Exception as err:            # noqa: BLE001 - health must not kill the node
                if checks.closed_by_shutdown(err):
                    return
                rospy.logwarn_throttle(30.0, f"diagnostics: {log_safe(repr(err))}")

    def degraded(self) -> bool:
        """Did the LLM fall back to the offline rules within :data:`DEGRADED_WINDOW_S`?"""
        if self.fallbacks is None:
            return False
        return fell_back_within(self._seen, time.monotonic(), float(self.fallbacks()))

    def run(self, stat: Any) -> Any:
        n = self.node
        store = n.store
        records = "-"
        problems = []
        if store is not None:
            try:
                records = str(sum(v["successes"] + v["failures"]
                                  for v in store.summary().values()))
            except Exception as err:            # noqa: BLE001 - reported, not raised
                problems.append(f"experience store unreadable: {err}")
        degraded, alive = self.degraded(), self.move_base_alive()
        fleet = n.fleet_degraded()
        if problems:
            stat.summary(DiagnosticStatus.ERROR, "; ".join(problems))
        elif degraded or not alive or fleet:
            why = (["LLM degraded: the offline rules answered"] if degraded else []) + \
                ([] if alive else ["no move_base action server"]) + ([fleet] if fleet else [])
            stat.summary(DiagnosticStatus.WARN, "; ".join(why))
        else:
            stat.summary(DiagnosticStatus.OK, "ready")
        stat.add("llm backend", n.settings.llm)
        stat.add("llm degraded", str(degraded).lower())
        stat.add("events tracked", str(len(n.monitor.events)))
        stat.add("notifications received", str(n.monitor.decision_count()))
        stat.add("experience store", str(store.path) if store else "memory only")
        stat.add("experience records", records)
        stat.add("move_base connected", str(alive).lower())
        if n.fleet is not None:
            stat.add("fleet", n.fleet.ns)
            stat.add("fleet degraded", str(bool(fleet)).lower())
            stat.add("fleet records unsent", str(len(n.member.unsent())))
            stat.add("notifications held for the fleet", str(n.fleet.held()))
        stat.add("clock", n.monitor.clock().isoformat(timespec="seconds"))
        return stat
