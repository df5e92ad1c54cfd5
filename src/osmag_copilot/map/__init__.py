"""The osmAG map model: areas, passages, hierarchy, floors, names; loading and writing.

Imports nothing else of the package but :mod:`osmag_copilot.errors`.
"""
from .area import Area, AreaType, VerticalKind
from .defects import Defect, Severity
from .loader import MapLoadError, load, parse
from .osmag_map import OsmAgMap
from .passage import Passage, PassageType

__all__ = ["Area", "AreaType", "Defect", "MapLoadError", "OsmAgMap", "Passage",
           "PassageType", "Severity", "VerticalKind", "load", "parse"]
