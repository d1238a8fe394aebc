"""Field sources for the simulator: a point dipole (the engine's model) or a finite cylinder (exact).

SI units: positions in m, fields in T, moments in A·m², remanence in T. Fields come out in the array
frame, shape (T, S, 3) for T poses and S sensors.

The point dipole calls :func:`magloc.localize.fit.dipole.dipole_field`, the same formula the solver fits, so a
dipole simulation tests the solver against its own model. The cylinder uses magpylib's exact
field of a uniformly magnetized cylinder (install the ``sim`` extra: ``pip install magloc[sim]``),
which differs from the dipole near the magnet and converges to it far away; that is the model
error a real magnet brings.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from magloc.errors import InputError
from magloc.localize.fit.dipole import MU0, dipole_field, moment_from_cylinder
from magloc.localize.fit.magnet_models import MagnetSpec, magnet_field

__all__ = ["Cylinder", "FiniteMagnet", "PointDipole", "Source", "source_from_layout"]


@dataclass(frozen=True)
class PointDipole:
    """A point dipole of moment ``moment`` A·m²."""

    moment: float

    def field(self, sensor_pos: np.ndarray, position: np.ndarray, axis: np.ndarray) -> np.ndarray:
        """Field at the sensors for each pose.

        Parameters
        ----------
        sensor_pos : ndarray, shape (S, 3)
            Sensor positions, m.
        position, axis : ndarray, shape (T, 3)
            Magnet centre (m) and unit axis per pose.

        Returns
        -------
        ndarray, shape (T, S, 3)
            Flux density in T, array frame.
        """
        return dipole_field(sensor_pos, np.atleast_2d(position), np.atleast_2d(axis), self.moment)


@dataclass(frozen=True)
class Cylinder:
    """A uniformly magnetized cylinder (axial magnetization), exact field from magpylib.

    Parameters
    ----------
    diameter, length : float
        Size in m.
    remanence : float
        Polarization J = Br in T; the moment is ``Br·V/μ0`` (``moment`` property).
    """

    diameter: float
    length: float
    remanence: float

    def __post_init__(self) -> None:
        for name in ("diameter", "length", "remanence"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                msg = f"Input cylinder {name} must be a positive number; instead received {v!r}."
                raise InputError(msg)

    @classmethod
    def from_moment(cls, moment: float, diameter: float, length: float) -> Cylinder:
        """The cylinder of the given size whose moment is ``moment`` A·m²."""
        volume = np.pi * (diameter / 2) ** 2 * length
        return cls(diameter, length, moment * MU0 / volume)

    @property
    def moment(self) -> float:
        """Magnetic moment in A·m²."""
        return moment_from_cylinder(self.remanence, self.diameter, self.length)

    def field(self, sensor_pos: np.ndarray, position: np.ndarray, axis: np.ndarray) -> np.ndarray:
        """Exact field at the sensors for each pose; shapes and units as :meth:`PointDipole.field`."""
        try:
            import magpylib as magpy
        except ModuleNotFoundError as exc:  # optional dependency
            msg = "The finite-cylinder magnet needs magpylib: pip install 'magloc[sim]'."
            raise InputError(msg) from exc
        from scipy.spatial.transform import Rotation

        position = np.atleast_2d(np.asarray(position, float))
        axis = np.atleast_2d(np.asarray(axis, float))
        axis = axis / np.linalg.norm(axis, axis=1, keepdims=True)
        # Rotation taking the cylinder's own z axis onto each requested axis (shortest arc).
        z = np.array([0.0, 0.0, 1.0])
        cross = np.cross(z, axis)
        s = np.linalg.norm(cross, axis=1)
        c = axis @ z
        angle = np.arctan2(s, c)
        rotvec = np.where(
            (s > 1e-12)[:, None],
            cross / np.where(s > 1e-12, s, 1.0)[:, None] * angle[:, None],
            np.where((c < 0)[:, None], np.array([np.pi, 0.0, 0.0]), 0.0),
        )
        magnet = magpy.magnet.Cylinder(
            polarization=(0.0, 0.0, self.remanence),
            dimension=(self.diameter, self.length),
            position=position,
            orientation=Rotation.from_rotvec(rotvec),
        )
        B = magnet.getB(np.asarray(sensor_pos, float))
        return np.asarray(B, dtype=float).reshape(len(position), len(sensor_pos), 3)


@dataclass(frozen=True)
class FiniteMagnet:
    """A magnet of any model of :mod:`magloc.localize.fit.magnet_models` (closed-form field, no extra dependency)."""

    spec: MagnetSpec

    @property
    def moment(self) -> float:
        """Magnetic moment in A·m²."""
        return self.spec.moment

    def field(self, sensor_pos: np.ndarray, position: np.ndarray, axis: np.ndarray) -> np.ndarray:
        """Field at the sensors for each pose; shapes and units as :meth:`PointDipole.field`."""
        position = np.atleast_2d(np.asarray(position, float))
        axis = np.atleast_2d(np.asarray(axis, float))
        axis = axis / np.linalg.norm(axis, axis=1, keepdims=True)
        return magnet_field(self.spec, np.asarray(sensor_pos, float), position, axis)


Source = PointDipole | Cylinder | FiniteMagnet


def source_from_layout(layout, kind: str = "dipole") -> Source:
    """The magnet a layout describes, as a point dipole or (``kind="cylinder"``) a finite cylinder.

    The cylinder needs the layout's magnet diameter and length; its remanence follows from the
    layout's moment, so both sources have the same moment. ``kind="layout"`` takes the layout's own
    ``[magnet] model`` (closed-form fields of :mod:`magloc.localize.fit.magnet_models`).
    """
    if kind == "layout":
        spec = layout.magnet
        return PointDipole(spec.moment) if spec.model == "dipole" else FiniteMagnet(spec)
    if kind == "dipole":
        return PointDipole(layout.moment)
    if kind == "cylinder":
        if layout.magnet_diameter is None or layout.magnet_length is None:
            msg = (
                f"Input layout {layout.source or ''} must give [magnet] diameter and length for the "
                "cylinder model; instead received none."
            )
            raise InputError(msg)
        return Cylinder.from_moment(layout.moment, layout.magnet_diameter, layout.magnet_length)
    msg = f"Input magnet model must be 'layout', 'dipole' or 'cylinder'; instead received {kind!r}."
    raise InputError(msg)
