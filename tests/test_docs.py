"""The docs cannot drift: generated pages equal their render, every subpackage has an API page, and no file
names a path of the machine it was made on.

(``mkdocs build --strict``, run by ``.ci/run``, fails on a broken link or a missing page; these tests need
no MkDocs.)
"""

from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

import pytest
from scripts import load_script

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("recognizer", "ogrit_sim", "experiments")


def _render_docs():
    return load_script("tools/render_docs.py", register=True)  # (its dataclasses look their module up)


@pytest.fixture(scope="module")
def rd():
    return _render_docs()


def test_the_checked_in_pages_are_what_the_script_renders_from_the_checked_in_files(rd):
    docs = rd.load()
    assert any(k.startswith("demo/") for k in docs), "docs/data holds the demo's metrics.json files"
    for page, path in rd.PAGES.items():
        assert path.read_text(encoding="utf-8") == rd.render(page, docs), (
            f"{path.relative_to(ROOT)} is stale: run python tools/render_docs.py")


def test_the_results_page_shows_the_files_numbers(rd):
    docs = rd.load()
    text = rd.render("results", docs)
    heck = docs["demo/heckstrasse/metrics.json"]["models"]["ogrit"]
    assert f"{heck['true_goal_prob']:.3f} ± {heck['true_goal_prob_sem']:.3f}" in text
    assert docs["demo/heckstrasse/metrics.json"]["provenance"]["command"] in text


def test_the_realism_table_shows_the_files_numbers(rd):
    docs = rd.load()
    doc = docs["realism.json"]
    text = rd.render("results", docs)
    names = list(doc["scenarios"])
    assert "| statistic | held at | human band | " + " | ".join(names) + " |" in text
    row = next(line for line in text.splitlines() if line.startswith("| `lat_acc_junction` | p95 |"))
    cells = [c.strip().strip("*") for c in row.strip("|").split("|")][3:]
    assert cells == [f"{e['stats']['lat_acc_junction']['p95']:.3g}" for e in doc["scenarios"].values()]
    counts = next(line for line in text.splitlines() if line.startswith("| teleports / track gaps |"))
    assert [c.strip().strip("*") for c in counts.strip("|").split("|")][3:] == [
        f"{e['teleports']} / {e['track_gaps']}" for e in doc["scenarios"].values()]
    assert doc["provenance"]["command"] in text


def test_a_realism_value_out_of_its_band_is_bold(rd):
    doc = DESIGN_FORMATS["realism.json"]  # speed p95 13.0 against the file's band [5, 11]
    text = rd.render_realism({"realism.json": doc})
    assert "| `speed` | p95 | 5 to 11 m/s | **13** |" in text


def _subpackages() -> list[str]:
    return sorted(p.parent.relative_to(ROOT).as_posix().replace("/", ".")
                  for top in PACKAGES for p in (ROOT / top).rglob("__init__.py") if "__pycache__" not in p.parts)


def test_every_subpackage_has_an_api_page_in_the_nav():
    nav = (ROOT / "mkdocs.yml").read_text(encoding="utf-8")
    for name in _subpackages():
        page = ROOT / "docs" / "api" / f"{name}.md"
        assert page.exists(), f"{name}: no API page docs/api/{name}.md"
        assert re.search(rf"^::: {re.escape(name)}$", page.read_text(encoding="utf-8"), re.M), page
        assert f"api/{name}.md" in nav, f"{name}: its API page is not in mkdocs.yml's nav"
    for top in PACKAGES:  # the modules directly in a top package are on its page
        text = (ROOT / "docs" / "api" / f"{top}.md").read_text(encoding="utf-8")
        for mod in sorted((ROOT / top).glob("*.py")):
            if mod.stem != "__init__":
                assert f"::: {top}.{mod.stem}" in text, f"{top}.{mod.stem} is missing from docs/api/{top}.md"


def _tracked_text_files() -> list[Path]:
    try:
        out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout
        files = [ROOT / f for f in out.splitlines()]
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    return [f for f in files if f.is_file() and f.suffix not in (".png", ".svg", ".gif", ".parquet")]


def test_no_file_names_a_path_of_this_machine_or_speaks_of_landings():
    machine = re.compile("|".join(["/" + "work/", "/" + "home/", "/" + "root/"]))
    landing = re.compile(r"\blanding", re.I)
    bad = []
    for f in _tracked_text_files():
        rel = f.relative_to(ROOT).as_posix()
        if rel == "tests/test_docs.py":
            continue
        try:
            text = f.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue
        in_data = rel.startswith("docs/data/")  # result files: no absolute path at all, temporary ones included
        for pat in (machine, landing) + ((re.compile('"/[a-z]'),) if in_data else ()):
            m = pat.search(text)
            if m:
                line = text.count("\n", 0, m.start()) + 1
                bad.append(f"{rel}:{line}: {text.splitlines()[line - 1].strip()[:100]}")
    assert not bad, "\n".join(bad)


def test_the_changelog_lists_every_moved_module():
    from recognizer.moved import MOVED

    text = (ROOT / "CHANGELOG.md").read_text(encoding="utf-8")
    missing = [old for old, new in MOVED.items() if f"| `{old}` | `{new}` |" not in text]
    assert not missing, f"CHANGELOG.md's moved-modules table lacks {missing}"


# ---------------------------------------------------------------- renderers of the kinds others produce

