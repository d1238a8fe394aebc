"""Finite-magnet fields: closed forms against magpylib, the far field against the dipole, the solver's use."""

import numpy as np
import pytest
from scipy.special import ellipe, ellipkm1

from magloc.errors import InputError
from magloc.layout import Layout, parse_layout
from magloc.localize.crlb import crlb
from magloc.localize.fields import MagnetSpec, cel, cuboid_field_local, cylinder_field_local, magnet_field
from magloc.localize.model import dipole_field
from magloc.localize.solver import levenberg_marquardt

magpy = pytest.importorskip("magpylib")


def _outside(pts, half):
    return pts[~(np.abs(pts) < np.asarray(half) * 1.05).all(axis=1)]


def test_cel_matches_complete_elliptic_integrals():
    kc = np.array([1e-6, 0.1, 0.5, 0.9, 1.0])
    m = 1 - kc**2
    np.testing.assert_allclose(cel(kc, 1.0, 1.0, 1.0), ellipkm1(kc**2), rtol=1e-12)  # K(m), m = 1 − kc²
    np.testing.assert_allclose(cel(kc, 1.0, 1.0, kc**2), ellipe(m), rtol=1e-12)


def test_cylinder_matches_magpylib():
    rng = np.random.default_rng(1)
    d, L, J = 5e-3, 4e-3, 1.3
    pts = _outside(rng.uniform(-0.03, 0.03, (3000, 3)), (d / 2, d / 2, L / 2))
    pts = np.vstack([pts, [[0, 0, 0.01], [0.0025, 0, 0.004], [0.02, 0.0, 0.0]]])  # on axis, above the rim, mid-plane
    ref = magpy.magnet.Cylinder(polarization=(0, 0, J), dimension=(d, L)).getB(pts)
    rho = np.hypot(pts[:, 0], pts[:, 1])
    b_rho, b_z = cylinder_field_local(rho, pts[:, 2], d / 2, L / 2, J)
    safe = np.where(rho > 0, rho, 1.0)
    B = np.column_stack([b_rho * pts[:, 0] / safe, b_rho * pts[:, 1] / safe, b_z])
    err = np.linalg.norm(B - ref, axis=1) / np.linalg.norm(ref, axis=1)
    assert err.max() < 1e-6


def test_cuboid_matches_magpylib():
    rng = np.random.default_rng(2)
    sides, J = (3e-3, 4e-3, 5e-3), 1.2
    pts = _outside(rng.uniform(-0.03, 0.03, (3000, 3)), np.array(sides) / 2)
    pts = np.vstack([pts, [[0, 0, 0.01], [-0.02, -0.0, 0.0], [0.0, -0.015, -0.001]]])  # negative offsets too
    ref = magpy.magnet.Cuboid(polarization=(0, 0, J), dimension=sides).getB(pts)
    err = np.linalg.norm(cuboid_field_local(pts, sides, J) - ref, axis=1) / np.linalg.norm(ref, axis=1)
    assert err.max() < 1e-6


@pytest.mark.parametrize("model,dims", [("cylinder", (5e-3, 5e-3)), ("cuboid", (4e-3, 4e-3, 6e-3))])
def test_rotated_magnet_matches_magpylib_and_tends_to_the_dipole(model, dims):
    from scipy.spatial.transform import Rotation

    from magloc.localize.pose import tangent_basis

    rng = np.random.default_rng(3)
    spec = MagnetSpec(moment=0.05, model=model, dimensions=dims)
    p = np.array([0.003, -0.002, 0.02])
    u = np.array([0.3, -0.5, 0.81])
    u /= np.linalg.norm(u)
    sensors = np.column_stack([rng.uniform(-0.05, 0.05, (50, 2)), np.zeros(50)])
    B = magnet_field(spec, sensors, p[None], u[None])[0]
    e1, e2 = tangent_basis(u)
    rot = Rotation.from_matrix(np.column_stack([e1, e2, u]))
    cls = magpy.magnet.Cylinder if model == "cylinder" else magpy.magnet.Cuboid
    ref = cls(polarization=(0, 0, spec.polarization), dimension=dims, position=p, orientation=rot).getB(sensors)
    assert np.max(np.linalg.norm(B - ref, axis=1) / np.linalg.norm(ref, axis=1)) < 1e-6
    far = np.array([[0.0, 0.0, 0.5], [0.4, 0.3, 0.0]])  # 100 magnet lengths: the dipole to ~1e-4
    Bf = magnet_field(spec, far, np.zeros((1, 3)), u[None])[0]
    Bd = dipole_field(far, np.zeros((1, 3)), u[None], spec.moment)[0]
    np.testing.assert_allclose(Bf, Bd, rtol=1e-3, atol=1e-3 * np.abs(Bd).max())


