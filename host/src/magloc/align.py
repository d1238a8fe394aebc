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

from magloc import protocol as P

__all__ = ["ALIGN_COUNTERS", "Cycle", "CycleBatch", "CycleAligner", "SensorMap"]

#: Alignment counters (SPEC §6).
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
    def from_hello(cls, info: dict) -> "SensorMap":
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
    t: float  # firmware time, s, unwrapped, since the last restart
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
    ``drops`` (k,) int64, plus the ``sensor_map``.
    """

    sensor_map: SensorMap
    seq: np.ndarray
    t: np.ndarray
    t_host: np.ndarray
    field_ut: np.ndarray
    valid: np.ndarray
    status: np.ndarray
    drops: np.ndarray

    def __len__(self) -> int:
        return len(self.seq)

    @property
    def ids(self) -> np.ndarray:
        return self.sensor_map.ids

    def __iter__(self):
        ids = self.sensor_map.ids
        for i in range(len(self.seq)):
            yield Cycle(
                int(self.seq[i]), float(self.t[i]), float(self.t_host[i]),
                self.field_ut[i], self.valid[i], self.status[i], ids, int(self.drops[i]),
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

    def __post_init__(self):
        if self.expected_ids is not None:
            self.expected_ids = frozenset(int(i) for i in self.expected_ids)
        self._last_seq: int | None = None
        self._last_tus = 0
        self._t_acc = 0  # µs since restart
        self._pending: list = []  # (seq, t_us_unwrapped, t_host, drops, status, raw)

    # -- frames --------------------------------------------------------------------------------
    def push(self, frames, t_host: float = float("nan")) -> list[CycleBatch]:
        """Process frames in order; return the batches of cycles they completed."""
        out: list[CycleBatch] = []
        c = self.counters
        pending = self._pending
        smap = self.sensor_map
        n = smap.n if smap is not None else 0
        for obj in frames:
            kind = obj[1]
            if kind == 2:
                if smap is None:
                    c["before_hello"] += 1
                    continue
                seq, t_us, _dur, drops, status, raw = obj[2:]
                if len(status) != n or len(raw) != 6 * n:
                    c["bad_size"] += 1
                    continue
                last = self._last_seq
                restart = False
                if last is not None:
                    d = (seq - last) & 0xFFFFFFFF
                    if d != 1:
                        if d == 0:
                            c["duplicates"] += 1
                            continue
                        if d < P.SEQ_HALF:
                            c["gaps"] += 1
                            c["gap_cycles"] += d - 1
                        elif _all_reset(status) or (
                            seq < P.RESTART_WINDOW and (last - seq) & 0xFFFFFFFF >= P.RESTART_WINDOW
                        ):
                            c["restarts"] += 1
                            restart = True
                        else:
                            c["out_of_order"] += 1
                            continue
                    elif status[0] & P.ST_RESET and _all_reset(status):
                        restart = True  # every sensor re-initialized: a restart that kept counting
                else:
                    restart = True
                if restart:
                    self._t_acc = 0
                else:
                    self._t_acc += (t_us - self._last_tus) % smap.ticks_mod
                self._last_tus = t_us
                self._last_seq = seq
                c["device_drops"] += drops
                c["cycles"] += 1
                pending.append((seq, self._t_acc, t_host, drops, status, raw))
            elif kind == 1:
                c["hellos"] += 1
                if pending:
                    out.append(self._flush())
                smap = self._accept_hello(obj[2])
                n = smap.n if smap is not None else 0
            elif kind == 3:
                c["events"] += 1
                self._bounded(self.events, (obj[2], obj[3], obj[4]))
            elif kind == 4:
                c["acks"] += 1
                self._bounded(self.acks, (obj[2], obj[3]))
        if pending:
            out.append(self._flush())
        return out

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
            self._last_seq = None
            return None
        self.mismatch = None
        if self.sensor_map is None or not _same_map(self.sensor_map.hello, info):
            self.sensor_map = SensorMap.from_hello(info)
        else:
            self.sensor_map = SensorMap(info, *(getattr(self.sensor_map, k) for k in ("ids_scan", "ids", "order", "scale", "ticks_mod")))
        # A HELLO comes at boot, on INFO and after SET: sequence tracking starts anew.
        self._last_seq = None
        return self.sensor_map

    def _flush(self) -> CycleBatch:
        # Called before the map changes, so the pending rows belong to the current map.
        rows = self._pending[:]
        self._pending.clear()  # in place: push() holds a reference to this list
        return _build_batch(self.sensor_map, rows)


def _all_reset(status: bytes) -> bool:
    return all(b & P.ST_RESET for b in status)


def _build_batch(smap: SensorMap, rows: list) -> CycleBatch:
    k = len(rows)
    n = smap.n
    seq = np.fromiter((r[0] for r in rows), dtype=np.int64, count=k)
    t = np.fromiter((r[1] for r in rows), dtype=np.float64, count=k) * 1e-6
    t_host = np.fromiter((r[2] for r in rows), dtype=np.float64, count=k)
    drops = np.fromiter((r[3] for r in rows), dtype=np.int64, count=k)
    status_scan = np.frombuffer(b"".join(r[4] for r in rows), dtype=np.uint8).reshape(k, n)
    raw_scan = np.frombuffer(b"".join(r[5] for r in rows), dtype="<i2").reshape(k, n, 3)
    order = smap.order
    status = status_scan[:, order]
    field_ut = raw_scan[:, order, :] * smap.scale
    valid = (status & P.ST_UNUSABLE) == 0
    return CycleBatch(smap, seq, t, t_host, field_ut, valid, status, drops)
