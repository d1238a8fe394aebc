"""Joint fit of K magnets: one batched Levenberg-Marquardt over all K poses, and a K-magnet cold start.

The unknowns of a frame are the K pose blocks of :mod:`magloc.localize.fit.superposition` (5 each, 6 with the
moment) and, when asked, a uniform background, one for all sensors or one per sensor group
(``Unknowns.groups``, as for one magnet): ``N = 5K (+K) (+3G)``. The cost is the noise-
weighted residual of the *summed* field, as in :mod:`magloc.localize.fit.solver` for one magnet, and the
covariance ``(JᵀJ)⁻¹`` of the whitened joint Jacobian holds each magnet's block and the blocks
between magnets.

**Too close to separate.** When two magnets come close, their fields become nearly
interchangeable and the joint covariance ill-conditioned: each magnet's position uncertainty in
the joint fit grows far beyond what it would be with the other magnet's pose known. The ratio of
the two (``inflation``, ≥ 1 per magnet) is reported per frame, and a converged frame whose largest
inflation exceeds ``max_inflation`` gets status :data:`ILL_CONDITIONED` instead of a silent pose.

**Cold start without a prior** (:func:`cold_joint`): starts from the best sets of K single-magnet
grid candidates (moment vectors solved linearly per set), and from the strongest magnet found alone
(grid search + linear moment, then LM with the moment free) with its field subtracted, the next found
in the rest (K = 2) or the other K − 1 together (K ≥ 3); every start is refined jointly and the lowest
chi² kept; frames whose chi² the noise makes unlikely are searched again from more sets. Magnets
found this way are matched to the layout's magnets by moment (closest first), as nothing else tells
them apart without a prior (equal moments: by increasing x). SI units throughout (m, T, A·m², rad).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, replace

import numpy as np

from magloc.errors import InputError, LocalizationError
from magloc.layout import Layout
from magloc.localize.fit.acceptance import (
    BAD_FIT,
    MAX_REDUCED_CHI2,
    MIN_SIGNAL_CHI2,
    NO_MAGNET,
    OUTSIDE,
    implausible_chi2,
    visible_distance,
)
from magloc.localize.fit.coldstart import ColdStart
from magloc.localize.fit.dipole import dipole_jacobian, jacobian_to_sensor_frame, to_sensor_frame
from magloc.localize.fit.lm import iterate, normal_matrix, whiten, whitened
from magloc.localize.fit.lm_frame import lm_frame_joint
from magloc.localize.fit.solver import (
    TERMINATION_MESSAGES,
    FitOptions,
    Fits,
    cold_solve,
    levenberg_marquardt,
    matching_cold_start,
)
from magloc.localize.fit.superposition import (
    block_size,
    each_field,
    joint_names,
    predict_joint,
    predict_joint_and_jacobian,
)
from magloc.localize.fit.unknowns import Unknowns, positive_moments, retract, start_params

__all__ = [
    "ILL_CONDITIONED",
    "JOINT_MESSAGES",
    "JointSolution",
    "accept_joint",
    "check_unknowns",
    "checked_cold_start",
    "cold_joint",
    "joint_cold_start",
    "joint_lm",
    "solve_joint",
]

JOINT_SPACING = 0.25  # x-y grid step over height (and level ratio − 1) of the K ≥ 3 search (ColdStart's: 0.5)
ILL_CONDITIONED = -7  # -4..-6 are magloc.localize.fit.acceptance's (must not collide)
JOINT_MESSAGES = dict(TERMINATION_MESSAGES)
JOINT_MESSAGES[ILL_CONDITIONED] = "Magnets too close to separate: the joint covariance is ill-conditioned."
JOINT_MESSAGES[NO_MAGNET] = "No magnet: a magnet of the fit explains nothing above the noise (wrong K?)."


@dataclass(frozen=True, eq=False)
class JointSolution(Fits):
    """Joint fits of F frames with K magnets (the fields of :class:`magloc.localize.fit.solver.Fits` and
    two more). SI units (m, A·m², T, rad).

    Attributes
    ----------
    position, axis : ndarray, shape (F, K, 3)
    moment : ndarray, shape (F, K)
    background : ndarray, shape (F, 3) or (F, 3G)
        T, array frame; one triple per sensor group when fitted per group; zeros when not estimated.
    covariance : ndarray, shape (F, N, N)
        Joint, in the order of ``names``; NaN when the fit failed.
    residual_rms, chi2 : ndarray, shape (F,)
        T; weighted residual sum of squares.
    dof, iterations, status : ndarray of int, shape (F,)
        Valid components − N; LM iterations; key of :data:`JOINT_MESSAGES` (> 0 converged).
    names : tuple of str
    inflation : ndarray, shape (F, K)
        Joint position RMS uncertainty of each magnet over its value with the other magnets' poses
        known (1 when K = 1); large means the magnets are too close to tell apart.
    labels : tuple of str
        The magnets' labels (``Layout.magnet_labels``).
    """

    inflation: np.ndarray
    labels: tuple

    _META = ("names", "labels")
    _MESSAGES = JOINT_MESSAGES

    @property
    def n_magnets(self) -> int:
        return int(self.position.shape[1])

    @property
    def block_size(self) -> int:
        """Parameters per magnet block: 5, or 6 with the moment
        (:func:`magloc.localize.fit.superposition.block_size`)."""
        return 5 + int(f"{self.labels[0]}.moment" in self.names)

    def block(self, k: int) -> np.ndarray:
        """(F, b, b) covariance of magnet ``k``'s pose block."""
        b = self.block_size
        return self.covariance[:, k * b : (k + 1) * b, k * b : (k + 1) * b]

    def cross(self, j: int, k: int) -> np.ndarray:
        """(F, 3, 3) position covariance between magnets ``j`` and ``k``, m²."""
        b = self.block_size
        return self.covariance[:, j * b : j * b + 3, k * b : k * b + 3]

    @property
    def sigma_position(self) -> np.ndarray:
        """(F, K) 1σ RMS position uncertainty per magnet, m."""
        return np.stack([np.sqrt(np.einsum("fii->f", self.block(k)[:, :3, :3])) for k in range(self.n_magnets)], 1)

    @property
    def sigma_angle(self) -> np.ndarray:
        """(F, K) 1σ RMS axis-angle uncertainty per magnet, rad."""
        return np.stack([np.sqrt(self.block(k)[:, 3, 3] + self.block(k)[:, 4, 4]) for k in range(self.n_magnets)], 1)

    def permuted(self, perm) -> JointSolution:
        """Magnets reordered per frame: new magnet k of frame f is old ``perm[f, k]`` (F, K)."""
        perm = np.asarray(perm, int)
        F, K = perm.shape
        rows = np.arange(F)[:, None]
        b = self.block_size
        cols = (perm[:, :, None] * b + np.arange(b)).reshape(F, -1)
        cols = np.concatenate(
            [cols, np.broadcast_to(np.arange(K * b, len(self.names)), (F, len(self.names) - K * b))], 1
        )
        cov = self.covariance[rows[:, :, None], cols[:, :, None], cols[:, None, :]]
        return replace(
            self,
            position=self.position[rows, perm],
            axis=self.axis[rows, perm],
            moment=self.moment[rows, perm],
            inflation=self.inflation[rows, perm],
            covariance=cov,
        )

    def magnet_solution(self, k: int):
        """Magnet ``k`` as a single-magnet :class:`magloc.localize.fit.solver.Solution` (its covariance block;
        the frame's chi², residual and status are the joint fit's)."""
        from magloc.localize.fit.solver import Solution

        per = self.block(k).shape[-1]
        return Solution(
            position=self.position[:, k],
            axis=self.axis[:, k],
            moment=self.moment[:, k],
            background=self.background,
            covariance=self.block(k),
            residual_rms=self.residual_rms,
            chi2=self.chi2,
            dof=self.dof,
            iterations=self.iterations,
            status=self.status,
            names=tuple(n.split(".", 1)[1] for n in self.names[:per]),
        )


