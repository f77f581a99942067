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
