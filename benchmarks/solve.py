"""Localization benchmark: throughput, accuracy vs the Cramér-Rao bound, tracking latency.

Every figure is printed beside scipy.optimize.least_squares(method="lm") with a numeric Jacobian,
measured in the same run on the same frames from the same starts. Simulated data: the paper's 4×5
grid (30 mm pitch), 2 mm × 2 mm cylinder with Br = 1.3 T (moment Br·V/μ0), 0.2 µT noise per axis.

    .venv/bin/python benchmarks/solve.py            # full: 10,000 cold-start frames (a few minutes)
    .venv/bin/python benchmarks/solve.py --quick    # ~1 minute
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from scipy.optimize import least_squares

from magloc.layout import Layout
from magloc.localize.fit.coldstart import ColdStart
from magloc.localize.fit.crlb import crlb
from magloc.localize.fit.dipole import moment_from_cylinder
from magloc.localize.fit.metrics import angle_error, position_error
from magloc.localize.fit.solver import levenberg_marquardt
from magloc.localize.fit.unknowns import predict
from magloc.localize.solving import solve
from magloc.localize.tracking.tracker import Tracker

NOISE = 0.2e-6


def make(layout, F, rng, xy=(0.045, 0.060), z=(0.020, 0.060)):
    pos = np.column_stack([rng.uniform(-xy[0], xy[0], F), rng.uniform(-xy[1], xy[1], F), rng.uniform(*z, F)])
    axis = rng.normal(size=(F, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    b = predict(layout.positions, None, pos, axis, layout.moment) + rng.normal(size=(F, layout.n_sensors, 3)) * NOISE
    return pos, axis, b


def scipy_fit(layout, b, p0, a0):
    w = 1.0 / layout.noise

    def res(x):
        u = x[3:] / np.linalg.norm(x[3:])
        return ((b - predict(layout.positions, None, x[None, :3], u[None], layout.moment)[0]) * w).ravel()

    r = least_squares(res, np.r_[p0, a0], method="lm")
    return r.x[:3], r.x[3:] / np.linalg.norm(r.x[3:]), r


def summary(name, est_p, est_a, pos, axis, bound):
    e = position_error(est_p, pos)
    ang = np.degrees(angle_error(est_a, axis))
    ratio = np.sqrt(np.nanmean(e**2)) / np.sqrt(np.mean(bound.position_rms**2))
    gross = int(np.count_nonzero(~((e <= 0.010) & (ang <= 20))))
    print(
        f"  {name:<34s} RMS err {np.sqrt(np.nanmean(e**2)) * 1e3:7.3f} mm  RMS/CRLB {ratio:6.3f}  "
        f"mean angle {np.nanmean(ang):6.3f} deg  gross {gross:5d}/{len(e)}"
    )


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smaller samples (about a minute)")
    ap.add_argument("--seed", type=int, default=2024)
    args = ap.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    n_acc = 2000 if args.quick else 10000
    n_thr = 2000 if args.quick else 5000
    n_sp = 150 if args.quick else 400
    layout = Layout.grid(4, 5, 0.030, moment=moment_from_cylinder(1.3, 2e-3, 2e-3), noise=NOISE)
    cold = ColdStart(layout)
    print(
        f"layout 4x5 grid, 30 mm pitch; moment {layout.moment:.4e} A m^2; noise {NOISE * 1e6} uT; "
        f"cold-start grid {len(cold.grid)} points"
    )

    # ---------------- throughput, same starts (the cold start's best candidate) ----------------
    pos, axis, b = make(layout, n_thr, rng)
    w = np.full((n_thr, 60), 1 / NOISE)
    cp, cm, _, _ = cold.search(b, w)
    p0, a0 = cp[:, 0], cm[:, 0] / np.linalg.norm(cm[:, 0], axis=1, keepdims=True)
    t = time.perf_counter()
    ours = levenberg_marquardt(layout, b, p0, a0)
    t_ours = time.perf_counter() - t
    t = time.perf_counter()
    for k in range(n_sp):
        scipy_fit(layout, b[k], p0[k], a0[k])
    t_sp = time.perf_counter() - t
    r_ours, r_sp = n_thr / t_ours, n_sp / t_sp
    print("\nthroughput, 20-sensor frames, LM from identical starts")
    print(
        f"  magloc batch LM (analytic J)      {r_ours:10.0f} solves/s  ({n_thr} frames, mean "
        f"{ours.iterations.mean():.1f} iterations)"
    )
    print(f"  scipy least_squares lm (numeric J) {r_sp:9.0f} solves/s  ({n_sp} frames)")
    print(f"  speed-up                          {r_ours / r_sp:10.1f} x   (goal >= 30)")
    # ---------------- end to end: a batch solve, cold start on every frame ----------------
    # The baseline does what a solve needs with scipy's LM: the same grid search (it has no cold start
    # of its own), then least_squares from the best candidate, each frame on its own.
    n_e2e = 1000 if args.quick else 3000
    pe, ae, be = make(layout, n_e2e, rng)
    t = time.perf_counter()
    sol = solve(layout, be, cold_start=cold)
    t_full = time.perf_counter() - t
    t = time.perf_counter()
    cp, cm, _, _ = cold.search(be, np.full((n_e2e, 60), 1 / NOISE))
    t_grid = time.perf_counter() - t
    t = time.perf_counter()
    for k in range(n_sp):
        scipy_fit(layout, be[k], cp[k, 0], cm[k, 0] / np.linalg.norm(cm[k, 0]))
    t_sp_e2e = t_grid + (time.perf_counter() - t) * n_e2e / n_sp
    print(f"\nend to end: solve() of {n_e2e} frames, a cold start on each (grid search, LM, acceptance)")
    print(f"  magloc solve                      {n_e2e / t_full:10.0f} frames/s  ({t_full:.2f} s)")
    print(
        f"  grid search + scipy lm per frame  {n_e2e / t_sp_e2e:10.0f} frames/s  ({t_sp_e2e:.2f} s; lm timed on {n_sp})"
    )
    print(f"  end-to-end speed-up               {t_sp_e2e / t_full:10.1f} x   (goal >= 10)")
    gross = int(np.count_nonzero(position_error(sol.position, pe) > 0.010))
    print(f"  gross (> 10 mm) {gross} of {n_e2e}")

    # ---------------- tracking latency ----------------
    F = 1000 if args.quick else 3000
    tt = np.linspace(0, 2 * np.pi, F)
    tpos = np.column_stack([0.03 * np.cos(tt), 0.04 * np.sin(2 * tt), 0.035 + 0.01 * np.sin(3 * tt)])
    tax = np.column_stack([np.sin(tt), 0.3 * np.cos(tt), np.cos(tt)])
    tax /= np.linalg.norm(tax, axis=1, keepdims=True)
    tb = predict(layout.positions, None, tpos, tax, layout.moment) + rng.normal(size=(F, 20, 3)) * NOISE
    tr = Tracker(layout, cold_start=cold)
    lat = np.empty(F)
    res = []
    for k in range(F):
        t = time.perf_counter()
        res.append(tr.update(tb[k]))
        lat[k] = time.perf_counter() - t
    tp = np.array([r.position for r in res])
    lat_sp = []
    prev_p, prev_a = res[0].position, res[0].axis
    for k in range(1, min(F, n_sp)):
        t = time.perf_counter()
        prev_p, prev_a, _ = scipy_fit(layout, tb[k], prev_p, prev_a)
        lat_sp.append(time.perf_counter() - t)
    lat_sp = np.array(lat_sp)
    print(f"\ntracking mode, {F} frames of a smooth trajectory (first frame cold)")
    print(
        f"  magloc Tracker                    median {np.median(lat[1:]) * 1e3:6.3f} ms  "
        f"p99 {np.percentile(lat[1:], 99) * 1e3:6.3f} ms  "
        f"({1 / np.mean(lat):.0f} frames/s; max position error {position_error(tp, tpos).max() * 1e3:.2f} mm)"
    )
    print(
        f"  scipy lm warm-started             median {np.median(lat_sp) * 1e3:6.3f} ms  "
        f"p99 {np.percentile(lat_sp, 99) * 1e3:6.3f} ms"
    )

    # ---------------- accuracy, cold start ----------------
    for label, xy, z in (
        ("heights 20-60 mm over the board", (0.045, 0.060), (0.020, 0.060)),
        ("volume above the board (+15 mm margin, 10-80 mm)", (0.060, 0.075), (0.010, 0.080)),
    ):
        pos, axis, b = make(layout, n_acc, rng, xy, z)
        bound = crlb(layout, pos, axis)
        t = time.perf_counter()
        sol = solve(layout, b, cold_start=cold)
        dt = time.perf_counter() - t
        ref = levenberg_marquardt(layout, b, pos, axis)  # LM started at the truth
        wrong = int(np.count_nonzero(sol.chi2 > ref.chi2 * (1 + 1e-6) + 1e-6))
        print(f"\naccuracy, {label}: {n_acc} cold-start frames ({dt:.1f} s)")
        summary("magloc cold start", sol.position, sol.axis, pos, axis, bound)
        print(
            f"  {'':34s} wrong minima (chi2 above LM-from-truth): {wrong}; not converged: {int((~sol.converged).sum())}"
        )
        summary("LM started at the truth (reference)", ref.position, ref.axis, pos, axis, bound)
        # scipy from the same cold-start candidate, and from a naive fixed start
        m = n_sp
        sp_same = np.array([scipy_fit(layout, b[k], *_first(cold, b[k]))[:2] for k in range(m)], dtype=object)
        sp_p = np.array([x[0] for x in sp_same])
        sp_a = np.array([x[1] for x in sp_same])
        sub = crlb(layout, pos[:m], axis[:m])
        summary(f"scipy lm, same starts ({m})", sp_p, sp_a, pos[:m], axis[:m], sub)
        naive = [scipy_fit(layout, b[k], np.array([0, 0, 0.04]), np.array([0, 0, 1.0]))[:2] for k in range(m)]
        summary(
            f"scipy lm, naive start ({m})",
            np.array([x[0] for x in naive]),
            np.array([x[1] for x in naive]),
            pos[:m],
            axis[:m],
            sub,
        )
        summary(f"magloc on the same {m} frames", sol.position[:m], sol.axis[:m], pos[:m], axis[:m], sub)


def _first(cold, bk):
    p, mv, _, _ = cold.search(bk[None], np.full((1, bk.size), 1 / NOISE))
    return p[0, 0], mv[0, 0] / np.linalg.norm(mv[0, 0])


if __name__ == "__main__":
    main()
