"""``ogrit-sim view`` and ``render-episode --format html``: what they write, and bad input as one line,
exit code 2, nothing written."""

from __future__ import annotations

import base64
import json
import os
import re

import pytest

import viewer_data
from ogrit_sim.cli import main
from ogrit_sim.viewer import unpack


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("view-inputs")
    rec, frames = viewer_data.write_heck_recording(tmp / "rec")
    return {"rec": rec, "frames": frames, "model": viewer_data.write_model(tmp / "ogrit.json"),
            "model2": viewer_data.write_model(tmp / "other.json", seed=1),
            "grit": viewer_data.write_foreign_model(tmp / "grit.json"), "tmp": tmp}


def _page(path):
    html = path.read_text(encoding="utf-8")
    doc = json.loads(re.search(r'id="viewer-meta">(.*?)</script>', html, re.S).group(1).replace("<\\/", "</"))
    arrays = unpack(base64.b64decode(re.search(r'id="viewer-data">(.*?)</script>', html, re.S).group(1)),
                    doc["arrays"])
    return doc, arrays


def test_view_recording_two_models_one_ego(inputs, tmp_path, capsys):
    out = tmp_path / "v.html"
    code = main(["view", "heckstrasse", str(inputs["rec"]), "--model", str(inputs["model"]), "--model",
                 str(inputs["model2"]), "--ego", "2", "--start", "2", "--duration", "6", "--out", str(out)])
    assert code == 0, capsys.readouterr().err
    doc, arr = _page(out)
    assert doc["models"] == ["ogrit", "other"] and doc["egos"] == ["2"]
    assert len(arr["frame_time"]) == 150 and abs(arr["frame_time"][0] - 2.0) < 1e-9  # 6 s at 25 Hz from 2 s
    assert {p[0] for p in doc["pairs"]} == {0, 1}  # posteriors of both models
    assert all(doc["vehicles"][p[1]] == "2" for p in doc["pairs"])
    assert doc["posterior_period_s"] == pytest.approx(0.2)  # 5 Hz
    assert doc["source"]["source"] == "recording" and "2 to 8 s" in doc["source"]["window"]


def test_window_cut_at_the_recording_end(inputs, tmp_path):
    out = tmp_path / "v.html"
    assert main(["view", "heckstrasse", str(inputs["rec"]), "--start", "10", "--duration", "600", "--out",
                 str(out)]) == 0
    doc, arr = _page(out)
    assert doc["models"] == [] and len(arr["frame_time"]) == len([f for f in inputs["frames"] if f.time >= 10 - 1e-9])


@pytest.mark.parametrize("argv, message", [
    (["--model", "{grit}"], "does not match the scenario"),
    (["--model", "{tmp}/missing.json"], "model file does not exist"),
    (["--ego", "99"], "ego '99' is not in the recording"),
    (["--ego", "1"], "is a pedestrian"),
    (["--start", "500"], "covers 0 to {end} s"),
    (["--start", "-1"], "--start"),
    (["--start", "nan"], "--start"),
    (["--duration", "0"], "--duration"),
    (["--duration", "601"], "--duration"),
    (["--simulate"], "give no RECORDING"),
    (["--out-gif"], "give a .html file name"),
    (["--rate", "100"], "--rate is the insertion rate of --simulate"),
])
def test_bad_input_one_line_exit_2_nothing_written(inputs, tmp_path, capsys, argv, message):
    out = tmp_path / "v.html"
    argv = [a.format(grit=inputs["grit"], tmp=inputs["tmp"]) for a in argv]
    message = message.format(end=f"{inputs['frames'][-1].time + 0.04:.2f}")  # the recording's end (25 Hz)
    if argv == ["--out-gif"]:
        argv, out = [], tmp_path / "v.gif"
    code = main(["view", "heckstrasse", str(inputs["rec"]), *argv, "--out", str(out)])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert message in err and len(err.splitlines()) == 1, err
    assert not out.exists() and not list(tmp_path.iterdir())


