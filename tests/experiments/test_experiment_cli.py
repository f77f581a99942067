import pytest

from ogrit_sim.cli import main


def test_recordings_need_recorded_traffic(tmp_path, capsys):
    assert main(["experiment", "within", "--out", str(tmp_path), "--recordings", str(tmp_path)]) == 2
    assert "--recordings needs --traffic recorded" in capsys.readouterr().err


def test_missing_recordings_folder(tmp_path, capsys):
    code = main(["experiment", "within", "--traffic", "recorded", "--recordings", str(tmp_path / "nope"),
                 "--out", str(tmp_path)])
    assert code == 2 and "no such folder" in capsys.readouterr().err


def test_missing_recording_is_named(tmp_path, capsys):
    (tmp_path / "data").mkdir()
    code = main(["experiment", "within", "--traffic", "recorded", "--recordings", str(tmp_path / "data"),
                 "--out", str(tmp_path / "out"), "--quiet", "--jobs", "1"])
    err = capsys.readouterr().err
    assert code == 2 and "heckstrasse: recording 32 (train) not found under" in err


def test_unknown_model(tmp_path, capsys):
    assert main(["experiment", "within", "--out", str(tmp_path), "--models", "ogrit,bogus"]) == 2
    assert "unknown model(s) bogus" in capsys.readouterr().err


def test_unknown_scenario(tmp_path, capsys):
    assert main(["experiment", "within", "--out", str(tmp_path), "--scenarios", "heckstrasse,atlantis"]) == 2
    assert "unknown scenario 'atlantis'" in capsys.readouterr().err


def test_replay_needs_recorded_traffic(tmp_path, capsys):
    from experiments.data.dataset import Traffic
    from experiments.data.sources import SourceError
    from ogrit_sim.cli import main

    assert main(["experiment", "within", "--replay", "--out", str(tmp_path)]) == 2
    assert "--replay needs --traffic recorded" in capsys.readouterr().err
    with pytest.raises(SourceError, match="replay needs recorded traffic"):
        Traffic("simulated", replay=True)
