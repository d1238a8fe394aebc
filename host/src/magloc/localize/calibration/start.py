"""Starting values of a calibration fit from the data alone: sensor offsets, then the registration.

A calibration against a reference needs a start inside the basin of its fit. The reference's frame
may be anywhere (turned, moved by metres), and raw readings carry each sensor's offset and the
Earth's field, tens of µT, as large as the magnet's field at the far poses. Localizing raw frames
with the nominal layout therefore gives poses far from the truth, and a registration fitted to them
is no start at all (a rigid fit to poses 100 mm off is off by tens of degrees).

The offsets are common to every frame, while each frame has its own pose: so the frames determine
both without the truth (:func:`self_calibrate`). Starting from each sensor's median reading, each
round localizes every frame (moment free) and moves each sensor's offset by its median residual
over the frames that converged. The array-frame poses then meet the reference's tracked poses in a
rigid fit (:func:`initial_frame`) weighted by each pose's precision, so the far, poorly determined
poses count for little; frames that disagree by more than 3× the median are dropped and the fit
repeated. Nothing here depends on where the reference's frame is.
"""

from __future__ import annotations

import numpy as np

from magloc.errors import LocalizationError
from magloc.layout import Layout
from magloc.localize.calibration.reference import ToolFrame, kabsch, mean_direction
from magloc.localize.fit.unknowns import predict

__all__ = ["initial_frame", "initial_offsets", "self_calibrate"]

_ROUNDS = 4  # offset rounds: the start needs poses a few mm right, not the offsets' last 0.1 µT
_WEIGHT_SPAN = 1e3  # largest ratio of two frames' weights in the rigid fit


def self_calibrate(layout: Layout, raw, valid, present=None, rounds: int = _ROUNDS):
    """Per-sensor offsets and array-frame poses from the readings alone (see the module docstring).

    Parameters
    ----------
    raw : ndarray, shape (F, S, 3)
        Readings, T, sensor axes.
    valid : ndarray of bool, shape (F, S)
    present : ndarray of bool, shape (F,), optional
        Frames known to hold the magnet; the others (recorded without it) give the offsets directly:
        the start is their median reading.

    Returns
    -------
    offset : ndarray, shape (S, 3)
        T, sensor axes.
    solution : magloc.localize.fit.solver.Solution
        The last round's fits (moment free, no acceptance test: an uncalibrated set-up's χ² is far
        above its noise, yet its poses are the start).
    good : ndarray of bool, shape (F,)
        Frames whose fit converged to a finite pose with a finite uncertainty.
    """
    from magloc.localize.solving import solve

    raw = np.asarray(raw, float)
    ok = np.asarray(valid, bool)[..., None] & np.isfinite(raw)
    masked = np.where(ok, raw, np.nan)
    empty = np.zeros(len(raw), bool) if present is None else ~np.asarray(present, bool)
    offset = np.nan_to_num(np.nanmedian(masked[empty] if empty.any() else masked, axis=0))
    for _ in range(rounds):
        field = np.where(ok, raw - offset, 0.0)
        sol = solve(layout, field, valid=valid, fit_moment=True, acceptance=False)
        good = _good(sol)
        if good.sum() < 6:
            break
        B = predict(layout.positions, layout.rotations, sol.position, sol.axis, sol.moment, magnet=layout.magnet)
        B = np.where(empty[:, None, None], 0.0, B)  # a frame without the magnet: its reading is the offset
        r = np.where(ok, field - np.where((good | empty)[:, None, None], B, np.nan), np.nan)
        offset = offset + np.nan_to_num(np.nanmedian(r, axis=0))
    return offset, sol, good


def _good(sol) -> np.ndarray:
    with np.errstate(invalid="ignore"):
        return (
            (sol.status > 0)
            & np.isfinite(sol.position).all(axis=1)
            & np.isfinite(sol.sigma_position)
            & (sol.sigma_position > 0)
        )


