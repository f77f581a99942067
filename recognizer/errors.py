"""The project's error base: every error the user can cause derives from :class:`OgritSimError`.

A bad scenario file, an unknown model, an unreadable recording, a flag out of range:
each module raises its own class (``ScenarioError``, ``ModelError``, ``RecordingError``,
...), which inherits :class:`OgritSimError` *and* keeps its historical base (usually
``ValueError``, so ``except ValueError`` still works). The ``ogrit-sim`` command maps
every :class:`OgritSimError` in one place to the one line
``ogrit-sim COMMAND: error: MESSAGE`` and exit code :attr:`OgritSimError.exit_code`,
never a traceback. Standard library only: the bottom layer.

>>> class ScenarioError(OgritSimError, ValueError):
...     '''a bad scenario file'''
>>> e = ScenarioError("heckstrasse.toml: unknown key 'goal'")
>>> isinstance(e, ValueError), isinstance(e, OgritSimError), e.exit_code
(True, True, 2)
"""

from __future__ import annotations


class OgritSimError(Exception):
    """Base of every user-facing error of the project (bad input, not a bug).

    ``exit_code`` is the process exit code the command line gives it (2: the user's
    input, like argparse's usage errors).
    """

    exit_code: int = 2


class UserError(OgritSimError, ValueError):
    """A bad combination of inputs that belongs to no module (e.g. two flags that exclude each other)."""


__all__ = ["OgritSimError", "UserError"]
