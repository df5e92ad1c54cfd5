"""A copilot built in the background, so a node can serve while d_ij is computed.

The first start on a map computes its d_ij table (seconds on a large building). A node
that waited for it before offering its services would look dead; instead it offers them
at once and a request that needs the planner waits here, on the wall clock, for
:class:`Startup` to finish (or says why it could not).
"""
from __future__ import annotations

import threading
import time
from dataclasses import dataclass
from typing import Callable, Generic, Optional, TypeVar

from ...errors import OsmAgError
from ...planning.distance_table import Progress

T = TypeVar("T")


class StartupError(OsmAgError):
    """The background build failed or is not done in time."""


@dataclass
class StartupState:
    """What a waiting request can tell its client."""

    done: int = 0                 # areas whose d_ij is computed
    total: int = 0                # areas to compute (0: the table came from the cache)
    computing: bool = False
    started: float = 0.0          # time.monotonic() of the start
    finished: Optional[float] = None

    def describe(self) -> str:
        if self.finished is not None:
            return f"ready after {self.finished - self.started:.1f} s"
        if self.computing:
            return (f"computing d_ij: {self.done} of {self.total} areas "
                    f"({time.monotonic() - self.started:.1f} s)")
        return "loading the map's d_ij table"


class Startup(Generic[T]):
    """Runs ``build(progress)`` once in a daemon thread; :meth:`wait` returns its result."""

    def __init__(self, build: Callable[[Progress], T],
                 on_progress: Optional[Callable[[StartupState], None]] = None) -> None:
        self.state = StartupState(started=time.monotonic())
        self._build, self._on_progress = build, on_progress
        self._done = threading.Event()
        self._result: Optional[T] = None
        self._error: Optional[BaseException] = None
        self._thread = threading.Thread(target=self._run, name="copilot-startup", daemon=True)
        self._thread.start()

    def _progress(self, done: int, total: int) -> None:
        self.state.computing, self.state.done, self.state.total = True, done, total
        if self._on_progress is not None:
            self._on_progress(self.state)

    def _run(self) -> None:
        try:
            self._result = self._build(self._progress)
        except BaseException as err:          # noqa: BLE001 - reported to every waiter
            self._error = err
        finally:
            self.state.finished = time.monotonic()
            self._done.set()

    @property
    def ready(self) -> bool:
        return self._done.is_set() and self._error is None

    def wait(self, timeout: float) -> T:
        """The built object; StartupError after ``timeout`` s of wall time or if the build
        raised (the original error chained)."""
        if not self._done.wait(max(0.0, timeout)):
            raise StartupError(f"the copilot is still starting ({self.state.describe()}); "
                               f"gave up after {timeout:g} s")
        if self._error is not None:
            raise StartupError(f"the copilot could not start: {self._error}") from self._error
        assert self._result is not None
        return self._result
