"""Replay a recording (or raw capture) through a :class:`~magloc.live.pipeline.Pipeline`.

Gives the poses of the live run that recorded it; cycles the live run skipped because its solver fell
behind are solved here too (build the pipeline with ``newest_only=False``).
"""

from __future__ import annotations

import time

from magloc.live.pipeline import Pipeline
from magloc.live.sinks import pose_dicts
from magloc.wire.recording import iter_chunks

__all__ = ["replay"]


def replay(path, pipeline: Pipeline, sinks=(), realtime=False, stats=None, warn=None, stop=None) -> tuple[int, float]:
    """Feed a recording through ``pipeline``; return (poses written, elapsed s).

    ``realtime`` paces the chunks by their recorded host timestamps; a raw capture has none, so it is
    fed in small pieces paced by the firmware time of its cycles instead. ``stats`` (a
    :class:`magloc.live.loop.LiveStats`) gets the status line; ``warn(msg)`` hears of a damaged file.
    ``stop`` (a ``threading.Event``, e.g. from :func:`magloc.live.loop.stop_on_signals`) ends it between
    two chunks.
    """
    t0 = time.monotonic()
    first = None
    fw0 = None
    n = 0
    for t_ns, chunk in iter_chunks(path, report=warn):
        if stop is not None and stop.is_set():
            break
        if realtime and t_ns is not None:
            if first is None:
                first = (t_ns, time.monotonic())
            delay = (t_ns - first[0]) * 1e-9 - (time.monotonic() - first[1])
            if delay > 0:
                _sleep(delay, stop)
        step = _RAW_PIECE if realtime and t_ns is None else max(len(chunk), 1)
        for k in range(0, len(chunk), step):
            for rec in pipeline.feed(chunk[k : k + step], float("nan") if t_ns is None else t_ns * 1e-9):
                ds = pose_dicts(rec)
                for d in ds:  # one per magnet
                    for s in sinks:
                        s.write(d)
                if stats is not None:  # the status line shows the last pose, not "none yet"
                    stats.add(ds if len(ds) > 1 else ds[0], float("nan"))
                n += 1
                if step == _RAW_PIECE:
                    fw0 = fw0 or (rec.t, time.monotonic())
                    _sleep(max(0.0, (rec.t - fw0[0]) - (time.monotonic() - fw0[1])), stop)
            if stop is not None and stop.is_set():
                break
        if stats is not None:
            stats.maybe_print(pipeline.counts())
    return n, time.monotonic() - t0


def _sleep(seconds: float, stop) -> None:
    if stop is None:
        time.sleep(seconds)
    else:
        stop.wait(seconds)


# Bytes fed at a time when pacing a raw capture: about one DATA frame of a 20-sensor array.
_RAW_PIECE = 256
