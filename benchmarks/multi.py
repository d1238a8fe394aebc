"""Several magnets and the motion filter: accuracy against the Cramér-Rao bounds, identity, cost.

Every figure is printed beside its goal (issue 13), measured in this one run. Simulated data: the
4×5 grid (30 mm pitch), 2 mm × 2 mm cylinders with Br = 1.3 T as point dipoles, 0.2 µT noise/axis.

    .venv/bin/python benchmarks/multi.py                 # default sizes (several minutes on 2 cores)
    .venv/bin/python benchmarks/multi.py --frames 10000  # the issue's 10,000 cold-start frames per K
    .venv/bin/python benchmarks/multi.py --quick         # a smoke run
    .venv/bin/python benchmarks/multi.py --only cold3 --frames 10000 --seed 14   # one section, another seed

Sections: (1) K = 2, 3 cold starts, magnets 20–60 mm up and ≥ 40 mm apart: RMS error per magnet
against the joint CRLB, gross errors; (2) tracking on paths that do not cross: identity swaps;
(3) crossing paths: swaps without and with the filter; (4) the constant-velocity filter on the
demo's circle and on a random-acceleration path: RMS error against the single-frame CRLB and the
filter's posterior bound; (5) cost per frame: K = 2 tracking and one filtered step against today's
single-magnet tracker.
"""

from __future__ import annotations

import argparse
import itertools
import time

import numpy as np

from magloc.layout import Layout, MagnetSpec
from magloc.localize.fit.crlb import crlb
from magloc.localize.fit.dipole import moment_from_cylinder
from magloc.localize.fit.joint import joint_lm, solve_joint
from magloc.localize.fit.metrics import angle_error
from magloc.localize.fit.superposition import predict_joint, predict_joint_and_jacobian
from magloc.localize.fit.unknowns import Unknowns
from magloc.localize.tracking.motion import MotionModel, posterior_bound
from magloc.localize.tracking.multi import MultiTracker, track
from magloc.localize.tracking.tracker import Tracker
from magloc.localize.tracking.tuning import estimate_motion_model
from magloc.sim.paths import circle, line

NOISE = 0.2e-6
M = moment_from_cylinder(1.3, 2e-3, 2e-3)
RATE = 50.0  # Hz
SECTIONS = ("cold2", "cold3", "identity", "crossing", "filter", "cost")


def layout_k(K: int) -> Layout:
    return Layout.grid(4, 5, 0.030, noise=NOISE, moment=M, magnets=tuple(MagnetSpec(M) for _ in range(K)))


def draw(rng, F, K, sep=0.040):
    """F frames of K magnets over the board, 20–60 mm up, pairwise ≥ sep apart, random axes."""
    out = np.empty((F, K, 3))
    n = 0
    while n < F:
        p = np.column_stack([rng.uniform(-0.045, 0.045, K), rng.uniform(-0.060, 0.060, K), rng.uniform(0.02, 0.06, K)])
        if all(np.linalg.norm(p[i] - p[j]) >= sep for i, j in itertools.combinations(range(K), 2)):
            out[n] = p
            n += 1
    ax = rng.normal(size=(F, K, 3))
    return out, ax / np.linalg.norm(ax, axis=-1, keepdims=True)


def measure(lay, pos, ax, rng):
    F, K = pos.shape[:2]
    return predict_joint(lay, pos, ax, np.full((F, K), M)) + rng.normal(size=(F, lay.n_sensors, 3)) * NOISE


def joint_fisher(lay, pos, ax):
    """(F, 5K, 5K) joint Fisher information of the K poses (whitened Jacobian at the truth)."""
    F, K = pos.shape[:2]
    _, jac = predict_joint_and_jacobian(lay, pos, ax, np.full((F, K), M), None, Unknowns())
    J = jac.reshape(F, -1, 5 * K) / NOISE
    return np.einsum("fmi,fmj->fij", J, J)