@pytest.mark.parametrize("argv, message", [
    (["--start", "1e9"], "--start 1000000000.0: expected a finite time in [0, 86400] s"),  # simulated 1e9 s first
    (["--rate", "1e9"], "expected a finite insertion rate in (0, 100000] veh/h"),  # SUMO inserting 1e9 veh/h
    (["--take", "3"], "--take names a recording in RECORDING"),
])
def test_bad_simulate_flags_fail_before_sumo_starts(tmp_path, capsys, argv, message):
    """These ran (and hung: a simulation up to --start, or 1e9 veh/h) before issue 24."""
    out = tmp_path / "v.html"
    assert main(["view", "heckstrasse", "--simulate", *argv, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1, err
    assert not out.exists()


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs a POSIX FIFO")
def test_an_episode_that_is_neither_file_nor_folder(tmp_path, capsys):
    fifo = tmp_path / "pipe.json"
    os.mkfifo(fifo)
    assert main(["view", "--episode", str(fifo), "--out", str(tmp_path / "v.html")]) == 2
    err = capsys.readouterr().err.strip()
    assert "not an episode file (JSON) or a folder holding one" in err and len(err.splitlines()) == 1, err


@pytest.mark.parametrize("argv, message", [
    (["view", "--out", "{out}"], "name a SCENARIO"),
    (["view", "heckstrasse", "--out", "{out}"], "give a RECORDING"),
    (["view", "heckstrasse", "--episode", "{tmp}", "--out", "{out}"], "give no SCENARIO"),
    (["view", "--episode", "{tmp}/nothing", "--out", "{out}"], "no such episode file"),
    (["view", "--episode", "{empty}", "--out", "{out}"], "no episode file in this folder"),
    (["view", "--episode", "{bad}", "--out", "{out}"], "not an episode file of experiment closed-loop"),
    (["view", "--episode", "{nomodel}", "--out", "{out}"], "the episode's model 'ogrit' is missing"),
    (["view", "--episode", "{twofiles}", "--out", "{out}"], "2 episode files"),
    (["view", "--episode", "{format1}", "--out", "{out}"], "an episode file of format 1; view --episode reads format 2"),
    (["view", "--episode", "{nomodel}", "--model", "{model2}", "--out", "{out}"], "not the model the episode ran with"),
    (["view", "--episode", "{badsettings}", "--out", "{out}"], "not an episode file of experiment closed-loop"),
    (["view", "--episode", "{nomodel}", "--ego", "3", "--out", "{out}"], "--ego cannot be given with it"),
])
def test_bad_episode_input(inputs, tmp_path, capsys, argv, message):
    out = tmp_path / "out" / "v.html"
    empty = tmp_path / "empty"
    empty.mkdir()
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"policy": "cautious"}))
    run = tmp_path / "run" / "episodes" / "bendplatz" / "a" / "reactive" / "full" / "recognizer_ogrit_at_0.4"
    run.mkdir(parents=True)
    nomodel = run / "3.json"
    episode = {"scenario": "bendplatz", "case": "a", "agents": "reactive", "level": "full",
               "policy": "recognizer:ogrit@0.4", "seed": 3,
               "key": {"format": 2, "settings": {"warmup": 5.0, "max_episode_seconds": 8.0, "decision_period": 0.2,
                                                 "recordings": None},
                       "model_sha256": "abc", "testbed": "0", "end_after_clearing": 2.0}}
    nomodel.write_text(json.dumps(episode))
    format1 = tmp_path / "format1.json"
    format1.write_text(json.dumps({"scenario": "bendplatz", "policy": "cautious", "seed": 3, "occlusion": "full",
                                   "key": {"format": 1, "warmup": 30.0, "model_sha256": None}}))
    badsettings = tmp_path / "badsettings.json"
    badsettings.write_text(json.dumps({**episode, "policy": "cautious",
                                       "key": {**episode["key"], "settings": {"warmup": 5.0, "speed": 2}}}))
    two = tmp_path / "two"
    two.mkdir()
    (two / "1.json").write_text("{}")
    (two / "2.json").write_text("{}")
    argv = [a.format(out=out, tmp=inputs["tmp"], empty=empty, bad=bad, nomodel=nomodel, twofiles=two,
                     format1=format1, model2=inputs["model2"], badsettings=badsettings) for a in argv]
    code = main(argv)
    err = capsys.readouterr().err.strip()
    assert code == 2 and message in err and len(err.splitlines()) == 1, err
    assert not out.parent.exists()


