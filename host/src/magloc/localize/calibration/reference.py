"""The array's frame and the reference's: registration, the tracked tool, and rotations.

A reference (optical tracker, robot, jig) reports a *tracked point* ``q`` and a *tracked axis* ``a`` in
its own frame. The magnet's centre ``c`` and magnetic axis ``u`` in the array's frame follow from

    c_ref = q − L a − Σ_k w_k e_k          (tool offset: L along the axis, w across it)
    u_ref = normalize(a + τ_1 e_1 + τ_2 e_2)   (magnetic axis tilted by τ from the tracked axis)
    c = Rᵀ (c_ref − t),   u = Rᵀ u_ref        (registration: x_ref = R x_array + t)

where ``(e_1, e_2)`` is the tool's cross-axis frame: the tool's own x and y axes when the truth gives
its orientation (quaternion), else the frame of a tool that swings without twisting about its axis
(:func:`swing_basis`: a fixed basis at the tool's mean direction ``reference_axis`` carried onto ``a``
by the smallest rotation; smooth for every axis within 180° of the reference), turned by the tool's
mean ``roll`` from that frame when the calibration saw its orientation. A pose fitted in the array frame
maps back with :meth:`ToolFrame.to_reference` in that same frame, as a 5-DOF fit cannot see the roll:
a tool that turns about its axis during a recording moves the tracked point on a circle of the across
offset's radius that no field can show. Without a ``reference_axis`` (calibrations written before
it), the frame is :func:`magloc.localize.fit.sphere.tangent_basis` of ``a``, which turns by 90° where the
axis crosses a diagonal between the array axes. SI units: m, rad.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from magloc.localize.fit.sphere import tangent_basis

__all__ = ["ToolFrame", "kabsch", "mean_direction", "quaternion_matrix", "rotvec_matrix", "swing_basis"]


def rotvec_matrix(w) -> np.ndarray:
    """Rotation matrices ``(..., 3, 3)`` from rotation vectors ``(..., 3)`` rad (Rodrigues)."""
    w = np.asarray(w, dtype=float)
    th = np.linalg.norm(w, axis=-1)[..., None, None]
    K = np.zeros(w.shape[:-1] + (3, 3))
    K[..., 0, 1], K[..., 0, 2], K[..., 1, 2] = -w[..., 2], w[..., 1], -w[..., 0]
    K = K - np.swapaxes(K, -1, -2)
    with np.errstate(invalid="ignore", divide="ignore"):
        a = np.where(th > 1e-8, np.sin(th) / th, 1.0 - th**2 / 6)
        b = np.where(th > 1e-8, (1 - np.cos(th)) / th**2, 0.5 - th**2 / 24)
    return np.eye(3) + a * K + b * (K @ K)


def matrix_rotvec(R) -> np.ndarray:
    """Rotation vector (3,) rad of a rotation matrix (3, 3)."""
    from scipy.spatial.transform import Rotation

    return Rotation.from_matrix(np.asarray(R, float)).as_rotvec()


def quaternion_matrix(q) -> np.ndarray:
    """Rotation matrices ``(..., 3, 3)`` (body → reference) from quaternions ``(..., 4)`` ordered w, x, y, z."""
    q = np.asarray(q, dtype=float)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    w, x, y, z = np.moveaxis(q, -1, 0)
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
            np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
            np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
        ],
        -2,
    )


def kabsch(a, b, weights=None) -> np.ndarray:
    """The rotation ``R`` (3, 3) minimizing ``Σ w |b_i − R a_i|²`` for (centred) vectors ``a``, ``b`` (N, 3)."""
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    w = np.ones(len(a)) if weights is None else np.asarray(weights, float)
    H = (a * w[:, None]).T @ b
    U, _, Vt = np.linalg.svd(H)
    d = np.sign(np.linalg.det(Vt.T @ U.T))
    return Vt.T @ np.diag([1.0, 1.0, d]) @ U.T


def swing_basis(axis, reference):
    """``(e1, e2)`` (..., 3) across ``axis`` (..., 3) for a tool swinging without twist from ``reference`` (3,).

    ``tangent_basis(reference)`` carried onto each axis by the smallest rotation taking ``reference``
    to it (Rodrigues: ``R f = f + v × f + v × (v × f) / (1 + c)``, ``v = r × a``, ``c = r·a``).
    """
    r = np.asarray(reference, float)
    r = r / np.linalg.norm(r)
    a = np.asarray(axis, float)
    f1, f2 = tangent_basis(r)
    v = np.cross(r, a)
    k = 1.0 / np.maximum(1.0 + a @ r, 1e-12)[..., None]  # the axis opposite the reference has no swing

    def carry(f):
        vf = np.cross(v, f)
        return f + vf + np.cross(v, vf) * k

    return carry(f1), carry(f2)


def mean_direction(axis):
    """The unit mean of tracked axes (F, 3), or None when they point every way (mean shorter than 0.5):
    the reference of :func:`swing_basis`."""
    m = np.mean(np.asarray(axis, float), axis=0)
    n = float(np.linalg.norm(m))
    return m / n if n >= 0.5 else None


def tool_roll(axis, quaternion, reference):
    """The tool's turn about its axis from the swing frame, per frame (F,) rad: the angle of the tool's own
    x axis (from ``quaternion`` (F, 4)) in the swing frame's ``(e1, e2)``."""
    e1, e2 = swing_basis(axis, reference)
    x = quaternion_matrix(quaternion)[..., :, 0]
    return np.arctan2(np.einsum("fi,fi->f", x, e2), np.einsum("fi,fi->f", x, e1))


