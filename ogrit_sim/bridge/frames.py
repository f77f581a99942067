"""Reading a running SUMO simulation into :class:`recognizer.frame.Frame` s.

:class:`FrameReader` is a base class of :class:`ogrit_sim.bridge.simulation.Simulation`: per-vehicle
getters (libsumo) or subscriptions (TraCI) give the raw columns, :meth:`FrameReader._to_frame`
turns them into a frame (box centre [m], heading [rad], speed [m/s], lateral acceleration
[m/s^2]). It reads the simulation's caches ``_info``, ``_types``, ``_getters``, ``_tc``,
``_sub_vars``, ``_offset``, ``_static``, ``_dt`` and ``_heading_now``/``_heading_before``.
"""

from __future__ import annotations

import contextlib
import itertools

import numpy as np

from ogrit_sim.bridge.command import SimulationError, vclass_to_cls
from recognizer.angles import wrap_to_pi
from recognizer.frame import Frame


class FrameReader:
    """The columns of every vehicle and person in SUMO, and the frame made of them."""

    def _vehicle_info(self, api, vid: str, type_id: str | None = None) -> tuple[float, float, str]:
        """(length [m], width [m], class) of a vehicle, read once from its type and cached."""
        info = self._info.get(vid)
        if info is None:
            tid = api.vehicle.getTypeID(vid) if type_id is None else type_id
            info = self._types.get(tid)
            if info is None:
                vt = api.vehicletype
                info = (vt.getLength(tid), vt.getWidth(tid), vclass_to_cls(vt.getVehicleClass(tid)))
                self._types[tid] = info
            self._info[vid] = info
        return info

    def _fast_getters(self, api) -> tuple:
        """The per-vehicle getters; libsumo's SWIG functions directly when available (~25 % faster)."""
        raw = None
        if self.backend == "libsumo":
            with contextlib.suppress(ImportError):
                import libsumo._libsumo as raw  # noqa: F811
        if raw is not None and hasattr(raw, "vehicle_getPosition"):
            return (raw.vehicle_getIDList, raw.vehicle_getPosition, raw.vehicle_getAngle, raw.vehicle_getSpeed,
                    raw.vehicle_getAcceleration, raw.vehicle_getLaneID)
        v = api.vehicle
        return v.getIDList, v.getPosition, v.getAngle, v.getSpeed, v.getAcceleration, v.getLaneID

    def _cols_getters(self, api) -> tuple[list, list, list, list]:
        if self._getters is None:
            self._getters = self._fast_getters(api)
        id_list, pos, angle, speed, acc, lane_of = self._getters
        ids = id_list()
        if len(self._info) > 4 * len(ids) + 1000:  # forget vehicles that left
            self._info = {v: self._info[v] for v in ids if v in self._info}
        info = self._info
        nums, cls, lanes = [], [], []
        for vid in ids:
            ln, wd, c = info.get(vid) or self._vehicle_info(api, vid)
            x, y = pos(vid)
            nums.append((x, y, angle(vid), speed(vid), acc(vid), ln, wd))
            cls.append(c)
            lanes.append(lane_of(vid))
        ids = list(ids)
        p = api.person
        for pid in p.getIDList():
            x, y = p.getPosition(pid)
            nums.append((x, y, p.getAngle(pid), p.getSpeed(pid), 0.0, p.getLength(pid), p.getWidth(pid)))
            ids.append(pid)
            cls.append("pedestrian")
            lanes.append(p.getLaneID(pid))
        return ids, nums, cls, lanes

    def _cols_subscriptions(self, api) -> tuple[list, list, list, list]:
        tc = self._tc
        for vid in api.simulation.getSubscriptionResults().get(tc.VAR_DEPARTED_VEHICLES_IDS, ()):
            api.vehicle.subscribe(vid, self._sub_vars)
            self._vehicle_info(api, vid)
        ids, nums, cls, lanes = [], [], [], []
        P, A, S, C, L = tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_ACCELERATION, tc.VAR_LANE_ID
        info = self._info
        for vid, r in api.vehicle.getAllSubscriptionResults().items():
            ln, wd, c = info.get(vid) or self._vehicle_info(api, vid)
            x, y = r[P]
            ids.append(vid)
            nums.append((x, y, r[A], r[S], r[C], ln, wd))
            cls.append(c)
            lanes.append(r[L])
        if len(info) > 4 * len(ids) + 1000:
            self._info = {v: info[v] for v in ids}
        return ids, nums, cls, lanes

    def _to_frame(self, t: float, ids: list, nums: list, cls: list, lanes: list) -> Frame:
        n = len(nums)
        if n:  # columns: x, y, angle, speed, acc, length, width
            num = np.fromiter(itertools.chain.from_iterable(nums), float, 7 * n).reshape(n, 7).T
            if not np.isfinite(num).all():
                bad = ids[int(np.flatnonzero(~np.isfinite(num).all(axis=0))[0])]
                raise SimulationError(f"t={t}: SUMO returned a non-finite state for vehicle {bad!r}")
            rad = np.radians(num[2])
            half = 0.5 * num[5]
            x = num[0] - half * np.sin(rad) - self._offset[0]  # cos(heading) = sin(angle)
            y = num[1] - half * np.cos(rad) - self._offset[1]  # sin(heading) = cos(angle)
            h = wrap_to_pi(np.pi / 2 - rad)
            parts = [np.array(ids, dtype=object), x, y, h, num[3], num[4], num[5], num[6],
                     np.array(cls, dtype=object), np.array(lanes, dtype=object)]
        else:
            z, s = np.zeros(0), np.zeros(0, dtype=object)
            parts = [s, z, z, z, z, z, z, z, s, s]
            h = z
        lat = self._lat_acceleration(t, ids, h, parts[4])
        if self._static is not None:
            lat = np.concatenate([lat, np.zeros(len(self._static[0]))])
            parts = [np.concatenate([a, b]) for a, b in zip(parts, self._static)]
        return Frame(t, *parts, frame=int(round(t / self._dt)), lat_acceleration=lat)

    def _lat_acceleration(self, t: float, ids: list, heading: np.ndarray, speed: np.ndarray) -> np.ndarray:
        """Lateral acceleration [m/s^2] = speed * yaw rate, the yaw rate from this frame's heading and
        that of the last earlier frame (backward difference, wrapped); 0 for a vehicle new in this frame.
        Asking for the frame twice at one time gives the same values."""
        now = (t, dict(zip(ids, heading.tolist())))
        if self._heading_now is None or t > self._heading_now[0]:
            self._heading_before = self._heading_now
        self._heading_now = now
        prev = self._heading_before
        if prev is None or not len(ids) or not t > prev[0]:
            return np.zeros(len(ids))
        h0 = np.fromiter((prev[1].get(v, np.nan) for v in ids), float, len(ids))
        rate = wrap_to_pi(heading - h0) / (t - prev[0])
        return np.where(np.isnan(h0), 0.0, speed * np.nan_to_num(rate))
