"""Defects found while loading a map: every one names its element and says what happened."""
from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import List


class Severity(str, Enum):
    ERROR = "error"        # the element (or the file) could not be used
    WARNING = "warning"    # repaired or interpreted; the element is used


@dataclass(frozen=True)
class Defect:
    code: str
    element: str           # "way -123", "node -5", "file"
    name: str              # the element's name tag, "" if none
    message: str           # one sentence
    severity: Severity = Severity.WARNING


class DefectLog:
    """Collects defects in the order found."""

    def __init__(self) -> None:
        self.items: List[Defect] = []

    def error(self, code: str, element: str, name: str, message: str) -> None:
        self.items.append(Defect(code, element, name, message, Severity.ERROR))

    def warn(self, code: str, element: str, name: str, message: str) -> None:
        self.items.append(Defect(code, element, name, message, Severity.WARNING))