PROV = {"command": "ogrit-sim experiment x --out x", "seed": 0, "version": "0.2.0", "commit": "abc"}
DESIGN_FORMATS = {  # the smallest file of each kind in the format of DESIGN.md
    "stress.json": {"kinds": {"parked": [
        {"level": 0.0, "occlusion": {"target_hidden": 0.1, "vehicle_in_front_missing": 0.5},
         "models": {"ogrit": {"fixed": {"true_goal_prob": 0.71, "sem": 0.01, "accuracy": 0.7, "recognised_share": 0.9,
                                        "n": 100}, "remaining": {"true_goal_prob": 0.7, "sem": 0.01, "n": 90},
                              "conflict_auroc": 0.8, "false_go_rate": 0.1}}}]}, "provenance": PROV},
    "closed_loop.json": {"format": "ogrit-sim/closed_loop/2", "rows": [
        {"scenario": "bendplatz", "case": "minor", "level": "full", "agents": "reactive", "conflict": "all",
         "policy": "recognizer:ogrit@0.4", "episodes": 20, "unsafe": 2, "unsafe_rate": 0.1, "collisions": 0,
         "at_fault_collisions": 0, "time_to_clear_s": 7.1, "time_to_clear_se_s": 0.4, "hidden_share": 0.3,
         "false_go_rate": 0.05, "false_yield_rate": 0.2}],
        "tests": [{"scenario": "bendplatz", "case": "minor", "level": "full", "a": "naive", "b": "oracle",
                   "metric": "unsafe", "diff": 0.05, "p_value": 0.2}], "provenance": PROV},
    "realism.json": {"scenarios": {"heckstrasse": {
        "source": "simulated", "duration_s": 600, "teleports": 0, "track_gaps": 0,
        "stats": {"speed": {"median": 8.2, "p5": 1.0, "p95": 13.0, "p99": 14.0, "n": 1000}},
        "bands": {"speed": [5.0, 11.0]}}}, "provenance": PROV},
    "paper/within/bendplatz/metrics.json": {"scenario": "bendplatz", "models": {
        "ogrit": {"true_goal_prob": 0.70, "true_goal_prob_sem": 0.01, "n_samples": 9000},
        "grit": {"true_goal_prob": 0.66, "true_goal_prob_sem": 0.01, "n_samples": 9000}}, "provenance": PROV},
    "network_fidelity.json": {"benchmark": "network_fidelity", "targets": {"median_m": 0.5, "p95_m": 1.5},
                              "scenarios": {"bendplatz": {"ref_to_ours_median": 0.0, "ref_to_ours_p95": 0.21,
                                                          "ours_to_ref_median": 0.0, "ours_to_ref_p95": 0.18,
                                                          "normal_ref_to_ours_p95": 0.0, "normal_ours_to_ref_p95": 0.0,
                                                          "ok": True}},
                              "history": None, "provenance": PROV},
    "learning_curve.json": {"scenarios": {"bendplatz": {"ogrit": [
        {"train_minutes": 5, "true_goal_prob": 0.6, "sem": 0.02, "seed_sd": 0.01, "seeds": 3, "queries": 500},
        {"train_minutes": 20, "true_goal_prob": 0.7, "sem": 0.02, "seed_sd": 0.01, "seeds": 3, "queries": 500}]}},
        "provenance": PROV},
}


@pytest.mark.parametrize("name", sorted(DESIGN_FORMATS))
def test_a_result_kind_is_rendered_when_its_file_is_there_and_left_out_when_not(rd, name):
    docs = rd.load()
    kind = next(r for r in rd.RENDERERS if any(Path(name).match(p) for p in r.patterns))
    without = {k: v for k, v in docs.items() if not any(Path(k).match(p) for p in kind.patterns)}
    assert f"## {kind.title}" not in rd.render(kind.page, without)
    text = rd.render(kind.page, {**docs, name: DESIGN_FORMATS[name]})
    assert f"## {kind.title}" in text and "ogrit-sim experiment x --out x" in text


@pytest.mark.parametrize("folder, title", [("closed_loop_models", "Closed loop: the recognizers compared"),
                                           ("closed_loop_places", "Closed loop: the other places")])
def test_the_closed_loops_wider_sweeps_render_from_their_own_folders(rd, folder, title):
    docs = {k: v for k, v in rd.load().items() if not k.startswith(f"{folder}/")}
    assert f"## {title}" not in rd.render("results", docs)
    text = rd.render("results", {**docs, f"{folder}/closed_loop.json": DESIGN_FORMATS["closed_loop.json"]})
    section = text.split(f"## {title}", 1)[1].split("\n## ", 1)[0]
    assert "`recognizer:ogrit@0.4`" in section and "ogrit-sim experiment x --out x" in section


def test_refreshing_from_a_run_rewrites_the_machines_paths(rd, tmp_path):
    run = tmp_path / "my-demo"
    (run / "bendplatz").mkdir(parents=True)
    doc = {"scenario": "bendplatz", "models": {}, "provenance": {**PROV, "command": f"ogrit-sim demo --out {run}"}}
    (run / "bendplatz" / "metrics.json").write_text(json.dumps(doc))
    (run / "verify.json").write_text(json.dumps({"model": str(run / "models" / "ogrit.json"), "propositions": []}))
    data = tmp_path / "docs" / "data"
    rd.refresh_from_demo(run, data)
    copied = (data / "demo" / "bendplatz" / "metrics.json").read_text()
    assert str(tmp_path) not in copied and "ogrit-sim demo --out my-demo" in copied
    assert json.loads((data / "verify.json").read_text())["model"] == "my-demo/models/ogrit.json"


