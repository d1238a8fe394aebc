"""The calibration fit's normal equations by blocks: per sensor, global, and per frame and sensor group.

A reading of sensor ``s`` in frame ``f`` depends on that sensor's own terms (offset, gain or matrix,
position: ``p`` columns), on the ≤ 12 global terms (moment, tilt, tool, registration) and on the
background of frame ``f`` and the sensor's group (3 columns). So ``JᵀJ`` has a block-diagonal
per-sensor part, a dense global part and a block-diagonal background part (one 3×3 block per frame
and group) whose coupling to the rest is dense only within a group. :class:`Normal` forms those
blocks straight from the per-reading Jacobian (no sparse matrix), and

* :meth:`Normal.step` solves the damped system eliminating the background (Schur complement):
  the dense system left has ``S·p + 12`` unknowns whatever the number of frames;
* :meth:`Normal.variance` gives the diagonal of the covariance ``(JᵀJ + UᵀU)⁻¹``, where the rows
  ``U`` pin the background's mean over the frames to zero (the gauge the offsets carry), through
  the same elimination with the gauge as a rank-3G (Woodbury) update; it refuses an undetermined
  problem, naming the worst-determined parameters.

Order of the reduced ("r") unknowns: sensor 0's ``p`` columns, sensor 1's, …, then the global ones;
``index`` maps them to the parameter vector. Units are the fit's scaled units (see calfit).
"""

from __future__ import annotations

import numpy as np

from magloc.errors import LocalizationError
from magloc.localize.fit.lm import floored_diagonal

__all__ = ["Normal"]