def check_unknowns(layout: Layout, unknowns: Unknowns, n_valid: int | None = None) -> int:
    """Number of joint unknowns N (3 per background group); LocalizationError when N exceeds the ``3S``
    (or ``n_valid``) components."""
    K, G = layout.n_magnets, unknowns.n_groups
    N = K * block_size(unknowns) + 3 * G
    have = 3 * layout.n_sensors if n_valid is None else n_valid
    if have < N:
        bg = "" if not G else " + 3 background" if not unknowns.groups else f" + 3 × {G} sensor groups' background"
        raise LocalizationError(
            f"The fit has {N} unknowns ({K} magnets × {block_size(unknowns)}{bg}) but the layout gives only {have} "
            "sensor components; add sensors, track fewer magnets or fit fewer unknowns."
        )
    return N


def _inflation(A, K, b):
    """(F, K): sqrt(trace joint pos cov / trace pos cov with the other magnets known)."""
    F = A.shape[0]
    with np.errstate(all="ignore"):
        cov = np.linalg.pinv(A, hermitian=True)
        out = np.ones((F, K))
        if K == 1:
            return cov, out
        for k in range(K):
            sl = slice(k * b, (k + 1) * b)
            alone = np.linalg.pinv(A[:, sl, sl], hermitian=True)
            out[:, k] = np.sqrt(np.einsum("fii->f", cov[:, sl, sl][:, :3, :3]) / np.einsum("fii->f", alone[:, :3, :3]))
    return cov, out


def joint_lm(layout: Layout, field, position, axis, *, max_inflation: float = 4.0, **options) -> JointSolution:
    """Batched joint Levenberg-Marquardt from given starts (:func:`magloc.localize.fit.lm.iterate`).

    Parameters
    ----------
    layout : Layout
        With K magnets.
    field : ndarray, shape (F, S, 3)
        T, sensor axes.
    position, axis : ndarray, shape (F, K, 3)
        Starts (m, unit).
    max_inflation : float
        A converged frame with ``inflation.max() > max_inflation`` gets status :data:`ILL_CONDITIONED`.
    **options
        :class:`magloc.localize.fit.solver.FitOptions`, the moment (F, K) (default the layout's).

    Returns
    -------
    JointSolution
    """
    o = FitOptions(**options)
    unknowns = o.unknowns
    field = np.asarray(field, float)
    F, S = field.shape[:2]
    K = layout.n_magnets
    b = block_size(unknowns)
    N = check_unknowns(layout, unknowns)
    if F == 1 and unknowns.n == 5 and o.background is None:  # every field model has its exact columns there
        return _joint_single(layout, field[0], position, axis, o, max_inflation)
    p = start_params((F, K), position, axis, layout.moments if o.moment is None else o.moment, o.background, unknowns)
    w, meas_w = whiten(layout.noise, field, o.valid)
    n_valid = np.count_nonzero(w, axis=1)
    status = np.zeros(F, int)
    status[n_valid < N] = -2

    evaluate = whitened(
        lambda q: predict_joint_and_jacobian(layout, q["position"], q["axis"], q["moment"], q["background"], unknowns),
        meas_w,
        w,
    )
    run = iterate(evaluate, retract(unknowns), p, status, o.stop)
    if unknowns.fit_moment:
        positive_moments(p)
    cov, infl = _inflation(normal_matrix(run.jacobian), K, b)
    cov[status < 0] = np.nan
    status[(status > 0) & ~(infl.max(axis=1) <= max_inflation)] = ILL_CONDITIONED
    names = joint_names(K, unknowns, layout.magnet_labels)
    return JointSolution.from_run(
        p, run, w, n_valid, N, status, cov, inflation=infl, names=names, labels=layout.magnet_labels
    )


