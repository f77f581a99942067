"""IGP2 goal recognition by inverse planning (Albrecht et al., ICRA 2021), as a model like the others.

The planning library is :mod:`recognizer.baselines.igp2` (A* over macro actions on the
:class:`~recognizer.map.road_map.RoadMap`, velocity smoothing, costs, likelihoods); this module makes
it a registered model. It learns nothing (``fit`` only validates): the cost weights are fixed
per dataset kind (``dataset``, default: the scenario's, ``ind`` / ``round`` / ``opendd``).
It needs the query context (``needs_context``): each query's observed trajectory with the
frames the ego could not see (gaps are filled by the planner) and its generated goals.

``likelihood`` returns exp(beta * Delta - max over the query's goals), i.e. the paper's
likelihood up to a factor per query, so that the posterior (normalised per query) is exact
where the raw likelihoods would underflow; goals without a plan get 0.

Per-stage times of the last ``likelihood`` call [ms] are in :attr:`IGP2.last_timing_ms`
(goals, planning, smoothing, likelihood), summed over its queries.
"""

from __future__ import annotations

from typing import Any, Mapping, Sequence

import numpy as np

from recognizer.models.base import GoalRecognitionModel, ModelError, ModelFileError
from recognizer.models.registry import register_model
from recognizer.samples import Samples

DATASETS = ("ind", "round", "opendd", "default")
REWARDS = ("resampled", "difference")


