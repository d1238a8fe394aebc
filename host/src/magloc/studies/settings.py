"""`magloc study settings`: which MLX90393 OSR / DIG_FILT and filter window to choose, by rate and accuracy.

For each setting of a layout's board it computes

- the scan-cycle rate (:func:`magloc.device.timing.cycle_us`: bus time of the layout's sensors and
  mux channels plus the datasheet conversion time the firmware waits for);
- the noise of one filtered reading per axis (:func:`magloc.noise.filtered_noise`: MLX90393 datasheet
  Rev003, Figures 2 and 3, read off the plots, with the layout's GAIN_SEL / RES rounding, through the
  firmware's moving average over W cycles);
- the Cramér-Rao bound of the position (RMS, worst case over the magnet axis) at one point, with that
  noise on every sensor.

The moving average still gives a frame every cycle, but its noise is correlated over W cycles: only
``rate / W`` poses per second are independent, which is the rate the table compares.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from magloc.device.timing import cycle_us
from magloc.errors import InputError
from magloc.layout import Layout
from magloc.localize.fit.crlb import worst_case_crlb
from magloc.noise import filtered_noise
from magloc.sim.sensor import SensorConfig, sensitivity_ut

__all__ = ["SettingRow", "pareto", "recommend", "settings_markdown", "settings_table"]

MM = 1e-3


@dataclass(frozen=True)
class SettingRow:
    """One OSR / DIG_FILT / window setting. Rates in Hz, noise in µT RMS, bound in mm."""

    osr: int
    dig_filt: int
    window: int
    cycle_hz: float
    independent_hz: float  # cycle_hz / window
    noise_xy_ut: float
    noise_z_ut: float
    crb_mm: float


def n_channels(layout: Layout) -> int:
    """Mux channels the scan selects: distinct (mux, channel) pairs, or one per 4 sensors without wiring."""
    if layout.channel is None:
        return -(-layout.n_sensors // 4)
    mux = layout.mux or (None,) * layout.n_sensors
    return len(set(zip(mux, layout.channel, strict=True)))


def settings_table(layout: Layout, at, windows=(1, 2, 4, 8), *, n_axes: int = 64) -> list[SettingRow]:
    """Every OSR / DIG_FILT the chip accepts × ``windows``, for ``layout`` with the magnet at ``at`` (m, (3,)).

    GAIN_SEL, RES and the I2C clock come from the layout's ``[array]``; its ``noise`` is replaced by
    the datasheet noise of each setting.
    """
    at = np.asarray(at, float).reshape(3)
    mlx = layout.array["mlx"]
    freq = int(layout.array["i2c"]["freq"])
    lsb = sensitivity_ut(mlx["gain_sel"], mlx["res"]) * 1e-6
    ch = n_channels(layout)
    rows = []
    for osr in range(4):
        for df in range(8):
            try:
                SensorConfig(osr=osr, dig_filt=df)  # the chip refuses (0, 0), (0, 1), (1, 0)
            except InputError:
                continue
            hz = 1e6 / cycle_us(layout.n_sensors, ch, osr, df, freq=freq)
            for w in windows:
                sigma = filtered_noise(osr, df, w, lsb)
                pos, _, _ = worst_case_crlb(layout.replace(noise=sigma[None]), at, n_axes=n_axes)
                rows.append(SettingRow(osr, df, w, hz, hz / w, sigma[0] * 1e6, sigma[2] * 1e6, float(pos) / MM))
    return rows


def pareto(rows: list[SettingRow], step: float = 0.0) -> list[SettingRow]:
    """The rows no other row beats on both independent rate and bound, fastest first.

    ``step`` > 0 thins them: a row is kept only if its bound is at least that fraction below the
    bound of the row kept before it (0.1: each row at least 10 % better than the one above).
    """
    out = []
    for r in sorted(rows, key=lambda r: (-r.independent_hz, r.crb_mm)):
        if not out or r.crb_mm < out[-1].crb_mm * (1.0 - step):
            out.append(r)
    return out


def recommend(rows: list[SettingRow], min_hz) -> list[tuple[float, SettingRow]]:
    """For each required independent rate (Hz), the row with the lowest bound that reaches it."""
    out = []
    for hz in min_hz:
        ok = [r for r in rows if r.independent_hz >= hz]
        if ok:
            out.append((hz, min(ok, key=lambda r: r.crb_mm)))
    return out


def _row_md(r: SettingRow, mark: str = "") -> str:
    return (
        f"| {r.osr} | {r.dig_filt} | {r.window} | {r.cycle_hz:.1f} | {r.independent_hz:.1f} | "
        f"{r.noise_xy_ut:.2f} / {r.noise_z_ut:.2f} | {r.crb_mm:.3f}{mark} |"
    )


def settings_markdown(layout: Layout, at, windows=(1, 2, 4, 8), *, all_rows: bool = False, command: str = "") -> str:
    """The report: the rows worth choosing (or all), and which to choose for a required rate."""
    rows = settings_table(layout, at, windows)
    mlx = layout.array["mlx"]
    current = (mlx["osr"], mlx["dig_filt"], layout.array["filter"])
    shown = rows if all_rows else pareto(rows, 0.1) + [r for r in rows if (r.osr, r.dig_filt, r.window) == current]
    shown = sorted(set(shown), key=lambda r: (-r.independent_hz, r.crb_mm))
    at_mm = ", ".join(f"{v / MM:g}" for v in np.asarray(at, float))
    what = (
        "every setting"
        if all_rows
        else "the settings no other beats on both independent rate and bound, fastest first, each at least 10 % "
        "better than the row above (`--all` lists every setting), and the layout's own"
    )
    head = [
        f"{layout.n_sensors} sensors on {n_channels(layout)} mux channels, I2C {layout.array['i2c']['freq'] // 1000} "
        f"kHz, GAIN_SEL {mlx['gain_sel']}, RES {mlx['res']}; bound at ({at_mm}) mm, worst magnet axis."
        + (f" Generated by `{command}`." if command else ""),
        "",
        "| OSR | DIG_FILT | filter W | cycles/s | independent poses/s | noise X/Y / Z (µT RMS) | CRB pos. (mm RMS) |",
        "|---|---|---|---|---|---|---|",
    ]
    body = [_row_md(r, " (the layout's setting)" if (r.osr, r.dig_filt, r.window) == current else "") for r in shown]
    rec = [
        f"- ≥ {hz:g} independent poses/s: OSR {r.osr}, DIG_FILT {r.dig_filt}, filter {r.window} "
        f"({r.cycle_hz:.0f} cycles/s, {r.crb_mm:.2f} mm)"
        for hz, r in recommend(pareto(rows, 0.1), (100, 50, 25, 10, 5, 2, 1))
    ]
    note = [
        f"Rows: {what}. Independent poses/s = cycles/s ÷ W: the moving average gives a frame every cycle, "
        "but its noise is correlated over W cycles.",
        "Noise: MLX90393 datasheet Rev003, Figures 2 and 3 (read off the plots, about ±10 %; beyond DIG_FILT 7 "
        "at OSR 0 extrapolated as white noise), after the firmware's moving average. Rate: the firmware's "
        "SM / wait / RM scan with 1.10 × the datasheet conversion time. Settings whose bounds differ by less "
        "than about 10 % are equivalent within the reading of the plots. The bound scales with the noise: "
        "a measured noise other than the datasheet's moves every bound by the same factor.",
    ]
    return "\n".join(head + body + ["", "Choose by the independent rate you need:", ""] + rec + [""] + note) + "\n"
