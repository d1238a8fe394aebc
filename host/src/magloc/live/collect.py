"""Cycles from a board or a recording as ``Samples`` (layout order, T), e.g. for a background.

Uses the same decoder and alignment as ``magloc run``; invalid readings (SPEC §3.2.1) become NaN
with ``valid = False``. Each cycle carries every sensor's last temperature (TEMP frames, SPEC §3.5).
"""

from __future__ import annotations

import queue
import time

import numpy as np

from magloc.errors import DeviceError, InputError, ProtocolError
from magloc.layout import Layout
from magloc.live.serialport import PortReader, request_hello, resolve_port
from magloc.tables import Samples
from magloc.wire import protocol as P
from magloc.wire.align import CycleAligner
from magloc.wire.framing import FrameDecoder
from magloc.wire.recording import iter_chunks

__all__ = ["samples_from_live", "samples_from_recording"]


class _Collector:
    def __init__(self, layout: Layout, limit: int | None):
        self.layout = layout
        self.dec = FrameDecoder()
        self.al = CycleAligner(expected_ids=[int(i) for i in layout.ids])
        self.limit = limit
        self.t, self.field, self.valid, self.temp = [], [], [], []

    @property
    def full(self) -> bool:
        return self.limit is not None and len(self.t) >= self.limit

    def feed(self, data: bytes) -> None:
        frames = self.dec.feed(data)
        # Pushed in runs that each start at a TEMP frame, so that every cycle gets the temperatures of the
        # last TEMP frame before it (the aligner keeps only the latest): held between TEMP frames.
        cuts = [k for k, f in enumerate(frames) if f[1] == P.TEMP and k > 0]
        for run in (frames[a:b] for a, b in zip([0, *cuts], [*cuts, len(frames)], strict=True)):
            batches = self.al.push(run)
            temp = self.al.temperature_c
            for batch in batches:
                pos = {int(sid): k for k, sid in enumerate(batch.ids)}
                idx = np.array([pos[int(i)] for i in self.layout.ids])
                tc = np.full(len(idx), np.nan) if temp is None or len(temp) != len(idx) else temp[idx]
                for i in range(len(batch)):
                    if self.full:
                        return
                    v = batch.valid[i][idx]
                    f = batch.field_ut[i][idx] * 1e-6
                    f[~v] = np.nan
                    self.t.append(batch.t[i])
                    self.field.append(f)
                    self.valid.append(v)
                    self.temp.append(tc)
            if self.al.mismatch:
                raise ProtocolError(self.al.mismatch)

    def samples(self, source: str) -> Samples:
        if not self.t:
            extra = f"; {self.dec.version_problem()}" if self.dec.version_problem() else ""
            raise InputError(
                f"{source}: no aligned cycle in it (frames rejected: "
                f"{ {k: v for k, v in self.dec.rejections.items() if v} or 'none' }){extra}"
            )
        temp = np.array(self.temp)
        return Samples(
            t=np.array(self.t),
            field=np.array(self.field),
            valid=np.array(self.valid),
            ids=np.array(self.layout.ids),
            # a board that sends no TEMP frames (before protocol 1.3, temp_every = 0, burst mode): none
            temperature=temp if np.isfinite(temp).any() else None,
        )


def samples_from_recording(path, layout: Layout, cycles: int | None = None) -> Samples:
    """The aligned cycles of a recording or raw capture (at most ``cycles`` of them)."""
    col = _Collector(layout, cycles)
    for _, chunk in iter_chunks(path):
        col.feed(chunk)
        if col.full:
            break
    return col.samples(str(path))


def samples_from_live(port: str, layout: Layout, cycles: int, timeout: float = 30.0, log=print) -> Samples:
    """Read ``cycles`` aligned cycles from a board (asks it for a HELLO first)."""
    path = resolve_port(port)
    col = _Collector(layout, cycles)
    t0 = time.monotonic()
    with PortReader(path, log=log, on_open=request_hello) as reader:
        while not col.full:
            if time.monotonic() - t0 > timeout:
                raise DeviceError(f"{path}: only {len(col.t)} of {cycles} cycles within {timeout:g} s")
            try:
                _, _, data = reader.queue.get(timeout=0.2)
            except queue.Empty:
                continue
            col.feed(data)
    return col.samples(path)
