"""The motion filter's process noise from the recording itself: maximum likelihood over its innovations.

How much a magnet accelerates is a property of the motion, not of the array: a fixed default is too
stiff for a fast hand and too loose for a slow capsule. Given the frames, the filter's innovations (each
frame's measurement against its prediction, whitened) are Gaussian with a covariance the process noise
sets; the model under which the recording is most likely is the one the filter should run
(:attr:`magloc.localize.tracking.motion.CVFilter.last_nll` is each frame's term). The search is on a log
scale, one coordinate at a time (the position's acceleration, then the axis', then the position's
again), by golden sections over :data:`ACCEL_RANGE` and :data:`ANGULAR_RANGE`, on at most
``max_frames`` consecutive frames. A frame whose update fails the filter's test still counts its
(large) term, so a model too stiff for the motion pays for the restarts it causes. SI units.
"""

from __future__ import annotations

import math

import numpy as np

from magloc.localize.tracking.motion import MotionModel
from magloc.localize.tracking.multi import MultiTracker

__all__ = ["ACCEL_RANGE", "ANGULAR_RANGE", "estimate_motion_model", "innovation_nll"]

ACCEL_RANGE = (1e-3, 30.0)  # m/s²/√Hz
ANGULAR_RANGE = (1e-2, 3e3)  # rad/s²/√Hz
_SECTIONS = 7  # golden-section steps per coordinate: the interval shrinks to 0.6⁷ ≈ 3 % of its log width


def innovation_nll(layout, field, t, model: MotionModel, *, valid=None, dt=0.02, **kw) -> tuple[float, int]:
    """The filter's innovation negative log-likelihood summed over ``field`` (F, S, 3) T at ``model``, and
    the number of frames it updated (``kw``: :class:`MultiTracker`'s)."""
    tr = MultiTracker(layout, motion="cv", model=model, dt=dt, **kw)
    total, n = 0.0, 0
    for f in range(field.shape[0]):
        was = tr.filter.initialized
        tr.update(field[f], None if valid is None else valid[f], None if t is None else float(t[f]))
        if was:
            total += tr.filter.last_nll
            n += 1
    return total, n


def estimate_motion_model(
    layout, field, t=None, *, valid=None, dt=0.02, max_frames: int = 1500, log=None, **kw
) -> MotionModel:
    """The maximum-likelihood :class:`MotionModel` for the frames ``field`` (F, S, 3) T at times ``t``
    (module docstring); ``log(message)`` gets one line at the end."""
    F = field.shape[0]
    sl = slice(0, min(F, int(max_frames)))
    fr, tt = field[sl], None if t is None else np.asarray(t)[sl]
    vv = None if valid is None else valid[sl]
    cache: dict = {}

    def cost(la, lw):
        key = (round(la, 6), round(lw, 6))
        if key not in cache:
            m = MotionModel(accel=10.0**la, angular=10.0**lw)
            cache[key] = innovation_nll(layout, fr, tt, m, valid=vv, dt=dt, **kw)[0]
        return cache[key]

    la, lw = math.log10(MotionModel.accel), math.log10(MotionModel.angular)
    ranges = {"a": tuple(map(math.log10, ACCEL_RANGE)), "w": tuple(map(math.log10, ANGULAR_RANGE))}
    for coord in ("a", "w", "a"):
        if coord == "a":
            la = _golden(lambda x, lw=lw: cost(x, lw), *ranges["a"])
        else:
            lw = _golden(lambda x, la=la: cost(la, x), *ranges["w"])
    model = MotionModel(accel=10.0**la, angular=10.0**lw)
    if log is not None:
        log(
            f"motion filter's process noise estimated from {fr.shape[0]} frames ({len(cache)} filter runs): "
            f"accel {model.accel:.3g} m/s²/√Hz, angular {math.degrees(model.angular):.3g} deg/s²/√Hz"
        )
    return model


def _golden(f, lo, hi):
    """The minimizer of ``f`` on [lo, hi] to within a few % of the interval (golden sections)."""
    g = (math.sqrt(5) - 1) / 2
    a, b = lo, hi
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = f(c), f(d)
    for _ in range(_SECTIONS):
        if fc <= fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = f(d)
    return c if fc <= fd else d