def _joint_single(layout, field, position, axis, o: FitOptions, max_inflation) -> JointSolution:
    """One frame, poses only: :func:`magloc.localize.fit.lm_frame.lm_frame_joint` (each magnet's own model)."""
    K = layout.n_magnets
    mom = layout.moments if o.moment is None else np.asarray(o.moment, float).reshape(K)
    out = lm_frame_joint(
        layout,
        field,
        np.asarray(position, float).reshape(K, 3),
        np.asarray(axis, float).reshape(K, 3),
        mom,
        None if o.valid is None else np.asarray(o.valid, bool).reshape(-1),
        o.stop,
    )
    cov = out["covariance"]
    infl = np.ones((1, K))
    if K > 1 and np.all(np.isfinite(cov)):
        with np.errstate(all="ignore"):
            A = np.linalg.inv(cov[0])
            for k in range(K):
                sl = slice(5 * k, 5 * k + 5)
                alone = np.linalg.inv(A[sl, sl])
                infl[0, k] = np.sqrt(np.trace(cov[0, sl, sl][:3, :3]) / np.trace(alone[:3, :3]))
    status = out["status"].copy()
    if status[0] > 0 and not infl.max() <= max_inflation:
        status[0] = ILL_CONDITIONED
    return JointSolution(
        position=out["position"].reshape(1, K, 3),
        axis=out["axis"].reshape(1, K, 3),
        moment=mom.reshape(1, K).copy(),
        background=np.zeros((1, 3)),
        covariance=cov,
        inflation=infl,
        residual_rms=out["residual_rms"],
        chi2=out["chi2"],
        dof=out["dof"],
        iterations=out["iterations"],
        status=status,
        names=joint_names(K, o.unknowns, layout.magnet_labels),
        labels=layout.magnet_labels,
    )


def joint_cold_start(layout: Layout, **options) -> ColdStart:
    """The grid search the K-magnet cold start draws its candidates from (:class:`ColdStart` keywords).

    For K ≥ 3 the grid is twice as fine as the single-magnet one (:data:`JOINT_SPACING`). Why: the
    candidate sets are ranked by their linear residual, and on the coarse grid a strong, near magnet's
    discretization error outweighs a weak, far magnet's whole field, so the right set ranked too low.
    The search there costs about 3× as much (17,600 grid points instead of 6,100 on the 4×5 board).
    K = 2 keeps the coarse grid: its cold start found the global minimum of 10,000 of 10,000 frames
    on either grid (benchmarks/multi.py), and the fine one cost it 1.2×.
    """
    if layout.n_magnets >= 3:
        options.setdefault("spacing", JOINT_SPACING)
    return ColdStart(layout.single(0), **options)


def checked_cold_start(layout: Layout, unknowns: Unknowns, cold=None) -> ColdStart:
    """The cold start of a K-magnet fit with ``unknowns``: ``cold`` once checked to project out the
    same background (:func:`magloc.localize.fit.solver.matching_cold_start`), or a new
    :func:`joint_cold_start`."""
    if cold is None:
        cold = joint_cold_start(layout, fit_background=unknowns.fit_background, group_background=bool(unknowns.groups))
    return matching_cold_start(layout.single(0), unknowns, cold)


def _best_of(sol: JointSolution, F: int, C: int) -> JointSolution:
    """Per frame, the lowest chi² of C candidates (converged ones first)."""
    chi = np.where(np.isfinite(sol.chi2), sol.chi2, np.inf).reshape(F, C)
    good = (sol.status > 0).reshape(F, C) | (sol.status == ILL_CONDITIONED).reshape(F, C)
    key = np.where(good, chi, np.inf)
    key = np.where(np.isinf(key).all(axis=1, keepdims=True), chi, key)
    return sol.take(np.arange(F) * C + np.argmin(key, axis=1))


