"""``ogrit-sim experiment paper``: the preset's settings (it is far too long to run in a test)."""

from __future__ import annotations

import argparse

from ogrit_sim.cli import main


def test_the_paper_preset_is_the_whole_split_of_long_recordings_with_the_five_models(tmp_path):
    from experiments.config import WITHIN_SCENARIOS, default_models
    from experiments.runners.paper import PAPER_DURATION, paper_config

    args = argparse.Namespace(out=str(tmp_path), jobs=2, seed=3, executor="local", ray_address=None, quiet=True,
                              overlay=None)
    cfg = paper_config(args)
    assert cfg.traffic.kind == "simulated" and cfg.traffic.duration == PAPER_DURATION >= 900
    assert cfg.traffic.seed == 3 and cfg.max_recordings is None and cfg.n_jobs == 2
    assert cfg.models == default_models() and cfg.scenarios == WITHIN_SCENARIOS


def test_the_paper_preset_is_a_command_with_the_executor_flags(capsys):
    try:
        main(["experiment", "paper", "--help"])
    except SystemExit as e:
        assert e.code == 0
    text = capsys.readouterr().out
    assert "--executor" in text and "--ray-address" in text and "--duration" not in text


def test_parts_are_a_subset_in_the_presets_order_and_anything_else_is_a_usage_error(capsys):
    import pytest

    from experiments.runners.paper import parts_list

    assert parts_list("cross-dataset,within") == ("within", "cross-dataset")
    assert parts_list(" within ") == ("within",)
    for bad in ("", ",", "within,cross", "demo"):
        with pytest.raises(argparse.ArgumentTypeError):
            parts_list(bad)
    assert main(["experiment", "paper", "--parts", "withn", "--out", "x"]) == 2
    assert "--parts: 'withn'" in capsys.readouterr().err


def test_a_part_writes_its_cost_from_the_caches_and_keeps_the_other_parts(tmp_path, monkeypatch):
    """``--parts within`` runs only the within part; timing.json gets its extraction worker time (from the
    cache manifests), its models' training CPU time (from the model cache) and the invocation's phases, and
    a later part's entry is merged beside it."""
    import json

    import experiments.runners.common as common
    from experiments.runners.paper import record_timing

    out = tmp_path / "paper"
    cache = out / "within" / "cache"
    for sc, rec, secs in (("bendplatz", "07", 300.0), ("bendplatz", "08", 420.0), ("heckstrasse", "30", 200.0)):
        (cache / sc).mkdir(parents=True, exist_ok=True)
        (cache / sc / f"{rec}.json").write_text(json.dumps({"seconds": secs, "inputs": {"source": {"duration": 1200.0}}}))
    (cache / "models").mkdir(parents=True)
    (cache / "models" / "lstm.json").write_text(json.dumps({"model": "lstm", "cpu_s": 3600.0}))
    (cache / "models" / "ogrit.json").write_text(json.dumps({"model": "ogrit", "cpu_s": 120.0}))
    calls = []

    def fake_within(cfg):
        calls.append(cfg.out)
        return {"table": "T", "checks": ["PASS x"], "wall_s": {"extraction": 5.0, "training": 7.0, "evaluation": 1.0}}

    monkeypatch.setattr(common, "run_within", fake_within)
    monkeypatch.setattr(common, "run_cross_dataset", lambda cfg: (_ for _ in ()).throw(AssertionError("not asked")))
    record_timing(out, "cross-dataset", {"jobs": 2, "wall_s_this_invocation": 9.0})
    assert main(["experiment", "paper", "--parts", "within", "--out", str(out), "--quiet"]) in (0, None)
    assert calls == [out / "within"]
    doc = json.loads((out / "timing.json").read_text())
    within = doc["parts"]["within"]
    assert within["extraction"]["bendplatz"] == {"extraction_s": 720.0, "simulated_min": 40.0, "recordings": 2}
    assert within["extraction"]["heckstrasse"]["recordings"] == 1
    assert within["extraction"]["frankenburg"] == {"extraction_s": 0.0, "simulated_min": 0.0, "recordings": 0}
    assert within["training_cpu_s"] == {"lstm": 3600.0, "ogrit": 120.0}
    assert within["wall_s_by_phase"] == {"extraction": 5.0, "training": 7.0, "evaluation": 1.0}
    assert within["jobs"] >= 1 and {"command", "seed", "version", "commit"} <= set(within["provenance"])
    assert doc["parts"]["cross-dataset"] == {"jobs": 2, "wall_s_this_invocation": 9.0}


def test_the_runners_time_their_phases_in_order():
    import time

    from experiments.runners.common import PhaseClock

    clock = PhaseClock()
    time.sleep(0.02)
    clock.mark("training")
    clock.mark("evaluation")
    time.sleep(0.01)
    phases = clock.phases()
    assert list(phases) == ["extraction", "training", "evaluation"]
    assert phases["extraction"] >= 0.02 and phases["training"] < 0.01 and phases["evaluation"] >= 0.01
