"""Calibration against an external reference: the result, applying it, its file; the fit is in calfit.

Terms (``magloc calibrate --fit ...``; the measurement model is in :mod:`magloc.localize.calibration.terms`):

==============  =========================================================================
offset          per sensor, 3 (always fitted)
gain            per sensor, 3: ``A_s = diag(gain)``
affine          per sensor, 3×3 ``A_s``: misalignment, gains and cross-axis (replaces gain)
positions       per sensor, 3: position correction
moment          the magnet's moment
tilt            the magnetic axis's tilt from the tracked axis, 2
tool            the tracked point's offset from the magnet centre: along the axis (1), and across
                it (2 more) when the truth gives the tool's orientation (qw,qx,qy,qz columns)
registration    rigid transform array → reference frame, 6
background      a uniform field per frame and sensor group (the layout's ``group`` key), 3 each
==============  =========================================================================

Calibration file (``CAL.toml``)::

    format = "magloc-calibration"
    version = 1
    frames = 324
    fitted = ["offset", "affine", "moment", "registration", "tool", "background"]
    residual_rms = 0.101             # µT, after the fit
    moment = 6.52e-3                 # A·m², when fitted; ±moment_sigma
    moment_sigma = 1.1e-6
    [frame]                          # when registration, tool or tilt is fitted (x_ref = R x_array + t)
    rotation = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    rotation_sigma = 0.004           # deg, RMS over the three axes
    translation = [0.1, -0.2, -7.0]  # mm
    translation_sigma = [0.01, 0.01, 0.02]
    along = 7.7                      # mm, tracked point ahead of the magnet centre
    across = [0.0, 0.0]              # mm
    tilt = [0.6, -0.3]               # deg
    [[sensor]]
    id = 0
    offset = [1.2, -0.4, 3.0]        # µT (and offset_sigma)
    matrix = [1.01, 0.0, 0.0, 0.0, 0.99, 0.0, 0.0, 0.0, 1.0]   # row-major A_s (files with gain only: gain = [..])
    position_correction = [0.1, 0.0, -0.2]   # mm (and position_sigma)
    noise = [0.04, 0.04, 0.05]       # µT, estimated from the residual (when estimated)

:func:`apply_calibration` inverts the model: ``field = A_s⁻¹ (raw − offset)`` (with a background file,
its per-sensor field replaces the offsets), and returns the layout with corrected positions, moment
and noise. :meth:`Calibration.frame` maps a fitted pose to the reference frame.
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass, field

import numpy as np

from magloc import toml
from magloc.atomicio import write_text_atomic
from magloc.errors import InputError, LocalizationError
from magloc.layout import Layout
from magloc.localize.calibration.background import Background, sensor_vectors
from magloc.localize.calibration.reference import ToolFrame, mean_direction, tool_roll
from magloc.localize.calibration.terms import Known, estimate_noise, fit_terms
from magloc.localize.fit.acceptance import misfit_slope, typical_model_error
from magloc.localize.fit.unknowns import predict

__all__ = [
    "Calibration",
    "apply_calibration",
    "calibration_from_fit",
    "dump_calibration",
    "fit_calibration",
    "load_calibration",
    "user_frame",
]


@dataclass(frozen=True, eq=False)
class Calibration:
    """Fitted corrections in layout order (SI) and their 1σ uncertainties.

    Attributes
    ----------
    ids : ndarray, shape (S,)
    offset : ndarray, shape (S, 3)
        T.
    matrix : ndarray, shape (S, 3, 3)
        ``A_s`` (identity when neither gain nor affine was fitted).
    position_correction : ndarray, shape (S, 3)
        m.
    moment : float or None
        A·m² (None: keep the layout's).
    frame : ToolFrame
        Registration and tool (identity when not fitted).
    noise : ndarray, shape (S, 3) or None
        Estimated noise, T (None: keep the layout's).
    residual_rms, residual_rms_before : float
        T, after the fit and at the starting values.
    frames : int
    fitted : tuple of str
    sigma : dict
        1σ of the fitted values, same units and shapes as the attributes: keys ``offset``,
        ``matrix``, ``position_correction``, ``moment``, ``rotation`` (rad, RMS of the three axes),
        ``translation``, ``along``, ``across``, ``tilt``.
    background_rms : ndarray, shape (G,) or None
        RMS of the fitted per-frame background per sensor group, T.
    roll_spread : float or None
        With the truth's orientations: RMS of the tool's turn about its axis around its mean, rad (the
        tracked point's offset across the axis moves by that angle in frames ``solve`` cannot tell apart).
    model_error : float
        The relative model error the calibrated frames still show at their known poses, beyond the
        noise (:func:`magloc.localize.fit.acceptance.typical_model_error`); the acceptance test allows for it.
    """

    ids: np.ndarray
    offset: np.ndarray
    matrix: np.ndarray
    position_correction: np.ndarray
    moment: float | None
    frame: ToolFrame = field(default_factory=ToolFrame)
    noise: np.ndarray | None = None
    residual_rms: float = np.nan
    residual_rms_before: float = np.nan
    frames: int = 0
    fitted: tuple = ()
    sigma: dict = field(default_factory=dict)
    background_rms: np.ndarray | None = None
    roll_spread: float | None = None
    model_error: float = 0.0

    @property
    def gain(self) -> np.ndarray:
        """(S, 3) the diagonal of ``matrix``."""
        return np.einsum("sii->si", self.matrix)

    @property
    def has_frame(self) -> bool:
        """A registration or tool geometry was fitted: poses can be given in the reference frame."""
        return any(t in self.fitted for t in ("registration", "tool", "tilt"))


def calibration_from_fit(res, layout: Layout, before: float) -> Calibration:
    """Package a :class:`magloc.localize.calibration.terms.FitResult` (with its covariance) as a Calibration."""
    st, plan = res.state, res.plan
    S = layout.n_sensors
    sig = {}
    if res.variance is not None:
        std = np.sqrt(np.clip(res.variance, 0, None))
        blk = lambda t: std[plan.blocks[t][0] : plan.blocks[t][1]]  # noqa: E731
        if "offset" in plan.blocks:
            sig["offset"] = blk("offset").reshape(S, 3) * res.sigma
        if "gain" in plan.blocks:
            sig["matrix"] = np.einsum("si,ij->sij", blk("gain").reshape(S, 3), np.eye(3))
        if "affine" in plan.blocks:
            sig["matrix"] = blk("affine").reshape(S, 3, 3)
        if "positions" in plan.blocks:
            sig["position_correction"] = blk("positions").reshape(S, 3) * 1e-3
        if "moment" in plan.blocks:
            sig["moment"] = float(blk("moment")[0]) * st.moment  # d m = m dx
        if "tilt" in plan.blocks:
            sig["tilt"] = blk("tilt") * 1e-3
        if "tool" in plan.blocks:
            t = blk("tool") * 1e-3
            sig["along"] = float(t[0])
            if t.size == 3:
                sig["across"] = t[1:]
        if "registration" in plan.blocks:
            r = blk("registration")
            sig["rotation"] = float(np.sqrt(np.mean((r[:3] * 1e-3) ** 2)))
            sig["translation"] = r[3:] * 1e-3
    r = res.residual[res.valid]
    bg_rms = None
    if "background" in plan.blocks:
        bg_rms = np.sqrt((st.background**2).mean(axis=(0, 2)))
    return Calibration(
        ids=layout.ids.copy(),
        offset=st.offset,
        matrix=st.matrix,
        position_correction=st.position_correction,
        moment=st.moment if "moment" in plan.blocks else None,
        frame=st.frame,
        noise=res.sigma if res.noise_estimated else None,
        residual_rms=float(np.sqrt(np.mean(r**2))),
        residual_rms_before=before,
        frames=int(res.residual.shape[0]),
        fitted=plan.terms,
        sigma=sig,
        background_rms=bg_rms,
    )


def fit_calibration(
    layout: Layout,
    field,
    position,
    axis,
    *,
    terms=None,
    fit_gain: bool = False,
    fit_moment: bool = False,
    fit_position: bool = False,
    quaternion=None,
    valid=None,
    estimate_noise_from_residual: bool = False,
    start=None,
    log=None,
) -> Calibration:
    """Fit a calibration from frames with known poses.

    Parameters
    ----------
    layout : Layout
    field : ndarray, shape (F, S, 3)
        Raw readings, T, sensor axes, layout order.
    position, axis : ndarray, shape (F, 3)
        The reference's tracked point (m) and axis; without registration or tool terms these are the
        magnet's centre and axis in the array frame.
    terms : sequence of str, optional
        Terms of :data:`magloc.localize.calibration.terms.TERMS`; default from the ``fit_*`` flags (offsets always).
    quaternion : ndarray, shape (F, 4), optional
        The tool's orientation (w, x, y, z), for the across-axis tool offset.
    estimate_noise_from_residual : bool
        Refit with each sensor's noise estimated from the first fit's residual (honest weights and σ).
    start : (ToolFrame, ndarray), optional
        The base frame and parameter vector to start from (``--fit auto`` has them from the
        cross-validation); default: :func:`magloc.localize.calibration.start.initial_frame` and offsets from the data.

    Raises
    ------
    LocalizationError
        The frames cannot determine the requested terms (fewer equations than unknowns, a rank-deficient
        or ill-conditioned problem, or a parameter with a too large uncertainty); the message names them.
    """
    if terms is None:
        terms = ("offset",) + ("gain",) * fit_gain + ("moment",) * fit_moment + ("positions",) * fit_position
    field = np.asarray(field, float)
    F = field.shape[0]
    known = Known(np.asarray(position, float).reshape(F, 3), _unit(np.asarray(axis, float).reshape(F, 3)), quaternion)
    if not known.present.any():
        raise InputError("Input truth must give the magnet's pose in at least one frame; every row is empty.")
    reference = mean_direction(known.axis[known.present])
    base = None if any(t in terms for t in ("registration", "tool")) else ToolFrame(reference_axis=reference)
    x_start = None
    if start is not None:
        base, x_start = start
    fit = functools.partial(fit_terms, layout, field, known, terms, valid=valid, log=log)
    res = fit(base=base, x_start=x_start, covariance=not estimate_noise_from_residual)
    if estimate_noise_from_residual:
        sigma = estimate_noise(res.residual, res.valid, res.plan)
        # the first fit's frame becomes the base (its increments restart at zero in _rescale_offsets)
        res = fit(base=res.state.frame, sigma=sigma, x_start=_rescale_offsets(res, sigma), covariance=True)
        res = res.with_noise_estimated()
    check_uncertainty(res)
    cal = settle_roll(calibration_from_fit(res, layout, res.residual_before), known)
    return dataclasses.replace(cal, model_error=fitted_model_error(res, layout, known))


def fitted_model_error(res, layout: Layout, known: Known) -> float:
    """The relative model error a fit's residuals show at the known poses, beyond the weights' noise
    (:func:`magloc.localize.fit.acceptance.typical_model_error` of each frame's :func:`misfit_slope`)."""
    st = res.state
    c, u = known.to_array(st.frame)
    B = predict(
        layout.positions + st.position_correction,
        layout.rotations,
        c,
        u,
        np.full(len(c), st.moment),
        magnet=layout.magnet,
    )
    B = np.einsum("sij,fsj->fsi", st.matrix, B)
    w2 = np.where(res.valid, 1.0 / res.sigma**2, 0.0)
    r2 = np.where(res.valid, res.residual, 0.0) ** 2 * w2
    return min(typical_model_error(*misfit_slope(r2, B**2 * w2, res.valid)), 0.99)


def settle_roll(cal: Calibration, known: Known) -> Calibration:
    """With the truth's tool orientations: the tool's mean turn about its axis from the swing frame
    (:func:`magloc.localize.calibration.reference.tool_roll`, a circular mean) becomes the frame's ``roll`` (the cross
    frame ``solve`` reports the tracked point in), and its RMS spread ``roll_spread``."""
    f = cal.frame
    if known.quaternion is None or f.reference_axis is None:
        return cal
    on = known.present
    psi = tool_roll(known.axis[on], known.quaternion[on], f.reference_axis)
    m = np.mean(np.exp(1j * psi))
    mean = float(np.angle(m))
    spread = float(np.sqrt(np.mean(np.angle(np.exp(1j * (psi - mean))) ** 2)))
    return dataclasses.replace(cal, frame=dataclasses.replace(f, roll=mean), roll_spread=spread)


def _rescale_offsets(res, sigma):
    """The first fit's vector with its offsets (stored in units of the old noise) in units of ``sigma``."""
    x = res.x.copy()
    if "offset" in res.plan.blocks:
        a, b, _ = res.plan.blocks["offset"]
        x[a:b] = (x[a:b].reshape(-1, 3) * res.sigma / sigma).ravel()
    # the registration and tool start over from the first fit's values, held in the new base frame
    for t in ("registration", "tool", "tilt"):
        if t in res.plan.blocks:
            a, b, _ = res.plan.blocks[t]
            x[a:b] = 0.0
    return x


def _unit(a):
    """Unit axes (F, 3); rows of NaN (frames without the magnet) stay NaN."""
    n = np.linalg.norm(a, axis=1, keepdims=True)
    absent = np.isnan(a).all(axis=1, keepdims=True)
    if np.any(~absent & (~np.isfinite(n) | (n < 1e-12))):
        raise InputError("Input truth axis must be finite and non-zero in every frame with the magnet.")
    return a / np.where(absent, 1.0, n)


# Largest acceptable 1σ per parameter kind, in the fit's scaled units (offset in noise units, gain and
# matrix absolute, positions/tool/translation in mm, moment relative, angles in mrad, background µT).
_MAX_STD = {
    "offset": 5.0,
    "gain": 0.05,
    "affine": 0.05,
    "positions": 1.0,
    "moment": 0.05,
    "tilt": 20.0,
    "tool": 5.0,
    "registration": 20.0,
    "background": 5.0,
}


def check_uncertainty(res) -> None:
    """Refuse a fit whose parameters are too poorly determined, naming the worst ones."""
    if res.variance is None:
        return
    std = np.sqrt(np.clip(res.variance, 0, None))
    kinds = [n.split()[0] for n in res.names]
    limit = np.array([_MAX_STD[k] for k in kinds])
    bad = np.flatnonzero(std > limit)
    if bad.size:
        worst = bad[np.argsort(std[bad] / limit[bad])[::-1][:4]]
        detail = ", ".join(f"{res.names[i]} ±{std[i]:.3g}" for i in worst)
        raise LocalizationError(
            f"The frames determine {bad.size} of the {len(res.names)} calibration parameters too poorly to fit "
            f"{', '.join(res.plan.terms)} (1σ in fit units: {detail}). Record frames with the magnet closer to "
            "those sensors or at more varied poses, or fit fewer terms."
        )


def apply_calibration(
    layout: Layout, field, calibration: Calibration | None = None, background: Background | None = None
):
    """Corrected field ``(F, S, 3)`` T and the corrected layout.

    ``field = A_s⁻¹ (raw − offset)`` where ``offset`` is the background's field when one is given
    (it already contains the sensor offsets), else the calibration's offset.
    """
    field = np.asarray(field, float)
    offset = np.zeros((layout.n_sensors, 3))
    inv = None
    if calibration is not None:
        offset = calibration.offset
        if not np.allclose(calibration.matrix, np.eye(3)):
            inv = np.linalg.inv(calibration.matrix)
        changes = {"positions": layout.positions + calibration.position_correction}
        if calibration.moment is not None:
            changes["moment"] = calibration.moment
        changes["model_error"] = max(layout.model_error, calibration.model_error)
        if calibration.noise is not None:
            # One σ per sensor, the RMS over its axes: the layout could hold one per axis, but weighting
            # each axis by its own residual estimate did worse in test_calibration_terms (1.30 × the
            # bound against 1.2), the per-axis estimates absorbing model error.
            changes["noise"] = np.sqrt(np.mean(calibration.noise**2, axis=1))
        layout = layout.replace(**changes)
    if background is not None:
        offset = background.field
    out = field - offset
    return (out if inv is None else np.einsum("sij,fsj->fsi", inv, out)), layout


def user_frame(solution, cal: Calibration | None, frame: str | None = None, point: str | None = None):
    """The poses of ``solution`` in the frame the user asked for: the one transform step of solve, run, replay.

    ``frame`` ``"reference"`` (default with a fitted registration or tool) applies the registration,
    ``"array"`` keeps the array frame; ``point`` ``"tracked"`` (default likewise) reports the tracked
    point and axis, ``"magnet"`` the magnet's centre and magnetic axis. Returns the solution with
    position and axis replaced (uncertainties are rotation invariant) and a description for headers
    (``solution=None``: the description only).
    """
    has = cal is not None and cal.has_frame
    frame = frame or ("reference" if has else "array")
    point = point or ("tracked" if has else "magnet")
    desc = f"{frame} frame, {'tracked point and axis' if point == 'tracked' else 'magnet centre and axis'}"
    if solution is None or not has or (frame, point) == ("array", "magnet"):
        return solution, desc
    f = cal.frame
    if frame == "array":  # the tool geometry only, its swing reference turned into the array frame
        ref = None if f.reference_axis is None else f.reference_axis @ f.rotation
        f = dataclasses.replace(f, rotation=np.eye(3), translation=np.zeros(3), reference_axis=ref)
    if point == "magnet":
        f = ToolFrame(rotation=f.rotation, translation=f.translation)
    with np.errstate(invalid="ignore"):
        pos, axis = f.to_reference(solution.position, solution.axis)
    return dataclasses.replace(solution, position=pos, axis=axis), desc


# ----------------------------------------------------------------------------------------------
# the file


def _fmt(v, digits=8):
    return toml.format_value(np.round(np.asarray(v, float), digits))


def dump_calibration(cal: Calibration, path) -> None:
    """Write ``cal`` in the CAL.toml format of the module docstring (atomically)."""
    sig = cal.sigma
    lines = [
        'format = "magloc-calibration"',
        "version = 1",
        f"frames = {cal.frames}",
        f"fitted = {toml.format_value(list(cal.fitted))}",
        f"residual_rms = {toml.format_value(cal.residual_rms * 1e6)}  # uT",
        f"model_error = {toml.format_value(round(cal.model_error, 6))}  # relative, beyond the noise",
    ]
    if cal.moment is not None:
        lines.append(f"moment = {toml.format_value(cal.moment)}  # A m^2")
        if "moment" in sig:
            lines.append(f"moment_sigma = {toml.format_value(sig['moment'])}  # A m^2, 1 sigma")
    if cal.background_rms is not None:
        lines.append(f"background_rms = {_fmt(cal.background_rms * 1e6, 5)}  # uT per sensor group, fitted per frame")
    if cal.has_frame:
        f = cal.frame
        lines += ["", "[frame]", f"rotation = {toml.format_value([list(np.round(r, 12)) for r in f.rotation])}"]
        lines.append(f"translation = {_fmt(f.translation * 1e3, 6)}  # mm")
        lines += [
            f"along = {toml.format_value(round(f.along * 1e3, 6))}  # mm",
            f"across = {_fmt(f.across * 1e3, 6)}  # mm",
        ]
        lines.append(f"tilt = {_fmt(np.degrees(f.tilt), 6)}  # deg")
        if f.reference_axis is not None:  # the across offset's frame: the swing from this axis, turned by roll
            lines.append(f"reference_axis = {_fmt(f.reference_axis, 9)}  # the tool's mean direction")
            lines.append(f"roll = {toml.format_value(round(float(np.degrees(f.roll)), 6))}  # deg")
        if cal.roll_spread is not None:
            lines.append(f"roll_spread = {toml.format_value(round(float(np.degrees(cal.roll_spread)), 6))}  # deg RMS")
        for key, scale, unit in (
            ("rotation", np.degrees(1), "deg"),
            ("translation", 1e3, "mm"),
            ("along", 1e3, "mm"),
            ("across", 1e3, "mm"),
            ("tilt", np.degrees(1), "deg"),
        ):
            if key in sig:
                lines.append(f"{key}_sigma = {_fmt(np.asarray(sig[key]) * scale, 6)}  # {unit}, 1 sigma")
    for k, sid in enumerate(cal.ids):
        lines += toml.sensor_table(
            sid,
            f"offset = {_fmt(cal.offset[k] * 1e6, 6)}  # uT",
            f"matrix = {_fmt(cal.matrix[k].ravel(), 8)}",
            f"position_correction = {_fmt(cal.position_correction[k] * 1e3, 6)}  # mm",
        )
        for key, scale, unit in (("offset", 1e6, "uT"), ("position_correction", 1e3, "mm")):
            if key in sig:
                lines.append(f"{key}_sigma = {_fmt(sig[key][k] * scale, 6)}  # {unit}")
        if "matrix" in sig:
            lines.append(f"matrix_sigma = {_fmt(sig['matrix'][k].ravel(), 8)}")
        if cal.noise is not None:
            lines.append(f"noise = {_fmt(cal.noise[k] * 1e6, 6)}  # uT, estimated")
    write_text_atomic(path, "\n".join(lines) + "\n")


def _number(path, doc, key, positive=False):
    v = doc.get(key)
    if v is None:
        return None
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v) or (positive and v <= 0):
        raise InputError(
            f"{path}: input {key} must be a {'positive ' if positive else ''}number; instead received {v!r}."
        )
    return float(v)


def _array(path, doc, key, shape, default):
    v = doc.get(key)
    if v is None:
        return np.asarray(default, float)
    try:
        a = np.asarray(v, dtype=float)
    except (TypeError, ValueError):
        a = None
    if a is None or a.shape != shape or not np.all(np.isfinite(a)):
        raise InputError(f"{path}: input frame.{key} must be an array of shape {shape}; instead received {v!r}.")
    return a


def _load_frame(path, doc):
    tab = doc.get("frame")
    if tab is None:
        return ToolFrame()
    if not isinstance(tab, dict):
        raise InputError(f"{path}: input [frame] must be a table; instead received {tab!r}.")
    R = _array(path, tab, "rotation", (3, 3), np.eye(3))
    if not np.allclose(R @ R.T, np.eye(3), atol=1e-6) or np.linalg.det(R) < 0:
        raise InputError(
            f"{path}: input frame.rotation must be a proper rotation matrix; instead received {R.tolist()!r}."
        )
    return ToolFrame(
        rotation=R,
        translation=_array(path, tab, "translation", (3,), np.zeros(3)) * 1e-3,
        along=(_number(path, tab, "along") or 0.0) * 1e-3,
        across=_array(path, tab, "across", (2,), np.zeros(2)) * 1e-3,
        tilt=np.radians(_array(path, tab, "tilt", (2,), np.zeros(2))),
        reference_axis=_reference_axis(path, tab),
        roll=np.radians(_number(path, tab, "roll") or 0.0),
    )


def _reference_axis(path, tab):
    """``[frame] reference_axis`` (a unit vector), or None in files written before it (tangent basis)."""
    if "reference_axis" not in tab:
        return None
    r = _array(path, tab, "reference_axis", (3,), np.zeros(3))
    if abs(np.linalg.norm(r) - 1) > 1e-3:
        raise InputError(f"{path}: input frame.reference_axis must be a unit vector; instead received {r.tolist()!r}.")
    return r / np.linalg.norm(r)


def load_calibration(path, layout: Layout) -> Calibration:
    """Read a CAL.toml for ``layout`` (sensors absent from the file: no correction)."""
    doc = toml.load_versioned(path, "calibration")
    offset = sensor_vectors(path, doc, layout, "offset", default=0.0, scale=1e-6)
    has_matrix = any("matrix" in s for s in doc.get("sensor", []) if isinstance(s, dict))
    if has_matrix:
        matrix = sensor_vectors(path, doc, layout, "matrix", default=np.eye(3).ravel(), size=9).reshape(-1, 3, 3)
        if np.any(np.linalg.det(matrix) <= 0):
            raise InputError(f"{path}: input sensor matrix must have a positive determinant.")
    else:
        gain = sensor_vectors(path, doc, layout, "gain", default=1.0)
        if np.any(gain <= 0):
            raise InputError(f"{path}: input gain must be positive; instead received {gain[gain <= 0].tolist()!r}.")
        matrix = np.einsum("si,ij->sij", gain, np.eye(3))
    corr = sensor_vectors(path, doc, layout, "position_correction", default=0.0, scale=1e-3)
    has_noise = any("noise" in s for s in doc.get("sensor", []) if isinstance(s, dict))
    noise = sensor_vectors(path, doc, layout, "noise", scale=1e-6) if has_noise else None
    if noise is not None and np.any(noise <= 0):
        raise InputError(f"{path}: input sensor noise must be positive.")
    moment = _number(path, doc, "moment", positive=True)
    return Calibration(
        ids=layout.ids.copy(),
        offset=offset,
        matrix=matrix,
        position_correction=corr,
        moment=moment,
        frame=_load_frame(path, doc),
        noise=noise,
        residual_rms=float(doc.get("residual_rms", np.nan)) * 1e-6,
        frames=int(doc.get("frames", 0)),
        fitted=tuple(doc.get("fitted", ())),
        model_error=_model_error(path, doc),
    )


def _model_error(path, doc) -> float:
    """``model_error`` (a fraction in [0, 1); 0 in files written before it)."""
    v = _number(path, doc, "model_error")
    if v is None:
        return 0.0
    if not 0 <= v < 1:
        raise InputError(f"{path}: input model_error must be a fraction in [0, 1); instead received {v!r}.")
    return v
