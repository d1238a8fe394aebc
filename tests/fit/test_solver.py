"""Solver: certified cases against the Cramér-Rao bound, cold start over the visible volume,
agreement with scipy's MINPACK LM, masks, optional unknowns, tracking."""

import numpy as np
import pytest
from scipy.optimize import least_squares

from helpers.loc import random_axes, random_box, random_frames, simulate
from magloc.errors import LocalizationError
from magloc.layout import Layout
from magloc.localize.fit.crlb import crlb
from magloc.localize.fit.metrics import angle_error, position_error
from magloc.localize.fit.solver import TERMINATION_MESSAGES, levenberg_marquardt
from magloc.localize.fit.unknowns import predict
from magloc.localize.solving import solve
from magloc.localize.tracking.tracker import Tracker

# Certified cases: a pose, many noise realizations; the estimator must be unbiased and efficient.
CERTIFIED = [
    pytest.param((0.0, 0.0, 0.030), (0.0, 0.0, 1.0), id="centre-30mm-up"),
    pytest.param((0.015, -0.015, 0.020), (1.0, 0.0, 0.0), id="between-20mm-x"),
    pytest.param((-0.030, 0.045, 0.050), (0.3, -0.5, -0.8), id="off-centre-50mm-oblique"),
    pytest.param((0.040, 0.060, 0.040), (0.0, 1.0, 0.2), id="corner-40mm"),
]


@pytest.mark.parametrize(("pos", "axis"), CERTIFIED)
def test_certified_pose_reaches_crlb(grid_layout, pos, axis):
    rng = np.random.default_rng(abs(hash(pos)) % 2**32)
    N = 400
    p = np.tile(pos, (N, 1))
    a = np.tile(np.array(axis) / np.linalg.norm(axis), (N, 1))
    sol = solve(grid_layout, simulate(grid_layout, p, a, rng))
    bound = crlb(grid_layout, np.array(pos), a[0])
    assert sol.converged.all()
    err = sol.position - p
    # mean within 4 standard errors of zero (unbiased), per coordinate
    assert np.all(np.abs(err.mean(axis=0)) < 4 * bound.position_std / np.sqrt(N))
    # RMS error / CRLB: the sample ratio of N=400 draws has a spread of about ±4 %
    ratio = np.sqrt(np.mean(np.sum(err**2, axis=1))) / bound.position_rms
    assert 0.85 < ratio < 1.15
    ang = angle_error(sol.axis, a)
    assert 0.85 < np.sqrt(np.mean(ang**2)) / bound.angle_rms < 1.15
    # reported uncertainty = bound at the estimate; chi2 follows its distribution (dof = 55)
    np.testing.assert_allclose(np.median(sol.sigma_position), bound.position_rms, rtol=0.1)
    assert abs(np.mean(sol.reduced_chi2) - 1) < 0.05


def test_cold_start_finds_global_minimum_over_visible_volume(grid_layout):
    rng = np.random.default_rng(7)
    F = 1500
    # the board is 90 x 120 mm; the volume extends 15 mm beyond its edges and up to 70 mm
    pos, axis, b = random_frames(grid_layout, rng, F, 0.06, 0.075, (0.01, 0.07))
    sol = solve(grid_layout, b)
    assert sol.converged.all()
    # never a wrong minimum: LM started at the truth finds no lower cost than the cold start did
    ref = levenberg_marquardt(grid_layout, b, pos, axis)
    assert np.all(sol.chi2 <= ref.chi2 * (1 + 1e-7))
    # gross failures (> 10 mm or > 20°) where that is a > 5σ event (CRLB RMS < 2 mm): none
    e = position_error(sol.position, pos)
    ang = np.degrees(angle_error(sol.axis, axis))
    bound = crlb(grid_layout, pos, axis)
    seen = (bound.position_rms < 0.002) & (np.degrees(bound.angle_rms) < 4)
    assert seen.sum() > 1000
    assert np.count_nonzero(((e > 0.010) | (ang > 20)) & seen) == 0
    # the noise-weighted chi2 of every fit is plausible for dof = 55
    assert sol.reduced_chi2.max() < 2.0


