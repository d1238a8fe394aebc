"""Magnet paths: a time series of poses (position and unit axis) for the simulator.

SI units in this module: positions in m, time in s. The axis is the unit vector from the south to
the north pole. `parse_path` reads the command-line form, whose numbers are in mm.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from magloc.errors import InputError
from magloc.validate import floats

__all__ = [
    "MagnetPath",
    "circle",
    "from_truth_csv",
    "grid",
    "line",
    "parse_path",
    "random_axes",
    "random_volume",
    "static",
]


@dataclass(frozen=True)
class MagnetPath:
    """Poses over time.

    Attributes
    ----------
    t : ndarray, shape (T,)
        Time in s.
    position : ndarray, shape (T, 3)
        Magnet centre in m, array frame.
    axis : ndarray, shape (T, 3)
        Unit magnetic axis (south to north), array frame.
    """

    t: np.ndarray
    position: np.ndarray
    axis: np.ndarray

    def __post_init__(self) -> None:
        t = np.asarray(self.t, dtype=float).reshape(-1)
        p = np.asarray(self.position, dtype=float).reshape(-1, 3)
        a = np.asarray(self.axis, dtype=float)
        a = np.broadcast_to(a, p.shape).copy() if a.size == 3 else a.reshape(-1, 3)
        if not len(t) == len(p) == len(a):
            msg = f"Input path must have as many times as poses; instead received {len(t)}, {len(p)}, {len(a)}."
            raise InputError(msg)
        norm = np.linalg.norm(a, axis=1, keepdims=True)
        if np.any(norm == 0) or not np.all(np.isfinite(a)) or not np.all(np.isfinite(p)):
            msg = "Input path must have finite positions and non-zero axes."
            raise InputError(msg)
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "position", p)
        object.__setattr__(self, "axis", a / norm)

    def __len__(self) -> int:
        return len(self.t)

    def repeat(self, k: int, rate_hz: float | None = None) -> MagnetPath:
        """Hold each pose for ``k`` consecutive samples (time re-spaced at ``rate_hz`` if given)."""
        p = np.repeat(self.position, k, axis=0)
        a = np.repeat(self.axis, k, axis=0)
        if rate_hz is None:
            dt = float(np.median(np.diff(self.t))) / k if len(self.t) > 1 else 1.0
            rate_hz = 1.0 / dt
        return MagnetPath(np.arange(len(p)) / rate_hz, p, a)


def _times(n: int, rate_hz: float) -> np.ndarray:
    if n < 1 or rate_hz <= 0:
        msg = f"Input steps and rate must be positive; instead received {n!r}, {rate_hz!r}."
        raise InputError(msg)
    return np.arange(n) / float(rate_hz)


def random_axes(n: int, rng: np.random.Generator) -> np.ndarray:
    """``n`` unit vectors uniform on the sphere, shape (n, 3)."""
    v = rng.standard_normal((n, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def static(position, axis=(0.0, 0.0, 1.0), n: int = 1, rate_hz: float = 50.0) -> MagnetPath:
    """The magnet held at one pose for ``n`` samples."""
    p = np.broadcast_to(np.asarray(position, dtype=float), (n, 3))
    return MagnetPath(_times(n, rate_hz), p, np.broadcast_to(np.asarray(axis, float), (n, 3)))


def line(start, end, n: int, axis=(0.0, 0.0, 1.0), rate_hz: float = 50.0) -> MagnetPath:
    """``n`` evenly spaced poses from ``start`` to ``end`` (both included)."""
    s = np.linspace(0.0, 1.0, n)[:, None]
    p = (1 - s) * np.asarray(start, float) + s * np.asarray(end, float)
    return MagnetPath(_times(n, rate_hz), p, np.broadcast_to(np.asarray(axis, float), (n, 3)))


def circle(center, radius: float, n: int, axis="tangent", rate_hz: float = 50.0) -> MagnetPath:
    """``n`` poses on a horizontal circle; ``axis="tangent"`` points the axis along the motion."""
    phi = 2 * np.pi * np.arange(n) / n
    c = np.asarray(center, float)
    p = c + radius * np.stack([np.cos(phi), np.sin(phi), np.zeros(n)], axis=1)
    if isinstance(axis, str):
        if axis != "tangent":
            msg = f"Input axis must be 'tangent' or a vector; instead received {axis!r}."
            raise InputError(msg)
        a = np.stack([-np.sin(phi), np.cos(phi), np.zeros(n)], axis=1)
    else:
        a = np.broadcast_to(np.asarray(axis, float), (n, 3))
    return MagnetPath(_times(n, rate_hz), p, a)


def grid(xs, ys, zs, axis=(0.0, 0.0, 1.0), rate_hz: float = 50.0) -> MagnetPath:
    """All poses of the grid ``xs × ys × zs`` (1-D arrays, m), x fastest."""
    z, y, x = np.meshgrid(np.asarray(zs, float), np.asarray(ys, float), np.asarray(xs, float), indexing="ij")
    p = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    return MagnetPath(_times(len(p), rate_hz), p, np.broadcast_to(np.asarray(axis, float), p.shape))


def random_volume(lo, hi, n: int, rng: np.random.Generator, axis=None, rate_hz: float = 50.0) -> MagnetPath:
    """``n`` poses uniform in the box ``lo..hi``; axes uniform on the sphere unless ``axis`` is given."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    p = lo + (hi - lo) * rng.random((n, 3))
    a = random_axes(n, rng) if axis is None else np.broadcast_to(np.asarray(axis, float), (n, 3))
    return MagnetPath(_times(n, rate_hz), p, a)