def _combo_starts(layout, field, w, cold, n_best, n_cand):
    """Joint starts from sets of K single-magnet grid candidates (variable projection over combos).

    The ``n_cand`` best distinct grid points of the single-magnet search (``cold``) are taken per frame; for every
    set of K of them the field is linear in the K moment vectors (and the background), so the best
    vectors and the residual follow from one small normal-equation solve. The ``n_best`` sets with the
    lowest residual become starts. Returns position, axis (F, n_best, K, 3), moment (F, n_best, K).
    """
    K = layout.n_magnets
    F = field.shape[0]
    P, _, _, _ = cold.search(field, w, n_starts=n_cand)  # (F, N, 3)
    N = P.shape[1]
    _, _, unit, _ = dipole_jacobian(layout.positions, P, np.broadcast_to([0.0, 0.0, 1.0], P.shape), 1.0)
    D = jacobian_to_sensor_frame(unit, layout.rotations)  # (F, N, S, 3, 3): field per unit moment vector
    D = D.reshape(F, N, -1, 3) * w[:, None, :, None]
    cols = [D]
    if cold.fit_background:
        cols.append(_background_design(layout, cold)[None] * w[:, None, :, None])
    D = np.concatenate(cols, axis=1)  # (F, N(+G), M, 3)
    bw = field.reshape(F, -1) * w
    gram = np.einsum("fami,fbmj->fabij", D, D)
    rhs = np.einsum("fami,fm->fai", D, bw)
    combos = np.array(list(itertools.combinations(range(N), K)))
    if cold.fit_background:  # every set with the G background triples
        G = D.shape[1] - N
        combos = np.concatenate([combos, np.broadcast_to(N + np.arange(G), (len(combos), G))], axis=1)
    n = combos.shape[1]
    G = gram[:, combos[:, :, None], combos[:, None, :]]  # (F, C, n, n, 3, 3)
    G = G.transpose(0, 1, 2, 4, 3, 5).reshape(F, len(combos), 3 * n, 3 * n)
    r = rhs[:, combos].reshape(F, len(combos), 3 * n)
    with np.errstate(all="ignore"):
        d = np.einsum("fcii->fci", G).max(axis=-1)[..., None, None]
        coef = np.linalg.solve(G + 1e-12 * d * np.eye(3 * n), r[..., None])[..., 0]
    explained = np.where(np.isfinite(coef).all(-1), np.einsum("fci,fci->fc", coef, r), -np.inf)
    pick = np.argsort(-explained, axis=1)[:, :n_best]  # (F, n_best)
    rows = np.arange(F)[:, None]
    chosen = combos[pick][..., :K]  # (F, n_best, K)
    pos = P[rows[:, :, None], chosen]
    mvec = coef[rows, pick][..., : 3 * K].reshape(F, pick.shape[1], K, 3)
    mom = np.linalg.norm(mvec, axis=-1)
    axis = np.where(mom[..., None] > 0, mvec / np.where(mom > 0, mom, 1)[..., None], [0.0, 0.0, 1.0])
    return pos, axis, mom


def _label_by_moment(layout, pos, axis, mom):
    """Reorder found magnets (..., K) so the layout's magnets sorted by moment get them sorted likewise.

    Magnets whose moments agree within 20 % (the fit's moment is free here, and noisy) are not told
    apart by moment: among those, the layout's order goes by increasing x of the found position, a
    fixed convention, so the labels of a batch fit do not flicker from frame to frame.
    """
    lm = layout.moments
    cls = _moment_classes(layout)
    order = np.argsort(-lm, kind="stable")
    # found magnets: class by moment rank, then x within the class
    rank = np.argsort(np.argsort(-mom, axis=-1, kind="stable"), axis=-1, kind="stable")
    found_cls = cls[order][rank]
    key = found_cls * 1e3 + pos[..., 0]  # x in m, |x| << 1e3
    order_found = np.argsort(key, axis=-1, kind="stable")
    layout_key = cls * 1e3 + np.arange(len(lm)) * 1e-6
    perm = np.empty_like(order_found)
    perm[..., np.argsort(layout_key, kind="stable")] = order_found
    take = lambda x: np.take_along_axis(x, perm[..., None] if x.ndim > perm.ndim else perm, axis=perm.ndim - 1)  # noqa: E731
    return take(pos), take(axis), take(mom)


def _moment_classes(layout) -> np.ndarray:
    """(K,) class per magnet: magnets whose moments agree within 20 % share one (strongest first)."""
    lm = layout.moments
    cls = np.zeros(len(lm), int)
    order = np.argsort(-lm, kind="stable")
    for a, b in zip(order[:-1], order[1:], strict=True):
        cls[b] = cls[a] + int(lm[b] < 0.8 * lm[a])
    return cls


def _x_convention(layout, sol: JointSolution) -> JointSolution:
    """Within each class of equal moments, labels in the layout's order get the fits by increasing x."""
    cls = _moment_classes(layout)
    K = len(cls)
    key = cls[None] * 1e3 + np.nan_to_num(sol.position[..., 0])  # (F, K); x in m, |x| << 1e3
    order_found = np.argsort(key, axis=1, kind="stable")
    perm = np.empty_like(order_found)
    perm[:, np.argsort(cls * 1e3 + np.arange(K) * 1e-6, kind="stable")] = order_found
    return sol.permuted(perm)


def _background_design(layout, cold) -> np.ndarray:
    """(G, 3S, 3): the field per unit background of each of the cold start's G background groups, in
    sensor axes (:meth:`magloc.localize.fit.unknowns.Unknowns.background_columns`), for :func:`_combo_starts`."""
    cols = Unknowns(fit_background=True, groups=cold.groups).background_columns(layout.n_sensors)  # (S, 3, 3G)
    E = jacobian_to_sensor_frame(cols, layout.rotations).reshape(3 * layout.n_sensors, -1, 3)
    return E.transpose(1, 0, 2)


def _alone(unknowns: Unknowns) -> Unknowns:
    """The unknowns of one magnet found alone by the single-magnet cold start: the moment free, the
    joint fit's background (per group as the joint fit's)."""
    return replace(unknowns, fit_moment=True)


def _strongest(layout, clean, valid, unknowns, cold, lm):
    """The single-magnet cold start (moment free) on the whole field: the strongest magnet's pose."""
    return cold_solve(layout.single(0), clean, valid, _alone(unknowns), cold, **lm)


