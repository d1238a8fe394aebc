"""Forward model: magpylib agreement, finite-difference Jacobian, sensor rotations."""

import magpylib as magpy
import numpy as np
import pytest

from magloc.localize.fit.dipole import (
    dipole_field,
    dipole_jacobian,
    jacobian_to_sensor_frame,
    moment_from_cylinder,
    to_sensor_frame,
)

RNG = np.random.default_rng(1234)
SENSORS = RNG.uniform(-0.06, 0.06, size=(7, 3)) * np.array([1, 1, 0.1])


def _random_axis(n):
    a = RNG.normal(size=(n, 3))
    return a / np.linalg.norm(a, axis=-1, keepdims=True)


def test_matches_magpylib_dipole():
    pos = np.array([[0.01, -0.02, 0.03], [-0.03, 0.015, 0.05], [0.0, 0.0, -0.04]])
    axes = _random_axis(3)
    m = 6.5e-3
    B = dipole_field(SENSORS, pos, axes, m)
    for k in range(3):
        dip = magpy.misc.Dipole(moment=m * axes[k], position=pos[k])
        ref = dip.getB(SENSORS)
        np.testing.assert_allclose(B[k], ref, rtol=1e-9, atol=1e-16)  # magpylib uses CODATA μ0


def test_cylinder_moment():
    assert moment_from_cylinder(1.3, 2e-3, 2e-3) == pytest.approx(6.5e-3, rel=1e-12)


def test_far_field_matches_magpylib_cylinder():
    # physics consistency: a real 2x2 mm cylinder looks like the dipole at 30 mm to better than 0.1 %
    cyl = magpy.magnet.Cylinder(polarization=(0, 0, 1.3), dimension=(2e-3, 2e-3))
    obs = np.array([[0.01, 0.02, -0.03], [0.0, 0.0, -0.03], [0.03, 0.0, 0.0]])
    B = dipole_field(obs, np.zeros(3), np.array([0, 0, 1.0]), moment_from_cylinder(1.3, 2e-3, 2e-3))
    np.testing.assert_allclose(B, cyl.getB(obs), rtol=2e-3, atol=1e-9)


def test_jacobian_matches_finite_differences():
    pos = np.array([[0.01, -0.02, 0.03], [-0.03, 0.015, 0.05]])
    axes = _random_axis(2)
    mom = np.array([6.5e-3, 3e-3])
    B, dp, du, dm = dipole_jacobian(SENSORS, pos, axes, mom)
    np.testing.assert_allclose(B, dipole_field(SENSORS, pos, axes, mom))
    h = 1e-7
    for j in range(3):
        e = np.zeros(3)
        e[j] = h
        num = (dipole_field(SENSORS, pos + e, axes, mom) - dipole_field(SENSORS, pos - e, axes, mom)) / (2 * h)
        np.testing.assert_allclose(dp[..., j], num, rtol=1e-6, atol=1e-12)
        num = (dipole_field(SENSORS, pos, axes + e, mom) - dipole_field(SENSORS, pos, axes - e, mom)) / (2 * h)
        np.testing.assert_allclose(du[..., j], num, rtol=1e-6, atol=1e-12)
    num = (dipole_field(SENSORS, pos, axes, mom * (1 + 1e-6)) - dipole_field(SENSORS, pos, axes, mom * (1 - 1e-6))) / (
        2e-6 * mom[:, None, None]
    )
    np.testing.assert_allclose(dm, num, rtol=1e-6, atol=1e-12)


def test_sensor_rotation():
    # a sensor rotated 90° about z: its x axis is the array's y axis
    R = np.array([[[0.0, 1, 0], [-1, 0, 0], [0, 0, 1]]])
    b = np.array([[[1.0, 2.0, 3.0]]])
    np.testing.assert_allclose(to_sensor_frame(b, R), [[[2.0, -1.0, 3.0]]])
    jac = np.arange(9.0).reshape(1, 1, 3, 3)
    np.testing.assert_allclose(jacobian_to_sensor_frame(jac, R)[0, 0], R[0] @ jac[0, 0])
    assert to_sensor_frame(b, None) is b
