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