def from_truth_csv(path: str | Path) -> MagnetPath:
    """Read a truth CSV (``t,x,y,z,mx,my,mz``, mm) with the engine's reader."""
    from magloc import tables  # engine module: one CSV reader for the project

    truth = tables.read_truth(path)
    return MagnetPath(truth.t, truth.position, truth.axis)


def _vec(text: str, what: str) -> np.ndarray:
    return floats(text, 3, what, "three comma-separated numbers (mm)")


_PATH_FORMS = (
    "static:X,Y,Z | line:X0,Y0,Z0:X1,Y1,Z1 | circle:CX,CY,CZ:R | grid:X0,X1,NX:Y0,Y1,NY:Z0,Z1,NZ | "
    "random:X0,Y0,Z0:X1,Y1,Z1 | csv:FILE (all in mm)"
)


def parse_path(spec: str, steps: int, rate_hz: float, axis, rng: np.random.Generator) -> MagnetPath:
    """Build a path from its command-line form (mm): see ``_PATH_FORMS``.

    ``axis`` is a unit vector, ``"random"`` (one uniform axis per pose) or ``"tangent"`` (circle).
    """
    kind, _, rest = spec.partition(":")
    parts = rest.split(":") if rest else []
    mm = 1e-3
    try:
        if kind == "csv":
            return from_truth_csv(rest)
        fixed = None if isinstance(axis, str) else axis
        if kind == "static" and len(parts) == 1:
            path = static(_vec(parts[0], "position") * mm, (0, 0, 1), steps, rate_hz)
        elif kind == "line" and len(parts) == 2:
            path = line(_vec(parts[0], "start") * mm, _vec(parts[1], "end") * mm, steps, (0, 0, 1), rate_hz)
        elif kind == "circle" and len(parts) == 2:
            ax = "tangent" if isinstance(axis, str) and axis == "tangent" else (0, 0, 1)
            path = circle(_vec(parts[0], "center") * mm, float(parts[1]) * mm, steps, ax, rate_hz)
        elif kind == "grid" and len(parts) == 3:
            axes = []
            for part in parts:
                a0, a1, na = part.split(",")
                axes.append(np.linspace(float(a0), float(a1), int(na)) * mm)
            path = grid(*axes, (0, 0, 1), rate_hz)
        elif kind == "random" and len(parts) == 2:
            path = random_volume(_vec(parts[0], "lo") * mm, _vec(parts[1], "hi") * mm, steps, rng, None, rate_hz)
        else:
            raise ValueError
    except InputError:
        raise
    except ValueError:
        msg = f"Input path must be one of {_PATH_FORMS}; instead received {spec!r}."
        raise InputError(msg) from None
    if isinstance(axis, str) and axis == "random" and kind != "random":
        return MagnetPath(path.t, path.position, random_axes(len(path), rng))
    if fixed is not None:
        return MagnetPath(path.t, path.position, np.broadcast_to(np.asarray(fixed, float), path.position.shape))
    return path
