"""Does this machine take a finished moments calibration's path? Replay its fit from the stored trials.

``ogrit-sim calibrate --objective moments`` is deterministic on one machine; across machines its path could
part where the last bits of its least squares differ (the BLAS kernel OpenBLAS picks for the CPU, numpy's SIMD
paths), since a SUMO run depends on a parameter's last bit. This replays the fit of a state folder
(``OUT.calibration/``: ``setup.json`` and ``trials/``) in this process, running no trial: every trial the fit
asks for must be stored, to the last bit. It prints ``same path`` or the first point the replay asks for that
is not stored, with the nearest stored trial and how far they are apart (a few 1e-16 of an interval: the
floating point parted; far: the calibration had not finished). Exit code 0 on the same path, 1 when it parts.

    python benchmarks/calibration_replay.py runs/rec/calibrated_neuweiler.calibration
    OPENBLAS_CORETYPE=SkylakeX python benchmarks/calibration_replay.py ...   # another CPU's BLAS kernel
    NPY_DISABLE_CPU_FEATURES="X86_V4 AVX512_ICL AVX512_SPR" python benchmarks/calibration_replay.py ...  # no AVX-512
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


class _Asked(Exception):
    """The replay asked for trials that are not stored."""

    def __init__(self, specs: list) -> None:
        super().__init__(f"{len(specs)} trial(s) not stored")
        self.specs = specs


class _NoRun:
    """An executor that runs nothing: the fit's first request for a trial not stored ends the replay."""

    workers = 1

    def map_unordered(self, fn, specs):
        raise _Asked(list(specs))


def replay(state: Path, defaults: dict[str, float] | None = None) -> dict:
    """Replay the fit of the moments calibration in ``state``. Returns ``{"same_path": bool, "trials": n,
    "final": trial number or None}`` and, when it parts, ``"nearest"`` (the stored trial nearest the first point
    asked for), ``"distance"`` (their largest difference, in parts of each parameter's interval) and
    ``"asked"`` / ``"stored"`` (both points). ``defaults``: the first centre (default: the scenario's drivers)."""
    import numpy as np

    from experiments.calibration.metamodel import fit
    from experiments.calibration.moments import MOMENTS
    from experiments.calibration.objective import PARAMETERS
    from experiments.calibration.search import load_trials
    from recognizer.errors import UserError

    try:
        setup = json.loads((state / "setup.json").read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise UserError(f"{state}: no calibration state folder ({type(e).__name__}: {e})") from None
    if setup.get("objective") != "moments":
        raise UserError(f"{state}: a calibration with --objective {setup.get('objective')}; only a moments fit replays")
    if defaults is None:
        from recognizer.scenario import load_scenario

        sc = load_scenario(setup["scenario"])
        defaults = {p.name: getattr(sc.drivers, p.name) for p in PARAMETERS}
    stored = load_trials(state, PARAMETERS)
    setup = {**setup, "defaults": defaults, "trial": {}}
    try:
        _, final = fit(setup, state, budget=len(stored) + 1, executor=_NoRun(), trial_fn=None,
                       on_trial=lambda *a: None, parameters=PARAMETERS, moment_names=[m.name for m in MOMENTS])
    except _Asked as e:
        names = [p.name for p in PARAMETERS]
        width = np.array([p.high - p.low for p in PARAMETERS])
        asked = np.array([e.specs[0]["params"][k] for k in names])
        gap = [float(np.max(np.abs(np.array([t.params[k] for k in names]) - asked) / width)) for t in stored]
        near = stored[int(np.argmin(gap))]
        return {"same_path": False, "trials": len(stored), "final": None, "nearest": near.number,
                "distance": min(gap), "asked": dict(zip(names, asked.tolist())), "stored": dict(near.params)}
    return {"same_path": True, "trials": len(stored), "final": None if final is None else final.number}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("state", type=Path, help="a moments calibration's state folder (OUT.calibration)")
    args = ap.parse_args(argv)
    from recognizer.errors import UserError

    try:
        r = replay(args.state)
    except UserError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if r["same_path"]:
        print(f"same path: every trial the replay asked for is stored ({r['trials']} trials; the answer: trial "
              f"{'-' if r['final'] is None else r['final'] + 1})")
        return 0
    diff = ", ".join(f"{k} {a!r} (stored {r['stored'][k]!r})" for k, a in r["asked"].items() if a != r["stored"][k])
    print(f"parts: the replay asks for a point not stored; the nearest stored is trial {r['nearest'] + 1}, "
          f"{r['distance']:.3g} of an interval away: {diff}")
    return 1


if __name__ == "__main__":
    raise SystemExit(main())