@register_model("igp2")
class IGP2(GoalRecognitionModel):
    """IGP2 inverse planning (see the module docstring).

    Args:
        dataset: cost weights and lane-change lengths of this dataset kind (None: the scenario's).
        beta: likelihood temperature (the paper: 1).
        reward: ``"resampled"`` (default): the reference code's dataset experiments, the code the
            OGRIT paper ran for its IGP2 baseline ("the cost difference between the two plans"):
            Delta = -(weighted resampled difference between the observed + optimal-from-now
            trajectory and the optimal one from the first state), always <= 0; ``"difference"``:
            the IGP2 paper's plain Delta = R(observed + optimal from now) - R(optimal from the first
            state), which turns positive when a vehicle drives faster than the plan's target
            speeds and then favours goals it is not driving towards (see the tests).
        goal_radius: a goal is reached within this distance [m] (2, as the reference's experiments).
        max_expansions: A* pops per search (100).
        a_max: acceleration limit of the velocity smoothing [m/s^2] (5).
        priors: per-scenario goal priors.
    """

    supports = frozenset({"explain"})
    needs_context = True

    def __init__(self, *, dataset: str | None = None, beta: float = 1.0, reward: str = "resampled",
                 goal_radius: float = 2.0, max_expansions: int = 100, a_max: float = 5.0,
                 priors: Mapping[str, Sequence[float]] | None = None):
        super().__init__(priors=priors)
        self._keep_params(locals())

    def validate_params(self) -> None:
        super().validate_params()
        if self.dataset is not None and self.dataset not in DATASETS:
            raise ModelError(f"igp2: dataset must be one of {DATASETS} or None, got {self.dataset!r}")
        if self.reward not in REWARDS:
            raise ModelError(f"igp2: reward must be one of {REWARDS}, got {self.reward!r}")
        for name in ("beta", "goal_radius", "a_max"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v) or v <= 0:
                raise ModelError(f"igp2: {name} must be a positive number, got {v!r}")
        v = self.max_expansions
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 1:
            raise ModelError(f"igp2: max_expansions must be an integer >= 1, got {v!r}")

    # ------------------------------------------------------------------ fit
    def fit(self, samples: Samples, *, valid: Samples | None = None) -> "IGP2":
        """Nothing to learn (fixed cost weights): validates the parameters and marks the model fitted."""
        self.validate_params()
        self.fitted_ = True
        return self

    def _planner(self, road_map, scenario):
        from recognizer.baselines import InversePlanner

        planners = self.__dict__.setdefault("_planners", {})
        key = (id(road_map), scenario.name)
        hit = planners.get(key)
        if hit is None or hit[0] is not road_map:
            dataset = self.dataset or scenario.dataset
            hit = planners[key] = (road_map, InversePlanner(
                road_map, dataset=dataset, beta=float(self.beta), goal_radius=float(self.goal_radius),
                max_expansions=int(self.max_expansions), a_max=float(self.a_max), reward=self.reward))
        return hit[1]

    def _infer(self, info, scenario_name: str, recording: str, context):
        from recognizer.baselines import ObservedTrajectory

        road_map, scenario = context.maps[scenario_name]
        tr = info.track
        if not len(tr) or not np.any(tr.visible):
            raise ModelError(f"igp2: the query of {info.query.target!r} seen by {info.query.ego!r} at "
                             f"t={info.query.time} s has no visible observation in its context")
        track = ObservedTrajectory(tr.times, tr.x, tr.y, tr.heading, np.abs(tr.speed), tr.visible)
        key = (scenario_name, recording, info.query.ego, info.query.target)
        return self._planner(road_map, scenario).infer(track, info.query.goals, cache_key=key)

    def features_read(self, goal_type: str, scenario: str | None = None,
                      goal_index: int | None = None) -> frozenset[str]:
        """None: IGP2 plans on the query context (trajectory, map, goals), it reads no feature column."""
        return frozenset()

    # ------------------------------------------------------------------ predict
    def likelihood(self, samples: Samples, context=None) -> np.ndarray:
        self.check_is_fitted()
        self._check_context(samples, context)
        out = np.zeros(len(samples))
        timing: dict[str, float] = {}
        for rows, info in context.for_samples(samples):
            r0 = int(rows[0])
            res = self._infer(info, str(samples["scenario"][r0]), str(samples["recording"][r0]), context)
            for k, v in res.timing_ms.items():
                timing[k] = timing.get(k, 0.0) + float(v)
            out[rows] = self._row_values(samples, rows, info, res)
        self.last_timing_ms = timing
        return out

    @staticmethod
    def _row_values(samples: Samples, rows: np.ndarray, info, res) -> np.ndarray:
        """exp(loglik - max) per row, matched to the query's goals by scenario goal and type."""
        ll = np.asarray(res.log_likelihood, dtype=float)
        finite = np.isfinite(ll)
        rel = np.where(finite, np.exp(ll - (ll[finite].max() if finite.any() else 0.0)), 0.0)
        by_goal = {(int(gi), g.type): k for k, (gi, g) in enumerate(zip(info.query.goal_index, info.query.goals))}
        vals = np.zeros(len(rows))
        for j, r in enumerate(rows):
            k = by_goal.get((int(samples["goal_index"][r]), str(samples["goal_type"][r])))
            if k is None:
                raise ModelError(f"{samples.source} row {int(r)}: its goal is not among the query context's goals")
            vals[j] = rel[k]
        return vals

    def explain(self, samples: Samples, row: int, context=None) -> str:
        from recognizer.baselines import explain as igp2_explain

        self.check_is_fitted()
        self._check_context(samples, context)
        if not isinstance(row, (int, np.integer)) or not 0 <= row < len(samples):
            raise ModelError(f"row {row!r} is not a row of {samples.source} ({len(samples)} rows)")
        r = int(row)
        info = context.get(samples["scenario"][r], samples["recording"][r], samples["ego_id"][r],
                           samples["target_id"][r], float(samples["time"][r]))
        res = self._infer(info, str(samples["scenario"][r]), str(samples["recording"][r]), context)
        k = [i for i, (gi, g) in enumerate(zip(info.query.goal_index, info.query.goals))
             if int(gi) == int(samples["goal_index"][r]) and g.type == str(samples["goal_type"][r])]
        if not k:
            raise ModelError(f"{samples.source} row {r}: its goal is not among the query context's goals")
        return igp2_explain(res, k[0])

    # ------------------------------------------------------------------ files
    def _state(self) -> dict[str, Any]:
        self.check_is_fitted()
        return {"fitted": True}

    def _set_state(self, state: Mapping[str, Any], source: str) -> None:
        if not isinstance(state, Mapping) or state.get("fitted") is not True:
            raise ModelFileError(f"{source}: the igp2 state must be {{\"fitted\": true}}")
        self.fitted_ = True