def test_the_api_pages_show_doctests_as_code():
    pytest.importorskip("griffe", reason="griffe (the docs extra) is not installed")
    mod = load_script("docs/hooks/griffe_doctests.py")
    text = "Intro.\n\n    >>> x = [1][:, None]\n    >>> x\n    1\n\nAfter."
    assert mod.fence_doctests(text) == ("Intro.\n\n    ```pycon\n    >>> x = [1][:, None]\n    >>> x\n    1\n"
                                        "    ```\n\nAfter.")


def test_refreshing_one_benchmark_keeps_the_others(rd, tmp_path):
    """``--from bench=DIR`` with one benchmark's file replaces that file only (it had emptied the folder)."""
    data = tmp_path / "docs" / "data"
    (data / "bench").mkdir(parents=True)
    for name in ("bench_a", "bench_b"):
        (data / "bench" / f"{name}.json").write_text(json.dumps({"benchmark": name, "old": True}))
    run = tmp_path / "runs"
    run.mkdir()
    (run / "bench_a.json").write_text(json.dumps({"benchmark": "bench_a", "old": False}))
    rd.refresh_from("bench", run, data)
    assert json.loads((data / "bench" / "bench_a.json").read_text())["old"] is False
    assert json.loads((data / "bench" / "bench_b.json").read_text())["old"] is True


def test_the_sharing_block_pairs_the_per_scenario_run_with_the_shared_one(rd):
    pt = lambda a, seeds: {"train_minutes": a, "true_goal_prob": sum(seeds) / len(seeds), "per_seed": seeds}  # noqa: E731
    shared = {"training": "shared", "scenarios": {"bendplatz": {"ogrit": [pt(5.0, [0.60, 0.70])],
                                                                "grit": [pt(5.0, [0.50, 0.55])]}}}
    alone = {"training": "per-scenario", "scenarios": {"bendplatz": {"ogrit": [pt(5.0, [0.65, 0.69])],
                                                                     "grit": [pt(5.0, [0.50, 0.55])]}}}
    text = rd.sharing_block(shared, alone)
    assert "| Bendplatz | 5 | +0.020 (-0.010 to +0.050) | +0.000 (+0.000 to +0.000) |" in text
    assert "| scenario | training minutes | OGRIT | GRIT |" in text


def test_the_sharing_block_takes_the_shared_run_that_has_the_per_scenario_runs_amounts(rd):
    """With a curve and a one-amount run both shared, the per-scenario run is compared with the curve
    (the run with its amounts), and the one-amount run's block says what kind of run it is."""
    pt = lambda a, seeds: {"train_minutes": a, "true_goal_prob": sum(seeds) / len(seeds), "sem": 0.01,  # noqa: E731
                           "seed_sd": 0.0, "seeds": len(seeds), "queries": 100, "per_seed": seeds}
    curve = {"training": "shared", "scenarios": {"bendplatz": {"ogrit": [pt(5.0, [0.60, 0.70]), pt(45.0, [0.7, 0.7])]}},
             "provenance": PROV}
    single = {"training": "shared", "scenarios": {"bendplatz": {"ogrit": [pt(135.0, [0.75, 0.75])]}},
              "provenance": PROV}
    alone = {"training": "per-scenario", "scenarios": {"bendplatz": {"ogrit": [pt(5.0, [0.65, 0.69]),
                                                                               pt(45.0, [0.7, 0.7])]}},
             "provenance": PROV}
    files = {"learning_curve_at-135/learning_curve.json": single, "learning_curve/learning_curve.json": curve,
             "learning_curve_per-scenario/learning_curve.json": alone}  # the one-amount run first
    text = rd.render_learning_curve(files)
    assert "| Bendplatz | 5 | +0.020 (-0.010 to +0.050) |" in text  # paired with the curve, not the 135 run
    assert text.count("A run of one amount") == 1 and "at 135 training minutes" in text
    # a longer curve on other recordings (simulated for 135 min) has the same amounts and more: the
    # per-scenario run (simulated for 45) is still paired with the curve of its own recordings
    longer = {"training": "shared", "settings": {"simulated_minutes": 135.0}, "provenance": PROV,
              "scenarios": {"bendplatz": {"ogrit": [pt(5.0, [0.9, 0.9]), pt(45.0, [0.9, 0.9]), pt(135.0, [0.9, 0.9])]}}}
    for d in (curve, alone):
        d["settings"] = {"simulated_minutes": 45.0}
    files = {"learning_curve_full/learning_curve.json": longer, "learning_curve/learning_curve.json": curve,
             "learning_curve_per-scenario/learning_curve.json": alone}
    text = rd.render_learning_curve(files)
    assert "| Bendplatz | 5 | +0.020 (-0.010 to +0.050) |" in text and "the recordings simulated for 135 minutes" in text


