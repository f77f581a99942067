"""Reading SUMO ``.net.xml`` files: the one reader, cached per (file, modification time, internal lanes).

Every module that needs a network's sumolib object (the road map, the demand, the network
builder's checks) reads it here, so a network is parsed once per process.
"""

from __future__ import annotations

import functools
import warnings
from pathlib import Path

from recognizer.errors import OgritSimError


class NetworkFileError(OgritSimError, ValueError):
    """A network file does not exist or is not a readable SUMO network."""


@functools.lru_cache(maxsize=32)
def _read(path: str, mtime_ns: int, internal: bool):
    import sumolib

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "rtree not available" is harmless here
        try:
            return sumolib.net.readNet(path, withInternal=internal)
        except Exception as e:  # sumolib raises xml.sax / ValueError / KeyError on bad files
            raise NetworkFileError(f"{path}: not a readable SUMO network: {type(e).__name__}: {e}") from None


def read_net(path: str | Path, *, internal: bool = True):
    """The ``sumolib.net.Net`` of ``path`` (with junction-internal lanes when ``internal``), cached."""
    p = Path(path).resolve()
    if not p.exists():
        raise NetworkFileError(f"{p}: network file does not exist")
    return _read(str(p), p.stat().st_mtime_ns, bool(internal))
