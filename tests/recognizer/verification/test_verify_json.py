"""``ogrit-sim verify``: ``--json`` prints the results document alone on stdout,
``--json-out PATH`` writes it (the summary still printed), ``--json PATH`` is the
deprecated spelling of ``--json-out PATH``."""

from __future__ import annotations

import json

from model_testdata import cells, make_samples

from ogrit_sim.cli import main
from recognizer.models.ogrit import OGRIT


def _model(tmp_path):
    """exit-roundabout, exit 4 likely when known: exit_number_occluded has a counterexample."""
    rows = cells("exit-roundabout", [({"exit_number_missing": 1.0, "exit_number": 0.0}, 20, 20),
                                     ({"exit_number": 4.0}, 36, 4), ({"exit_number": 2.0}, 4, 36)])
    return OGRIT().fit(make_samples(rows)).save(tmp_path / "m.json")


def _untimed(doc: dict) -> dict:
    return {**doc, "propositions": [{k: v for k, v in d.items() if k != "seconds"} for d in doc["propositions"]]}


def test_verify_json_forms(tmp_path, capsys):
    model = str(_model(tmp_path))
    base = ["verify", model, "--proposition", "exit_number_occluded", "--timeout", "20"]
    assert main(base + ["--json"]) == 0
    cap = capsys.readouterr()
    doc = json.loads(cap.out)  # nothing but the document
    assert doc["propositions"][0]["status"] == "counterexample" and cap.err == ""
    out = tmp_path / "v" / "verify.json"
    assert main(base + ["--json-out", str(out)]) == 0
    cap = capsys.readouterr()
    assert "exit_number_occluded: counterexample" in cap.out and _untimed(json.loads(out.read_text())) == _untimed(doc)
    old = tmp_path / "old.json"
    assert main(base + ["--json", str(old)]) == 0
    cap = capsys.readouterr()
    assert "deprecated" in cap.err and "--json-out" in cap.err
    assert "exit_number_occluded: counterexample" in cap.out and _untimed(json.loads(old.read_text())) == _untimed(doc)