def test_the_learning_curve_cost_line_says_what_training_took(rd):
    doc = {"settings": {}, "training": "shared",
           "timing": {"scenarios": {"bendplatz": {"extraction_s": 600.0, "simulated_min": 100.0}},
                      "training_cpu_s": {"5": {"ogrit": 30.0, "lstm": 90.0}, "45": {"ogrit": 120.0, "lstm": 480.0}}}}
    line = rd.curve_cost(doc)
    assert "Bendplatz 6.0 s a simulated minute" in line
    assert "Training took 2 CPU minutes at 5 min, 10 CPU minutes at 45 min (all seeds; the LSTM 75 %, 80 % of it)" \
        in line
    doc["timing"].pop("training_cpu_s")  # a file of an older version: no training sentence
    assert "Training" not in rd.curve_cost(doc)
    assert "shared with other jobs: the load inflates these times" in line and "empty cache" not in line
    doc["timing"].update(started_empty=True, wall_s_this_invocation=4200.0, cpu_s_this_invocation=8040.0, jobs=2,
                         load_average_at_start=0.12)  # a run that computed everything, on an idle machine
    line = rd.curve_cost(doc)
    assert line.startswith("*Cost: this invocation made the whole run from an empty cache in 70 minutes wall on 2 jobs "
                           "(134 CPU minutes, its workers' included). Extracting its 100 simulated minutes took 10 ")
    assert "load average 0.12 when the run began" in line and "inflates" not in line


def test_the_learning_curve_page_pairs_the_findings_over_seeds(rd):
    """With several seeds, each finding's difference is paired by seed (the models of a seed saw the same
    traffic): its mean, its range over the seeds and how often it is positive, at the largest amount."""
    pt = lambda a, seeds: {"train_minutes": a, "true_goal_prob": sum(seeds) / len(seeds), "sem": 0.01,  # noqa: E731
                           "seed_sd": 0.0, "seeds": len(seeds), "queries": 100, "per_seed": seeds}
    doc = {"scenarios": {"a": {"ogrit": [pt(5.0, [0.9, 0.9, 0.9]), pt(45.0, [0.70, 0.60, 0.65])],
                               "lstm": [pt(5.0, [0.1, 0.1, 0.1]), pt(45.0, [0.72, 0.62, 0.60])]},
                         "b": {"ogrit": [pt(5.0, [0.9, 0.9, 0.9]), pt(45.0, [0.80, 0.80, 0.80])],
                               "lstm": [pt(5.0, [0.1, 0.1, 0.1]), pt(45.0, [0.84, 0.82, 0.80])]}}}
    lines = rd.paired_over_seeds(doc["scenarios"], 45.0)
    # seed means: ogrit 0.75, 0.70, 0.725; lstm 0.78, 0.72, 0.70 -> +0.03, +0.02, -0.025
    assert lines == ["- LSTM - OGRIT at 45 min, paired over 3 seeds (mean over the scenarios): +0.008 "
                     "(seeds -0.025 to +0.030; positive in 2 of 3)."]
    assert lines[0] in "\n".join(rd.curve_findings(doc))
    one = {sc: {m: [{**p, "per_seed": p["per_seed"][:1]} for p in pts] for m, pts in ms.items()}
           for sc, ms in doc["scenarios"].items()}
    assert rd.paired_over_seeds(one, 45.0) == []  # one seed: nothing to pair


def test_the_learning_curve_page_says_when_more_data_calibrates_rather_than_sharpens(rd):
    """A model whose true-goal probability falls while its cross-entropy falls too is better calibrated,
    not worse: the generated finding says so, from the numbers."""
    pts = lambda a, b: [{"train_minutes": 5.0, "true_goal_prob": a[0], "accuracy": a[1], "cross_entropy": a[2],  # noqa: E731
                         "sem": 0.01, "seed_sd": 0.0, "seeds": 1, "queries": 100},
                        {"train_minutes": 45.0, "true_goal_prob": b[0], "accuracy": b[1], "cross_entropy": b[2],
                         "sem": 0.01, "seed_sd": 0.0, "seeds": 1, "queries": 100}]
    doc = {"scenarios": {"bendplatz": {"ogrit": pts((0.68, 0.71, 0.73), (0.65, 0.72, 0.55)),
                                       "grit": pts((0.60, 0.65, 0.90), (0.64, 0.70, 0.70))}}}
    text = "\n".join(rd.curve_findings(doc))
    assert "OGRIT from 5 to 45 min" in text and "better calibrated with more data" in text
    assert "GRIT from 5 to 45 min" in text and "both scores improve" in text


def test_a_second_sensitivity_run_is_rendered_after_the_first_without_its_introduction(rd):
    """``calibration_sensitivity.json`` first with the explanation, a run of longer trials after it."""
    dirs = lambda r: {"rise_mean": r, "rise_sem": 0.01, "stands_out": True, "parts_mean": {"speed": r},  # noqa: E731
                      "parts_sem": {"speed": 0.01}, "weighted": {}}
    run = lambda d: {"settings": {"step": 0.1, "seeds": 3}, "provenance": PROV,  # noqa: E731
                     "scenarios": {"heckstrasse": {"trials": 51, "duration": d, "floor": {"mean": 5.0, "sd": 1.0},
                                                   "truth": {"tau": 1.4},
                                                   "parameters": {"tau": {"down": dirs(0.1), "up": dirs(0.2),
                                                                          "identifiable": True,
                                                                          "identifiable_weighted": False,
                                                                          "seen_by": ["speed"]}}}}}
    text = rd.render_calibration({"calibration_sensitivity_1800.json": run(1800.0),
                                  "calibration_sensitivity.json": run(600.0)})
    assert text.count("### Which parameters the objective can tell apart") == 1
    assert text.index("51 trials of 600 s") < text.index("The same measurement with trials of 1800 s")
    assert "| tau | 1.400 | +0.100 ± 0.010 | +0.200 ± 0.010 | yes | speed +0.150 | **no** | speed |" in text


