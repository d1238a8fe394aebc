"""Studies: the paper's experiments in simulation, Cramér-Rao maps of layouts, and layout design.

  magloc study paper  --out DIR [--quick] [--trials N] [--seed S]
  magloc study layout --layout L [--compare L2 ...] --out DIR [--workspace x0,x1,y0,y1,z0,z1]
  magloc study design --sensors N --out DIR [--candidates plane|planes|shell] [--criterion A|D]
  magloc study settings [--layout L] [--at X,Y,Z] [--windows 1,2,4,8] [--all] [--out FILE.md]

paper/layout/design write DIR/report.md and PNG figures; `design` also writes DIR/layout.toml.
`settings` prints (or writes) a Markdown table: OSR / DIG_FILT / filter window -> cycle rate, noise
per axis (MLX90393 datasheet Rev003, Figures 2 and 3) and the Cramér-Rao bound at one point. Independent trials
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
    p.add_argument(
        "--noise",
        type=float,
        default=None,
        help="sensor noise, µT RMS on every axis (default: the MLX90393 datasheet noise at the layout defaults, "
        "OSR 0 / DIG_FILT 7: 0.60 µT X/Y, 0.90 µT Z)",
    )
    p.add_argument("--compare", nargs="*", type=Path, default=[], help="layouts to compare the design with")
    _workspace_args(p)
    _add_settings(sub)


def _add_settings(sub) -> None:
    p = sub.add_parser(
        "settings",
        help="OSR / DIG_FILT / filter window -> cycle rate, datasheet noise and Cramér-Rao bound; what to choose",
    )
    p.add_argument("--layout", type=Path, default=None, help="layout TOML (default: the built-in 4×5 grid)")
    p.add_argument("--at", default="0,0,40", help="magnet position for the bound, mm (default 0,0,40)")
    p.add_argument("--windows", default="1,2,4,8", help="filter windows W to tabulate (default 1,2,4,8)")
    p.add_argument("--all", action="store_true", help="every setting, not only those worth choosing")
    p.add_argument("--out", type=Path, default=None, help="write the Markdown here instead of stdout")


def _check_positive(name, v):
    if v is not None and not (math.isfinite(v) and v > 0):
        raise InputError(f"Input --{name} must be a positive number; instead received {v!r}.")


def _report_options(args) -> dict:
    """The options the layout and design studies pass on to their report, as given."""
    return {
        "thr_mm": args.threshold_mm,
        "thr_deg": args.threshold_deg,
        "quick": args.quick,
        "workers": args.workers,
        "progress": not args.no_progress,
        "command": args.command_line,
    }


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
    from magloc.localize.fit.crlb import load_solvable_layout
    from magloc.studies.layout_maps import run_layout_study

    paths = [args.layout, *args.compare]
    layouts = [(p.stem, load_solvable_layout(p)) for p in paths]
    names = [n for n, _ in layouts]
    if len(set(names)) != len(names):
        layouts = [(f"{i}_{n}", lay) for i, (n, lay) in enumerate(layouts)]
    _check_positive("threshold-mm", args.threshold_mm)
    _check_positive("threshold-deg", args.threshold_deg)
    ws = _workspace(args, [lay for _, lay in layouts])
    run_layout_study(
        layouts,
        args.out,
        workspace=ws,
        n_axes=args.axes,
        **_report_options(args),
    )
    from magloc.studies.separation import write_separation

    with open(args.out / "report.md", "a", encoding="utf-8") as fh:
        for name, lay in layouts:
            fh.write(write_separation(lay, args.out, ws, args.threshold_mm * MM, name))
    print(args.out / "report.md")
    return 0


def _run_design(args) -> int:
    import numpy as np

    from magloc.layout import DEFAULT_NOISE
    from magloc.localize.fit.crlb import load_solvable_layout
    from magloc.studies.design import candidates, run_design_study
    from magloc.studies.layout_maps import Workspace

    for name in ("extent", "pitch", "radius", "moment", "noise"):
        _check_positive(name, getattr(args, name))
    moment = args.moment
    noise = DEFAULT_NOISE if args.noise is None else np.full(3, args.noise * 1e-6)
    if args.layout is not None:
        ref = load_solvable_layout(args.layout)
        moment, noise = ref.moment, np.median(ref.noise, axis=0)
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
    _, rows = run_design_study(
        args.out,
        cand,
        args.sensors,
        ws,
        candidate_kind=args.candidates,
        n_axes=min(args.axes, 4) if args.quick else min(args.axes, 12),
        moment=moment,
        noise=noise,
        criterion=args.criterion,
        aggregate=args.aggregate,
        compare=[(p.stem, load_solvable_layout(p)) for p in args.compare],
        **_report_options(args),
    )
    print(args.out / "layout.toml")
    print(
        "designed vs others, volume with both bounds under threshold (cm³): "
        + ", ".join(f"{r['layout']}: {r['vol_both_cm3']:.1f}" for r in rows),
        file=sys.stderr,
    )
    return 0


def run(args) -> int:
    if args.study == "settings":  # a table on stdout, no figures
        return _run_settings(args)
    from magloc.studies.common import pyplot

    pyplot()  # every study writes figures: fail before the computation, not after it
    return {"paper": _run_paper, "layout": _run_layout, "design": _run_design}[args.study](args)


def _run_settings(args) -> int:
    from magloc.atomicio import write_text_atomic
    from magloc.device.flash import resolve_layout
    from magloc.studies.settings import settings_markdown
    from magloc.validate import floats

    layout = resolve_layout(args.layout)
    at = floats(args.at, 3, "--at", "X,Y,Z in mm") * MM
    try:
        windows = tuple(int(w) for w in args.windows.split(","))
    except ValueError:
        windows = ()
    if not windows or not all(1 <= w <= 64 for w in windows):
        raise InputError(f"Input --windows must be comma-separated integers 1..64; instead received {args.windows!r}.")
    text = settings_markdown(layout, at, windows, all_rows=args.all, command=args.command_line)
    if args.out is None:
        sys.stdout.write(text)
    else:
        write_text_atomic(args.out, text)
        print(args.out)
    return 0
