"""Exceptions of the osmag_copilot core: one base class, one subclass per subsystem."""
from typing import Sequence


class OsmAgError(Exception):
    """Base of every error the core raises on purpose."""


class MapError(OsmAgError):
    """The map cannot be used (nothing navigable, unreadable file)."""


class UnknownNameError(OsmAgError):
    """A user-typed area or passage name does not resolve to exactly one element."""

    def __init__(self, message: str, candidates: Sequence[str] = ()) -> None:
        super().__init__(message)
        self.candidates = tuple(candidates)


class CacheError(OsmAgError):
    """A distance cache file is unreadable or belongs to another map."""


class WorldError(OsmAgError):
    """A simulator world file is malformed or names what the map does not hold."""
