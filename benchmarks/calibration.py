"""Real-world accuracy (issue 12): calibration against a reference, and finite magnets, on simulations.

(a) A recording like the real one kept for acceptance: 41 sensors of two kinds (25 at 0.02–0.06 µT,
    16 at 0.15–0.35 µT noise), magnet ≥ 55 mm away, 324 + 324 frames, registration 0.3° / 7 mm, tracked
    point 7.7 mm ahead and 1.5 mm off the axis, magnetic axis tilted 1°, sensors rotated 1.5° RMS, gains
    2 %, positions 0.3 mm, a 0.2 µT drift shared by each kind, moment 3 % off. `magloc calibrate --fit
    auto` on the even rows, `magloc solve --calibration` on the odd rows, scored in the reference frame
    against the tracked point. Goals: median ≤ 1.0 mm, p90 ≤ 5 mm, ≤ 5 gross (> 10 mm or > 20°) of 324.
(b) A tracked tool on the 4×5 board: registration 1.5° / 15 mm, tool point 6 mm ahead, sensors
    misaligned 1.5° RMS, gains 2 %, a shared 0.3 µT drift, moment 5 % off. Goal: ≤ 2× the bound, 0 gross.
(c) A 5 × 5 mm cylinder 12–25 mm above the 4×5 board, exact field: solved with model = "cylinder",
    goal ≤ 1.2× the bound; the dipole model's error beside it (benchmarks/finite.py, which also
    measures the cost of finite-magnet solves against dipole solves, goal ≤ 3×).

The bound is the Cramér-Rao RMS position bound at the true poses with the true noise (array frame);
"× bound" is RMS error / RMS bound over the frames scored (gross frames excluded from the RMS).

Usage: python benchmarks/calibration.py [--only a,b,c] [--seed N]
"""

import argparse
import contextlib
import io
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "host" / "src"))

from magloc.cli import main as magloc  # noqa: E402
from magloc.layout import Layout, dump_layout, load_layout  # noqa: E402
from magloc.localize.crlb import crlb  # noqa: E402
from magloc.samples import read_poses, read_truth  # noqa: E402
from magloc.sim.simulate import ErrorSizes  # noqa: E402
from magloc.sim.tracked import SetupErrors, simulate_tracked  # noqa: E402

GRID = Path(__file__).resolve().parents[1] / "host" / "src" / "magloc" / "data" / "grid4x5.toml"


def layout_41(rng):
    """25 low-noise sensors on a 5×5 grid (25 mm) and 16 noisier ones on the 4×4 grid between them."""
    g5 = (np.arange(5) - 2) * 0.025
    g4 = (np.arange(4) - 1.5) * 0.025
    X5, Y5 = np.meshgrid(g5, g5)
    X4, Y4 = np.meshgrid(g4, g4)
    pos = np.vstack(
        [
            np.column_stack([X5.ravel(), Y5.ravel(), np.zeros(25)]),
            np.column_stack([X4.ravel(), Y4.ravel(), np.full(16, -0.002)]),
        ]
    )
    noise = np.concatenate([rng.uniform(0.02, 0.06, 25), rng.uniform(0.15, 0.35, 16)]) * 1e-6
    return Layout(ids=np.arange(41), positions=pos, noise=noise, moment=0.04, groups=("mmc",) * 25 + ("lis",) * 16)


def poses(rng, n, xy, z, tilt_max_deg=70.0):
    """Magnet poses: uniform in a box, axis within ``tilt_max_deg`` of straight down (a hand-held tool)."""
    p = np.column_stack([rng.uniform(-xy, xy, (n, 2)), rng.uniform(z[0], z[1], n)])
    cos = rng.uniform(np.cos(np.radians(tilt_max_deg)), 1.0, n)
    phi = rng.uniform(0, 2 * np.pi, n)
    s = np.sqrt(1 - cos**2)
    return p, np.column_stack([s * np.cos(phi), s * np.sin(phi), -cos])


def write_split(path_even, path_odd, t, field, ids, point=None, axis=None):
    """Even rows to one file, odd rows to the other (samples, or truth when ``point`` is given)."""
    from magloc.samples import write_samples, write_truth

    for dest, rows in ((path_even, slice(0, None, 2)), (path_odd, slice(1, None, 2))):
        if point is None:
            write_samples(dest, t[rows], field[rows], ids)
        else:
            write_truth(dest, t[rows], point[rows], axis[rows])


def run_cli(argv):
    err = io.StringIO()
    t0 = time.perf_counter()
    with contextlib.redirect_stderr(err):
        code = magloc(argv)
    if code != 0:
        raise SystemExit(f"magloc {' '.join(argv)} failed:\n{err.getvalue()}")
    return err.getvalue(), time.perf_counter() - t0


def score(poses_csv, truth_csv, bound):
    p = read_poses(poses_csv)
    tr = read_truth(truth_csv)
    est = np.column_stack([p["x"], p["y"], p["z"]]) * 1e-3
    ax = np.column_stack([p["mx"], p["my"], p["mz"]])
    err = np.linalg.norm(est - tr.position, axis=1)
    ang = np.degrees(np.arccos(np.clip(np.einsum("fi,fi->f", ax, tr.axis), -1, 1)))
    bad = ~np.isfinite(err) | (err > 0.010) | (ang > 20)
    rms = np.sqrt(np.mean(err[~bad] ** 2))
    return {
        "median": np.median(np.where(np.isfinite(err), err, np.inf)) * 1e3,
        "p90": np.percentile(np.where(np.isfinite(err), err, np.inf), 90) * 1e3,
        "gross": int(bad.sum()),
        "rms": rms * 1e3,
        "ratio": rms / np.sqrt(np.mean(bound[~bad] ** 2)),
        "n": len(err),
    }


