"""A SimpleActionClient without python actionlib's send-goal race.

``SimpleActionClient.send_goal`` publishes the goal before it stores the new goal handle.
A fast server (stage_sim at full speed-up, any move_base on a loaded machine) can answer
with a status before that: the status thread then calls the transition callback with a
handle the client does not know yet, and actionlib logs ``Got a transition callback on a
goal handle that we're not tracking`` and drops the transition. Here the callbacks wait
until ``send_goal`` has stored the handle, so they see the goal they belong to.
"""
import threading
from typing import Any

import actionlib


class GoalClient(actionlib.SimpleActionClient):
    """:class:`actionlib.SimpleActionClient` with the send-goal race closed."""

    def __init__(self, ns: str, action_spec: Any) -> None:
        self._sending = threading.Lock()
        super().__init__(ns, action_spec)

    def send_goal(self, goal: Any, done_cb: Any = None, active_cb: Any = None,
                  feedback_cb: Any = None) -> None:
        with self._sending:           # the handle is stored before any callback runs
            super().send_goal(goal, done_cb, active_cb, feedback_cb)

    def _handle_transition(self, gh: Any) -> None:
        with self._sending:
            pass
        super()._handle_transition(gh)

    def _handle_feedback(self, gh: Any, feedback: Any) -> None:
        with self._sending:
            pass
        super()._handle_feedback(gh, feedback)
