"""osmag_map_server: publish one floor of an osmAG map as a latched nav_msgs/OccupancyGrid.

A thin shell over osmag_copilot.planning.map_server.MapServerCore; interfaces in docs/ROS.md.
"""

import rospy
from nav_msgs.msg import MapMetaData, OccupancyGrid
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

from osmag_copilot.map.elevation import DEFAULT_FLOOR_HEIGHT, floor_height_of
from osmag_copilot.map.loader import load
from osmag_copilot.errors import OsmAgError
from osmag_copilot.copilot.messages import log_safe
from osmag_copilot.planning.map_server import MapServerCore
from osmag_copilot.ros.checks import guarded
from osmag_copilot.ros.node_start import start_node
from osmag_copilot.ros.convert import grid_to_msg, markers_to_msg, metadata, strings
from osmag_copilot.srv import (ResetMap, ResetMapResponse, RestrictMap,
                               RestrictMapResponse, SetLevel, SetLevelResponse)


class MapServerNode:
    def __init__(self) -> None:
        path = rospy.get_param("~map")
        level = rospy.get_param("~level", None)
        self.frame_id = rospy.get_param("~frame_id", "map")
        osm_map = load(path)
        self.core = MapServerCore(osm_map, None if level in (None, "") else str(level),
                                  float(rospy.get_param("~resolution", 0.05)),
                                  floor_height_of(osm_map, float(rospy.get_param(
                                      "~floor_height", DEFAULT_FLOOR_HEIGHT))),
                                  closed=rospy.get_param("~closed_passages", []),
                                  label_height=float(rospy.get_param("~label_height", 0.0)))
        for d in osm_map.warnings:
            rospy.logdebug("map defect %s %s: %s", d.code, d.name, d.message)
        rospy.loginfo("osmag_map_server: %s, %d areas, %d passages, %d defects, level %s",
                      path, len(osm_map.areas), len(osm_map.passages), len(osm_map.defects),
                      self.core.level)
        self.map_pub = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        self.meta_pub = rospy.Publisher("map_metadata", MapMetaData, queue_size=1, latch=True)
        self.level_pub = rospy.Publisher("map_level", String, queue_size=1, latch=True)
        self.marker_pub = rospy.Publisher("osmag_markers", MarkerArray, queue_size=1,
                                          latch=True)
        rospy.Service("restrict_map", RestrictMap, self.on_restrict)
        rospy.Service("reset_map", ResetMap, self.on_reset)
        rospy.Service("set_level", SetLevel, self.on_set_level)
        if rospy.get_param("~follow_level", True):
            rospy.Subscriber("level", String, self.on_level, queue_size=1)
        self.publish()

    def publish(self) -> MapMetaData:
        stamp = rospy.Time.now()
        grid = self.core.grid()
        msg = grid_to_msg(grid, self.frame_id, stamp, self.core.elevation())
        self.level_pub.publish(String(self.core.level))
        self.map_pub.publish(msg)
        self.meta_pub.publish(msg.info)
        self.marker_pub.publish(markers_to_msg(self.core.markers(), self.frame_id, stamp))
        return msg.info

    def _response(self, cls, ok: bool, message: str, info=None):
        if info is None:
            info = metadata(self.core.grid(), self.core.elevation(), rospy.Time.now())
        return cls(success=ok, message=message, level=self.core.level,
                   resolution=info.resolution, width=info.width, height=info.height,
                   origin=info.origin)

    @guarded(lambda why: RestrictMapResponse(success=False, message=why))
    def on_restrict(self, req):
        try:
            r = self.core.restrict(strings(req.areas), strings(req.passages),
                                   strings(req.infeasible_passages))
        except (OsmAgError, ValueError) as err:
            rospy.logwarn("restrict_map refused: %s", log_safe(str(err)))
            return self._response(RestrictMapResponse, False, str(err))
        info = self.publish()
        return self._response(RestrictMapResponse, True,
                              f"{len(r.areas)} areas free, {len(r.passages)} passages open",
                              info)

    @guarded(lambda why: ResetMapResponse(success=False, message=why))
    def on_reset(self, _req):
        self.core.reset()
        return self._response(ResetMapResponse, True, "full map", self.publish())

    @guarded(lambda why: SetLevelResponse(False, why, ""))
    def on_set_level(self, req) -> SetLevelResponse:
        """Serve another floor (a real robot after an elevator ride): publish its map."""
        level = str(req.level)[:40]
        if level not in self.core.map.levels:
            return SetLevelResponse(False, f"no level {level!r} in the map (levels "
                                    f"{self.core.map.levels})", self.core.level)
        self.core.set_level(level)
        self.publish()                     # published even when unchanged: a fresh map
        return SetLevelResponse(True, f"serving level {level}", self.core.level)

    @guarded()
    def on_level(self, msg: String) -> None:
        try:
            if self.core.set_level(msg.data):
                self.publish()
        except ValueError as err:
            rospy.logwarn_throttle(10.0, f"osmag_map_server: {log_safe(str(err))}")


def main() -> int:
    if not start_node("osmag_map_server"):     # its name is taken by a live node
        return 1
    try:
        MapServerNode()
    except (OsmAgError, ValueError, KeyError) as err:
        rospy.logfatal("osmag_map_server: %s", err)
        return 1
    rospy.spin()
    return 0
