"""``ogrit-sim simulate``: a short run writes a recording that reads back."""

from __future__ import annotations

import pytest

from ogrit_sim.cli import main
from recognizer.scenario import load_scenario


@pytest.mark.sumo
def test_simulate_writes_a_readable_ind_recording(tmp_path, capsys):
    from ogrit_sim.recordings import read_recording

    rc = main(["simulate", "heckstrasse", "--duration", "30", "--seed", "3", "--out", str(tmp_path),
               "--recording-id", "7", "--quiet"])
    assert rc == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["07_recordingMeta.csv", "07_tracks.csv",
                                                            "07_tracksMeta.csv"]
    out = capsys.readouterr().out
    assert "heckstrasse:" in out and "07_tracks.csv" in out
    rec = read_recording(tmp_path, "heckstrasse")
    parked = [t for t in rec.tracks if t.parked]
    assert len(parked) == len(load_scenario("heckstrasse").demand.parked_vehicles)
    moving = [t for t in rec.tracks if not t.parked]
    assert moving and all(t.cls in ("car", "truck_bus") for t in moving)
    assert rec.frame_rate == 25 and rec.last_frame <= 750


@pytest.mark.sumo
def test_simulate_opendd_writes_sqlite_take(tmp_path):
    assert main(["simulate", "rdb3", "--duration", "10", "--seed", "1", "--out", str(tmp_path), "--quiet"]) == 0
    assert [p.name for p in tmp_path.iterdir()] == ["trajectories_rdb3_v3.sqlite"]


def test_simulate_user_errors_exit_2(tmp_path, capsys):
    assert main(["simulate", "atlantis", "--duration", "5", "--seed", "0", "--out", str(tmp_path)]) == 2
    assert "unknown scenario" in capsys.readouterr().err
    assert main(["simulate", "heckstrasse", "--duration", "0", "--seed", "0", "--out", str(tmp_path)]) == 2
