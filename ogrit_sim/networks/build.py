"""Building the scenario networks and importing OpenDRIVE maps.

The project's networks are built from compact plain-XML sources in
``networks/src/NAME/``: ``NAME.nod.xml`` and ``NAME.edg.xml`` (required, the edge
file also holds the ``<roundabout>`` declarations) and ``NAME.con.xml`` (optional,
explicit connections, some with custom shapes). :func:`build_network` runs
netconvert with ``--offset.disable-normalization`` so that SUMO x, y equal the
scenario frame (inD/rounD local metres, openDD UTM minus ``map_center_utm``).

:func:`import_opendrive` converts a user's OpenDRIVE map in its own frame and
repairs the dangling links RoadRunner leaves behind (links to roads that are not in
the file): they are dropped, with a :class:`DanglingLinkWarning` naming the roads.

Comparing networks lane by lane is :mod:`ogrit_sim.networks.coverage`; routes and turnarounds
are :mod:`ogrit_sim.networks.topology`.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
import warnings
from dataclasses import dataclass
from pathlib import Path

from recognizer.atomic import atomic_path
from ogrit_sim.bridge import sumo_binary
from recognizer.errors import OgritSimError

#: netconvert options used for every scenario network.
BUILD_OPTIONS: tuple[str, ...] = (
    "--offset.disable-normalization", "true",
    "--no-turnarounds", "true",
    "--junctions.corner-detail", "5",
    "--junctions.limit-turn-speed", "5.5",
    "--junctions.internal-link-detail", "20",
    "--default.junctions.keep-clear", "true",
    "--output.original-names", "false",
    "--no-warnings", "true",
)

#: netconvert options for an OpenDRIVE import that keeps the map's frame.
IMPORT_OPTIONS: tuple[str, ...] = (
    "--offset.disable-normalization", "true",
    "--opendrive.internal-shapes", "true",
    "--opendrive.curve-resolution", "0.5",
    "--output.original-names", "true",
)

_UNKNOWN_ROAD = re.compile(r"(?:incoming road|to-edge|from-edge|outgoing road) '([^']+)' is not known")


class NetworkBuildError(OgritSimError, RuntimeError):
    """A network source is missing or malformed, or netconvert failed on it."""


class DanglingLinkWarning(UserWarning):
    """An imported OpenDRIVE map links to roads that are not in the file; the links were dropped."""


class UnguardedOverlapWarning(UserWarning):
    """A network has junction links on which two cars overlap although SUMO does not make the links
    foes (:func:`ogrit_sim.networks.topology.unguarded_overlaps`): its vehicles drive through each other there."""


@dataclass(frozen=True)
class ImportResult:
    """Outcome of :func:`import_opendrive`: the written net and the unknown roads whose links were dropped."""

    path: Path
    dropped_roads: tuple[str, ...]
    messages: tuple[str, ...]


# --------------------------------------------------------------------------- build

def source_dir(name: str, src_root: Path | None = None) -> Path:
    """Folder of a network's sources: ``networks/src/NAME`` by default."""
    from recognizer.paths import networks_dir

    root = Path(src_root) if src_root is not None else networks_dir() / "src"
    return root / name


def source_files(name: str, src_root: Path | None = None) -> dict[str, Path]:
    """The source files of network ``name`` by kind (``nod``, ``edg``, optional ``con``).

    Raises :class:`NetworkBuildError` naming the missing file.
    """
    d = source_dir(name, src_root)
    if not d.is_dir():
        raise NetworkBuildError(f"network {name!r}: source folder {d} does not exist")
    files = {}
    for kind, required in (("nod", True), ("edg", True), ("con", False)):
        p = d / f"{name}.{kind}.xml"
        if p.exists():
            files[kind] = p
        elif required:
            raise NetworkBuildError(f"network {name!r}: required source file {p} is missing")
    return files


def available_sources(src_root: Path | None = None) -> tuple[str, ...]:
    """Names of the networks that have a source folder, sorted."""
    d = source_dir("", src_root)
    return tuple(sorted(p.name for p in d.iterdir() if p.is_dir())) if d.is_dir() else ()


def _errors(stderr: str) -> list[str]:
    return [ln.strip() for ln in stderr.splitlines() if ln.strip().startswith("Error")]


def _run_netconvert(args: list[str], cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sumo_binary("netconvert"), *args], capture_output=True, text=True, cwd=cwd)


