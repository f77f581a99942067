"""SUMO's side of the bridge: pose conversions, the vClass map, the network offset and
the SUMO command line (re-exported by :mod:`ogrit_sim.bridge.simulation`).

>>> from_sumo_pose(10.0, 0.0, 90.0, 4.0)   # heading east, front at x=10
(8.0, 0.0, 0.0)
"""

from __future__ import annotations

import contextlib
import sys
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from ogrit_sim.bridge.sumo_home import sumo_binary
from recognizer.angles import wrap_to_pi
from recognizer.errors import OgritSimError

DEFAULT_STEP_LENGTH = 0.04  # [s]: one frame of inD/rounD (25 Hz)
DEFAULT_LATERAL_RESOLUTION = 0.8  # [m] sublane width when lateral variation is wanted
# Deadlocks at SUMO's junctions (vehicles on a ring and at an entry waiting for each other) are
# broken by letting vehicles ignore a junction blocker that has stood for 10 s; a vehicle stuck for
# SUMO's default 300 s is teleported. (60 s, this project's value until 0.2, teleported drivers
# who were only waiting for a gap: the head of Heckstrasse's minor road waits up to ~2 min for a
# gap in the major road's two directions, as drivers at a stop sign do. With 300 s the 11 scenarios
# teleport no vehicle in 30 min, `ogrit-sim realism <all> --duration 1800 --seed 1`; with 60 s
# rdb5 teleported 9, rdb1 1, Neuweiler 1.) Pass time_to_teleport=-1 to forbid teleports.
DEFAULT_TIME_TO_TELEPORT = 300.0  # [s]
IGNORE_JUNCTION_BLOCKER = 10.0  # [s]

_VCLASS_TO_CLS = {"truck": "truck_bus", "trailer": "truck_bus", "bus": "truck_bus", "coach": "truck_bus",
                  "bicycle": "bicycle", "scooter": "bicycle", "pedestrian": "pedestrian"}  # others: car



class SimulationError(OgritSimError, RuntimeError):
    """The simulation cannot be started, is not running, or a request to it is invalid."""


# --------------------------------------------------------------------------- conversions

def from_sumo_pose(x_front: Any, y_front: Any, angle_deg: Any, length: Any) -> tuple[Any, Any, Any]:
    """SUMO front bumper [m] and navigational angle [deg] -> box centre [m] and heading [rad].

    heading = pi/2 - radians(angle) wrapped to (-pi, pi];
    centre = front - (length/2) * (cos heading, sin heading). Works on scalars or arrays.
    """
    h = wrap_to_pi(np.pi / 2 - np.radians(angle_deg))
    half = np.asarray(length, dtype=float) / 2
    x = np.asarray(x_front, dtype=float) - half * np.cos(h)
    y = np.asarray(y_front, dtype=float) - half * np.sin(h)
    if np.ndim(x) == 0 and np.ndim(h) == 0:
        return float(x), float(y), float(h)
    return x, y, h


def to_sumo_pose(x: Any, y: Any, heading: Any, length: Any) -> tuple[Any, Any, Any]:
    """Box centre [m] and heading [rad] -> SUMO front bumper [m] and navigational angle [deg in [0, 360)].

    The inverse of :func:`from_sumo_pose`. Works on scalars or arrays.
    """
    h = np.asarray(heading, dtype=float)
    half = np.asarray(length, dtype=float) / 2
    xf = np.asarray(x, dtype=float) + half * np.cos(h)
    yf = np.asarray(y, dtype=float) + half * np.sin(h)
    ang = np.mod(90.0 - np.degrees(h), 360.0)
    if np.ndim(xf) == 0:
        return float(xf), float(yf), float(ang) + 0.0
    return xf, yf, ang


def vclass_to_cls(vclass: str) -> str:
    """Map a SUMO vClass to a frame class (``car``, ``truck_bus``, ``bicycle``, ``pedestrian``)."""
    return _VCLASS_TO_CLS.get(vclass, "car")


def net_offset(net_file: str | Path) -> tuple[float, float]:
    """The ``netOffset`` [m] of a ``.net.xml`` (SUMO coords = data coords + offset)."""
    try:
        for _, el in ET.iterparse(str(net_file), events=("start",)):
            if el.tag == "location":
                dx, dy = (float(v) for v in el.get("netOffset", "0,0").split(","))
                return dx, dy
            if el.tag in ("edge", "junction"):
                break
    except (ET.ParseError, ValueError) as e:
        raise SimulationError(f"{net_file}: cannot read <location netOffset>: {e}") from None
    return 0.0, 0.0


# --------------------------------------------------------------------------- command line

def sumo_command(net_file: str | Path, *, seed: int, step_length: float = DEFAULT_STEP_LENGTH,
                 gui: bool = False, route_files: Sequence[str | Path] = (),
                 additional_files: Sequence[str | Path] = (), time_to_teleport: float = DEFAULT_TIME_TO_TELEPORT,
                 lateral_resolution: float | None = None, no_warnings: bool = False,
                 extra_args: Sequence[str] = ()) -> list[str]:
    """The SUMO command line (binary from :func:`ogrit_sim.bridge.sumo_home.sumo_binary`).

    Always passes ``--seed``; ``time_to_teleport=-1`` disables teleports [s] (default
    ``DEFAULT_TIME_TO_TELEPORT``, with ``--ignore-junction-blocker`` to break junction deadlocks);
    ``lateral_resolution`` [m] turns on the sublane model. SUMO writes no files.
    """
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise SimulationError(f"seed must be an integer, got {seed!r}")
    if not step_length > 0:
        raise SimulationError(f"step_length must be positive [s], got {step_length!r}")
    net = Path(net_file)
    if not net.exists():
        raise FileNotFoundError(f"{net}: SUMO network does not exist")
    cmd = [sumo_binary("sumo-gui" if gui else "sumo"), "--net-file", str(net),
           "--seed", str(int(seed)), "--step-length", repr(float(step_length)),
           "--no-step-log", "true", "--duration-log.disable", "true",
           "--time-to-teleport", repr(float(time_to_teleport)), "--collision.action", "warn"]
    if "--ignore-junction-blocker" not in extra_args:  # the caller's value wins
        cmd += ["--ignore-junction-blocker", repr(IGNORE_JUNCTION_BLOCKER)]
    for p in route_files:
        if not Path(p).exists():
            raise FileNotFoundError(f"{p}: route file does not exist")
    if route_files:
        cmd += ["--route-files", ",".join(str(p) for p in route_files)]
    if additional_files:
        cmd += ["--additional-files", ",".join(str(p) for p in additional_files)]
    if lateral_resolution is not None:
        cmd += ["--lateral-resolution", repr(float(lateral_resolution))]
    if no_warnings:
        cmd += ["--no-warnings", "true"]
    if gui:
        cmd += ["--start", "true", "--quit-on-end", "true"]
    return cmd + [str(a) for a in extra_args]


def import_libsumo():
    """The libsumo module, its import-time chatter sent to stderr."""
    with contextlib.redirect_stdout(sys.stderr):  # libsumo prints a pyarrow warning at import
        import libsumo
    return libsumo
