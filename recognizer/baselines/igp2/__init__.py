"""The IGP2 baseline (Albrecht et al., ICRA 2021, as used in the OGRIT paper): goal
recognition by inverse planning with A* over macro actions on a
:class:`~recognizer.map.road_map.RoadMap`.

>>> from recognizer.baselines.igp2 import InversePlanner, ObservedTrajectory   # doctest: +SKIP
>>> ip = InversePlanner(road_map, dataset="ind")                                # doctest: +SKIP
>>> res = ip.infer(ObservedTrajectory(t, x, y, heading, speed, visible), goals, cache_key="17")  # doctest: +SKIP
>>> res.probability, res.reasons, res.timing_ms                                 # doctest: +SKIP

Modules: :mod:`.trajectory` (input and trajectory types), :mod:`.maneuvers`,
:mod:`.planner` (A*), :mod:`.smoothing`, :mod:`.cost`, :mod:`.observed` (gap filling),
:mod:`.inverse` (likelihood and posterior), :mod:`.temporal` (the authors' smoothing of the posterior
over a vehicle's queries), :mod:`.explain`.
"""

from recognizer.baselines.igp2.cost import TERMS, WEIGHTS
from recognizer.baselines.igp2.explain import explain
from recognizer.baselines.igp2.inverse import STAGES, IGP2Result, InversePlanner
from recognizer.baselines.igp2.temporal import SMOOTHINGS, average_with_previous, average_with_prior, fold_previous
from recognizer.baselines.igp2.trajectory import IGP2Error, ObservedTrajectory, ObservedTrajectoryError, Trajectory

__all__ = ["InversePlanner", "IGP2Result", "ObservedTrajectory", "ObservedTrajectoryError", "IGP2Error",
           "Trajectory", "explain", "STAGES", "TERMS", "WEIGHTS", "SMOOTHINGS", "average_with_previous",
           "average_with_prior", "fold_previous"]