def test_layout_model_and_dimensions_parse_and_refuse():
    base = {"units": "mm", "sensor": [{"id": 0, "position": [0, 0, 0]}]}
    lay = parse_layout({**base, "magnet": {"moment": 0.01, "model": "cylinder", "diameter": 5, "length": 4}})
    assert lay.magnet == MagnetSpec(0.01, "cylinder", (5e-3, 4e-3))
    lay = parse_layout({**base, "magnet": {"remanence": 1.3, "model": "cuboid", "dimensions": [5, 5, 5]}})
    assert lay.magnet.model == "cuboid" and lay.moment == pytest.approx(1.3 * 125e-9 / (4e-7 * np.pi))
    with pytest.raises(InputError, match="positive lengths.*zero side"):
        parse_layout({**base, "magnet": {"moment": 0.01, "model": "cuboid", "dimensions": [5, 0, 5]}})
    with pytest.raises(InputError, match="magnet.model"):
        parse_layout({**base, "magnet": {"moment": 0.01, "model": "sphere"}})
    with pytest.raises(InputError, match="dimensions"):
        parse_layout({**base, "magnet": {"moment": 0.01, "model": "cylinder"}})
    with pytest.raises(InputError, match="positive lengths"):
        MagnetSpec(0.01, "cuboid", (1e-3, 0.0, 1e-3))


def test_solver_fits_the_exact_cylinder_where_the_dipole_is_biased():
    """Noise-free close-range data from the exact cylinder: the cylinder model recovers it, the dipole does not."""
    spec = dict(magnet_model="cylinder", magnet_dimensions=(5e-3, 5e-3))
    cyl = Layout.grid(4, 5, 0.030, moment=0.1, noise=0.2e-6, **spec)
    dip = Layout.grid(4, 5, 0.030, moment=0.1, noise=0.2e-6)
    rng = np.random.default_rng(5)
    F = 20
    pos = np.column_stack([rng.uniform(-0.03, 0.03, (F, 2)), rng.uniform(0.012, 0.025, F)])
    ax = rng.normal(size=(F, 3))
    ax /= np.linalg.norm(ax, axis=1, keepdims=True)
    field = magnet_field(cyl.magnet, cyl.positions, pos, ax)
    start = pos + 1e-3
    good = levenberg_marquardt(cyl, field, start, ax, xtol=1e-6)
    bad = levenberg_marquardt(dip, field, start, ax, xtol=1e-6)
    assert good.converged.all()
    assert np.linalg.norm(good.position - pos, axis=1).max() < 1e-6
    # the dipole's bias is tens of µm here, ten times its bound and more
    bias = np.linalg.norm(bad.position - pos, axis=1)
    assert np.median(bias) > 2e-5 and np.median(bias / crlb(dip, pos, ax).position_rms) > 10
    # the covariance takes the exact derivatives: equal to the bound computed from them
    b = crlb(cyl, good.position, good.axis)
    np.testing.assert_allclose(good.sigma_position, b.position_rms, rtol=1e-4)


def test_dipole_bias_exceeds_the_bound_near_and_not_far():
    from magloc.localize.crlb import dipole_bias

    lay = Layout.grid(4, 5, 0.030, moment=0.1, noise=0.2e-6, magnet_model="cylinder", magnet_dimensions=(5e-3, 5e-3))
    near, far = np.array([0.0, 0.0, 0.012]), np.array([0.0, 0.0, 0.3])
    z = np.array([0.0, 0.0, 1.0])
    assert dipole_bias(lay, near, z) > 5 * crlb(lay, near, z).position_rms
    assert dipole_bias(lay, far, z) < 0.05 * crlb(lay, far, z).position_rms  # far: negligible against the bound
    assert dipole_bias(Layout.grid(4, 5, 0.030), near, z) == 0.0