def _sequential(layout, clean, first, valid, unknowns, cold, backfit, lm):
    """Strongest magnet first (``first``, :func:`_strongest`), its fitted field subtracted, then the
    next; then ``backfit`` rounds refitting each on the field minus the others. Returns position,
    axis (F, K, 3), moment (F, K)."""
    F, K = clean.shape[0], layout.n_magnets
    lay1 = layout.single(0)
    one = _alone(unknowns)
    fp, fa, fm = np.zeros((F, K, 3)), np.tile([0.0, 0.0, 1.0], (F, K, 1)), np.zeros((F, K))

    def others_field(k):
        rest = np.zeros_like(clean)
        for j in range(K):
            if j != k and np.any(fm[:, j] > 0):
                rest = rest + predict_joint(lay1, fp[:, j : j + 1], fa[:, j : j + 1], fm[:, j : j + 1])
        return rest

    for k in range(K):
        s1 = first if k == 0 else cold_solve(lay1, clean - others_field(k), valid, one, cold, **lm)
        fp[:, k], fa[:, k], fm[:, k] = s1.position, s1.axis, s1.moment
    for _ in range(backfit):
        for k in range(K):
            s1 = levenberg_marquardt(
                lay1, clean - others_field(k), fp[:, k], fa[:, k], moment=fm[:, k], valid=valid, unknowns=one, **lm
            )
            ok = s1.status > 0
            fp[ok, k], fa[ok, k], fm[ok, k] = s1.position[ok], s1.axis[ok], s1.moment[ok]
    return fp, fa, fm


def _peel(layout, clean, first, valid, unknowns, cold, lm):
    """The strongest magnet alone (``first``, :func:`_strongest`), its field subtracted, and
    the other K − 1 found together in the rest by the (K − 1)-magnet cold start (:func:`cold_joint`).

    Complements the K-sets of grid candidates: two weak, far magnets whose fields overlap are told
    apart far more reliably once a strong, near one no longer dominates the field.
    Returns position, axis (F, K, 3), moment (F, K)."""
    lay1, s1 = layout.single(0), first
    rest = clean - predict_joint(lay1, s1.position[:, None], s1.axis[:, None], s1.moment[:, None])
    strongest = int(np.argmax(layout.moments))  # the labels are settled later by moment (_label_by_moment)
    sub = layout.replace(magnets=tuple(m for j, m in enumerate(layout.magnets) if j != strongest))
    s2 = cold_joint(sub, rest, valid, replace(unknowns, fit_moment=False), cold, reseed=0, wide=False, **lm)
    pos = np.concatenate([s1.position[:, None], s2.position], axis=1)
    ax = np.concatenate([s1.axis[:, None], s2.axis], axis=1)
    mom = np.concatenate([s1.moment[:, None], s2.moment], axis=1)
    return pos, ax, mom


def cold_joint(
    layout: Layout,
    field,
    valid=None,
    unknowns: Unknowns = Unknowns(),  # noqa: B008
    cold=None,
    *,
    n_candidates: int | None = None,
    n_combos: int | None = None,
    sequential: bool | None = None,
    backfit: int = 2,
    reseed: int = 1,
    retry_p: float = 0.05,
    wide: bool = True,
    **lm,
) -> JointSolution:
    """K-magnet cold start (module docstring), batched over the F frames of ``field`` (F, S, 3).

    Starts: the ``n_combos`` best sets of K of the ``n_candidates`` best grid points
    (:func:`_combo_starts`; defaults :func:`_n_combos`, :func:`_n_candidates`), the strongest magnet
    alone (:func:`_strongest`) continued by the sequential search (:func:`_sequential`, ``backfit``
    rounds; by default for K < 3) and for K ≥ 3 by the peel (:func:`_peel`). Each start is refined
    jointly and the lowest chi² kept; frames whose chi² is implausible for the noise afterwards
    (:func:`magloc.localize.fit.acceptance.implausible_chi2`, false-alarm rate ``retry_p``) get, with
    ``wide``, the peel again from the joint fit (:func:`_repeel`, K ≥ 3, with ``reseed``) and then one
    more cold start from 30 candidate sets; before that those at ``retry_p / 5`` get ``reseed`` rounds
    of :func:`_reseed`.
    """
    field = np.asarray(field, float)
    F, S = field.shape[:2]
    K = layout.n_magnets
    N = check_unknowns(layout, unknowns)
    cold = checked_cold_start(layout, unknowns, cold)
    w, _ = whiten(layout.noise, field, valid)
    few = (w > 0).sum(axis=1) <= N
    if few.any():
        # Fewer valid components than unknowns (every sensor missing, or still filling): nothing to
        # search. A fit from a plain start reports status -2 there; the other frames are searched.
        kw = {"n_candidates": n_candidates, "n_combos": n_combos, "sequential": sequential, "backfit": backfit}
        kw.update(reseed=reseed, retry_p=retry_p, wide=wide)
        vm = (lambda m: None) if valid is None else (lambda m: valid[m])  # noqa: E731
        p0 = np.zeros((int(few.sum()), K, 3))
        p0[..., 2] = 1.0
        a0 = np.broadcast_to([0.0, 0.0, 1.0], p0.shape).copy()
        m0 = np.broadcast_to(layout.moments, p0.shape[:2]).copy()
        parts = [_refine_starts(layout, field[few], vm(few), unknowns, p0, a0, m0, 1, lm)]
        if (~few).any():
            parts.append(cold_joint(layout, field[~few], vm(~few), unknowns, cold, **kw, **lm))
        order = np.argsort(np.concatenate([np.flatnonzero(few), np.flatnonzero(~few)]), kind="stable")
        return JointSolution.concatenate(parts).take(order)
    n_cand = _n_candidates(K) if n_candidates is None else int(n_candidates)
    n_combos = _n_combos(K) if n_combos is None else int(n_combos)
    clean = np.nan_to_num(field)
    starts = []
    if K > 1:
        cp, ca, cm = _combo_starts(layout, clean, w, cold, n_combos, n_cand)
        starts += [(cp[:, c], ca[:, c], cm[:, c]) for c in range(cp.shape[1])]
    first = _strongest(layout, clean, valid, unknowns, cold, lm)
    if K < 3 if sequential is None else sequential:
        starts.append(_sequential(layout, clean, first, valid, unknowns, cold, backfit if K > 1 else 0, lm))
    if K >= 3:
        starts.append(_peel(layout, clean, first, valid, unknowns, cold, lm))
    C = len(starts)
    p0, a0, m0 = (
        np.stack([st[i] for st in starts], axis=1).reshape((F * C,) + starts[0][i].shape[1:]) for i in range(3)
    )
    p0, a0, m0 = _label_by_moment(layout, p0, a0, m0)
    best = _refine_starts(layout, field, valid, unknowns, p0, a0, m0, C, lm)
    for _ in range(reseed):  # the costlier search: only for frames the noise makes 5× less likely still
        bad = np.flatnonzero(implausible_chi2(best, retry_p / 5))
        if bad.size == 0 or K == 1:
            break
        best = _reseed(layout, field, valid, unknowns, cold, best, bad, lm)
    bad = np.flatnonzero(implausible_chi2(best, retry_p))
    if wide and reseed and K >= 3 and bad.size:
        # doubtful (above the retry_p quantile): the strongest magnet of the joint fit kept, the others
        # found together in the rest; the cheap part of the reseed, for the frames it does not reach
        best = _repeel(layout, field, valid, unknowns, cold, best, bad, lm)
        bad = np.flatnonzero(implausible_chi2(best, retry_p))
    if wide and K > 1 and bad.size:
        # still implausible: once more from more candidate sets (a wider grid pick, more combinations)
        vb = None if valid is None else valid[bad]
        kw = {"n_candidates": n_cand, "n_combos": 30, "backfit": backfit, "reseed": reseed, "retry_p": retry_p}
        kw["wide"] = False
        retry = cold_joint(layout, field[bad], vb, unknowns, cold, **kw, **lm)
        cur = best.take(bad)
        better = np.isfinite(retry.chi2) & ~(retry.chi2 >= cur.chi2)
        idx = np.arange(len(best))
        idx[bad[better]] = len(best) + np.flatnonzero(better)
        best = JointSolution.concatenate([best, retry]).take(idx)
    return _x_convention(layout, best) if K > 1 else best


