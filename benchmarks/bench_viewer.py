"""The viewer's size and speed: a 60 s, 30-vehicle view with two models, opened in headless Chromium.

Neuweiler's simulated traffic at ``--rate`` veh/h (seeded; 4000 veh/h keeps about 30 vehicles on
the map at once), the ``--duration`` s after a 60 s warm-up, two OGRIT models (fitted on synthetic
samples: the page's size depends on how many goals and pairs there are, not on what the models
learned) inferring at 5 Hz. By default one ego (the car on the map longest: a closed-loop episode
has one); ``--all-egos`` makes every car an ego (every car's view and posteriors).

Printed: the page's size [MB] (target <= 5 MB), the time to open it in headless Chromium (the
system's, driven by Playwright: from navigation start until the page is ready, median of
``--loads``; target <= 2 s), and playback at 1x for ``--play`` s of wall time: draw time per
picture (mean, p95, max [ms]) and dropped frames (25 Hz slots in which no picture was drawn; target
0; and how many pictures took longer than a 40 ms frame, the page's own share of them). Chromium runs with ``--disable-gpu`` (software rendering), as on an ordinary laptop without
acceleration at worst.

    python benchmarks/bench_viewer.py [--rate 4000] [--duration 60] [--all-egos] [--json-out FILE]
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

from benchjson import Figures, add_json_out

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]
SLOT = 1.0 / 25.0  # [s] one recorded frame


def build(args, out: Path) -> dict:
    from ogrit_sim.viewer import recognize, simulated_frames, write_view
    from recognizer.map import RoadMap
    from recognizer.scenario import load_scenario
    from recognizer.synthetic.samples import synthetic_model

    sc = load_scenario("neuweiler")
    t0 = time.perf_counter()
    frames, source = simulated_frames(sc, seed=args.seed, start=60.0, duration=args.duration, rate=args.rate)
    t_sim = time.perf_counter() - t0
    per_frame = [len(f) for f in frames]
    egos = None
    if not args.all_egos:
        count: dict[str, int] = {}
        for f in frames:
            for v, c in zip(f.ids.tolist(), f.cls.tolist()):
                if c == "car":
                    count[v] = count.get(v, 0) + 1
        egos = [max(count, key=count.get)]
    models = {"ogrit": synthetic_model(n_queries=600, seed=0), "ogrit_b": synthetic_model(n_queries=600, seed=1)}
    m = RoadMap.from_scenario(sc)
    t0 = time.perf_counter()
    trace = recognize(frames, sc, m, models, egos=egos, period=5, progress=sys.stderr.isatty(), total=len(frames))
    t_rec = time.perf_counter() - t0
    t0 = time.perf_counter()
    write_view(out, trace, m, title="neuweiler benchmark", source=source)
    t_page = time.perf_counter() - t0
    return {"frames": len(frames), "vehicles_mean": statistics.mean(per_frame), "vehicles_max": max(per_frame),
            "egos": len(trace.egos()), "simulate_s": t_sim, "recognize_s": t_rec, "page_s": t_page}


def measure(path: Path, loads: int, play: float) -> dict:
    from playwright.sync_api import sync_playwright

    exe = "/usr/bin/chromium" if Path("/usr/bin/chromium").exists() else shutil.which("chromium")
    if not exe:
        raise SystemExit("Chromium is not installed (Debian: apt-get install -y chromium)")
    times, own, errors = [], [], []
    with tempfile.TemporaryDirectory() as profile, sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(profile, executable_path=exe, args=FLAGS, headless=True,
                                                   viewport={"width": 1400, "height": 860})
        try:
            for _ in range(loads):
                page = ctx.new_page()
                page.on("pageerror", lambda e: errors.append(str(e)))
                page.goto(path.as_uri())
                page.wait_for_function("document.body.dataset.ready === '1'", timeout=60_000)
                times.append(page.evaluate("performance.now()") / 1e3)  # since navigation start [s]
                tm = page.evaluate("ogritViewer.timing")
                own.append((tm["ready"] - tm["script"]) / 1e3)  # the page's own work: decode, index, first picture
                page.close()
            page = ctx.new_page()
            page.goto(path.as_uri())
            page.wait_for_function("document.body.dataset.ready === '1'", timeout=60_000)
            page.evaluate("() => { const v = ogritViewer; const e = v.egos[0]; if (e) v.setEgo(v.vIndex.get(e));"
                          " v.stats.drawMs = []; v.stats.intervals = []; v.play(); }")
            page.wait_for_timeout(int(play * 1000))
            stats = page.evaluate("({draw: ogritViewer.stats.drawMs, gaps: ogritViewer.stats.intervals})")
        finally:
            ctx.close()
    draw, gaps = sorted(stats["draw"]), stats["gaps"]
    dropped = sum(max(0, int(g / 1e3 / SLOT + 1e-9) - 1) for g in gaps)  # slots no picture fell into
    return {"load_s": statistics.median(times), "load_max_s": max(times), "own_s": statistics.median(own),
            "draws": len(draw),
            "draw_mean_ms": statistics.mean(draw) if draw else float("nan"),
            "draw_p95_ms": draw[int(0.95 * (len(draw) - 1))] if draw else float("nan"),
            "draw_max_ms": draw[-1] if draw else float("nan"), "dropped": dropped,
            "slow_draws": sum(d > SLOT * 1e3 for d in draw),
            "slots": int(sum(gaps) / 1e3 / SLOT), "errors": errors}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rate", type=float, default=4000.0, help="insertion rate [veh/h] (default 4000)")
    ap.add_argument("--duration", type=float, default=60.0, help="length of the view [s] (default 60)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--all-egos", action="store_true", help="every car an ego (default: one)")
    ap.add_argument("--loads", type=int, default=3, help="page loads timed (default 3)")
    ap.add_argument("--play", type=float, default=5.0, help="seconds of playback measured (default 5)")
    ap.add_argument("--keep", default=None, metavar="FILE.html", help="keep the page here")
    ap.add_argument("--page", default=None, metavar="FILE.html", help="measure this page (built by --keep) only")
    add_json_out(ap)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(args.page or args.keep or Path(tmp) / "view.html")
        b = build(args, out) if not args.page else None
        size = os.path.getsize(out) / 1e6
        r = measure(out, args.loads, args.play)
    if b is None:
        print(f"{out}: measured only")
        b = {"vehicles_mean": float("nan"), "egos": None}
    else:
        print(f"neuweiler {args.duration:g} s at {args.rate:g} veh/h (seed {args.seed}): {b['frames']} frames, "
              f"{b['vehicles_mean']:.1f} vehicles per frame (max {b['vehicles_max']}), {b['egos']} ego(s), two "
              f"models at 5 Hz; built in {b['simulate_s']:.1f} s (SUMO) + {b['recognize_s']:.1f} s (recognizer) + "
              f"{b['page_s']:.2f} s (page)")
    print(f"page: {size:.2f} MB (target <= 5 MB: {'met' if size <= 5 else 'NOT met'})")
    print(f"open in headless Chromium: {r['load_s']:.2f} s median of {args.loads} (max {r['load_max_s']:.2f} s; "
          f"target <= 2 s: {'met' if r['load_max_s'] <= 2 else 'NOT met'}); of it the page's own work (decode, "
          f"index, first picture) {r['own_s']:.2f} s; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"playback 1x for {args.play:g} s: {r['draws']} pictures, draw {r['draw_mean_ms']:.2f} ms mean, "
          f"{r['draw_p95_ms']:.2f} ms p95, {r['draw_max_ms']:.2f} ms max; {r['dropped']} of {r['slots']} 25 Hz "
          f"frames dropped (target 0: {'met' if r['dropped'] == 0 else 'NOT met'}); {r['slow_draws']} pictures took "
          f"longer than a frame (40 ms), the other drops are the browser not scheduling one on the loaded machine")
    if r["errors"]:
        print(f"page errors: {r['errors']}")
    figs = Figures("bench_viewer", "the viewer's page of a 60 s view of Neuweiler's traffic at "
                   f"{args.rate:g} veh/h with two models at 5 Hz, {'every car an ego' if args.all_egos else 'one ego'}, "
                   "opened and played in headless Chromium (software rendering)", clock="wall", seed=args.seed)
    figs.add("vehicles per frame (mean)", round(b["vehicles_mean"], 1), "")
    figs.add("egos", b["egos"], "")
    figs.add("page size", round(size, 3), "MB", "<= 5")
    figs.add("open in headless Chromium (median)", round(r["load_s"], 3), "s", "<= 2")
    figs.add("of it the page's own work (median)", round(r["own_s"], 3), "s")
    figs.add("draw per picture (mean)", round(r["draw_mean_ms"], 2), "ms")
    figs.add("draw per picture (p95)", round(r["draw_p95_ms"], 2), "ms", "< 40")
    figs.add("25 Hz frames dropped", r["dropped"], f"of {r['slots']}", "0")
    figs.add("pictures longer than a frame (40 ms)", r["slow_draws"], "", "0")
    figs.write(args.json_out)


if __name__ == "__main__":
    main()
