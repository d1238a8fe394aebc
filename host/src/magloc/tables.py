"""CSV files at the localization edge: samples (µT), poses and truth (mm, unit axis).

* **Samples**: ``t,s<id>_bx,s<id>_by,s<id>_bz,...`` — t in s, field in µT in each sensor's axes, one
  row per cycle, three columns for every sensor of the layout (other columns are ignored). An empty
  cell or ``nan`` is a missing value. Optionally ``s<id>_t`` for every sensor: its temperature in °C (for
  ``magloc solve --thermal``); an empty cell holds the sensor's last temperature (the board reads it every
  ``temp_every`` cycles), and before its first one the temperature is unknown.
* **Poses** (written by ``magloc solve``): ``t,x,y,z,mx,my,mz,sigma_pos,sigma_angle,residual_rms,
  iterations,converged,moment,chi2,status`` — mm, unit axis south→north, 1σ RMS position (mm) and
  angle (deg) uncertainty, residual RMS (µT), moment (A·m²), weighted chi², status code
  (:data:`magloc.localize.fit.solver.TERMINATION_MESSAGES`). Frames whose fit failed have ``converged = 0`` and
  ``nan`` pose and uncertainties.
* **Truth**: ``t,x,y,z,mx,my,mz`` (mm, axis normalized on reading), optionally ``qw,qx,qy,qz``: the
  tracked tool's orientation (body → reference; for a calibration's across-axis tool offset). A row
  with every pose cell empty is a frame without the magnet (a calibration uses it for the offsets). With a
  calibration against a reference, x,y,z is the reference's tracked point and mx,my,mz its tracked axis.
* **Several magnets** (a layout with K > 1 magnets, or a named magnet): poses and truth are in
  *long* format, one row per frame and magnet, with a ``magnet`` column after ``t`` that holds the
  magnet's name from the layout, or its index from 0 when it has none. A joint fit's rows also
  carry ``inflation`` (how much the other magnets inflate this one's position uncertainty; status
  -4 when the magnets are too close to separate).

Lines starting with ``#`` are comments; the writers put one stating the units first. Every reading
error names the file, the line and the column.
"""

from __future__ import annotations

import contextlib
import csv
import io
import math
import re
import sys
from dataclasses import dataclass

import numpy as np

from magloc.atomicio import atomic_output
from magloc.errors import InputError
from magloc.layout import Layout

__all__ = [
    "MULTI_POSE_COLUMNS",
    "POSE_COLUMNS",
    "POSE_DECIMALS",
    "ROWS",
    "Samples",
    "Truth",
    "iter_samples",
    "parse_floats",
    "pose_edge",
    "read_poses",
    "read_samples",
    "read_table",
    "read_truth",
    "read_truth_multi",
    "hold_last",
    "write_poses",
    "write_samples",
    "write_truth",
]

_SENSOR_COL = re.compile(r"^s(\d+)_b([xyz])$")
_TEMP_COL = re.compile(r"^s(\d+)_t$")
POSE_COLUMNS = (
    "t",
    "x",
    "y",
    "z",
    "mx",
    "my",
    "mz",
    "sigma_pos",
    "sigma_angle",
    "residual_rms",
    "iterations",
    "converged",
    "moment",
    "chi2",
    "status",
)
MULTI_POSE_COLUMNS = ("t", "magnet", *POSE_COLUMNS[1:], "inflation")
#: The pose cells of :func:`pose_edge` and their decimals (mm, unit axis, mm, degrees).
POSE_DECIMALS = (("x", 5), ("y", 5), ("z", 5), ("mx", 7), ("my", 7), ("mz", 7), ("sigma_pos", 5), ("sigma_angle", 5))
POSE_FRAME_DEFAULT = "array frame, magnet centre and axis"
_POSE_UNITS = (
    "# magloc poses: t [s]; x,y,z [mm]; mx,my,mz unit axis south->north; sigma_pos [mm] and "
    "sigma_angle [deg] 1-sigma RMS; residual_rms [uT]; moment [A m^2]; chi2 noise-weighted; "
    "status: magloc.localize.fit.solver.TERMINATION_MESSAGES; converged=0 rows have nan pose"
)
_NAN_POLICIES = ("raise", "mask")