class Normal:
    """``JᵀWJ`` and ``JᵀWr`` by blocks for IRLS weights ``W``.

    Parameters
    ----------
    Jl : ndarray, shape (F, S, 3, p)
        Whitened Jacobian of each reading with respect to its sensor's own terms.
    Jg : ndarray, shape (F, S, 3, ng)
        ... with respect to the global terms.
    Jb : ndarray, shape (F, S, 3, 3) or None
        ... with respect to the background of its frame and group (None: no background term).
    group : ndarray of int, shape (S,)
        Each sensor's group (0..G-1).
    r, weight : ndarray, shape (F, S, 3)
        Whitened residual and IRLS weight of each reading.
    penalty, penalty_r, penalty_w : ndarray, shapes (P, nr), (P,), (P,)
        Gauge rows acting on the reduced unknowns, their residual and weight (P may be 0).
    """

    def __init__(self, Jl, Jg, Jb, group, r, weight, penalty, penalty_r, penalty_w):
        F, S, _, p = Jl.shape
        self.F, self.S, self.p, self.ng = F, S, p, Jg.shape[-1]
        self.group = np.asarray(group, int)
        self.G = int(self.group.max()) + 1 if S else 1
        self.E = np.eye(self.G)[self.group]  # (S, G) one-hot
        wl, wg = weight[..., None] * Jl, weight[..., None] * Jg
        nr = S * p + self.ng
        # products over readings as BLAS matrix products (sensor-major copies: (S, 3F, ·))
        wl_s = _by_sensor(wl)
        A = np.zeros((nr, nr))
        per = wl_s.transpose(0, 2, 1) @ _by_sensor(Jl)  # (S, p, p) on the diagonal
        for s in range(S):
            A[s * p : (s + 1) * p, s * p : (s + 1) * p] = per[s]
        lg = (wl_s.transpose(0, 2, 1) @ _by_sensor(Jg)).reshape(S * p, self.ng)
        A[: S * p, S * p :] = lg
        A[S * p :, : S * p] = lg.T
        A[S * p :, S * p :] = wg.reshape(F * S * 3, self.ng).T @ Jg.reshape(F * S * 3, self.ng)
        rs = _by_sensor(r[..., None])  # (S, 3F, 1)
        g = np.concatenate([(wl_s.transpose(0, 2, 1) @ rs).ravel(), wg.reshape(F * S * 3, self.ng).T @ r.ravel()])
        if penalty.shape[0]:
            A += penalty.T @ (penalty_w[:, None] * penalty)
            g += penalty.T @ (penalty_w * penalty_r)
        self.A, self.g = A, g  # (nr, nr), (nr,)
        self.has_background = Jb is not None
        if self.has_background:
            wb = weight[..., None] * Jb
            self.Nlb = wl.swapaxes(-1, -2) @ Jb  # (F, S, p, 3)
            self.Ngb = self._group_sum(wg.swapaxes(-1, -2) @ Jb)  # (F, G, ng, 3)
            self.Nbb = self._group_sum(wb.swapaxes(-1, -2) @ Jb)  # (F, G, 3, 3)
            self.gb = self._group_sum((wb.swapaxes(-1, -2) @ r[..., None])[..., 0])  # (F, G, 3)

    def _group_sum(self, a):
        """Sum ``a`` (F, S, ...) over the sensors of each group: (F, G, ...)."""
        out = np.tensordot(self.E, a, axes=([0], [1]))  # (G, F, ...)
        return np.moveaxis(out, 0, 1)

    # -- elimination of the background ---------------------------------------------------------
    def _reduce(self, A, Binv):
        """``A − N_rb B⁻¹ N_br`` and the products ``N_rb B⁻¹`` (per sensor and global) for blocks ``Binv``."""
        S, p = self.S, self.p
        Kl = self.Nlb @ Binv[:, self.group]  # (F, S, p, 3)
        Kg = self.Ngb @ Binv  # (F, G, ng, 3)
        R = A.copy()
        for g in range(self.G):
            sg = np.flatnonzero(self.group == g)
            cols = (sg[:, None] * p + np.arange(p)).ravel()
            left = Kl[:, sg].transpose(1, 2, 0, 3).reshape(len(cols), -1)
            right = self.Nlb[:, sg].transpose(1, 2, 0, 3).reshape(len(cols), -1)
            R[np.ix_(cols, cols)] -= left @ right.T
        ng = self.ng
        n_b = 3 * self.F * self.G
        gb_s = self.Ngb[:, self.group].transpose(1, 0, 3, 2).reshape(S, 3 * self.F, ng)  # (S, 3F, ng)
        lg = (Kl.transpose(1, 2, 0, 3).reshape(S, p, -1) @ gb_s).reshape(S * p, ng)
        R[: S * p, S * p :] -= lg
        R[S * p :, : S * p] -= lg.T
        R[S * p :, S * p :] -= (
            Kg.transpose(2, 0, 1, 3).reshape(ng, n_b) @ self.Ngb.transpose(2, 0, 1, 3).reshape(ng, n_b).T
        )
        return R, Kl, Kg

    def _apply_br(self, dr):
        """``N_br δr`` (F, G, 3) for reduced unknowns ``dr`` (nr,)."""
        S, p = self.S, self.p
        dl, dg = dr[: S * p].reshape(S, p), dr[S * p :]
        return self._group_sum(np.einsum("fskc,sk->fsc", self.Nlb, dl)) + np.einsum("fgkc,k->fgc", self.Ngb, dg)

    def step(self, lam: float):
        """The damped Gauss-Newton step ``(N + λ diag N) δ = −g``: ``(δr (nr,), δb (F, G, 3) or None)``."""
        diag = np.diag(self.A)
        if self.has_background:
            diag = np.concatenate([diag, np.einsum("fgcc->fgc", self.Nbb).ravel()])
        diag = floored_diagonal(diag)  # Marquardt's scaling over all the unknowns, as the pose fits'
        nr = self.A.shape[0]
        A = self.A + np.diag(lam * diag[:nr])
        if not self.has_background:
            return _solve(A, -self.g), None
        B = self.Nbb + lam * diag[nr:].reshape(self.Nbb.shape[:-1])[..., None] * np.eye(3)
        Binv = np.linalg.inv(B)
        R, Kl, Kg = self._reduce(A, Binv)
        S, p = self.S, self.p
        gr = self.g.copy()
        gr[: S * p] -= np.einsum("fskc,fsc->sk", Kl, self.gb[:, self.group]).ravel()
        gr[S * p :] -= np.einsum("fgkc,fgc->k", Kg, self.gb)
        dr = _solve(R, -gr)
        db = np.einsum("fgcd,fgd->fgc", Binv, -self.gb - self._apply_br(dr))
        return dr, db

    # -- the covariance's diagonal -------------------------------------------------------------
    def variance(self, names_r, names_b, gauge: float, max_condition: float, terms):
        """Diagonal of the covariance: ``(var_r (nr,), var_b (F, G, 3) or None)``.

        ``gauge`` is the weight of the rows pinning each group's background mean to zero
        (each row: ``gauge / F`` on every frame's component). Refuses (``LocalizationError``) a
        parameter with no information, or a column-normalized system whose Cholesky pivots fall
        below ``1 / max_condition``, naming the worst-determined parameters.
        """
        A = self.A
        d_r = np.diag(A).copy()
        dead = np.flatnonzero(d_r <= 0)
        if dead.size:
            raise LocalizationError(
                f"The frames carry no information on {', '.join(names_r[i] for i in dead[:6])}"
                f"{' …' if dead.size > 6 else ''}; cannot fit {', '.join(terms)}."
            )
        if not self.has_background:
            C = _inverse_checked(A, d_r, names_r, max_condition, terms)
            return np.diag(C).copy(), None
        F, G = self.F, self.G
        w = gauge / F
        D = self.Nbb
        d_b = np.einsum("fgcc->fgc", D) + w * w  # the normalization includes the gauge rows
        Dn = D / np.sqrt(d_b[..., :, None] * d_b[..., None, :])
        low = np.linalg.eigvalsh(Dn)[..., 0]  # each block's smallest eigenvalue (normalized)
        bad = np.argwhere(~(low > 1.0 / max_condition))
        if bad.size:
            which = ", ".join(names_b[f][g] for f, g in bad[:4])
            raise LocalizationError(
                f"The frames cannot determine {', '.join(terms)}: no sensor of a group sees the background of "
                f"{which}{' …' if len(bad) > 4 else ''}. Mask fewer sensors, or fit without the background."
            )
        Dinv = np.linalg.inv(D)
        R, Kl, Kg = self._reduce(A, Dinv)
        S, p = self.S, self.p
        # the gauge U (3G × 3FG) as a Woodbury update: Z = N_rb D⁻¹ Uᵀ, Q = I + U D⁻¹ Uᵀ (block per group)
        Z = np.zeros((A.shape[0], G, 3))
        Z[: S * p] = w * np.einsum("fskc,sg->skgc", Kl, self.E).reshape(S * p, G, 3)
        Z[S * p :] = w * Kg.sum(axis=0).transpose(1, 0, 2)
        Z = Z.reshape(-1, 3 * G)
        Qg = np.eye(3) + w * w * Dinv.sum(axis=0)  # (G, 3, 3)
        Qinv = np.zeros((3 * G, 3 * G))
        for g in range(G):
            Qinv[3 * g : 3 * g + 3, 3 * g : 3 * g + 3] = np.linalg.inv(Qg[g])
        R = R + Z @ Qinv @ Z.T
        C = _inverse_checked(R, d_r, names_r, max_condition, terms)
        # background: C_bb = M⁻¹ + W C Wᵀ with M⁻¹ = D⁻¹ − D⁻¹Uᵀ Q⁻¹ U D⁻¹ and W = M⁻¹ N_br
        QZ = (Qinv @ Z.T).reshape(G, 3, -1)  # (G, 3, nr)
        W = -w * np.einsum("fgcd,gdn->fgcn", Dinv, QZ)
        for g in range(G):  # + D⁻¹ N_br: sensors of group g and the global terms
            sg = np.flatnonzero(self.group == g)
            cols = (sg[:, None] * p + np.arange(p)).ravel()
            W[:, g, :, cols] += Kl[:, sg].transpose(1, 2, 0, 3).reshape(len(cols), F, 3)
        W[:, :, :, S * p :] += Kg.transpose(0, 1, 3, 2)
        W = W.reshape(F * G * 3, -1)
        DQ = np.einsum("fgcd,gde->fgce", Dinv, Qinv.reshape(G, 3, G, 3)[np.arange(G), :, np.arange(G)])
        m_diag = np.einsum("fgcc->fgc", Dinv) - w * w * np.einsum("fgcd,fgdc->fgc", DQ, Dinv)
        var_b = m_diag + np.einsum("in,in->i", W @ C, W).reshape(F, G, 3)
        return np.diag(C).copy(), var_b


