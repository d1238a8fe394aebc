"""Noise per sensor axis (layout.noise (S, 3)): the bound, the fit and the acceptance test whiten each axis."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from helpers.loc import random_axes, random_box
from magloc.layout import Layout
from magloc.localize.fit import acceptance
from magloc.localize.fit.crlb import crlb
from magloc.localize.fit.solver import levenberg_marquardt
from magloc.localize.fit.unknowns import Unknowns, predict, predict_and_jacobian

SIGMA = np.array([0.5e-6, 1.0e-6, 2.0e-6])  # deliberately unequal x, y, z


def rotated(seed=0):
    lay = Layout.grid(4, 5, 0.030, moment=6.5e-3)
    return lay.replace(rotations=Rotation.random(lay.n_sensors, random_state=seed).as_matrix())


def test_bound_whitens_each_axis():
    lay = rotated().replace(noise=SIGMA[None])
    p, a = np.array([[0.01, -0.02, 0.04]]), np.array([[0.3, 0.1, 0.95]])
    a /= np.linalg.norm(a)
    _, J = predict_and_jacobian(lay.positions, lay.rotations, p, a, np.full(1, lay.moment), None, Unknowns())
    Jw = (J[0] / SIGMA[None, :, None]).reshape(-1, 5)  # brute force: each row divided by its axis's σ
    cov = np.linalg.inv(Jw.T @ Jw)
    assert crlb(lay, p, a).position_rms[0] == pytest.approx(np.sqrt(np.trace(cov[:3, :3])), rel=1e-9)
    # more noise on z alone raises the bound, and a common factor scales it
    assert crlb(lay.replace(noise=(SIGMA * [1, 1, 2])[None]), p, a).position_rms[0] > crlb(lay, p, a).position_rms[0]
    np.testing.assert_allclose(
        crlb(lay.replace(noise=3 * SIGMA[None]), p, a).position_rms, 3 * crlb(lay, p, a).position_rms
    )


def test_fit_with_per_axis_noise_has_chi2_per_dof_near_one():
    rng = np.random.default_rng(2)
    lay = rotated(1).replace(noise=SIGMA[None])
    F = 300
    pos = random_box(rng, F, 0.02, 0.02, (0.02, 0.04))
    ax = random_axes(rng, F)
    b = predict(lay.positions, lay.rotations, pos, ax, lay.moment) + rng.normal(size=(F, 20, 3)) * SIGMA
    sol = levenberg_marquardt(lay, b, pos, ax)
    assert np.mean(sol.chi2) / np.mean(sol.dof) == pytest.approx(1.0, abs=0.05)
    # weighted with one σ for all axes instead, chi2/dof is off: the per-axis weights are used
    flat = levenberg_marquardt(lay.replace(noise=1.0e-6), b, pos, ax)
    assert abs(np.mean(flat.chi2) / np.mean(flat.dof) - 1.0) > 0.3


def test_null_chi2_removes_a_uniform_background_with_rotated_sensors():
    lay = rotated(3).replace(noise=SIGMA[None])
    bg = np.array([20e-6, -35e-6, 41e-6])  # array frame
    field = np.einsum("sij,j->si", lay.rotations, bg)[None]  # in each sensor's axes
    assert acceptance._null_chi2(lay, field, None, True)[0] == pytest.approx(0.0, abs=1e-12)
    want = np.sum((field[0] / SIGMA) ** 2)
    assert acceptance._null_chi2(lay, field, None, False)[0] == pytest.approx(want, rel=1e-12)