@dataclass(frozen=True, eq=False)
class Samples:
    """Field samples in layout order. SI units.

    Attributes
    ----------
    t : ndarray, shape (F,)
        s.
    field : ndarray, shape (F, S, 3)
        T, sensor axes; invalid entries are NaN.
    valid : ndarray of bool, shape (F, S)
        False where a sensor had a missing value in that row.
    ids : ndarray, shape (S,)
    temperature : ndarray, shape (F, S), or None
        °C, each sensor's last temperature reading at that row (NaN before its first); None when the
        source has none.
    """

    t: np.ndarray
    field: np.ndarray
    valid: np.ndarray
    ids: np.ndarray
    temperature: np.ndarray | None = None

    def take(self, rows) -> Samples:
        """The rows ``rows`` (index or boolean mask)."""
        temp = None if self.temperature is None else self.temperature[rows]
        return Samples(self.t[rows], self.field[rows], self.valid[rows], self.ids, temp)


@dataclass(frozen=True, eq=False)
class Truth:
    """Known poses: ``t`` (F,) s, ``position`` (F, 3) m, ``axis`` (F, 3) unit, ``quaternion`` (F, 4) or None.
    A row of NaN is a frame without the magnet (its pose cells were empty)."""

    t: np.ndarray
    position: np.ndarray
    axis: np.ndarray
    quaternion: np.ndarray | None = None

    @property
    def present(self) -> np.ndarray:
        """(F,) bool: the magnet is in the frame (its pose is given)."""
        return np.isfinite(self.position).all(axis=1)

    def take(self, rows) -> Truth:
        """The rows ``rows`` (index or boolean mask)."""
        q = None if self.quaternion is None else self.quaternion[rows]
        return Truth(self.t[rows], self.position[rows], self.axis[rows], q)


ROWS = ("all", "even", "odd")


def add_rows_argument(parser) -> None:
    """--rows all|even|odd (calibrate, solve)."""
    parser.add_argument(
        "--rows",
        choices=ROWS,
        default="all",
        help="use only the even or the odd data rows, counted from 0 (the first row after the header is row 0): "
        "calibrate on one half of a recording, solve the other (default: all)",
    )


def row_mask(rows: str, n: int, start: int = 0) -> np.ndarray:
    """Boolean (n,) selecting data rows ``start … start + n − 1`` of a file: ``all``, ``even`` or ``odd``.

    Rows count from 0, the first data row after the header (comment and blank lines do not count), so
    ``even`` and ``odd`` split a recording into two interleaved halves (calibrate on one, test on the other).
    """
    if rows not in ROWS:
        raise InputError(f"Input --rows must be one of {', '.join(ROWS)}; instead received {rows!r}.")
    k = np.arange(start, start + n)
    return np.ones(n, bool) if rows == "all" else (k % 2 == (0 if rows == "even" else 1))


def _open_text(path):
    try:
        return open(path, newline="", encoding="utf-8")
    except OSError as exc:
        raise InputError(f"{path}: cannot read ({exc.strerror}).") from exc


def read_table(path):
    """Header and rows (list of (line number, fields)) of a CSV with ``#`` comments."""
    rows = _iter_table(path)
    header = next(rows)
    return header, list(rows)


