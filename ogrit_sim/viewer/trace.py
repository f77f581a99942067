"""What a view holds: the Frame stream, each ego's view of it and each model's posteriors, as arrays.

:class:`Trace` collects, frame by frame (:meth:`Trace.add_frame`), what the viewer draws:

* every road user of every frame: position, heading, size, speed, acceleration, class;
* for each ego that has a view in that frame: the shadows of the occluded region that
  :class:`recognizer.occlusion.OcclusionDetector` found (each shadow is named by the obstacle
  that casts it, a frame row or a building, and the two vertices of that obstacle whose rays
  bound it, so the page draws it from the boxes it already has) and the rows it hides;
* for each model, ego and target: the goal posteriors of the recognizer's inference
  (:class:`recognizer.pipeline.Recognizer`), one sample per inference;
* for a closed-loop episode: the ego's decisions (action, the policy's reason), SUMO's SSM
  encounters and the episode's record (:attr:`Trace.decisions`, :attr:`Trace.encounters`,
  :attr:`Trace.summary`).

:meth:`Trace.arrays` quantises it into named little-endian arrays and a JSON-ready description
(:data:`QUANTUM`, :data:`HEADING_QUANTUM`, ...): what :mod:`ogrit_sim.viewer.page` embeds.
"""

from __future__ import annotations

import math
from typing import Any, Mapping, Sequence

import numpy as np

from ogrit_sim.viewer.errors import ViewerError
from recognizer.frame import Frame

QUANTUM = 0.01  # [m] positions and sizes are stored in whole centimetres
HEADING_QUANTUM = 1e-4  # [rad]
SPEED_QUANTUM = 0.01  # [m/s]; accelerations in [m/s^2] alike
PROB_LEVELS = 254  # a probability p is stored as round(p * 254); 255 = no posterior for that goal
NO_PROB = 255
VERTEX_TOLERANCE = 1e-6  # [m] a shadow's ray ends at a vertex of its obstacle (the detector's own numbers)
BUILDING = -1  # Shadows.owner of a building's shadow


