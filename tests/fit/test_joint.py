"""Joint K-magnet fit: cold start, covariance, refusals and the too-close status."""

import numpy as np
import pytest

from magloc.errors import LocalizationError
from magloc.layout import Layout, MagnetSpec
from magloc.localize.fit.joint import ILL_CONDITIONED, joint_lm, solve_joint
from magloc.localize.fit.superposition import predict_joint
from magloc.localize.fit.unknowns import Unknowns

M = 6.5e-3
NOISE = 0.2e-6


def layout_k(K, moments=None):
    moments = [M] * K if moments is None else moments
    return Layout.grid(4, 5, 0.03, noise=NOISE, magnets=tuple(MagnetSpec(m) for m in moments))


def draw(rng, F, K, sep=0.04):
    out = []
    while len(out) < F:
        p = np.column_stack([rng.uniform(-0.045, 0.045, K), rng.uniform(-0.06, 0.06, K), rng.uniform(0.02, 0.05, K)])
        if all(np.linalg.norm(p[i] - p[j]) >= sep for i in range(K) for j in range(i)):
            out.append(p)
    ax = rng.normal(size=(F, K, 3))
    return np.array(out), ax / np.linalg.norm(ax, axis=-1, keepdims=True)


def matched_error(est, pos):
    """Per-frame position errors (F, K) under the best magnet permutation (equal moments: no labels)."""
    import itertools

    K = pos.shape[1]
    best = None
    for perm in itertools.permutations(range(K)):
        e = np.linalg.norm(est[:, list(perm)] - pos, axis=-1)
        best = e if best is None else np.where(e.sum(1, keepdims=True) < best.sum(1, keepdims=True), e, best)
    return best


@pytest.mark.parametrize("K", [2, 3])
def test_cold_start_finds_all_magnets(K):
    rng = np.random.default_rng(K)
    lay = layout_k(K)
    pos, ax = draw(rng, 30, K)
    b = predict_joint(lay, pos, ax, np.full((30, K), M)) + rng.normal(size=(30, 20, 3)) * NOISE
    sol = solve_joint(lay, b)
    err = matched_error(sol.position, pos)
    assert sol.converged.all()
    assert err.max() < 0.010
    # the reported covariance is the CRLB at the estimate: errors are of its size
    z = np.sqrt(np.mean(err**2) / np.mean(sol.sigma_position**2))
    assert 0.6 < z < 1.5
    assert sol.covariance.shape == (30, 5 * K, 5 * K) and sol.cross(0, 1).shape == (30, 3, 3)


def test_different_moments_are_labelled_by_moment():
    rng = np.random.default_rng(5)
    lay = layout_k(2, [M, M / 3])
    pos, ax = draw(rng, 10, 2)
    b = predict_joint(lay, pos, ax, np.broadcast_to(lay.moments, (10, 2))) + rng.normal(size=(10, 20, 3)) * NOISE
    sol = solve_joint(lay, b)
    assert np.linalg.norm(sol.position - pos, axis=-1).max() < 0.010  # labels right without permuting


def test_fit_moments_and_background():
    rng = np.random.default_rng(6)
    lay = layout_k(2)
    pos, ax = draw(rng, 8, 2)
    bg = np.array([0.0, 20e-6, -44e-6])
    b = predict_joint(lay, pos, ax, np.full((8, 2), M * 1.1), np.tile(bg, (8, 1))) + rng.normal(size=(8, 20, 3)) * NOISE
    sol = solve_joint(lay, b, fit_moment=True, fit_background=True)
    assert sol.converged.all() and matched_error(sol.position, pos).max() < 0.010
    sig_m = np.stack([np.sqrt(sol.block(k)[:, 5, 5]) for k in range(2)], 1)
    assert np.all(np.abs(sol.moment - M * 1.1) < 4 * sig_m)
    np.testing.assert_allclose(sol.background, np.tile(bg, (8, 1)), atol=2e-6)
    assert sol.names[-3:] == ("bx", "by", "bz") and len(sol.names) == 15


def test_more_unknowns_than_data_is_refused():
    lay = Layout.grid(2, 2, 0.03, magnets=tuple(MagnetSpec(M) for _ in range(3)))  # 12 components, 15 unknowns
    with pytest.raises(LocalizationError, match="15 unknowns"):
        solve_joint(lay, np.zeros((1, 4, 3)))
    with pytest.raises(LocalizationError, match="unknowns"):
        joint_lm(lay, np.zeros((1, 4, 3)), np.zeros((1, 3, 3)), np.ones((1, 3, 3)), unknowns=Unknowns())


