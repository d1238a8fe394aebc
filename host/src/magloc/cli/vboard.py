"""Start a virtual board (the real firmware on the MicroPython unix port) and print its serial port.

The board runs the firmware files in DIR/fs (flashed with `magloc flash` or mpremote; the factory
firmware and a config.json for the layout are installed when it is empty) on emulated MLX90393 and
TCA9548A chips, behind a pseudo-terminal. The port path (DIR/ttyVB0, stable across resets) is printed
on stdout, one line; logs go to stderr. The magnet follows --path (mm; default a 30 mm circle 40 mm
above the board, one lap in 20 s, looping); its truth (t in s of the board's clock since boot, mm, unit
axis) is written to DIR/truth.csv. Runs until Ctrl-C or --seconds.

Several magnets: --magnets K gives the layout K named magnets (m1, m2, ...; the layout's own names if it
has K [[magnet]]s), each on its own path (--path once per magnet; default two circles apart); their
fields are summed, the truth has a magnet column, and the layout to track them with is written to
DIR/layout.toml (`magloc run --port DIR/ttyVB0 --layout DIR/layout.toml`).

Path forms: static:X,Y,Z | line:X0,Y0,Z0:X1,Y1,Z1 | circle:CX,CY,CZ:R | grid:... | random:... |
csv:FILE | none (no magnet).

--warmup T0:T1[:S] warms the board from T0 to T1 °C over S seconds of its clock (then holds T1), and gives
every chip an offset and sensitivity drift of its own, drawn in the MLX90393 datasheet's bands
(docs/hardware.md §17; the same --seed draws the same chips): a warm-up recorded with --path none feeds
`magloc calibrate thermal`, one with the magnet shows what the drift does to the poses.
"""

from __future__ import annotations

import sys
import tempfile
import time

DEFAULT_PATH = "circle:0,0,40:30"
# Two magnets 57 mm apart (in phase: the distance holds), 25 mm above the board: each is then found as well
# as one alone (~1.1 mm 1σ at the datasheet noise; higher, the second magnet's 1σ grows to 2-7 mm). They
# start in label order (x ascending: a cold start of equal moments labels them so) and never cross.
DEFAULT_PATHS = ("circle:-20,-20,25:12", "circle:20,20,25:12")


def add_arguments(parser) -> None:
    parser.add_argument(
        "--layout", "-l", default=None, help="layout TOML (default: the built-in 4x5 grid, 30 mm pitch, mux 0x70)"
    )
    parser.add_argument(
        "--path",
        action="append",
        default=None,
        metavar="SPEC",
        help=f"magnet path, mm (default {DEFAULT_PATH}); once per magnet with --magnets "
        f"(default {' and '.join(DEFAULT_PATHS)})",
    )
    parser.add_argument(
        "--magnets",
        type=int,
        default=None,
        metavar="K",
        help="magnets on the board, each on its own --path (default: the layout's, 1 for the built-in one)",
    )
    parser.add_argument("--steps", type=int, default=2000, help="poses of the path (default 2000)")
    parser.add_argument(
        "--rate", type=float, default=100.0, metavar="HZ", help="path steps per second (default 100: 20 s a lap)"
    )
    parser.add_argument("--axis", default="0,0,1", help="magnet axis: X,Y,Z, tangent or random (default 0,0,1)")
    parser.add_argument("--no-loop", action="store_true", help="hold the last pose instead of repeating the path")
    parser.add_argument(
        "--dir",
        default=None,
        help="the board's directory (filesystem DIR/fs, port DIR/ttyVB0; default a temporary one)",
    )
    parser.add_argument(
        "--seconds", type=float, default=None, metavar="S", help="stop after S seconds (default: until Ctrl-C)"
    )
    parser.add_argument(
        "--no-realtime", action="store_true", help="run the board's clock as fast as it can instead of wall time"
    )
    parser.add_argument(
        "--heap",
        default=None,
        metavar="SIZE",
        help="MicroPython heap (default 320k: an RP2040's 160 KB at 64-bit object sizes)",
    )
    parser.add_argument(
        "--noise",
        type=float,
        default=None,
        metavar="UT",
        help="emulated chip noise, µT RMS on every axis (default: the MLX90393 datasheet noise per axis at the "
        "chip's OSR/DIG_FILT, e.g. 3.0 µT X/Y, 4.6 µT Z at OSR 0 / DIG_FILT 2; 0 = off)",
    )
    parser.add_argument("--seed", type=int, default=1, help="noise seed (default 1; also the chips' drift draws)")
    parser.add_argument(
        "--warmup",
        metavar="T0:T1[:S]",
        default=None,
        help="the board warms from T0 to T1 °C over S seconds of its clock (default S: --seconds, else 600), every "
        "chip drifting by its own draw in the datasheet's bands (offset up to ±1000 LSB = ±150 µT X/Y, ±242 µT Z, "
        "sensitivity ±3 %%, at 85 °C); default: 25 °C throughout, no drift",
    )
    parser.add_argument(
        "--drift-shape",
        choices=("quad", "lin"),
        default="quad",
        help="--warmup: the drift's shape between 25 and 85 °C: quad, (ΔT/60 °C)² as the datasheet describes, or "
        "lin, its band's straight line (the worst case near room temperature) (default quad)",
    )


