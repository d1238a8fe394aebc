"""Calibration from frames with known magnet poses: per-sensor offset, gain, position; the moment.

Measurement model, sensor ``s`` (sensor axes, component-wise product ``∘``)::

    raw_s = g_s ∘ (R_s B(p_s + d_s; pose, m)) + o_s

with offset ``o_s`` (3, T), gain ``g_s`` (3), position correction ``d_s`` (3, m) and moment ``m``.
Offsets are always fitted; gains, positions and the moment on request. Gains and the moment are
not separable (scaling every gain by c and the moment by 1/c changes nothing), so when both are
fitted the gains are normalized to a mean of exactly 1 and the moment carries the common scale.
Before fitting, the Jacobian's rank and condition are checked and a problem the frames cannot
determine is refused, naming the worst-determined parameters.

Calibration file (``CAL.toml``)::

    format = "magloc-calibration"
    version = 1
    frames = 200                     # frames used
    fitted = ["offset", "gain", "moment", "position"]
    residual_rms = 0.201             # µT, RMS of the residual after the fit
    moment = 6.52e-3                 # A·m², only when fitted: replaces the layout's
    [[sensor]]
    id = 0
    offset = [1.2, -0.4, 3.0]        # µT
    gain = [1.01, 0.99, 1.00]        # dimensionless (default 1)
    position_correction = [0.1, 0.0, -0.2]   # mm, added to the layout position (default 0)

:func:`apply_calibration` inverts the model: ``field = (raw − offset) / gain`` (with a background,
its per-sensor field replaces the offsets, as a no-magnet recording measures offset and ambient
field together), and returns the layout with corrected positions and moment.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from magloc import toml
from magloc.atomicio import write_text_atomic
from magloc.errors import InputError, LocalizationError
from magloc.layout import Layout
from magloc.localize.background import Background, sensor_vectors
from magloc.localize.model import dipole_jacobian, jacobian_to_sensor_frame, to_sensor_frame

__all__ = ["Calibration", "apply_calibration", "dump_calibration", "fit_calibration", "load_calibration"]

_MAX_CONDITION = 1e6


@dataclass(frozen=True, eq=False)
class Calibration:
    """Per-sensor corrections in layout order (SI) and the fitted moment.

    Attributes
    ----------
    ids : ndarray, shape (S,)
    offset : ndarray, shape (S, 3)
        T.
    gain : ndarray, shape (S, 3)
    position_correction : ndarray, shape (S, 3)
        m.
    moment : float or None
        A·m² (None: keep the layout's).
    residual_rms : float
        T, after the fit (``nan`` for a file without it).
    residual_rms_before : float
        T, with offsets only at their starting value (zero) — for the report.
    frames : int
    fitted : tuple of str
    """

    ids: np.ndarray
    offset: np.ndarray
    gain: np.ndarray
    position_correction: np.ndarray
    moment: float | None
    residual_rms: float
    residual_rms_before: float
    frames: int
    fitted: tuple


def _model(layout, pos, axis, params, unpack, with_jac):
    o, g, d, m = unpack(params)
    sensors = layout.positions + d
    B, dp, _, dm = dipole_jacobian(sensors, pos, axis, np.full(pos.shape[0], m))
    Bs = to_sensor_frame(B, layout.rotations)
    pred = g * Bs + o
    if not with_jac:
        return pred, None
    # ∂B/∂(sensor position) = −∂B/∂(magnet position)
    dd = -jacobian_to_sensor_frame(dp, layout.rotations) * g[..., None]
    dmm = g * to_sensor_frame(dm, layout.rotations)
    return pred, (Bs, dd, dmm)


def fit_calibration(
    layout: Layout,
    field,
    position,
    axis,
    *,
    fit_gain: bool = False,
    fit_moment: bool = False,
    fit_position: bool = False,
    valid=None,
) -> Calibration:
    """Fit the calibration from frames with known poses.

    Parameters
    ----------
    layout : Layout
    field : ndarray, shape (F, S, 3)
        Raw readings, T, sensor axes, layout order.
    position, axis : ndarray, shape (F, 3)
        True magnet poses (m, unit axis).
    fit_gain, fit_moment, fit_position : bool
        Quantities to fit besides the offsets.
    valid : ndarray of bool, shape (F, S), optional

    Raises
    ------
    LocalizationError
        The frames cannot determine the requested quantities (fewer equations than unknowns, or a
        rank-deficient / ill-conditioned Jacobian).
    """
    field = np.asarray(field, float)
    F, S = field.shape[:2]
    pos = np.asarray(position, float).reshape(F, 3)
    ax = np.asarray(axis, float).reshape(F, 3)
    ax = ax / np.linalg.norm(ax, axis=1, keepdims=True)
    ok = np.isfinite(field).all(axis=-1)
    if valid is not None:
        ok &= np.asarray(valid, bool)
    w = (ok[..., None] / layout.noise[None, :, None]) * np.ones(3)
    meas = np.where(ok[..., None], field, 0.0)
    both = fit_gain and fit_moment

    names = [f"offset s{i} {c}" for i in layout.ids for c in "xyz"]
    if fit_gain:
        names += [f"gain s{i} {c}" for i in layout.ids for c in "xyz"]
    if fit_position:
        names += [f"position s{i} {c}" for i in layout.ids for c in "xyz"]
    if fit_moment:
        names += ["moment"]
    n = len(names)
    n_eq = int(np.count_nonzero(w)) + int(both)
    fitted = ("offset",) + ("gain",) * fit_gain + ("moment",) * fit_moment + ("position",) * fit_position
    if n_eq < n:
        raise LocalizationError(
            f"Calibration of {', '.join(fitted)} has {n} unknowns but the {F} frame(s) give only {n_eq} "
            "equations; record more frames with the magnet at varied poses, or fit fewer quantities."
        )
    # parameters are scaled to be O(1): offset in units of noise, gain as g - 1, d in mm, m relative
    sig = layout.noise[:, None] * np.ones(3)

    def unpack(x):
        k = 0
        o = x[k : k + 3 * S].reshape(S, 3) * sig
        k += 3 * S
        g = np.ones((S, 3))
        if fit_gain:
            g = 1.0 + x[k : k + 3 * S].reshape(S, 3)
            k += 3 * S
        d = np.zeros((S, 3))
        if fit_position:
            d = x[k : k + 3 * S].reshape(S, 3) * 1e-3
            k += 3 * S
        m = layout.moment * (x[k] if fit_moment else 1.0)
        return o, g, d, m

    def residual(x):
        pred, _ = _model(layout, pos, ax, x, unpack, False)
        r = ((meas - pred) * w).ravel()
        if both:
            r = np.append(r, 1e3 * x[3 * S : 6 * S].mean())
        return r

    def jacobian(x):
        o, g, d, m = unpack(x)
        _, (Bs, dd, dmm) = _model(layout, pos, ax, x, unpack, True)
        cols = []
        eye = np.eye(3 * S).reshape(S, 3, S * 3)
        cols.append(np.broadcast_to(eye * sig.reshape(S, 3, 1), (F, S, 3, 3 * S)))
        if fit_gain:
            cols.append(Bs[..., None] * eye[None])
        if fit_position:
            blk = np.zeros((F, S, 3, S, 3))
            idx = np.arange(S)
            blk[:, idx, :, idx, :] = np.moveaxis(dd, 1, 0) * 1e-3
            cols.append(blk.reshape(F, S, 3, 3 * S))
        if fit_moment:
            cols.append((dmm * layout.moment)[..., None])
        J = -np.concatenate(cols, axis=-1) * w[..., None]
        J = J.reshape(F * S * 3, n)
        if both:
            row = np.zeros((1, n))
            row[0, 3 * S : 6 * S] = 1e3 / (3 * S)
            J = np.vstack([J, row])
        return J

    x0 = np.zeros(n)
    if fit_moment:
        x0[-1] = 1.0
    J0 = jacobian(x0)
    _check_determined(J0, names, fitted)
    r0 = residual(x0)
    fit = least_squares(residual, x0, jac=jacobian, method="trf", x_scale="jac", xtol=1e-10, ftol=1e-10, max_nfev=100)
    o, g, d, m = unpack(fit.x)
    n_valid = np.count_nonzero(w)
    res_after = fit.fun[: F * S * 3] / np.where(w.ravel() > 0, w.ravel(), 1.0)
    res_before = r0[: F * S * 3] / np.where(w.ravel() > 0, w.ravel(), 1.0)
    return Calibration(
        ids=layout.ids.copy(),
        offset=o,
        gain=g,
        position_correction=d,
        moment=float(m) if fit_moment else None,
        residual_rms=float(np.sqrt(np.sum(res_after**2) / n_valid)),
        residual_rms_before=float(np.sqrt(np.sum(res_before**2) / n_valid)),
        frames=F,
        fitted=fitted,
    )


# Largest acceptable 1σ uncertainty per parameter kind, in the scaled units of the fit
# (offset in units of the sensor noise, gain absolute, position in mm, moment relative).
_MAX_STD = {"offset": 5.0, "gain": 0.05, "position": 1.0, "moment": 0.05}


def _check_determined(J, names, fitted):
    """Refuse rank-deficient or ill-conditioned problems and parameters with too large an uncertainty."""
    norms = np.linalg.norm(J, axis=0)
    dead = np.flatnonzero(norms == 0)
    if dead.size:
        raise LocalizationError(
            f"The frames carry no information on {', '.join(names[i] for i in dead[:6])}"
            f"{' …' if dead.size > 6 else ''}; cannot fit {', '.join(fitted)}."
        )
    s, vt = np.linalg.svd(J / norms, full_matrices=False)[1:]
    cond = s[0] / s[-1] if s[-1] > 0 else np.inf
    if cond > _MAX_CONDITION:
        worst = np.argsort(np.abs(vt[-1]))[::-1][:4]
        raise LocalizationError(
            f"The frames cannot determine {', '.join(fitted)} (condition number {cond:.1e} > {_MAX_CONDITION:.0e}); "
            f"worst-determined: {', '.join(names[i] for i in worst)}. Record frames with more varied magnet "
            "poses, or fit fewer quantities."
        )
    std = np.sqrt(np.sum((vt / s[:, None]) ** 2, axis=0)) / norms
    limit = np.array([_MAX_STD[n.split()[0]] for n in names])
    bad = np.flatnonzero(std > limit)
    if bad.size:
        worst = bad[np.argsort(std[bad] / limit[bad])[::-1][:4]]
        unit = {"offset": " noise units", "gain": "", "position": " mm", "moment": " (relative)"}
        detail = ", ".join(f"{names[i]} ±{std[i]:.3g}{unit[names[i].split()[0]]}" for i in worst)
        raise LocalizationError(
            f"The frames determine {bad.size} of the {len(names)} calibration parameters too poorly to fit "
            f"{', '.join(fitted)} (1σ: {detail}). Record frames with the magnet closer to those sensors or "
            "at more varied poses, or fit fewer quantities."
        )


def apply_calibration(
    layout: Layout, field, calibration: Calibration | None = None, background: Background | None = None
):
    """Corrected field ``(F, S, 3)`` T and the corrected layout.

    ``field = (raw − offset) / gain`` where ``offset`` is the background's field when one is given
    (it already contains the sensor offsets), else the calibration's offset.
    """
    field = np.asarray(field, float)
    offset = np.zeros((layout.n_sensors, 3))
    gain = np.ones((layout.n_sensors, 3))
    if calibration is not None:
        offset = calibration.offset
        gain = calibration.gain
        changes = {"positions": layout.positions + calibration.position_correction}
        if calibration.moment is not None:
            changes["moment"] = calibration.moment
        layout = layout.replace(**changes)
    if background is not None:
        offset = background.field
    return (field - offset) / gain, layout


def dump_calibration(cal: Calibration, path) -> None:
    """Write ``cal`` in the CAL.toml format of the module docstring."""
    lines = [
        'format = "magloc-calibration"',
        "version = 1",
        f"frames = {cal.frames}",
        f"fitted = {toml.format_value(list(cal.fitted))}",
        f"residual_rms = {toml.format_value(cal.residual_rms * 1e6)}  # uT",
    ]
    if cal.moment is not None:
        lines.append(f"moment = {toml.format_value(cal.moment)}  # A m^2")
    for k, sid in enumerate(cal.ids):
        lines += [
            "",
            "[[sensor]]",
            f"id = {int(sid)}",
            f"offset = {toml.format_value(np.round(cal.offset[k] * 1e6, 6))}  # uT",
            f"gain = {toml.format_value(np.round(cal.gain[k], 8))}",
            f"position_correction = {toml.format_value(np.round(cal.position_correction[k] * 1e3, 6))}  # mm",
        ]
    write_text_atomic(path, "\n".join(lines) + "\n")


def load_calibration(path, layout: Layout) -> Calibration:
    """Read a CAL.toml for ``layout`` (sensors absent from the file: no correction)."""
    doc = toml.load_versioned(path, "calibration")
    offset = sensor_vectors(path, doc, layout, "offset", default=0.0, scale=1e-6)
    gain = sensor_vectors(path, doc, layout, "gain", default=1.0)
    if np.any(gain <= 0):
        raise InputError(f"{path}: input gain must be positive; instead received {gain[gain <= 0].tolist()!r}.")
    corr = sensor_vectors(path, doc, layout, "position_correction", default=0.0, scale=1e-3)
    moment = doc.get("moment")
    if moment is not None and (isinstance(moment, bool) or not isinstance(moment, (int, float)) or moment <= 0):
        raise InputError(f"{path}: input moment must be a positive number (A m^2); instead received {moment!r}.")
    return Calibration(
        ids=layout.ids.copy(),
        offset=offset,
        gain=gain,
        position_correction=corr,
        moment=None if moment is None else float(moment),
        residual_rms=float(doc.get("residual_rms", np.nan)) * 1e-6,
        residual_rms_before=np.nan,
        frames=int(doc.get("frames", 0)),
        fitted=tuple(doc.get("fitted", ())),
    )
