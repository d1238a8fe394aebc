"""Finite magnets (issue 12, item 4): the cost of a cylinder and a cuboid solve against a dipole solve,
and the close-range accuracy.

Cost. The 4×5 board, poses 12–25 mm above it (axis anywhere), each model's exact field plus the board's
noise; the three models see the same poses and the same noise draws. Three kinds of solve, each timed
interleaved (dipole, cylinder, cuboid, in a rotating order, one after the other, many repetitions):

- **lm**: `levenberg_marquardt` of all F frames at once from a start 1 mm off (the solver's core);
- **batch**: `solve(mode="batch")` of the frames: cold start (the same dipole grid search for every
  model) then LM from its candidates, with the acceptance tests;
- **track**: `Tracker.update`, one frame at a time along a smooth path (what `run`, `replay` and
  `solve --mode track` do), warm-started from the previous pose; timed per block of frames (a single
  frame is under a millisecond, and this shared machine preempts for several), the three trackers
  taking turns block by block along the same path.

For each repetition (lm, batch) or block (track) the ratio of a finite model's time to the dipole's
time measured next to it is taken; the median and p90 of those ratios are printed beside the goal
(≤ 3×), with the median times (per frame for track).

Accuracy. A 5 × 5 mm cylinder (and a cuboid of the same volume and length, square section) 12–25 mm
above the board, its exact field plus noise, solved with the matching model (and, for contrast, with
the dipole model): RMS position error over RMS Cramér-Rao bound at the true poses (goal ≤ 1.2×).

Usage: python benchmarks/finite.py [--frames 400] [--reps 20] [--blocks 20] [--block 25] [--seed 12]
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "host" / "src"))

from magloc.layout import load_layout  # noqa: E402
from magloc.localize.fit.crlb import crlb  # noqa: E402
from magloc.localize.fit.magnet_models import MagnetSpec, magnet_field  # noqa: E402
from magloc.localize.fit.solver import levenberg_marquardt
from magloc.localize.solving import solve  # noqa: E402
from magloc.localize.tracking.tracker import Tracker

GRID = Path(__file__).resolve().parents[1] / "host" / "src" / "magloc" / "data" / "grid4x5.toml"
MOMENT = 0.1  # A·m²: a 5 × 5 mm N45-class cylinder
SPECS = {
    "dipole": MagnetSpec(MOMENT),
    "cylinder": MagnetSpec(MOMENT, "cylinder", (5e-3, 5e-3)),
    "cuboid": MagnetSpec(MOMENT, "cuboid", (np.sqrt(np.pi) * 2.5e-3, np.sqrt(np.pi) * 2.5e-3, 5e-3)),
}
GOAL_COST, GOAL_ACCURACY = 3.0, 1.2


def layouts():
    base = load_layout(GRID)
    return {name: base.replace(magnets=(spec,), moment=MOMENT) for name, spec in SPECS.items()}


def random_poses(rng, n, xy=0.04, z=(0.012, 0.025)):
    """Poses uniform in a box above the board, the axis uniform on the sphere."""
    p = np.column_stack([rng.uniform(-xy, xy, (n, 2)), rng.uniform(z[0], z[1], n)])
    a = rng.normal(size=(n, 3))
    return p, a / np.linalg.norm(a, axis=1, keepdims=True)


def path_poses(n):
    """A smooth path 12–25 mm above the board (a Lissajous figure, the axis turning slowly)."""
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    p = np.column_stack([0.03 * np.sin(t), 0.025 * np.sin(2 * t), 0.0185 + 0.0065 * np.cos(3 * t)])
    a = np.column_stack([0.6 * np.cos(t), 0.6 * np.sin(t), -np.ones(n)])
    return p, a / np.linalg.norm(a, axis=1, keepdims=True)


def fields(lays, P, A, rng):
    """Each model's exact field at the poses, plus the same noise draw for all (F, S, 3) T."""
    base = lays["dipole"]
    noise = rng.normal(size=(len(P), base.n_sensors, 3)) * base.noise[None]
    return {name: magnet_field(lay.magnet, lay.positions, P, A) + noise for name, lay in lays.items()}


def interleaved(names, reps, run):
    """``run(name, i)`` for every name in a rotating order, ``reps`` times: seconds (reps, len(names))."""
    t = np.zeros((reps, len(names)))
    for i in range(reps):
        for j in np.roll(np.arange(len(names)), i):
            t0 = time.perf_counter()
            run(names[j], i)
            t[i, j] = time.perf_counter() - t0
    return t


