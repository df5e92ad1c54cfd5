"""One JSON object in a file shared by processes: locked read-modify-write, atomic replace.

Writes take an exclusive lock (fcntl.flock on FILE.lock), re-read the file, change it and
replace it atomically (a temporary file, fsync, os.replace): a crash or kill -9 at any
moment leaves the old or the new file, never a corrupt one, and two writers lose nothing.
Reads take no lock and create nothing (the file is only ever replaced whole).

A file bound to a map (``map_hash``: the map's :attr:`~..map.osm_map.OsmAgMap.content_hash`)
records that hash under :data:`MAP_KEY` with every write, and :meth:`LockedJsonFile.claim`
reads it back only for that map: a file made on another map is set aside beside itself
(``FILE.map-HASH``), never deleted, never applied. A file from before the hash was recorded
is applied only when the caller finds every id it names in this map, else set aside too
(``FILE.map-unknown``). docs/ROS.md, "What survives a restart".
"""
from __future__ import annotations

import fcntl
import json
import os
import tempfile
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Type

from ...errors import OsmAgError

Doc = Dict[str, Any]
MAP_KEY = "map_hash"        # the content hash of the map a state file was made on
MAX_ITEMS_SHOWN = 8         # items named in a restored line (then "... and N more")


def short(map_hash: str) -> str:
    """A map hash as people read it (its first 12 hex digits)."""
    return map_hash[:12] or "(none)"


@dataclass(frozen=True)
class Restored:
    """What a state file gave back at start (the nodes log it; the core only tells)."""

    what: str                         # "events", "experience records", ...
    path: str                         # "" : kept in memory only
    count: int = 0
    items: Tuple[str, ...] = ()       # a short description of each, e.g. "n1:office until ..."
    warning: str = ""                 # the file was set aside: why, where (both map hashes)
    cleared: str = ""                 # the file clear_events set aside ("": not cleared)

    def line(self) -> str:
        """``N WHAT restored from FILE: ITEM, ITEM, ... and K more``."""
        where = self.path or "memory only (no file)"
        if self.cleared:
            return f"{self.count} {self.what} cleared at start: {self.path} set aside as " \
                   f"{self.cleared}; starting with none"
        text = f"{self.count} {self.what} restored from {where}"
        shown = list(self.items[:MAX_ITEMS_SHOWN])
        if len(self.items) > len(shown):
            shown.append(f"... and {len(self.items) - len(shown)} more")
        return text + (": " + ", ".join(shown) if shown else "")


@dataclass(frozen=True)
class Claim:
    """How a state file met the map at start: the data to apply, or why it was set aside."""

    doc: Doc
    warning: str = ""
    aside: str = ""


