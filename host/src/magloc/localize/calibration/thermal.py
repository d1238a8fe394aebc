"""Thermal drift of the sensor offsets: fitted from a no-magnet warm-up, removed from later frames.

The MLX90393's output at 0 mT moves with its temperature by up to ±1000 LSB over −20…85 °C (docs/hardware.md
§17); each chip differently, so a uniform background fitted per frame cannot absorb it. A warm-up recorded
without the magnet, with each sensor's temperature (TEMP frames, protocol/SPEC.md §3.5), gives per sensor and
axis the field as a function of temperature. Only the change from a reference temperature ``t_ref`` is kept:

    drift_sa(T) = Σ_k c_sak (T − t_ref)^k,   k = 1 … degree   (so drift(t_ref) = 0)

The constant part (the Earth's field, the offsets at ``t_ref``) is fitted but not stored: that is the
background's (``magloc calibrate background`` at ``t_ref``, or a calibration's offsets). Corrected field =
field(T) − drift(T), before the background or calibration, both of which then hold for ``t_ref``. Outside the
fitted span the drift is held at its value at the span's end (a polynomial extrapolated grows without bound);
:meth:`ThermalDrift.outside` counts those readings so that a caller can warn.

The sensitivity drift (±3 % over the range) is not modelled: over a 10 °C warm-up it is at most 0.5 % and
changes the position error by nothing measurable (benchmarks/temperature.py).

Thermal file (``THERMAL.toml``, written by ``magloc calibrate thermal``)::

    format = "magloc-thermal"
    version = 1
    frames = 6000        # rows used (every sensor valid and with a temperature)
    degree = 2           # polynomial degree in (T - t_ref)
    t_ref = 25.0         # °C: the drift is 0 here
    t_min = 25.0         # °C: the span the fit is valid for (clamped outside)
    t_max = 35.0
    [[sensor]]
    id = 0
    x = [-0.1234, 0.0456]   # µT/°C, µT/°C²: c_1, c_2 of the X axis (likewise y, z)
    y = [...]
    z = [...]
    rms = [0.52, 0.51, 0.80]   # µT, residual of the fit per axis
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from magloc import toml
from magloc.atomicio import write_text_atomic
from magloc.errors import InputError
from magloc.layout import Layout

__all__ = [
    "MIN_FRAMES",
    "MIN_SPAN_C",
    "QUAD_SPAN_C",
    "ThermalDrift",
    "dump_thermal",
    "fit_thermal",
    "load_thermal",
]

# Below this span the drift is not determined: over 1 °C even the steepest chip in the datasheet's band
# ('lin', 1000 LSB over 60 °C) moves by 2.5 µT, about the noise of one unfiltered reading, and the chip
# resolves the temperature to 1/45.2 °C only.
MIN_SPAN_C = 2.0
# From this span on a quadratic is fitted: the datasheet's curvature ("the highest gradient at 85 °C") shows
# over several degrees; over less a quadratic term mostly fits the noise and makes the clamped ends worse.
QUAD_SPAN_C = 5.0
# Rows with every sensor valid and a temperature, at least; and distinct temperature readings per sensor
# (TEMP frames come every `temp_every` cycles: a polynomial needs many more points than coefficients).
MIN_FRAMES = 50
MIN_TEMPERATURES = 8
# A residual RMS this many times the layout's noise means the field changed in a way the temperature does not
# explain (a magnet moving near the array): the same factor as the background's moving check.
MOVING_FACTOR = 5.0


@dataclass(frozen=True, eq=False)
class ThermalDrift:
    """Per-sensor offset drift polynomials, SI inside.

    Attributes
    ----------
    ids : ndarray, shape (S,)
        Sensor ids, in layout order.
    coef : ndarray, shape (S, 3, degree)
        T/°C^k: ``coef[s, a, k-1]`` multiplies ``(T - t_ref)**k`` for axis ``a`` of sensor ``s``.
    t_ref : float
        °C, the temperature at which the drift is 0.
    t_min, t_max : float
        °C, the span of the fitted temperatures; the drift is held at its ends outside.
    residual_rms : ndarray, shape (S, 3)
        T, RMS of the fit's residual per sensor and axis.
    frames : int
        Rows fitted.
    """

    ids: np.ndarray
    coef: np.ndarray
    t_ref: float
    t_min: float
    t_max: float
    residual_rms: np.ndarray
    frames: int

    @property
    def degree(self) -> int:
        return int(self.coef.shape[2])

    def drift(self, temperature) -> np.ndarray:
        """(..., S, 3) drift in T at ``temperature`` (..., S) °C, clamped to [t_min, t_max]; 0 where NaN."""
        t = np.asarray(temperature, float)
        known = np.isfinite(t)
        x = np.clip(np.where(known, t, self.t_ref), self.t_min, self.t_max) - self.t_ref
        x = np.where(known, x, 0.0)
        powers = x[..., None] ** np.arange(1, self.degree + 1)  # (..., S, K)
        return np.einsum("sak,...sk->...sa", self.coef, powers)

    def correct(self, field, temperature) -> np.ndarray:
        """``field`` (F, S, 3) T minus the drift at ``temperature`` (F, S) °C (or (S,) for every frame).

        A sensor without a temperature (NaN: before its first TEMP frame) is left as it is, that is, taken
        to be at ``t_ref``; :meth:`outside` counts those and the clamped readings.
        """
        field = np.asarray(field, float)
        return field - self.drift(np.broadcast_to(np.asarray(temperature, float), field.shape[:-1]))

    def outside(self, temperature) -> tuple[int, int]:
        """(readings without a temperature, readings outside [t_min, t_max]) of ``temperature`` (any shape, °C)."""
        t = np.asarray(temperature, float)
        known = np.isfinite(t)
        with np.errstate(invalid="ignore"):
            out = known & ((t < self.t_min) | (t > self.t_max))
        return int(np.count_nonzero(~known)), int(np.count_nonzero(out))


def fit_thermal(
    field,
    temperature,
    valid=None,
    *,
    ids,
    noise=None,
    t_ref: float | None = None,
    degree: int | None = None,
    source: str = "samples",
) -> ThermalDrift:
    """Fit each sensor's and axis's offset drift to a warm-up recorded without the magnet.

    Parameters
    ----------
    field : array, shape (F, S, 3)
        T, sensor axes.
    temperature : array, shape (F, S)
        °C, each sensor's temperature for that row (NaN: none yet; the row is skipped for that sensor).
    valid : array of bool, shape (F, S), optional
        False where a reading is missing.
    ids : array, shape (S,)
        Sensor ids (for messages and the result).
    noise : array, shape (S, 3) or (S,), optional
        T RMS of one reading (the layout's): a residual above :data:`MOVING_FACTOR` times it is refused as a
        field the temperature does not explain (a magnet moving near the array).
    t_ref : float, optional
        °C, where the drift is 0 (default: the median over sensors of each one's first temperature: the cold
        board at the start of the warm-up, when a background is usually recorded).
    degree : {1, 2}, optional
        Polynomial degree (default: 2 when the span is at least :data:`QUAD_SPAN_C`, else 1).
    source : str
        What the rows came from, for messages.

    Raises
    ------
    InputError
        Too few rows or temperatures, a span below :data:`MIN_SPAN_C`, a bad ``degree``, or a residual that
        shows a magnet (or anything else) changing the field during the recording. No file is written then.
    """
    field = np.asarray(field, float)
    temp = np.asarray(temperature, float)
    ids = np.asarray(ids)
    F, S = field.shape[:2]
    if temp.shape != (F, S):
        raise InputError(f"Input temperature must have shape {(F, S)}; instead received {temp.shape}.")
    ok = np.isfinite(field).all(axis=-1) & np.isfinite(temp)
    if valid is not None:
        ok &= np.asarray(valid, bool)
    rows = ok.all(axis=1)  # the same rows for every sensor: the span and the count mean one thing
    n = int(rows.sum())
    if n < MIN_FRAMES:
        raise InputError(
            f"{source}: {n} rows with every sensor valid and a temperature (of {F}); a thermal fit needs at least "
            f"{MIN_FRAMES}. Record a longer warm-up (a TEMP frame comes every temp_every cycles; the rows before "
            "the first have no temperature)."
        )
    t = temp[rows]
    y = field[rows]
    lo, hi = float(t.min()), float(t.max())
    span = np.ptp(t, axis=0)  # (S,) each sensor's own span
    narrow = np.flatnonzero(span < MIN_SPAN_C)
    if narrow.size:
        k = int(narrow[np.argmin(span[narrow])])
        raise InputError(
            f"{source}: the temperature spans only {span[k]:.2f} °C on sensor id {int(ids[k])} "
            f"({narrow.size} of {S} sensors below {MIN_SPAN_C:g} °C); a thermal fit needs at least {MIN_SPAN_C:g} °C: "
            "record while the board warms up (from cold power-on to its running temperature)."
        )
    distinct = np.array([np.unique(np.round(t[:, s], 2)).size for s in range(S)])
    if distinct.min() < MIN_TEMPERATURES:
        k = int(np.argmin(distinct))
        raise InputError(
            f"{source}: sensor id {int(ids[k])} has {distinct[k]} distinct temperature readings; a thermal fit "
            f"needs at least {MIN_TEMPERATURES} (TEMP frames every temp_every cycles: record longer, or flash "
            "a smaller temp_every)."
        )
    if degree is None:
        degree = 2 if span.min() >= QUAD_SPAN_C else 1
    if degree not in (1, 2):
        raise InputError(f"Input degree must be 1 or 2; instead received {degree!r}.")
    if t_ref is None:
        first = np.argmax(rows)
        t_ref = float(np.median(temp[first]))
    t_ref = float(t_ref)
    if not np.isfinite(t_ref):
        raise InputError(f"Input t_ref must be a finite temperature in °C; instead received {t_ref!r}.")
    # Scaled abscissa: (T - t_ref) / half the span keeps the design matrix well conditioned.
    scale = max(hi - lo, 1e-9) / 2
    coef = np.empty((S, 3, degree))
    rms = np.empty((S, 3))
    for s in range(S):
        x = (t[:, s] - t_ref) / scale
        A = x[:, None] ** np.arange(degree + 1)  # [1, x, x²]: the constant is the field at t_ref, not kept
        sol, *_ = np.linalg.lstsq(A, y[:, s, :], rcond=None)
        coef[s] = (sol[1:] / scale ** np.arange(1, degree + 1)[:, None]).T
        rms[s] = np.sqrt(np.mean((y[:, s, :] - A @ sol) ** 2, axis=0))
    if noise is not None:
        nz = np.asarray(noise, float)
        nz = np.broadcast_to(nz[:, None] if nz.ndim == 1 else nz, (S, 3))
        ratio = (rms / nz).max(axis=1)
        bad = np.flatnonzero(ratio > MOVING_FACTOR)
        if bad.size:
            w = int(bad[np.argmax(ratio[bad])])
            raise InputError(
                f"{source}: the field changed in a way the temperature does not explain: {bad.size} of {S} sensors "
                f"deviate from their drift by up to {rms[w].max() * 1e6:.1f} µT RMS ({ratio[w]:.0f}x the layout's "
                f"noise, sensor id {int(ids[w])}). Was a magnet near the array? A thermal warm-up is recorded "
                "without the magnet: take it away and record again (no file written)."
            )
    return ThermalDrift(ids=ids.copy(), coef=coef, t_ref=t_ref, t_min=lo, t_max=hi, residual_rms=rms, frames=n)


def dump_thermal(th: ThermalDrift, path) -> None:
    """Write ``th`` in the format of the module docstring (atomically: an old file stays until it is whole)."""
    lines = [
        'format = "magloc-thermal"',
        "version = 1",
        f"frames = {th.frames}",
        f"degree = {th.degree}",
        f"t_ref = {toml.format_value(round(th.t_ref, 6))}  # degC: the drift is 0 here",
        f"t_min = {toml.format_value(round(th.t_min, 6))}  # degC: the fitted span (clamped outside)",
        f"t_max = {toml.format_value(round(th.t_max, 6))}",
    ]
    unit = "  # uT/degC" + (", uT/degC^2" if th.degree == 2 else "")
    for k, sid in enumerate(th.ids):
        lines += toml.sensor_table(
            sid,
            *(
                f"{ax} = {toml.format_value([float(f'{v * 1e6:.9g}') for v in th.coef[k, a]])}{unit}"
                for a, ax in enumerate("xyz")
            ),
            f"rms = {toml.format_value(np.round(th.residual_rms[k] * 1e6, 4))}  # uT, the fit's residual",
        )
    write_text_atomic(path, "\n".join(lines) + "\n")


def _number(path, doc, key) -> float:
    v = doc.get(key)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v):
        raise InputError(f"{path}: input {key} must be a finite number (°C); instead received {v!r}.")
    return float(v)


def load_thermal(path, layout: Layout) -> ThermalDrift:
    """Read a thermal file; its sensors in the order of ``layout.ids`` (every one of them must be in it)."""
    from magloc.localize.calibration.background import sensor_vectors

    doc = toml.load_versioned(path, "thermal")
    degree = doc.get("degree")
    if degree not in (1, 2) or isinstance(degree, bool):
        raise InputError(f"{path}: input degree must be 1 or 2; instead received {degree!r}.")
    t_ref, t_min, t_max = (_number(path, doc, k) for k in ("t_ref", "t_min", "t_max"))
    if not t_min <= t_max:
        raise InputError(f"{path}: input t_min must not exceed t_max; instead received {t_min!r} > {t_max!r}.")
    coef = np.stack([sensor_vectors(path, doc, layout, ax, scale=1e-6, size=degree) for ax in "xyz"], axis=1)
    rms = sensor_vectors(path, doc, layout, "rms", default=0.0, scale=1e-6)
    return ThermalDrift(
        ids=layout.ids.copy(),
        coef=coef,
        t_ref=t_ref,
        t_min=t_min,
        t_max=t_max,
        residual_rms=rms,
        frames=int(doc.get("frames", 0)),
    )