def _iter_table(path):
    """Generator: the header (list of names) first, then each row as (line number, fields), read lazily."""
    header = None
    with _open_text(path) as fh:
        reader = csv.reader(fh)
        try:
            for fields in reader:
                line = reader.line_num
                if not fields or (fields[0].lstrip().startswith("#")) or all(not f.strip() for f in fields):
                    continue
                fields = [f.strip() for f in fields]
                if header is None:
                    header = fields
                    if len(set(fields)) != len(fields):
                        dup = sorted({f for f in fields if fields.count(f) > 1})
                        raise InputError(f"{path}: line {line}: duplicate column(s) {', '.join(dup)}.")
                    yield header
                    continue
                if len(fields) != len(header):
                    raise InputError(
                        f"{path}: line {line}: expected {len(header)} columns as in the header, found {len(fields)}."
                    )
                yield (line, fields)
        except (csv.Error, UnicodeDecodeError) as exc:
            raise InputError(f"{path}: line {reader.line_num}: not valid CSV ({exc}).") from exc
    if header is None:
        raise InputError(f"{path}: no header line (expected column names such as 't').")


# Largest magnitude accepted per kind of column: far beyond any real value, small enough that the
# fit's squares stay finite (1e30 µT would overflow the chi-square to inf and then to NaN).
FIELD_LIMIT_UT = 1e6  # 1 T; the MLX90393 saturates near 0.05 T
LENGTH_LIMIT_MM = 1e6  # 1 km
TIME_LIMIT_S = 1e12
TEMP_LIMIT_C = 1000.0  # the chip works from -40 to 125 °C; this only keeps garbage out


def parse_floats(path, header, rows, cols, *, allow_nan, limit=None, unit=""):
    """Float matrix (rows, len(cols)) of the named columns of :func:`read_table`'s ``rows``, with errors
    naming the file, line and column; ``|v| <= limit`` (in the file's ``unit``)."""
    idx = [header.index(c) for c in cols]
    out = np.empty((len(rows), len(cols)))
    for r, (line, fields) in enumerate(rows):
        for k, j in enumerate(idx):
            text = fields[j]
            try:
                v = float(text) if text else math.nan
            except ValueError:
                raise InputError(
                    f"{path}: line {line}, column {j + 1} ({header[j]}): not a number: {text!r}."
                ) from None
            if not math.isfinite(v) and not (allow_nan and math.isnan(v)):
                what = "missing value" if not text else f"non-finite value {text!r}"
                raise InputError(f"{path}: line {line}, column {j + 1} ({header[j]}): {what}.")
            if limit is not None and abs(v) > limit:
                raise InputError(
                    f"{path}: line {line}, column {j + 1} ({header[j]}): {text} is out of range "
                    f"(at most {limit:g} {unit} in magnitude)."
                )
            out[r, k] = v
    return out


def _require(path, header, cols):
    missing = [c for c in cols if c not in header]
    if missing:
        raise InputError(f"{path}: missing column(s) {', '.join(missing)} (header: {','.join(header)}).")


def read_samples(path, layout: Layout, *, nan_policy: str = "raise") -> Samples:
    """Read a samples CSV for ``layout``.

    Parameters
    ----------
    path : str or Path
    layout : Layout
    nan_policy : {'raise', 'mask'}
        ``'raise'``: a missing or NaN value is an error. ``'mask'``: that sensor is marked invalid
        for that row (the fit excludes it).

    Raises
    ------
    InputError
        Missing ``t`` or sensor columns, a sensor id not in the layout, a cell that is not a number,
        a NaN under ``nan_policy='raise'``, non-increasing... (times may repeat but not be NaN).
    """
    header, rows = read_table(path)
    return _samples_block(path, header, rows, _samples_columns(path, header, layout, nan_policy), layout, nan_policy)


def hold_last(values, carry=None) -> np.ndarray:
    """(F, S) ``values`` with each NaN replaced by the last finite value above it in its column (``carry``
    (S,), the row before the first, continues a previous block); NaN before the first one."""
    v = np.asarray(values, float)
    if carry is not None:
        v = np.vstack([np.asarray(carry, float)[None], v])
    idx = np.where(np.isfinite(v), np.arange(len(v))[:, None], -1)
    np.maximum.accumulate(idx, axis=0, out=idx)
    out = np.where(idx >= 0, v[np.maximum(idx, 0), np.arange(v.shape[1])], np.nan)
    return out[1:] if carry is not None else out