def initial_frame(layout: Layout, raw, valid, known, terms, log=None) -> ToolFrame:
    """Registration and tool offset along the axis, from the data (see the module docstring).

    The rotation maps the fitted to the tracked axes and (centred) positions; then ``q − R c = t + L a``
    is solved for the translation ``t`` and the along-axis offset ``L``; every row weighted by the
    pose's inverse variance (capped at :data:`_WEIGHT_SPAN` times the smallest kept).

    Raises
    ------
    LocalizationError
        Fewer than 6 frames could be localized.
    """
    present = known.present
    reference = mean_direction(known.axis[present])
    if "registration" not in terms and "tool" not in terms:
        return ToolFrame(reference_axis=reference)
    _, sol, good = self_calibrate(layout, raw, valid, present)
    good &= present
    if good.sum() < 6:
        raise LocalizationError(
            f"Only {int(good.sum())} of {len(good)} frames could be localized from the readings alone; cannot "
            "estimate the registration. Check the layout (sensor positions, axes, the magnet's moment) or fit "
            "without registration and tool."
        )
    c, u, q, a = sol.position[good], sol.axis[good], known.point[good], known.axis[good]
    w = 1.0 / sol.sigma_position[good] ** 2
    w = np.minimum(w, np.min(w) * _WEIGHT_SPAN) if np.min(w) > 0 else w
    keep = np.ones(len(c), bool)
    R, t, L = np.eye(3), np.zeros(3), 0.0
    for _ in range(5):
        wk = w * keep
        if "registration" in terms:
            p_ref = q - L * a
            cm, qm = _wmean(c, wk), _wmean(p_ref, wk)
            pc, qc = c - cm, p_ref - qm
            scale = np.sqrt(_wmean((pc**2).sum(1, keepdims=True), wk)[0]) + 1e-9
            R = kabsch(np.vstack([pc / scale, u]), np.vstack([qc / scale, a]), np.concatenate([wk, wk]))
        y = q - c @ R.T
        sw = np.sqrt(wk)[:, None]
        if "registration" in terms and "tool" in terms:  # q − R c = t + L a: least squares for t (3) and L (1)
            M = np.concatenate([np.broadcast_to(np.eye(3), (len(c), 3, 3)), a[:, :, None]], axis=2)
            tl = np.linalg.lstsq((M * sw[:, :, None]).reshape(-1, 4), (y * sw).ravel(), rcond=None)[0]
            t, L = tl[:3], float(tl[3])
        elif "registration" in terms:
            t = _wmean(y, wk)
        else:
            L = float(np.linalg.lstsq((a * sw).reshape(-1, 1), (y * sw).ravel(), rcond=None)[0][0])
        err = np.linalg.norm(q - (c @ R.T + t + L * a), axis=1)
        keep = err <= 3 * np.median(err[keep]) + 1e-6
    if log:
        ang = np.degrees(np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1)))
        log(
            f"start: registration {ang:.2f}° and ({', '.join(f'{v * 1e3:.1f}' for v in t)}) mm, tool {L * 1e3:.2f} mm "
            f"ahead, from {int(keep.sum())} of {len(good)} frames localized from the readings alone (weighted median "
            f"misfit {_wmedian(err, w * keep) * 1e3:.2f} mm)"
        )
    return ToolFrame(rotation=R, translation=t, along=L, reference_axis=reference)


def _wmean(x, w):
    return (x * w[:, None]).sum(0) / max(float(w.sum()), 1e-300)


def _wmedian(x, w) -> float:
    order = np.argsort(x)
    cw = np.cumsum(w[order])
    return float(x[order][np.searchsorted(cw, 0.5 * cw[-1])])


def initial_offsets(layout: Layout, raw, valid, known, base: ToolFrame):
    """Per-sensor offsets (S, 3) T: the median over frames of the readings minus the field at the known
    poses (through ``base``)."""
    c, u = known.to_array(base)
    B = predict(layout.positions, layout.rotations, c, u, np.full(len(c), layout.moment), magnet=layout.magnet)
    d = np.where(valid[..., None], raw - B, np.nan)
    return np.nan_to_num(np.nanmedian(d, axis=0))