def _scipy_fit(layout, b, pos0, ax0):
    w = 1 / layout.noise

    def res(x):
        u = x[3:] / np.linalg.norm(x[3:])
        return ((b - predict(layout.positions, None, x[None, :3], u[None], layout.moment)[0]) * w).ravel()

    return least_squares(res, np.r_[pos0, ax0], method="lm", xtol=1e-12, ftol=1e-12)


def test_same_minima_as_scipy_lm(grid_layout):
    rng = np.random.default_rng(11)
    F = 40
    pos, axis, b = random_frames(grid_layout, rng, F, 0.04, 0.05, (0.02, 0.06))
    start_p = pos + rng.normal(size=pos.shape) * 0.004
    start_a = axis + rng.normal(size=axis.shape) * 0.1
    ours = levenberg_marquardt(grid_layout, b, start_p, start_a)
    for k in range(F):
        ref = _scipy_fit(grid_layout, b[k], start_p[k], start_a[k])
        u = ref.x[3:] / np.linalg.norm(ref.x[3:])
        assert ours.converged[k]
        # same minimum to far below the statistical uncertainty
        assert position_error(ours.position[k], ref.x[:3]) < 1e-3 * ours.sigma_position[k]
        assert angle_error(ours.axis[k], u) < 1e-3 * ours.sigma_angle[k]
        # LM stops once the remaining step is below xtol = 1e-3 standard deviations without taking it,
        # so chi² may sit above scipy's minimum by at most |J δ|² < xtol² = 1e-6.
        assert 2 * ref.cost - 1e-8 <= ours.chi2[k] <= 2 * ref.cost + 1e-6


def test_validity_mask_excludes_sensors(grid_layout):
    rng = np.random.default_rng(3)
    pos = np.array([[0.01, 0.02, 0.03]] * 2)
    axis = np.array([[0, 0.6, 0.8]] * 2)
    b = simulate(grid_layout, pos, axis, rng)
    valid = np.ones((2, 20), bool)
    valid[1, [0, 5, 7]] = False
    b[1, [0, 5, 7]] = 1.0  # garbage, must be ignored
    sol = solve(grid_layout, b, valid=valid)
    assert sol.converged.all()
    assert sol.dof.tolist() == [55, 46]
    assert position_error(sol.position[1], pos[1]) < 0.002
    # a frame with too few valid sensors is reported, not fitted
    few = np.zeros((1, 20), bool)
    few[0, :1] = True
    s2 = solve(grid_layout, b[:1], valid=few)
    assert s2.status[0] == -2 and not s2.converged[0]
    assert s2[0].message == TERMINATION_MESSAGES[-2]
    assert np.isnan(s2.sigma_position[0])


def test_fit_moment_and_background(grid_layout):
    rng = np.random.default_rng(5)
    F = 200
    pos = random_box(rng, F, 0.03, 0.03, (0.02, 0.04))
    axis = random_axes(rng, F)
    bg = np.array([20e-6, -5e-6, 40e-6])
    b = simulate(grid_layout, pos, axis, rng, moment=grid_layout.moment * 1.1, background=np.tile(bg, (F, 1)))
    sol = solve(grid_layout, b, fit_moment=True, fit_background=True)
    assert sol.converged.all()
    assert sol.names == ("x", "y", "z", "t1", "t2", "moment", "bx", "by", "bz")
    assert np.median(sol.moment) == pytest.approx(grid_layout.moment * 1.1, rel=0.02)
    np.testing.assert_allclose(np.median(sol.background, axis=0), bg, atol=0.1e-6)
    assert np.sqrt(np.mean(position_error(sol.position, pos) ** 2)) < 3 * np.sqrt(np.mean(sol.sigma_position**2))


