"""The project's one error hierarchy.

Every error that a user's input can cause (a bad file, an unknown scenario, a vehicle off
the network, a model file of another version, ...) derives from :class:`OgritSimError`, which
carries the process exit code (:attr:`OgritSimError.exit_code`, 2). The command line maps any
of them to one line ``ogrit-sim COMMAND: error: MESSAGE`` in one place (:mod:`ogrit_sim.cli`);
each class also keeps a built-in base (``ValueError``, ``RuntimeError``) so that ``except
ValueError`` code keeps working. It lives at the bottom layer so every package can use it.
"""

from __future__ import annotations


class OgritSimError(Exception):
    """Base of the errors caused by the user's input; printed as one line, exit code :attr:`exit_code`."""

    exit_code: int = 2
