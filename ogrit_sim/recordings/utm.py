"""WGS84 latitude/longitude -> UTM easting/northing (Krueger series, to ~1 mm in-zone)."""

from __future__ import annotations

import math

_A = 6378137.0  # [m] WGS84 semi-major axis
_F = 1 / 298.257223563  # [-] WGS84 flattening
_K0 = 0.9996  # [-] UTM scale factor on the central meridian


def utm_zone(lon: float) -> int:
    """UTM zone number of a longitude [deg] (no Norway/Svalbard exceptions)."""
    return int((lon + 180.0) // 6.0) % 60 + 1


def latlon_to_utm(lat: float, lon: float, zone: int | None = None) -> tuple[float, float]:
    """UTM (easting, northing) [m] of a point given in degrees (northern hemisphere frame)."""
    zone = utm_zone(lon) if zone is None else zone
    n = _F / (2 - _F)
    big_a = _A / (1 + n) * (1 + n * n / 4 + n ** 4 / 64)
    alpha = (n / 2 - 2 * n * n / 3 + 5 * n ** 3 / 16, 13 * n * n / 48 - 3 * n ** 3 / 5, 61 * n ** 3 / 240)
    phi, lam = math.radians(lat), math.radians(lon - (zone * 6 - 183))
    e2n = 2 * math.sqrt(n) / (1 + n)
    t = math.sinh(math.atanh(math.sin(phi)) - e2n * math.atanh(e2n * math.sin(phi)))
    xi, eta = math.atan2(t, math.cos(lam)), math.atanh(math.sin(lam) / math.sqrt(1 + t * t))
    east = eta + sum(a * math.cos(2 * j * xi) * math.sinh(2 * j * eta) for j, a in enumerate(alpha, 1))
    north = xi + sum(a * math.sin(2 * j * xi) * math.cosh(2 * j * eta) for j, a in enumerate(alpha, 1))
    return 500000.0 + _K0 * big_a * east, (0.0 if lat >= 0 else 10_000_000.0) + _K0 * big_a * north
