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

Entry points and plugin modules are loaded the first time a model is looked up (never while the
command line is built, so ``ogrit-sim --help`` and commands that need no model work whatever the
variable holds); the model is then usable by name from ``ogrit-sim train --model``, every
experiment's ``--models`` and the figures. A plugin that cannot be loaded (no such module, a syntax
error, an exception or ``sys.exit`` while importing, a name already taken) makes every lookup raise
:class:`PluginError`, one line naming the plugin and the cause (exit code 2 on the command line).

A name belongs to one class, told by its module and qualified name (a plugin class called ``OGRIT``
is not the built-in ``OGRIT``): registering another class under a taken name is an error unless it
says ``register_model(name, replace=True)``, the explicit opt-in to replace a model, built-in or not.
"""

from __future__ import annotations

import importlib
import inspect
import os
import sys
import traceback
import warnings
from typing import Any, Callable

from recognizer.models.base import GoalRecognitionModel, ModelError

ENTRY_POINT_GROUP = "ogrit_sim.models"
PLUGINS_VARIABLE = "OGRIT_SIM_PLUGINS"
_MODELS: dict[str, type[GoalRecognitionModel]] = {}
_plugins_loaded = False
_plugin_errors: list[str] = []


class PluginError(ModelError):
    """A model plugin (``OGRIT_SIM_PLUGINS`` module or ``ogrit_sim.models`` entry point) could not be loaded."""


def _identity(cls: type) -> tuple[str, str]:
    """What makes two classes the same model: module and qualified name (a reloaded module's class is
    the same model; a plugin's class that shares only the ``__qualname__`` of a built-in is not)."""
    return (getattr(cls, "__module__", ""), getattr(cls, "__qualname__", ""))


def _full_name(cls: type) -> str:
    return ".".join(_identity(cls))


def _is_built_in(cls: type) -> bool:
    return _identity(cls)[0].startswith("recognizer.")


def register_model(name: str, *, replace: bool = False
                   ) -> Callable[[type[GoalRecognitionModel]], type[GoalRecognitionModel]]:
    """Class decorator: register a :class:`GoalRecognitionModel` subclass under ``name`` (sets its ``name``).

    Registering the same class twice is harmless (same module and qualified name); another class
    under a taken name is a :class:`ModelError` unless ``replace=True`` (the explicit opt-in to
    replace a model, a built-in one included). An abstract class (one that does not implement
    ``fit``, ``likelihood``, ...) is refused.
    """
    if not isinstance(name, str) or not name.isidentifier():
        raise ModelError(f"model name must be an identifier, got {name!r}")

    def deco(cls: type[GoalRecognitionModel]) -> type[GoalRecognitionModel]:
        if not (isinstance(cls, type) and issubclass(cls, GoalRecognitionModel)):
            raise ModelError(f"register_model({name!r}): {cls!r} is not a GoalRecognitionModel subclass")
        if inspect.isabstract(cls):
            missing = ", ".join(sorted(getattr(cls, "__abstractmethods__", ())))
            raise ModelError(f"register_model({name!r}): {_full_name(cls)} does not implement {missing}")
        old = _MODELS.get(name)
        if old is not None and _identity(old) != _identity(cls) and not replace:
            raise ModelError(f"model name {name!r} is taken by {_full_name(old)}; {_full_name(cls)} cannot take "
                             f"it (register_model({name!r}, replace=True) replaces it)")
        if old is not None and _identity(old) != _identity(cls) and _is_built_in(old):
            warnings.warn(f"model {name!r}: the built-in {_full_name(old)} is replaced by {_full_name(cls)} "
                          "(register_model(..., replace=True))", stacklevel=2)
        cls.name = name
        _MODELS[name] = cls
        return cls

    return deco


def _where(e: BaseException) -> str:
    """`` (FILE line N)`` of the innermost frame of ``e``'s traceback, or ''."""
    frames = [f for f in traceback.extract_tb(e.__traceback__) if not f.filename.startswith("<")]
    return f" ({frames[-1].filename} line {frames[-1].lineno})" if frames else ""


def _cause(e: BaseException, module: str | None = None) -> str:
    """The cause of a failed plugin import in words."""
    if isinstance(e, SystemExit):
        return f"called sys.exit({e.code!r}) while being imported"
    if isinstance(e, ModuleNotFoundError) and module is not None and e.name \
            and (module == e.name or module.startswith(e.name + ".")):
        if module.endswith(".py"):
            return f"not a module name (give the module name {module[:-3]!r}, not a file name)"
        return f"no module named {e.name!r} (importable from the working folder or PYTHONPATH)"
    if isinstance(e, SyntaxError):
        return f"syntax error in {e.filename} line {e.lineno}: {e.msg}"
    if isinstance(e, ModelError):
        return str(e)
    return f"{type(e).__name__}: {e}{_where(e)}"


def _plugin_modules() -> list[str]:
    return [m.strip() for m in os.environ.get(PLUGINS_VARIABLE, "").split(",") if m.strip()]


def _import_plugin(mod: str) -> str | None:
    """Import plugin module ``mod`` (its @register_model decorators register its models); the error or None."""
    what = f"{PLUGINS_VARIABLE} plugin {mod!r}"
    if not all(part.isidentifier() for part in mod.split(".")):
        return f"{what}: not a module name (a dotted name like my_package.my_models)"
    if "" not in sys.path:
        sys.path.insert(0, "")  # the working folder, as `python -m` has it
    try:
        importlib.import_module(mod)
    except KeyboardInterrupt:
        raise
    except BaseException as e:  # SystemExit too: a plugin must not end the command silently
        sys.modules.pop(mod, None)
        return f"{what}: {_cause(e, mod)}"
    return None


def _load_entry_point(ep) -> str | None:
    """Load and register entry point ``ep``; the error or None."""
    what = f"model plugin entry point {ep.name!r} ({ep.value})"
    try:
        cls = ep.load()
        register_model(ep.name)(cls)
    except KeyboardInterrupt:
        raise
    except BaseException as e:
        return f"{what}: {_cause(e)}"
    return None


def load_plugins() -> None:
    """Load the plugin modules of ``OGRIT_SIM_PLUGINS`` and the entry points (once); raise
    :class:`PluginError` naming every plugin that failed and why (on every call, not only the first)."""
    global _plugins_loaded
    if not _plugins_loaded:
        _plugins_loaded = True
        from importlib.metadata import entry_points

        errors = [e for e in map(_import_plugin, _plugin_modules()) if e]
        errors += [e for e in map(_load_entry_point, entry_points(group=ENTRY_POINT_GROUP)) if e]
        _plugin_errors[:] = errors
    if _plugin_errors:
        raise PluginError("; ".join(_plugin_errors))


def reload_plugins() -> None:
    """Look at the entry points and ``OGRIT_SIM_PLUGINS`` again (e.g. after changing the variable)."""
    global _plugins_loaded
    _plugins_loaded = False
    _plugin_errors.clear()
    load_plugins()


def available_models() -> tuple[str, ...]:
    """Registered model names, built-in ones first in registration order, then plugins (loads the
    plugins: PluginError when one failed)."""
    load_plugins()
    return tuple(_MODELS)


def built_in_models() -> tuple[str, ...]:
    """The names of the models this package registers itself, without loading any plugin (for help texts)."""
    return tuple(n for n, cls in _MODELS.items() if _is_built_in(cls))


def model_class(name: str) -> type[GoalRecognitionModel]:
    """The class registered under ``name`` (ModelError naming the known ones otherwise; PluginError
    when a plugin failed to load)."""
    load_plugins()
    cls = _MODELS.get(name)
    if cls is None:
        raise ModelError(f"unknown model {name!r}; known: {', '.join(_MODELS)}")
    return cls


def make_model(name: str, **params: Any) -> GoalRecognitionModel:
    """A new, unfitted model of registry name ``name``."""
    cls = model_class(name)
    allowed = [p for p in inspect.signature(cls.__init__).parameters if p != "self"]
    unknown = [p for p in params if p not in allowed]
    if unknown:
        raise ModelError(f"model {name!r} has no parameter(s) {', '.join(unknown)}; valid: {', '.join(allowed)}")
    return cls(**params)