def iter_samples(path, layout: Layout, *, nan_policy: str = "raise", chunk_rows: int = 5000):
    """Read a samples CSV in blocks of at most ``chunk_rows`` rows: a generator of :class:`Samples`.

    Same parsing, checks and errors as :func:`read_samples` (which is the concatenation of the blocks);
    memory is bounded by ``chunk_rows``. The header is checked before the first block is yielded; a bad
    row raises when its block is reached.
    """
    if not (isinstance(chunk_rows, int) and chunk_rows >= 1):
        raise InputError(f"Input chunk_rows must be an integer >= 1; instead received {chunk_rows}.")
    rows = _iter_table(path)
    header = next(rows)
    cols = _samples_columns(path, header, layout, nan_policy)
    block, carry = [], None  # carry: the last temperatures of the block before (held across blocks)
    for row in rows:
        block.append(row)
        if len(block) == chunk_rows:
            out = _samples_block(path, header, block, cols, layout, nan_policy, carry)
            carry = None if out.temperature is None else out.temperature[-1]
            yield out
            block = []
    if block:
        yield _samples_block(path, header, block, cols, layout, nan_policy, carry)


def _samples_columns(path, header, layout, nan_policy):
    """The sensor columns of ``layout`` in a samples header, checked (see :func:`read_samples`)."""
    if nan_policy not in _NAN_POLICIES:
        raise InputError(f"Input nan_policy must be one of {_NAN_POLICIES}; instead received {nan_policy!r}.")
    _require(path, header, ["t"])
    known = set(layout.ids.tolist())
    for j, name in enumerate(header):
        m = _SENSOR_COL.match(name) or _TEMP_COL.match(name)
        if m and int(m.group(1)) not in known:
            raise InputError(
                f"{path}: column {j + 1} ({name}): sensor id {int(m.group(1))} is not in the layout "
                f"{layout.source or ''} (ids {layout.ids.tolist()})."
            )
    cols = [f"s{int(i)}_b{c}" for i in layout.ids for c in "xyz"]
    _require(path, header, cols)
    tcols = [f"s{int(i)}_t" for i in layout.ids]
    if any(c in header for c in tcols):
        _require(path, header, tcols)  # every sensor's or none: a partial set would compensate some sensors only
        return cols, tcols
    return cols, None


def _samples_block(path, header, rows, cols, layout, nan_policy, carry=None) -> Samples:
    """:class:`Samples` of parsed ``rows`` (list of (line, fields)); ``carry``: the temperatures held from
    the block before."""
    cols, tcols = cols
    t = parse_floats(path, header, rows, ["t"], allow_nan=False, limit=TIME_LIMIT_S, unit="s")[:, 0]
    vals = parse_floats(path, header, rows, cols, allow_nan=nan_policy == "mask", limit=FIELD_LIMIT_UT, unit="µT")
    field = vals.reshape(len(rows), layout.n_sensors, 3) * 1e-6
    valid = np.isfinite(field).all(axis=-1)
    field[~valid] = np.nan
    temp = None
    if tcols is not None:
        # empty cells are the cycles between two temperature readings: each sensor's last one holds
        temp = hold_last(parse_floats(path, header, rows, tcols, allow_nan=True, limit=TEMP_LIMIT_C, unit="°C"), carry)
    return Samples(t=t, field=field, valid=valid, ids=layout.ids.copy(), temperature=temp)


def read_truth(path) -> Truth:
    """Read a truth (or poses) CSV: ``t,x,y,z,mx,my,mz`` in s, mm and a (normalized) axis.

    A long-format file (``magnet`` column) is an error here: use :func:`read_truth_multi`."""
    header, rows = read_table(path)
    if "magnet" in header:
        labels = sorted({r[1][header.index("magnet")] for r in rows})
        if len(labels) > 1:
            raise InputError(
                f"{path}: holds {len(labels)} magnets ({', '.join(labels)}); a single-magnet truth was expected."
            )
    return _truth_rows(path, header, rows)


