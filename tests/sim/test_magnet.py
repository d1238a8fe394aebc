"""Simulator fields against magpylib: the dipole exactly, the cylinder converging to it."""

import numpy as np
import pytest

magpy = pytest.importorskip("magpylib")

from magloc.layout import Layout  # noqa: E402
from magloc.sim import Cylinder, ErrorSizes, PointDipole, SensorErrors, paths, sensor_fields, static  # noqa: E402


def _poses(n, rng):
    pos = rng.uniform(-0.05, 0.05, (n, 3)) + [0, 0, 0.06]
    return pos, paths.random_axes(n, rng)


def test_dipole_matches_magpylib_dipole():
    rng = np.random.default_rng(0)
    sensors = rng.uniform(-0.1, 0.1, (7, 3))
    pos, ax = _poses(5, rng)
    m = 6.5e-3
    got = PointDipole(m).field(sensors, pos, ax)
    for k in range(5):
        want = magpy.misc.Dipole(moment=ax[k] * m, position=pos[k]).getB(sensors)
        # magpylib uses the 2019 SI μ0 (1 + 5.5e-10 relative)
        np.testing.assert_allclose(got[k], want, rtol=1e-9, atol=1e-18)


def test_cylinder_matches_magpylib_cylinder_in_any_orientation():
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(1)
    sensors = rng.uniform(-0.1, 0.1, (6, 3))
    pos, ax = _poses(4, rng)
    cyl = Cylinder(2e-3, 3e-3, 1.3)
    got = cyl.field(sensors, pos, ax)
    for k in range(4):
        rot, _ = Rotation.align_vectors([ax[k]], [[0, 0, 1]])
        want = magpy.magnet.Cylinder(
            polarization=(0, 0, 1.3), dimension=(2e-3, 3e-3), position=pos[k], orientation=rot
        ).getB(sensors)
        np.testing.assert_allclose(got[k], want, rtol=1e-9, atol=1e-15)


def test_cylinder_axis_antiparallel_to_z():
    cyl = Cylinder(2e-3, 2e-3, 1.3)
    s = np.array([[0.0, 0.0, 0.03]])
    up = cyl.field(s, np.zeros((1, 3)), np.array([[0, 0, 1.0]]))
    down = cyl.field(s, np.zeros((1, 3)), np.array([[0, 0, -1.0]]))
    np.testing.assert_allclose(down, -up, rtol=1e-9, atol=1e-18)


def test_cylinder_converges_to_dipole_far_away():
    cyl = Cylinder(2e-3, 2e-3, 1.3)
    dip = PointDipole(cyl.moment)
    ax = np.array([[0.6, 0.0, 0.8]])
    errs = []
    for r in (0.005, 0.01, 0.02, 0.04, 0.08):
        s = r * np.array([[1.0, 0.0, 0.0], [0.0, 0.6, 0.8], [0.0, 0.0, 1.0]])
        bc, bd = cyl.field(s, np.zeros((1, 3)), ax), dip.field(s, np.zeros((1, 3)), ax)
        errs.append(np.abs(bc - bd).max() / np.abs(bd).max())
    assert all(b < a for a, b in zip(errs, errs[1:], strict=False))
    # leading correction is quadrupole-free for a cylinder: relative error ∝ (size/r)², so ×1/4 per doubling
    assert errs[-1] < 1e-4
    assert errs[-2] / errs[-1] == pytest.approx(4.0, rel=0.1)


def test_sensor_fields_applies_rotation_gain_offset_and_earth():
    layout = Layout.grid(2, 2, 0.02)
    rng = np.random.default_rng(2)
    rot = SensorErrors.random(4, rng, ErrorSizes(misalignment_deg=5.0)).rotation
    lay_r = layout.replace(rotations=rot)
    path = static([0.003, -0.002, 0.03], (0.0, 0.6, 0.8), n=3)
    earth = np.array([1e-6, 2e-6, -40e-6])
    plain = sensor_fields(layout, path, earth=earth)
    got = sensor_fields(lay_r, path, earth=earth)
    np.testing.assert_allclose(got, np.einsum("sij,tsj->tsi", rot, plain), rtol=1e-12, atol=1e-20)
    err = SensorErrors.random(4, rng, ErrorSizes(offset_ut=1.0, gain=0.01, position_mm=0.1))
    got = sensor_fields(layout, path, errors=err)
    moved = layout.replace(positions=layout.positions + err.position)
    np.testing.assert_allclose(got, sensor_fields(moved, path) * err.gain + err.offset, rtol=1e-12)


def test_both_error_models_draw_the_stated_mounting_angle():
    """--tilt is the RMS of each sensor's mounting rotation angle in the plain and the tracked set-up
    alike (the plain one drew it per rotation-vector component, √3 larger)."""
    from magloc.localize.calibration.reference import matrix_rotvec
    from magloc.sim.tracked import SetupErrors

    sizes = ErrorSizes(misalignment_deg=2.0)
    plain = SensorErrors.random(4000, np.random.default_rng(1), sizes).rotation
    tracked = SetupErrors.random(4000, np.random.default_rng(2), sizes).matrix
    for rot in (plain, tracked):
        angle = np.degrees(np.linalg.norm(matrix_rotvec(rot), axis=-1))
        assert np.sqrt(np.mean(angle**2)) == pytest.approx(2.0, rel=0.04)
