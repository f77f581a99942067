"""Planning libraries of the baselines that are not trees (IGP2's inverse planning).

The baselines' model classes live in :mod:`recognizer.models` like every model.
"""

from recognizer.baselines.igp2 import (SMOOTHINGS, IGP2Error, IGP2Result, InversePlanner, ObservedTrajectory,
                                       average_with_prior, explain, fold_previous)

__all__ = ["IGP2Error", "IGP2Result", "InversePlanner", "ObservedTrajectory", "explain", "SMOOTHINGS",
           "average_with_prior", "fold_previous"]