def read_truth_multi(path, labels=None) -> dict:
    """Read a truth CSV with a ``magnet`` column: ``{label: Truth}`` in file order of first appearance.

    ``labels`` (the layout's magnet labels) must match the file's set when given; a file without
    the column is one magnet labelled ``"0"``.
    """
    header, rows = read_table(path)
    if "magnet" not in header:
        out = {"0": _truth_rows(path, header, rows)}
    else:
        j = header.index("magnet")
        groups: dict = {}
        for r in rows:
            groups.setdefault(r[1][j], []).append(r)
        out = {k: _truth_rows(path, header, v) for k, v in groups.items()}
    if labels is not None and set(out) != set(labels):
        raise InputError(
            f"{path}: magnets {sorted(out)} do not match the layout's {list(labels)} (solved with the wrong K?)."
        )
    return out if labels is None else {k: out[k] for k in labels}


_UNIT_SUFFIX = re.compile(r"\s*[\[(][^\])]*[\])]$")  # "x [mm]", "t (s)"


def _truth_header(path, header) -> list:
    """Truth column names compared case-insensitively and without a unit suffix ("X [mm]" is x); a
    header that then names a column twice is an error."""
    names = [_UNIT_SUFFIX.sub("", h).strip().lower() for h in header]
    dup = sorted({n for n in names if names.count(n) > 1 and n})
    if dup:
        raise InputError(
            f"{path}: columns {', '.join(dup)} appear twice (ignoring case and units): {','.join(header)}."
        )
    return names


def _truth_rows(path, header, rows) -> Truth:
    cols = ["t", "x", "y", "z", "mx", "my", "mz"]
    quat = ["qw", "qx", "qy", "qz"]
    header = _truth_header(path, header)
    missing = [c for c in cols if c not in header]
    if missing and not any(c in header for c in quat):
        raise InputError(
            f"{path}: missing truth column(s) {', '.join(missing)}: a truth file has t,x,y,z,mx,my,mz (s, mm, the "
            f"tracked axis) and optionally qw,qx,qy,qz (the tool's orientation); its header is {','.join(header)}."
        )
    has_q = [c for c in quat if c in header]
    if has_q and any(c not in header for c in ("x", "y", "z")):
        raise InputError(
            f"{path}: a tool orientation ({','.join(has_q)}) without a position: add the x,y,z columns (mm)."
        )
    if has_q and len(has_q) != 4:
        raise InputError(f"{path}: the tool orientation needs all of qw,qx,qy,qz; instead received {has_q}.")
    _require(path, header, cols)
    t = parse_floats(path, header, rows, ["t"], allow_nan=False, limit=TIME_LIMIT_S, unit="s")[:, 0]
    pose_cols = cols[1:] + (quat if has_q else [])
    v = parse_floats(path, header, rows, pose_cols, allow_nan=True, limit=LENGTH_LIMIT_MM, unit="mm")
    # A row whose pose cells are all empty is a frame without the magnet (a background row); a pose
    # given only in part is a mistake.
    absent = np.isnan(v).all(axis=1)
    partial = np.flatnonzero(np.isnan(v).any(axis=1) & ~absent)
    if partial.size:
        j = header.index(pose_cols[int(np.flatnonzero(np.isnan(v[partial[0]]))[0])])
        raise InputError(
            f"{path}: line {rows[partial[0]][0]}, column {j + 1} ({header[j]}): missing value (leave every pose "
            "cell of a row empty for a frame without the magnet, or give them all)."
        )
    v = np.column_stack([t, v])
    axis = v[:, 4:7]
    n = np.where(absent, 1.0, np.linalg.norm(axis, axis=1))
    bad = np.flatnonzero(n < 1e-9)
    if bad.size:
        raise InputError(f"{path}: line {rows[bad[0]][0]}: axis (mx,my,mz) is zero.")
    q = None
    if has_q:
        q = v[:, 7:11]
        qn = np.where(absent, 1.0, np.linalg.norm(q, axis=1))
        bad = np.flatnonzero(qn < 1e-9)
        if bad.size:
            raise InputError(f"{path}: line {rows[bad[0]][0]}: orientation (qw,qx,qy,qz) is zero.")
        q = q / qn[:, None]
    return Truth(t=v[:, 0], position=v[:, 1:4] * 1e-3, axis=axis / n[:, None], quaternion=q)


