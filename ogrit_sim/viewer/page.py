"""One self-contained HTML file: the page template with its script, style and data inline.

The named arrays of a view (:meth:`ogrit_sim.viewer.trace.Trace.arrays`,
:func:`ogrit_sim.viewer.geometry.map_arrays`) are packed into one little-endian buffer (each array
aligned to 8 bytes), compressed with zlib (deflate, which the browser's own
``DecompressionStream("deflate")`` reads) and embedded as base64; a JSON manifest names each
array's type, offset and length, beside the view's description. The template
(``static/viewer.html``) takes the style (``viewer.css``), the script (``viewer.js``), the JSON
and the data at its four placeholders. Nothing is fetched when the page opens.
"""

from __future__ import annotations

import base64
import json
import zlib
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from recognizer.atomic import json_safe, write_text

FORMAT = "ogrit-sim/view/1"
_DTYPES = {"int8": "Int8Array", "uint8": "Uint8Array", "int16": "Int16Array", "uint16": "Uint16Array",
           "int32": "Int32Array", "uint32": "Uint32Array", "float32": "Float32Array", "float64": "Float64Array"}
_SLOTS = ("/*__VIEWER_CSS__*/", "/*__VIEWER_JS__*/", "__VIEWER_META__", "__VIEWER_DATA__")


def pack(arrays: Mapping[str, np.ndarray], level: int = 9) -> tuple[bytes, dict[str, list]]:
    """(zlib-compressed buffer, manifest ``{name: [typed-array name, byte offset, length]}``)."""
    parts, manifest, offset = [], {}, 0
    for name, a in arrays.items():
        a = np.ascontiguousarray(a)
        kind = a.dtype.name
        if kind not in _DTYPES:
            raise TypeError(f"array {name!r}: dtype {kind} cannot be embedded (use one of {', '.join(_DTYPES)})")
        raw = a.astype(a.dtype.newbyteorder("<"), copy=False).tobytes()
        pad = (-offset) % 8
        parts.append(b"\0" * pad)
        offset += pad
        manifest[name] = [_DTYPES[kind], offset, int(a.size)]
        parts.append(raw)
        offset += len(raw)
    return zlib.compress(b"".join(parts), level), manifest


def unpack(blob: bytes, manifest: Mapping[str, list]) -> dict[str, np.ndarray]:
    """The arrays of :func:`pack` back (what the page's script does; for tests)."""
    raw = zlib.decompress(blob)
    back = {v: k for k, v in _DTYPES.items()}
    return {name: np.frombuffer(raw, dtype=np.dtype(back[t]).newbyteorder("<"), count=n, offset=off)
            for name, (t, off, n) in manifest.items()}


def _static(name: str) -> str:
    return resources.files("ogrit_sim.viewer").joinpath("static", name).read_text(encoding="utf-8")


def _script_safe(text: str) -> str:
    """Text that cannot end the ``<script>`` element it is embedded in."""
    return text.replace("</", "<\\/").replace("<!--", "<\\!--")


def render(meta: Mapping[str, Any], arrays: Mapping[str, np.ndarray]) -> str:
    """The page (HTML text) of a view: ``meta`` (JSON-ready description) and its ``arrays``."""
    blob, manifest = pack(arrays)
    doc = {"format": FORMAT, **json_safe(dict(meta)), "arrays": manifest}
    text = _static("viewer.html")
    for slot in _SLOTS:
        if text.count(slot) != 1:
            raise RuntimeError(f"viewer template: placeholder {slot} must appear once")
    fills = {_SLOTS[0]: _static("viewer.css"), _SLOTS[1]: _script_safe(_static("viewer.js")),
             _SLOTS[2]: _script_safe(json.dumps(doc, separators=(",", ":"), allow_nan=False)),
             _SLOTS[3]: base64.b64encode(blob).decode("ascii")}
    head, out = text, []
    for slot in sorted(_SLOTS, key=text.index):  # in order: a fill that holds a slot's text is left alone
        before, _, head = head.partition(slot)
        out += [before, fills[slot]]
    out.append(head)
    return "".join(out)


def document(trace, road_map, *, title: str, source: Mapping[str, Any]) -> tuple[dict[str, Any], dict]:
    """The description and arrays of a view: the map (:func:`~ogrit_sim.viewer.geometry.map_arrays`)
    and the ``trace`` (:class:`~ogrit_sim.viewer.trace.Trace`), with a ``title`` and what the
    ``source`` was (shown in the page's header and info panel)."""
    from ogrit_sim.viewer.geometry import map_arrays

    map_arr, map_meta = map_arrays(road_map, trace.scenario, trace.origin)
    arrays, meta = trace.arrays()
    return {"title": title, "scenario": trace.scenario.name, "source": dict(source), "map": map_meta,
            **meta}, {**map_arr, **arrays}


def write_view(path: str | Path, trace, road_map, *, title: str, source: Mapping[str, Any]) -> Path:
    """Write the page of ``trace`` atomically to ``path`` (see :func:`document`); returns the path."""
    meta, arrays = document(trace, road_map, title=title, source=source)
    text = render(meta, arrays)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    return write_text(path, text)


__all__ = ["FORMAT", "pack", "unpack", "render", "document", "write_view"]
