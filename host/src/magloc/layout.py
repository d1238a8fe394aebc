"""Sensor-array layouts: the :class:`Layout` object and its TOML file format.

A layout file (``*.toml``) describes one array and the magnet(s) it tracks. Lengths in the file are in
mm (``units = "mm"`` is the only accepted value), noise in µT; the :class:`Layout` object holds SI
values (m, T, A·m²). A sensor's ``noise`` is that of the data the solver sees, per sensor axis: one
number for all three axes or ``[x, y, z]``; without it, :func:`default_noise` of the ``[array]``
settings (MLX90393 datasheet Rev003, Figures 2 and 3, through the firmware's moving average)::

    units = "mm"
    model_error = 0.0        # optional: the relative misfit beyond the noise that the acceptance test
                             # allows for (a fraction of the field; a calibration measures its own)
    [magnet]
    moment = 6.5e-3          # A·m²; or remanence (T) with diameter and length (mm)
    diameter = 2.0           # mm, optional with moment
    length = 2.0             # mm, optional with moment
    model = "dipole"         # optional: "dipole" (default), "cylinder" or "cuboid" (exact finite-magnet field)
    dimensions = [2.0, 2.0]  # mm, optional: cylinder [diameter, length], cuboid [x, y, z] (z along the axis)
    # Several magnets: one [[magnet]] table each (same keys) instead of the single [magnet] table,
    # each with an optional name (unique; the `magnet` column of the CSV files holds it, or the
    # magnet's index from 0 when it has none):
    #   [[magnet]]
    #   name = "thumb"
    #   moment = 6.5e-3
    #   [[magnet]]
    #   name = "index"
    #   remanence = 1.3
    #   diameter = 2.0
    #   length = 2.0
    [array]                  # optional: firmware wiring and MLX90393 settings (magloc flash / run)
    board = "rp2040"
    filter = 1
    period_us = 0
    [array.i2c]
    id = 0
    scl = 5
    sda = 4
    freq = 400000
    [array.mlx]
    gain_sel = 7
    res = 0
    osr = 0
    dig_filt = 7
    osr2 = 0
    burst = 0
    [[sensor]]
    id = 0
    position = [-45.0, -60.0, 0.0]   # mm, array frame
    noise = [1.5, 1.5, 2.3]          # optional, µT RMS (x, y, z), or one number (default: from [array])
    rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]  # optional: rows = sensor x, y, z axes in the array frame
    axes = "y,x,z"                   # optional: what the sensor reports as its x, y, z (signed: "-x,y,z");
                                     # a top-level `axes` applies to every sensor. A board whose firmware
                                     # swaps two axes reports a mirrored frame (det -1): say so here.
    channel = 0                      # optional: TCA9548A channel
    address = 0x0C                   # optional: I2C address
    mux = 0x70                       # optional: multiplexer address
    group = "mmc"                    # optional: sensor kind; a drift shared by a kind is fitted per group
"""

from __future__ import annotations

import dataclasses
import difflib
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from magloc import toml
from magloc.atomicio import write_text_atomic
from magloc.errors import InputError
from magloc.localize.fit.dipole import MU0, moment_from_cylinder
from magloc.localize.fit.magnet_models import MODELS, MagnetSpec, magnet_volume
from magloc.noise import filtered_noise
from magloc.sensitivity import sensitivity_ut
from magloc.validate import show

__all__ = ["DEFAULT_NOISE", "Layout", "axis_map", "default_noise", "dump_layout", "load_layout", "parse_layout"]

# [array] defaults. A key absent from a sub-table keeps the default; MUST match what
# `magloc flash` expects (it reads Layout.array).
_ARRAY_DEFAULTS: dict[str, Any] = {
    "board": None,
    "filter": 1,
    "period_us": 0,
    "i2c": {"id": 0, "scl": None, "sda": None, "freq": 400000},
    "mlx": {"gain_sel": 7, "res": 0, "osr": 0, "dig_filt": 7, "osr2": 0, "burst": 0},
}
# [array] keys that `magloc flash` passes to config.json as they are (firmware/config.py checks them).
FIRMWARE_PASS_THROUGH = (
    "retry_every",
    "retries",
    "watchdog_ms",
    "tconv_margin_us",
    "reset_wait_us",
    "muxes",
    "mux_reset_pin",
    "temp_every",
)

