"""``closed_loop.json`` from the episode files, the console table and the acceptance checks.

The document (DESIGN.md, format ``ogrit-sim/closed_loop/2``): ``rows`` per (scenario, case, level,
agents, conflict, policy) (:func:`experiments.closed_loop.stats.summarize`; ``conflict`` ``all``,
``yes`` or ``no``: the episodes whose scripted vehicle took the conflicting route or the other; case
``all`` pools a scenario's cases, paired by case and seed), ``tests`` between every two policies
per (scenario, case, level, agents) over all episodes (McNemar for ``unsafe``, paired bootstrap for
``time_to_clear``), ``checks`` (the acceptance criteria of issue 21, each with its measured value
and PASS / FAIL: an experiment must be able to fail) and ``provenance``. Episodes are read in a fixed
order, so the file is the same byte for byte whichever executor ran them.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Sequence

from experiments.closed_loop.stats import REFERENCE, mcnemar, pair_tests, summarize, time_diff

FORMAT = "ogrit-sim/closed_loop/2"


def _load(jobs) -> dict[tuple, list[dict]]:
    """Records grouped by (scenario, case, agents, level, policy), in seed order."""
    groups: dict[tuple, list[dict]] = {}
    for j in jobs:
        rec = json.loads(j.path.read_text(encoding="utf-8"))
        groups.setdefault((j.scenario, j.case, j.agents, j.level, j.policy), []).append(rec)
    return groups


def _conflict_of(rec: dict) -> bool | None:
    s = rec.get("scripted")
    return None if not s else bool(s["conflict"])


def document(jobs: Sequence, *, command: str | None = None, seed: int = 0) -> dict[str, Any]:
    """The ``closed_loop.json`` document of the sweep ``jobs`` (every file must exist)."""
    from experiments.provenance import provenance

    groups = _load(jobs)
    cells: dict[tuple, dict[str, list[dict]]] = {}  # (scenario, case, agents, level) -> policy -> records
    for (sc, case, agents, lv, pol), recs in groups.items():
        cells.setdefault((sc, case, agents, lv), {})[pol] = recs
    pooled: dict[tuple, dict[str, list[dict]]] = {}
    for (sc, case, agents, lv), by_pol in cells.items():
        if len({c for (s, c, _, _) in cells if s == sc}) > 1:  # a scenario's cases pooled (paired by case, seed)
            for pol, recs in by_pol.items():
                pooled.setdefault((sc, "all", agents, lv), {}).setdefault(pol, []).extend(recs)
    cells = {**cells, **pooled}
    rows, tests = [], []
    for (sc, case, agents, lv), by_pol in cells.items():
        ref = by_pol.get(REFERENCE)
        for conflict in ("all", "yes", "no"):
            for pol, recs in by_pol.items():
                keep = [i for i, r in enumerate(recs) if conflict == "all" or _conflict_of(r) == (conflict == "yes")]
                if conflict != "all" and not keep:
                    continue
                sub = [recs[i] for i in keep]
                row = {"scenario": sc, "case": case, "level": lv, "agents": agents, "conflict": conflict,
                       "policy": pol, **summarize(sub)}
                if ref is not None and pol != REFERENCE:
                    row["time_to_clear_diff_s"] = time_diff(sub, [ref[i] for i in keep], seed=seed)
                rows.append(row)
        for t in pair_tests(by_pol, seed=seed):
            tests.append({"scenario": sc, "case": case, "level": lv, "agents": agents, **t})
    doc = {"format": FORMAT, "rows": rows, "tests": tests}
    doc["checks"] = acceptance(doc, cells, seed=seed)
    doc["provenance"] = provenance(seed, command)
    return doc


def save_document(doc: dict[str, Any], out: Path) -> list[Path]:
    """Write ``closed_loop.json`` (atomically) and the figures; returns the figure paths."""
    from experiments.closed_loop.figure import save_figures
    from recognizer.atomic import write_json

    write_json(Path(out) / "closed_loop.json", doc)
    return save_figures(doc, Path(out))


# --------------------------------------------------------------------------- acceptance

def _row(doc, sc, case, lv, agents, pol, conflict="all"):
    for r in doc["rows"]:
        if (r["scenario"], r["case"], r["level"], r["agents"], r["policy"], r["conflict"]) == \
                (sc, case, lv, agents, pol, conflict):
            return r
    return None


def _test(doc, sc, case, lv, agents, a, b, metric):
    for t in doc["tests"]:
        if (t["scenario"], t["case"], t["level"], t["agents"], t["metric"]) == (sc, case, lv, agents, metric) \
                and {t["a"], t["b"]} == {a, b}:
            return t
    return None


def acceptance(doc: dict[str, Any], cells: dict, *, seed: int = 0) -> list[dict[str, Any]]:
    """The acceptance criteria of issue 21 on every (scenario, case, agents) the sweep covers
    (``case`` ``all``: the scenario's cases pooled), each ``{"name", "scenario", "case", "agents",
    "value", "pass"}``; criteria whose policies or levels were not run are left out."""
    out = []

    def add(name, sc, case, agents, value, ok):
        out.append({"name": name, "scenario": sc, "case": case, "agents": agents, "value": value, "pass": bool(ok)})

    keys = sorted({(sc, case, agents) for (sc, case, agents, _) in cells})
    for sc, case, agents in keys:
        levels = [lv for (s, c, a, lv) in cells if (s, c, a) == (sc, case, agents)]
        top = "full" if "full" in levels else levels[-1]
        rate = lambda pol, lv=top, cf="all": (lambda r: None if r is None else r["unsafe_rate"])(  # noqa: E731
            _row(doc, sc, case, lv, agents, pol, cf))
        p = lambda a, b, m="unsafe": (lambda t: None if t is None else t["p_value"])(  # noqa: E731
            _test(doc, sc, case, top, agents, a, b, m))
        for pol, lo, hi in (("oracle", None, 0.03), ("naive", 0.25, None), ("blind", 0.40, None),
                            ("cautious", None, 0.05)):
            v = rate(pol)
            if v is not None:
                ok = (lo is None or v >= lo) and (hi is None or v <= hi)
                gap = None if pol in ("oracle", "cautious") else p(pol, "oracle")
                add(f"unsafe rate {pol} ({top}) {'>=' if lo is not None else '<='} {lo if lo is not None else hi:g}"
                    + ("" if gap is None else " and worse than oracle at p < 0.01"), sc, case, agents,
                    {"rate": v, "p_vs_oracle": gap}, ok and (gap is None or gap < 0.01))
        cr, orr = _row(doc, sc, case, top, agents, "cautious", "no"), _row(doc, sc, case, top, agents, "oracle", "no")
        if cr is not None and orr is not None and cr["time_to_clear_s"] is not None and orr["time_to_clear_s"]:
            d = cr["time_to_clear_s"] - orr["time_to_clear_s"]
            add(f"cautious >= 2 s slower than oracle on non-conflicting episodes ({top})", sc, case, agents,
                {"diff_s": d, "p": p("cautious", "oracle", "time_to_clear")}, d >= 2.0)
        gaps = {}
        for lv in levels:
            a, b = rate("naive", lv), rate(REFERENCE, lv)
            if a is not None and b is not None:
                gaps[lv] = a - b
        if "none" in gaps and "full" in gaps:
            add("naive - oracle_visible unsafe gap larger at full than at none by >= 0.10", sc, case, agents,
                {"gap_full": gaps["full"], "gap_none": gaps["none"], "difference": gaps["full"] - gaps["none"]},
                gaps["full"] - gaps["none"] >= 0.10)
        if "none" in levels and "full" in levels:
            on, of = cells.get((sc, case, agents, "none"), {}).get("oracle"), \
                cells.get((sc, case, agents, "full"), {}).get("oracle")
            if on and of and len(on) == len(of):
                d, pv = mcnemar([r["unsafe"] for r in of], [r["unsafe"] for r in on])
                add("oracle flat across levels (|full - none| <= 0.05, McNemar p >= 0.05)", sc, case, agents,
                    {"diff": d, "p": pv}, abs(d) <= 0.05 and pv >= 0.05)
        recs = [pol for (s, c, a, lv), by in cells.items() if (s, c, a, lv) == (sc, case, agents, top)
                for pol in by if pol.startswith("recognizer:")]
        for pol in dict.fromkeys(recs):
            r, n_, ov = (_row(doc, sc, case, top, agents, x) for x in (pol, "naive", REFERENCE))
            if None in (r, n_, ov) or None in (r["time_to_clear_s"], n_["time_to_clear_s"], ov["time_to_clear_s"]):
                continue
            between = lambda x, a, b: min(a, b) - 1e-9 <= x <= max(a, b) + 1e-9  # noqa: E731
            add(f"{pol} between oracle_visible and naive in unsafe rate and time ({top})", sc, case, agents,
                {"unsafe": r["unsafe_rate"], "time_s": r["time_to_clear_s"]},
                between(r["unsafe_rate"], ov["unsafe_rate"], n_["unsafe_rate"])
                and between(r["time_to_clear_s"], ov["time_to_clear_s"], n_["time_to_clear_s"]))
    return out


def checks(doc: dict[str, Any]) -> list[str]:
    """The acceptance checks as console lines."""
    lines = []
    for c in doc.get("checks", []):
        v = ", ".join(f"{k} {x:.3g}" if isinstance(x, float) else f"{k} {x}" for k, x in c["value"].items())
        lines.append(f"{'PASS' if c['pass'] else 'FAIL'} {c['scenario']} case {c['case']} ({c['agents']}): "
                     f"{c['name']}: {v}")
    return lines


def table(doc: dict[str, Any]) -> str:
    """The console table: one line per row with conflict ``all``."""
    lines = [f"{'scenario':12s} {'case':4s} {'level':9s} {'policy':26s} {'n':>4s} {'unsafe':>7s} {'coll':>5s} "
             f"{'fault':>5s} {'time [s]':>13s} {'false go':>8s} {'false yld':>9s} {'hidden':>6s}"]
    fmt = lambda x, f: "-" if x is None else format(x, f)  # noqa: E731
    for r in doc["rows"]:
        if r["conflict"] != "all":
            continue
        t = "-" if r["time_to_clear_s"] is None else f"{r['time_to_clear_s']:.1f} +- {r['time_to_clear_se_s'] or 0:.1f}"
        lines.append(f"{r['scenario']:12s} {r['case']:4s} {r['level']:9s} {r['policy'][:26]:26s} {r['episodes']:4d} "
                     f"{fmt(r['unsafe_rate'], '7.2f')} {r['collisions']:5d} {r['at_fault_collisions']:5d} {t:>13s} "
                     f"{fmt(r['false_go_rate'], '8.3f')} {fmt(r['false_yield_rate'], '9.3f')} "
                     f"{fmt(r['hidden_share'], '6.2f')}")
    return "\n".join(lines)




# --------------------------------------------------------------------------- the docs' results

def summary(doc: dict[str, Any]) -> dict[str, Any]:
    """The part of a ``closed_loop.json`` document the docs keep (``docs/data/closed_loop.json``, written by
    ``tools/render_docs.py --from closed-loop=DIR``): the rows over all episodes, the tests against
    ``oracle_visible``, the checks and the provenance."""
    return {"format": doc["format"], "rows": [r for r in doc["rows"] if r["conflict"] == "all"],
            "tests": [t for t in doc["tests"] if REFERENCE in (t["a"], t["b"])],
            "checks": doc.get("checks", []), "provenance": doc["provenance"]}


def markdown(doc: dict[str, Any], *, provenance_line: bool = True) -> str:
    """The results as Markdown tables (one per scenario, case and agents; every episode), the checks
    and (``provenance_line``) the command that made them; the docs' Results page shows it
    (``tools/render_docs.py``)."""
    fmt = lambda x, f: "–" if x is None else format(x, f)  # noqa: E731
    out = []
    groups: dict[tuple, list[dict]] = {}
    for r in doc["rows"]:
        if r["conflict"] == "all":
            groups.setdefault((r["scenario"], r["case"], r["agents"]), []).append(r)
    for (sc, case, agents), rows in groups.items():
        out += [f"**{sc}, case {case}, {agents} agents** ({rows[0]['episodes']} paired episodes per row)", "",
                "| level | policy | unsafe [95 % CI] | collisions (at fault) | seen only by SUMO / cross-check "
                "| time to clear [s] | vs oracle_visible [s] | false go | false yield | hidden |",
                "|---|---|---|---|---|---|---|---|---|---|"]
        for r in rows:
            ci = r.get("unsafe_ci")  # (our runs write it; DESIGN.md does not require it)
            d = r.get("time_to_clear_diff_s")
            diff = "–" if not d else format(d["diff"], "+.1f")
            seen = r.get("collisions_seen_only_by")  # (older result files have not got it)
            seen = "–" if seen is None else f"{seen['sumo']} / {seen['cross_check']}"
            out.append(
                f"| {r['level']} | `{r['policy']}` | {fmt(r['unsafe_rate'], '.2f')}"
                f"{'' if ci is None else f' [{ci[0]:.2f}, {ci[1]:.2f}]'} | {r['collisions']} ({r['at_fault_collisions']}) "
                f"| {seen} | {fmt(r['time_to_clear_s'], '.1f')} ± {fmt(r['time_to_clear_se_s'], '.1f')} "
                f"| {diff} | {fmt(r['false_go_rate'], '.3f')} "
                f"| {fmt(r['false_yield_rate'], '.3f')} | {fmt(r['hidden_share'], '.2f')} |")
        out.append("")
    if doc.get("checks"):
        out += ["Acceptance checks (issue 21):", ""] + [f"- {line}" for line in checks(doc)]
    if provenance_line:
        p = doc["provenance"]
        out += ["", f"Made by `{p['command']}` (seed {p['seed']}, ogrit-sim {p['version']}, commit {p['commit']})."]
    return "\n".join(out)


def _main(argv: list[str] | None = None) -> int:
    """``python -m experiments.closed_loop.report OUT/closed_loop.json [--summary FILE]``: print the Markdown
    results (and write the summary the docs keep)."""
    import argparse

    ap = argparse.ArgumentParser(description=_main.__doc__)
    ap.add_argument("document", type=Path)
    ap.add_argument("--summary", type=Path, default=None, help="write the docs' summary JSON here")
    args = ap.parse_args(argv)
    doc = json.loads(args.document.read_text(encoding="utf-8"))
    if args.summary is not None:
        from recognizer.atomic import write_text

        doc = summary(doc)
        write_text(args.summary, json.dumps(doc, separators=(",", ":")) + "\n")
    print(markdown(doc))
    return 0


if __name__ == "__main__":
    raise SystemExit(_main())


__all__ = ["document", "save_document", "acceptance", "checks", "table", "summary", "markdown", "FORMAT"]
