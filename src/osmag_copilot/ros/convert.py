"""Conversions between the core's types and ROS messages. No logic beyond the mapping."""
from __future__ import annotations

import math
from typing import Iterable, Sequence, Tuple

import numpy as np
import rospy
from geometry_msgs.msg import Point, Pose, PoseStamped, Quaternion
from nav_msgs.msg import MapMetaData, OccupancyGrid, Path
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from ..planning.map_server import MarkerSpec
from ..planning.occupancy_grid import OccupancyGrid as CoreGrid


def yaw_to_quaternion(yaw: float) -> Quaternion:
    return Quaternion(0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))


def quaternion_to_yaw(q: Quaternion) -> float:
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def pose(x: float, y: float, yaw: float, z: float = 0.0) -> Pose:
    return Pose(Point(x, y, z), yaw_to_quaternion(yaw))


def metadata(grid: CoreGrid, elevation: float, stamp: rospy.Time) -> MapMetaData:
    info = MapMetaData()
    info.map_load_time = stamp
    info.resolution = grid.resolution
    info.width, info.height = grid.width, grid.height
    info.origin = pose(grid.origin[0], grid.origin[1], 0.0, elevation)
    return info


def grid_to_msg(grid: CoreGrid, frame_id: str, stamp: rospy.Time,
                elevation: float) -> OccupancyGrid:
    """REP-103 grid: row-major from the origin cell, values 0/100/-1."""
    msg = OccupancyGrid()
    msg.header.frame_id, msg.header.stamp = frame_id, stamp
    msg.info = metadata(grid, elevation, stamp)
    msg.data = grid.data.astype(np.int8).ravel().tolist()
    return msg


def grid_from_msg(msg: OccupancyGrid, level: str) -> CoreGrid:
    data = np.asarray(msg.data, dtype=np.int8).reshape(msg.info.height, msg.info.width)
    o = msg.info.origin.position
    return CoreGrid(data, float(msg.info.resolution), (float(o.x), float(o.y)), level)


def path_to_msg(points: np.ndarray, frame_id: str, stamp: rospy.Time) -> Path:
    msg = Path()
    msg.header.frame_id, msg.header.stamp = frame_id, stamp
    yaws = np.arctan2(np.diff(points[:, 1], append=points[-1:, 1]),
                      np.diff(points[:, 0], append=points[-1:, 0])) if len(points) else np.zeros(0)
    for (x, y), yaw in zip(points, yaws):
        ps = PoseStamped()
        ps.header = msg.header
        ps.pose = pose(float(x), float(y), float(yaw))
        msg.poses.append(ps)
    return msg


_KINDS = {"line_strip": Marker.LINE_STRIP, "line_list": Marker.LINE_LIST,
          "triangle_list": Marker.TRIANGLE_LIST, "text": Marker.TEXT_VIEW_FACING}


def markers_to_msg(specs: Iterable[MarkerSpec], frame_id: str,
                   stamp: rospy.Time, frame_locked: bool = False) -> MarkerArray:
    """A MarkerArray that first deletes the previous markers, then draws these.
    ``frame_locked``: rviz moves them with their frame (a marker in ``base_link``)."""
    out = MarkerArray()
    clear = Marker()
    clear.header.frame_id, clear.action = frame_id, Marker.DELETEALL
    out.markers.append(clear)
    for s in specs:
        m = Marker()
        m.header.frame_id, m.header.stamp = frame_id, stamp
        m.ns, m.id, m.type, m.action = s.ns, s.id, _KINDS[s.kind], Marker.ADD
        m.pose.orientation.w = 1.0
        m.frame_locked = frame_locked
        m.scale.x = s.width
        if s.kind == "triangle_list":
            m.scale.x = m.scale.y = m.scale.z = 1.0           # the points are in metres
            m.points = [Point(x, y, s.z) for x, y in s.points]
        elif s.kind == "text":
            m.scale.z = s.width
            m.text = s.text
            m.pose.position = Point(s.points[0][0], s.points[0][1], s.z)
        else:
            m.points = [Point(x, y, s.z) for x, y in s.points]
        m.color = ColorRGBA(*s.colour)
        out.markers.append(m)
    return out


def strings(values: Sequence[str]) -> Tuple[str, ...]:
    return tuple(v.strip() for v in values if v and v.strip())