class LockedJsonFile:
    """A JSON object on disk; ``error`` is raised (one line) when it cannot be used."""

    def __init__(self, path: str, error: Type[OsmAgError], what: str, map_hash: str = "",
                 map_name: str = "") -> None:
        """``map_hash`` binds the file to a map (every write records it; "": unbound)."""
        self.path = Path(path).expanduser()
        self.error, self.what = error, what
        self.map_hash, self.map_name = map_hash, map_name
        self.warnings: List[str] = []       # files of another map set aside by a write

    def read(self) -> Doc:
        """The object without its map hash, ``{}`` when there is no file yet (nothing is
        created)."""
        doc = self._read_raw()
        doc.pop(MAP_KEY, None)
        return doc

    def claim(self, unknown_ids: Optional[Callable[[Doc], Sequence[str]]] = None) -> Claim:
        """The file's object if it belongs to this map, else ``{}`` and the file set aside.

        It belongs when it records this map's hash, or records none and ``unknown_ids``
        (given the object) finds no id this map lacks; without ``unknown_ids`` a file with
        no hash cannot be checked and is set aside. An unbound file is always read."""
        raw = self._read_raw()
        why, suffix = self._foreign(raw, unknown_ids)
        if not why:
            raw.pop(MAP_KEY, None)
            return Claim(raw)
        with self._locked():                  # decided again: another writer may have won
            raw = self._read_raw()
            why, suffix = self._foreign(raw, unknown_ids)
            if not why:
                raw.pop(MAP_KEY, None)
                return Claim(raw)
            aside = self._move_aside(suffix)
        return Claim({}, f"{self.what} file {self.path} {why}: not applied, set aside as "
                         f"{aside} (nothing deleted)", str(aside))

    def set_aside(self, suffix: Optional[str] = None) -> str:
        """Move the file beside itself (``FILE.SUFFIX``, default ``cleared-TIME``; never
        over another file); returns the new path, "" when there was no file."""
        suffix = suffix or "cleared-" + datetime.now().strftime("%Y%m%dT%H%M%S")
        if not self.path.exists():
            return ""
        with self._locked():
            return str(self._move_aside(suffix)) if self.path.exists() else ""

    def _foreign(self, raw: Doc, unknown_ids: Optional[Callable[[Doc], Sequence[str]]]
                 ) -> "tuple[str, str]":
        """Why the file is not this map's ("" when it is) and the suffix to set it aside."""
        if not raw or not self.map_hash:
            return "", ""
        made_on = str(raw.get(MAP_KEY, ""))
        this = f"this map {short(self.map_hash)}" + (f" ({self.map_name})"
                                                     if self.map_name else "")
        if made_on == self.map_hash:
            return "", ""
        if made_on:
            return f"was made on map {short(made_on)}, not on {this}", f"map-{short(made_on)}"
        if unknown_ids is None:
            return (f"records no map hash (an older file) and cannot be checked against "
                    f"{this}", "map-unknown")
        doc = dict(raw)
        doc.pop(MAP_KEY, None)
        missing = list(unknown_ids(doc))
        if not missing:
            return "", ""
        more = f" and {len(missing) - 5} more" if len(missing) > 5 else ""
        named = ", ".join(missing[:5]) + more
        return (f"records no map hash (an older file) and names ids {this} lacks ({named})",
                "map-unknown")

    def _move_aside(self, suffix: str) -> Path:
        target = self.path.with_name(f"{self.path.name}.{suffix}")
        n = 1
        while target.exists() or target.is_symlink():
            target = self.path.with_name(f"{self.path.name}.{suffix}.{n}")
            n += 1
        try:
            os.rename(self.path, target)
        except OSError as err:
            raise self.error(f"cannot set {self.what} file {self.path} aside: {err}") from err
        return target

    def _locked(self) -> "_Lock":
        return _Lock(Path(str(self.path) + ".lock"))

    def _read_raw(self) -> Doc:
        if self.path.is_dir():
            raise self.error(f"{self.what} file {self.path} is a directory")
        if not self.path.exists():
            return {}
        try:
            doc = json.loads(self.path.read_text(encoding="utf-8") or "{}")
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
            raise self.error(f"{self.what} file {self.path} is unreadable: "
                             f"{str(err).splitlines()[0]}") from err
        if not isinstance(doc, dict):
            raise self.error(f"{self.what} file {self.path}: expected a JSON object")
        return doc

    def update(self, change: Callable[[Doc], Doc]) -> Doc:
        """Lock, re-read, ``change`` and replace the file; returns the new object. The map
        hash is written with it (this file's, else the one the file had); a file another
        map's process wrote meanwhile is set aside first, not changed."""
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            with self._locked():
                raw = self._read_raw()
                old = str(raw.pop(MAP_KEY, ""))
                if self.map_hash and old and old != self.map_hash:
                    aside = self._move_aside(f"map-{short(old)}")
                    self.warnings.append(f"{self.what} file {self.path} was rewritten on map "
                                         f"{short(old)}: set aside as {aside}")
                    raw = {}
                stamp = self.map_hash or old
                doc = change(raw)
                self._write({**doc, MAP_KEY: stamp} if stamp else doc)
        except OSError as err:
            raise self.error(f"cannot write {self.what} file {self.path}: {err}") from err
        return doc

    def _write(self, doc: Doc) -> None:
        fd, tmp = tempfile.mkstemp(prefix=self.path.name + ".", suffix=".tmp",
                                   dir=str(self.path.parent))
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                json.dump(doc, fh, indent=1, sort_keys=True)
                fh.flush()
                os.fsync(fh.fileno())
            os.replace(tmp, self.path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise


class _Lock:
    """An exclusive flock on FILE.lock for a ``with`` block."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.fh: Any = None

    def __enter__(self) -> "_Lock":
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.fh = open(self.path, "a+")
        fcntl.flock(self.fh, fcntl.LOCK_EX)
        return self

    def __exit__(self, *_exc: object) -> None:
        fcntl.flock(self.fh, fcntl.LOCK_UN)
        self.fh.close()