def tracked_case(tmp, name, layout, P, A, errors, rng, fit, line_goal):
    lay_path = tmp / f"{name}.toml"
    dump_layout(layout, lay_path)
    rec = simulate_tracked(layout, P, A, errors, rng)
    t = np.arange(len(P)) * 0.1
    s_even, s_odd, t_even, t_odd = (tmp / f"{name}_{k}.csv" for k in ("s_even", "s_odd", "t_even", "t_odd"))
    write_split(s_even, s_odd, t, rec.field, layout.ids)
    write_split(t_even, t_odd, t, None, None, rec.point, rec.axis)
    cal, poses_csv = tmp / f"{name}_cal.toml", tmp / f"{name}_poses.csv"
    log, secs = run_cli(
        [
            "calibrate",
            "--layout",
            str(lay_path),
            "--samples",
            str(s_even),
            "--truth",
            str(t_even),
            "--out",
            str(cal),
            "--fit",
            fit,
        ]
    )
    _, solve_secs = run_cli(
        [
            "solve",
            "--layout",
            str(lay_path),
            "--samples",
            str(s_odd),
            "--calibration",
            str(cal),
            "--out",
            str(poses_csv),
            "--no-progress",
        ]
    )
    true_noise = layout  # the simulated noise is the layout's
    bound = crlb(true_noise, P[1::2], A[1::2]).position_rms
    s = score(poses_csv, t_odd, bound)
    print(
        f"\n({name}) {len(P) // 2} + {len(P) - len(P) // 2} frames × {layout.n_sensors} sensors; "
        f"magloc calibrate --fit {fit} on even rows ({secs:.1f} s), solve on odd rows ({solve_secs:.1f} s)"
    )
    for ln in log.splitlines():
        if "iteration" not in ln:
            print("   |", ln)
    print(
        f"  held-out (odd rows), reference frame, tracked point: median {s['median']:.3f} mm, p90 {s['p90']:.3f} mm, "
        f"gross {s['gross']} of {s['n']}; RMS {s['rms']:.3f} mm = {s['ratio']:.2f}× the bound "
        f"(RMS bound {np.sqrt(np.mean(bound**2)) * 1e3:.3f} mm)"
    )
    print(f"  goal: {line_goal}")
    return s


def case_a(tmp, seed):
    rng = np.random.default_rng(seed)
    layout = layout_41(rng)
    P, A = poses(rng, 648, 0.06, (0.055, 0.12))
    errors = SetupErrors.random(
        41,
        rng,
        ErrorSizes(
            registration_deg=0.3,
            registration_mm=7.0,
            along_mm=7.7,
            across_mm=1.5,
            tilt_deg=1.0,
            misalignment_deg=1.5,
            gain=0.02,
            cross_axis=0.005,
            offset_ut=1.0,
            position_mm=0.3,
            moment=0.03,
            drift_ut=0.2,
        ),
    )
    s = tracked_case(tmp, "a", layout, P, A, errors, rng, "auto", "median ≤ 1.0 mm, p90 ≤ 5 mm, ≤ 5 gross of 324")
    everything = "offset,affine,positions,moment,tilt,registration,tool,background"
    rows = [str(tmp / "a_s_even.csv"), str(tmp / "a_t_even.csv")]
    _, secs = run_cli(
        [
            "calibrate",
            "--layout",
            str(tmp / "a.toml"),
            "--samples",
            rows[0],
            "--truth",
            rows[1],
            "--out",
            str(tmp / "a_all.toml"),
            "--fit",
            everything,
            "--noise",
            "layout",
        ]
    )
    print(f"  everything on, one fit (--fit {everything}), 324 frames × 41 sensors: {secs:.1f} s (goal < 60 s)")
    print(
        f"  verdict: median {'OK' if s['median'] <= 1.0 else 'MISSED'}, p90 {'OK' if s['p90'] <= 5 else 'MISSED'}, "
        f"gross {'OK' if s['gross'] <= 5 else 'MISSED'}"
    )


def case_b(tmp, seed):
    rng = np.random.default_rng(seed + 1)
    layout = load_layout(GRID)
    layout = layout.replace(groups=("board",) * layout.n_sensors)
    P, A = poses(rng, 600, 0.045, (0.02, 0.06), tilt_max_deg=80)
    errors = SetupErrors.random(
        layout.n_sensors,
        rng,
        ErrorSizes(
            registration_deg=1.5,
            registration_mm=15.0,
            along_mm=6.0,
            misalignment_deg=1.5,
            gain=0.02,
            offset_ut=2.0,
            moment=0.05,
            drift_ut=0.3,
        ),
    )
    s = tracked_case(
        tmp,
        "b",
        layout,
        P,
        A,
        errors,
        rng,
        "offset,affine,moment,registration,tool,background",
        "≤ 2× the bound, 0 gross",
    )
    print(f"  verdict: {'OK' if s['ratio'] <= 2 and s['gross'] == 0 else 'MISSED'}")


def case_c(tmp, seed):
    """The close-range case is benchmarks/finite.py's accuracy run (its cost run times the solves)."""
    import finite

    print("\n(c) 5 × 5 mm cylinder (and a cuboid of its volume) 12–25 mm above the 4×5 board (benchmarks/finite.py)")
    finite.accuracy(finite.layouts(), seed, 400)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--only", default="a,b,c")
    ap.add_argument("--seed", type=int, default=12)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        for k in args.only.split(","):
            {"a": case_a, "b": case_b, "c": case_c}[k](tmp, args.seed)
    return 0


if __name__ == "__main__":
    sys.exit(main())
