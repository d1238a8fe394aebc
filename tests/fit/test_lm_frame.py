"""The single-frame fast path gives the same fit as the batched Levenberg-Marquardt."""

import numpy as np
import pytest

from helpers.loc import tilted_rotations
from magloc.layout import Layout
from magloc.localize.fit.dipole import dipole_field, to_sensor_frame
from magloc.localize.fit.solver import TERMINATION_MESSAGES, levenberg_marquardt


@pytest.mark.parametrize("rotated", [False, True])
def test_single_frame_path_matches_the_batch_path(rotated):
    rng = np.random.default_rng(11)
    lay = Layout.grid(4, 5, 0.03)
    if rotated:
        lay = lay.replace(rotations=tilted_rotations(rng.normal(0, 0.3, (20, 3))))
    for _ in range(25):
        p = rng.uniform([-0.04, -0.05, 0.02], [0.04, 0.05, 0.07])
        u = rng.normal(size=3)
        u /= np.linalg.norm(u)
        field = to_sensor_frame(dipole_field(lay.positions, p, u, lay.moment), lay.rotations)
        field = field + rng.normal(0, 0.2e-6, field.shape)
        valid = np.ones(20, bool)
        valid[rng.integers(0, 20, 2)] = False
        start_p = p + rng.normal(0, 0.002, 3)
        start_u = u + rng.normal(0, 0.05, 3)
        one = levenberg_marquardt(lay, field[None], start_p[None], start_u[None], valid=valid[None])
        # A batch of two frames takes the general path; frame 0 is the same problem.
        two = levenberg_marquardt(
            lay,
            np.stack([field, field]),
            np.stack([start_p, start_p]),
            np.stack([start_u, start_u]),
            valid=np.stack([valid, valid]),
        )
        assert one.status[0] == two.status[0] and one.iterations[0] == two.iterations[0]
        np.testing.assert_allclose(one.position[0], two.position[0], rtol=0, atol=1e-9)
        np.testing.assert_allclose(one.axis[0], two.axis[0], rtol=0, atol=1e-8)
        np.testing.assert_allclose(one.chi2[0], two.chi2[0], rtol=1e-8)
        np.testing.assert_allclose(one.covariance[0], two.covariance[0], rtol=1e-6, atol=1e-18)
        assert one.residual_rms[0] == pytest.approx(two.residual_rms[0], rel=1e-9)
        assert one.dof[0] == two.dof[0] == 3 * int(valid.sum()) - 5


def test_single_frame_path_reports_too_few_measurements():
    lay = Layout.grid(2, 1, 0.03)
    sol = levenberg_marquardt(
        lay, np.zeros((1, 2, 3)), np.array([[0, 0, 0.03]]), np.array([[0, 0, 1.0]]), valid=np.array([[True, False]])
    )
    assert sol.status[0] == -2 and np.isnan(sol.covariance[0]).all()
    assert sol.iterations[0] == 0 and sol.dof[0] == 3 - 5
    assert sol.message(0) == TERMINATION_MESSAGES[-2]
    # the batch path says the same for the same frame
    two = levenberg_marquardt(
        lay,
        np.zeros((2, 2, 3)),
        np.array([[0, 0, 0.03]] * 2),
        np.array([[0, 0, 1.0]] * 2),
        valid=np.array([[True, False]] * 2),
    )
    assert list(two.status) == [-2, -2] and list(two.dof) == [-2, -2] and np.isnan(two.covariance).all()


def test_float_basis_equals_the_array_basis():
    from magloc.localize.fit.lm_frame import frame_basis
    from magloc.localize.fit.sphere import tangent_basis

    rng = np.random.default_rng(0)
    axes = [rng.normal(size=3) for _ in range(500)] + [
        np.array(v, float) for v in ([1, 0, 0], [0, 1, 0], [0, 0, 1], [0.6, 0.6, 0], [0, 0.6, 0.8])
    ]
    for u in axes:
        u = u / np.linalg.norm(u)
        for got, want in zip(frame_basis(u), tangent_basis(u)):
            np.testing.assert_allclose(got, want, rtol=0, atol=1e-15)