class Trace:
    """The collected view of one scene (see the module docstring).

    Args:
        scenario: the :class:`~recognizer.scenario.Scenario` (its buildings index the shadows).
        origin: (x, y) [m] that stored positions are relative to (the map's centre).
        models: the names of the models whose posteriors are added.
    """

    def __init__(self, scenario, origin: Sequence[float], models: Sequence[str] = ()):
        self.scenario = scenario
        self.origin = (float(origin[0]), float(origin[1]))
        self.models = list(models)
        self.ids: dict[str, int] = {}  # vehicle id -> vehicle index
        self._frames: list[Frame] = []
        self._rows: list[np.ndarray] = []  # vehicle index of each row, per frame
        self._views: list[tuple[int, int, np.ndarray, np.ndarray]] = []  # (ego, frame, shadows (m, 3), hidden rows)
        self._post: dict[tuple[int, int, int], list[tuple[int, dict[int, float]]]] = {}
        self.goal_keys: dict[tuple, int] = {}  # (scenario goal, type) or (-1, type, x, y) -> key index
        self._goal_xy: dict[int, tuple[float, float]] = {}
        self.decisions: list[dict[str, Any]] = []
        self.encounters: list[dict[str, Any]] = []
        self.summary: dict[str, Any] = {}
        self.info: dict[str, Any] = {}  # more of the description: radius [m], posterior_period_s, ssm_thresholds
        bl = [np.asarray(b, float) for b in scenario.buildings]
        self._bverts = np.concatenate(bl) if bl else np.zeros((0, 2))
        self._bindex = np.concatenate([np.full(len(b), i) for i, b in enumerate(bl)]).astype(int) if bl else \
            np.zeros(0, int)
        self._bvertex = np.concatenate([np.arange(len(b)) for b in bl]).astype(int) if bl else np.zeros(0, int)

    def __len__(self) -> int:
        return len(self._frames)

    @property
    def frames(self) -> list[Frame]:
        return self._frames

    # ------------------------------------------------------------------ collecting
    def add_frame(self, frame: Frame, views: Mapping[str, Any] | None = None,
                  posteriors: Mapping[str, Mapping[str, Mapping[str, list]]] | None = None) -> int:
        """Add ``frame``; ``views``: ``{ego: OcclusionResult}`` of this frame (one ``hidden`` flag per
        frame row, as :meth:`~recognizer.occlusion.OcclusionDetector.for_frame` gives);
        ``posteriors``: ``{model: {ego: {target: [(Goal, p), ...]}}}`` inferred at this frame.
        Returns the frame's index."""
        if self._frames and frame.time <= self._frames[-1].time:
            raise ViewerError(f"frames must be in time order: t={frame.time} after t={self._frames[-1].time}")
        k = len(self._frames)
        rows = np.array([self.ids.setdefault(str(v), len(self.ids)) for v in frame.ids.tolist()], dtype=np.int64)
        self._frames.append(frame)
        self._rows.append(rows)
        row_of = {str(v): i for i, v in enumerate(frame.ids.tolist())}
        for ego, res in (views or {}).items():
            if ego not in row_of:
                raise ViewerError(f"view of ego {ego!r} at t={frame.time}: the ego is not in the frame")
            if len(res.hidden) != len(frame):
                raise ViewerError(f"view of ego {ego!r} at t={frame.time}: {len(res.hidden)} hidden flags for "
                                  f"{len(frame)} vehicles")
            self._views.append((self.ids[ego], k, self._shadows(frame, res), np.flatnonzero(res.hidden)))
            self.info.setdefault("radius", float(res.radius))
        for m, per_ego in (posteriors or {}).items():
            if m not in self.models:
                raise ViewerError(f"posteriors of model {m!r}, which is not among {self.models}")
            mi = self.models.index(m)
            for ego, per_target in per_ego.items():
                for target, goals in per_target.items():
                    if str(target) not in row_of or str(ego) not in row_of:
                        continue
                    probs = {self._goal_key(g): float(p) for g, p in goals}
                    self._post.setdefault((mi, self.ids[str(ego)], self.ids[str(target)]), []).append((k, probs))
        return k

    def _goal_key(self, g) -> int:
        sg = -1 if g.scenario_goal is None else int(g.scenario_goal)
        key = (sg, str(g.type)) if sg >= 0 else (sg, str(g.type), round(float(g.x)), round(float(g.y)))
        hit = self.goal_keys.get(key)
        if hit is None:
            hit = self.goal_keys[key] = len(self.goal_keys)
            self._goal_xy[hit] = (float(g.x), float(g.y))
        return hit

    def _shadows(self, frame: Frame, res) -> np.ndarray:
        """(m, 3) int: per shadow, the obstacle (frame row >= 0, or -(building + 1)) and the indices of
        the two vertices of that obstacle at the ends of its chord ``v1``, ``v2``."""
        sh = res.shadows
        m = len(sh)
        out = np.zeros((m, 3), np.int64)
        if not m:
            return out
        ego = np.asarray(res.ego_xy, float)
        a1, a2 = np.asarray(sh.v1, float) + ego, np.asarray(sh.v2, float) + ego
        own = np.asarray(sh.owner, np.int64)
        veh = own >= 0
        if veh.any():
            corners = frame.corners()[own[veh]]  # (mv, 4, 2)
            for col, a in ((1, a1), (2, a2)):
                d = np.hypot(*(corners - a[veh][:, None, :]).transpose(2, 0, 1))
                out[veh, col] = d.argmin(axis=1)
                self._check_vertex(d.min(axis=1), frame)
            out[veh, 0] = own[veh]
        bld = own == BUILDING
        if bld.any():
            for col, a in ((1, a1), (2, a2)):
                d = np.hypot(*(self._bverts[None, :, :] - a[bld][:, None, :]).transpose(2, 0, 1))
                hit = d.argmin(axis=1)
                self._check_vertex(d.min(axis=1), frame)
                out[bld, col] = self._bvertex[hit]
                if col == 1:
                    out[bld, 0] = -(self._bindex[hit] + 1)
        return out

    @staticmethod
    def _check_vertex(dist: np.ndarray, frame: Frame) -> None:
        if len(dist) and float(dist.max()) > VERTEX_TOLERANCE:
            raise ViewerError(f"t={frame.time}: a shadow's ray ends {float(dist.max()):.3g} m from every vertex "
                              "of its obstacle (the viewer draws shadows from obstacle vertices)")

    # ------------------------------------------------------------------ output
    def vehicle_ids(self) -> list[str]:
        return list(self.ids)

    def egos(self) -> list[str]:
        """The vehicles with a view, in order of their first view."""
        names = self.vehicle_ids()
        return [names[i] for i in dict.fromkeys(e for e, *_ in self._views)]

    def arrays(self) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        """The quantised arrays and the JSON-ready description of the trace (see :mod:`ogrit_sim.viewer.page`)."""
        if not self._frames:
            raise ViewerError("nothing to show: the source gave no frames")
        arr: dict[str, np.ndarray] = {}
        arr.update(self._frame_arrays())
        arr.update(self._view_arrays())
        parr, pairs = self._posterior_arrays()
        arr.update(parr)
        keys = sorted(self.goal_keys.items(), key=lambda kv: kv[1])
        goals = [{"goal": k[0] if k[0] >= 0 else None, "type": k[1], "x": round(self._goal_xy[i][0], 2),
                  "y": round(self._goal_xy[i][1], 2)} for k, i in keys]
        meta = {"origin": list(self.origin), "quantum": QUANTUM, "heading_quantum": HEADING_QUANTUM,
                "speed_quantum": SPEED_QUANTUM, "prob_levels": PROB_LEVELS, "no_prob": NO_PROB,
                "vehicles": self.vehicle_ids(), "egos": self.egos(), "models": self.models, "goal_keys": goals,
                "pairs": pairs, "frames": len(self._frames),
                "decisions": self.decisions, "encounters": self.encounters, "summary": self.summary, **self.info}
        return arr, meta

    def _frame_arrays(self) -> dict[str, np.ndarray]:
        fr = self._frames
        start = np.zeros(len(fr) + 1, np.int64)
        np.cumsum([len(f) for f in fr], out=start[1:])
        cat = lambda name: np.concatenate([np.asarray(getattr(f, name), float) for f in fr])  # noqa: E731
        x, y = cat("x") - self.origin[0], cat("y") - self.origin[1]
        cls_codes = {c: i for i, c in enumerate(CLASSES)}
        cls = np.concatenate([np.asarray(f.cls, dtype=object) for f in fr])
        unknown = set(cls.tolist()) - set(cls_codes)
        if unknown:
            raise ViewerError(f"unknown vehicle class(es) {sorted(unknown)} (known: {', '.join(CLASSES)})")
        return {
            "frame_time": np.array([f.time for f in fr], np.float64),
            "frame_start": start.astype(np.uint32),
            "row_vehicle": _fit(np.concatenate(self._rows), np.uint16, np.uint32),
            "row_x": _q32(x, QUANTUM), "row_y": _q32(y, QUANTUM),
            "row_heading": _q16(cat("heading"), HEADING_QUANTUM),
            "row_speed": _q16(cat("speed"), SPEED_QUANTUM),
            "row_acc": _q16(cat("acceleration"), SPEED_QUANTUM),
            "row_length": _q16(cat("length"), QUANTUM, unsigned=True),
            "row_width": _q16(cat("width"), QUANTUM, unsigned=True),
            "row_class": np.array([cls_codes[c] for c in cls.tolist()], np.uint8),
        }

    def _view_arrays(self) -> dict[str, np.ndarray]:
        views = sorted(self._views, key=lambda v: (v[0], v[1]))
        n_sh = np.array([len(v[2]) for v in views], np.int64)
        n_hid = np.array([len(v[3]) for v in views], np.int64)
        sh = np.concatenate([v[2] for v in views]) if views else np.zeros((0, 3), np.int64)
        hid = np.concatenate([v[3] for v in views]) if views else np.zeros(0, np.int64)
        return {
            "view_ego": _fit(np.array([v[0] for v in views], np.int64), np.uint16, np.uint32),
            "view_frame": np.array([v[1] for v in views], np.uint32),
            "view_shadow_start": np.concatenate([[0], np.cumsum(n_sh)]).astype(np.uint32),
            "view_hidden_start": np.concatenate([[0], np.cumsum(n_hid)]).astype(np.uint32),
            "shadow_obstacle": _fit(sh[:, 0], np.int16, np.int32),
            "shadow_a": sh[:, 1].astype(np.uint8), "shadow_b": sh[:, 2].astype(np.uint8),
            "hidden_row": _fit(hid, np.uint16, np.uint32),
        }

    def _posterior_arrays(self) -> tuple[dict[str, np.ndarray], list[list[int]]]:
        """Per (model, ego, target) pair: ``[model, ego, target, first sample, samples, first key, keys]``;
        ``post_frame`` the frame of each sample, ``post_key`` the goal keys of each pair and
        ``post_prob`` (samples x keys of the pair, row by row) the quantised probabilities."""
        pairs, frames, keys, probs = [], [], [], []
        n_samples = n_keys = 0
        for (mi, ego, target), samples in sorted(self._post.items()):
            ks = sorted({k for _, p in samples for k in p})
            block = np.full((len(samples), len(ks)), NO_PROB, np.uint8)
            col = {k: j for j, k in enumerate(ks)}
            for r, (_, p) in enumerate(samples):
                for k, v in p.items():
                    block[r, col[k]] = int(round(min(max(v, 0.0), 1.0) * PROB_LEVELS)) if math.isfinite(v) else NO_PROB
            pairs.append([mi, ego, target, n_samples, len(samples), n_keys, len(ks)])
            frames.extend(k for k, _ in samples)
            keys.extend(ks)
            probs.append(block.ravel())
            n_samples += len(samples)
            n_keys += len(ks)
        return {"post_frame": np.array(frames, np.uint32), "post_key": _fit(np.array(keys, np.int64), np.uint16,
                                                                              np.uint32),
                "post_prob": np.concatenate(probs) if probs else np.zeros(0, np.uint8)}, pairs


CLASSES = ("car", "truck_bus", "bicycle", "pedestrian", "parked")
"""Vehicle classes in the order of their codes (``row_class``); :data:`recognizer.frame.VEHICLE_CLASSES`."""


def _fit(a: np.ndarray, small, big) -> np.ndarray:
    info = np.iinfo(small)
    return a.astype(small) if (not len(a) or (a.min() >= info.min and a.max() <= info.max)) else a.astype(big)


def _q32(v: np.ndarray, q: float) -> np.ndarray:
    out = np.round(v / q)
    lim = np.iinfo(np.int32).max
    if len(out) and np.abs(out).max() > lim:
        raise ViewerError(f"a position is {float(np.abs(v).max()):.0f} m from the map's centre: too far to store")
    return out.astype(np.int32)


def _q16(v: np.ndarray, q: float, unsigned: bool = False) -> np.ndarray:
    t = np.uint16 if unsigned else np.int16
    info = np.iinfo(t)
    return np.clip(np.round(v / q), info.min, info.max).astype(t)


__all__ = ["Trace", "CLASSES", "QUANTUM", "HEADING_QUANTUM", "SPEED_QUANTUM", "PROB_LEVELS", "NO_PROB"]