def test_too_close_is_a_status_not_a_pose():
    lay = layout_k(2)
    pos = np.array([[[0.0, 0.0, 0.05], [0.002, 0.0, 0.05]]])
    ax = np.array([[[0.0, 0.0, 1.0], [0.0, 0.0, 1.0]]])
    b = predict_joint(lay, pos, ax, np.full((1, 2), M))
    sol = joint_lm(lay, b, pos, ax)  # started at the truth: the fit itself is fine, the separation is not
    assert sol.status[0] == ILL_CONDITIONED and not sol.converged[0]
    assert sol.inflation[0].max() > 4
    pos_far = pos + [[[0, 0, 0], [0.05, 0, 0]]]
    far = joint_lm(lay, predict_joint(lay, pos_far, ax, np.full((1, 2), M)), pos_far, ax)
    assert far.status[0] > 0 and far.inflation.max() < 2


def test_k1_matches_single_magnet_solver():
    from magloc.localize.solving import solve

    rng = np.random.default_rng(9)
    lay = layout_k(1)
    pos, ax = draw(rng, 10, 1)
    b = predict_joint(lay, pos, ax, np.full((10, 1), M)) + rng.normal(size=(10, 20, 3)) * NOISE
    joint = solve_joint(lay, b)
    single = solve(lay, b)
    np.testing.assert_allclose(joint.position[:, 0], single.position, atol=1e-6)
    np.testing.assert_allclose(joint.covariance, single.covariance, rtol=1e-3, atol=1e-14)


def test_k3_cold_start_reaches_the_global_minimum_where_candidate_sets_alone_did_not():
    """Three geometries where the best few K-sets of grid candidates all led to wrong minima (two weak
    magnets ~55-60 mm up next to a strong near one): the peel start and the wider retry find the minimum
    the fit started at the true poses reaches (chi2 no higher), even where the wrong one's chi2 was plausible."""
    from magloc.localize.fit.dipole import moment_from_cylinder
    from magloc.localize.fit.joint import cold_joint

    m, noise = moment_from_cylinder(1.3, 2e-3, 2e-3), 0.2e-6
    P = (
        np.array(
            [
                [[-28.4, 23.0, 60.0], [-44.8, -13.9, 56.3], [23.5, 41.4, 25.0]],
                [[43.1, -24.6, 59.2], [-21.6, 27.1, 21.0], [4.2, -39.6, 53.1]],
                [[38.2, -26.5, 51.4], [-14.8, -48.9, 35.3], [-41.7, -12.8, 58.8]],
            ]
        )
        * 1e-3
    )
    A = np.array(
        [
            [[0.552, -0.256, 0.794], [-0.414, 0.588, -0.695], [-0.681, -0.319, -0.659]],
            [[0.137, 0.111, -0.984], [0.978, -0.156, -0.14], [-0.431, -0.865, 0.258]],
            [[0.141, -0.142, 0.98], [0.473, 0.792, 0.385], [-0.218, -0.883, -0.416]],
        ]
    )
    A /= np.linalg.norm(A, axis=-1, keepdims=True)
    lay = Layout.grid(4, 5, 0.030, noise=noise, moment=m, magnets=tuple(MagnetSpec(m) for _ in range(3)))
    rng = np.random.default_rng(0)
    b = predict_joint(lay, P, A, np.full((3, 3), m)) + rng.normal(size=(3, 20, 3)) * noise
    ref = joint_lm(lay, b, P, A)
    sol = cold_joint(lay, b)
    assert np.all(sol.chi2 <= ref.chi2 + 0.1), (sol.chi2, ref.chi2)
    order = [np.argmin(np.linalg.norm(sol.position[f][:, None] - P[f][None], axis=-1), axis=0) for f in range(3)]
    err = np.array([np.linalg.norm(sol.position[f][order[f]] - P[f], axis=-1) for f in range(3)])
    assert err.max() < 0.010


def test_retry_gate_is_the_chi2_quantile_scaled_by_a_misstated_noise():
    from scipy.stats import chi2

    from magloc.localize.fit.acceptance import implausible_chi2 as _implausible
    from magloc.localize.fit.joint import JointSolution

    def sol(c, dof):
        n = len(c)
        z = np.zeros((n, 1, 3))
        return JointSolution(
            position=z,
            axis=z,
            moment=np.zeros((n, 1)),
            background=np.zeros((n, 3)),
            covariance=np.zeros((n, 5, 5)),
            residual_rms=np.zeros(n),
            chi2=np.asarray(c, float),
            dof=np.full(n, dof),
            iterations=np.zeros(n, int),
            status=np.ones(n, int),
            names=("a.x", "a.y", "a.z", "a.t1", "a.t2"),
            inflation=np.ones((n, 1)),
            labels=("a",),
        )

    q = chi2.isf(0.01, 45)
    assert _implausible(sol([q * 1.01, q * 0.99, np.nan], 45), 0.01).tolist() == [True, False, True]
    # 30 frames whose chi2/dof is 1.5 throughout: the noise is understated, not every frame wrong
    c = np.full(30, 1.5 * 45.0)
    c[0] = 1.5 * q * 1.02
    assert _implausible(sol(c, 45), 0.01).tolist() == [True] + [False] * 29


