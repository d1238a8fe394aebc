"""Rauch–Tung–Striebel smoothing of a recorded constant-velocity filter run (one segment at a time).

On a recording the future is known: each frame's pose can use the frames after it too. Backwards over
a segment of :class:`magloc.localize.tracking.motion.Step` records (the filter's states between two
starts), with ``x_{k|k}, P_{k|k}`` the filtered state and ``x_{k+1|k}, P_{k+1|k}, M_{k+1}`` the next
frame's prediction and its transition Jacobian::

    G_k     = P_{k|k} M_{k+1}ᵀ P_{k+1|k}⁻¹
    x_{k|N} = x_{k|k} ⊕ G_k (x_{k+1|N} ⊖ x_{k+1|k})
    P_{k|N} = P_{k|k} + G_k (P_{k+1|N} − P_{k+1|k}) G_kᵀ

``⊖`` and ``⊕`` are the error-state difference and step of the filter: plain for positions and
velocities, the tangent-plane logarithm and exponential map for the axis (in the basis of the axis
the covariance is expressed in), the axis rate's tangent components. The last frame of a segment keeps
its filtered state. SI units.
"""

from __future__ import annotations

import numpy as np

from magloc.localize.fit.lm_frame import frame_basis
from magloc.localize.tracking.motion import STATE_SIZE, Step, move_axes, transport

__all__ = ["smooth_segment"]


def smooth_segment(steps: list[Step]):
    """Smoothed poses of one segment.

    Returns
    -------
    position, axis : ndarray, shape (n, K, 3)
        m and unit vectors.
    P : ndarray, shape (n, 10K, 10K)
        The smoothed error-state covariance (error-state order, the axis in the tangent basis of the
        frame's filtered axis, which the smoothed one differs from by a fraction of its σ).
    """
    n = len(steps)
    K = steps[0].state[0].shape[0]
    pos = np.empty((n, K, 3))
    ax = np.empty((n, K, 3))
    Ps = np.empty((n, STATE_SIZE * K, STATE_SIZE * K))
    x = _copy(steps[-1].state)
    P = steps[-1].P
    pos[-1], ax[-1], Ps[-1] = x[0], x[2], P
    for k in range(n - 2, -1, -1):
        cur, nxt = steps[k], steps[k + 1]
        pred_state, P_pred, M = nxt.pred
        G = np.linalg.solve(P_pred.T, (cur.P @ M.T).T).T  # P_{k|k} Mᵀ P_{k+1|k}⁻¹ (P_pred symmetric)
        dx = _difference(x, pred_state)
        x = _step(cur.state, G @ dx)
        P = cur.P + G @ (P - P_pred) @ G.T
        P = 0.5 * (P + P.T)
        pos[k], ax[k], Ps[k] = x[0], x[2], P
    return pos, ax, Ps


def _copy(state):
    return tuple(a.copy() for a in state)


def _difference(a, b) -> np.ndarray:
    """``a ⊖ b`` (10K,): the error state of ``a`` relative to ``b`` in the tangent basis of b's axes."""
    pa, va, ua, wa = a
    pb, vb, ub, wb = b
    K = pa.shape[0]
    out = np.zeros((K, STATE_SIZE))
    out[:, 0:3] = pa - pb
    out[:, 3:6] = va - vb
    for k in range(K):
        e1, e2 = frame_basis(ub[k])
        c = float(np.clip(ua[k] @ ub[k], -1.0, 1.0))
        perp = ua[k] - c * ub[k]
        s = float(np.sqrt(perp @ perp))
        ang = np.arctan2(s, c)
        d = perp / s if s > 0 else perp
        out[k, 6:8] = ang * np.array([d @ e1, d @ e2])
        dw = wa[k] - wb[k]
        out[k, 8:10] = [dw @ e1, dw @ e2]
    return out.reshape(-1)


def _step(state, dx):
    """``state ⊕ dx``: the error state ``dx`` (10K,) applied to ``state`` (its axes' tangent bases)."""
    p, v, u, w = state
    K = p.shape[0]
    d = dx.reshape(K, STATE_SIZE)
    bases = [frame_basis(u[k]) for k in range(K)]
    new_u = move_axes(u, d[:, 6:8], bases)
    new_w = w + np.array([d[k, 8] * bases[k][0] + d[k, 9] * bases[k][1] for k in range(K)])
    return (p + d[:, 0:3], v + d[:, 3:6], new_u, transport(new_w, u, new_u))
