"""Studies: the paper's experiments in simulation, Cramér-Rao maps of layouts, and layout design.

  magloc study paper  --out DIR [--quick] [--trials N] [--seed S]
  magloc study layout --layout L [--compare L2 ...] --out DIR [--workspace x0,x1,y0,y1,z0,z1]
  magloc study design --sensors N --out DIR [--candidates plane|planes|shell] [--criterion A|D]

Each writes DIR/report.md and PNG figures; `design` also writes DIR/layout.toml. Independent trials
run on the local cores (--workers) with a progress bar on stderr; results depend only on --seed.
Lengths on the command line are in mm, noise in µT.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from magloc.errors import InputError

MM = 1e-3


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", required=True, type=Path, help="output directory (created)")
    p.add_argument("--quick", action="store_true", help="a small, fast version (for tests)")
    p.add_argument("--workers", type=int, default=None, help="worker processes (default: all local cores)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")


def _workspace_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--workspace", help="x0,x1,y0,y1,z0,z1 in mm (default: over the sensors, 10-100 mm above)")
    p.add_argument("--step", type=float, default=None, help="workspace grid step, mm (default 5; 20 with --quick)")
    p.add_argument("--axes", type=int, default=32, help="magnet axes for the worst case (default 32; 8 with --quick)")
    p.add_argument("--threshold-mm", type=float, default=1.0, help="position bound threshold, mm (default 1)")
    p.add_argument("--threshold-deg", type=float, default=1.0, help="angle bound threshold, degrees (default 1)")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="study", metavar="STUDY", required=True)
    p = sub.add_parser("paper", help="the paper's experiments 1-3 and the filter experiment, with the bound")
    _common(p)
    p.add_argument(
        "--trials", type=int, default=None, help="readings per case (default 25, the paper's; 6 with --quick)"
    )
    p.add_argument("--seed", type=int, default=1)

    p = sub.add_parser("layout", help="Cramér-Rao maps of a layout over a workspace; compare layouts")
    _common(p)
    p.add_argument("--layout", required=True, type=Path, help="layout TOML")
    p.add_argument("--compare", nargs="*", type=Path, default=[], help="further layouts to compare")
    _workspace_args(p)

    p = sub.add_parser("design", help="choose sensor positions from candidates to minimize a Fisher criterion")
    _common(p)
    p.add_argument("--sensors", type=int, required=True, help="number of sensors to place")
    p.add_argument("--candidates", choices=("plane", "planes", "shell"), default="plane")
    p.add_argument("--extent", type=float, default=120.0, help="candidate grid width, mm (plane/planes)")
    p.add_argument("--pitch", type=float, default=10.0, help="candidate grid pitch, mm (plane/planes)")
    p.add_argument("--planes", default="0,-20", help="candidate plane heights, mm, comma-separated (planes)")
    p.add_argument("--radius", type=float, default=80.0, help="shell radius around the workspace centre, mm")
    p.add_argument("--shell-points", type=int, default=200, help="candidate points on the shell")
    p.add_argument("--criterion", choices=("A", "D"), default="A", help="A: position variance; D: log det")
    p.add_argument("--aggregate", choices=("mean", "worst"), default="mean", help="over the target poses")
    p.add_argument("--layout", type=Path, default=None, help="take magnet moment and sensor noise from this layout")
    p.add_argument("--moment", type=float, default=6.5e-3, help="magnet moment, A·m² (default 6.5e-3)")
    p.add_argument("--noise", type=float, default=0.2, help="sensor noise, µT RMS per axis (default 0.2)")
    p.add_argument("--compare", nargs="*", type=Path, default=[], help="layouts to compare the design with")
    _workspace_args(p)


def _check_positive(name, v):
    if v is not None and not (math.isfinite(v) and v > 0):
        raise InputError(f"Input --{name} must be a positive number; instead received {v!r}.")


def _run_paper(args) -> int:
    from magloc.studies.paper import run_paper_study

    if args.trials is not None and args.trials < 2:
        raise InputError(f"Input --trials must be at least 2; instead received {args.trials!r}.")
    run_paper_study(
        args.out,
        quick=args.quick,
        trials=args.trials,
        seed=args.seed,
        workers=args.workers,
        progress=not args.no_progress,
    )
    print(args.out / "report.md")
    return 0


def _workspace(args, layouts):
    from magloc.studies.layout_maps import Workspace, default_workspace

    step = args.step if args.step is not None else (20.0 if args.quick else 5.0)
    _check_positive("step", step)
    if args.workspace:
        return Workspace.parse(args.workspace, step)
    return default_workspace(layouts, step=step * MM)


def _run_layout(args) -> int:
    from magloc.layout import load_layout
    from magloc.studies.layout_maps import run_layout_study

    paths = [args.layout, *args.compare]
    layouts = [(p.stem, load_layout(p)) for p in paths]
    names = [n for n, _ in layouts]
    if len(set(names)) != len(names):
        layouts = [(f"{i}_{n}", lay) for i, (n, lay) in enumerate(layouts)]
    _check_positive("threshold-mm", args.threshold_mm)
    _check_positive("threshold-deg", args.threshold_deg)
    ws = _workspace(args, [lay for _, lay in layouts])
    cmd = "magloc study layout " + " ".join(sys.argv[3:]) if len(sys.argv) > 3 else "magloc study layout"
    run_layout_study(
        layouts,
        args.out,
        workspace=ws,
        thr_mm=args.threshold_mm,
        thr_deg=args.threshold_deg,
        n_axes=args.axes,
        quick=args.quick,
        workers=args.workers,
        progress=not args.no_progress,
        command=cmd,
    )
    print(args.out / "report.md")
    return 0


def _run_design(args) -> int:
    import numpy as np

    from magloc.layout import Layout, dump_layout, load_layout
    from magloc.studies.design import candidates, evaluate, greedy_design, target_poses
    from magloc.studies.layout_maps import Workspace, run_layout_study

    for name in ("extent", "pitch", "radius", "moment", "noise"):
        _check_positive(name, getattr(args, name))
    moment, noise = args.moment, args.noise * 1e-6
    if args.layout is not None:
        ref = load_layout(args.layout)
        moment, noise = ref.moment, float(np.median(ref.noise))
    try:
        planes = tuple(float(z) * MM for z in args.planes.split(","))
    except ValueError:
        raise InputError(
            f"Input --planes must be comma-separated heights in mm; instead received {args.planes!r}."
        ) from None
    step = args.step if args.step is not None else (20.0 if args.quick else 10.0)
    if args.workspace:
        ws = Workspace.parse(args.workspace, step)
    else:  # default target: a box 10-60 mm above the candidate area's central part
        half = args.extent / 2 * 0.6
        ws = Workspace.parse(f"{-half},{half},{-half},{half},10,60", step)
    center = tuple((np.array(ws.lo) + np.array(ws.hi)) / 2)
    cand = candidates(
        args.candidates,
        extent=args.extent * MM,
        pitch=args.pitch * MM,
        planes=planes,
        radius=args.radius * MM,
        n_shell=args.shell_points,
        center=(center[0], center[1], ws.lo[2]),
    )
    n_axes = min(args.axes, 4) if args.quick else min(args.axes, 12)
    poses = target_poses(ws, n_axes)
    res = greedy_design(
        cand,
        args.sensors,
        poses,
        moment=moment,
        noise=noise,
        criterion=args.criterion,
        aggregate=args.aggregate,
        progress=not args.no_progress,
    )
    lay = Layout(
        ids=np.arange(args.sensors), positions=res.positions, noise=np.full(args.sensors, noise), moment=moment
    )
    args.out.mkdir(parents=True, exist_ok=True)
    dump_layout(lay, args.out / "layout.toml")
    compare = [("designed", lay)] + [(p.stem, load_layout(p)) for p in args.compare]
    if args.candidates == "plane":  # baseline: the most nearly square regular grid with the same count
        nx = max(d for d in range(1, int(math.isqrt(args.sensors)) + 1) if args.sensors % d == 0)
        ny = args.sensors // nx
        if nx > 1:
            pitch = (ws.hi[0] - ws.lo[0]) / (ny - 1) if ny > 1 else 0.03
            compare.append(
                (f"grid {nx}x{ny} ({pitch / MM:.0f} mm)", Layout.grid(nx, ny, pitch, moment=moment, noise=noise))
            )
    rows = run_layout_study(
        compare,
        args.out,
        workspace=Workspace(ws.lo, ws.hi, ws.step),
        thr_mm=args.threshold_mm,
        thr_deg=args.threshold_deg,
        n_axes=args.axes,
        quick=args.quick,
        workers=args.workers,
        progress=not args.no_progress,
        title=f"Designed layout: {args.sensors} sensors, {args.criterion}-optimal "
        f"({args.aggregate} over the target), candidates: {args.candidates}",
        command="magloc study design " + " ".join(sys.argv[3:]),
    )
    unit = "mm RMS" if args.criterion == "A" else "−log det"
    hist = [math.sqrt(h) / MM if args.criterion == "A" else h for h in res.history]
    extra = [
        "",
        "## Design",
        "",
        f"Candidates: {len(cand)} ({args.candidates}); target: {ws.describe()} × {n_axes} axes "
        f"({len(poses[0])} poses); moment {moment:.3g} A·m², noise {noise * 1e6:.3g} µT.",
        f"Criterion after each greedy addition ({unit}): " + ", ".join(f"{h:.3g}" for h in hist[: args.sensors]),
        f"Exchange pass: {res.exchange_swaps} swaps, final {hist[-1]:.3g}.",
        "",
        f"The criterion ({unit}, {args.aggregate} over the target poses) for each compared layout: "
        + ", ".join(
            f"{n}: {_crit_value(evaluate(lay_, poses, args.criterion, args.aggregate), args.criterion):.3g}"
            for n, lay_ in compare
        )
        + ".",
        "",
        "Chosen positions (mm): " + "; ".join(",".join(f"{v:.0f}" for v in p / MM) for p in res.positions),
        "",
        "The layout is in `layout.toml` (no wiring; add `channel`/`address` before `magloc flash`).",
    ]
    with open(args.out / "report.md", "a", encoding="utf-8") as fh:
        fh.write("\n".join(extra) + "\n")
    print(args.out / "layout.toml")
    print(
        "designed vs others, volume with both bounds under threshold (cm³): "
        + ", ".join(f"{r['layout']}: {r['vol_both_cm3']:.1f}" for r in rows),
        file=sys.stderr,
    )
    return 0


def _crit_value(v: float, criterion: str) -> float:
    return math.sqrt(v) / MM if criterion == "A" else v


def run(args) -> int:
    return {"paper": _run_paper, "layout": _run_layout, "design": _run_design}[args.study](args)
