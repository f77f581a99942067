"""Bridge cost: steps per second with every vehicle's state streamed as a Frame.

libsumo and TraCI are measured side by side in one run (TraCI talks to a separate
``sumo`` process, so both coexist in this process). For each backend:

* ``bare``          ``simulationStep()`` only (the floor),
* ``getters``       step + per-vehicle getters -> Frame,
* ``subscriptions`` step + ``vehicle.subscribe`` / ``getAllSubscriptionResults`` -> Frame.

The scene is rdb7 (long approach arms) with demand tuned to about 50 vehicles in the
network, warmed up before timing; bare and getters alternate in blocks within one
simulation so that machine noise hits both alike. Run::

    python benchmarks/bench_bridge.py            # ~30 s on a 2-core machine
    python benchmarks/bench_bridge.py --steps 500 --rate 1400
"""

from __future__ import annotations

import argparse
import time
import warnings

import numpy as np
from benchjson import Figures, add_json_out

from ogrit_sim.bridge.simulation import Simulation

warnings.simplefilter("ignore")


def _block(sim, mode: str, steps: int) -> tuple[float, list[int]]:
    api, counts = sim.traci, []
    t0 = time.perf_counter()
    if mode == "bare":
        for _ in range(steps):
            api.simulationStep()
            counts.append(api.vehicle.getIDCount())
    else:
        for _ in range(steps):
            counts.append(len(sim.step()))
    return time.perf_counter() - t0, counts


def measure(backend: str, modes: tuple[str, ...], *, scenario: str, rate: float, warmup: float, steps: int,
            seed: int, rounds: int = 3) -> list[dict]:
    """Time ``modes`` in one warmed-up simulation, alternating blocks so machine noise hits all alike."""
    stream = "subscriptions" if "subscriptions" in modes else "getters"
    total = {m: 0.0 for m in modes}
    counts: dict[str, list[int]] = {m: [] for m in modes}
    n = {m: 0 for m in modes}
    with Simulation(scenario, seed=seed, demand=warmup + 400.0, rate=rate, parked=False,
                    backend=backend, stream=stream) as sim:
        for _ in range(int(round(warmup / sim.step_length))):  # subscriptions must see every departure
            sim.step() if stream == "subscriptions" else sim.traci.simulationStep()
        for _ in range(rounds):
            for m in modes:
                k = max(1, steps // rounds // (5 if (backend, m) == ("traci", "getters") else 1))
                dt, c = _block(sim, m, k)
                total[m] += dt
                counts[m] += c
                n[m] += k
        # the bridge alone: build the Frame of one fixed state repeatedly (no SUMO step in the timing)
        reps, n_now = 300, sim.traci.vehicle.getIDCount()
        t0 = time.perf_counter()
        for _ in range(reps):
            sim.frame()
        frame_us = 1e6 * (time.perf_counter() - t0) / reps
    return [{"backend": backend, "mode": m, "steps_per_s": n[m] / total[m], "ms_per_step": 1e3 * total[m] / n[m],
             "vehicles": float(np.mean(counts[m])), "frame_us": frame_us if m != "bare" else float("nan"),
             "frame_vehicles": n_now} for m in modes]


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="rdb7")
    ap.add_argument("--rate", type=float, default=2000.0, help="insertion rate [veh/h]")
    ap.add_argument("--warmup", type=float, default=200.0, help="simulated seconds before timing [s]")
    ap.add_argument("--steps", type=int, default=1500, help="timed steps (TraCI getters: steps/5)")
    ap.add_argument("--seed", type=int, default=0)
    add_json_out(ap)
    a = ap.parse_args(argv)
    rows = []
    kw = dict(scenario=a.scenario, rate=a.rate, warmup=a.warmup, steps=a.steps, seed=a.seed)
    for backend in ("libsumo", "traci"):
        rows += measure(backend, ("bare", "getters"), **kw)
        rows += measure(backend, ("subscriptions",), **kw)
    bare = {r["backend"]: r["ms_per_step"] for r in rows if r["mode"] == "bare"}
    print(f"scenario {a.scenario}, rate {a.rate:.0f} veh/h, step 0.04 s, sublane model on")
    print(f"{'backend':<8} {'mode':<14} {'vehicles':>8} {'steps/s':>9} {'ms/step':>8} {'cost vs bare':>13} "
          f"{'frame() alone':>22}")
    for r in rows:
        extra = 100.0 * (r["ms_per_step"] / bare[r["backend"]] - 1.0)
        alone = "" if r["mode"] == "bare" else (
            f"{r['frame_us']:7.0f} us ({r['frame_us'] / max(r['frame_vehicles'], 1):4.1f}/veh)")
        print(f"{r['backend']:<8} {r['mode']:<14} {r['vehicles']:>8.1f} {r['steps_per_s']:>9.0f} "
              f"{r['ms_per_step']:>8.3f} {extra:>+12.0f}% {alone:>22}")
    print("cost vs bare = extra wall time per step over simulationStep() alone; 'frame() alone' times the\n"
          "bridge on a fixed state (immune to SUMO's step-to-step variation; machine noise still applies)")
    figs = Figures("bench_bridge", f"SUMO bridge: steps per second with every vehicle's state streamed as a Frame "
                   f"({a.scenario}, {a.rate:.0f} veh/h)", clock="wall", seed=a.seed)
    for r in rows:
        extra = 100.0 * (r["ms_per_step"] / bare[r["backend"]] - 1.0)
        what = "simulationStep() only" if r["mode"] == "bare" else f"{r['mode']} -> Frame ({extra:+.0f} % over bare)"
        figs.add(f"{r['backend']}, {what}, {r['vehicles']:.0f} vehicles", round(r["steps_per_s"]), "steps/s")
    figs.write(a.json_out)


if __name__ == "__main__":
    main()