def _by_sensor(a):
    """``a`` (F, S, 3, k) as (S, 3F, k), contiguous."""
    F, S, _, k = a.shape
    return np.ascontiguousarray(a.transpose(1, 0, 2, 3)).reshape(S, 3 * F, k)


def _solve(A, b):
    try:
        return np.linalg.solve(A, b)
    except np.linalg.LinAlgError:
        return np.linalg.lstsq(A, b, rcond=None)[0]


def _inverse_checked(A, d, names, max_condition, terms):
    """``A⁻¹`` through the Cholesky factor of the column-normalized ``A`` (by ``sqrt(d)``); refuses
    pivots below ``1 / max_condition``."""
    s = np.sqrt(d)
    An = A / s[:, None] / s[None, :]
    try:
        L = np.linalg.cholesky(An)
        ok = np.min(np.diag(L)) ** 2 > 1 / max_condition
    except np.linalg.LinAlgError:
        ok = False
    if not ok:
        ev, V = np.linalg.eigh(An)
        worst = np.argsort(np.abs(V[:, 0]))[::-1][:4]
        raise LocalizationError(
            f"The frames cannot determine {', '.join(terms)} (condition number {ev[-1] / max(ev[0], 1e-300):.1e}); "
            f"worst-determined: {', '.join(names[i] for i in worst)}. Record frames with more varied magnet poses, "
            "or fit fewer terms."
        )
    Linv = np.linalg.inv(L)
    return (Linv.T @ Linv) / s[:, None] / s[None, :]