def test_a_sensitivity_run_of_the_moments_renders_with_its_own_explanation_and_shifts(rd):
    """A run of the moments' objective: its own heading and columns (the shift of the parameter's own moment
    [se]), after the distributions' runs, whatever the order of the files."""
    def dirs(r, shift):
        return {"rise_mean": r, "rise_sem": 0.5, "stands_out": r > 1.0, "parts_mean": {"headway": r, "turn": 0.1},
                "parts_sem": {"headway": 0.5, "turn": 0.1}, "shift_mean": {"headway": shift, "turn": 0.0},
                "shift_sem": {"headway": 0.1, "turn": 0.1}}
    sc = {"trials": 51, "duration": 1800.0, "floor": {"mean": 7.5, "sd": 2.0}, "truth": {"tau": 1.4},
          "objective": "moments", "parameters": {"tau": {"down": dirs(9.0, -3.0), "up": dirs(8.0, 2.9), "identifiable": True,
                                 "own_moment": "headway", "seen_by": ["headway"]}}}
    moments = {"settings": {"step": 0.1, "seeds": 3}, "provenance": PROV, "scenarios": {"heckstrasse": sc}}
    old = {"settings": {"step": 0.1, "seeds": 3}, "provenance": PROV,
           "scenarios": {"heckstrasse": {"trials": 51, "duration": 600.0, "floor": {"mean": 5.0, "sd": 1.0},
                                         "truth": {"tau": 1.4}, "parameters": {}}}}
    text = rd.render_calibration({"calibration_sensitivity_moments.json": moments, "calibration_sensitivity.json": old})
    assert text.index("### Which parameters the objective can tell apart") \
        < text.index("#### The default objective: the moments")
    assert "objective at the known parameters 7.50 se² (sd 2.00 over the seeds)" in text
    assert "| tau | 1.400 | +9.00 ± 0.50 | +8.00 ± 0.50 | yes | headway -3.00 / +2.90 | headway +8.50, turn +0.10 |" \
        in text


def test_a_second_recovery_run_is_rendered_after_the_first_without_its_introduction(rd):
    """``calibration_recovery.json`` first with the explanation, a run of longer trials after it, each with its
    own table; a run's settings name its trial length."""
    def run(d, tau):
        p = {"name": "tau", "truth": 1.4, "default": 1.0, "calibrated": tau, "rel_error": abs(tau - 1.4) / 1.4,
             "ok": abs(tau - 1.4) / 1.4 <= 0.1}
        return {"settings": {"budget": 60, "duration": d, "truth_duration": 1800.0, "sampler": "cmaes", "jobs": 2,
                             **({"objective": "moments"} if d == 1800.0 else {})},
                "provenance": PROV, "rows": [{"scenario": "heckstrasse", "trials": 60, "wall_s": 100.0,
                                              "trial_seconds": 190.0, "distance_default": 10.0,
                                              "distance_calibrated": 6.0, "distance_truth": 5.5, "drop": 0.4,
                                              "drop_at_truth": 0.45, "parameters": [p], "turning": []}]}

    off = run(1800.0, 1.45)
    off["settings"]["truth_drivers"] = {"accel": 2.4}
    text = rd.render_calibration({"calibration_recovery_1800.json": run(1800.0, 1.45),
                                  "calibration_recovery.json": run(600.0, 1.7), "calibration_recovery_off.json": off})
    assert "60 trials of 1800 s, and known drivers further off the scenario's (`accel` 2.4):" in text
    assert text.count("`benchmarks/calibration_recovery.py`:") == 1
    assert text.index("60 trials of 600 s, objective distributions (sampler cmaes)") \
        < text.index("The same recovery with objective moments (metamodel), 60 trials of 1800 s")
    assert text.index("| tau | 1.400 | 1.000 | 1.700 | 21.4 % | **no** |") \
        < text.index("| tau | 1.400 | 1.000 | 1.450 | 3.6 % | yes |")
    assert "independent run" not in text  # files of before the evaluation have none
    off["rows"][0]["eval"] = {"duration": 7200.0, "seed": 1000, "drop": 0.62, "drop_at_truth": 0.69, "drop_ok": False,
                              "distance": {"default": 9.432, "calibrated": 3.563, "truth": 2.906}}
    text = rd.render_calibration({"calibration_recovery_off.json": off})
    assert ("On an independent run of 7200 s (seed 1000, which no trial used): 9.432 -> 3.563, 62 % lower; "
            "at the known parameters 2.906 (69 % lower).") in text
    assert "teleported" not in text and "s more for the check" not in text  # files of before calibrate's check
    # with calibrate's check: each run's teleports, the verdict (bold when it fails) and the check's time apart
    off["rows"][0]["eval"].update(teleports={"default": 8, "calibrated": 32, "truth": 3}, holds=False,
                                  verdict="check over 7200 s (seed 1000): teleports 8 -> 32; FAILED: the calibrated "
                                          "drivers jam: 32 vehicles teleported (stuck in a queue) against 8 (p = 9.1e-05)")
    off["rows"][0].update(wall_s=340.0, fit_wall_s=100.0)
    text = rd.render_calibration({"calibration_recovery_off.json": off})
    assert ("Vehicles teleported there (stuck in a queue): default 8, calibrated 32, truth 3. `calibrate`'s check: "
            "**FAILED: the calibrated drivers jam: 32 vehicles teleported (stuck in a queue) against 8 (p = 9.1e-05)**."
            in text)
    assert "(100 s wall in this invocation, 240 s more for the check)" in text
    off["rows"][0]["eval"]["verdict"] = "check over 7200 s (seed 1000): teleports 8 -> 9; holds"
    assert "`calibrate`'s check: holds." in rd.render_calibration({"calibration_recovery_off.json": off})


