"""Cycle alignment: accepted frames in, whole and correctly ordered scan cycles out.

Implements the rules of protocol/SPEC.md §6. Nothing is used before a HELLO gives the sensor map;
each DATA frame is checked against the map; sequence gaps, duplicates, frames out of order and
firmware restarts are detected and counted in ``CycleAligner.counters``. The output is one
``CycleBatch`` per run of DATA frames under the same map: the field in µT as a (k, N, 3) array in
**sensor-id order**, with a validity mask and the raw status bytes.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from magloc.wire import protocol as P

__all__ = ["ALIGN_COUNTERS", "Cycle", "CycleBatch", "CycleAligner", "SensorMap"]

#: Alignment counters (must match the table of SPEC §6; tests/wire/test_vectors.py checks).
ALIGN_COUNTERS = (
    "cycles",
    "hellos",
    "before_hello",
    "map_mismatch",
    "bad_size",
    "gaps",
    "gap_cycles",
    "duplicates",
    "out_of_order",
    "restarts",
    "device_drops",
    "events",
    "acks",
    "temps",
)


@dataclass(frozen=True)
class SensorMap:
    """The sensor map of a HELLO (SPEC §3.1), with the reordering from scan order to id order."""

    hello: dict
    ids_scan: tuple  # sensor ids in scan order
    ids: np.ndarray  # (N,) sorted sensor ids: the output order
    order: np.ndarray  # (N,) index into scan order for each output row
    scale: np.ndarray  # (N, 3) µT per count, output order
    ticks_mod: int

    @classmethod
    def from_hello(cls, info: dict) -> SensorMap:
        ids_scan = tuple(s[0] for s in info["sensors"])
        order = np.argsort(np.asarray(ids_scan), kind="stable")
        xy, z = (float(v) for v in info["lsb_ut"])
        scale = np.tile(np.array([xy, xy, z]), (len(ids_scan), 1))
        return cls(
            hello=info,
            ids_scan=ids_scan,
            ids=np.asarray(ids_scan)[order],
            order=order,
            scale=scale,
            ticks_mod=1 << int(info["ticks_bits"]),
        )

    @property
    def n(self) -> int:
        return len(self.ids_scan)


@dataclass(frozen=True)
class Cycle:
    """One aligned scan cycle (a view into a ``CycleBatch``)."""

    seq: int
    t: float  # firmware time, s, unwrapped: 0 at the first cycle received or at the last restart
    t_host: float  # host receive time of the frame's chunk, s (time.time()), or nan
    field_ut: np.ndarray  # (N, 3) µT, sensor-id order, sensor axes
    valid: np.ndarray  # (N,) bool
    status: np.ndarray  # (N,) uint8, SPEC §3.2.1 bits
    ids: np.ndarray  # (N,) sensor ids
    drops: int  # frames the device could not send just before this one


@dataclass
class CycleBatch:
    """Consecutive aligned cycles under one sensor map.

    Attributes are arrays over the k cycles: ``seq`` (k,) int64, ``t`` (k,) s, ``t_host`` (k,) s,
    ``field_ut`` (k, N, 3) µT in sensor-id order, ``valid`` (k, N) bool, ``status`` (k, N) uint8,
    ``drops`` (k,) int64, ``t_us`` (k,) int64 raw firmware timestamps (SPEC §3.2), plus the ``sensor_map``.
    """

    sensor_map: SensorMap
    seq: np.ndarray
    t: np.ndarray
    t_host: np.ndarray
    field_ut: np.ndarray
    valid: np.ndarray
    status: np.ndarray
    drops: np.ndarray
    t_us: np.ndarray

    def __len__(self) -> int:
        return len(self.seq)

    @property
    def ids(self) -> np.ndarray:
        return self.sensor_map.ids

    def __iter__(self):
        ids = self.sensor_map.ids
        for i in range(len(self.seq)):
            yield Cycle(
                int(self.seq[i]),
                float(self.t[i]),
                float(self.t_host[i]),
                self.field_ut[i],
                self.valid[i],
                self.status[i],
                ids,
                int(self.drops[i]),
            )


def _same_map(a: dict, b: dict) -> bool:
    keys = ("sensors", "lsb_ut", "ticks_bits")
    return all(a.get(k) == b.get(k) for k in keys)


@dataclass
class CycleAligner:
    """Turn decoded frames (from ``FrameDecoder.feed``) into aligned cycles.

    Parameters
    ----------
    expected_ids : iterable of int, optional
        Sensor ids of the configured layout. A HELLO with another id set is refused
        (``map_mismatch``) and DATA is dropped until a matching HELLO comes.

    Attributes
    ----------
    counters : dict[str, int]
        The SPEC §6 counters, ``ALIGN_COUNTERS``.
    sensor_map : SensorMap or None
        The map of the last accepted HELLO.
    events : list
        EVENT frames as ``(code, arg, text)``, most recent last (bounded to ``max_events``).
    acks : list
        ACK frames as ``(cmd_type, token)`` (bounded likewise).
    temperature_c : numpy.ndarray or None
        (N,) the last temperature of each sensor, °C, sensor-id order (nan: none yet), from TEMP frames
        (SPEC §3.5; 1.3 boards send one every ``temp_every`` cycles); reset with each new map.
    temp_seq : int or None
        The DATA ``seq`` of the cycle the last TEMP frame measured.
    mismatch : str or None
        Why the last HELLO was refused, for an error message upstream.
    """

    expected_ids: object = None
    max_events: int = 1000
    counters: dict = field(default_factory=lambda: dict.fromkeys(ALIGN_COUNTERS, 0))
    sensor_map: SensorMap | None = None
    events: list = field(default_factory=list)
    acks: list = field(default_factory=list)
    mismatch: str | None = None
    temperature_c: np.ndarray | None = None
    temp_seq: int | None = None

    def __post_init__(self):
        if self.expected_ids is not None:
            self.expected_ids = frozenset(int(i) for i in self.expected_ids)
        self._last_seq: int | None = None
        self._last_tus = 0
        self._t_acc = 0  # µs since restart

    # -- frames --------------------------------------------------------------------------------
    def push(self, frames, t_host: float = float("nan")) -> list[CycleBatch]:
        """Process frames in order; return the batches of cycles they completed.

        ``t_host`` is the host receive time (s) of the bytes these frames came from; every cycle
        completed by this call gets it.
        """
        out: list[CycleBatch] = []
        rows: list = []  # accepted DATA frames of the current map
        times: list = []  # their unwrapped firmware time, µs
        smap = self.sensor_map
        n = smap.n if smap is not None else 0
        n6 = 6 * n
        mod = smap.ticks_mod if smap is not None else 1
        last = self._last_seq
        last_tus = self._last_tus
        t_acc = self._t_acc
        drops = 0
        c = self.counters
        DATA, HELLO = P.DATA, P.HELLO  # locals: this loop runs for every frame
        for obj in frames:
            kind = obj[1]
            if kind == DATA and smap is not None:
                status = obj[6]
                if len(status) != n or len(obj[7]) != n6:
                    c["bad_size"] += 1
                    continue
                seq = obj[2]
                if last is not None and ((seq - last) & 0xFFFFFFFF) == 1 and not status[0] & P.ST_RESET:
                    t_acc += (obj[3] - last_tus) % mod  # the hot path: the next cycle, no sensor re-initialized
                else:
                    restart = self._sequence(seq, last, status)
                    if restart is None:
                        continue
                    t_acc = 0 if restart else t_acc + (obj[3] - last_tus) % mod
                last_tus = obj[3]
                last = seq
                drops += obj[5]
                rows.append(obj)
                times.append(t_acc)
            elif kind == HELLO:
                if rows:
                    out.append(_build_batch(smap, rows, times, t_host))
                    rows, times = [], []
                smap = self._hello(obj[2])
                n, mod = (smap.n, smap.ticks_mod) if smap is not None else (0, 1)
                n6 = 6 * n
                # A HELLO comes at boot, on INFO and after SET: sequence tracking starts anew.
                last, last_tus, t_acc = None, 0, 0
            else:
                self._other(kind, obj)
        self._last_seq, self._last_tus, self._t_acc = last, last_tus, t_acc
        if rows:
            out.append(_build_batch(smap, rows, times, t_host))
        c["device_drops"] += drops
        c["cycles"] += sum(len(b) for b in out)
        return out

    def rehearse(self, frame) -> CycleBatch | None:
        """The arrays ``push`` builds for one decoded DATA frame of the current map, with nothing counted
        or kept: the live loop's rehearsal (:mod:`magloc.live.rehearsal`). None without a map or for
        another frame."""
        smap = self.sensor_map
        if smap is None or frame[1] != P.DATA or len(frame[6]) != smap.n or len(frame[7]) != 6 * smap.n:
            return None
        return _build_batch(smap, [frame], [0], float("nan"))

    def _sequence(self, seq: int, last: int | None, status: bytes) -> bool | None:
        """A DATA frame off the hot path (the first after a HELLO, a gap, a repeat, a restart; SPEC §6).

        Counts it and returns whether the firmware restarted (its time starts again at 0), or None
        when the frame is dropped (a duplicate or out of order).
        """
        c = self.counters
        if last is None:
            return True
        d = (seq - last) & 0xFFFFFFFF
        if d == 0:
            c["duplicates"] += 1
            return None
        if d == 1:  # RESET on the first sensor: a restart if every sensor was re-initialized
            return _all_reset(status)
        if d < P.SEQ_HALF:
            c["gaps"] += 1
            c["gap_cycles"] += d - 1
            return False
        if _all_reset(status) or (seq < P.RESTART_WINDOW and (last - seq) & 0xFFFFFFFF >= P.RESTART_WINDOW):
            c["restarts"] += 1
            return True
        c["out_of_order"] += 1
        return None

    def _hello(self, info: dict) -> SensorMap | None:
        self.counters["hellos"] += 1
        return self._accept_hello(info)

    def _other(self, kind: int, obj: list) -> None:
        """DATA before any accepted HELLO, EVENT, ACK and TEMP frames: counted (and kept, bounded)."""
        c = self.counters
        if kind == P.DATA:
            c["before_hello"] += 1
        elif kind == P.EVENT:
            c["events"] += 1
            self._bounded(self.events, (obj[2], obj[3], obj[4]))
        elif kind == P.ACK:
            c["acks"] += 1
            self._bounded(self.acks, (obj[2], obj[3]))
        elif kind == P.TEMP:
            self._temp(obj)

    def _temp(self, obj: list) -> None:
        """A TEMP frame (SPEC §6 rule 7): counted; its size checked against the map (``bad_size``); each
        sensor's reading kept, in id order."""
        c = self.counters
        smap = self.sensor_map
        if smap is None:
            return  # before a (matching) HELLO: nothing to map it to
        if len(obj[3]) != 2 * smap.n:
            c["bad_size"] += 1
            return
        c["temps"] += 1
        t = np.frombuffer(obj[3], dtype="<i2")[smap.order]
        if self.temperature_c is None or len(self.temperature_c) != smap.n:
            self.temperature_c = np.full(smap.n, np.nan)
        got = t != P.NO_TEMP
        self.temperature_c[got] = t[got] / 100.0
        self.temp_seq = obj[2]

    def _bounded(self, lst: list, item) -> None:
        lst.append(item)
        if len(lst) > self.max_events:
            del lst[: len(lst) - self.max_events]

    def _accept_hello(self, info: dict) -> SensorMap | None:
        ids = [s[0] for s in info["sensors"]]
        if self.expected_ids is not None and frozenset(ids) != self.expected_ids:
            self.counters["map_mismatch"] += 1
            extra = sorted(frozenset(ids) - self.expected_ids)
            missing = sorted(self.expected_ids - frozenset(ids))
            self.mismatch = (
                f"the board's sensor map does not match the layout: the board has ids not in the layout {extra}, "
                f"and lacks layout ids {missing}"
            )
            self.sensor_map = None
            return None
        self.mismatch = None
        if self.sensor_map is None or not _same_map(self.sensor_map.hello, info):
            self.sensor_map = SensorMap.from_hello(info)
            self.temperature_c = None
        else:
            self.sensor_map = SensorMap(
                info, *(getattr(self.sensor_map, k) for k in ("ids_scan", "ids", "order", "scale", "ticks_mod"))
            )
        return self.sensor_map


def _all_reset(status: bytes) -> bool:
    return all(b & P.ST_RESET for b in status)


def _build_batch(smap: SensorMap, rows: list, times: list, t_host: float) -> CycleBatch:
    k = len(rows)
    n = smap.n
    seq = np.array([r[2] for r in rows], dtype=np.int64)
    drops = np.array([r[5] for r in rows], dtype=np.int64)
    t = np.array(times, dtype=np.float64) * 1e-6
    status_scan = np.frombuffer(b"".join([r[6] for r in rows]), dtype=np.uint8).reshape(k, n)
    raw_scan = np.frombuffer(b"".join([r[7] for r in rows]), dtype="<i2").reshape(k, n, 3)
    order = smap.order
    status = status_scan[:, order]
    field_ut = raw_scan[:, order, :] * smap.scale
    valid = (status & P.ST_UNUSABLE) == 0
    t_us = np.array([r[3] for r in rows], dtype=np.int64)
    return CycleBatch(smap, seq, t, np.full(k, t_host), field_ut, valid, status, drops, t_us)
