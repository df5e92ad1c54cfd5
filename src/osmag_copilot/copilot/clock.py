"""Clocks: where the copilot reads the time. No message moves a live clock.

The node reads ROS time (simulated time under ``/use_sim_time``) through a
:class:`FunctionClock`; a replay of scripted messages (the paper's cases, the ``monitor``
CLI) owns a :class:`ScriptedClock` and moves it itself (:func:`replay`), as the
paper's time-update messages ask.
"""
from __future__ import annotations

from datetime import datetime, timedelta
from typing import Callable, Iterable, List, Optional, Protocol, TypeVar

from .messages import Message


class Clock(Protocol):
    """The time now, as a naive local datetime."""

    def now(self) -> datetime: ...


class SystemClock:
    """The wall clock."""

    def now(self) -> datetime:
        return datetime.now()


class FunctionClock:
    """Time from a function (the node: ROS time as a datetime)."""

    def __init__(self, fn: Callable[[], datetime]) -> None:
        self.fn = fn

    def now(self) -> datetime:
        return self.fn()


SIM_EPOCH_LIMIT = 1e9      # ROS seconds below this (2001) are simulated time


class AnchoredClock:
    """A calendar clock driven by a seconds counter (ROS time), never moving backwards (a
    restarted simulator resets simulated time to 0; the copilot's time stands still until
    it catches up). With real ROS time the counter is the epoch time and the clock is the
    wall clock; with simulated time (a counter near 0) the calendar starts at ``anchor``
    (default: the wall clock at the first reading) and runs at the simulator's speed."""

    def __init__(self, seconds: Callable[[], float], anchor: Optional[datetime] = None
                 ) -> None:
        self.seconds = seconds
        self._s0: Optional[float] = None
        self._anchor = anchor
        self._last: Optional[datetime] = None

    def now(self) -> datetime:
        s = float(self.seconds())
        if self._s0 is None:
            self._s0 = s
            if s >= SIM_EPOCH_LIMIT:
                self._anchor = datetime.fromtimestamp(s)     # real time: the wall clock
            elif self._anchor is None:
                self._anchor = datetime.now()
        assert self._anchor is not None
        t = self._anchor + timedelta(seconds=max(s - self._s0, 0.0))
        if self._last is not None and t < self._last:
            return self._last
        self._last = t
        return t


class ScriptedClock:
    """The time of a scripted sequence; the wall clock until it is first set."""

    def __init__(self, start: Optional[datetime] = None) -> None:
        self._now = start

    def now(self) -> datetime:
        return self._now or datetime.now()

    def set(self, when: datetime) -> None:
        self._now = when

    @property
    def is_set(self) -> bool:
        return self._now is not None


def replay_time(clock: ScriptedClock, msg: Message) -> None:
    """Move a scripted clock for a replayed message before it is received: a time update
    sets it; a later send time moves it on (a message cannot arrive before it was sent)."""
    if msg.clock is not None:
        clock.set(msg.clock)
    elif msg.send_time is not None and (not clock.is_set or msg.send_time > clock.now()):
        clock.set(msg.send_time)


T = TypeVar("T")


def replay(clock: ScriptedClock, receive: Callable[[Message], T],
           messages: Iterable[Message]) -> List[T]:
    """Receive scripted messages in order, each after :func:`replay_time` moved the
    caller's clock; returns what ``receive`` returned (the monitor's decisions)."""
    out: List[T] = []
    for msg in messages:
        replay_time(clock, msg)
        out.append(receive(msg))
    return out
