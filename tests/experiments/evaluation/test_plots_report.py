import json

import numpy as np

from recognizer.atomic import write_json
from experiments.evaluation.metrics import scenario_metrics
from experiments.evaluation.plots import draw_figure, save_figure
from experiments.evaluation.report import overall_text, render_report, write_report
from recognizer.samples import COLUMNS, Samples


def _docs():
    n = 40
    sid = np.repeat(np.arange(n // 2), 2)
    label = np.tile([True, False], n // 2)
    frac = np.repeat(np.linspace(0, 1, n // 2), 2)
    cols = {c: np.zeros(n) for c, k in COLUMNS.items() if k == "float64"}
    cols.update(sample_id=sid, label=label, fraction=frac, goal_index=np.tile([0, 1], n // 2),
                scenario=["heckstrasse"] * n, recording=["30"] * n, ego_id=["e"] * n, target_id=["t"] * n,
                goal_type=["straight-on"] * n)
    s = Samples(cols)
    p_true = np.linspace(0.5, 0.95, n // 2)
    ogrit = np.column_stack([p_true, 1 - p_true]).ravel()
    grit = np.full(n, 0.5)
    return [scenario_metrics("heckstrasse", s, {"ogrit": ogrit, "ogrit_oracle": ogrit, "grit": grit})]


def test_figure_has_one_panel_per_scenario_and_styled_lines(tmp_path):
    docs = _docs() * 2
    fig = draw_figure(docs)
    assert len(fig.axes) == 2
    lines = {l.get_label(): l for l in fig.axes[0].get_lines()}
    assert set(lines) == {"OGRIT", "OGRIT-Oracle", "GRIT"}
    assert lines["OGRIT"].get_linestyle() == "-" and lines["OGRIT-Oracle"].get_linestyle() == "--"
    x, y = lines["GRIT"].get_data()
    assert np.allclose(y, 0.5) and x[0] == 0.0 and x[-1] == 1.0
    png, svg = save_figure(docs, tmp_path / "fig" / "true_goal_prob")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert b"<svg" in svg.read_bytes()[:500]
    assert not [p for p in (tmp_path / "fig").iterdir() if ".tmp" in p.name]


def test_report_contains_tables_command_and_seeds(tmp_path):
    docs = _docs()
    text = render_report("Demo", docs, command="ogrit-sim demo --out x", seeds={"seed": 3},
                         figure="true_goal_prob.png", notes=["subsampled egos"])
    assert "ogrit-sim demo --out x" in text and "`seed=3`" in text
    assert "| heckstrasse | OGRIT | 0.725 ±" in text
    assert "| heckstrasse | GRIT | 0.500 ± 0.000 |" in text
    assert "![" in text and "subsampled egos" in text
    write_report(tmp_path / "report.md", "Demo", docs, command="c", seeds={})
    assert (tmp_path / "report.md").read_text().startswith("# Demo")
    assert "OGRIT-Oracle" in overall_text(docs)


def test_json_is_strict_and_nan_free(tmp_path):
    write_json(tmp_path / "m.json", {"a": float("nan"), "b": np.float64(1.5), "c": (1, 2), "d": np.int64(3)})
    assert json.loads((tmp_path / "m.json").read_text()) == {"a": None, "b": 1.5, "c": [1, 2], "d": 3}


def test_the_report_says_how_to_read_it_and_explains_each_finding():
    from experiments.evaluation.findings import check_findings, findings_markdown

    docs = [{"scenario": "heckstrasse", "models": {"ogrit": {"true_goal_prob": 0.79}, "grit": {"true_goal_prob": 0.80},
                                                   "lstm": {"true_goal_prob": 0.7}}},
            {"scenario": "bendplatz", "models": {"ogrit": {"true_goal_prob": 0.60}, "grit": {"true_goal_prob": 0.65},
                                                 "lstm": {"true_goal_prob": 0.5}}},
            {"scenario": "frankenburg", "models": {"ogrit": {"true_goal_prob": 0.50}, "grit": {"true_goal_prob": 0.55},
                                                   "lstm": {"true_goal_prob": 0.5}}}]
    checks = check_findings(docs)
    text = findings_markdown(checks)
    assert "**OGRIT above GRIT.** OGRIT's true-goal probability is above GRIT's" in text
    heck, bend, frank = (c for c in checks if c.finding == "ogrit_above_grit")
    assert not heck.ok and "Why: Heckstrasse's test recordings hold only 47-63 vehicles" in heck.markdown()
    assert "docs/heckstrasse_analysis.md" in heck.markdown()
    assert "Why: with hours of Bendplatz's traffic, trees fitted for this one junction" in bend.markdown()  # the paper preset's
    assert "docs/results.md#at-the-datasets-scale-the-paper-preset" in bend.markdown()
    assert "Why: this run differs from the runs the docs analyse" in frank.markdown()  # no analysis of that case
    lstm = checks[-1]
    assert lstm.scope == "overall" and not lstm.ok and "docs/results.md#lstm-highest-overall" in lstm.markdown()
    report = render_report("Demo", _docs(), command="c", seeds={}, provenance={"version": "9.9", "commit": "abc"})
    assert "entropy [nats]" in report and "cross-entropy [nats]" in report and "## How to read the tables" in report
    assert "ogrit-sim `9.9`, commit `abc`" in report


def test_the_legend_is_outside_the_panels():
    fig = draw_figure(_docs() * 2)
    assert all(ax.get_legend() is None for ax in fig.axes) and len(fig.legends) == 1
    assert [t.get_text() for t in fig.legends[0].get_texts()] == ["OGRIT", "OGRIT-Oracle", "GRIT"]


def test_the_cross_dataset_findings_read_the_late_trajectory_and_need_a_significant_lead_over_igp2():
    """The paper's cross-dataset findings: the LSTM above OGRIT, with its lead before and after 0.6 of the
    trajectory from the count-weighted fraction bins; OGRIT above IGP2 only when the paired interval is
    above 0 (a point lead inside the noise FAILs)."""
    from experiments.evaluation.findings import check_cross_findings, findings_markdown, fraction_gap

    def bins(probs):
        return [{"fraction": f / 10, "true_goal_prob": p, "n": n} for f, (p, n) in enumerate(probs)]

    early = [(0.5, 10)] * 6
    doc = {"scenario": "neuweiler", "models": {
        "ogrit": {"true_goal_prob": 0.40, "by_fraction": bins(early + [(0.6, 30), (0.6, 10)] + [(0.6, 10)] * 3)},
        "lstm": {"true_goal_prob": 0.50, "by_fraction": bins([(0.52, 10)] * 6 + [(0.9, 30), (0.7, 10)] + [(0.6, 10)] * 3)},
        "igp2": {"true_goal_prob": 0.38}},
        "paired": {"ogrit-igp2": {"diff": 0.02, "se": 0.015, "ci95": [-0.009, 0.049], "vehicles": 40}}}
    early_gap, late_gap = fraction_gap(doc, "lstm", "ogrit")
    assert np.isclose(early_gap, 0.02) and np.isclose(late_gap, (30 * 0.3 + 10 * 0.1) / 70)
    lstm, igp2 = check_cross_findings([doc])
    assert lstm.ok and lstm.line == ("PASS neuweiler: LSTM 0.500 > OGRIT 0.400; LSTM - OGRIT +0.020 before 0.6 of "
                                     "the trajectory, +0.143 after (the lead larger late, as in the paper)")
    assert not igp2.ok  # ahead, but its interval includes 0: not "significantly"
    late_even = {**doc, "models": {**doc["models"], "lstm": {"true_goal_prob": 0.45, "by_fraction": bins(
        [(0.6, 10)] * 6 + [(0.6, 30), (0.6, 10)] + [(0.6, 10)] * 3)}}}
    assert check_cross_findings([late_even])[0].line.endswith(
        "+0.100 before 0.6 of the trajectory, +0.000 after (the lead not larger late, unlike the paper)")
    doc["paired"]["ogrit-igp2"]["ci95"] = [0.001, 0.039]
    assert check_cross_findings([doc])[1].ok
    text = findings_markdown(check_cross_findings([doc]), [doc])
    assert "**OGRIT above IGP2 across datasets.**" in text
    assert "paired ogrit - igp2 = +0.020 [+0.001, +0.039] over 40 target vehicles (the interval excludes 0)" in text
    del doc["paired"]  # an older run without intervals: the point estimates, said so
    assert check_cross_findings([doc])[1].line.endswith("(no paired interval in this run: the point estimates)")
