"""Simulate a recording: magnet path + layout -> MLX90393 samples CSV (µT) and truth CSV (mm).

  magloc simulate --layout L --path static:0,0,30 --steps 200 --out samples.csv --truth truth.csv
  magloc simulate --layout L --path circle:0,0,40:30 --axis tangent --steps 500 --filter 4 --magnet cylinder

Path forms (mm): static:X,Y,Z | line:X0,Y0,Z0:X1,Y1,Z1 | circle:CX,CY,CZ:R | grid:X0,X1,NX:Y0,Y1,NY:Z0,Z1,NZ |
random:X0,Y0,Z0:X1,Y1,Z1 | csv:TRUTH.csv. A layout with K magnets takes K --path options (and one
--axis for all, or K), in the order of its [[magnet]] tables; the truth CSV is then in long format
(`magnet` column). The MLX90393 settings come from the layout's [array.mlx]
table unless given. The noise per OSR / DIG_FILT, X/Y and Z apart, is the MLX90393 datasheet's (Rev003,
Figures 2 and 3) as read off its plots (about ±10 %); the settings between and beyond the points read
are interpolated or extrapolated, and none is measured on hardware yet (magloc.noise says which value
is which). --noise replaces it with one figure. The same --seed gives the same files.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from magloc.errors import InputError
from magloc.validate import floats


def _vec3(text: str, name: str) -> np.ndarray:
    return floats(text, 3, f"--{name}", "three comma-separated numbers")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--layout", required=True, type=Path, help="layout TOML")
    parser.add_argument(
        "--path", required=True, action="append", help="magnet path (forms above; mm); once per magnet of the layout"
    )
    parser.add_argument("--steps", type=int, default=100, help="samples (static, line, circle, random)")
    parser.add_argument("--rate", type=float, default=50.0, help="sample rate, Hz (default 50)")
    parser.add_argument("--repeat", type=int, default=1, help="hold each pose for this many samples")
    parser.add_argument(
        "--axis",
        action="append",
        default=None,
        help="magnet axis MX,MY,MZ, 'random' or 'tangent' (circle); once, or once per --path (default 0,0,1)",
    )
    parser.add_argument(
        "--magnet",
        choices=("layout", "dipole", "cylinder"),
        default="layout",
        help="the layout's [magnet] model (default), a point dipole, or magpylib's finite cylinder",
    )
    parser.add_argument("--filter", type=int, default=None, help="firmware moving-average window W (default: layout's)")
    for key in ("gain_sel", "res", "osr", "dig_filt"):
        parser.add_argument(f"--{key.replace('_', '-')}", type=int, default=None, help=f"MLX90393 {key.upper()}")
    parser.add_argument(
        "--noise",
        type=float,
        default=None,
        help="RMS noise per axis, µT, at every setting (default: the datasheet's per OSR/DIG_FILT, read off its plots)",
    )
    parser.add_argument("--earth", default=None, help="uniform background BX,BY,BZ in µT (array frame), or 'default'")
    parser.add_argument("--offset", type=float, default=0.0, help="per-sensor offset errors, µT RMS")
    parser.add_argument("--gain-error", type=float, default=0.0, help="per-sensor gain errors, relative RMS")
    parser.add_argument("--placement", type=float, default=0.0, help="per-sensor placement errors, mm RMS")
    parser.add_argument(
        "--tilt", type=float, default=0.0, help="per-sensor mounting rotation errors, degrees RMS of the angle"
    )
    g = parser.add_argument_group(
        "a tracked set-up (any of these: each sensor's layout noise, Gaussian, no MLX90393 model; the truth is the "
        "reference's tracked point and axis in its frame)"
    )
    g.add_argument("--registration", default=None, metavar="DEG,MM", help="array → reference rotation and shift")
    g.add_argument("--tool-offset", type=float, default=0.0, help="tracked point ahead of the magnet centre, mm")
    g.add_argument("--tool-across", type=float, default=0.0, help="tracked point off the axis, mm")
    g.add_argument("--tool-tilt", type=float, default=0.0, help="magnetic axis tilted from the tracked axis, degrees")
    g.add_argument("--cross-axis", type=float, default=0.0, help="per-sensor cross-axis sensitivity, relative RMS")
    g.add_argument("--drift", type=float, default=0.0, help="slow drift shared by each sensor group, µT RMS")
    g.add_argument("--moment-error", type=float, default=0.0, help="true moment / layout moment − 1")
    g.add_argument("--layout-noise", action="store_true", help="only this: each sensor's noise from the layout")
    g.add_argument(
        "--tool-roll",
        type=float,
        default=0.0,
        help="the tool's turn about its axis, degrees RMS frame to frame (else it swings without twisting)",
    )
    g.add_argument("--tool-orientation", action="store_true", help="write the tool's orientation qw,qx,qy,qz too")
    g.add_argument(
        "--kind-gain",
        action="append",
        default=None,
        metavar="GROUP:GX,GY,GZ",
        help="a sensor kind's gain per axis on top of --gain-error, e.g. lis:1,1,0.94 (repeatable)",
    )
    parser.add_argument("--seed", type=int, default=0, help="random seed (noise, errors, random paths)")
    parser.add_argument("--noiseless", action="store_true", help="no noise (quantization and saturation remain)")
    parser.add_argument("--out", default="-", help="samples CSV (default stdout)")
    parser.add_argument("--truth", default=None, help="truth CSV to write")


def run(args) -> int:
    from magloc.localize.fit.crlb import load_solvable_layout
    from magloc.sim import (
        EARTH_FIELD,
        NoiseTable,
        SensorErrors,
        parse_path,
        sensor_config,
        simulate,
        write_simulation,
    )

    layout = load_solvable_layout(args.layout)
    if args.steps < 1 or args.repeat < 1:
        raise InputError(
            f"Input --steps and --repeat must be positive; instead received {args.steps!r}, {args.repeat!r}."
        )
    rng = np.random.default_rng(np.random.SeedSequence([args.seed, 1]))
    K = layout.n_magnets
    if len(args.path) != K:
        raise InputError(
            f"Input --path must be given once per magnet of the layout ({K}); instead received {len(args.path)}."
        )
    axes = args.axis or ["0,0,1"]
    if len(axes) not in (1, K):
        raise InputError(f"Input --axis must be given once or {K} times; instead received {len(axes)}.")
    axes = axes * K if len(axes) == 1 else axes
    paths = []
    for spec, ax in zip(args.path, axes, strict=True):
        axis = ax if ax in ("random", "tangent") else _vec3(ax, "axis")
        p = parse_path(spec, args.steps, args.rate, axis, rng)
        paths.append(p.repeat(args.repeat, args.rate) if args.repeat > 1 else p)
    if len({len(p) for p in paths}) != 1:
        raise InputError(
            f"Input --path options must give paths of one length; instead received {[len(p) for p in paths]}."
        )
    path = paths[0] if K == 1 else paths
    if _tracked(args):
        if K != 1:
            raise InputError(f"Input layout for a tracked set-up must have one magnet; instead received {K}.")
        return _run_tracked(args, layout, path)
    noise = None if args.noise is None else NoiseTable.constant(args.noise)
    base = sensor_config(layout, noise)
    overrides = {k: getattr(args, k) for k in ("gain_sel", "res", "osr", "dig_filt") if getattr(args, k) is not None}
    config = type(base)(
        **{**{f: getattr(base, f) for f in ("gain_sel", "res", "osr", "dig_filt", "noise")}, **overrides}
    )
    window = args.filter if args.filter is not None else int((layout.array or {}).get("filter", 1))
    earth = None
    if args.earth == "default":
        earth = EARTH_FIELD
    elif args.earth is not None:
        earth = _vec3(args.earth, "earth") * 1e-6
    errors = None
    if any((args.offset, args.gain_error, args.placement, args.tilt)):
        rng = np.random.default_rng(np.random.SeedSequence([args.seed, 2]))
        errors = SensorErrors.random(layout.n_sensors, rng, _error_sizes(args))
    seed = None if args.noiseless else int(np.random.SeedSequence([args.seed, 3]).generate_state(1)[0])
    sim = simulate(layout, path, args.magnet, config=config, window=window, errors=errors, earth=earth, seed=seed)
    write_simulation(sim, layout, args.out, args.truth)
    n_sat = int(sim.saturated.sum())
    print(
        f"simulate: {len(paths[0])} samples × {layout.n_sensors} sensors × {K} magnet(s), W = {window}, "
        f"lsb {sim.config.sensitivity[0]:.3g}/{sim.config.sensitivity[2]:.3g} µT, noise "
        f"{sim.config.sigma_ut[0]:.3g} µT; {n_sat} saturated sensor-samples",
        file=sys.stderr,
    )
    return 0


def _tracked(args) -> bool:
    keys = ("registration", "tool_offset", "tool_across", "tool_tilt", "cross_axis", "drift", "moment_error")
    keys += ("tool_roll", "tool_orientation", "kind_gain")
    return args.layout_noise or any(getattr(args, k) for k in keys)


def _error_sizes(args):
    """The error options of both set-ups (plain and tracked), as one :class:`magloc.sim.ErrorSizes`."""
    from magloc.sim import ErrorSizes

    reg = (0.0, 0.0) if args.registration is None else floats(args.registration, 2, "--registration", "DEG,MM")
    return ErrorSizes(
        offset_ut=args.offset,
        gain=args.gain_error,
        position_mm=args.placement,
        misalignment_deg=args.tilt,
        cross_axis=args.cross_axis,
        registration_deg=reg[0],
        registration_mm=reg[1],
        along_mm=args.tool_offset,
        across_mm=args.tool_across,
        tilt_deg=args.tool_tilt,
        moment=args.moment_error,
        drift_ut=args.drift,
    )


def _kind_gains(specs, layout, errors):
    """``errors`` with each ``GROUP:GX,GY,GZ`` of --kind-gain scaling that sensor kind's axes."""
    import dataclasses

    matrix = errors.matrix.copy()
    for spec in specs:
        group, _, gains = spec.partition(":")
        if layout.groups is None or group not in layout.group_names:
            names = ", ".join(layout.group_names) if layout.groups is not None else "none: no sensor has a group"
            raise InputError(
                f"Input --kind-gain group must be one of the layout's groups ({names}); instead received {spec!r}."
            )
        g = floats(gains, 3, "--kind-gain", "GROUP:GX,GY,GZ with three positive gains")
        if np.any(g <= 0):
            raise InputError(f"Input --kind-gain gains must be positive; instead received {spec!r}.")
        rows = layout.group_index == layout.group_names.index(group)
        matrix[rows] = g[:, None] * matrix[rows]  # diag(g) A_s: the kind's axes read g times the field
    return dataclasses.replace(errors, matrix=matrix)


def _run_tracked(args, layout, path) -> int:
    """The tracked set-up of :mod:`magloc.sim.tracked`: samples and the reference's truth."""
    from magloc import tables
    from magloc.sim.tracked import SetupErrors, simulate_tracked

    rng = np.random.default_rng(np.random.SeedSequence([args.seed, 2]))
    errors = SetupErrors.random(layout.n_sensors, rng, _error_sizes(args))
    errors = _kind_gains(args.kind_gain or (), layout, errors)
    noise_rng = np.random.default_rng(np.random.SeedSequence([args.seed, 3]))
    rec = simulate_tracked(
        layout, path.position, path.axis, errors, noise_rng, noiseless=args.noiseless, roll_deg=args.tool_roll
    )
    t = path.t
    tables.write_samples(args.out, t, rec.field, layout.ids)
    if args.truth is not None:
        q = rec.quaternion if args.tool_orientation else None
        tables.write_truth(args.truth, t, rec.point, rec.axis, quaternion=q)
    print(
        f"simulate: {len(t)} samples × {layout.n_sensors} sensors, tracked set-up (layout noise "
        f"{layout.noise.min() * 1e6:.3g}–{layout.noise.max() * 1e6:.3g} µT)",
        file=sys.stderr,
    )
    return 0