def _refine_starts(layout, field, valid, unknowns, p0, a0, m0, C, lm):
    """Joint LM from C starts per frame (``p0``, ``a0`` (F·C, K, 3), ``m0`` (F·C, K)); the lowest chi² per frame."""
    rep = lambda x: None if x is None else np.repeat(x, C, axis=0)  # noqa: E731
    mom = m0 if unknowns.fit_moment else None
    sol = joint_lm(layout, rep(field), p0, a0, moment=mom, valid=rep(valid), unknowns=unknowns, **lm)
    return _best_of(sol, field.shape[0], C)


def _n_combos(K: int) -> int:
    """Sets of grid candidates refined jointly: for K ≥ 3 the right set can rank below others by its
    linear residual, so more are refined (how many left no wrong minimum with a pose on the K = 3
    frames of benchmarks/multi.py: docs/localization.md)."""
    return {2: 3, 3: 16}.get(K, 16)


def _n_candidates(K: int) -> int:
    """Grid candidates combined by :func:`_combo_starts` (C(N, K) sets: 120 for K = 2, 560 for K = 3)."""
    return {1: 1, 2: 16, 3: 16}.get(K, 8)


def _reseed(layout, field, valid, unknowns, cold, best, bad, lm):
    """For frames ``bad``: each magnet in turn re-found by the single-magnet cold start on the field
    minus the other magnets' current fits, then a joint refit; kept where chi² drops. For K ≥ 3 then
    each magnet in turn dropped, the other K − 1 refitted without it and it re-found in what they
    leave (a split: two fits on one magnet); then each kept and the other K − 1 re-found together
    (:func:`_rest_fields`)."""
    K = layout.n_magnets
    lay1 = layout.single(0)
    one = _alone(unknowns)
    fb = np.nan_to_num(field[bad])
    vb = None if valid is None else valid[bad]
    cur = best.take(bad)

    def refit(p, a, m):
        bg = cur.background if unknowns.fit_background else None
        trial = joint_lm(layout, field[bad], p, a, moment=m, background=bg, valid=vb, unknowns=unknowns, **lm)
        better = np.isfinite(trial.chi2) & ~(trial.chi2 >= cur.chi2) & (trial.status != 0)
        idx = np.where(better, len(cur) + np.arange(len(cur)), np.arange(len(cur)))
        return JointSolution.concatenate([cur, trial]).take(idx)

    for k in range(K):
        others = [j for j in range(K) if j != k]
        rest = predict_joint(
            layout.replace(magnets=tuple(layout.magnets[j] for j in others)),
            cur.position[:, others],
            cur.axis[:, others],
            cur.moment[:, others],
        )
        s1 = cold_solve(lay1, fb - rest, vb, one, cold, **lm)
        p, a = cur.position.copy(), cur.axis.copy()
        p[:, k], a[:, k] = s1.position, s1.axis
        m = None
        if unknowns.fit_moment:
            m = cur.moment.copy()
            m[:, k] = s1.moment
        cur = refit(p, a, m)
    for k in range(K) if K >= 3 else ():
        # two fitted magnets sharing one real magnet (a split), another real one unexplained: re-found
        # as above it comes back beside the others, whose fits it was absorbing. Drop it, refit the
        # other K − 1 without it (the pair merges onto its magnet, the rest moves to where it should
        # be), and find it in what they leave.
        others = [j for j in range(K) if j != k]
        sub = layout.replace(magnets=tuple(layout.magnets[j] for j in others))
        bg = cur.background if unknowns.fit_background else None
        mo = cur.moment[:, others] if unknowns.fit_moment else None
        s2 = joint_lm(
            sub,
            fb,
            cur.position[:, others],
            cur.axis[:, others],
            moment=mo,
            background=bg,
            valid=vb,
            unknowns=unknowns,
            **lm,
        )
        s1 = cold_solve(lay1, fb - predict_joint(sub, s2.position, s2.axis, s2.moment), vb, one, cold, **lm)
        p, a = cur.position.copy(), cur.axis.copy()
        p[:, others], a[:, others] = s2.position, s2.axis
        p[:, k], a[:, k] = s1.position, s1.axis
        m = None
        if unknowns.fit_moment:
            m = cur.moment.copy()
            m[:, others], m[:, k] = s2.moment, s1.moment
        cur = refit(p, a, m)
    if K >= 3:
        # two or more wrong at once: keep one magnet, find the other K-1 jointly in the rest of the field
        for k in range(K):
            others = [j for j in range(K) if j != k]
            sub = layout.replace(magnets=tuple(layout.magnets[j] for j in others))
            for rest in _rest_fields(layout, k, cur, fb, vb):
                s2 = cold_joint(sub, rest, vb, replace(unknowns, fit_moment=False), cold, reseed=1, wide=False, **lm)
                p, a = cur.position.copy(), cur.axis.copy()
                p[:, others], a[:, others] = s2.position, s2.axis
                cur = refit(p, a, cur.moment if unknowns.fit_moment else None)
    idx = np.arange(len(best))
    pos_in_bad = np.full(len(best), -1)
    pos_in_bad[bad] = np.arange(bad.size)
    merged = JointSolution.concatenate([best, cur])
    return merged.take(np.where(pos_in_bad >= 0, len(best) + pos_in_bad, idx))