# The known keys of every table of a layout file, in one place: any other key is an error naming it
# and the nearest known one (a typo such as `noize` silently became the default before). A change
# that adds a key to the format adds it here.
KNOWN_KEYS: dict[str, set] = {
    "top level": {"units", "magnet", "array", "sensor", "axes", "model_error"},
    "[magnet]": {"name", "moment", "remanence", "diameter", "length", "model", "dimensions"},
    "[[sensor]]": {"id", "position", "noise", "rotation", "axes", "channel", "address", "mux", "group"},
    "[array]": {"board", "filter", "period_us", "i2c", "mlx", *FIRMWARE_PASS_THROUGH},
    "[array.i2c]": {"id", "scl", "sda", "freq"},
    "[array.mlx]": {"gain_sel", "res", "osr", "dig_filt", "osr2", "burst"},
}


def check_keys(src, table: str, d: dict, where: str | None = None) -> None:
    """InputError for the first key of ``d`` not in ``KNOWN_KEYS[table]``, with the nearest known key."""
    known = KNOWN_KEYS[table]
    for key in d:
        if key not in known:
            near = difflib.get_close_matches(str(key), sorted(known), n=1, cutoff=0.6)
            hint = f"; did you mean {near[0]}?" if near else f"; known keys: {', '.join(sorted(known))}"
            raise InputError(f"{src}: unknown key {key} in {where or table}{hint}")


# (min, max) for the MLX90393 register fields (datasheet widths).
_MLX_RANGES = {"gain_sel": (0, 7), "res": (0, 3), "osr": (0, 3), "dig_filt": (0, 7), "osr2": (0, 3), "burst": (0, 63)}


_BAD_NAME_CHARS = frozenset(",\"'\\")  # a name goes into CSV cells and JSON strings unquoted


def _name_ok(name) -> bool:
    return isinstance(name, str) and bool(name) and not any(c in _BAD_NAME_CHARS or c.isspace() for c in name)


def _check_magnets(magnets) -> tuple:
    mags = tuple(magnets)
    if not mags:
        raise InputError("Input layout must have at least one magnet; instead received none (K = 0).")
    for m in mags:
        if m.name is not None and not _name_ok(m.name):
            raise InputError(
                "Input magnet name must be a non-empty string without commas, quotes or spaces; "
                f"instead received {m.name!r}."
            )
    labels = [m.name if m.name is not None else str(k) for k, m in enumerate(mags)]
    dup = sorted({x for x in labels if labels.count(x) > 1})
    if dup:
        raise InputError(f"Input magnet names must be unique (index labels included); instead received {dup!r}.")
    return mags


def default_noise(array: dict) -> np.ndarray:
    """Noise (x, y, z), T RMS, of one reading the solver sees for an ``[array]`` table; shape (3,).

    The MLX90393 datasheet Rev003, Figures 2 and 3 noise at ``[array.mlx]`` OSR / DIG_FILT
    (:func:`magloc.noise.chip_noise`, read off the plots), plus the rounding to the GAIN_SEL / RES
    LSB, through the firmware's moving average over ``[array] filter`` readings
    (:func:`magloc.noise.filtered_noise`). Missing keys take the ``[array]`` defaults.
    """
    mlx = {**_ARRAY_DEFAULTS["mlx"], **(array or {}).get("mlx", {})}
    window = (array or {}).get("filter", _ARRAY_DEFAULTS["filter"])
    lsb = sensitivity_ut(mlx["gain_sel"], mlx["res"]) * 1e-6
    return filtered_noise(mlx["osr"], mlx["dig_filt"], window, lsb)


DEFAULT_NOISE = default_noise(_ARRAY_DEFAULTS)  # (3,) T at the [array] defaults: OSR 0, DIG_FILT 7, no filter


