"""``experiment closed-loop``: a recognizer-driven ego through traffic it may not see.

* :mod:`~experiments.closed_loop.runner`: the sweep (registered as ``closed-loop``).
"""

from __future__ import annotations


__all__ = []