def test_the_fidelity_table_shows_each_commit_beside_the_current_networks(rd):
    docs = rd.load()
    doc = docs["network_fidelity.json"]
    text = rd.render("results", docs)
    first = doc["history"]["commits"][0]
    assert f"`{first['commit']}`: {first['subject']}" in text
    f, old = doc["scenarios"]["frankenburg"], doc["history"]["scenarios"]["frankenburg"][0]
    row = next(line for line in text.splitlines() if line.startswith("| frankenburg |") and "(" in line)
    assert row.split(" | ")[1] == (f"{old['ref_to_ours_p95']:.2f} / {old['ours_to_ref_p95']:.2f} "
                                   f"({old['normal_ref_to_ours_p95']:.2f} / {old['normal_ours_to_ref_p95']:.2f})")
    assert row.rstrip(" |").endswith(f"{f['ref_to_ours_p95']:.2f} / {f['ours_to_ref_p95']:.2f} "
                                     f"({f['normal_ref_to_ours_p95']:.2f} / {f['normal_ours_to_ref_p95']:.2f})")


def test_the_paper_preset_is_rendered_from_its_run_with_the_findings_checked_on_it(rd, tmp_path):
    """``--from paper=OUT`` copies ``experiment paper``'s within and cross-dataset metrics; the block shows
    their numbers and the findings checked on them, above the demo's quick check."""
    run = tmp_path / "paper-run"
    doc = {"scenario": "bendplatz", "provenance": {**PROV, "command": "ogrit-sim experiment paper --out paper-run"},
           "models": {"ogrit": {"true_goal_prob": 0.612, "true_goal_prob_sem": 0.004, "n_samples": 12345},
                      "grit": {"true_goal_prob": 0.634, "true_goal_prob_sem": 0.004, "n_samples": 12345}},
           "paired": {"ogrit-grit": {"diff": -0.022, "se": 0.01, "ci95": [-0.0416, -0.0024], "queries": 12345,
                                     "vehicles": 321}}}
    for part in ("within", "cross-dataset"):
        (run / part / "bendplatz").mkdir(parents=True)
        (run / part / "bendplatz" / "metrics.json").write_text(json.dumps(doc))
    timing = {"extraction": {"bendplatz": {"extraction_s": 5400.0, "simulated_min": 200.0, "recordings": 10},
                             "heckstrasse": {"extraction_s": 1800.0, "simulated_min": 60.0, "recordings": 3}},
              "jobs": 2, "executor": "local", "training_cpu_s": {"lstm": 7200.0, "ogrit": 300.0},
              "wall_s_this_invocation": 5400.0, "wall_s_by_phase": {"extraction": 60.0, "training": 5040.0,
                                                                    "evaluation": 300.0},
              "provenance": {**PROV, "command": "ogrit-sim experiment paper --out paper-run"}}
    (run / "timing.json").write_text(json.dumps({"parts": {"within": timing}}))
    data = tmp_path / "docs" / "data"
    rd.refresh_from("paper", run, data)
    assert sorted(p.relative_to(data).as_posix() for p in data.rglob("*.json")) == [
        "paper/cross-dataset/bendplatz/metrics.json", "paper/timing.json", "paper/within/bendplatz/metrics.json"]
    docs = {**{k: v for k, v in rd.load().items() if not k.startswith(("paper/", "paper_alone/"))}, **rd.load(data)}
    docs["paper_alone/bendplatz/metrics.json"] = {  # OGRIT trained on Bendplatz alone, the same recordings
        "scenario": "bendplatz", "provenance": {**PROV, "command": "ogrit-sim experiment within --scenarios bendplatz"},
        "models": {"ogrit": {"true_goal_prob": 0.630, "n_samples": 12345}, "grit": {"true_goal_prob": 0.634, "n_samples": 12345}},
        "paired": {"ogrit-grit": {"diff": -0.004, "se": 0.005, "ci95": [-0.0138, 0.0058], "vehicles": 321}}}
    text = rd.render("results", docs)
    assert text.index("## At the datasets' scale: the paper preset") < text.index("## Within datasets: the demo")
    block = text.split("## At the datasets' scale: the paper preset")[1].split("\n## ")[0]
    assert "0.612 ± 0.004" in block and "12345" in block
    assert ("- FAIL bendplatz: OGRIT 0.612 > GRIT 0.634; paired ogrit - grit = -0.022 [-0.042, -0.002] over 321 "
            "target vehicles (the interval excludes 0)") in block
    assert "ogrit-sim experiment paper --out paper-run" in block
    assert ("Trained on Bendplatz alone, on the same recordings (GRIT's score is the same to the last digit, so the "
            "data are), OGRIT scores 0.630, +0.018 against the shared trees, and OGRIT - GRIT becomes -0.004 "
            "[-0.014, +0.006] (no clear order). So at this scale sharing costs OGRIT 82% of its gap") in block
    assert "*The alone run: made by `ogrit-sim experiment within --scenarios bendplatz`" in block
    assert "| scenario | OGRIT - GRIT | target vehicles |" in block
    assert "| Bendplatz | -0.022 [-0.042, -0.002] | 321 |" in block
    assert "| mean of the scenarios | -0.022 [-0.042, -0.002] | - |" in block
    cost = next(line for line in block.splitlines() if line.startswith("*Cost of the within part"))
    assert "on 2 workers (local)" in cost and "13 recordings (260 simulated minutes)" in cost
    assert "2.00 hours of worker time (Bendplatz 27.0 s, Heckstrasse 30.0 s a simulated minute" in cost
    assert "about 1.00 hours of wall time" in cost and "training took 125 CPU minutes (LSTM 120.0, OGRIT 5.0)" in cost
    assert "ran 1.50 hours (extraction 1 min, training 84 min, evaluation 5 min)" in cost
    assert "an earlier invocation had extracted the recordings" in cost


