"""Baseline goal-recognition models that are not decision trees.

:class:`~recognizer.baselines.lstm.LSTMModel` is the paper's LSTM baseline. Importing
this package does not import PyTorch: torch (the optional ``lstm`` extra) is needed
only to fit, predict with or load an LSTM.
"""

from __future__ import annotations

# recognizer.model first: it may import this package's models at its end to register
# them in MODELS, which then works whichever of the two modules is imported first.
import recognizer.model  # noqa: F401  (import order, see above)
from recognizer.baselines.lstm import LSTMError, LSTMModel

__all__ = ["LSTMError", "LSTMModel"]
