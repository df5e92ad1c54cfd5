"""WGS84 to a local metric frame (east, north) anchored at one point of the map.

The exact ellipsoidal East-North-Up tangent plane: latitude/longitude go to ECEF on the
WGS84 ellipsoid and are rotated into the anchor's tangent plane. Over a campus (a few km)
horizontal distances in this frame differ from geodesic ones by far less than a millimetre,
unlike UTM, whose scale factor (0.9996 and up) stretches 1 km by up to 40 cm.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Tuple

_A = 6378137.0                 # WGS84 semi-major axis (m)
_F = 1.0 / 298.257223563       # WGS84 flattening
_E2 = _F * (2.0 - _F)          # first eccentricity squared


def _ecef(lat_deg: float, lon_deg: float) -> Tuple[float, float, float]:
    lat, lon = math.radians(lat_deg), math.radians(lon_deg)
    n = _A / math.sqrt(1.0 - _E2 * math.sin(lat) ** 2)
    return (n * math.cos(lat) * math.cos(lon),
            n * math.cos(lat) * math.sin(lon),
            n * (1.0 - _E2) * math.sin(lat))


@dataclass(frozen=True)
class LocalFrame:
    """A tangent-plane frame at (lat0, lon0): x east, y north, metres (REP-103 'map')."""

    lat0: float
    lon0: float

    def to_local(self, lat: float, lon: float) -> Tuple[float, float]:
        """Project WGS84 degrees to (x east, y north) metres."""
        x0, y0, z0 = _ecef(self.lat0, self.lon0)
        x, y, z = _ecef(lat, lon)
        dx, dy, dz = x - x0, y - y0, z - z0
        sl, cl = math.sin(math.radians(self.lat0)), math.cos(math.radians(self.lat0))
        so, co = math.sin(math.radians(self.lon0)), math.cos(math.radians(self.lon0))
        east = -so * dx + co * dy
        north = -sl * co * dx - sl * so * dy + cl * dz
        return east, north

    def to_wgs84(self, east: float, north: float) -> Tuple[float, float]:
        """Inverse of :meth:`to_local` for points on the ellipsoid (Newton iteration)."""
        lat, lon = self.lat0, self.lon0
        for _ in range(8):
            e, n = self.to_local(lat, lon)
            # derivatives of the local frame per degree at the current point
            d = 1e-6
            e_lat, n_lat = self.to_local(lat + d, lon)
            e_lon, n_lon = self.to_local(lat, lon + d)
            j11, j12 = (e_lat - e) / d, (e_lon - e) / d
            j21, j22 = (n_lat - n) / d, (n_lon - n) / d
            det = j11 * j22 - j12 * j21
            re, rn = east - e, north - n
            lat += (j22 * re - j12 * rn) / det
            lon += (-j21 * re + j11 * rn) / det
            if abs(re) + abs(rn) < 1e-6:
                break
        return lat, lon