def test_single_frame_path_agrees_with_the_batch_for_finite_magnets(monkeypatch):
    """One frame takes the scalar fast path, also for cylinder and cuboid magnets; it lands where the
    batched fit of the same frame lands, with the same covariance."""
    import magloc.localize.fit.joint as joint

    calls = []
    fast = joint.lm_frame_joint
    monkeypatch.setattr(joint, "lm_frame_joint", lambda *a, **k: calls.append(1) or fast(*a, **k))
    rng = np.random.default_rng(21)
    mags = (
        MagnetSpec(M, model="cylinder", dimensions=(4e-3, 4e-3)),
        MagnetSpec(M, model="cuboid", dimensions=(3e-3, 3e-3, 5e-3)),
    )
    lay = Layout.grid(4, 5, 0.03, noise=NOISE, magnets=mags)
    pos, ax = draw(rng, 2, 2)
    b = predict_joint(lay, pos, ax, np.full((2, 2), M)) + rng.normal(size=(2, 20, 3)) * NOISE
    start_p, start_a = pos + 0.003, ax
    batch = joint_lm(lay, b, start_p, start_a)
    for f in range(2):
        one = joint_lm(lay, b[f : f + 1], start_p[f : f + 1], start_a[f : f + 1])
        assert one.status[0] > 0 and batch.status[f] > 0
        np.testing.assert_allclose(one.position[0], batch.position[f], atol=1e-7)
        np.testing.assert_allclose(one.chi2[0], batch.chi2[f], rtol=1e-6)
        np.testing.assert_allclose(one.covariance[0], batch.covariance[f], rtol=1e-4, atol=1e-16)
        assert np.linalg.norm(one.position[0] - pos[f], axis=-1).max() < 0.003
    assert len(calls) == 2  # each one-frame fit went through the fast path, the batch did not


def test_anchor_projection_takes_out_the_kept_magnets_fit_error():
    """The K ≥ 3 reseed finds the other magnets in the field with the kept magnet's neighbourhood
    projected out. For a kept magnet whose fit is 1 mm and 3° off, that projection leaves nothing of
    the kept magnet's field above the noise, while subtracting the fitted field leaves an error far
    above it; the other magnets' field keeps most of its size."""
    from dataclasses import replace

    from magloc.localize.fit.joint import _rest_fields
    from magloc.localize.fit.sphere import exp_axis

    lay = layout_k(3)
    pos = np.array([[[0.0, -0.03, 0.022], [0.03, 0.04, 0.055], [-0.03, 0.04, 0.058]]])
    ax = np.array([[[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]])
    mom = np.full((1, 3), M)
    b = predict_joint(lay, pos, ax, mom)
    fit = solve_joint(lay, b, acceptance=False)  # a JointSolution to hold the kept magnet's (wrong) fit
    off_p, off_a = pos.copy(), ax.copy()
    off_p[0, 0] += [0.001, 0.0, 0.0]
    off_a[0, 0] = exp_axis(ax[0, 0], np.radians([3.0, 0.0]))
    kept = replace(fit, position=off_p, axis=off_a, moment=mom)
    weak = predict_joint(lay.replace(magnets=lay.magnets[1:]), pos[:, 1:], ax[:, 1:], mom[:, 1:])
    subtracted = b - predict_joint(lay.replace(magnets=lay.magnets[:1]), off_p[:, :1], off_a[:, :1], mom[:, :1])
    subtracted_too, projected = _rest_fields(lay, 0, kept, b, None)
    weak_left = list(_rest_fields(lay, 0, kept, weak, None))[1]  # the projection is linear in the field
    rms = lambda x: np.sqrt(np.mean(x**2)) / NOISE  # noqa: E731  (noise units)
    np.testing.assert_allclose(subtracted_too, subtracted, rtol=1e-12, atol=1e-18)  # the other rest
    assert rms(subtracted - weak) > 5.0  # the kept magnet's fit error, linear in its offset
    assert rms(projected - weak_left) < 0.5  # what the projection leaves of it is second order
    assert rms(weak_left) > 0.7 * rms(weak)