def test_the_paper_presets_cross_dataset_part_checks_the_papers_findings_and_what_crossing_costs(rd, tmp_path):
    """The cross-dataset part of ``--from paper=OUT``: its table and figure, the paper's two cross-dataset
    findings checked with their evidence (the LSTM's lead after 0.6 of the trajectory; OGRIT above IGP2 only
    with a paired interval above 0), and each model's cost of crossing against the within part at Neuweiler,
    IGP2 the control that must not move."""
    def bins(early, late):
        return [{"fraction": f / 10, "true_goal_prob": early if f < 6 else late, "n": 10} for f in range(11)]

    prov = {**PROV, "command": "ogrit-sim experiment paper --out paper-run"}
    cross = {"scenario": "neuweiler", "provenance": prov, "models": {
        "ogrit": {"true_goal_prob": 0.40, "true_goal_prob_sem": 0.01, "n_samples": 900, "by_fraction": bins(0.4, 0.4)},
        "ogrit_oracle": {"true_goal_prob": 0.45, "true_goal_prob_sem": 0.01, "n_samples": 900},
        "lstm": {"true_goal_prob": 0.50, "true_goal_prob_sem": 0.01, "n_samples": 900, "by_fraction": bins(0.45, 0.6)},
        "igp2": {"true_goal_prob": 0.32, "true_goal_prob_sem": 0.01, "n_samples": 900}},
        "paired": {"ogrit-igp2": {"diff": 0.08, "se": 0.02, "ci95": [0.041, 0.119], "vehicles": 60}}}
    within = {"scenario": "neuweiler", "provenance": prov, "models": {
        "ogrit": {"true_goal_prob": 0.634, "n_samples": 900}, "ogrit_oracle": {"true_goal_prob": 0.70, "n_samples": 900},
        "lstm": {"true_goal_prob": 0.746, "n_samples": 900}, "igp2": {"true_goal_prob": 0.32, "n_samples": 900}}}
    run = tmp_path / "paper-run"
    for part, doc in (("within", within), ("cross-dataset", cross)):
        (run / part / "neuweiler").mkdir(parents=True)
        (run / part / "neuweiler" / "metrics.json").write_text(json.dumps(doc))
    (run / "cross-dataset" / "true_goal_prob.png").write_bytes(b"\x89PNG cross")
    (run / "cross-dataset" / "selection.json").write_text(json.dumps({"lstm": {"params": {"hidden": 64}}}))
    data = tmp_path / "docs" / "data"
    rd.refresh_from("paper", run, data)
    assert (tmp_path / "docs" / "paper_cross_true_goal_prob.png").read_bytes() == b"\x89PNG cross"
    docs = {**{k: v for k, v in rd.load().items() if not k.startswith(("paper/", "paper_alone/"))}, **rd.load(data)}
    page = rd.render("results", docs)
    quick = page.split("## Cross-dataset: trained on openDD, tested on Neuweiler")[1].split("\n## ")[0]
    assert "The quick check: the run at the datasets' scale is the paper preset's [cross-dataset part]" in quick
    block = page.split("### Across datasets: trained on openDD, tested on Neuweiler")[1].split("\n## ")[0]
    assert "(paper_cross_true_goal_prob.png)" in block and 'LSTM `{"hidden": 64}`' in block
    assert ("- PASS neuweiler: LSTM 0.500 > OGRIT 0.400; LSTM - OGRIT +0.050 before 0.6 of the trajectory, "
            "+0.200 after (the lead larger late, as in the paper)") in block
    assert ("- PASS neuweiler: OGRIT 0.400 > IGP2 0.320; paired ogrit - igp2 = +0.080 [+0.041, +0.119] over 60 "
            "target vehicles (the interval excludes 0)") in block
    cost = next(line for line in block.splitlines() if line.startswith("**What crossing datasets costs at Neuweiler"))
    assert "LSTM -0.246, OGRIT -0.234, OGRIT-Oracle -0.250." in cost
    assert "IGP2, which learns nothing, is the control: the same to the last digit" in cost
    within["models"]["igp2"]["true_goal_prob"] = 0.35  # other test queries: the differences are not clean
    docs["paper/within/neuweiler/metrics.json"] = within
    cost = next(line for line in rd.render("results", docs).splitlines()
                if line.startswith("**What crossing datasets costs at Neuweiler"))
    assert "it differs by -0.030, so the test queries are not the same" in cost
    for doc, p in ((within, 0.323), (cross, 0.32)):  # IGP2 on two seeded subsets of the same 900 queries
        doc["models"]["igp2"].update(true_goal_prob=p, true_goal_prob_sem=0.01, subset="a seeded subset of 500")
    docs["paper/within/neuweiler/metrics.json"] = within
    docs["paper/cross-dataset/neuweiler/metrics.json"] = cross
    cost = next(line for line in rd.render("results", docs).splitlines()
                if line.startswith("**What crossing datasets costs at Neuweiler"))
    assert ("it differs by -0.003, within twice its standard error (0.014). It is scored on a seeded subset of the "
            "queries") in cost and "scored on all 900 test queries in both parts" in cost