def build_network(name: str, *, src_root: Path | None = None, out_dir: Path | None = None) -> Path:
    """Build ``NAME.net.xml`` from ``src_root/NAME/`` into ``out_dir`` (default: the networks folder).

    The output is written atomically. Returns its path.
    """
    from recognizer.paths import networks_dir

    files = source_files(name, src_root)
    out_dir = Path(out_dir) if out_dir is not None else networks_dir()
    out_dir.mkdir(parents=True, exist_ok=True)
    out = out_dir / f"{name}.net.xml"
    # netconvert writes its options, input and output paths into the net's header comment: run it in
    # a private folder on copies of the sources, by bare file names, so the net names no path of
    # this machine (and the same sources give the same net wherever they are built)
    with tempfile.TemporaryDirectory(prefix=f".{name}.build.", dir=out_dir) as work:
        args = []
        for kind, flag in (("nod", "--node-files"), ("edg", "--edge-files"), ("con", "--connection-files")):
            if kind in files:
                shutil.copyfile(files[kind], Path(work) / files[kind].name)
                args += [flag, files[kind].name]
        proc = _run_netconvert([*args, *BUILD_OPTIONS, "--output-file", out.name], cwd=Path(work))
        if proc.returncode != 0:
            errs = _errors(proc.stderr) or proc.stderr.strip().splitlines()[-3:]
            raise NetworkBuildError(f"network {name!r} ({source_dir(name, src_root)}): netconvert failed: "
                                    + "; ".join(errs))
        built = Path(work) / out.name
        _check_frame(built, name)
        with atomic_path(out, suffix=".net.xml") as tmp:
            shutil.copyfile(built, tmp)
            os.chmod(tmp, 0o644)
    return out


def _check_frame(net_path: Path, name: str) -> None:
    head = net_path.read_text(encoding="utf-8", errors="replace")[:4000]
    m = re.search(r'netOffset="([-\d.]+),([-\d.]+)"', head)
    if m is None or abs(float(m.group(1))) > 1e-6 or abs(float(m.group(2))) > 1e-6:
        raise NetworkBuildError(f"network {name!r}: built net is not in the source frame "
                                f"(netOffset {m.group(0) if m else 'missing'})")


# --------------------------------------------------------------------------- import

def import_opendrive(xodr: Path, out: Path, *, extra_args: tuple[str, ...] = ()) -> ImportResult:
    """Convert an OpenDRIVE map to ``out`` (a ``.net.xml``) in the map's own frame.

    Links to roads that are not in the file (common in RoadRunner exports) are
    dropped with a :class:`DanglingLinkWarning` naming those roads; junction links
    that pass closer than a car's width without being foes are named in an
    :class:`UnguardedOverlapWarning`; any other netconvert error raises
    :class:`NetworkBuildError`.
    """
    xodr, out = Path(xodr), Path(out)
    if not xodr.is_file():
        raise FileNotFoundError(f"{xodr}: OpenDRIVE file does not exist")
    with atomic_path(out, suffix=".net.xml") as tmp:
        base = ["--opendrive-files", str(xodr), *IMPORT_OPTIONS, *extra_args, "--output-file", str(tmp)]
        proc = _run_netconvert(base)
        if proc.returncode != 0:
            errs = _errors(proc.stderr)
            unknown = [e for e in errs if _UNKNOWN_ROAD.search(e)]
            if not errs or len(unknown) != len(errs):
                other = [e for e in errs if not _UNKNOWN_ROAD.search(e)] or proc.stderr.strip().splitlines()[-3:]
                raise NetworkBuildError(f"{xodr}: netconvert cannot import the map: " + "; ".join(other))
            proc = _run_netconvert(base + ["--ignore-errors", "true"])
            if proc.returncode != 0:
                raise NetworkBuildError(f"{xodr}: netconvert failed even when dropping dangling links: "
                                        + "; ".join(_errors(proc.stderr)))
        # netconvert drops links to unknown roads itself when it can (a warning) and after
        # --ignore-errors when it cannot (an error): name them either way
        dropped = tuple(sorted(set(_UNKNOWN_ROAD.findall(proc.stderr)), key=_natural))
        if dropped:
            warnings.warn(f"{xodr}: dropped links to roads that are not in the file: {', '.join(dropped)}",
                          DanglingLinkWarning, stacklevel=2)
        _check_frame(tmp, str(xodr))
        _warn_unguarded(tmp, str(xodr))
        os.chmod(tmp, 0o644)
    msgs = tuple(ln.strip() for ln in proc.stderr.splitlines() if ln.strip().startswith(("Error", "Warning")))
    return ImportResult(out, dropped, msgs)


def _warn_unguarded(net_path: Path, name: str) -> None:
    """:class:`UnguardedOverlapWarning` naming the network's unguarded link pairs, if it has any."""
    import sumolib

    from ogrit_sim.networks.topology import CAR_WIDTH, unguarded_overlaps

    found = unguarded_overlaps(sumolib.net.readNet(str(net_path), withInternal=True, withFoes=True))
    if found:
        pairs = ", ".join(f"{r['a']} / {r['b']} ({r['gap_m']:.2f} m)" for r in found[:4])
        warnings.warn(f"{name}: {len(found)} pair(s) of junction links pass closer than a car's width "
                      f"({CAR_WIDTH:g} m, centre line to centre line) and are not foes, so SUMO's vehicles drive "
                      f"through each other there: {pairs}{' ...' if len(found) > 4 else ''}",
                      UnguardedOverlapWarning, stacklevel=3)


def _natural(s: str):
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", s)]
