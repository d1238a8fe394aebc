"""Finite-magnet fields: closed forms against magpylib, the far field against the dipole, the solver's use."""

import numpy as np
import pytest
from scipy.special import ellipe, ellipkm1

from magloc.errors import InputError
from magloc.layout import Layout, parse_layout
from magloc.localize.fit.crlb import crlb
from magloc.localize.fit.dipole import dipole_field
from magloc.localize.fit.magnet_models import MagnetSpec, cel, cuboid_field_local, cylinder_field_local, magnet_field
from magloc.localize.fit.solver import levenberg_marquardt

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


@pytest.mark.parametrize(("model", "dims"), [("cylinder", (5e-3, 5e-3)), ("cuboid", (4e-3, 4e-3, 6e-3))])
def test_rotated_magnet_matches_magpylib_and_tends_to_the_dipole(model, dims):
    from scipy.spatial.transform import Rotation

    from magloc.localize.fit.sphere import tangent_basis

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
    spec = {"magnet_model": "cylinder", "magnet_dimensions": (5e-3, 5e-3)}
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
    from magloc.localize.fit.crlb import dipole_bias

    lay = Layout.grid(4, 5, 0.030, moment=0.1, noise=0.2e-6, magnet_model="cylinder", magnet_dimensions=(5e-3, 5e-3))
    near, far = np.array([0.0, 0.0, 0.012]), np.array([0.0, 0.0, 0.3])
    z = np.array([0.0, 0.0, 1.0])
    assert dipole_bias(lay, near, z) > 5 * crlb(lay, near, z).position_rms
    assert dipole_bias(lay, far, z) < 0.05 * crlb(lay, far, z).position_rms  # far: negligible against the bound
    assert dipole_bias(Layout.grid(4, 5, 0.030), near, z) == 0.0


def test_cylinder_gradient_matches_finite_differences():
    """∂B/∂z in closed form (two current loops at the faces), and the ρ-derivatives it implies (curl- and
    divergence-free outside), against central differences: on the axis, near it, by the rim and far."""
    a, b, J = 2.5e-3, 2e-3, 1.3
    rho = np.array([0.0, 1e-9, 1e-8, 1e-7, 1e-4, 2.6e-3, 3e-3, 0.01, 0.02, 0.05])
    z = np.array([0.01, 0.008, 0.008, 0.008, -0.006, 0.0025, 0.0, 0.004, -0.01, 0.03])
    b_rho, b_z, dzz, drz, phi = cylinder_field_local(rho, z, a, b, J, gradient=True)
    np.testing.assert_array_equal(np.stack([b_rho, b_z]), np.stack(cylinder_field_local(rho, z, a, b, J)))
    h = 1e-7
    up, dn = cylinder_field_local(rho, z + h, a, b, J), cylinder_field_local(rho, z - h, a, b, J)
    scale = np.hypot(dzz, drz)  # the gradient's size at each point
    np.testing.assert_allclose((up[1] - dn[1]) / (2 * h), dzz, rtol=0, atol=1e-6 * scale.max())
    assert np.all(np.abs((up[1] - dn[1]) / (2 * h) - dzz) < 1e-6 * scale)
    assert np.all(np.abs((up[0] - dn[0]) / (2 * h) - drz) < 1e-6 * scale)
    off = rho > 1e-6  # the ρ-derivatives by differences need ρ ± h ≥ 0
    out, inn = cylinder_field_local(rho + h, z, a, b, J), cylinder_field_local(rho - h, z, a, b, J)
    assert np.all(np.abs((out[1] - inn[1]) / (2 * h) - drz)[off] < 1e-6 * scale[off])  # ∂Bz/∂ρ = ∂Bρ/∂z
    d_rho = (out[0] - inn[0]) / (2 * h)
    assert np.all(np.abs(d_rho - (-dzz - phi))[off] < 1e-6 * scale[off])  # ∂Bρ/∂ρ = −∂Bz/∂z − Bρ/ρ
    # on (and within 1e-6 radii of) the axis Bρ/ρ is its limit −½ ∂Bz/∂z; just outside, the ratio agrees
    assert phi[0] == -0.5 * dzz[0] and phi[1] == -0.5 * dzz[1]
    np.testing.assert_allclose(b_rho[2:4] / rho[2:4], phi[1], rtol=1e-6)


def test_cuboid_gradient_matches_finite_differences():
    rng = np.random.default_rng(6)
    sides, J = (3e-3, 4e-3, 5e-3), 1.2
    pts = _outside(rng.uniform(-0.02, 0.02, (400, 3)), np.array(sides) / 2)
    pts = np.vstack([pts, [[0, 0, 0.01], [-0.02, 0.0, 0.0], [0.0, -0.015, -0.001], [0.0015, 0.002, 0.004]]])
    B, G = cuboid_field_local(pts, sides, J, gradient=True)
    np.testing.assert_array_equal(B, cuboid_field_local(pts, sides, J))
    h = 1e-7
    fd = np.stack(
        [
            (cuboid_field_local(pts + h * e, sides, J) - cuboid_field_local(pts - h * e, sides, J)) / (2 * h)
            for e in np.eye(3)
        ],
        axis=-1,
    )
    scale = np.linalg.norm(G, axis=(1, 2))
    assert np.all(np.abs(fd - G).max(axis=(1, 2)) < 1e-6 * scale)
    np.testing.assert_allclose(G, np.swapaxes(G, 1, 2), atol=1e-9 * scale.max())  # curl-free
    np.testing.assert_allclose(np.einsum("pii->p", G), 0.0, atol=1e-9 * scale.max())  # divergence-free


