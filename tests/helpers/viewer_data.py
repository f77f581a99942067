"""Inputs for the viewer's tests, made without SUMO: the hand-made Heckstrasse traffic (three cars, a
parked car, a pedestrian; :mod:`handmade`) written as an inD recording, and an OGRIT model file."""

from __future__ import annotations

from pathlib import Path

import handmade


def write_heck_recording(folder: Path) -> tuple[Path, list]:
    """The hand-made traffic as recording ``01`` in ``folder``; (folder, the recording's frames)."""
    from ogrit_sim.recordings import Recording, read_recording, write_recording

    sc, m = handmade.heck_map()
    frames = handmade.traffic((sc, m))
    rec = Recording.from_frames(frames, sc, "01")
    folder.mkdir(parents=True, exist_ok=True)
    write_recording(rec, folder)
    back = read_recording(folder, sc)
    return folder, list(back.frames())


def write_model(path: Path, seed: int = 0) -> Path:
    """An OGRIT model (one tree per goal type: it matches every scenario) fitted on synthetic samples."""
    from recognizer.synthetic import synthetic_model

    synthetic_model(n_queries=300, seed=seed).save(path)
    return path


def write_foreign_model(path: Path) -> Path:
    """A GRIT model (one tree per goal of a scenario) of the synthetic scenario: it matches no real one."""
    from recognizer.models import make_model
    from recognizer.synthetic import synthetic_samples

    make_model("grit").fit(synthetic_samples(n_queries=300, seed=0)).save(path)
    return path
