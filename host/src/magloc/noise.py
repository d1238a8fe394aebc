"""MLX90393 measurement noise by setting: the one table the layouts, simulator, emulator and studies use.

Source: MLX90393 datasheet Rev003 (Sep 2017), page 13, Figures 2 and 3: the RMS noise of one reading
of the X/Y channel (Figure 2) and of the Z channel (Figure 3) against the conversion time, one point
per OSR/DIG_FILT setting. The figures are plots, not a table: the values below were **read off the
plots** (in mGauss, 1 mG = 0.1 µT), so each carries a reading error of roughly ±10 %::

    XY, OSR 0:  DIG_FILT 0: 51   2: 30   4: 16   5: 11.5   6: 8   7: 6     mG RMS
    Z,  OSR 0:  DIG_FILT 2: 46   7: 9                                      mG RMS

What is interpolated, extrapolated or assumed (and so UNVERIFIED until measured on hardware):

- The figures plot noise against the conversion time, on which OSR 1-3 fall on the same curve as
  OSR 0. So the noise is a function of the per-axis conversion time alone,
  ``T_CONVM = (2 + 2**DIG_FILT) · 2**OSR · 64 µs`` (datasheet Rev003, Table 7), here in units of 64 µs,
  ``n = (2 + 2**DIG_FILT) · 2**OSR`` (3 .. 1040).
- Between the points read (n = 3, 6, 18, 34, 66, 130) the curve is interpolated linearly in
  log(noise) against log(n): DIG_FILT 1 and 3 at OSR 0, and every OSR 1-3 setting up to n = 130.
- Beyond n = 130 (OSR 1-3 at the larger DIG_FILT) no value was read; the curve is extended as white
  noise, RMS ∝ 1/√n, close to the slope of the last read points (−0.55 from DIG_FILT 5 to 6, −0.42
  from 6 to 7 in log-log). This is an extrapolation.
- Z: only DIG_FILT 2 and 7 were read; at the other points Z is taken as 1.5 × XY, the ratio of those
  two readings (46/30 and 9/6).
- The plots do not state the gain. The noise is taken as a field noise (µT) independent of GAIN_SEL
  and RES. What changes with them is the LSB, whose rounding adds LSB²/12 per reading
  (:func:`average_noise`); at GAIN_SEL 7 / RES 0 (0.150 µT/LSB) that is 0.04 µT, negligible against
  the figures, but at coarse LSBs it dominates.
- The chip refuses OSR/DIG_FILT (0, 0), (0, 1) and (1, 0); the figure still shows the OSR 0 / DIG_FILT 0
  point, so :func:`chip_noise` answers for every setting and leaves refusing to the configuration.

Everything is in SI (T) and per axis ``(x, y, z)``.
"""

from __future__ import annotations

import numpy as np

from magloc.validate import integer

__all__ = [
    "FIGURE_SOURCE",
    "XY_OSR0_MG",
    "Z_OSR0_MG",
    "Z_OVER_XY",
    "average_noise",
    "chip_noise",
    "conversion_units",
    "filtered_noise",
    "noise_table",
]

FIGURE_SOURCE = "MLX90393 datasheet Rev003, Figures 2 and 3 (read off the plots)"

# Read off the plots (mG RMS), keyed by DIG_FILT at OSR 0.
XY_OSR0_MG = {0: 51.0, 2: 30.0, 4: 16.0, 5: 11.5, 6: 8.0, 7: 6.0}  # Figure 2
Z_OSR0_MG = {2: 46.0, 7: 9.0}  # Figure 3
Z_OVER_XY = 1.5  # Z where Figure 3 was not read: the ratio of its two readings to Figure 2's

_MG = 1e-7  # T per mGauss


def conversion_units(osr: int, dig_filt: int) -> int:
    """Per-axis conversion time in units of 64 µs: ``(2 + 2**dig_filt) · 2**osr`` (datasheet Rev003, Table 7)."""
    osr = integer("osr", osr, 0, 3)
    dig_filt = integer("dig_filt", dig_filt, 0, 7)
    return (2 + 2**dig_filt) * 2**osr