def _repeel(layout, field, valid, unknowns, cold, best, bad, lm):
    """For frames ``bad`` (K ≥ 3): the peel (:func:`_peel`) again, from the joint fit: its strongest
    magnet (the most field energy) kept, its fitted field subtracted, the other K − 1 found together
    in the rest by the (K − 1)-magnet cold start, then a joint refit; kept where chi² drops.

    The first pass's peel starts from the strongest magnet fitted alone, which the other magnets'
    fields pull off; the joint fit's is nearer, and two weak, far magnets it hid then show. One of the
    reseed's 2K searches (:func:`_reseed`), about a fifth of its cost, for the frames whose chi² is
    doubtful but not implausible enough for the whole reseed: the one that finds their wrong minima."""
    K = layout.n_magnets
    fb = np.nan_to_num(field[bad])
    vb = None if valid is None else valid[bad]
    cur = best.take(bad)
    w, _ = whiten(layout.noise, field[bad], vb)
    with np.errstate(all="ignore"):
        each = each_field(layout, cur.position, cur.axis, cur.moment).reshape(len(bad), K, -1) * w[:, None, :]
    strongest = np.argmax(np.nan_to_num(np.einsum("fkm,fkm->fk", each, each), nan=-np.inf), axis=1)
    parts, order = [], []
    for k in range(K):
        fr = np.flatnonzero(strongest == k)
        if fr.size == 0:
            continue
        c = cur.take(fr)
        others = [j for j in range(K) if j != k]
        sub = layout.replace(magnets=tuple(layout.magnets[j] for j in others))
        own = predict_joint(
            layout.replace(magnets=(layout.magnets[k],)),
            c.position[:, k : k + 1],
            c.axis[:, k : k + 1],
            c.moment[:, k : k + 1],
        )
        vf = None if vb is None else vb[fr]
        s2 = cold_joint(sub, fb[fr] - own, vf, replace(unknowns, fit_moment=False), cold, reseed=0, wide=False, **lm)
        p, a = c.position.copy(), c.axis.copy()
        p[:, others], a[:, others] = s2.position, s2.axis
        bg = c.background if unknowns.fit_background else None
        mom = c.moment if unknowns.fit_moment else None
        trial = joint_lm(layout, field[bad][fr], p, a, moment=mom, background=bg, valid=vf, unknowns=unknowns, **lm)
        better = np.isfinite(trial.chi2) & ~(trial.chi2 >= c.chi2) & (trial.status != 0)
        parts.append(
            JointSolution.concatenate([c, trial]).take(np.where(better, len(c) + np.arange(len(c)), np.arange(len(c))))
        )
        order.append(fr)
    new = JointSolution.concatenate(parts).take(np.argsort(np.concatenate(order), kind="stable"))
    idx = np.arange(len(best))
    idx[bad] = len(best) + np.arange(bad.size)
    return JointSolution.concatenate([best, new]).take(idx)


