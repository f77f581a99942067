"""``ogrit-sim view`` and ``render-episode --format html``: what they write, and bad input as one line,
exit code 2, nothing written."""

from __future__ import annotations

import base64
import json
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
    (["--start", "500"], "covers 0 to 12.96 s"),
    (["--start", "-1"], "--start"),
    (["--start", "nan"], "--start"),
    (["--duration", "0"], "--duration"),
    (["--duration", "601"], "--duration"),
    (["--simulate"], "give no RECORDING"),
    (["--out-gif"], "give a .html file name"),
])
def test_bad_input_one_line_exit_2_nothing_written(inputs, tmp_path, capsys, argv, message):
    out = tmp_path / "v.html"
    argv = [a.format(grit=inputs["grit"], tmp=inputs["tmp"]) for a in argv]
    if argv == ["--out-gif"]:
        argv, out = [], tmp_path / "v.gif"
    code = main(["view", "heckstrasse", str(inputs["rec"]), *argv, "--out", str(out)])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert message in err and len(err.splitlines()) == 1, err
    assert not out.exists() and not list(tmp_path.iterdir())


@pytest.mark.parametrize("argv, message", [
    (["view", "--out", "{out}"], "name a SCENARIO"),
    (["view", "heckstrasse", "--out", "{out}"], "give a RECORDING"),
    (["view", "heckstrasse", "--episode", "{tmp}", "--out", "{out}"], "give no SCENARIO"),
    (["view", "--episode", "{tmp}/nothing", "--out", "{out}"], "no such episode file"),
    (["view", "--episode", "{empty}", "--out", "{out}"], "no episode file in this folder"),
    (["view", "--episode", "{bad}", "--out", "{out}"], "not an episode file of experiment closed-loop"),
    (["view", "--episode", "{nomodel}", "--out", "{out}"], "the episode's model 'ogrit' is missing"),
    (["view", "--episode", "{twofiles}", "--out", "{out}"], "2 episode files"),
    (["view", "--episode", "{nomodel}", "--ego", "3", "--out", "{out}"], "--ego cannot be given with it"),
])
def test_bad_episode_input(inputs, tmp_path, capsys, argv, message):
    out = tmp_path / "out" / "v.html"
    empty = tmp_path / "empty"
    empty.mkdir()
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"policy": "cautious"}))
    run = tmp_path / "run" / "episodes" / "bendplatz" / "full" / "recognizer_ogrit_at_0.4"
    run.mkdir(parents=True)
    nomodel = run / "3.json"
    nomodel.write_text(json.dumps({"scenario": "bendplatz", "policy": "recognizer:ogrit@0.4", "seed": 3,
                                   "occlusion": "full", "key": {"format": 1, "model_sha256": "abc"}}))
    two = tmp_path / "two"
    two.mkdir()
    (two / "1.json").write_text("{}")
    (two / "2.json").write_text("{}")
    argv = [a.format(out=out, tmp=inputs["tmp"], empty=empty, bad=bad, nomodel=nomodel, twofiles=two)
            for a in argv]
    code = main(argv)
    err = capsys.readouterr().err.strip()
    assert code == 2 and message in err and len(err.splitlines()) == 1, err
    assert not out.parent.exists()


@pytest.mark.sumo
def test_render_episode_html_and_view_episode_file(inputs, tmp_path, capsys):
    """A closed-loop episode as a page: every decision's frame with the ego's view, the policy's action
    and reason; an episode file of the closed-loop experiment (today's format) gives the same episode."""
    out = tmp_path / "ep.html"
    assert main(["render-episode", "bendplatz", "--policy", f"recognizer:{inputs['model']}@0.4", "--seed", "3",
                 "--max-seconds", "8", "--format", "html", "--out", str(out)]) == 0, capsys.readouterr().err
    doc, arr = _page(out)
    assert doc["egos"] == ["ego"] and doc["models"] == ["ogrit"]
    n = len(arr["frame_time"])
    assert n >= 10 and len(doc["decisions"]) >= n - 1
    assert {d["action"] for d in doc["decisions"]} <= {"go", "yield"}
    assert all(d["reason"] for d in doc["decisions"])
    assert len(arr["view_ego"]) == n  # the ego's view in every frame
    assert doc["summary"]["policy"].startswith("recognizer:") and "collision" in doc["summary"]
    # the same episode from an episode file (policy cautious: no model needed)
    ep = tmp_path / "run" / "episodes" / "bendplatz" / "full" / "cautious" / "3.json"
    ep.parent.mkdir(parents=True)
    ep.write_text(json.dumps({"scenario": "bendplatz", "policy": "cautious", "seed": 3, "occlusion": "full",
                              "collision": False, "cleared": True, "time_to_clear_s": 1e9,
                              "key": {"format": 1, "warmup": 30.0, "max_episode_seconds": 8.0,
                                      "model_sha256": None}}))
    out2 = tmp_path / "ep2.html"
    assert main(["view", "--episode", str(ep.parent), "--out", str(out2)]) == 0
    err = capsys.readouterr().err
    assert "differs from the episode file in" in err  # the file's invented time to clear
    doc2, arr2 = _page(out2)
    assert doc2["source"]["policy"] == "cautious" and "warning" in doc2["source"]
    assert doc2["models"] == [] and len(arr2["frame_time"]) >= 10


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
