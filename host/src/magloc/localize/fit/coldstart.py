"""Cold start without a prior: a grid search in position with the moment solved linearly.

Why not Hu et al.'s linear algorithm: it linearizes ``(P × H0)·B = 0`` into products of unknowns
and its solution degrades quickly with noise and far from the array, so it still needs a robust
fallback. The method used here is exact separable least squares ("variable projection"): for a
*fixed* magnet position the field is linear in the moment vector ``M = m·u`` (and in a uniform
background, when that is estimated), so the best ``M`` and the remaining weighted residual follow
in closed form. Evaluating that residual on a grid that covers the volume the array can see finds
the global basin of the 5-DOF cost; the few best, mutually distant grid points (non-maximum
suppression) then seed Levenberg-Marquardt (multi-start). Solving for the signed vector ``M``
settles the axis sign: ``u`` and ``−u`` give opposite fields, and the linear step picks the right one.

The residual at every grid point for a whole batch of frames is one matrix product
``(F, 3S) @ (3S, 3G)``, using an orthonormal basis (QR) of each grid point's design matrix, cached
per validity-mask pattern.
"""

from __future__ import annotations

import functools

import numpy as np

from magloc.errors import InputError
from magloc.layout import Layout
from magloc.localize.fit.dipole import DIPOLE_K
from magloc.localize.fit.unknowns import Unknowns

__all__ = ["ColdStart", "default_region"]

_SIDES = ("above", "below", "both")


def reach(layout: Layout, snr: float = 10.0) -> float:
    """Distance (m) at which the magnet's on-axis field falls to ``snr`` times the median noise."""
    return float((2 * DIPOLE_K * layout.moment / (snr * float(np.median(layout.noise)))) ** (1 / 3))


def default_region(layout: Layout):
    """``(planar, z0, hmin, hmax)`` describing the default search volume for ``layout``.

    A layout is *planar* when its sensors' z spread is under a tenth of its x-y span; the search then
    covers heights ``hmin = 3 mm`` to ``hmax = reach(layout)`` over the plane ``z0``.
    """
    p = layout.positions
    span = float(np.max(np.ptp(p[:, :2], axis=0))) if layout.n_sensors > 1 else 0.0
    planar = float(np.ptp(p[:, 2])) <= 0.1 * max(span, 1e-9)
    return planar, float(np.mean(p[:, 2])), 3e-3, max(reach(layout), 4e-3)