def test_bendplatz_more_data_block_pairs_the_seeds_and_draws_its_conclusion_from_the_numbers(rd, tmp_path):
    """The block reads the demo, a learning curve (amounts x draws) and the seeds experiment
    (``--from draws=DIR``); a seed whose two runs differ in test queries is left out, and the conclusion
    ("neither more data nor ... lowers OGRIT") is drawn only when the numbers say so."""
    def metrics(p, n, cmd):
        return {"scenario": "bendplatz", "models": {"ogrit": {"true_goal_prob": p, "n_samples": n}},
                "provenance": {**PROV, "command": cmd}}

    run = tmp_path / "draws"
    for seed, two, whole, n_two in ((0, 0.70, 0.66, 3000), (1, 0.60, 0.65, 4000), (2, 0.62, 0.64, 999)):
        for kind, p, n in (("two", two, n_two), ("all", whole, 4000 if seed == 2 else n_two)):
            f = run / kind / f"seed{seed}" / "bendplatz" / "metrics.json"
            f.parent.mkdir(parents=True)
            extra = "--max-recordings 2 " if kind == "two" else ""
            f.write_text(json.dumps(metrics(p, n, f"ogrit-sim experiment within --out seed{seed} --seed {seed} "
                                                  f"{extra}--models ogrit")))
    data = tmp_path / "data"
    rd.refresh_from("draws", run, data)
    files = {"demo/bendplatz/metrics.json": metrics(0.70, 3000, "ogrit-sim demo"),
             "lc/learning_curve.json": {"training": "shared", "scenarios": {"bendplatz": {"ogrit": [
                 {"train_minutes": 5.0, "true_goal_prob": 0.62, "sem": 0.006, "seed_sd": 0.02,
                  "per_seed": [0.60, 0.62, 0.64], "queries": 3000},
                 {"train_minutes": 45.0, "true_goal_prob": 0.65, "sem": 0.006, "seed_sd": 0.01,
                  "per_seed": [0.64, 0.65, 0.66], "queries": 3000}]}}},
             **rd.load(data)}
    assert rd.draws_pairs(files) == {0: (0.70, 0.66, 3000), 1: (0.60, 0.65, 4000)}
    text = rd.render("results", files)
    block = text.split("## Bendplatz: more training recordings, a lower OGRIT?")[1].split("\n## ")[0]
    assert "| 0 | 0.700 | 0.660 | -0.040 | 3000 |" in block and "| 1 | 0.600 | 0.650 | +0.050 | 4000 |" in block
    assert "+0.005 on average, -0.040 to +0.050, positive in 1 of 2 seeds" in block
    assert "rises from 0.620 at 5 minutes to 0.650 at 45" in block and "above 6 of the curve's 6 draws" in block
    assert "`ogrit-sim experiment within --out seedK --seed K --max-recordings 2 --models ogrit`" in block
    assert "So neither more data nor training on Bendplatz alone lowers OGRIT" not in block  # no sharing run given


def test_a_failed_finding_of_the_demo_shows_its_analysis_and_this_runs_own_interval(rd):
    """Bendplatz's OGRIT-Oracle - OGRIT beyond the tolerance: the page gives the seeds' analysis and the run's
    paired interval (OGRIT-Oracle - OGRIT, the stored ogrit - ogrit_oracle turned round); a FAIL without a
    paired block gets the analysis alone; the report's one-line why names the analysis page."""
    from experiments.evaluation.findings import check_findings

    def doc(paired):
        d = {"scenario": "bendplatz", "models": {"ogrit": {"true_goal_prob": 0.60},
                                                 "ogrit_oracle": {"true_goal_prob": 0.66}}}
        if paired:
            d["paired"] = {"ogrit-ogrit_oracle": {"diff": -0.06, "se": 0.03, "ci95": [-0.12, 0.0], "vehicles": 60}}
        return d

    for with_paired in (True, False):
        docs = [doc(with_paired)]
        checks = [c for c in check_findings(docs) if c.finding == "oracle_close"]
        assert [c.ok for c in checks] == [False]
        (text,) = rd._analysis("oracle_close", checks, docs)
        assert text.startswith("Bendplatz's FAIL is variance") and "heckstrasse_analysis.md#4-" in text
        assert ("This run: paired ogrit_oracle - ogrit = +0.060 [+0.000, +0.120] over 60 target vehicles"
                in text) is with_paired
        assert "analysis: `docs/heckstrasse_analysis.md`" in checks[0].markdown()
