"""Recordings in the common *wide* layout: one row per frame, three field columns per sensor, pose columns.

Many arrays log each frame as one CSV row: the readings of every sensor (``x0,y0,z0,x1,...``) and,
when a reference (optical tracker, robot, jig) saw the magnet, its position and axis. This module
reads such a file against a layout and gives what ``magloc calibrate`` and ``magloc solve`` read: the
samples (µT, sensor axes, the layout's ids) and the truth (mm, unit axis). Units are stated by the
user (:data:`FIELD_UNITS`, :data:`LENGTH_UNITS`); inside, SI.

:class:`WideFormat` says which columns hold what: a pattern for the field columns with ``{i}`` standing
for the sensor's id (``x{i},y{i},z{i}``), and the names of the position, axis and optional
orientation (quaternion) and time columns. Column names are matched without regard to case. A row
whose pose cells are all empty (or ``nan``) has no magnet in it: its truth row is written empty, and
``magloc calibrate`` uses it for the offsets and the background only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from magloc.errors import InputError
from magloc.layout import Layout
from magloc.tables import parse_floats, read_table
from magloc.validate import nearest

__all__ = ["FIELD_UNITS", "LENGTH_UNITS", "WideFormat", "WideRecording", "read_wide"]

#: Field units a wide file may be in, as factors to T.
FIELD_UNITS = {"T": 1.0, "mT": 1e-3, "uT": 1e-6, "µT": 1e-6, "nT": 1e-9, "G": 1e-4, "mG": 1e-7}
#: Length units of its positions, as factors to m.
LENGTH_UNITS = {"m": 1.0, "cm": 1e-2, "mm": 1e-3}
# Largest magnitudes accepted (as in magloc.tables): a unit mistake (mm read as m) shows here.
_FIELD_LIMIT_T = 1.0
_FIELD_FLOOR_T = 1e-9  # below the median |field| of any real recording (the Earth's is ~50 µT)
_LENGTH_LIMIT_M = 1e3


@dataclass(frozen=True)
class WideFormat:
    """Which columns of a wide file hold what, and in which units.

    Attributes
    ----------
    field_columns : str
        The three field columns of sensor ``{i}`` (its layout id), comma-separated.
    field_unit : str
        Key of :data:`FIELD_UNITS`.
    position_columns, axis_columns : tuple of str
        The magnet's (or tracked point's) x, y, z and its axis; empty: no truth in the file.
    quaternion_columns : tuple of str
        Optional w, x, y, z of the tracked tool's orientation.
    length_unit : str
        Key of :data:`LENGTH_UNITS`.
    time_column : str or None
        Time in s; None: frame ``k`` at ``k / rate``.
    rate : float
        Frames per second when there is no time column.
    """

    field_columns: str = "x{i},y{i},z{i}"
    field_unit: str = "T"
    position_columns: tuple = ("mag_x0", "mag_y0", "mag_z0")
    axis_columns: tuple = ("mag_mx0", "mag_my0", "mag_mz0")
    quaternion_columns: tuple = ()
    length_unit: str = "m"
    time_column: str | None = None
    rate: float = 1.0

    def __post_init__(self):
        if self.field_unit not in FIELD_UNITS:
            raise InputError(
                f"Input field unit must be one of {', '.join(FIELD_UNITS)}; instead received {self.field_unit!r}."
            )
        if self.length_unit not in LENGTH_UNITS:
            raise InputError(
                f"Input length unit must be one of {', '.join(LENGTH_UNITS)}; instead received {self.length_unit!r}."
            )
        pattern = [p.strip() for p in self.field_columns.split(",")]
        if len(pattern) != 3 or not all("{i}" in p for p in pattern):
            raise InputError(
                "Input field columns must be three comma-separated names, each with {i} for the sensor id "
                f"(e.g. x{{i}},y{{i}},z{{i}}); instead received {self.field_columns!r}."
            )
        for what, cols, n in (
            ("position", self.position_columns, 3),
            ("axis", self.axis_columns, 3),
            ("quaternion", self.quaternion_columns, 4),
        ):
            if len(cols) not in (0, n):
                raise InputError(f"Input {what} columns must be {n} names; instead received {','.join(cols)!r}.")
        if bool(self.position_columns) != bool(self.axis_columns):
            raise InputError("Input position and axis columns must be given together (or neither, for no truth).")
        if not (math.isfinite(self.rate) and self.rate > 0):
            raise InputError(
                f"Input rate must be a positive number of frames per second; instead received {self.rate!r}."
            )

    def sensor_columns(self, sid: int) -> list[str]:
        return [p.strip().replace("{i}", str(int(sid))) for p in self.field_columns.split(",")]


@dataclass(frozen=True, eq=False)
class WideRecording:
    """A wide file read against a layout. SI units.

    Attributes
    ----------
    t : ndarray, shape (F,)
        s.
    field : ndarray, shape (F, S, 3)
        T in each sensor's axes, the layout's order; NaN where a cell was empty.
    position, axis : ndarray, shape (F, 3) or None
        The truth (m, unit vector); NaN rows: no magnet in that frame. None: no truth columns.
    quaternion : ndarray, shape (F, 4) or None
    """

    t: np.ndarray
    field: np.ndarray
    position: np.ndarray | None
    axis: np.ndarray | None
    quaternion: np.ndarray | None


def read_wide(path, layout: Layout, fmt: WideFormat | None = None) -> WideRecording:
    """Read a wide CSV (see the module docstring) for ``layout``.

    Raises
    ------
    InputError
        A column the format names is missing (the message names it and the nearest), a cell is not a
        number, a value is beyond any real one (a unit mistake), a pose is partly empty, an axis is
        zero, or times are not increasing.
    """
    fmt = fmt or WideFormat()
    header, rows = read_table(path)
    if not rows:
        raise InputError(f"{path}: no data rows after the header.")
    lower = {h.lower(): j for j, h in enumerate(header)}

    def column(name):
        j = lower.get(name.lower())
        if j is None:
            raise InputError(f"{path}: no column {name!r}{nearest(name, header)} (header: {','.join(header[:12])}...).")
        return j

    def floats(cols, scale, limit, unit, allow_nan=True):
        """Columns ``cols`` (case-insensitive) × ``scale``, each within ``limit`` (SI) in magnitude."""
        names = [header[column(c)] for c in cols]
        return parse_floats(path, header, rows, names, allow_nan=allow_nan, limit=limit / scale, unit=unit) * scale

    cols = [c for sid in layout.ids for c in fmt.sensor_columns(sid)]
    unit = FIELD_UNITS[fmt.field_unit]
    field = floats(cols, unit, _FIELD_LIMIT_T, fmt.field_unit).reshape(len(rows), layout.n_sensors, 3)
    typical = np.nanmedian(np.abs(field)) if np.isfinite(field).any() else 0.0
    if 0 < typical < _FIELD_FLOOR_T:
        # every real magnetometer reads the Earth's field (tens of µT): a median far below a nT is a
        # unit mistake (a file in T read as µT), not a quiet room
        raise InputError(
            f"{path}: the field columns read {typical / unit:.3g} {fmt.field_unit} in median magnitude, "
            f"{typical * 1e9:.3g} nT: far below the Earth's field. Is --field-unit {fmt.field_unit} right?"
        )
    if fmt.time_column:
        t = floats([fmt.time_column], 1.0, 1e12, "s", allow_nan=False)[:, 0]
        back = np.flatnonzero(np.diff(t) < 0)
        if back.size:
            raise InputError(
                f"{path}: line {rows[back[0] + 1][0]}: time goes backwards ({t[back[0] + 1]} after {t[back[0]]})."
            )
    else:
        t = np.arange(len(rows)) / fmt.rate
    position = axis = quaternion = None
    if fmt.position_columns:
        lu = LENGTH_UNITS[fmt.length_unit]
        pose = floats(
            list(fmt.position_columns) + list(fmt.axis_columns) + list(fmt.quaternion_columns),
            1.0,
            _LENGTH_LIMIT_M / lu,
            f"{fmt.length_unit} (or a unit vector)",
        )
        empty = np.isnan(pose).all(axis=1)
        partial = np.flatnonzero(np.isnan(pose).any(axis=1) & ~empty)
        if partial.size:
            raise InputError(
                f"{path}: line {rows[partial[0]][0]}: the pose is partly empty; give every pose column, or none "
                "for a frame without the magnet."
            )
        position, axis = pose[:, :3] * lu, pose[:, 3:6]
        n = np.linalg.norm(axis, axis=1)
        zero = np.flatnonzero(~empty & (n < 1e-9))
        if zero.size:
            raise InputError(f"{path}: line {rows[zero[0]][0]}: the axis ({','.join(fmt.axis_columns)}) is zero.")
        axis = axis / np.where(empty, 1.0, n)[:, None]
        if fmt.quaternion_columns:
            q = pose[:, 6:10]
            qn = np.linalg.norm(q, axis=1)
            zero = np.flatnonzero(~empty & (qn < 1e-9))
            if zero.size:
                raise InputError(f"{path}: line {rows[zero[0]][0]}: the orientation quaternion is zero.")
            quaternion = q / np.where(empty, 1.0, qn)[:, None]
    return WideRecording(t=t, field=field, position=position, axis=axis, quaternion=quaternion)
