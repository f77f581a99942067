"""Stand-ins for SUMO trials of a moments calibration (no SUMO): an exact linear 'simulator', one whose runs
depend on every bit of the parameters (as SUMO's do), an in-process executor and the setup of a fit."""

from __future__ import annotations

import zlib

import numpy as np

TRUE = {"speed_factor_mean": 0.9, "speed_factor_dev": 0.06, "accel": 2.3, "decel": 2.1, "tau": 1.3,
        "min_gap": 2.4, "turn_lat_acc": 2.7, "gap_acceptance": 1.2}
"""The parameters the linear simulator's 'recording' was made with."""

DEFAULTS = {"speed_factor_mean": 1.0, "speed_factor_dev": 0.1, "accel": 2.0, "decel": 2.5, "tau": 1.0,
            "min_gap": 2.0, "turn_lat_acc": 3.0, "gap_acceptance": 1.0}
"""The first centre (a scenario's own drivers)."""


class Inline:
    """The executor's interface, run in this process."""

    workers = 2

    def map_unordered(self, fn, specs):
        return [(i, fn(s)) for i, s in enumerate(specs)]


def linear_trial(spec):
    """A stand-in for a SUMO trial: each moment a linear map of the parameters (with cross terms), exact."""
    from experiments.calibration.moments import NAMES, objective, residuals
    from experiments.calibration.objective import PARAMETERS

    x = np.array([spec["params"][p.name] for p in PARAMETERS])
    mix = np.eye(len(x)) + 0.2 * np.eye(len(x), k=1)  # every moment also moves with the next parameter
    values = mix @ x
    sim = {k: {"value": float(v), "se": 0.01, "n": 100} for k, v in zip(NAMES, values)}
    r = residuals(sim, spec["recorded_moments"])
    return {"number": spec["number"], "params": dict(spec["params"]), "value": objective(r), "moments": sim,
            "residuals": [float(v) for v in r]}


def bit_sensitive_trial(spec):
    """:func:`linear_trial` plus noise drawn from the parameters' bits, as SUMO's run depends on a parameter's
    last bit: two points one ulp apart give moments 0.05 apart."""
    from experiments.calibration.moments import objective, residuals
    from experiments.calibration.objective import PARAMETERS

    out = linear_trial(spec)
    x = np.array([spec["params"][p.name] for p in PARAMETERS])
    noise = np.random.default_rng(zlib.crc32(x.tobytes())).normal(0.0, 0.05, len(out["moments"]))
    for m, e in zip(out["moments"].values(), noise):
        m["value"] += float(e)
    r = residuals(out["moments"], spec["recorded_moments"])
    return {**out, "value": objective(r), "residuals": [float(v) for v in r]}


def linear_setup() -> dict:
    """The setup of a fit toward the linear simulator's moments at :data:`TRUE`, from :data:`DEFAULTS`."""
    from experiments.calibration.moments import NAMES

    recorded = linear_trial({"number": -1, "params": TRUE,
                             "recorded_moments": {k: {"value": 0.0, "se": 1.0, "n": 1} for k in NAMES}})["moments"]
    return {"defaults": dict(DEFAULTS), "recorded_moments": recorded, "trial": {"recorded_moments": recorded}}