def report(label, names, t, unit=1e3, unit_name="ms"):
    """Median times and the median / p90 of each model's time over the dipole's, side by side."""
    med = np.median(t, axis=0)
    ratio = t[:, 1:] / t[:, :1]
    cells = [f"{n} {m * unit:.2f} {unit_name}" for n, m in zip(names, med)]
    print(f"  {label}: median {', '.join(cells)}")
    for j, n in enumerate(names[1:]):
        q50, q90 = np.median(ratio[:, j]), np.percentile(ratio[:, j], 90)
        ok = "OK" if q90 <= GOAL_COST else "MISSED"
        print(f"    {n} / dipole: median {q50:.2f}×, p90 {q90:.2f}× (goal ≤ {GOAL_COST:.0f}×): {ok}")


def cost(lays, seed, frames, reps, blocks, block):
    names = list(lays)
    rng = np.random.default_rng(seed)
    P, A = random_poses(rng, frames)
    data = fields(lays, P, A, rng)
    start = P + rng.normal(size=P.shape) * 1e-3
    print(f"cost: {frames} frames, 4×5 board, 12–25 mm; {reps} interleaved repetitions")
    iters = {}

    def lm(name, i):
        iters[name] = levenberg_marquardt(lays[name], data[name], start, A).iterations.mean()

    report("lm (all frames from 1 mm off)", names, interleaved(names, reps, lm))
    print("    mean iterations: " + ", ".join(f"{n} {iters[n]:.2f}" for n in names))
    nb = max(1, frames // 4)
    report(
        f"batch (solve, cold start, {nb} frames)",
        names,
        interleaved(names, max(3, reps // 4), lambda n, i: solve(lays[n], data[n][:nb], mode="batch")),
    )
    Pt, At = path_poses(blocks * block + 1)
    track = fields(lays, Pt, At, rng)
    trackers = {n: Tracker(lays[n]) for n in names}
    for n in names:  # the first frame is a cold start: not part of the per-frame figure
        trackers[n].update(track[n][0])

    def run_block(name, i):
        for f in range(1 + i * block, 1 + (i + 1) * block):
            trackers[name].update(track[name][f])

    t = interleaved(names, blocks, run_block) / block
    report(f"track (Tracker.update, {blocks} blocks of {block} frames), per frame", names, t)


def accuracy(lays, seed, frames):
    """RMS error / RMS bound of each finite model on its own exact field; the dipole model beside."""
    rng = np.random.default_rng(seed + 1)
    P, A = random_poses(rng, frames)
    data = fields(lays, P, A, rng)
    start = P + rng.normal(size=P.shape) * 1e-3
    print(f"accuracy: {frames} frames, exact field + {lays['dipole'].noise[0, 0] * 1e6:.2f} µT noise")
    out = {}
    for name in ("cylinder", "cuboid"):
        lay = lays[name]
        bound = np.sqrt(np.mean(crlb(lay, P, A).position_rms ** 2))
        for model in (name, "dipole"):
            sol = levenberg_marquardt(lays[model], data[name], start, A, max_iter=50)
            rms = np.sqrt(np.mean(np.sum((sol.position - P) ** 2, axis=1)))
            out[(name, model)] = rms / bound
            verdict = f" (goal ≤ {GOAL_ACCURACY}×): {'OK' if rms / bound <= GOAL_ACCURACY else 'MISSED'}"
            print(
                f"  {name} field, model = {model:<8}: RMS error {rms * 1e3:.4f} mm = {rms / bound:.2f}× the bound "
                f"({bound * 1e3:.4f} mm){verdict if model == name else ''}"
            )
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--frames", type=int, default=400)
    ap.add_argument("--reps", type=int, default=20)
    ap.add_argument("--blocks", type=int, default=20, help="track: blocks of frames timed")
    ap.add_argument("--block", type=int, default=25, help="track: frames per block")
    ap.add_argument("--seed", type=int, default=12)
    args = ap.parse_args()
    lays = layouts()
    accuracy(lays, args.seed, args.frames)
    cost(lays, args.seed, args.frames, args.reps, args.blocks, args.block)
    return 0


if __name__ == "__main__":
    sys.exit(main())