def joint_crlb(lay, pos, ax):
    """(F, K) joint-CRLB position RMS per magnet (m) and axis-angle RMS (rad)."""
    F, K = pos.shape[:2]
    d = np.einsum("fii->fi", np.linalg.inv(joint_fisher(lay, pos, ax))).reshape(F, K, 5)
    return np.sqrt(d[..., :3].sum(-1)), np.sqrt(d[..., 3:].sum(-1))


def expected_gross(lay, pos, ax, rng, draws=400):
    """Gross frames (> 10 mm or > 20 deg for any magnet) an efficient estimator would have: the sum over
    frames of the probability that an error drawn from the joint CRLB's Gaussian is gross, by Monte Carlo
    (``draws`` per frame). The axis error of a draw is the length of its tangent-plane step (rad)."""
    F, K = pos.shape[:2]
    total = 0.0
    for a in range(0, F, 500):
        L = np.linalg.cholesky(np.linalg.inv(joint_fisher(lay, pos[a : a + 500], ax[a : a + 500])))
        e = np.einsum("fij,fdj->fdi", L, rng.normal(size=(len(L), draws, 5 * K))).reshape(len(L), draws, K, 5)
        gross = (np.linalg.norm(e[..., :3], axis=-1) > 0.010) | (np.linalg.norm(e[..., 3:], axis=-1) > np.radians(20))
        total += float(gross.any(axis=-1).mean(axis=-1).sum())
    return total


def match(est, pos):
    """Best permutation per frame (equal moments: a cold start's labels are a convention): (F, K) index."""
    F, K = pos.shape[:2]
    perms = np.array(list(itertools.permutations(range(K))))
    cost = np.stack([np.linalg.norm(est[:, p] - pos, axis=-1).sum(1) for p in perms], 1)
    return perms[np.argmin(np.nan_to_num(cost, nan=np.inf), axis=1)]


def errors(est_p, est_a, pos, ax=None):
    """(F, K) position error (m) and axis error (deg; None without ``ax``) of the best-matching labels
    per frame."""
    F, K = pos.shape[:2]
    perm = match(est_p, pos)
    rows = np.arange(F)[:, None]
    err = np.linalg.norm(est_p[rows, perm] - pos, axis=-1)
    if ax is None:
        return err, None
    ang = np.degrees(angle_error(est_a[rows, perm].reshape(-1, 3), ax.reshape(-1, 3))).reshape(F, K)
    return err, ang