@pytest.mark.sumo
def test_render_episode_html_and_view_episode_file(inputs, tmp_path, capsys):
    """A closed-loop episode as a page: every decision's frame with the ego's view, the policy's action
    and reason (a case of the scenario among reactive agents)."""
    out = tmp_path / "ep.html"
    assert main(["render-episode", "bendplatz", "--policy", f"recognizer:{inputs['model']}@0.4", "--seed", "3",
                 "--max-seconds", "8", "--case", "a", "--format", "html", "--out", str(out)]) == 0, capsys.readouterr().err
    doc, arr = _page(out)
    assert doc["egos"] == ["ego"] and doc["models"] == ["ogrit"]
    n = len(arr["frame_time"])
    assert n >= 10 and len(doc["decisions"]) >= n - 1
    assert {d["action"] for d in doc["decisions"]} <= {"go", "yield"}
    assert all(d["reason"] for d in doc["decisions"])
    assert len(arr["view_ego"]) == n  # the ego's view in every frame
    assert doc["summary"]["policy"].startswith("recognizer:") and "collision" in doc["summary"]
    assert doc["source"]["case"] == "a"


@pytest.mark.sumo
@pytest.mark.slow
def test_view_episode_of_a_closed_loop_run(inputs, tmp_path, capsys):
    """The smallest ``experiment closed-loop`` run, then ``view --episode`` on its episode: the re-run in
    the sweep's own environment (with the model found by the policy and checked by its hash) reproduces
    the file's outcome and decisions; a file whose outcome was changed is said to differ."""
    import shutil

    run = tmp_path / "run"
    policy = f"recognizer:{inputs['model']}@0.4"
    assert main(["experiment", "closed-loop", "--out", str(run), "--quiet", "--episodes", "1", "--cases", "a",
                 "--levels", "full", "--policies", policy, "--max-seconds", "6", "--warmup", "5"]) == 0
    files = list((run / "episodes").rglob("*.json"))
    assert len(files) == 1 and files[0].parts[-6:-2] == ("bendplatz", "a", "reactive", "full")
    rec = json.loads(files[0].read_text())
    out = tmp_path / "ep.html"
    capsys.readouterr()
    assert main(["view", "--episode", str(files[0].parent), "--out", str(out)]) == 0
    assert "warning" not in capsys.readouterr().err
    doc, arr = _page(out)
    assert doc["models"] == ["ogrit"] and "warning" not in doc["source"]
    assert doc["source"]["case"] == "a" and doc["source"]["agents"] == "reactive"
    for k in ("collision", "cleared", "time_to_clear_s", "min_ttc_s", "max_drac_mps2"):
        assert doc["summary"][k] == rec[k], k
    assert len(doc["decisions"]) == rec["decisions"]["total"] and len(arr["frame_time"]) <= len(doc["decisions"]) + 1
    assert [e["foe"] for e in doc["encounters"]] == [e["foe"] for e in rec["encounters"]]  # SUMO's SSM device
    # the same file with an outcome it did not have: the re-run says it differs
    other = tmp_path / "other" / files[0].relative_to(run)
    other.parent.mkdir(parents=True)
    shutil.copy(files[0], other)
    other.write_text(json.dumps({**rec, "time_to_clear_s": rec["time_to_clear_s"] + 1.0}))
    assert main(["view", "--episode", str(other), "--out", str(tmp_path / "ep2.html")]) == 0
    assert "the re-run differs from the episode file in time_to_clear_s" in capsys.readouterr().err
    assert "time_to_clear_s" in _page(tmp_path / "ep2.html")[0]["source"]["warning"]