@dataclass(frozen=True)
class ToolFrame:
    """Registration (array → reference) and the tracked tool's geometry. SI units.

    Attributes
    ----------
    rotation : ndarray, shape (3, 3)
        ``R`` with ``x_ref = R x_array + t``.
    translation : ndarray, shape (3,)
        ``t``, m.
    along : float
        Tracked point's distance ahead of the magnet centre along the axis, m.
    across : ndarray, shape (2,)
        Tracked point's offset across the axis in the tool's cross frame, m.
    tilt : ndarray, shape (2,)
        Magnetic axis minus tracked axis in the cross frame, rad (small-angle components).
    reference_axis : ndarray, shape (3,) or None
        The tool's mean direction in the reference frame, the reference of the swing frame
        (:func:`swing_basis`); None: :func:`magloc.localize.fit.sphere.tangent_basis` of the axis.
    roll : float
        The tool's mean turn about its axis from the swing frame, rad: its cross frame when no
        orientation is given (measured by the calibration from the truth's quaternions).
    """

    rotation: np.ndarray = field(default_factory=lambda: np.eye(3))
    translation: np.ndarray = field(default_factory=lambda: np.zeros(3))
    along: float = 0.0
    across: np.ndarray = field(default_factory=lambda: np.zeros(2))
    tilt: np.ndarray = field(default_factory=lambda: np.zeros(2))
    reference_axis: np.ndarray | None = None
    roll: float = 0.0

    def cross_basis(self, axis, quaternion=None, roll=None):
        """The tool's cross-axis unit vectors ``(e1, e2)``, each (..., 3), for tracked ``axis`` (..., 3): the
        tool's own x, y axes with an orientation ``quaternion``, else the swing frame turned by ``roll``
        (default :attr:`roll`; (F,) per frame), else the tangent basis."""
        if quaternion is not None:
            Q = quaternion_matrix(quaternion)
            return Q[..., :, 0], Q[..., :, 1]
        if self.reference_axis is None:
            return tangent_basis(axis)
        e1, e2 = swing_basis(axis, self.reference_axis)
        psi = np.asarray(self.roll if roll is None else roll, float)[..., None]
        if not np.any(psi):
            return e1, e2
        c, s = np.cos(psi), np.sin(psi)
        return c * e1 + s * e2, c * e2 - s * e1

    @property
    def is_identity(self) -> bool:
        """No registration and no tool: the reference frame is the array's and the point the magnet centre."""
        return (
            np.allclose(self.rotation, np.eye(3))
            and not np.any(self.translation)
            and self.along == 0
            and not np.any(self.across)
        )

    def to_array(self, point, axis, quaternion=None):
        """Magnet centre and magnetic axis in the array frame, each (F, 3), from reference-frame truth (F, 3)."""
        a = np.asarray(axis, float)
        e1, e2 = self.cross_basis(a, quaternion)
        c_ref = np.asarray(point, float) - self.along * a - self.across[0] * e1 - self.across[1] * e2
        u_ref = a + self.tilt[0] * e1 + self.tilt[1] * e2
        u_ref = u_ref / np.linalg.norm(u_ref, axis=-1, keepdims=True)
        return (c_ref - self.translation) @ self.rotation, u_ref @ self.rotation

    def to_reference(self, position, axis, roll=None):
        """Tracked point and tracked axis in the reference frame, each (F, 3), from an array-frame fit (F, 3).

        Inverts :meth:`to_array` in the cross frame of :meth:`cross_basis` without an orientation (the fit
        has no roll; ``roll`` (F,) rad gives one per frame, as the simulator does); the tilt is undone by
        a fixed-point iteration (eight rounds: each gains the tilt in rad as a factor).
        """
        c_ref = np.asarray(position, float) @ self.rotation.T + self.translation
        u_ref = np.asarray(axis, float) @ self.rotation.T
        a = u_ref
        for _ in range(8 if np.any(self.tilt) else 0):
            e1, e2 = self.cross_basis(a, roll=roll)
            # u = (a + τ·e) / sqrt(1 + |τ|²) as e ⊥ a are unit vectors
            a = u_ref * np.sqrt(1 + self.tilt @ self.tilt) - self.tilt[0] * e1 - self.tilt[1] * e2
            a = a / np.linalg.norm(a, axis=-1, keepdims=True)
        e1, e2 = self.cross_basis(a, roll=roll)
        return c_ref + self.along * a + self.across[0] * e1 + self.across[1] * e2, a
