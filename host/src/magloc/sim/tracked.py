"""A tracked-tool recording: what a real set-up with an external reference gets wrong, simulated.

The errors of :class:`SetupErrors` are the ones a calibration against a tracker has to find:
per-sensor misalignment, cross-axis, gains, offsets and placement; the registration between the array
and the tracker; the tracked point's offset from the magnet and the magnetic axis's tilt from the
tracked axis; a slow drift shared by each sensor group; the moment differing from the nominal one;
two sensor kinds with their own noise (the layout's per-sensor noise). The truth is what the tracker
reports: the tracked point and axis in its own frame (:mod:`magloc.localize.calibration.reference`). SI units.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from magloc.localize.calibration.reference import ToolFrame, mean_direction, rotvec_matrix
from magloc.localize.fit.dipole import to_sensor_frame
from magloc.localize.fit.magnet_models import magnet_field
from magloc.sim.simulate import ErrorSizes

__all__ = ["SetupErrors", "TrackedRecording", "simulate_tracked"]


@dataclass(frozen=True, eq=False)
class SetupErrors:
    """The true set-up, against the nominal layout.

    Attributes
    ----------
    frame : ToolFrame
        True registration, tool offset and tilt.
    matrix : ndarray, shape (S, 3, 3)
        True sensor matrix ``A_s`` (rotation error × gains, cross-axis).
    offset : ndarray, shape (S, 3)
        T.
    position : ndarray, shape (S, 3)
        Placement error, m.
    moment_factor : float
        True moment / nominal.
    drift : float
        RMS of the slow drift each group shares, T (a smoothed random walk per group and axis).
    """

    frame: ToolFrame
    matrix: np.ndarray
    offset: np.ndarray
    position: np.ndarray
    moment_factor: float = 1.0
    drift: float = 0.0

    @classmethod
    def random(cls, n_sensors: int, rng: np.random.Generator, sizes: ErrorSizes) -> SetupErrors:
        """Errors of the given ``sizes`` in random directions (registration, tilt and across: that
        magnitude; the per-sensor terms Gaussian of that RMS)."""
        S = n_sensors

        def direction(n):
            v = rng.normal(size=n)
            return v / np.linalg.norm(v)

        frame = ToolFrame(
            rotation=rotvec_matrix(direction(3) * np.radians(sizes.registration_deg)),
            translation=direction(3) * sizes.registration_mm * 1e-3,
            along=sizes.along_mm * 1e-3,
            across=direction(2) * sizes.across_mm * 1e-3,
            tilt=direction(2) * np.radians(sizes.tilt_deg),
        )
        # misalignment RMS over the sensors of the rotation angle
        rot = rotvec_matrix(rng.normal(size=(S, 3)) * np.radians(sizes.misalignment_deg) / np.sqrt(3))
        G = np.eye(3) * (1 + rng.normal(size=(S, 1, 3)) * sizes.gain)
        C = rng.normal(size=(S, 3, 3)) * sizes.cross_axis * (1 - np.eye(3))
        return cls(
            frame=frame,
            matrix=(G + C) @ rot,
            offset=rng.normal(size=(S, 3)) * sizes.offset_ut * 1e-6,
            position=rng.normal(size=(S, 3)) * sizes.position_mm * 1e-3,
            moment_factor=1.0 + sizes.moment,
            drift=sizes.drift_ut * 1e-6,
        )


@dataclass(frozen=True, eq=False)
class TrackedRecording:
    """``field`` (F, S, 3) T sensor axes; the tracker's ``point`` and ``axis`` (F, 3) and the tool's orientation
    ``quaternion`` (F, 4) w, x, y, z (its z axis the tracked axis); the true magnet pose in the array frame
    ``magnet_position``, ``magnet_axis`` (F, 3); the drift ``background`` (F, G, 3) T; the true ``frame``
    (the errors' registration and tool, with the tool's swing reference)."""

    t: np.ndarray
    field: np.ndarray
    point: np.ndarray
    axis: np.ndarray
    magnet_position: np.ndarray
    magnet_axis: np.ndarray
    background: np.ndarray
    quaternion: np.ndarray | None = None
    frame: ToolFrame | None = None


def _drift(rng, F, G, rms):
    """A slow random walk per group and axis, zero mean, scaled to ``rms``."""
    if rms == 0 or F < 2:
        return np.zeros((F, G, 3))
    walk = np.cumsum(rng.normal(size=(F, G, 3)), axis=0)
    k = max(F // 20, 1)
    kernel = np.ones(k) / k
    smooth = np.apply_along_axis(lambda v: np.convolve(v, kernel, mode="same"), 0, walk)
    smooth -= smooth.mean(axis=0)
    return smooth * rms / np.sqrt((smooth**2).mean())


def simulate_tracked(
    layout,
    position,
    axis,
    errors: SetupErrors,
    rng: np.random.Generator,
    *,
    rate: float = 10.0,
    noiseless=False,
    roll_deg: float = 0.0,
) -> TrackedRecording:
    """Readings of the true set-up for magnet poses (F, 3) in the *array* frame, and the tracker's truth.

    ``layout`` is the nominal array (its per-sensor noise is the simulated noise); the sensors really
    sit at ``positions + errors.position`` and read ``A_s R_s (B + drift) + offset + noise``. The tool
    swings without twisting from its mean direction (:func:`magloc.localize.calibration.reference.swing_basis`), turned
    about its axis by ``roll_deg`` RMS from frame to frame; its across offset and tilt are in its own frame.
    """
    position = np.asarray(position, float)
    axis = np.asarray(axis, float)
    axis = axis / np.linalg.norm(axis, axis=1, keepdims=True)
    F, S = len(position), layout.n_sensors
    spec = layout.magnet
    true_spec = type(spec)(spec.moment * errors.moment_factor, spec.model, spec.dimensions, spec.name)
    B = magnet_field(true_spec, layout.positions + errors.position, position, axis)
    bg = _drift(rng, F, len(layout.group_names), errors.drift)
    Bs = to_sensor_frame(B + bg[:, layout.group_index, :], layout.rotations)
    noise = np.broadcast_to(np.asarray(layout.noise, float).reshape(S, -1), (S, 3))
    raw = np.einsum("sij,fsj->fsi", errors.matrix, Bs) + errors.offset
    if not noiseless:
        raw = raw + rng.normal(size=(F, S, 3)) * noise
    roll = rng.normal(size=F) * np.radians(roll_deg) if roll_deg else None
    frame, point, taxis, q = _tracked(errors.frame, position, axis, roll)
    return TrackedRecording(np.arange(F) / rate, raw, point, taxis, position, axis, bg, q, frame)


def _tracked(frame: ToolFrame, position, axis, roll=None):
    """The tool's frame (its swing reference: the mean tracked axis, found by iterating), the tracker's
    point and axis (the inverse of ToolFrame.to_array) and the tool's orientation, for true magnet poses
    in the array frame."""
    from scipy.spatial.transform import Rotation

    ref = mean_direction(np.asarray(axis, float) @ frame.rotation.T)
    for _ in range(3):  # the tilt moves the tracked axes off the magnetic ones: the reference follows
        frame = dataclasses.replace(frame, reference_axis=ref)
        point, taxis = frame.to_reference(position, axis, roll)
        ref = mean_direction(taxis)
        if ref is None:  # axes every way: the tangent basis, no single swing
            frame = dataclasses.replace(frame, reference_axis=None)
            point, taxis = frame.to_reference(position, axis)
            break
    e1, e2 = frame.cross_basis(taxis, roll=roll)
    xyzw = Rotation.from_matrix(np.stack([e1, e2, taxis], axis=-1)).as_quat()
    return frame, point, taxis, xyzw[:, [3, 0, 1, 2]]
