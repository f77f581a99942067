"""The model registry: a model joins with one decorator in its own file.

>>> from recognizer.models import available_models
>>> [m for m in ("ogrit", "grit", "ogrit_oracle") if m in available_models()]
['ogrit', 'grit', 'ogrit_oracle']

A user's own recognizer, in the user's own package, registers the same way: either call
:func:`register_model` when the package is imported, or declare an entry point in the
group :data:`ENTRY_POINT_GROUP` (``ogrit_sim.models``) of its ``pyproject.toml``::

    [project.entry-points."ogrit_sim.models"]
    my_model = "my_package.my_module:MyModel"

Without packaging, name the module in the environment variable ``OGRIT_SIM_PLUGINS``
(comma-separated module names, importable from the working folder or ``PYTHONPATH``)::

    OGRIT_SIM_PLUGINS=my_models ogrit-sim experiment within --models ogrit,speed_only --out runs/mine

Entry points and plugin modules are loaded the first time a name is looked up, so the model is
then usable by name from ``ogrit-sim train --model``, every experiment's ``--models`` and the
figures.
"""

from __future__ import annotations

import importlib
import inspect
import os
import sys
from typing import Any, Callable

from recognizer.models.base import GoalRecognitionModel, ModelError

ENTRY_POINT_GROUP = "ogrit_sim.models"
PLUGINS_VARIABLE = "OGRIT_SIM_PLUGINS"
_MODELS: dict[str, type[GoalRecognitionModel]] = {}
_entry_points_loaded = False


def register_model(name: str) -> Callable[[type[GoalRecognitionModel]], type[GoalRecognitionModel]]:
    """Class decorator: register a :class:`GoalRecognitionModel` subclass under ``name`` (sets its ``name``).

    Registering the same class twice is harmless; another class under a taken name is an error.
    """
    if not isinstance(name, str) or not name.isidentifier():
        raise ModelError(f"model name must be an identifier, got {name!r}")

    def deco(cls: type[GoalRecognitionModel]) -> type[GoalRecognitionModel]:
        if not (isinstance(cls, type) and issubclass(cls, GoalRecognitionModel)):
            raise ModelError(f"register_model({name!r}): {cls!r} is not a GoalRecognitionModel subclass")
        old = _MODELS.get(name)
        if old is not None and old.__qualname__ != cls.__qualname__:
            raise ModelError(f"model name {name!r} is taken by {old.__module__}.{old.__qualname__}")
        cls.name = name
        _MODELS[name] = cls
        return cls

    return deco


def _load_entry_points() -> None:
    global _entry_points_loaded
    if _entry_points_loaded:
        return
    _entry_points_loaded = True
    from importlib.metadata import entry_points

    for mod in filter(None, (m.strip() for m in os.environ.get(PLUGINS_VARIABLE, "").split(","))):
        if "" not in sys.path:
            sys.path.insert(0, "")  # the working folder, as `python -m` has it
        try:
            importlib.import_module(mod)  # its @register_model decorators register its models
        except Exception as e:
            raise ModelError(f"{PLUGINS_VARIABLE}: plugin module {mod!r} failed to import: {e}") from None

    for ep in entry_points(group=ENTRY_POINT_GROUP):
        if ep.name in _MODELS:
            continue
        try:
            cls = ep.load()
        except Exception as e:  # a broken plugin must not break the built-in models
            raise ModelError(f"model plugin {ep.name!r} ({ep.value}) failed to load: {e}") from None
        register_model(ep.name)(cls)


def reload_plugins() -> None:
    """Look at the entry points and ``OGRIT_SIM_PLUGINS`` again (e.g. after changing the variable)."""
    global _entry_points_loaded
    _entry_points_loaded = False
    _load_entry_points()


def available_models() -> tuple[str, ...]:
    """Registered model names, built-in ones first in registration order, then plugins."""
    _load_entry_points()
    return tuple(_MODELS)


def model_class(name: str) -> type[GoalRecognitionModel]:
    """The class registered under ``name`` (ModelError naming the known ones otherwise)."""
    cls = _MODELS.get(name)
    if cls is None:
        _load_entry_points()
        cls = _MODELS.get(name)
    if cls is None:
        raise ModelError(f"unknown model {name!r}; known: {', '.join(available_models())}")
    return cls


def make_model(name: str, **params: Any) -> GoalRecognitionModel:
    """A new, unfitted model of registry name ``name``."""
    cls = model_class(name)
    allowed = [p for p in inspect.signature(cls.__init__).parameters if p != "self"]
    unknown = [p for p in params if p not in allowed]
    if unknown:
        raise ModelError(f"model {name!r} has no parameter(s) {', '.join(unknown)}; valid: {', '.join(allowed)}")
    return cls(**params)
