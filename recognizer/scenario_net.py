"""The checks :func:`recognizer.scenario.load_scenario` makes of a scenario's network file.

The network must exist and be a SUMO ``.net.xml`` (XML whose root is ``<net>``), and every
goal must lie within ``MAX_GOAL_OFF_NETWORK`` of the network's boundary (``convBoundary``
of ``<location>`` minus ``netOffset``: the scenario frame). Only the head of the file is
read (up to its ``<location>`` element), and the result is cached per (path, mtime).
"""

from __future__ import annotations

import functools
import math
import xml.etree.ElementTree as ET
from pathlib import Path

MAX_GOAL_OFF_NETWORK = 100.0  # [m] beyond the network's bounding box


class NetworkFileError(ValueError):
    """The network file is missing or not a SUMO network (the message names the file)."""


def _floats(text: str, n: int, what: str) -> tuple[float, ...]:
    vals = tuple(float(v) for v in text.split(","))
    if len(vals) != n or not all(math.isfinite(v) for v in vals):
        raise ValueError(f"{what} {text!r}: expected {n} finite numbers")
    return vals


@functools.lru_cache(maxsize=64)
def _extent(path: str, mtime: float) -> tuple[float, float, float, float] | None:
    """(xmin, ymin, xmax, ymax) [m] of the network in the scenario frame, None without <location>."""
    try:
        for i, (_, el) in enumerate(ET.iterparse(path, events=("start",))):
            if i == 0 and el.tag != "net":
                raise NetworkFileError(f"{path}: root element <{el.tag}>, not <net>: not a SUMO network")
            if el.tag == "location":
                dx, dy = _floats(el.get("netOffset", "0,0"), 2, "netOffset")
                x0, y0, x1, y1 = _floats(el.get("convBoundary", ""), 4, "convBoundary")
                return x0 - dx, y0 - dy, x1 - dx, y1 - dy
            if el.tag in ("edge", "junction", "type"):
                return None
    except ET.ParseError as e:
        raise NetworkFileError(f"{path}: not an XML file ({e}): not a SUMO network") from None
    except ValueError as e:
        if isinstance(e, NetworkFileError):
            raise
        raise NetworkFileError(f"{path}: bad <location>: {e}") from None
    raise NetworkFileError(f"{path}: no <net> content: not a SUMO network")


def network_extent(path: Path) -> tuple[float, float, float, float] | None:
    """The network's bounding box in the scenario frame [m] (see the module docstring)."""
    path = Path(path)
    if not path.is_file():
        raise NetworkFileError(f"{path}: network file does not exist")
    if path.suffix == ".gz":
        return None  # compressed networks: SUMO reads them; no cheap check here
    return _extent(str(path), path.stat().st_mtime)


def goal_off_network(extent: tuple[float, float, float, float], x: float, y: float) -> float:
    """Distance [m] from (x, y) to the bounding box ``extent`` (0 inside)."""
    x0, y0, x1, y1 = extent
    return math.hypot(max(x0 - x, 0.0, x - x1), max(y0 - y, 0.0, y - y1))