def _axis(text):
    if text in ("tangent", "random"):
        return text
    from magloc.validate import floats

    return floats(text, 3, "--axis", "X,Y,Z, tangent or random").tolist()


def warmup_world(spec: str | None, seconds: float | None, shape: str = "quad") -> dict:
    """The emulator's world keys (firmware/README.md ``vboard`` map) for ``--warmup T0:T1[:S]`` (°C, s)."""
    if spec is None:
        return {}
    from magloc.errors import InputError
    from magloc.validate import floats

    parts = spec.split(":")
    if len(parts) not in (2, 3):
        raise InputError(f"Input --warmup must be T0:T1 or T0:T1:S (°C, °C, s); instead received {spec!r}.")
    t0, t1 = floats(",".join(parts[:2]), 2, "--warmup", "T0:T1[:S], °C and s")
    s = float(floats(parts[2], 1, "--warmup", "T0:T1:S, S in seconds")[0]) if len(parts) == 3 else (seconds or 600.0)
    if not (-40 <= t0 <= 125 and -40 <= t1 <= 125) or not s > 0:
        raise InputError(
            f"Input --warmup must give temperatures in the chip's -40..125 °C and a positive time; instead "
            f"received {spec!r}."
        )
    chip = {"tc_off_lsb": "random", "tc_sens_ppm": "random", "tc_shape": shape}
    return {"temp_c": float(t0), "warm_c": float(t1 - t0), "warm_s": float(s), "chip": chip}


def magnet_paths(layout, paths, magnets):
    """``(layout, paths)``: the layout with ``magnets`` magnets (named m1, m2, ... unless it has that many
    already) and one path spec per magnet (the defaults where none are given)."""
    from magloc.errors import InputError
    from magloc.layout import MagnetSpec

    k = layout.n_magnets if magnets is None else magnets
    if not 1 <= k <= 4:
        raise InputError(f"Input --magnets must be 1 to 4; instead received {k}.")
    if k != layout.n_magnets:
        layout = layout.replace(magnets=tuple(MagnetSpec(layout.moment, name=f"m{i + 1}") for i in range(k)))
    if not paths:
        paths = [DEFAULT_PATH] if k == 1 else list(DEFAULT_PATHS[:k])
        if len(paths) < k:
            raise InputError(f"Input --magnets {k} needs one --path per magnet; instead received none.")
    if len(paths) != k:
        raise InputError(f"Input --path must be given once per magnet ({k}); instead received {len(paths)}.")
    if k > 1 and "none" in paths:
        raise InputError("Input --path none is for a board without a magnet; with --magnets give a path each.")
    return layout, list(paths)


def run(args) -> int:
    from magloc.device import flash as flashing
    from magloc.vboard.board import DEFAULT_HEAP, VirtualBoard

    log = lambda s: print(s, file=sys.stderr, flush=True)  # noqa: E731
    layout = flashing.resolve_layout(args.layout)
    layout, paths = magnet_paths(layout, args.path, args.magnets)
    root = args.dir or tempfile.mkdtemp(prefix="magloc-vboard-")
    path = paths if layout.n_magnets > 1 else None if paths[0] == "none" else paths[0]
    vb = VirtualBoard.create(
        root,
        layout,
        path,
        realtime=not args.no_realtime,
        noise_nt="datasheet" if args.noise is None else int(round(args.noise * 1000)),
        seed=args.seed,
        steps=args.steps,
        rate_hz=args.rate,
        axis=_axis(args.axis),
        loop=not args.no_loop,
        heap=args.heap or DEFAULT_HEAP,
        log=log,
        start=False,
        cpu_model=True,  # the rate a Pico reaches (magloc.vboard.rp2040_figures), not the bus-only rate
        world=warmup_world(args.warmup, args.seconds, args.drift_shape),
    )
    try:
        vb.start()
        print(vb.port, flush=True)
        log(
            f"vboard: {layout.n_sensors} sensors from {layout.source or 'the built-in layout'}; filesystem "
            f"{vb.board_dir}"
        )
        track = ""
        if layout.n_magnets > 1:
            from pathlib import Path

            from magloc.layout import dump_layout

            lay_file = Path(root) / "layout.toml"
            dump_layout(layout, lay_file)
            track = f" --layout {lay_file}"
            log(
                f"vboard: {layout.n_magnets} magnets ({', '.join(layout.magnet_labels)}) on {' and '.join(paths)}; "
                f"track them with `magloc run --port {vb.port} --layout {lay_file}`"
            )
        if vb.truth_path:
            log(
                f"vboard: magnet path {' and '.join(paths)}: {vb.n_steps} steps of {vb.dt_us} us"
                f"{' (looping)' if vb.loop else ''}; "
                f"truth in {vb.truth_path}"
            )
        log(
            f"vboard: try `magloc run --port {vb.port}{track}`, or `magloc flash --port {vb.port} --stay` and then "
            f'`mpremote connect {vb.port} resume exec "print(1)"` (the firmware streams until --stay stops it)'
        )
        t_end = None if args.seconds is None else time.monotonic() + args.seconds
        while t_end is None or time.monotonic() < t_end:
            time.sleep(0.2 if t_end is None else max(0.0, min(0.2, t_end - time.monotonic())))
            if vb.error:
                log(f"vboard: {vb.error}")
    except KeyboardInterrupt:
        log("vboard: stopped (Ctrl-C)")
    finally:
        vb.close()
    return 0