def _frozen(a):
    a = np.array(a)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class Layout:
    """A sensor array and the magnet it tracks. SI units are used for all fields.

    Attributes
    ----------
    ids : ndarray, shape (S,), int
        Sensor ids (the ``s<id>_`` prefix in samples CSV columns), unique.
    positions : ndarray, shape (S, 3)
        Sensor positions in the array frame, m.
    noise : ndarray, shape (S, 3)
        Measurement noise, T RMS, per sensor and sensor axis (x, y, z of each sensor's own frame);
        weights the fit and sets the Cramér-Rao bound. A scalar or a shape (S,) array given to the
        constructor is the same on every axis; shape (1, 3) is the same for every sensor.
    moment : float
        Magnet moment, A·m².
    rotations : ndarray, shape (S, 3, 3) or None
        Per-sensor rotation mapping array-frame components to sensor components (rows = sensor axes
        in the array frame); ``None`` when every sensor is aligned with the array.
    magnet_diameter, magnet_length : float or None
        Cylinder magnet size in m (the model's for ``magnet_model = "cylinder"``, else informational).
    magnet_model : str
        Field model of the magnet: ``"dipole"``, ``"cylinder"`` or ``"cuboid"``.
    magnet_dimensions : tuple of float
        m: the cylinder's ``(diameter, length)`` or the cuboid's ``(x, y, z)`` sides; empty for a dipole
        without a size.
    magnets : tuple of MagnetSpec
        The K ≥ 1 magnets. Default: one, from ``moment`` and the ``magnet_*`` attributes, which
        otherwise describe the first magnet (the single-magnet API). With one magnet, ``moment``
        wins over ``magnets[0].moment`` (so ``replace(moment=...)`` works).
    channel, address, mux : tuple of (int or None), length S, or None
        Firmware wiring per sensor.
    groups : tuple of str, length S, or None
        Sensor kind per sensor (``group`` key); a background shared by each kind can be fitted.
        Every named group has at least two sensors. ``None``: one group.
    array : dict
        The ``[array]`` table with defaults filled in (see module docstring).
    source : str or None
        File the layout was read from (for messages).
    model_error : float
        Relative model error ε: how far, as a fraction of the magnet's field, the readings depart from
        the model beyond the noise (gains, positions, the magnet's shape); the acceptance test allows
        a component's variance ``σ² + (ε B)²`` (:mod:`magloc.localize.fit.acceptance`). A calibration
        measures it; default 0.
    """

    ids: np.ndarray
    positions: np.ndarray
    noise: np.ndarray
    moment: float
    rotations: np.ndarray | None = None
    magnet_diameter: float | None = None
    magnet_length: float | None = None
    magnet_model: str = "dipole"
    magnet_dimensions: tuple = ()
    channel: tuple | None = None
    address: tuple | None = None
    mux: tuple | None = None
    groups: tuple | None = None
    array: dict = field(default_factory=lambda: _fill_array({}, "<default>"))
    source: str | None = None
    magnets: tuple | None = None
    model_error: float = 0.0

    def __post_init__(self):
        ids = np.asarray(self.ids, dtype=int).reshape(-1)
        S = ids.size
        pos = np.asarray(self.positions, dtype=float).reshape(S, 3)
        noise = np.asarray(self.noise, dtype=float)
        noise = noise.reshape(-1, 1) if noise.ndim <= 1 else noise  # scalar or (S,): the same on every axis
        try:
            noise = np.broadcast_to(noise, (S, 3))
        except ValueError:
            raise InputError(
                f"Input layout noise must be a number, one per sensor or (x, y, z) per sensor for {S} sensors; "
                f"instead received shape {noise.shape!r}."
            ) from None
        if len(set(ids.tolist())) != S:
            raise InputError(f"Input layout ids must be unique; instead received {ids.tolist()!r}.")
        if not np.all(noise > 0):
            raise InputError(f"Input layout noise must be positive; instead received {noise.tolist()!r}.")
        if not (math.isfinite(self.moment) and self.moment > 0):
            raise InputError(f"Input layout moment must be a positive number; instead received {self.moment!r}.")
        if not (math.isfinite(self.model_error) and 0 <= self.model_error < 1):
            raise InputError(
                f"Input layout model_error must be a fraction of the field in [0, 1); instead received "
                f"{self.model_error!r}."
            )
        object.__setattr__(self, "model_error", float(self.model_error))
        object.__setattr__(self, "ids", _frozen(ids))
        object.__setattr__(self, "positions", _frozen(pos))
        object.__setattr__(self, "noise", _frozen(noise))
        object.__setattr__(self, "moment", float(self.moment))
        if self.rotations is not None:
            object.__setattr__(self, "rotations", _frozen(np.asarray(self.rotations, float).reshape(S, 3, 3)))
        if self.groups is not None:
            if len(self.groups) != S:
                raise InputError(f"Input layout groups must name {S} sensors; instead received {len(self.groups)}.")
            names, counts = np.unique(np.asarray(self.groups, dtype=str), return_counts=True)
            lonely = names[counts < 2].tolist()
            if lonely and len(names) > 1:
                raise InputError(
                    f"Input layout sensor group {lonely[0]!r} has only one sensor; a group's shared background "
                    "would be one sensor's offset. Give it at least two sensors or drop the group key."
                )
            object.__setattr__(self, "groups", tuple(str(g) for g in self.groups))
        dims = tuple(self.magnet_dimensions)
        if not dims and self.magnet_model == "cylinder" and self.magnet_diameter and self.magnet_length:
            dims = (self.magnet_diameter, self.magnet_length)
        object.__setattr__(self, "magnet_dimensions", tuple(float(d) for d in dims))
        mags = self.magnets
        if mags is None:
            dims = self.magnet_dimensions if self.magnet_model != "dipole" else ()
            mags = (MagnetSpec(moment=self.moment, model=self.magnet_model, dimensions=dims),)
        mags = _check_magnets(mags)
        if len(mags) == 1 and mags[0].moment != self.moment:
            mags = (dataclasses.replace(mags[0], moment=self.moment),)
        object.__setattr__(self, "magnets", mags)
        object.__setattr__(self, "moment", mags[0].moment)
        object.__setattr__(self, "magnet_model", mags[0].model)
        if mags[0].model != "dipole":
            object.__setattr__(self, "magnet_dimensions", mags[0].dimensions)

    @property
    def group_names(self) -> tuple:
        """Distinct sensor groups in first-appearance order (``("all",)`` without groups)."""
        if self.groups is None:
            return ("all",)
        return tuple(dict.fromkeys(self.groups))

    @property
    def group_index(self) -> np.ndarray:
        """(S,) int: each sensor's row in :attr:`group_names`."""
        if self.groups is None:
            return np.zeros(self.n_sensors, dtype=int)
        names = self.group_names
        return np.array([names.index(g) for g in self.groups])

    @property
    def magnet(self) -> MagnetSpec:
        """The (first) magnet's spec (moment, field model, size) for :mod:`magloc.localize.fit.magnet_models`."""
        return self.magnets[0]

    @property
    def n_magnets(self) -> int:
        """Number of magnets K."""
        return len(self.magnets)

    @property
    def moments(self) -> np.ndarray:
        """(K,) moments, A·m²."""
        return np.array([m.moment for m in self.magnets])

    @property
    def magnet_labels(self) -> tuple[str, ...]:
        """Per magnet: its name, or its index from 0 when it has none (the CSV ``magnet`` column)."""
        return tuple(m.name if m.name is not None else str(k) for k, m in enumerate(self.magnets))

    def single(self, k: int = 0) -> Layout:
        """The layout with only magnet ``k`` (for the single-magnet code paths)."""
        m = self.magnets[k]
        dims = m.dimensions if m.model != "dipole" else self.magnet_dimensions
        return self.replace(moment=m.moment, magnet_model=m.model, magnet_dimensions=dims, magnets=(m,))

    @property
    def n_sensors(self) -> int:
        """Number of sensors S."""
        return int(self.ids.size)

    def index_of(self, sensor_id: int) -> int:
        """Row of ``sensor_id`` in the per-sensor arrays (InputError if absent)."""
        hits = np.flatnonzero(self.ids == sensor_id)
        if hits.size == 0:
            raise InputError(
                f"Input sensor id must be one of the layout's ids {self.ids.tolist()}; instead received {sensor_id!r}."
            )
        return int(hits[0])

    def replace(self, **changes) -> Layout:
        """A copy with some attributes changed (``dataclasses.replace``)."""
        return dataclasses.replace(self, **changes)

    def subset(self, ids) -> Layout:
        """The layout restricted to the given sensor ids, in that order."""
        rows = [self.index_of(int(i)) for i in ids]
        pick = lambda t: None if t is None else tuple(t[r] for r in rows)  # noqa: E731
        return self.replace(
            ids=self.ids[rows],
            positions=self.positions[rows],
            noise=self.noise[rows],
            rotations=None if self.rotations is None else self.rotations[rows],
            channel=pick(self.channel),
            address=pick(self.address),
            mux=pick(self.mux),
            groups=pick(self.groups),
        )

    @classmethod
    def grid(
        cls,
        nx: int,
        ny: int,
        pitch: float,
        z: float = 0.0,
        *,
        moment: float = 6.5e-3,
        noise=None,
        pitch_y: float | None = None,
        **kwargs,
    ) -> Layout:
        """A planar ``nx × ny`` grid centred on the origin in the plane ``z``.

        Parameters
        ----------
        nx, ny : int
            Sensors along x and y. Ids run 0..nx·ny−1, x fastest.
        pitch : float
            Spacing along x in m (and along y unless ``pitch_y`` is given).
        z : float
            Height of the plane, m.
        moment : float
            Magnet moment, A·m² (default 6.5e-3: 2 mm × 2 mm cylinder, Br 1.3 T).
        noise : float or array_like, shape (3,), optional
            Noise, T RMS, for every axis or per axis (x, y, z); default :func:`default_noise` of
            ``array`` (a keyword for the :class:`Layout`) or of the ``[array]`` defaults.
        **kwargs
            Further :class:`Layout` attributes.

        Examples
        --------
        >>> Layout.grid(4, 5, 0.030).positions[0] * 1e3
        array([-45., -60.,   0.])
        """
        py = pitch if pitch_y is None else pitch_y
        xs = (np.arange(nx) - (nx - 1) / 2) * pitch
        ys = (np.arange(ny) - (ny - 1) / 2) * py
        X, Y = np.meshgrid(xs, ys)  # x fastest in the flattened order
        pos = np.column_stack([X.ravel(), Y.ravel(), np.full(X.size, float(z))])
        if noise is None:
            noise = default_noise(kwargs.get("array", {}))
        noise = np.broadcast_to(np.asarray(noise, float).reshape(1, -1), (nx * ny, 3))
        return cls(ids=np.arange(nx * ny), positions=pos, noise=noise, moment=moment, **kwargs)