def _curve(points_mg: dict[int, float], n: float) -> float:
    """Log-log interpolation of the OSR 0 points (keyed by DIG_FILT) at ``n`` units; 1/√n beyond the last."""
    xs = np.log([2 + 2**d for d in sorted(points_mg)])
    ys = np.log([points_mg[d] for d in sorted(points_mg)])
    ln = np.log(n)
    if ln > xs[-1]:
        return float(np.exp(ys[-1] - 0.5 * (ln - xs[-1])))
    return float(np.exp(np.interp(ln, xs, ys)))


def _z_points() -> dict[int, float]:
    return {d: Z_OSR0_MG.get(d, Z_OVER_XY * v) for d, v in XY_OSR0_MG.items()}


def chip_noise(osr: int, dig_filt: int) -> np.ndarray:
    """RMS noise ``(x, y, z)`` in T of one raw reading at an OSR/DIG_FILT setting; shape (3,).

    From MLX90393 datasheet Rev003, Figures 2 and 3, read off the plots and interpolated as the
    module docstring says. Quantization is not included (see :func:`average_noise`).

    >>> (chip_noise(0, 2) * 1e6).round(2).tolist()
    [3.0, 3.0, 4.6]
    """
    n = conversion_units(osr, dig_filt)
    xy = _curve(XY_OSR0_MG, n) * _MG
    return np.array([xy, xy, _curve(_z_points(), n) * _MG])


def noise_table() -> np.ndarray:
    """:func:`chip_noise` for every setting: shape (4, 8, 3) indexed [OSR, DIG_FILT, axis], T RMS."""
    return np.array([[chip_noise(o, d) for d in range(8)] for o in range(4)])


def average_noise(sigma, lsb, window: int = 1) -> np.ndarray:
    """RMS error of one firmware-filtered reading, from the per-reading noise and the LSB.

    The firmware averages the last ``window`` = W decoded counts and rounds the mean to a count
    (protocol/SPEC.md §3.2.2, ``(sum + W // 2) // W``). Each reading's rounding is treated as uniform
    and independent (LSB²/12), which holds when the noise is about one LSB or more (at 0.8 LSB it is
    about 4 % low); rounding the mean adds (W² − 1)/(12 W²) LSB² (its bias, under 1/(2W²) LSB with
    the half-up rule, is left out)::

        σ_W² = (σ² + LSB²/12) / W + LSB² (W² − 1) / (12 W²)

    Parameters
    ----------
    sigma : array_like, shape (..., 3) or broadcastable
        RMS noise of one reading (before rounding), any unit.
    lsb : array_like, broadcastable to ``sigma``
        Size of one count, same unit (0 leaves quantization out).
    window : int 1..64
        Moving-average window W (``[array] filter``); 1 = unfiltered.

    Returns
    -------
    ndarray
        RMS noise of one filtered reading, same unit and broadcast shape.
    """
    window = integer("window", window, 1, 64)
    s = np.asarray(sigma, dtype=float)
    q = np.asarray(lsb, dtype=float)
    var = (s**2 + q**2 / 12.0) / window + q**2 * (window**2 - 1) / (12.0 * window**2)
    return np.sqrt(var)


def filtered_noise(osr: int, dig_filt: int, window: int = 1, lsb=0.0) -> np.ndarray:
    """RMS noise ``(x, y, z)`` in T of one reading after the firmware's moving average; shape (3,).

    :func:`chip_noise` (MLX90393 datasheet Rev003, Figures 2 and 3) through :func:`average_noise`.

    Parameters
    ----------
    osr, dig_filt : int
        OSR 0..3, DIG_FILT 0..7.
    window : int
        The firmware moving-average window (``[array] filter``), 1..64.
    lsb : float or array_like, shape (3,)
        T per count for (x, y, z) (GAIN_SEL and RES, see :func:`magloc.sim.sensor.sensitivity_ut`);
        0 leaves quantization out.

    >>> (filtered_noise(0, 2, 4) * 1e6).round(2).tolist()
    [1.5, 1.5, 2.3]
    """
    return average_noise(chip_noise(osr, dig_filt), np.broadcast_to(np.asarray(lsb, float), (3,)), window)
