"""Where vehicles the ego cannot see may be: the cautious policy's phantom vehicles.

:class:`PhantomTracker` keeps, per lane leading into a path that conflicts with the ego's, the
stretches that may hold an unseen vehicle, consistent with what the ego has seen so far (a vehicle
cannot appear in a stretch that was in view a moment ago unless it drove in from somewhere unseen),
and returns a phantom claim at the most dangerous point of each (:class:`ogrit_sim.env.scene.Claim`).
"""

from __future__ import annotations

from ogrit_sim.env.scene import Claim, Scene

PHANTOM_LENGTH = 4.5  # [m]
PHANTOM_MIN_SPEED = 0.3  # [-] of the speed limit: an unseen vehicle drives at least this fast (it leaves a shadow)


def _merge(iv: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out: list[tuple[float, float]] = []
    for lo, hi in sorted(iv):
        if out and lo <= out[-1][1] + 1e-6:
            out[-1] = (out[-1][0], max(out[-1][1], hi))
        else:
            out.append((lo, hi))
    return out


def _intersect(a: list[tuple[float, float]], b: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out = []
    for lo, hi in a:
        for c, d in b:
            x, y = max(lo, c), min(hi, d)
            if y > x:
                out.append((x, y))
    return _merge(out)


class PhantomTracker:
    """Where vehicles the ego cannot see may be, on every lane leading into a path conflicting with
    the ego's: per approach (:meth:`ogrit_sim.env.scene.JunctionGeometry.approaches`) the stretches
    that may hold an unseen vehicle. At the first decision that is every occluded stretch; then each
    stretch moves on as a vehicle would at between ``PHANTOM_MIN_SPEED`` and 1 times the speed limit,
    is cut to what is occluded now (a vehicle there would be seen), and stretches reaching the far
    end of the approach (unseen road beyond, or beyond the range) are added again; a vehicle the ego
    saw on an approach and no longer sees starts a stretch where it was last seen. The phantom of an
    approach is at the possible position nearest to the conflict point, at the speed limit."""

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        self.t: float | None = None
        self.possible: dict[int, list[tuple[float, float]]] = {}
        self.seen: dict[str, tuple[int, float]] = {}  # visible vehicle -> (approach, position along it)

    def update(self, scene: Scene) -> list[Claim]:
        """The phantom claims at ``scene`` (called once per decision, in time order)."""
        if scene.occlusion is None or not scene.ego_via:
            return []
        approaches = scene.geometry.approaches(scene.ego_via)
        if not approaches:
            return []
        if self.t is not None and scene.time < self.t - 1e-9:
            self.reset()  # a new episode
        dt = None if self.t is None else scene.time - self.t
        self.t = scene.time
        stretches = scene.occlusion.occluded_stretches_many([a.line for a in approaches])
        lost = self._lost(scene, approaches)
        out = []
        for k, (a, st) in enumerate(zip(approaches, stretches)):
            occ = _merge([(float(lo), float(hi)) for lo, hi in st])
            if dt is None:
                possible = occ
            else:
                v_min = PHANTOM_MIN_SPEED * a.speed
                moved = [(lo + v_min * dt, hi + a.speed * dt) for lo, hi in self.possible.get(k, [])]
                moved += [(s - 0.5, s + a.speed * dt) for j, s in lost if j == k]
                possible = _merge(_intersect(moved, occ) + [iv for iv in occ if iv[0] <= 0.5])
            self.possible[k] = possible
            if possible:
                near = max(hi for _, hi in possible)
                out.append(Claim(f"phantom_{k}", a.via, max(a.length - near, 0.0) + a.beyond, a.speed,
                                 PHANTOM_LENGTH, True, phantom=True, v_max=a.speed,
                                 v_path=min(scene.road_map.lane(v).speed for v in a.via)))
        return out

    def _lost(self, scene: Scene, approaches) -> list[tuple[int, float]]:
        """(approach, position) where vehicles seen at the last decision are hidden now; remembers the
        visible ones."""
        import shapely

        seen, lost = {}, []
        for t in scene.targets:
            if t.visible:
                p = shapely.Point(t.x, t.y)
                for k, a in enumerate(approaches):
                    if a.shape.distance(p) < 2.5:
                        seen[t.id] = (k, float(a.shape.project(p)))
                        break
            elif t.id in self.seen:
                lost.append(self.seen[t.id])
        self.seen = seen
        return lost


__all__ = ["PhantomTracker", "PHANTOM_LENGTH", "PHANTOM_MIN_SPEED"]