def read_poses(path) -> dict:
    """Read a poses CSV into a dict of arrays (columns of :data:`POSE_COLUMNS` present; units as in the file)."""
    header, rows = read_table(path)
    _require(path, header, ["t", "x", "y", "z", "mx", "my", "mz", "converged"])
    cols = [c for c in MULTI_POSE_COLUMNS if c in header and c != "magnet"]
    v = parse_floats(path, header, rows, cols, allow_nan=True)
    out = {c: v[:, k] for k, c in enumerate(cols)}
    if "magnet" in header:
        out["magnet"] = np.array([r[1][header.index("magnet")] for r in rows])
    return out


@contextlib.contextmanager
def _sink(dest):
    """stdout, an open text stream, or a path written whole (temporary file + atomic rename)."""
    if dest is None or dest == "-":
        yield sys.stdout
    elif isinstance(dest, io.TextIOBase):
        yield dest
    else:
        with atomic_output(dest) as fh:
            yield fh


def write_samples(dest, t, field, ids, temperature=None) -> None:
    """Write a samples CSV. ``field`` (F, S, 3) in T, ``ids`` (S,); NaN becomes an empty cell.
    ``temperature`` (F, S) °C, optional: the ``s<id>_t`` columns."""
    with _sink(dest) as fh:
        temps = "" if temperature is None else "; s<id>_t [degC]"
        fh.write(f"# magloc samples: t [s]; s<id>_b{{x,y,z}} [uT] in sensor axes{temps}\n")
        names = [f"s{int(i)}_b{c}" for i in ids for c in "xyz"]
        names += [] if temperature is None else [f"s{int(i)}_t" for i in ids]
        fh.write(",".join(["t", *names]) + "\n")
        F = np.asarray(field).reshape(len(t), -1) * 1e6
        T = None if temperature is None else np.asarray(temperature, float).reshape(len(t), -1)
        for k in range(len(t)):
            cells = ["" if not np.isfinite(x) else f"{x:.4f}" for x in F[k]]
            if T is not None:
                cells += ["" if not np.isfinite(x) else f"{x:.2f}" for x in T[k]]
            fh.write(f"{float(t[k]):.6f}," + ",".join(cells) + "\n")


def write_truth(dest, t, position, axis, labels=None, quaternion=None) -> None:
    """Write a truth CSV from ``position`` (F, 3) m and ``axis`` (F, 3); with ``labels`` (K magnet
    labels) ``position``/``axis`` are (F, K, 3) and the file is in long format (``magnet`` column);
    ``quaternion`` (F, 4) w, x, y, z adds the tool's orientation (one magnet)."""
    if quaternion is not None and labels is not None:
        raise InputError("Input quaternion is for a one-magnet truth; instead received labels too.")
    q_cols = ",qw,qx,qy,qz" if quaternion is not None else ""
    with _sink(dest) as fh:
        fh.write(
            "# magloc truth: t [s]; x,y,z [mm]; mx,my,mz unit axis south->north"
            + (q_cols and "; qw,qx,qy,qz tool orientation")
            + "\n"
        )
        fh.write(f"t,x,y,z,mx,my,mz{q_cols}\n" if labels is None else "t,magnet,x,y,z,mx,my,mz\n")
        for k in range(len(t)):
            for j, label in enumerate([None] if labels is None else labels):
                p = np.asarray(position[k] if label is None else position[k][j]) * 1e3
                a = np.asarray(axis[k] if label is None else axis[k][j])
                lab = "" if label is None else f"{label},"
                q = "" if quaternion is None else "," + ",".join(f"{v:.9f}" for v in quaternion[k])
                if not np.isfinite(p).all():  # no magnet in this frame: empty pose cells
                    fh.write(f"{float(t[k]):.6f},{lab}" + "," * (5 + (4 if quaternion is not None else 0)) + "\n")
                    continue
                fh.write(
                    f"{float(t[k]):.6f},{lab}{p[0]:.5f},{p[1]:.5f},{p[2]:.5f},{a[0]:.7f},{a[1]:.7f},{a[2]:.7f}{q}\n"
                )


