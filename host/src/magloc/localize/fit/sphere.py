"""The unit sphere the magnet's axis lives on: a tangent basis at an axis and the exponential map.

A leaf module: the field models (for the axis derivatives of finite magnets), the fit's unknowns and
the reference frame all need these, and none of them may import the others for it. Shapes ``(..., 3)``
for axes, ``(..., 2)`` for tangent steps (rad).
"""

from __future__ import annotations

import numpy as np

__all__ = ["cross", "exp_axis", "tangent_basis"]


def cross(a, b):
    """``np.cross`` over the last axis, without its axis bookkeeping (it dominated small solves)."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack((a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0), axis=-1)


def tangent_basis(axis):
    """Orthonormal ``(e1, e2)`` spanning the plane perpendicular to each unit ``axis`` (..., 3).

    ``e1`` is built from the array axis least aligned with ``axis``, so the basis is smooth away from
    those switch points and never degenerate.
    """
    u = np.asarray(axis, dtype=float)
    pick = np.argmin(np.abs(u), axis=-1)
    helper = np.eye(3)[pick]
    e1 = cross(u, helper)
    e1 /= np.linalg.norm(e1, axis=-1, keepdims=True)
    e2 = cross(u, e1)
    return e1, e2


def exp_axis(axis, t, basis=None):
    """Move unit ``axis`` (..., 3) by tangent step ``t`` (..., 2) rad along the great circle."""
    e1, e2 = tangent_basis(axis) if basis is None else basis
    v = t[..., :1] * e1 + t[..., 1:2] * e2
    ang = np.linalg.norm(v, axis=-1, keepdims=True)
    safe = np.where(ang > 0, ang, 1.0)
    new = np.cos(ang) * axis + np.where(ang > 0, np.sin(ang) / safe, 1.0) * v
    return new / np.linalg.norm(new, axis=-1, keepdims=True)  # remove rounding drift