# ----------------------------------------------------------------------------------------------
# reading


_AXIS_INDEX = {"x": 0, "y": 1, "z": 2}


def axis_map(text, src="<layout>", key="axes") -> np.ndarray:
    """The signed permutation (3, 3) of ``axes = "y,x,z"``: row k picks the component the sensor reports
    as its k-th (``"-x"``: the negated x). Each of x, y, z appears once; the result may be a reflection."""
    parts = [p.strip() for p in text.split(",")] if isinstance(text, str) else []
    names = [p.lstrip("+-") for p in parts]
    if len(parts) != 3 or sorted(names) != ["x", "y", "z"]:
        _fail(src, key, 'three of x, y, z, each once and optionally signed (such as "y,x,z" or "-x,y,z")', text)
    A = np.zeros((3, 3))
    for k, (p, n) in enumerate(zip(parts, names, strict=True)):
        A[k, _AXIS_INDEX[n]] = -1.0 if p.startswith("-") else 1.0
    return A


def _fail(src, key, what, value):
    raise InputError(f"{src}: input {key} must be {what}; instead received {show(value)}.")


# Largest magnitude of any number in a layout (mm, µT, mm for the magnet, A·m²): far beyond a real
# array, small enough that squares of SI values stay finite (1e300 ended in a LinAlgError).
_LIMIT = 1e6


