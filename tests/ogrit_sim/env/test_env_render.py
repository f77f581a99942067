import pytest

pytestmark = pytest.mark.sumo


def test_render_episode_writes_an_animation(tmp_path, capsys):
    from PIL import Image

    from ogrit_sim.cli import main
    from recognizer.synthetic.samples import synthetic_model

    model = synthetic_model(n_queries=200, seed=0).save(tmp_path / "m.json")
    out = tmp_path / "ep.gif"
    assert main(["render-episode", "bendplatz", "--policy", f"recognizer:{model}@0.4", "--seed", "1",
                 "--out", str(out), "--max-seconds", "2"]) == 0
    with Image.open(out) as im:
        assert im.size == (480, 528)  # the map and the legend under it
        assert im.n_frames >= 5  # one frame per 0.2 s decision (reset included)
    assert "wrote" in capsys.readouterr().out
    assert not list(tmp_path.glob(".ep.gif*"))  # atomic: no temporary left over


def test_render_episode_user_errors(tmp_path, capsys):
    from ogrit_sim.cli import main

    assert main(["render-episode", "bendplatz", "--policy", "reckless", "--out", str(tmp_path / "e.gif")]) == 2
    assert "unknown policy 'reckless'" in capsys.readouterr().err
    assert main(["render-episode", "bendplatz", "--policy", "recognizer:ogrit", "--out", str(tmp_path / "e.gif")]) == 2
    assert "needs a model" in capsys.readouterr().err
    assert main(["render-episode", "bendplatz", "--out", str(tmp_path)]) == 2  # a folder: refused before running
    assert "is a folder" in capsys.readouterr().err


def test_render_episode_of_a_case_into_a_new_folder(tmp_path, capsys):
    from PIL import Image

    from ogrit_sim.cli import main

    out = tmp_path / "new" / "case.gif"
    assert main(["render-episode", "heckstrasse", "--case", "c", "--policy", "oracle", "--seed", "2",
                 "--out", str(out), "--max-seconds", "3"]) == 0
    with Image.open(out) as im:
        assert im.n_frames >= 10
