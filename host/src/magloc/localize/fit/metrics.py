"""The paper's accuracy metrics (eqs. 10-12), vectorized over frames. Units follow the inputs."""

from __future__ import annotations

import numpy as np

__all__ = ["angle_error", "orientation_error", "position_error"]


def position_error(estimate, truth):
    """Eq. 10: Euclidean distance between estimated and true positions, shape (...,)."""
    d = np.asarray(estimate, float) - np.asarray(truth, float)
    return np.sqrt(np.einsum("...i,...i->...", d, d))


def orientation_error(estimate, truth):
    """Eq. 11: Euclidean distance between the (unit) estimated and true axis vectors, shape (...,)."""
    return position_error(estimate, truth)


def angle_error(estimate, truth, *, signed_axis: bool = True):
    """Eq. 12: angle between estimated and true axes, rad, shape (...,).

    The paper takes ``arccos |cos θ|``, which ignores the axis sign (at most 90°). Our axis has a
    sign (south to north), and a flipped axis is a wrong answer, so by default the angle is
    ``arccos(cos θ)`` in [0, π]; ``signed_axis=False`` gives the paper's form.
    """
    a = np.asarray(estimate, float)
    b = np.asarray(truth, float)
    c = np.einsum("...i,...i->...", a, b) / (np.linalg.norm(a, axis=-1) * np.linalg.norm(b, axis=-1))
    if not signed_axis:
        c = np.abs(c)
    return np.arccos(np.clip(c, -1.0, 1.0))