def _number(src, key, value, *, positive=False):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        _fail(src, key, "a finite number", value)
    if abs(value) > _LIMIT:
        _fail(src, key, f"a number of magnitude at most {_LIMIT:g}", value)
    if positive and value <= 0:
        _fail(src, key, "a positive number", value)
    return float(value)


def _noise(src, key, value):
    """A sensor's ``noise``: one number (µT) for every axis or a list [x, y, z]; (3,) T."""
    if isinstance(value, list):
        if len(value) != 3:
            _fail(src, key, "a number or a list of 3 numbers [x, y, z] (µT RMS)", value)
        return [_number(src, key, v, positive=True) * 1e-6 for v in value]
    return [_number(src, key, value, positive=True) * 1e-6] * 3


def _integer(src, key, value, lo=None, hi=None):
    if isinstance(value, bool) or not isinstance(value, int):
        _fail(src, key, "an integer", value)
    if (lo is not None and value < lo) or (hi is not None and value > hi):
        _fail(src, key, f"an integer ≥ {lo}" if hi is None else f"an integer from {lo} to {hi}", value)
    return int(value)


def _fill_array(table, src):
    if not isinstance(table, dict):
        _fail(src, "[array]", "a table", table)
    out: dict[str, Any] = {}
    for key, default in _ARRAY_DEFAULTS.items():
        if isinstance(default, dict):
            sub = table.get(key, {})
            if not isinstance(sub, dict):
                _fail(src, f"array.{key}", "a table", sub)
            check_keys(src, f"[array.{key}]", sub)
            filled = {}
            for k, d in default.items():
                v = sub.get(k, d)
                if v is not None:
                    rng = _MLX_RANGES.get(k, (0, None)) if key == "mlx" else (0, None)
                    v = _integer(src, f"array.{key}.{k}", v, *rng)
                filled[k] = v
            out[key] = filled
        else:
            v = table.get(key, default)
            if key == "board" and v is not None and not isinstance(v, str):
                _fail(src, "array.board", "a string", v)
            if key in ("filter", "period_us"):
                v = _integer(src, f"array.{key}", v, 0 if key == "period_us" else 1)
            out[key] = v
    check_keys(src, "[array]", table)
    for k in set(table) - set(_ARRAY_DEFAULTS):  # firmware keys for `magloc flash`, untouched
        out[k] = table[k]
    return out


