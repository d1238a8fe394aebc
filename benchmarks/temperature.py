"""A 10 °C warm-up: does the fitted background absorb the MLX90393's thermal drift, or must the host compensate?

The drift is the virtual board's chip model (host/src/magloc/vboard/mp/emu.py ``drift_terms``; docs/hardware.md
§17): per chip and axis, the offset at 0 mT moves by up to ±1000 LSB (GAIN 7, RES 0: ±150 µT X/Y, ±242 µT Z) and
the sensitivity by up to ±3 % between 25 °C and 85 °C (the datasheet's bands, its magnetic specification table),
each chip's values drawn uniformly in the bands (seeded), on one of two shapes: "quad" (no slope at 25 °C, the
steepest at 85 °C, as the datasheet's note on the offset says) and "lin" (the band's straight line: the worst
case for a small warm-up). The zero-field offsets at 25 °C are taken as calibrated away (`magloc calibrate
background`); the warm-up then adds each chip's drift at 35 °C.

The same poses and noise (the built-in board, host/src/magloc/data/grid4x5.toml: 20 sensors, its filtered noise)
are solved at 25 °C and at 35 °C with the library's batch solve (``magloc.localize.solving.solve``):

- ``background``: a uniform background fitted per frame (the built-in board names no groups: one for all);
- ``none``: no background fitted;
- ``compensated``: the drift removed by the host from each sensor's streamed temperature (TEMP frames, 0.01 °C,
  the chip's 1/45.2 °C resolution) with each chip's drift coefficients known: an oracle (offset and
  sensitivity);
- ``compensated (fitted)``: the offsets' drift fitted by ``magloc.localize.calibration.thermal`` (what
  ``magloc calibrate thermal`` does) from a separate simulated warm-up of the same chips without the magnet
  (25 -> 35 °C over ``--warmup-cycles`` cycles, a uniform field of 50 µT, the same noise, the temperature as
  the TEMP frames carry it every 100 cycles and held between them), then subtracted at the streamed
  temperature (``solve/run --thermal``). The sensitivity drift is left in: it is not modelled.

Printed: RMS (and median) position error at 25 °C and at 35 °C over the frames solved at both, their ratio (goal
of issue 24: ≤ 1.2), and the frames whose solve failed (not converged, or refused by the acceptance test), per
shape.

    .venv/bin/python benchmarks/temperature.py [--frames F] [--seed S] [--warmup-cycles W]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "host" / "src" / "magloc" / "vboard" / "mp"))

import emu  # noqa: E402  (the virtual board's chip model, MicroPython ∩ CPython)

from magloc.layout import load_layout  # noqa: E402
from magloc.localize.calibration.thermal import fit_thermal  # noqa: E402
from magloc.localize.fit.unknowns import predict  # noqa: E402
from magloc.localize.solving import solve  # noqa: E402

LAYOUT = ROOT / "host" / "src" / "magloc" / "data" / "grid4x5.toml"
T_WARM = 3500  # centi-°C after the warm-up from 2500
TEMP_EVERY = 100  # cycles between TEMP frames (the firmware's default temp_every)
EARTH = np.array([20e-6, -5e-6, 46e-6])  # T, the warm-up's uniform field (about the Earth's)


def measured(tc):
    """The temperature the host gets, °C, for the chips' true tc centi-°C: the chip's word (45.2 LSB/°C) as the
    firmware converts it to 0.01 °C (SPEC §3.5)."""
    word = emu._T_REF + 452 * (tc - 3500) // 1000
    return (3500 + (2000 * (word - emu._T_REF) + 452) // 904) / 100.0


def warmup_fit(specs, lay, cycles, rng):
    """The thermal fit of a no-magnet warm-up of ``specs`` from 25 to 35 °C over ``cycles`` cycles."""
    S = lay.n_sensors
    tc = 2500 + (T_WARM - 2500) * np.arange(cycles) // (cycles - 1)  # the true temperature, centi-°C, to 35 °C
    levels, which = np.unique(tc, return_inverse=True)
    off_s = np.empty((len(levels), S, 3))
    sens_s = np.empty((len(levels), S, 3))
    for k, v in enumerate(levels):  # the chip model per distinct temperature (its integer arithmetic)
        off_s[k], sens_s[k] = drift(specs, int(v))
    field = EARTH * sens_s[which] + off_s[which] + rng.normal(size=(cycles, S, 3)) * lay.noise
    # the TEMP frame of every TEMP_EVERY-th cycle, held until the next one
    held = measured(tc[(np.arange(cycles) // TEMP_EVERY) * TEMP_EVERY])
    temp = np.broadcast_to(held[:, None], (cycles, S))
    return fit_thermal(field, temp, ids=lay.ids, noise=lay.noise, source="simulated warm-up")


def chips(n, shape, rng):
    """n ChipSpecs with drift drawn in the datasheet's bands (as the vboard knobs "random" do)."""
    out = []
    for _ in range(n):
        s = emu.ChipSpec()
        s.tc_quad = shape == "quad"
        off = rng.uniform(-1000, 1000, 3)
        s.tc_off_nt = tuple(int(off[a]) * (242 if a == 2 else 150) for a in range(3))
        s.tc_sens_10ppm = tuple(int(v) // 10 for v in rng.uniform(-30000, 30000, 3))
        out.append(s)
    return out


def drift(specs, tc):
    """(S, 3) offset drift in T and (S, 3) sensitivity factor at tc centi-°C, from emu.drift_terms."""
    off = np.zeros((len(specs), 3))
    sens = np.ones((len(specs), 3))
    for i, s in enumerate(specs):
        doff, dsens = [0, 0, 0], [0, 0, 0]
        emu.drift_terms(s, tc, doff, dsens)
        off[i] = np.array(doff) * 1e-9
        sens[i] = 1 + np.array(dsens) * 1e-5
    return off, sens


def errors(sol, pos):
    """(F,) position error, m (NaN where the solve did not converge: status <= 0)."""
    e = np.linalg.norm(sol.position - pos, axis=1)
    return np.where(sol.status > 0, e, np.nan)


def stats(e):
    """RMS and median position error in mm, and the frames that failed, over the frames given."""
    ok = np.isfinite(e)
    if not ok.any():
        return float("nan"), float("nan"), len(e)
    return float(np.sqrt(np.mean(e[ok] ** 2)) * 1e3), float(np.median(e[ok]) * 1e3), int(np.count_nonzero(~ok))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=24)
    ap.add_argument("--warmup-cycles", type=int, default=20000, help="cycles of the no-magnet warm-up fitted")
    args = ap.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    lay = load_layout(LAYOUT)
    F, S = args.frames, lay.n_sensors
    xy = np.abs(lay.positions[:, :2]).max(axis=0)
    pos = np.column_stack([rng.uniform(-xy[0], xy[0], F), rng.uniform(-xy[1], xy[1], F), rng.uniform(0.02, 0.05, F)])
    axis = rng.normal(size=(F, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    clean = predict(lay.positions, None, pos, axis, lay.moment)
    noise = rng.normal(size=(F, S, 3)) * lay.noise
    print(
        f"built-in board ({S} sensors), {F} poses at z 20-50 mm, noise {lay.noise[0, 0] * 1e6:.2f} / "
        f"{lay.noise[0, 2] * 1e6:.2f} uT (X-Y / Z); 25 -> 35 degC; drift in the datasheet's bands, seed {args.seed}"
    )
    # the temperature the host knows: the chip's reading (1/45.2 degC) as the TEMP frame carries it (0.01 degC)
    t_meas = int(round(measured(T_WARM) * 100))
    cold = {bg: errors(solve(lay, clean + noise, fit_background=bg, group_background=True), pos) for bg in (1, 0)}
    print(
        f"  {'fit':20s} {'shape':5s} {'RMS 25 degC':>12s} {'RMS 35 degC':>12s} {'ratio':>6s}  "
        f"{'median 25 / 35':>16s}  failed 25 / 35 (ratios over the frames both solved)"
    )
    for shape in ("quad", "lin"):
        specs = chips(S, shape, np.random.default_rng(args.seed + 1))
        off, sens = drift(specs, T_WARM)
        warm = (clean * sens + off) + noise
        off_m, sens_m = drift(specs, t_meas)
        o_xy, o_z = (np.sqrt(np.mean(off[:, a] ** 2)) * 1e6 for a in (slice(0, 2), 2))
        print(
            f"  drift at 35 degC ({shape}): offsets RMS {o_xy:.2f} uT X-Y, {o_z:.2f} uT Z; "
            f"sensitivity RMS {np.sqrt(np.mean((sens - 1) ** 2)) * 100:.3f} %"
        )
        th = warmup_fit(specs, lay, args.warmup_cycles, np.random.default_rng(args.seed + 2))
        left = off_m - th.drift(np.full(S, t_meas / 100))  # the offsets' drift the fit leaves at 35 degC
        res = np.sqrt(np.mean(th.residual_rms**2)) * 1e6
        print(
            f"  thermal fit ({shape}) of a {args.warmup_cycles}-cycle no-magnet warm-up: {th.t_min:.2f}-"
            f"{th.t_max:.2f} degC, degree {th.degree}, 0 at {th.t_ref:.2f} degC, residual {res:.2f} uT RMS; "
            f"offsets' drift left at 35 degC {np.sqrt(np.mean(left**2)) * 1e6:.3f} uT RMS"
        )
        for name, bg, field in (
            ("background", 1, warm),
            ("none", 0, warm),
            ("compensated", 1, (warm - off_m) / sens_m),
            ("compensated (fitted)", 1, th.correct(warm, np.full((F, S), t_meas / 100))),
        ):
            ew = errors(solve(lay, field, fit_background=bool(bg), group_background=True), pos)
            ec = cold[bg]
            both = np.isfinite(ew) & np.isfinite(ec)
            c_rms, c_med, _ = stats(ec[both])
            w_rms, w_med, _ = stats(ew[both])
            print(
                f"  {name:20s} {shape:5s} {c_rms:9.3f} mm {w_rms:9.3f} mm {w_rms / c_rms:6.2f}  "
                f"{c_med:6.3f} / {w_med:6.3f} mm  {stats(ec)[2]:5d} / {stats(ew)[2]}"
            )


if __name__ == "__main__":
    main()