def _rest_fields(layout, k, cur: JointSolution, field, valid):
    """The two fields (F, S, 3) T the other magnets are sought in when magnet ``k`` of ``cur`` is kept:
    ``field`` minus its fitted field, and ``field`` with its neighbourhood projected out
    (:func:`_without_anchor`). Neither alone is enough: each finds the global minimum in frames where
    the other stays in a wrong one (docs/localization.md)."""
    sl = slice(k, k + 1)
    own, jac = predict_joint_and_jacobian(
        layout.replace(magnets=(layout.magnets[k],)),
        cur.position[:, sl],
        cur.axis[:, sl],
        cur.moment[:, sl],
        None,
        Unknowns(fit_moment=True),
    )
    yield field - own
    yield _without_anchor(layout, jac, field, valid)


def _without_anchor(layout, jac, field, valid):
    """``field`` (F, S, 3) T with everything the kept magnet could explain near its fitted pose taken
    out: the weighted projection onto its 6 field columns ``jac`` (F, S, 3, 6: position, axis and
    moment) removed.

    Subtracting the fitted field alone leaves the fit's own error, and a strong magnet's error
    outweighs a weak magnet's whole field: the cold start on that rest would again place magnets
    beside the strong one. Projecting out its linearized neighbourhood removes that error too.
    """
    F = field.shape[0]
    w, bw = whiten(layout.noise, field, valid)
    A = jac.reshape(F, -1, 6) * w[:, :, None]
    with np.errstate(all="ignore"):
        Q = np.linalg.qr(A)[0]  # (F, M, 6) orthonormal columns
        rest = bw - np.matmul(Q, np.matmul(bw[:, None, :], Q).transpose(0, 2, 1))[..., 0]
    rest = np.where(np.isfinite(rest), rest, bw)  # a degenerate anchor: leave the frame as it is
    return (rest / np.where(w > 0, w, 1.0)).reshape(field.shape)


def solve_joint(
    layout: Layout,
    field,
    *,
    valid=None,
    fit_moment: bool = False,
    fit_background: bool = False,
    group_background: bool = False,
    cold_start: ColdStart | None = None,
    chunk: int = 1000,
    progress=None,
    acceptance: bool = True,
    **lm,
) -> JointSolution:
    """Cold-start joint fit of every frame of ``field`` (F, S, 3) T (batch mode for K magnets);
    ``group_background`` with ``fit_background``: one background per sensor group when the layout
    names groups (as :func:`magloc.localize.solving.solve`); ``cold_start`` (on ``layout.single(0)``)
    must project out the same background; ``acceptance`` applies :func:`accept_joint`."""
    unknowns = Unknowns.for_layout(layout, fit_moment, fit_background, group_background)
    check_unknowns(layout, unknowns)
    field = np.asarray(field, float)
    if field.ndim != 3 or field.shape[1:] != (layout.n_sensors, 3):
        raise InputError(f"Input field must have shape (F, {layout.n_sensors}, 3); instead received {field.shape!r}.")
    cold = checked_cold_start(layout, unknowns, cold_start)
    parts = []
    F = field.shape[0]
    for a in range(0, F, chunk):
        sl = slice(a, min(F, a + chunk))
        vs = None if valid is None else valid[sl]
        part = cold_joint(layout, field[sl], vs, unknowns, cold, **lm)
        parts.append(accept_joint(part, layout, field[sl], vs) if acceptance else part)
        if progress is not None:
            progress(sl.stop, F)
    return JointSolution.concatenate(parts)


def accept_joint(sol: JointSolution, layout: Layout, field, valid=None, *, visible=None) -> JointSolution:
    """:mod:`magloc.localize.fit.acceptance` for K magnets: a converged frame keeps its status only if
    **every** magnet is needed (removing it raises chi² by at least ``MIN_SIGNAL_CHI2``: else
    ``NO_MAGNET``, the sign of a layout with more magnets than the field holds), every magnet lies
    within the visible volume (``OUTSIDE``; ``visible`` m, default
    :func:`magloc.localize.fit.acceptance.visible_distance`), and ``chi2/dof ≤ MAX_REDUCED_CHI2``
    (``BAD_FIT``, the sign of fewer magnets than the field holds, among others). A background of
    more than 3 components was fitted per sensor group (``layout.group_index``)."""
    field = np.asarray(field, float)
    F, K = sol.position.shape[:2]
    status = np.array(sol.status, int, copy=True)
    ok = status > 0
    if not ok.any():
        return sol
    w, bw = whiten(layout.noise, field, valid)
    with np.errstate(all="ignore"):
        each = each_field(layout, sol.position, sol.axis, sol.moment).reshape(F, K, -1) * w[:, None, :]
        groups = tuple(int(g) for g in layout.group_index) if sol.background.shape[1] > 3 else ()
        bg = Unknowns(fit_background=True, groups=groups).background_field(sol.background, layout.n_sensors)
        bg = to_sensor_frame(bg, layout.rotations)
        r = bw - each.sum(axis=1) - bg.reshape(F, -1) * w
        rk = r[:, None, :] + each
        gains = np.einsum("fkm,fkm->fk", rk, rk) - sol.chi2[:, None]
        d = np.linalg.norm(sol.position[:, :, None, :] - layout.positions[None, None], axis=-1).min(axis=2)
        red = sol.chi2 / np.maximum(sol.dof, 1)
    visible = visible_distance(layout) if visible is None else visible
    no_magnet = ok & ~(gains.min(axis=1) >= MIN_SIGNAL_CHI2)
    outside = ok & ~no_magnet & ~(d.max(axis=1) <= visible)
    bad = ok & ~no_magnet & ~outside & ~(red <= MAX_REDUCED_CHI2)
    status[no_magnet], status[outside], status[bad] = NO_MAGNET, OUTSIDE, BAD_FIT
    if np.array_equal(status, sol.status):
        return sol
    return replace(sol, status=status)