def _parse_magnet(mag, src, where="[magnet]", key="magnet"):
    if not isinstance(mag, dict):
        _fail(src, where, "a table with moment (A·m²) or remanence (T), diameter and length (mm)", mag)
    check_keys(src, "[magnet]", mag, where)
    dia = _number(src, f"{key}.diameter", mag["diameter"], positive=True) * 1e-3 if "diameter" in mag else None
    length = _number(src, f"{key}.length", mag["length"], positive=True) * 1e-3 if "length" in mag else None
    if "moment" in mag:
        if "remanence" in mag:
            _fail(src, where, "either moment or remanence, not both", sorted(mag))
        moment = _number(src, f"{key}.moment", mag["moment"], positive=True)
    elif "remanence" in mag:
        br = _number(src, f"{key}.remanence", mag["remanence"], positive=True)
        if "dimensions" in mag:
            moment = None  # from the volume of the model's dimensions, see parse_layout
        elif dia is None or length is None:
            _fail(src, where, "diameter and length (mm), or dimensions, together with remanence", sorted(mag))
        else:
            moment = moment_from_cylinder(br, dia, length)
    else:
        _fail(src, where, "a table with moment (A·m²) or remanence (T), diameter and length (mm)", sorted(mag))
    return moment, dia, length


def _parse_magnet_model(mag, src, dia, length, key="magnet"):
    """``model`` and ``dimensions`` (m) of the [magnet] table; checked against the model."""
    model = mag.get("model", "dipole")
    if model not in MODELS:
        _fail(src, f"{key}.model", f"one of {list(MODELS)}", model)
    dims = mag.get("dimensions")
    if dims is None:
        dims = (dia, length) if model == "cylinder" and dia and length else ()
        if model != "dipole" and not dims:
            need = "[diameter, length]" if model == "cylinder" else "[x, y, z]"
            _fail(src, f"{key}.dimensions", f"given for model {model!r}: {need} in mm", None)
        return model, tuple(dims)
    n = {"cylinder": 2, "cuboid": 3}.get(model)
    if not (isinstance(dims, list) and (n is None or len(dims) == n) and len(dims) in (2, 3)):
        what = {2: "[diameter, length]", 3: "[x, y, z]"}.get(n, "[diameter, length] or [x, y, z]")
        _fail(src, f"{key}.dimensions", f"a list {what} in mm for model {model!r}", dims)
    vals = [_number(src, f"{key}.dimensions", v) for v in dims]
    if any(v <= 0 for v in vals):
        _fail(src, f"{key}.dimensions", "positive lengths in mm (a magnet with a zero side has no field)", dims)
    return model, tuple(v * 1e-3 for v in vals)


def _parse_magnet_table(mag, src, where, key):
    """One magnet table: ``(MagnetSpec, diameter, length)`` (m; None when not given)."""
    moment, dia, length = _parse_magnet(mag, src, where, key)
    model, dims = _parse_magnet_model(mag, src, dia, length, key)
    if moment is None:
        if model == "dipole":
            _fail(src, f"{key}.model", '"cylinder" or "cuboid" to take the volume of dimensions with remanence', model)
        moment = float(mag["remanence"]) * magnet_volume(model, dims) / MU0
    name = mag.get("name")
    if name is not None and not _name_ok(name):
        _fail(src, f"{key}.name", "a non-empty string without commas, quotes or spaces", name)
    return MagnetSpec(moment=moment, model=model, dimensions=dims if model != "dipole" else (), name=name), dia, length


