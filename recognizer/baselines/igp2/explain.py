"""Text explanations of IGP2 results: the goal, the two costs and the terms that differ most."""

from __future__ import annotations

from recognizer.baselines.igp2.cost import TERMS
from recognizer.baselines.igp2.inverse import IGP2Result
from recognizer.baselines.igp2.trajectory import IGP2Error

_LABEL = {"time": "time to goal", "velocity": "velocity", "acceleration": "acceleration", "jerk": "jerk",
          "heading": "heading", "angular_velocity": "angular velocity",
          "angular_acceleration": "angular acceleration", "curvature": "curvature"}


def explain(result: IGP2Result, goal: int, top: int = 3) -> str:
    """Why goal ``goal`` (index into ``result.goals``) got its probability.

    Names the goal, its posterior and likelihood, the cost of the optimal plan from the
    first observed state and of the observed part + optimal plan from now, and the
    ``top`` weighted cost terms whose values differ most between the two.
    """
    if not 0 <= goal < len(result.goals):
        raise IGP2Error(f"goal index {goal} out of range for {len(result.goals)} goals")
    g = result.goals[goal]
    name = f"goal {goal} ({g.type} at ({g.x:.1f}, {g.y:.1f}))"
    p = float(result.probability[goal])
    if goal in result.reasons:
        extra = " (uniform: no goal has a plan)" if result.uniform_fallback else ""
        return f"{name}: P = {p:.3f}{extra}, likelihood 0 because {result.reasons[goal]}."
    t_opt, t_obs, w = result.optimal_terms[goal], result.observed_terms[goal], result.weights
    if result.reward == "resampled":
        d_terms = result.difference_terms[goal]
        diffs = sorted(((w[k] * d_terms[k], k) for k in TERMS if w[k] > 0), key=lambda d: (-abs(d[0]), d[1]))[:top]
        parts = [f"{_LABEL[k]} {d:.3g} (w={w[k]:g} x resampled difference {d_terms[k]:.3g})" for d, k in diffs]
        how = "weighted resampled differences"
    else:
        diffs = sorted(((w[k] * (t_obs[k] - t_opt[k]), k) for k in TERMS if w[k] > 0),
                       key=lambda d: (-abs(d[0]), d[1]))[:top]
        parts = [f"{_LABEL[k]} {'+' if d >= 0 else ''}{d:.3g} (w={w[k]:g}: {t_obs[k]:.3g} vs {t_opt[k]:.3g})"
                 for d, k in diffs]
        how = "observed - optimal, weighted"
    delta = float(result.log_likelihood[goal])
    return (f"{name}: P = {p:.3f}, likelihood {float(result.likelihood[goal]):.3g} "
            f"(beta * reward difference {delta:+.3g}). Cost of the optimal plan from the first observed state "
            f"{result.optimal_cost[goal]:.4g}; of the observed trajectory + optimal plan from now "
            f"{result.observed_cost[goal]:.4g}. Terms that differ most ({how}): "
            + ("; ".join(parts) if parts else "none") + ".")


__all__ = ["explain"]
