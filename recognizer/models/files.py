"""Model files: versioned JSON documents that load back to identical predictions.

A file is ``{"format": "ogrit-sim-model", "version": 1, "model": NAME, "params": {...},
"trees": STATE}``; reading checks the header, the model name (the registry), every
parameter (the model's :meth:`~recognizer.models.base.GoalRecognitionModel.validate_params`)
and the learned state. A missing, corrupt, truncated, too deeply nested or foreign file
raises :class:`~recognizer.models.base.ModelFileError` naming the file.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from recognizer.models.base import FILE_FORMAT, FILE_VERSION, GoalRecognitionModel, ModelError, ModelFileError
from recognizer.models.registry import make_model

MAX_FILE_BYTES = 512 * 1024 * 1024
"""Largest model file read [bytes]."""
MAX_NESTING = 64
"""Deepest JSON nesting accepted in a model file (trees are flat node arrays)."""


def check_file_header(data: Any, source: str) -> None:
    """Raise :class:`ModelFileError` unless ``data`` is an object with this project's
    ``format`` and a supported ``version`` (``source`` names the file in the message)."""
    if not isinstance(data, dict) or data.get("format") != FILE_FORMAT:
        raise ModelFileError(f"{source}: not an ogrit-sim model file (no \"format\": \"{FILE_FORMAT}\")")
    if data.get("version") != FILE_VERSION:
        raise ModelFileError(f"{source}: model file version {data.get('version')!r} is not supported "
                             f"(this ogrit-sim reads version {FILE_VERSION})")


def _nesting(text: str) -> int:
    """Deepest bracket nesting of a JSON text, outside strings (a linear scan, no recursion)."""
    depth = best = 0
    in_str = esc = False
    for ch in text:
        if in_str:
            if esc:
                esc = False
            elif ch == "\\":
                esc = True
            elif ch == '"':
                in_str = False
        elif ch == '"':
            in_str = True
        elif ch in "[{":
            depth += 1
            best = max(best, depth)
        elif ch in "]}":
            depth -= 1
    return best


def read_model_json(path: Path) -> Any:
    """The JSON content of model file ``path`` (ModelFileError if absent, too large, too deep or not JSON)."""
    if not path.is_file():
        raise ModelFileError(f"{path}: no such model file")
    if path.stat().st_size > MAX_FILE_BYTES:
        raise ModelFileError(f"{path}: {path.stat().st_size} bytes is larger than a model file can be")
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as e:
        raise ModelFileError(f"{path}: corrupt or truncated model file (not UTF-8 text: {e})") from None
    if _nesting(text) > MAX_NESTING:
        raise ModelFileError(f"{path}: JSON nested deeper than {MAX_NESTING} levels: not a model file")
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise ModelFileError(f"{path}: corrupt or truncated model file (not valid JSON: {e})") from None


def model_from_dict(data: Any, source: str = "<model>") -> GoalRecognitionModel:
    """Rebuild a model from :meth:`GoalRecognitionModel.to_dict` output (strictly checked)."""
    check_file_header(data, source)
    missing = [k for k in ("model", "params", "trees") if k not in data]
    if missing or not isinstance(data["params"], dict):
        raise ModelFileError(f"{source}: model file lacks key(s) {missing} or 'params' is not an object")
    if not isinstance(data["model"], str):
        raise ModelFileError(f"{source}: 'model' must be a model name, got {data['model']!r}")
    try:
        model = make_model(data["model"], **data["params"])
        model.validate_params()
    except ModelError as e:
        raise ModelFileError(f"{source}: {e}") from None
    except (TypeError, ValueError) as e:
        raise ModelFileError(f"{source}: bad model parameters: {e}") from None
    model._set_state(data["trees"], source)
    return model


def load_model(path: str | Path) -> GoalRecognitionModel:
    """Read a model written by :meth:`GoalRecognitionModel.save`."""
    path = Path(path)
    return model_from_dict(read_model_json(path), str(path))