def test_tracking_follows_and_recovers(grid_layout):
    rng = np.random.default_rng(9)
    F = 120
    t = np.linspace(0, 1, F)
    pos = np.column_stack([0.03 * np.cos(4 * t), 0.03 * np.sin(4 * t), 0.025 + 0.02 * t])
    axis = np.column_stack([np.sin(2 * t), np.zeros(F), np.cos(2 * t)])
    pos[60:] += [0.02, -0.04, 0.01]  # a jump: the track is lost and found again
    b = simulate(grid_layout, pos, axis, rng)
    sol = solve(grid_layout, b, mode="track")
    assert sol.converged.all()
    assert position_error(sol.position, pos).max() < 0.01
    assert np.median(sol.iterations) <= 6  # warm starts converge in few iterations


def test_rotated_sensors(grid_layout):
    rng = np.random.default_rng(2)
    c, s = np.cos(0.7), np.sin(0.7)
    R = np.tile(np.array([[c, s, 0], [-s, c, 0], [0, 0, 1.0]]), (20, 1, 1))
    R[::2] = np.array([[1.0, 0, 0], [0, 0, 1], [0, -1, 0]])
    lay = grid_layout.replace(rotations=R)
    pos = np.array([[0.01, -0.01, 0.03]])
    axis = np.array([[0.0, 0.6, 0.8]])
    sol = solve(lay, simulate(lay, pos, axis, rng))
    assert position_error(sol.position, pos)[0] < 4 * crlb(lay, pos[0], axis[0]).position_rms


def test_too_few_sensors_for_unknowns():
    lay = Layout.grid(1, 2, 0.03)
    with pytest.raises(LocalizationError, match=r"2 sensors \(6 measurements\) but the fit has 9 unknowns"):
        solve(lay, np.zeros((1, 2, 3)), fit_moment=True, fit_background=True)


def test_sigma_of_a_covariance_with_a_negative_diagonal_is_nan_not_a_warning():
    from magloc.localize.fit.solver import sqrt_variance

    out = sqrt_variance(np.array([4.0, -1e-12, np.nan]))
    assert out[0] == 2.0 and np.isnan(out[1]) and np.isnan(out[2])


@pytest.mark.parametrize("fit_background", [False, True])
def test_a_frame_with_too_few_valid_sensors_is_status_minus_2_not_an_error(fit_background):
    """Every sensor missing (or still filling after a restart) in one frame, one left in another: the cold
    start has nothing to search there, and those frames report -2 while the others are fitted."""
    from magloc.localize.fit.joint import solve_joint
    from magloc.localize.fit.magnet_models import MagnetSpec
    from magloc.localize.tracking.multi import MultiTracker

    lay = Layout.grid(4, 5, 0.030, noise=0.2e-6)
    rng = np.random.default_rng(8)
    pos = np.array([[0.0, 0.01, 0.03]] * 3)
    field = predict(lay.positions, None, pos, np.tile([0.0, 0.0, 1.0], (3, 1)), lay.moment)
    field = field + rng.normal(size=field.shape) * 0.2e-6
    valid = np.ones((3, 20), bool)
    valid[1] = False
    valid[2, 1:] = False
    sol = solve(lay, field, valid=valid, fit_background=fit_background)
    assert sol.status[0] > 0 and sol.status[1:].tolist() == [-2, -2]
    assert Tracker(lay, fit_background=fit_background).update_solution(field[1], valid[1]).status.tolist() == [-2]
    two = lay.replace(magnets=(MagnetSpec(lay.moment), MagnetSpec(lay.moment)))
    assert solve_joint(two, field, valid=valid, fit_background=fit_background).status[1:].tolist() == [-2, -2]
    assert MultiTracker(two, fit_background=fit_background).update(field[1], valid[1], 0.0).status.tolist() == [-2]
