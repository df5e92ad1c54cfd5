"""One JSON object in a file shared by processes: locked read-modify-write, atomic replace.

Writes take an exclusive lock (fcntl.flock on FILE.lock), re-read the file, change it and
replace it atomically (a temporary file, fsync, os.replace): a crash or kill -9 at any
moment leaves the old or the new file, never a corrupt one, and two writers lose nothing.
Reads take no lock and create nothing (the file is only ever replaced whole).
"""
from __future__ import annotations

import fcntl
import json
import os
import tempfile
from pathlib import Path
from typing import Any, Callable, Dict, Type

from ..errors import OsmAgError

Doc = Dict[str, Any]


class LockedJsonFile:
    """A JSON object on disk; ``error`` is raised (one line) when it cannot be used."""

    def __init__(self, path: str, error: Type[OsmAgError], what: str) -> None:
        self.path = Path(path).expanduser()
        self.error, self.what = error, what

    def read(self) -> Doc:
        """The object, ``{}`` when there is no file yet (nothing is created)."""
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
        """Lock, re-read, ``change`` and replace the file; returns the new object."""
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            with open(str(self.path) + ".lock", "a+") as lock:
                fcntl.flock(lock, fcntl.LOCK_EX)
                try:
                    doc = change(self.read())
                    self._write(doc)
                finally:
                    fcntl.flock(lock, fcntl.LOCK_UN)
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