def _parse_magnets(doc, src):
    """``(specs, first magnet's table, its diameter, its length)`` from ``[magnet]`` or ``[[magnet]]``."""
    mag = doc.get("magnet")
    if isinstance(mag, list):
        if not mag:
            _fail(src, "[[magnet]]", "at least one magnet table (K = 0 is not a layout)", mag)
        parsed = [_parse_magnet_table(m, src, f"magnet[{k}]", f"magnet[{k}]") for k, m in enumerate(mag)]
        specs = [p[0] for p in parsed]
        labels = [m.name if m.name is not None else str(k) for k, m in enumerate(specs)]
        dup = sorted({x for x in labels if labels.count(x) > 1})
        if dup:
            _fail(src, "[[magnet]] name", "unique across the magnets (index labels included)", dup)
        return specs, parsed[0][1], parsed[0][2]
    spec, dia, length = _parse_magnet_table(mag, src, "[magnet]", "magnet")
    return [spec], dia, length


def parse_layout(doc: dict, source: str = "<layout>") -> Layout:
    """Build a :class:`Layout` from an already parsed TOML document (see the module docstring)."""
    src = source
    check_keys(src, "top level", doc)
    units = doc.get("units")
    if units != "mm":
        _fail(src, "units", '"mm"', units)
    specs, dia, length = _parse_magnets(doc, src)
    moment, model, dims = specs[0].moment, specs[0].model, specs[0].dimensions
    array = _fill_array(doc.get("array", {}), src)
    model_error = doc.get("model_error", 0.0)
    if isinstance(model_error, bool) or not isinstance(model_error, (int, float)) or not 0 <= model_error < 1:
        _fail(src, "model_error", "a fraction of the field in [0, 1) (the relative model error)", model_error)
    noise_default = (default_noise(array) * 1e6).tolist()
    sensors = doc.get("sensor")
    if not isinstance(sensors, list) or not sensors:
        _fail(src, "[[sensor]]", "a non-empty array of tables", sensors)
    ids, pos, noise, rots, chan, addr, mux, groups = [], [], [], [], [], [], [], []
    for n, s in enumerate(sensors):
        where = f"sensor[{n}]"
        if not isinstance(s, dict):
            _fail(src, where, "a table", s)
        check_keys(src, "[[sensor]]", s, f"[[sensor]] number {n + 1}")
        if "id" not in s:
            _fail(src, f"{where}.id", "an integer", None)
        sid = _integer(src, f"{where}.id", s["id"], 0)
        if sid in ids:
            _fail(src, f"{where}.id", "unique", sid)
        where = f"sensor id {sid}"
        p = s.get("position")
        if not (isinstance(p, list) and len(p) == 3):
            _fail(src, f"{where} position", "a list of 3 numbers (mm)", p)
        pos.append([_number(src, f"{where} position", v) * 1e-3 for v in p])
        noise.append(_noise(src, f"{where} noise", s.get("noise", noise_default)))
        r = s.get("rotation")
        R = None
        if r is not None:
            ok = isinstance(r, list) and len(r) == 3 and all(isinstance(row, list) and len(row) == 3 for row in r)
            if not ok:
                _fail(src, f"{where} rotation", "a 3x3 list of lists", r)
            R = np.array([[_number(src, f"{where} rotation", v) for v in row] for row in r])
            if not np.allclose(R @ R.T, np.eye(3), atol=1e-6):
                _fail(
                    src,
                    f"{where} rotation",
                    "an orthonormal matrix (rows: the sensor's x, y, z axes in the array frame)",
                    r,
                )
        axes = s.get("axes", doc.get("axes"))
        if axes is not None:
            A = axis_map(axes, src, f"{where} axes")
            R = A if R is None else A @ R
        rots.append(R)
        chan.append(None if "channel" not in s else _integer(src, f"{where} channel", s["channel"], 0, 7))
        addr.append(None if "address" not in s else _integer(src, f"{where} address", s["address"], 0, 127))
        mux.append(None if "mux" not in s else _integer(src, f"{where} mux", s["mux"], 0, 127))
        grp = s.get("group")
        if grp is not None and not (isinstance(grp, str) and grp):
            _fail(src, f"{where} group", "a non-empty string", grp)
        groups.append(grp)
        ids.append(sid)
    if any(g is not None for g in groups) and not all(g is not None for g in groups):
        _fail(src, "[[sensor]] group", "given for every sensor or for none", groups)
    _check_wiring(src, ids, mux, chan, addr)
    rotations = None
    if any(r is not None for r in rots):
        rotations = np.stack([np.eye(3) if r is None else r for r in rots])
    opt = lambda v: None if all(x is None for x in v) else tuple(v)  # noqa: E731
    return Layout(
        ids=np.array(ids),
        positions=np.array(pos),
        noise=np.array(noise),
        moment=moment,
        rotations=rotations,
        magnet_diameter=dia,
        magnet_length=length,
        magnet_model=model,
        magnet_dimensions=dims,
        channel=opt(chan),
        address=opt(addr),
        mux=opt(mux),
        groups=opt(groups),
        array=array,
        source=src,
        magnets=tuple(specs),
        model_error=float(model_error),
    )