def cold_section(K, F, rng):
    lay = layout_k(K)
    pos, ax = draw(rng, F, K)
    b = measure(lay, pos, ax, rng)
    t0 = time.perf_counter()
    sol = solve_joint(lay, b, chunk=250)
    dt = time.perf_counter() - t0
    err, ang = errors(sol.position, sol.axis, pos, ax)
    bound, bound_ang = joint_crlb(lay, pos, ax)
    is_gross = ~((err <= 0.010) & (ang <= 20)).all(axis=1)
    posed = sol.status > 0
    # the same fit started at the true poses: a cold start whose chi2 is above it sits in a wrong minimum
    # (a search failure); one at or below it is where the data put the global minimum (the noise)
    ref = joint_lm(lay, b, pos, ax)
    wrong = ~(sol.chi2 <= ref.chi2 + 0.1)
    ref_err, ref_ang = errors(ref.position, ref.axis, pos, ax)
    ref_gross = int(np.count_nonzero(~((ref_err <= 0.010) & (ref_ang <= 20)).all(axis=1)))
    gross = int(np.count_nonzero(is_gross & posed))
    mc = np.random.default_rng(rng.integers(2**63))  # the Monte Carlo's own stream
    print(f"\nK = {K}: {F} cold-start frames ({F / dt:.1f} frames/s on this machine, {dt:.0f} s)")
    print(f"  frames reported as poses: {int(np.count_nonzero(posed))} of {F}; the rest are flagged (see below)")
    keep = posed & ~is_gross
    every = slice(None)
    for k in range(K):

        def ratio(e, s, k=k):
            return np.sqrt(np.mean(e[s, k] ** 2) / np.mean(bound[s, k] ** 2))

        rms, crb = np.sqrt(np.mean(err[posed, k] ** 2)), np.sqrt(np.mean(bound[posed, k] ** 2))
        print(
            f"  magnet {k}: RMS error {rms * 1e3:6.3f} mm, joint CRLB RMS {crb * 1e3:6.3f} mm, ratio "
            f"{rms / crb:5.3f} (goal <= 1.1) over the poses; over every frame {ratio(err, every):5.3f}; "
            f"poses without the gross ones {ratio(err, keep):5.3f}; the fit started at the truth "
            f"{ratio(ref_err, every):5.3f}"
        )
    print(f"  gross errors (> 10 mm or > 20 deg) among the frames reported as poses: {gross} of {F}  (goal 0)")
    n_wrong = int(np.count_nonzero(is_gross & posed & wrong))
    shown = _frames(is_gross & posed & wrong)
    print(f"    in a wrong minimum (chi2 above the fit started at the truth): {n_wrong}{shown}")
    noise = np.flatnonzero(is_gross & posed & ~wrong)
    print(f"    at the global minimum (the noise: chi2 at or below the truth-started fit's): {noise.size}")
    if noise.size:
        worst = np.max(bound[noise], axis=1)
        worst_ang = np.degrees(np.max(bound_ang[noise], axis=1))
        print(
            f"      their largest joint CRLB median {np.median(worst) * 1e3:.2f} mm / {np.median(worst_ang):.1f} deg "
            f"(all frames: {np.median(bound.max(axis=1)) * 1e3:.2f} mm / "
            f"{np.degrees(np.median(bound_ang.max(axis=1))):.1f} deg)"
        )
    print(
        f"    for comparison: the fit started at the true poses has {ref_gross} gross frames; an efficient "
        f"estimator (errors drawn from the joint CRLB) would have {expected_gross(lay, pos, ax, mc):.1f} on average"
    )
    flagged = ~posed
    print(
        f"  frames flagged instead (no pose; status -7 too close / -6 implausible chi2 ...): "
        f"{int(np.count_nonzero(flagged))}, of which {int(np.count_nonzero(flagged & is_gross))} would have been "
        f"gross ({int(np.count_nonzero(flagged & wrong))} in a wrong minimum){_frames(flagged & wrong)}"
    )


def _frames(mask, most=20):
    """' (frames i, j, ...)': the indices of the frames where ``mask`` holds (at most ``most``), to rerun them."""
    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return ""
    more = f", ... {idx.size - most} more" if idx.size > most else ""
    return f" (frames {', '.join(str(i) for i in idx[:most])}{more})"


def truth_swaps(est, pos, apart=0.010):
    """Identity swaps against the truth: changes of the best match of labels to magnets between the
    frames where every two magnets are at least ``apart`` (m) apart. Closer than that, which label is
    which magnet is not defined by distance, so a frame-to-frame match there flips with the noise."""
    K = pos.shape[1]
    gap = np.full(len(pos), np.inf)
    for i, j in itertools.combinations(range(K), 2):
        gap = np.minimum(gap, np.linalg.norm(pos[:, i] - pos[:, j], axis=-1))
    sep = gap >= apart
    perm = match(est[sep], pos[sep])
    return int(np.count_nonzero(np.any(perm[1:] != perm[:-1], axis=1)))


def run_tracker(lay, b, t, **kw):
    """Track ``b`` frame by frame: positions (F, K, 3), which frames got a pose (F,), the run's counts."""
    tr = MultiTracker(lay, dt=1 / RATE, **kw)
    sols = [tr.update(b[f], t=t[f]) for f in range(len(b))]
    return np.array([s.position[0] for s in sols]), np.array([s.status[0] > 0 for s in sols]), tr.stats


