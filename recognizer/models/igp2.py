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

``smoothing`` (default None, off) returns the posterior smoothed over time as the authors'
code does (:mod:`recognizer.baselines.igp2.temporal`): ``"prior"`` averages each query's
posterior numerator with the prior (what the code the OGRIT paper ran computes), ``"previous"``
with the vehicle's previous smoothed posterior, carried over its queries in time order. Where
"previous" lives: offline, one call of :meth:`~IGP2.posterior` folds over the queries of each
(scenario, recording, ego, target) in its samples table in time order, starting from the prior,
so the result depends only on the table (evaluate whole sequences: :attr:`IGP2.sequential`);
online, the :class:`~recognizer.pipeline.Recognizer` passes its memory
(:attr:`QueryContext.memory <recognizer.features.context.QueryContext.memory>`), and each call
continues from the pair's last query before its first one (a repeated query time restarts from
the state before it, so asking twice at one frame gives the same answer). ``likelihood`` is never
smoothed: the rules act on posteriors.
"""

from __future__ import annotations

from typing import Any, Mapping, Sequence

import numpy as np

from recognizer.models.base import GoalRecognitionModel, ModelError, ModelFileError, Posterior, normalise_groups, row_priors
from recognizer.models.registry import register_model
from recognizer.samples import Samples

DATASETS = ("ind", "round", "opendd", "default")
REWARDS = ("resampled", "difference")
EXPANSIONS_LIMIT = 100_000
"""Most A* pops per search a model may ask for (the default 100; time and memory grow with them)."""
SMOOTHINGS = ("previous", "prior")  # recognizer.baselines.SMOOTHINGS (the baselines are imported lazily)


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
        smoothing: None (default: the batch posterior of each query, as the papers describe IGP2),
            ``"previous"`` (each query's posterior averaged with the vehicle's previous smoothed one,
            carried over its queries) or ``"prior"`` (averaged with the prior, what the authors'
            code computes); see :mod:`recognizer.baselines.igp2.temporal` and the module docstring.
        priors: per-scenario goal priors.
    """

    supports = frozenset({"explain"})
    needs_context = True

    def __init__(self, *, dataset: str | None = None, beta: float = 1.0, reward: str = "resampled",
                 goal_radius: float = 2.0, max_expansions: int = 100, a_max: float = 5.0,
                 smoothing: str | None = None, priors: Mapping[str, Sequence[float]] | None = None):
        super().__init__(priors=priors)
        self._keep_params(locals())

    def validate_params(self) -> None:
        super().validate_params()
        if self.dataset is not None and self.dataset not in DATASETS:
            raise ModelError(f"igp2: dataset must be one of {DATASETS} or None, got {self.dataset!r}")
        if self.reward not in REWARDS:
            raise ModelError(f"igp2: reward must be one of {REWARDS}, got {self.reward!r}")
        if self.smoothing is not None and self.smoothing not in SMOOTHINGS:
            raise ModelError(f"igp2: smoothing must be None or one of {SMOOTHINGS}, got {self.smoothing!r}")
        for name in ("beta", "goal_radius", "a_max"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v) or v <= 0:
                raise ModelError(f"igp2: {name} must be a positive number, got {v!r}")
        v = self.max_expansions
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 1 <= v <= EXPANSIONS_LIMIT:
            raise ModelError(f"igp2: max_expansions must be an integer 1 <= max_expansions <= {EXPANSIONS_LIMIT} "
                             f"(A* pops per search; its open list grows with them), got {v!r}")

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

    @property
    def sequential(self) -> bool:
        """True when a query's posterior depends on the vehicle's earlier queries (``smoothing="previous"``):
        evaluate it on whole (ego, target) sequences, not on a random subset of queries."""
        return self.smoothing == "previous"

    # ------------------------------------------------------------------ predict
    def likelihood(self, samples: Samples, context=None) -> np.ndarray:
        self.check_is_fitted()
        self._check_context(samples, context)
        return self._likelihoods(samples, context)[0]

    def _likelihoods(self, samples: Samples, context) -> tuple[np.ndarray, np.ndarray]:
        """Per row: exp(beta Delta - max over the query's goals) and the raw clip(exp(beta Delta)) (0 without a plan)."""
        rel, raw = np.zeros(len(samples)), np.zeros(len(samples))
        timing: dict[str, float] = {}
        for rows, info in context.for_samples(samples):
            r0 = int(rows[0])
            res = self._infer(info, str(samples["scenario"][r0]), str(samples["recording"][r0]), context)
            for k, v in res.timing_ms.items():
                timing[k] = timing.get(k, 0.0) + float(v)
            rel[rows], raw[rows] = self._row_values(samples, rows, info, res)
        self.last_timing_ms = timing
        return rel, raw

    def posterior(self, samples: Samples, *, priors: Mapping[str, Sequence[float]] | None = None,
                  context=None) -> Posterior:
        """Likelihoods, priors and posteriors of every row; the posterior smoothed over time when
        ``smoothing`` is set (``likelihood`` stays the query's own)."""
        self.check_is_fitted()
        self._check_context(samples, context)
        rel, raw = self._likelihoods(samples, context)
        prior = row_priors(samples, self.priors if priors is None else priors)
        _, group = samples.group_index()
        prob, fallback = normalise_groups(rel * prior, group)
        if self.smoothing is not None and len(samples):
            prob, fallback = self._smoothed(samples, group, prob, fallback, prior, raw,
                                            getattr(context, "memory", None))
        return Posterior(prob, rel, prior, fallback)

    def _smoothed(self, samples: Samples, group: np.ndarray, prob: np.ndarray, fallback: np.ndarray,
                  prior: np.ndarray, raw: np.ndarray, memory: dict | None) -> tuple[np.ndarray, np.ndarray]:
        from recognizer.baselines import average_with_prior, fold_previous

        prob, fallback = prob.copy(), fallback.copy()
        order = np.argsort(group, kind="stable")
        starts = np.flatnonzero(np.r_[True, np.diff(group[order]) != 0])
        queries = np.split(order, starts[1:])  # row indices of each query
        if self.smoothing == "prior":
            for rows in queries:
                prob[rows], fallback[rows] = average_with_prior(prior[rows], raw[rows])
            return prob, fallback
        pairs: dict[tuple, list[np.ndarray]] = {}
        for rows in queries:
            r = int(rows[0])
            key = tuple(str(samples[c][r]) for c in ("scenario", "recording", "ego_id", "target_id"))
            pairs.setdefault(key, []).append(rows)
        for key, seq in pairs.items():
            seq.sort(key=lambda rows: float(samples["time"][rows[0]]))
            times = [float(samples["time"][rows[0]]) for rows in seq]
            state = _carried_in(memory, key, times[0])
            steps = [(_goal_keys(samples, rows), prior[rows], prob[rows], raw[rows] > 0) for rows in seq]
            done = fold_previous(steps, state)
            for rows, (p, fb) in zip(seq, done):
                prob[rows], fallback[rows] = p, fb
            if memory is not None:
                before = state if len(seq) == 1 else dict(zip(steps[-2][0], done[-2][0].tolist()))
                memory[key] = (times[-1], before, dict(zip(steps[-1][0], done[-1][0].tolist())))
        return prob, fallback

    @staticmethod
    def _row_values(samples: Samples, rows: np.ndarray, info, res) -> tuple[np.ndarray, np.ndarray]:
        """exp(loglik - max) and the raw likelihood per row, matched to the query's goals by scenario goal and type."""
        ll = np.asarray(res.log_likelihood, dtype=float)
        finite = np.isfinite(ll)
        rel = np.where(finite, np.exp(ll - (ll[finite].max() if finite.any() else 0.0)), 0.0)
        by_goal = {(int(gi), g.type): k for k, (gi, g) in enumerate(zip(info.query.goal_index, info.query.goals))}
        ks = np.zeros(len(rows), dtype=int)
        for j, r in enumerate(rows):
            k = by_goal.get((int(samples["goal_index"][r]), str(samples["goal_type"][r])))
            if k is None:
                raise ModelError(f"{samples.source} row {int(r)}: its goal is not among the query context's goals")
            ks[j] = k
        return rel[ks], np.asarray(res.likelihood, dtype=float)[ks]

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


def _goal_keys(samples: Samples, rows: np.ndarray) -> list[tuple]:
    """A goal's identity across a vehicle's queries: its scenario goal and type (a generated goal that
    matches no scenario goal, index -1, also by its point [m])."""
    out = []
    for r in rows:
        gi, gt = int(samples["goal_index"][r]), str(samples["goal_type"][r])
        out.append((gi, gt) if gi >= 0 else (gi, gt, round(float(samples["goal_x"][r]), 2),
                                              round(float(samples["goal_y"][r]), 2)))
    return out


def _carried_in(memory: dict | None, key: tuple, t_first: float) -> dict | None:
    """What the memory carries into a pair's queries from ``t_first`` [s] on: the state after its last
    query when that was earlier, the state before it when it was this very time (asked again), else
    None (no memory, or time went back: a new run)."""
    hit = None if memory is None else memory.get(key)
    if hit is None:
        return None
    t_last, before, after = hit
    if t_first > t_last + 1e-9:
        return after
    return before if abs(t_first - t_last) <= 1e-9 else None