def write_poses(dest, t, solution, frame: str | None = None, *, header: bool = True) -> None:
    """Write a poses CSV for a :class:`magloc.localize.fit.solver.Solution` (one row per frame), or for a
    :class:`magloc.localize.fit.joint.JointSolution` in long format (one row per frame and magnet).

    ``frame`` describes the poses' frame and point for the header comment (default: the array frame, the
    magnet centre). ``header=False`` writes the rows only (to append a block to an open stream).
    """
    if hasattr(solution, "labels"):
        if solution.labels != ("0",):
            return _write_joint_poses(dest, t, solution)
        solution = solution.magnet_solution(0)  # one unnamed magnet: today's format
    with _sink(dest) as fh:
        if header:
            fh.write(f"{_POSE_UNITS}; frame: {frame or POSE_FRAME_DEFAULT}\n")
            fh.write(",".join(POSE_COLUMNS) + "\n")
        ok = solution.converged
        sp = solution.sigma_position * 1e3
        sa = np.degrees(solution.sigma_angle)
        for k in range(len(t)):
            if ok[k]:
                pose = _pose_cells(solution.position[k], solution.axis[k], sp[k], sa[k])
            else:
                pose = ",".join(["nan"] * 8)
            fh.write(
                f"{float(t[k]):.6f},{pose},{solution.residual_rms[k] * 1e6:.5f},{int(solution.iterations[k])},"
                f"{int(ok[k])},{solution.moment[k]:.6e},{solution.chi2[k]:.4f},{int(solution.status[k])}\n"
            )


def pose_edge(position, axis, sigma_pos_mm, sigma_angle_deg) -> tuple:
    """A pose's edge values, in the order and with the decimals of :data:`POSE_DECIMALS`: position m -> mm,
    unit axis, 1σ position (mm) and angle (degrees). Every pose writer (these CSVs, the live sinks) uses it."""
    p = np.asarray(position, dtype=float) * 1e3
    return (p[0], p[1], p[2], axis[0], axis[1], axis[2], sigma_pos_mm, sigma_angle_deg)


def _pose_cells(position, axis, sigma_pos_mm, sigma_angle_deg) -> str:
    """``x,y,z,mx,my,mz,sigma_pos,sigma_angle`` cells (see :func:`pose_edge`)."""
    cells = pose_edge(position, axis, sigma_pos_mm, sigma_angle_deg)
    return ",".join(f"{v:.{nd}f}" for (_, nd), v in zip(POSE_DECIMALS, cells, strict=True))


def _write_joint_poses(dest, t, sol) -> None:
    with _sink(dest) as fh:
        fh.write(_POSE_UNITS + "; long format: one row per frame and magnet; inflation >= 1 (status -4: too close)\n")
        fh.write(",".join(MULTI_POSE_COLUMNS) + "\n")
        sp = sol.sigma_position * 1e3
        sa = np.degrees(sol.sigma_angle)
        for f in range(len(t)):
            ok = bool(sol.status[f] > 0)
            tail = f"{sol.residual_rms[f] * 1e6:.5f},{int(sol.iterations[f])},{int(ok)}"
            for k, label in enumerate(sol.labels):
                if ok:
                    pose = _pose_cells(sol.position[f, k], sol.axis[f, k], sp[f, k], sa[f, k])
                else:
                    pose = ",".join(["nan"] * 8)
                fh.write(
                    f"{float(t[f]):.6f},{label},{pose},{tail},{sol.moment[f, k]:.6e},{sol.chi2[f]:.4f},"
                    f"{int(sol.status[f])},{sol.inflation[f, k]:.4f}\n"
                )
