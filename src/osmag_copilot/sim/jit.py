"""Compiled inner loops of the simulator (numba), numpy where numba is missing.

The LiDAR's sphere tracing and the controller's trajectory scoring are loops of plain
arithmetic over arrays; numba compiles them to machine code at their first call (cached
on disk beside the source, or in numba's user cache when that is read-only). They compute
what the numpy forms compute, to the bit: no fast-math (so no fused multiply-add or
reassociation), float32 where numpy works in float32, and every sine, cosine and
``hypot`` still numpy's. A run is the same with or without numba.

numba is imported only when a compiled loop first runs, so nodes that never simulate do
not load it. ``OSMAG_NO_JIT=1`` (or numba not installed) keeps the numpy forms.
"""
from __future__ import annotations

import importlib.util
import logging
import os
from typing import Any, Callable, Optional

LOG = logging.getLogger(__name__)


def enabled() -> bool:
    """Whether the compiled loops run: numba installed and ``OSMAG_NO_JIT`` not set."""
    if os.environ.get("OSMAG_NO_JIT", "") not in ("", "0"):
        return False
    return importlib.util.find_spec("numba") is not None


def compiled(fn: Callable[..., Any]) -> Optional[Callable[..., Any]]:
    """``fn`` compiled in nopython mode at its first call, or None when not ``enabled``.
    The plain ``fn`` stays importable: it is the reference the tests compare against."""
    if not enabled():
        return None
    jitted: Optional[Callable[..., Any]] = None

    def call(*args: Any) -> Any:
        nonlocal jitted
        if jitted is None:
            jitted = _jit(fn)
        return jitted(*args)
    call.__doc__, call.__name__ = fn.__doc__, fn.__name__
    return call


def _jit(fn: Callable[..., Any]) -> Callable[..., Any]:
    try:
        import numba
    except Exception as err:           # a broken install: the plain loop, same values
        LOG.warning("numba does not import (%s): %s runs as plain Python, slowly; "
                    "set OSMAG_NO_JIT=1 for the numpy form", err, fn.__name__)
        return fn
    try:
        return numba.njit(cache=True, nogil=True)(fn)
    except RuntimeError:               # no writable cache directory: compile per process
        return numba.njit(nogil=True)(fn)
