"""The ego's slots in a recording (``agents="replay"``): recorded vehicles whose place the ego takes.

A :class:`Slot` is a recorded vehicle that drives the case's ego path through the junction (the
ego's connection, from its approach road into its exit road, :func:`ogrit_sim.replay.routes.track_route`).
In its episode the ego is inserted where and when that vehicle was first recorded (on the case's
route from that road on, at the recorded speed), that vehicle is left out of the replay, and the
replay starts ``LEAD`` seconds earlier (:meth:`Slot.replay_recording`), so that the others are on
the road when the ego arrives; every other road user follows its recorded trajectory (nuPlan's
non-reactive agents). :func:`find_slots` lists a recording's slots in the order of their first frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from recognizer.map import RoadMap

LEAD = 5.0  # [s] the replay starts this long before the ego enters
TAIL = 15.0  # [s] of the recording kept beyond the ego's time limit


@dataclass(frozen=True)
class Slot:
    """The ego's place in a recording: the recorded track it replaces, the recording frame it
    enters at, its route (SUMO edges), position [m] on the first edge and speed [m/s]."""

    recording: str
    track: int
    frame: int
    edges: tuple[str, ...]
    pos: float
    speed: float
    lead: float = LEAD

    def replay_recording(self, recording, seconds: float = 60.0):
        """``recording`` from ``lead`` before the slot's frame to ``seconds + TAIL`` after it, without
        the slot's track (a new :class:`ogrit_sim.recordings.Recording`)."""
        from ogrit_sim.recordings import Recording

        rate = recording.frame_rate
        start = max(recording.first_frame, self.frame - int(round(self.lead * rate)))
        stop = min(recording.last_frame + 1, self.frame + int(round((seconds + TAIL) * rate)))
        tracks = [t for t in recording.tracks if t.id != self.track]
        sub = Recording(recording.dataset, recording.recording_id, rate, tracks, dict(recording.meta),
                        recording.scenario)
        frames = (f for f in sub.frames(start, stop) if len(f))
        return Recording.from_frames(frames, _scenario(recording.scenario), recording.recording_id, numbering="keep")


def _scenario(name):
    from recognizer.scenario import load_scenario

    return load_scenario(name)


def find_slots(recording, plan, road_map: RoadMap) -> list[Slot]:
    """The slots of ``recording`` for the case ``plan`` (:class:`ogrit_sim.env.cases.CasePlan`)."""
    from ogrit_sim.replay import track_route

    ego = plan.ego.edges
    conn = plan.ego.connection
    a, b = road_map.lane(conn.from_lane).edge, road_map.lane(conn.to_lane).edge
    out = []
    for t in recording.tracks:
        if t.parked or t.cls not in ("car",) or len(t) < 10:
            continue
        route = track_route(road_map, t)
        if a not in route or b not in route or route.index(b) != route.index(a) + 1 or route[0] not in ego:
            continue
        first = route[0]
        lanes = road_map.edge_lanes(first)
        x, y, h = float(t.x[0]), float(t.y[0]), float(t.heading[0])
        s = min(road_map.project(lid, (x, y))[0] for lid in lanes)
        speed = float(abs(t.lon_velocity[0]))
        out.append(Slot(str(recording.recording_id), int(t.id), int(t.frame[0]), tuple(ego[ego.index(first):]),
                        float(s + t.length / 2), speed))
    return sorted(out, key=lambda sl: (sl.frame, sl.track))


__all__ = ["Slot", "find_slots", "LEAD", "TAIL"]
