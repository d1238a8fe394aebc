"""Replay a recording (or raw capture) through a :class:`~magloc.live.pipeline.Pipeline`.

Gives the poses of the live run that recorded it; cycles the live run skipped because its solver fell
behind are solved here too (build the pipeline with ``newest_only=False``). With ``smooth`` the poses
are held until the recording ends, then each stretch the motion filter tracked between two starts is
smoothed (Rauch–Tung–Striebel, :func:`magloc.localize.tracking.multi.smoothed_segments`) and the
poses are written: the same rows, the filtered frames' poses and σ the smoother's.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from magloc.live.pipeline import Localizer, Pipeline, PoseRecord
from magloc.live.sinks import pose_dicts
from magloc.localize.calibration.result import user_frame
from magloc.localize.fit.joint import JointSolution
from magloc.localize.tracking.multi import smoothed_segments
from magloc.wire.recording import iter_chunks

__all__ = ["replay", "smooth_records"]


def replay(
    path, pipeline: Pipeline, sinks=(), realtime=False, stats=None, warn=None, stop=None, smooth=False
) -> tuple[int, float]:
    """Feed a recording through ``pipeline``; return (poses written, elapsed s).

    ``realtime`` paces the chunks by their recorded host timestamps; a raw capture has none, so it is
    fed in small pieces paced by the firmware time of its cycles instead. ``stats`` (a
    :class:`magloc.live.loop.LiveStats`) gets the status line; ``warn(msg)`` hears of a damaged file.
    ``stop`` (a ``threading.Event``, or the flag :func:`magloc.live.loop.stop_on_signals` yields) ends it between
    two chunks. ``smooth`` (the pipeline's localizer built with ``motion='cv', record=True``): the
    poses are written only at the end, smoothed (:func:`smooth_records`); none when stopped.
    """
    t0 = time.monotonic()
    first = None
    fw0 = None
    n = 0
    held: list[PoseRecord] | None = [] if smooth else None
    start = pipeline.localizer.tracker.stats.frames if smooth else 0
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
                if held is not None:
                    held.append(rec)
                else:
                    _write(ds, sinks)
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
    if held and not (stop is not None and stop.is_set()):
        for rec in smooth_records(pipeline.localizer, held, start):
            _write(pose_dicts(rec), sinks)
    return n, time.monotonic() - t0


def _write(dicts, sinks) -> None:
    for d in dicts:  # one per magnet
        for s in sinks:
            s.write(d)


def smooth_records(localizer: Localizer, records: list[PoseRecord], start: int = 0) -> list[PoseRecord]:
    """``records`` (one per tracker update of ``localizer``, the first its update number ``start``) with
    the poses of every filtered stretch replaced by the smoother's, in the frame the localizer reports
    (:func:`magloc.localize.calibration.result.user_frame`); the pose covariance, as the filter's, in the
    array frame. Frames without a pose, and those that started the filter, keep theirs."""
    out = list(records)
    for frames, position, axis, cov in smoothed_segments(localizer.tracker):
        idx = frames - start
        keep = (idx >= 0) & (idx < len(out))
        idx, position, axis, cov = idx[keep], position[keep], axis[keep], cov[keep]
        if idx.size == 0:
            continue
        sol = JointSolution.concatenate([out[i].solution for i in idx])
        m = cov.shape[-1]
        full = sol.covariance.copy()
        full[:, :m, :m] = cov
        sol = dataclasses.replace(sol, position=position, axis=axis, covariance=full)
        sol = _user_frame(localizer, sol)
        for j, i in enumerate(idx):
            out[i] = dataclasses.replace(out[i], solution=sol.take(np.array([j])))
    return out


def _user_frame(localizer: Localizer, sol: JointSolution) -> JointSolution:
    """The array-frame poses ``sol`` in the localizer's reporting frame (as :meth:`Localizer.solve`)."""
    cal = localizer.calibration
    if cal is None or not cal.has_frame:
        return sol
    per = [user_frame(sol.magnet_solution(k), cal, localizer.frame, localizer.point)[0] for k in range(sol.n_magnets)]
    position, axis = np.stack([p.position for p in per], 1), np.stack([p.axis for p in per], 1)
    return dataclasses.replace(sol, position=position, axis=axis)


def _sleep(seconds: float, stop) -> None:
    if stop is None:
        time.sleep(seconds)
    else:
        stop.wait(seconds)


# Bytes fed at a time when pacing a raw capture: about one DATA frame of a 20-sensor array.
_RAW_PIECE = 256
