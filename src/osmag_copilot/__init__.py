"""osmag_copilot: LiDAR navigation on osmAG maps with an LLM as copilot (ROS-free core)."""
from .area import Area, AreaType, VerticalKind
from .defects import Defect, Severity
from .errors import CacheError, MapError, OsmAgError, UnknownNameError
from .loader import MapLoadError, load, parse
from .osmag_map import OsmAgMap
from .passage import Passage, PassageType

__all__ = [
    "Area", "AreaType", "CacheError", "Defect", "MapError", "MapLoadError", "OsmAgError",
    "OsmAgMap", "Passage", "PassageType", "Severity", "UnknownNameError", "VerticalKind",
    "load", "parse",
]
__version__ = "0.1.0"