@pytest.mark.sumo
def test_view_replay_and_simulation(inputs, tmp_path):
    """The recording driven through SUMO gives the same window with SUMO's poses; a simulation is seeded."""
    out = tmp_path / "r.html"
    assert main(["view", "heckstrasse", str(inputs["rec"]), "--replay", "--start", "2", "--duration", "3",
                 "--ego", "2", "--out", str(out)]) == 0
    doc, arr = _page(out)
    assert doc["source"]["source"] == "replay through SUMO" and len(arr["frame_time"]) == 75
    rec = [f for f in inputs["frames"] if 2 - 1e-9 <= f.time < 5 - 1e-9]
    assert arr["frame_start"][-1] == sum(len(f) for f in rec)  # every recorded road user, every frame
    a, b = tmp_path / "s1.html", tmp_path / "s2.html"
    for p in (a, b):
        assert main(["view", "bendplatz", "--simulate", "--seed", "4", "--start", "5", "--duration", "5",
                     "--out", str(p)]) == 0
    assert _page(a)[1]["row_x"].tolist() == _page(b)[1]["row_x"].tolist()


def test_render_episode_format_checked(tmp_path, capsys):
    assert main(["render-episode", "bendplatz", "--format", "html", "--out", str(tmp_path / "e.gif")]) == 2
    assert "give a .html file name" in capsys.readouterr().err
    assert main(["render-episode", "bendplatz", "--format", "gif", "--out", str(tmp_path / "e.html")]) == 2
    assert not list(tmp_path.iterdir())


_EPISODE = {"scenario": "bendplatz", "case": "a", "agents": "reactive", "level": "full", "policy": "cautious",
            "seed": 3, "key": {"format": 2, "settings": {"warmup": 5.0, "max_episode_seconds": 4.0,
                                                        "decision_period": 0.2, "recordings": None},
                               "model_sha256": None, "testbed": "0", "end_after_clearing": 2.0}}


@pytest.mark.parametrize("change, message", [
    ({"seed": -1}, "seed -1 is not an integer in [0, 2**31)"),  # was gymnasium's traceback
    ({"seed": 1.5}, "seed 1.5 is not an integer"),  # was run as seed 1
    ({"seed": 10 ** 30}, "is not an integer in [0, 2**31)"),
    ({"seed": True}, "seed True"),
    ({"scenario": 5}, "scenario 5 is not a text"),
    ({"key": {**_EPISODE["key"], "format": "2"}}, "key.format '2' is not a format number"),  # was read as format 2
])
def test_hostile_episode_values_are_one_line(tmp_path, capsys, change, message):
    f = tmp_path / "3.json"
    f.write_text(json.dumps({**_EPISODE, **change}))
    out = tmp_path / "v.html"
    assert main(["view", "--episode", str(f), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1 and "not an episode file" in err, err
    assert not out.exists()


@pytest.mark.sumo
def test_an_episode_outcome_that_is_no_number_is_a_difference_not_a_traceback(tmp_path, capsys):
    """The outcome is compared after the episode ran again: a ValueError there lost the run (issue 24)."""
    f = tmp_path / "3.json"
    f.write_text(json.dumps({**_EPISODE, "time_to_clear_s": "x", "decisions": [1], "collision": {"a": 1}}))
    assert main(["view", "--episode", str(f), "--out", str(tmp_path / "v.html")]) == 0
    err = capsys.readouterr().err
    assert "differs from the episode file in collision, time_to_clear_s, decisions" in err, err
    assert (tmp_path / "v.html").is_file()
