"""A Frame stream through the online recognizer, into a :class:`~ogrit_sim.viewer.trace.Trace`.

Each model gets its own :class:`recognizer.pipeline.Recognizer` (the one online path: the query
builder, the visibility memory, the model's own feature reads). Every frame is observed with the
egos' views recorded (so ``target_1s_occluded`` and the first-seen states are right at every
inference); every ``period``-th frame each recognizer infers the posteriors of every target each
ego sees (:meth:`~recognizer.pipeline.Recognizer.infer_all`). The occluded region shown is the
first recognizer's view of the ego (the view its inference used); without a model it is the
scenario's :class:`~recognizer.occlusion.OcclusionDetector`, the same detector.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Iterable, Mapping, Sequence

from ogrit_sim.viewer.errors import ViewerError
from ogrit_sim.viewer.trace import Trace
from recognizer.frame import TARGET_CLASSES, Frame


def check_egos(frames: Sequence[Frame], egos: Sequence[str] | None, where: str) -> None:
    """Every id of ``egos`` is a car or truck/bus of some frame of ``frames``; :class:`ViewerError` else,
    naming what there is."""
    if not egos:
        return
    seen: dict[str, str] = {}
    for f in frames:
        for v, c in zip(f.ids.tolist(), f.cls.tolist()):
            seen.setdefault(str(v), str(c))
    for e in egos:
        if e not in seen:
            cars = [v for v, c in seen.items() if c in TARGET_CLASSES]
            some = ", ".join(cars[:12]) + (", ..." if len(cars) > 12 else "")
            raise ViewerError(f"ego {e!r} is not in {where} (its cars and trucks: {some or 'none'})")
        if seen[e] not in TARGET_CLASSES:
            raise ViewerError(f"ego {e!r} in {where} is a {seen[e]}: an ego is a car or a truck/bus")


def load_models(paths: Sequence[str | Path], scenario) -> dict[str, object]:
    """``{name: fitted model}`` of the model files (named by file stem, made unique), each checked
    against ``scenario``: a model that learned none of the scenario's goals (trained on another
    scenario: :meth:`~recognizer.models.GoalRecognitionModel.learned`) is a :class:`ViewerError`."""
    from recognizer.models import load_model

    out: dict[str, object] = {}
    for p in map(Path, paths):
        if not p.is_file():
            raise ViewerError(f"{p}: model file does not exist")
        model = load_model(p)
        pairs = [(i, t) for i, g in enumerate(scenario.goals) for t in g.types]
        known = [(i, t) for i, t in pairs if model.learned(t, scenario.name, i)]
        if pairs and not known:
            raise ViewerError(f"{p}: this {model.name} model learned none of {scenario.name}'s goals "
                              f"({', '.join(sorted({t for _, t in pairs}))}): it does not match the scenario")
        name, k = p.stem, 2
        while name in out:
            name, k = f"{p.stem}_{k}", k + 1
        out[name] = model
    return out


def recognize(frames: Iterable[Frame], scenario, road_map, models: Mapping[str, object], *,
              egos: Sequence[str] | None = None, period: int = 5, progress: bool = False,
              total: int | None = None) -> Trace:
    """The trace of ``frames``: each ego's view in every frame it is in (``egos`` None: every car and
    truck/bus), and each model's posteriors every ``period`` frames (the first frame included)."""
    from recognizer.occlusion import OcclusionDetector
    from recognizer.pipeline import Recognizer

    from ogrit_sim.viewer.geometry import map_origin

    if period < 1:
        raise ViewerError(f"the posterior period must be at least one frame, got {period}")
    trace = Trace(scenario, map_origin(road_map), models=list(models))
    recs = {name: Recognizer(m, road_map, scenario) for name, m in models.items()}
    first = next(iter(recs.values()), None)
    detector = OcclusionDetector.from_scenario(scenario) if first is None else None
    wanted = None if egos is None else set(egos)
    it = frames
    if progress:
        from tqdm import tqdm

        it = tqdm(frames, total=total, desc="recognizing", unit="frame", file=sys.stderr, leave=False)
    for k, f in enumerate(it):
        here = [v for v, c in zip(f.ids.tolist(), f.cls.tolist())
                if (wanted is None and c in TARGET_CLASSES) or (wanted is not None and v in wanted)]
        for rec in recs.values():
            rec.observe(f, egos=here)
        views = {e: (first.occlusion(e) if first is not None else detector.for_frame(f, e)) for e in here}
        posteriors = None
        if recs and here and k % period == 0:
            posteriors = {name: rec.infer_all(here) for name, rec in recs.items()}
        if k == 1:
            trace.info["posterior_period_s"] = period * (f.time - trace.frames[0].time)
        trace.add_frame(f, views, posteriors)
    return trace


__all__ = ["recognize", "check_egos", "load_models"]