def identity_section(rng, n):
    print(f"\ntracking, paths that do not cross ({n} frames at {RATE:g} Hz)")
    paths = {
        2: [circle([0, -0.030, 0.035], 0.015, n), circle([0, 0.030, 0.045], 0.015, n)],
        3: [
            circle([-0.02, -0.035, 0.030], 0.012, n),
            circle([0.02, 0.0, 0.045], 0.012, n),
            circle([-0.02, 0.040, 0.035], 0.012, n),
        ],
    }
    for K, ps in paths.items():
        lay = layout_k(K)
        pos = np.stack([p.position for p in ps], 1)
        ax = np.stack([p.axis for p in ps], 1)
        b = measure(lay, pos, ax, rng)
        est, _, st = run_tracker(lay, b, ps[0].t)
        print(f"  K = {K}: identity swaps against the truth {truth_swaps(est, pos)} (goal 0); tracker: {st.summary()}")


def crossing_section(rng, n):
    print(f"\ncrossing paths (K = 2, {n} frames): two magnets cross at the same height, 1 s apart in x")
    lay = layout_k(2)
    a = line([-0.045, -0.040, 0.035], [0.045, 0.040, 0.035], n)
    b_ = line([0.045, -0.040, 0.035], [-0.045, 0.040, 0.035], n, axis=(1.0, 0.0, 0.0))
    pos = np.stack([a.position, b_.position], 1)
    ax = np.stack([a.axis, b_.axis], 1)
    b = measure(lay, pos, ax, rng)
    for motion in ("none", "cv"):
        est, posed, st = run_tracker(lay, b, a.t, motion=motion, model=MotionModel(accel=0.05, angular=0.5))
        close = posed & (np.linalg.norm(pos[:, 0] - pos[:, 1], axis=-1) < 0.010)
        err, _ = errors(est, None, pos)  # either label
        near = f"{np.sqrt(np.mean(err[close] ** 2)) * 1e3:.2f} mm" if close.any() else "-"
        print(
            f"  --motion {motion:4s}: identity swaps against the truth {truth_swaps(est, pos)} (frames with the "
            f"magnets >= 10 mm apart); frames without a pose {int(np.count_nonzero(~posed))}; poses while the "
            f"magnets are < 10 mm apart {int(np.count_nonzero(close))}, their RMS error (either label) "
            f"{near}; tracker: {st.summary()}"
        )


def random_accel_path(rng, n, accel, angular, z=0.040):
    """A path the cv model describes: white acceleration of spectral density accel² for the position
    (with a weak pull back over the board) and angular² for the axis on the sphere."""
    dt = 1 / RATE
    p, v = np.array([0.0, 0.0, z]), np.zeros(3)
    u, w = np.array([1.0, 0.0, 0.0]), np.zeros(3)
    out_p, out_u = np.empty((n, 3)), np.empty((n, 3))
    for k in range(n):
        a = rng.normal(size=3) * accel / np.sqrt(dt) - 0.5 * v - 0.5 * (p - [0, 0, z])
        v = v + a * dt
        p = p + v * dt
        alpha = rng.normal(size=3) * angular / np.sqrt(dt)
        w = w + (alpha - (alpha @ u) * u) * dt
        rate = np.linalg.norm(w)
        if rate > 0:
            d = w / rate
            u, w = np.cos(rate * dt) * u + np.sin(rate * dt) * d, rate * (np.cos(rate * dt) * d - np.sin(rate * dt) * u)
        u /= np.linalg.norm(u)
        out_p[k], out_u[k] = p, u
    return out_p, out_u


def smooth_path(rng, n, rate):
    """A random smooth path over the board: each coordinate a sum of four sinusoids of 0.05-0.4 Hz (20 mm
    across, 8 mm in height around 40 mm), the axis swinging about +z by two more (0.05-0.3 Hz)."""
    t = np.arange(n) / rate
    p = np.zeros((n, 3))
    p[:, 2] = 0.040
    for c, amp in ((0, 0.020), (1, 0.020), (2, 0.008)):
        for _ in range(4):
            p[:, c] += amp / 2 * np.sin(2 * np.pi * rng.uniform(0.05, 0.4) * t + rng.uniform(0, 2 * np.pi))
    a = np.zeros((n, 3))
    a[:, 2] = 1.0
    for c in (0, 1):
        for _ in range(3):
            a[:, c] += 0.4 * np.sin(2 * np.pi * rng.uniform(0.05, 0.3) * t + rng.uniform(0, 2 * np.pi))
    return p, a / np.linalg.norm(a, axis=1, keepdims=True)