class ColdStart:
    """Global initial estimates for a layout.

    Parameters
    ----------
    layout : Layout
    fit_background : bool
        Also project out a uniform background field (array frame).
    group_background : bool
        With ``fit_background``: one background per sensor group when the layout names groups (as
        :meth:`magloc.localize.fit.unknowns.Unknowns.for_layout`).
    side : {'above', 'below', 'both'}
        For planar layouts: search over +z, −z or both sides of the sensor plane.
    heights : (float, float) or None
        Height range over the plane in m; default from :func:`default_region`.
    spacing : float
        Grid spacing in x and y as a fraction of the height (levels are spaced by the same factor).
    min_spacing : float
        Smallest x-y grid spacing, m.
    n_starts : int
        Number of distinct candidates returned per frame.
    """

    def __init__(
        self,
        layout: Layout,
        *,
        fit_background: bool = False,
        group_background: bool = False,
        side: str = "above",
        heights=None,
        spacing: float = 0.5,
        min_spacing: float = 3e-3,
        n_starts: int = 3,
    ):
        if side not in _SIDES:
            raise InputError(f"Input side must be one of {_SIDES}; instead received {side!r}.")
        if n_starts < 1:
            raise InputError(f"Input n_starts must be a positive integer; instead received {n_starts!r}.")
        self.layout = layout
        self.fit_background = fit_background
        unknowns = Unknowns.for_layout(layout, fit_background=fit_background, per_group=group_background)
        self.groups = unknowns.groups
        self.n_starts = int(n_starts)
        self.grid = _build_grid(layout, side, heights, spacing, min_spacing)
        d = np.linalg.norm(self.grid[:, None, :] - layout.positions[None], axis=-1)
        # suppression radius: half the distance to the nearest sensor (scale-aware)
        self._radius = np.maximum(0.5 * d.min(axis=1), 2 * min_spacing)
        self._g2 = np.einsum("gi,gi->g", self.grid, self.grid)
        # field per unit moment vector: (G, S, 3, 3) -> columns of the design matrix
        r = layout.positions[None] - self.grid[:, None]
        inv = 1.0 / np.linalg.norm(r, axis=-1)
        rr = r[..., :, None] * r[..., None, :]
        unit = DIPOLE_K * (3 * rr * inv[..., None, None] ** 5 - np.eye(3) * inv[..., None, None] ** 3)
        if fit_background:
            bcols = unknowns.background_columns(layout.n_sensors)
            unit = np.concatenate([unit, np.broadcast_to(bcols, unit.shape[:-1] + bcols.shape[-1:])], axis=-1)
        if layout.rotations is not None:
            unit = np.einsum("sij,gsjk->gsik", layout.rotations, unit)
        self._design = unit.reshape(len(self.grid), 3 * layout.n_sensors, unit.shape[-1])
        self._cache: dict[bytes, tuple] = {}

    @functools.cached_property
    def _neighbours(self) -> np.ndarray:
        """(G, M) int: each grid point's neighbours within its suppression radius (itself included), padded
        with its own index; what a pick suppresses before the next one."""
        from scipy.spatial import cKDTree

        near = cKDTree(self.grid).query_ball_point(self.grid, r=self._radius * (1 - 1e-12))
        M = max(len(n) for n in near)
        out = np.repeat(np.arange(len(self.grid))[:, None], M, axis=1)
        for i, n in enumerate(near):
            out[i, : len(n)] = n
        return out

    def _basis(self, w):
        key = w.tobytes()
        hit = self._cache.get(key)
        if hit is None:
            A = self._design * w[None, :, None]
            Q, R = np.linalg.qr(A)
            G, M, c = Q.shape
            Qm = np.ascontiguousarray(Q.transpose(1, 0, 2).reshape(M, G * c))
            hit = (Qm, R, Qm.astype(np.float32))
            if len(self._cache) > 8:
                self._cache.clear()
            self._cache[key] = hit
        return hit

    def search(self, field, weight, chunk: int = 256, n_starts: int | None = None):
        """Best ``n_starts`` candidates per frame (default the instance's; the K-magnet cold start asks
        for more from the same grid and cached bases).

        Parameters
        ----------
        field : ndarray, shape (F, S, 3)
            Measurements in T (sensor axes).
        weight : ndarray, shape (F, 3S)
            ``1/σ`` per component, 0 for invalid sensors.

        Returns
        -------
        position : ndarray, shape (F, K, 3)
            m.
        moment_vector : ndarray, shape (F, K, 3)
            Linear estimate of ``m·u`` in A·m² (its direction is the axis estimate).
        background : ndarray, shape (F, K, 3G) or None
            T, array frame (only with ``fit_background``; one triple per sensor group with ``group_background``).
        cost : ndarray, shape (F, K)
            Half the weighted residual sum of squares at the candidate.
        """
        F = field.shape[0]
        K = min(self.n_starts if n_starts is None else int(n_starts), len(self.grid))
        b = field.reshape(F, -1) * weight
        pos = np.empty((F, K, 3))
        coef = np.empty((F, K, self._design.shape[-1]))
        cost = np.empty((F, K))
        patterns, inverse = np.unique(weight, axis=0, return_inverse=True)
        inverse = np.asarray(inverse).reshape(-1)
        for p, w in enumerate(patterns):
            frames = np.flatnonzero(inverse == p)
            if np.count_nonzero(w) <= self._design.shape[-1]:
                # Fewer valid components than the linear unknowns (every sensor missing, or still
                # filling): no basis to project on. A start with no moment; the fit reports -2.
                pos[frames], coef[frames] = self.grid[0], 0.0
                cost[frames] = 0.5 * np.einsum("fm,fm->f", b[frames], b[frames])[:, None]
                continue
            Qm, R, Q32 = self._basis(w)
            c = R.shape[-1]
            Q3 = Qm.reshape(Qm.shape[0], len(self.grid), c)
            for start in range(0, frames.size, chunk):
                fr = frames[start : start + chunk]
                # Ranking the grid needs no more than single precision (energies are compared, and the
                # picks are recomputed in double below); it halves the product and the memory traffic.
                proj = (b[fr].astype(np.float32) @ Q32).reshape(fr.size, len(self.grid), c)
                energy = np.einsum("fgc,fgc->fg", proj, proj)
                total = np.einsum("fm,fm->f", b[fr], b[fr])
                rows = np.arange(fr.size)
                for k in range(K):
                    best = np.argmax(energy, axis=1)
                    pos[fr, k] = self.grid[best]
                    exact = np.einsum("fm,mfc->fc", b[fr], Q3[:, best, :])  # the picks' projections, float64
                    cost[fr, k] = 0.5 * (total - np.einsum("fc,fc->f", exact, exact))
                    coef[fr, k] = np.linalg.solve(R[best], exact[..., None])[..., 0]
                    if k + 1 < K:  # suppress the neighbourhood of this pick (its precomputed neighbours)
                        energy[rows[:, None], self._neighbours[best]] = -np.inf
        bg = coef[..., 3:] if self.fit_background else None
        return pos, coef[..., :3], bg, cost


def _build_grid(layout, side, heights, spacing, min_spacing):
    planar, z0, hmin, hmax = default_region(layout)
    if heights is not None:
        hmin, hmax = float(heights[0]), float(heights[1])
        if not 0 < hmin < hmax:
            raise InputError(f"Input heights must be 0 < min < max (m); instead received {heights!r}.")
    p = layout.positions
    lo, hi = p.min(axis=0), p.max(axis=0)
    if not planar:
        # general 3-D layout: a box around the sensors, points too close to a sensor removed
        step = max(min_spacing, spacing * hmax / 4)
        axes = [np.arange(lo[i] - hmax / 2, hi[i] + hmax / 2 + step / 2, step) for i in range(3)]
        grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
        d = np.linalg.norm(grid[:, None] - p[None], axis=-1).min(axis=1)
        return grid[d >= hmin]
    n_levels = max(2, int(np.ceil(np.log(hmax / hmin) / np.log1p(spacing))) + 1)
    levels = np.geomspace(hmin, hmax, n_levels)
    pts = []
    for h in levels:
        step = max(min_spacing, spacing * h)
        margin = h
        xs = np.arange(lo[0] - margin, hi[0] + margin + step / 2, step)
        ys = np.arange(lo[1] - margin, hi[1] + margin + step / 2, step)
        xs += (lo[0] + hi[0]) / 2 - (xs[0] + xs[-1]) / 2  # centre the level on the array
        ys += (lo[1] + hi[1]) / 2 - (ys[0] + ys[-1]) / 2
        X, Y = np.meshgrid(xs, ys)
        for sgn in {"above": (1,), "below": (-1,), "both": (1, -1)}[side]:
            pts.append(np.column_stack([X.ravel(), Y.ravel(), np.full(X.size, z0 + sgn * h)]))
    return np.concatenate(pts)