@pytest.mark.parametrize(("model", "dims"), [("cylinder", (5e-3, 5e-3)), ("cuboid", (4e-3, 3e-3, 6e-3))])
def test_pose_jacobian_matches_finite_differences(model, dims):
    """The solver's exact columns (position, the two tangent angles, moment) against differences of the field."""
    from magloc.localize.fit.magnet_models import magnet_jacobian, pose_jacobian
    from magloc.localize.fit.sphere import exp_axis, tangent_basis

    rng = np.random.default_rng(7)
    spec = MagnetSpec(moment=0.05, model=model, dimensions=dims)
    F = 6
    p = np.column_stack([rng.uniform(-0.02, 0.02, (F, 2)), rng.uniform(0.012, 0.03, F)])
    u = rng.normal(size=(F, 3))
    # frame 0 near straight down; tangent-basis switch points are avoided (a cuboid's roll jumps there)
    u[0] = [0.01, 0.02, -1.0]
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    m = rng.uniform(0.04, 0.06, F)
    sensors = np.column_stack([rng.uniform(-0.04, 0.04, (25, 2)), np.zeros(25)])
    sensors[0] = p[0] + 0.012 * u[0]  # exactly on the axis of frame 0
    B, cols = pose_jacobian(spec, sensors, p, u, m, fit_moment=True)
    np.testing.assert_allclose(B, magnet_field(spec, sensors, p, u, m), rtol=1e-12, atol=1e-13 * np.abs(B).max())
    field = lambda pp, uu, mm: magnet_field(spec, sensors, pp, uu, mm)  # noqa: E731
    h, eps = 1e-7, 1e-6
    fd = [(field(p + h * e, u, m) - field(p - h * e, u, m)) / (2 * h) for e in np.eye(3)]
    basis = tangent_basis(u)
    for k in range(2):
        t = np.zeros((F, 2))
        t[:, k] = eps
        fd.append((field(p, exp_axis(u, t, basis), m) - field(p, exp_axis(u, -t, basis), m)) / (2 * eps))
    fd.append(field(p, u, m) / m[:, None, None])
    fd = np.stack(fd, axis=-1)
    scale = np.abs(fd).max(axis=(1, 2), keepdims=True)  # per frame and column
    assert np.all(np.abs(cols - fd) < 1e-6 * scale)
    # the 3×3 form the calibration uses carries the same tangent derivatives
    Bj, dp, du, dm = magnet_jacobian(spec, sensors, p, u, m)
    for k, e in enumerate(basis):
        np.testing.assert_allclose(np.einsum("fsij,fj->fsi", du, e), cols[..., 3 + k], atol=1e-12 * scale.max())
    np.testing.assert_array_equal(dp, cols[..., :3])


@pytest.mark.parametrize(("model", "dims"), [("cylinder", (5e-3, 5e-3)), ("cuboid", (4e-3, 4e-3, 5e-3))])
def test_many_frames_go_in_chunks_with_the_same_result(model, dims):
    """Frames × sensors beyond one pass (8192) are computed chunk by chunk: the same numbers, any leading shape."""
    from magloc.localize.fit.magnet_models import pose_jacobian

    rng = np.random.default_rng(8)
    spec = MagnetSpec(moment=0.05, model=model, dimensions=dims)
    sensors = np.column_stack([rng.uniform(-0.04, 0.04, (20, 2)), np.zeros(20)])
    p = np.column_stack([rng.uniform(-0.02, 0.02, (600, 2)), rng.uniform(0.012, 0.03, 600)])
    u = rng.normal(size=(600, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    m = rng.uniform(0.04, 0.06, 600)
    B, cols = pose_jacobian(spec, sensors, p, u, m, fit_moment=True)  # 12,000 points: two passes
    halves = [
        pose_jacobian(spec, sensors, p[sl], u[sl], m[sl], fit_moment=True) for sl in (slice(0, 300), slice(300, None))
    ]
    # (equal to rounding: cel's rounds follow the smallest kc of each pass)
    np.testing.assert_allclose(B, np.concatenate([h[0] for h in halves]), rtol=1e-13, atol=0)
    np.testing.assert_allclose(
        cols, np.concatenate([h[1] for h in halves]), rtol=1e-13, atol=1e-13 * np.abs(cols).max()
    )
    field = magnet_field(spec, sensors, p.reshape(20, 30, 3), u.reshape(20, 30, 3))  # the spec's moment
    assert field.shape == (20, 30, 20, 3)
    np.testing.assert_allclose(
        field.reshape(600, 20, 3)[:300], magnet_field(spec, sensors, p[:300], u[:300]), rtol=1e-13
    )