def filter_section(rng, n, accel, angular):
    """The motion filter and the smoother with the process noise estimated from each recording (no tuning
    flag), on smooth paths at the full rate, at 0.2 µT and at the datasheet noise."""
    rate = 140.0  # the board's full rate
    print(f"\nthe constant-velocity filter and the smoother (K = 1, {n} frames at {rate:g} Hz, first 100 excluded)")
    print("  process noise estimated from each recording (maximum likelihood of the innovations), no flag")
    demo = circle([0, 0, 0.040], 0.030, int(10 * rate), rate_hz=rate)  # the demo's path, 10 s per pass
    reps = -(-n // len(demo))
    paths = {
        "demo circle (0,0,40) r 30 mm, 10 s/pass": (
            np.tile(demo.position, (reps, 1))[:n],
            np.tile(demo.axis, (reps, 1))[:n],
        ),
        "random smooth path": smooth_path(rng, n, rate),
    }
    datasheet = np.array([1.5e-6, 1.5e-6, 2.3e-6])  # OSR 0 / DIG_FILT 2, the firmware's W 4, per axis
    for noise_name, noise in (("0.2 uT", np.full(3, NOISE)), ("datasheet 1.5/2.3 uT", datasheet)):
        lay = Layout.grid(4, 5, 0.030, noise=noise, moment=M, magnets=(MagnetSpec(M),))
        for name, (pos, ax) in paths.items():
            t = np.arange(n) / rate
            b = predict_joint(lay, pos[:, None], ax[:, None], np.full((n, 1), M))
            b = b + rng.normal(size=b.shape) * noise
            sl = slice(100, None)
            single = np.sqrt(np.mean(crlb(lay, pos, ax).position_rms[sl] ** 2))
            t0 = time.perf_counter()
            model = estimate_motion_model(lay, b, t, dt=1 / rate)
            took = time.perf_counter() - t0
            print(f"  {name}, noise {noise_name}: single-frame CRLB RMS {single * 1e3:.3f} mm")
            print(
                f"    estimated accel {model.accel:.3g} m/s^2/sqrt(Hz), angular {np.degrees(model.angular):.3g} "
                f"deg/s^2/sqrt(Hz) in {took:.1f} s"
            )
            for smooth, goal in ((False, 0.7), (True, 0.5)):
                sol, st = track(lay, b, t=t, motion="cv", model=model, dt=1 / rate, smooth=smooth)
                e = np.linalg.norm(sol.position[:, 0] - pos, axis=1)[sl]
                sig = np.sqrt(np.einsum("fii->f", sol.covariance[:, :3, :3]))[sl]
                rms = np.sqrt(np.mean(e**2))
                what = "smoother" if smooth else "filter  "
                print(
                    f"    {what}: RMS error {rms * 1e3:6.3f} mm = {rms / single:5.3f} x single-frame CRLB "
                    f"(goal <= {goal}); RMS error / reported sigma {rms / np.sqrt(np.mean(sig**2)):4.2f} "
                    f"(goal 0.8-1.25); {st.filter_restarts} restarts"
                )
            pcrb, _ = posterior_bound(lay, pos[:, None], ax[:, None], 1 / rate, model)
            pcrb = np.sqrt(np.mean(pcrb[sl, 0] ** 2))
            print(f"    the filter's posterior bound (PCRB) with that model: RMS {pcrb * 1e3:.3f} mm")


def timed(fn, frames):
    lat = np.empty(len(frames))
    for k, f in enumerate(frames):
        t0 = time.perf_counter()
        fn(f)
        lat[k] = time.perf_counter() - t0
    return lat[5:]  # the first frames include the cold start


def cost_section(rng, n):
    print(f"\ncost per frame ({n} frames each, measured interleaved in one loop on this machine)")
    p1 = circle([0, -0.030, 0.035], 0.015, n)
    p2 = circle([0, 0.030, 0.045], 0.015, n)
    lay1, lay2 = layout_k(1), layout_k(2)
    b1 = measure(lay1, p1.position[:, None], p1.axis[:, None], rng)
    b2 = measure(lay2, np.stack([p1.position, p2.position], 1), np.stack([p1.axis, p2.axis], 1), rng)
    # today's single-magnet tracker with the live pipeline's settings (xtol 0.05)
    trackers = {
        "single-magnet Tracker (today)": (Tracker(lay1, xtol=0.05), b1, lambda tr, f: tr.update(f)),
        "K = 2 MultiTracker": (MultiTracker(lay2, xtol=0.05), b2, lambda tr, f: tr.update(f)),
        "K = 1 filtered step (--motion cv)": (
            MultiTracker(lay1, motion="cv", dt=1 / RATE),
            b1,
            lambda tr, f: tr.update(f),
        ),
    }
    lat = {k: np.empty(n) for k in trackers}
    cpu = {k: np.empty(n) for k in trackers}
    names = list(trackers)
    for i in range(n):  # interleaved, so load changes hit all three alike; the order turns each frame
        for name in names[i % 3 :] + names[: i % 3]:
            tr, b, fn = trackers[name]
            c0, t0 = time.thread_time(), time.perf_counter()
            fn(tr, b[i])
            lat[name][i], cpu[name][i] = time.perf_counter() - t0, time.thread_time() - c0
    base = {}
    for label, data in (("wall clock", lat), ("CPU time of this thread (no waiting for a core)", cpu)):
        print(f"  {label}:")
        stats = {k: (np.median(v[5:]), np.percentile(v[5:], 99)) for k, v in data.items()}
        b = base.setdefault(label, stats["single-magnet Tracker (today)"])
        for name, (med, p99) in stats.items():
            print(
                f"    {name:34s} median {med * 1e3:6.3f} ms ({med / b[0]:4.2f} x)  p99 {p99 * 1e3:7.3f} ms  "
                f"(p99 {p99 / b[1]:5.2f} x today's)"
            )
    print("  goals: K = 2 p99 <= 2 x the single-magnet figure; one filtered step p99 <= today's tracking p99")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=2000, help="cold-start frames per K (the issue asks 10,000)")
    ap.add_argument("--track-frames", type=int, default=1500, help="frames per tracking case")
    ap.add_argument("--accel", type=float, default=0.02, help="filter process noise, m/s^2/sqrt(Hz)")
    ap.add_argument("--angular", type=float, default=0.3, help="filter axis process noise, rad/s^2/sqrt(Hz)")
    ap.add_argument("--quick", action="store_true", help="small sizes (a smoke run)")
    ap.add_argument("--seed", type=int, default=13)
    ap.add_argument(
        "--only",
        default=",".join(SECTIONS),
        help=f"comma-separated sections to run, of {', '.join(SECTIONS)} (default all); each draws from its "
        "own random stream, so a section's data do not depend on which others run",
    )
    args = ap.parse_args(argv)
    only = [x.strip() for x in args.only.split(",") if x.strip()]
    unknown = sorted(set(only) - set(SECTIONS))
    if unknown:
        ap.error(f"--only: unknown section(s) {', '.join(unknown)}; choose from {', '.join(SECTIONS)}")
    if args.quick:
        args.frames, args.track_frames = 100, 300
    print(f"layout 4x5 grid, 30 mm pitch; moment {M:.4e} A m^2 each; noise {NOISE * 1e6:g} uT; seed {args.seed}")
    runs = {
        "cold2": lambda rng: cold_section(2, args.frames, rng),
        "cold3": lambda rng: cold_section(3, args.frames, rng),
        "identity": lambda rng: identity_section(rng, args.track_frames),
        "crossing": lambda rng: crossing_section(rng, min(args.track_frames, 500)),
        "filter": lambda rng: filter_section(rng, max(args.track_frames, 1000), args.accel, args.angular),
        "cost": lambda rng: cost_section(rng, args.track_frames),
    }
    for i, name in enumerate(SECTIONS):
        if name in only:
            runs[name](np.random.default_rng([args.seed, i]))


if __name__ == "__main__":
    main()