def _check_wiring(src, ids, mux, chan, addr) -> None:
    """Two chips cannot answer one address on one bus segment: refuse it here, not at `magloc flash`.

    A segment is a mux channel, or the bare bus (no mux; channel 0), as magloc.device.flash wires them."""
    seen = {}
    for sid, m, c, a in zip(ids, mux, chan, addr, strict=True):
        if a is None:
            continue  # no wiring given (a layout for the simulator or the fit only)
        key = (m or 0, c or 0, a)
        if key in seen:
            raise InputError(
                f"{src}: sensor ids {seen[key]} and {sid} are both wired to mux 0x{key[0]:02x} channel {key[1]} "
                f"address 0x{key[2]:02x}; two chips cannot share an address on one bus: give each its own "
                "address or channel"
            )
        seen[key] = sid


def load_layout(path) -> Layout:
    """Read a layout TOML file (format in the module docstring).

    Raises
    ------
    InputError
        Unreadable file, TOML syntax error, or a key with a bad value; the message names the file,
        the key and the value.

    Whether the sensors can determine a pose at all is the fit's question, asked by its callers:
    :func:`magloc.localize.fit.crlb.check_layout` (every command does, through
    :func:`magloc.localize.fit.crlb.load_solvable_layout`).
    """
    return parse_layout(toml.load(path, "layout"), str(path))


# ----------------------------------------------------------------------------------------------
# writing


def _noise_value(noise):
    """One sensor's noise (3,) T as written to a file: one number when the axes agree, else [x, y, z] µT."""
    ut = noise * 1e6
    return float(ut[0]) if np.all(ut == ut[0]) else ut


def dump_layout(layout: Layout, path) -> None:
    """Write ``layout`` as a TOML file that :func:`load_layout` reads back to an equal layout."""
    lines = ['units = "mm"']
    if layout.model_error:
        lines.append(f"model_error = {toml.format_value(layout.model_error)}  # relative to the field")
    single = layout.n_magnets == 1 and layout.magnets[0].name is None
    for k, mag in enumerate(layout.magnets):
        lines += ["", "[magnet]" if single else "[[magnet]]"]
        if mag.name is not None:
            lines.append(f"name = {toml.format_value(mag.name)}")
        lines.append(f"moment = {toml.format_value(mag.moment)}  # A·m²")
        if k == 0 and layout.magnet_diameter is not None:
            lines.append(f"diameter = {toml.format_value(layout.magnet_diameter * 1e3)}  # mm")
        if k == 0 and layout.magnet_length is not None:
            lines.append(f"length = {toml.format_value(layout.magnet_length * 1e3)}  # mm")
        if mag.model != "dipole":
            lines.append(f"model = {toml.format_value(mag.model)}")
        dims = layout.magnet_dimensions if k == 0 else mag.dimensions
        if dims:
            lines.append(f"dimensions = {toml.format_value([d * 1e3 for d in dims])}  # mm")
    arr = layout.array or {}
    scalars = {k: v for k, v in arr.items() if not isinstance(v, dict) and v is not None}
    tables = {k: v for k, v in arr.items() if isinstance(v, dict)}
    lines += ["", "[array]"] + [f"{k} = {toml.format_value(v)}" for k, v in scalars.items()]
    for name, tab in tables.items():
        lines += ["", f"[array.{name}]"] + [f"{k} = {toml.format_value(v)}" for k, v in tab.items() if v is not None]
    for n in range(layout.n_sensors):
        lines += toml.sensor_table(
            layout.ids[n],
            f"position = {toml.format_value(layout.positions[n] * 1e3)}  # mm",
            f"noise = {toml.format_value(_noise_value(layout.noise[n]))}  # µT RMS (x, y, z)",
        )
        if layout.rotations is not None:
            lines.append(f"rotation = {toml.format_value([list(r) for r in layout.rotations[n]])}")
        for key in ("channel", "address", "mux"):
            vals = getattr(layout, key)
            if vals is not None and vals[n] is not None:
                lines.append(f"{key} = {int(vals[n])}")
        if layout.groups is not None:
            lines.append(f"group = {toml.format_value(layout.groups[n])}")
    write_text_atomic(path, "\n".join(lines) + "\n")
