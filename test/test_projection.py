"""WGS84 -> local frame: millimetre accuracy against an independent geodesic."""
import math

import pytest

from osmag_copilot.map.projection import LocalFrame


def vincenty(lat1, lon1, lat2, lon2):
    """Geodesic distance on WGS84 (Vincenty's inverse formula), metres."""
    a, f = 6378137.0, 1 / 298.257223563
    b = (1 - f) * a
    L = math.radians(lon2 - lon1)
    U1 = math.atan((1 - f) * math.tan(math.radians(lat1)))
    U2 = math.atan((1 - f) * math.tan(math.radians(lat2)))
    sU1, cU1, sU2, cU2 = math.sin(U1), math.cos(U1), math.sin(U2), math.cos(U2)
    lam = L
    for _ in range(200):
        sl, cl = math.sin(lam), math.cos(lam)
        ss = math.hypot(cU2 * sl, cU1 * sU2 - sU1 * cU2 * cl)
        cs = sU1 * sU2 + cU1 * cU2 * cl
        sigma = math.atan2(ss, cs)
        sa = cU1 * cU2 * sl / ss
        c2a = 1 - sa * sa
        c2sm = cs - 2 * sU1 * sU2 / c2a if c2a else 0.0
        C = f / 16 * c2a * (4 + f * (4 - 3 * c2a))
        prev = lam
        lam = L + (1 - C) * f * sa * (sigma + C * ss * (c2sm + C * cs * (-1 + 2 * c2sm ** 2)))
        if abs(lam - prev) < 1e-13:
            break
    u2 = c2a * (a * a - b * b) / (b * b)
    A = 1 + u2 / 16384 * (4096 + u2 * (-768 + u2 * (320 - 175 * u2)))
    B = u2 / 1024 * (256 + u2 * (-128 + u2 * (74 - 47 * u2)))
    ds = B * ss * (c2sm + B / 4 * (cs * (-1 + 2 * c2sm ** 2) - B / 6 * c2sm *
                                   (-3 + 4 * ss ** 2) * (-3 + 4 * c2sm ** 2)))
    return b * A * (sigma - ds)


@pytest.mark.parametrize("lat0, lon0", [(31.17948, 121.59140), (48.26, 11.67), (0.0, 0.0),
                                        (-33.9, 18.4), (64.1, -21.9)])
def test_distances_match_the_geodesic_to_a_millimetre(lat0, lon0):
    frame = LocalFrame(lat0, lon0)
    for dlat, dlon in [(0.009, 0.0), (0.0, 0.011), (0.006, -0.007), (-0.008, 0.009)]:
        lat, lon = lat0 + dlat, lon0 + dlon
        x, y = frame.to_local(lat, lon)
        assert math.hypot(x, y) == pytest.approx(vincenty(lat0, lon0, lat, lon), abs=1e-3)
        # and between two non-anchor points ~1.4 km apart
        x2, y2 = frame.to_local(lat0 - dlat, lon0 - dlon)
        assert math.hypot(x - x2, y - y2) == pytest.approx(
            vincenty(lat, lon, lat0 - dlat, lon0 - dlon), abs=1e-3)


def test_axes_are_east_and_north_and_round_trip():
    frame = LocalFrame(31.0, 121.0)
    x, y = frame.to_local(31.0, 121.001)
    assert x > 90 and abs(y) < 0.01
    x, y = frame.to_local(31.001, 121.0)
    assert y > 100 and abs(x) < 1e-6
    lat, lon = frame.to_wgs84(123.456, -654.321)
    assert frame.to_local(lat, lon) == pytest.approx((123.456, -654.321), abs=1e-6)
