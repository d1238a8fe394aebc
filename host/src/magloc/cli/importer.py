"""Convert a wide recording (one CSV row per frame: field columns per sensor, pose columns) to samples and truth.

  magloc import REC.csv --layout L.toml --samples S.csv --truth T.csv
      reads the readings of every sensor of the layout from the columns --field-columns names (with {i}
      for the sensor's id; default x{i},y{i},z{i}) in --field-unit (default T), and the magnet's pose
      from --position-columns (in --length-unit, default m) and --axis-columns (a unit vector), and
      writes the samples CSV (µT, sensor axes) and the truth CSV (mm) that `magloc calibrate` and
      `magloc solve` read. A row whose pose cells are all empty has no magnet in it (its truth row is
      left empty). Without --time-column, frame k is at k / --rate s.

The defaults read the public permatracks recording as it is published (41 sensors, field in T, pose in
m: x0,y0,z0,...,x40,y40,z40,mag_x0,mag_y0,mag_z0,mag_mx0,mag_my0,mag_mz0); see docs/realdata.md.
Existing output files are refused unless --force; they are written whole or not at all.
"""

from __future__ import annotations

import sys
from pathlib import Path

from magloc.errors import InputError
from magloc.importer import FIELD_UNITS, LENGTH_UNITS, WideFormat, read_wide
from magloc.localize.fit.crlb import load_solvable_layout
from magloc.tables import write_samples, write_truth

_DEFAULT = WideFormat()


def _names(text: str) -> tuple:
    return tuple(c.strip() for c in text.split(",") if c.strip()) if text else ()


def add_arguments(parser) -> None:
    parser.add_argument("recording", help="the wide CSV file: one row per frame")
    parser.add_argument("--layout", required=True, help="layout TOML file: the sensors (ids, positions, axes)")
    parser.add_argument("--samples", required=True, help="samples CSV to write (µT, sensor axes)")
    parser.add_argument("--truth", help="truth CSV to write (mm, unit axis); needs the pose columns")
    parser.add_argument(
        "--field-columns",
        default=_DEFAULT.field_columns,
        help="the three field columns of a sensor, {i} for its layout id (default: %(default)s)",
    )
    parser.add_argument(
        "--field-unit", choices=tuple(FIELD_UNITS), default=_DEFAULT.field_unit, help="default: %(default)s"
    )
    parser.add_argument(
        "--position-columns",
        default=",".join(_DEFAULT.position_columns),
        help="the magnet's (or tracked point's) x,y,z columns (default: %(default)s)",
    )
    parser.add_argument(
        "--axis-columns",
        default=",".join(_DEFAULT.axis_columns),
        help="its unit axis columns, south to north (default: %(default)s)",
    )
    parser.add_argument("--quaternion-columns", default="", help="optional: the tool's orientation w,x,y,z columns")
    parser.add_argument(
        "--length-unit", choices=tuple(LENGTH_UNITS), default=_DEFAULT.length_unit, help="default: %(default)s"
    )
    parser.add_argument("--time-column", help="time column in s (default: frame k at k / --rate)")
    parser.add_argument("--rate", type=float, default=1.0, help="frames per second without --time-column (default 1)")
    parser.add_argument("--force", action="store_true", help="overwrite existing output files")


def run(args) -> int:
    layout = load_solvable_layout(args.layout)
    fmt = WideFormat(
        field_columns=args.field_columns,
        field_unit=args.field_unit,
        position_columns=_names(args.position_columns) if args.truth else (),
        axis_columns=_names(args.axis_columns) if args.truth else (),
        quaternion_columns=_names(args.quaternion_columns) if args.truth else (),
        length_unit=args.length_unit,
        time_column=args.time_column,
        rate=args.rate,
    )
    outs = [p for p in (args.samples, args.truth) if p]
    if len({Path(p).resolve() for p in outs}) != len(outs) or Path(args.recording).resolve() in {
        Path(p).resolve() for p in outs
    }:
        raise InputError("Input --samples, --truth and the recording must be three different files.")
    for p in outs:
        if Path(p).exists() and not args.force:
            raise InputError(f"{p} exists; give --force to overwrite it.")
    rec = read_wide(args.recording, layout, fmt)  # every check before any output is written
    write_samples(args.samples, rec.t, rec.field, layout.ids)
    if args.truth:
        write_truth(args.truth, rec.t, rec.position, rec.axis, quaternion=rec.quaternion)
    absent = 0 if rec.position is None else int((~(rec.position == rec.position).all(axis=1)).sum())
    print(
        f"magloc import: {len(rec.t)} frames of {layout.n_sensors} sensors -> {args.samples}"
        + (
            f", truth -> {args.truth}" + (f" ({absent} frames without the magnet)" if absent else "")
            if args.truth
            else ""
        ),
        file=sys.stderr,
    )
    return 0
