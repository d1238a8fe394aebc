"""Exact fields of finite magnets (axially magnetized cylinder, cuboid) and the per-magnet spec.

SI units: positions in m, fields in T, moments in A·m², polarization ``J = μ0 M`` in T. Every function
is vectorized over leading ``...`` axes. Fields are valid *outside* the magnet (where sensors sit).

Cylinder (radius ``a``, half-length ``b``, polarization ``J`` along its axis), at axial coordinate
``z`` and radial distance ``ρ`` from the axis, in the closed form of Derby & Olbert (Am. J. Phys. 78,
2010) with Bulirsch's generalized complete elliptic integral ``cel(kc, p, c, s)``::

    z± = z ± b,   α± = a / sqrt(z±² + (ρ + a)²),   β± = z± / sqrt(z±² + (ρ + a)²),   γ = (a − ρ) / (a + ρ)
    kc± = sqrt((z±² + (a − ρ)²) / (z±² + (a + ρ)²))
    Bρ = J/π · [α+ cel(kc+, 1, 1, −1) − α− cel(kc−, 1, 1, −1)]
    Bz = J/π · a/(a + ρ) · [β+ cel(kc+, γ², 1, γ) − β− cel(kc−, γ², 1, γ)]

Cuboid (side lengths ``(A, B, C)`` along its own x, y, z; polarization ``J`` along z): the field of
the two charged faces ``z = ±C/2`` (surface charge ``±J/μ0``), each a rectangle with the closed-form
potential gradient of Akoun & Yonnet (IEEE Trans. Magn. 20, 1984)::

    B = J/(4π) Σ_faces ±1 Σ_corners (−1)^(i+j) (−ln(v + R), −ln(u + R), atan(u v / (w R)))

with ``u, v, w`` the offsets from a face corner and ``R = sqrt(u² + v² + w²)``. A cuboid's field is not
symmetric about its axis; its own x axis is fixed by :func:`magloc.localize.fit.sphere.tangent_basis` of the
axis (5-DOF tracking cannot see the roll), so use a square cross-section when tracking a cuboid.

Derivatives (:func:`pose_jacobian`) are exact and analytic too. The cylinder's ``∂B/∂z`` is the field of
two current loops at its end faces (a cylinder is a stack of loops), in elliptic integrals of the same
modulus, so one AGM run gives the field and its gradient (:func:`cylinder_field_local`); the cuboid's
gradient is the derivative of the corner terms. A solve with either costs 1.2–2× a dipole solve
(``benchmarks/finite.py`` prints it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from magloc.errors import InputError

__all__ = [
    "MODELS",
    "MagnetSpec",
    "cel",
    "cuboid_field_local",
    "cylinder_field_local",
    "magnet_field",
    "magnet_jacobian",
    "magnet_volume",
    "pose_jacobian",
]

MU0 = 4e-7 * np.pi  # T·m/A; must match magloc.localize.fit.dipole.MU0
MODELS = ("dipole", "cylinder", "cuboid")
_N_DIMS = {"dipole": (0, 2, 3), "cylinder": (2,), "cuboid": (3,)}  # accepted dimension counts


@dataclass(frozen=True)
class MagnetSpec:
    """One magnet: its name, moment, field model and size.

    Attributes
    ----------
    moment : float
        A·m².
    model : str
        ``"dipole"`` (point dipole), ``"cylinder"`` (axially magnetized) or ``"cuboid"``.
    dimensions : tuple of float
        m. Cylinder: ``(diameter, length)``; cuboid: ``(x, y, z)`` sides, z along the magnetization;
        dipole: empty, or a size kept for information.
    name : str or None
    """

    moment: float
    model: str = "dipole"
    dimensions: tuple = ()
    name: str | None = None

    def __post_init__(self):
        if self.model not in MODELS:
            raise InputError(f"Input magnet model must be one of {list(MODELS)}; instead received {self.model!r}.")
        dims = tuple(float(d) for d in self.dimensions)
        if len(dims) not in _N_DIMS[self.model]:
            what = {"cylinder": "(diameter, length)", "cuboid": "(x, y, z) sides"}.get(self.model, "a size")
            raise InputError(f"Input {self.model} magnet dimensions must be {what}; instead received {dims!r}.")
        if not all(math.isfinite(d) and d > 0 for d in dims):
            raise InputError(
                f"Input {self.model} magnet dimensions must be positive lengths; instead received "
                f"{[d * 1e3 for d in dims]!r} mm."
            )
        if not (math.isfinite(self.moment) and self.moment > 0):
            raise InputError(f"Input magnet moment must be a positive number; instead received {self.moment!r}.")
        object.__setattr__(self, "dimensions", dims)

    @property
    def polarization(self) -> float:
        """``J = μ0 m / V`` in T (finite models only)."""
        return MU0 * self.moment / magnet_volume(self.model, self.dimensions)


def magnet_volume(model: str, dimensions) -> float:
    """Volume in m³ of a ``"cylinder"`` ``(diameter, length)`` or ``"cuboid"`` ``(x, y, z)``."""
    d = tuple(dimensions)
    if model == "cylinder":
        return math.pi * (d[0] / 2) ** 2 * d[1]
    if model == "cuboid":
        return d[0] * d[1] * d[2]
    raise InputError(f"Input magnet model {model!r} has no volume; give a cylinder or a cuboid.")


def cel(kc, p, c, s, iterations: int = 12):
    """Bulirsch's generalized complete elliptic integral, vectorized.

    ``cel(kc, p, c, s) = ∫₀^{π/2} (c cos²φ + s sin²φ) / ((cos²φ + p sin²φ) sqrt(cos²φ + kc² sin²φ)) dφ``.
    The AGM-like iteration converges quadratically; 12 rounds reach double precision for
    ``kc`` down to 1e-12 (a point on the magnet's rim edge).

    Parameters
    ----------
    kc, p : array_like (broadcast together; a ``p`` with extra leading axes is several integrals of
        the same ``kc`` at the cost of one AGM)
        ``kc ≠ 0``; ``p`` may be ≤ 0 (Cauchy principal value) except exactly where ``p = 0`` and ``c = s``.
    c, s : array_like
        Broadcast against ``kc`` and ``p``; they may carry extra leading axes (several integrals of
        the same ``kc, p``): the integral is linear in ``(c, s)``, so the AGM terms are computed once
        for all of them.
    """
    kc, p = np.asarray(kc, dtype=float), np.asarray(p, dtype=float)
    c, s = np.asarray(c, dtype=float), np.asarray(s, dtype=float)
    # the AGM terms k, em depend on kc alone: they keep its shape, the rest broadcasts
    k = np.abs(kc)
    pos = p > 0
    if pos.all():  # the usual case (p = 1, or p = γ² off the rim): skip the principal-value branch
        pp = np.sqrt(p)
        cc, ss = c, s / pp
    else:
        with np.errstate(divide="ignore", invalid="ignore"):
            pp_pos = np.sqrt(np.where(pos, p, 1.0))
            f = kc * kc
            q = 1.0 - f
            g = 1.0 - p
            f = f - p
            pp_neg = np.sqrt(np.where(pos, 1.0, f / g))
            pp = np.where(pos, pp_pos, pp_neg)
            cc_neg = (c - s) / g
            ss_neg = -q * (s - c * p) / (g * g * pp_neg) + cc_neg * pp_neg
        cc = np.where(pos, c, cc_neg)
        ss = np.where(pos, s / pp_pos, ss_neg)
    # Bulirsch's first round uses kc itself (with em = 1), each later one the AGM's next term 2·sqrt(kk)
    inv_pp = 1.0 / pp
    g = k * inv_pp
    cc, ss, pp, em, kk = cc + ss * inv_pp, 2.0 * (ss + cc * g), g + pp, k + 1.0, k
    for _ in range(1, _rounds(float(k.min()) if k.size else 1.0, iterations)):
        k = 2.0 * np.sqrt(kk)
        kk = k * em
        inv_pp = 1.0 / pp
        g = kk * inv_pp
        cc, ss = cc + ss * inv_pp, 2.0 * (ss + cc * g)
        pp = g + pp
        em = k + em
    return 0.5 * np.pi * (ss + cc * em) / (em * (em + pp))


def _rounds(k: float, iterations: int) -> int:
    """Rounds of :func:`cel` for its smallest ``|kc|`` (the slowest to converge): Bulirsch's stopping test,
    the AGM terms agree to sqrt(eps) so the next round is exact, run on that one number (the AGM terms
    depend on ``kc`` alone; for every larger ``kc`` the extra rounds change nothing)."""
    em, kk = 1.0 + k, k  # after the first round
    for n in range(1, iterations + 1):
        k = 2.0 * math.sqrt(kk)
        kk = k * em
        if abs(em - k) <= 1.5e-8 * em:
            return n + 1
        em = k + em
    return iterations + 1


def cylinder_field_local(rho, z, radius: float, half_length: float, polarization: float, *, gradient: bool = False):
    """Field of an axially magnetized cylinder in its own cylindrical coordinates, and its gradient.

    Parameters
    ----------
    rho, z : ndarray, shape (...)
        Distance from the axis and coordinate along it (m), from the magnet's centre.
    radius, half_length : float
        m.
    polarization : float
        ``J = μ0 M`` in T.
    gradient : bool
        Also return the derivatives along the axis (see below).

    Returns
    -------
    b_rho, b_z : ndarray, shape (...)
        T.
    dbz_dz, dbrho_dz, brho_over_rho : ndarray, shape (...), only with ``gradient``
        T/m. These three fix the whole gradient outside the magnet, where the field is curl- and
        divergence-free: ``∂Bz/∂ρ = ∂Bρ/∂z`` and ``∂Bρ/∂ρ = −∂Bz/∂z − Bρ/ρ`` (``Bρ/ρ`` tends to
        ``−½ ∂Bz/∂z`` on the axis, returned there).

    Notes
    -----
    The cylinder is a stack of current loops (surface current ``M`` per unit length), so ``∂B/∂z`` is
    the field of two loops of current ``M`` at the end faces, ``J/(2π) (ℓ(z + b) − ℓ(z − b))``, in the
    closed form of a loop with the same modulus ``kc`` as the faces' terms::

        ℓz = [4aρ A1 / D+ + 2a (a − ρ) E / D−] / sqrt(D+)
        ℓρ = ζ [2a E / D− − 4a A1 / D+] / sqrt(D+),    D± = ζ² + (a ± ρ)²

    with ``A1 = cel(kc, 1, 0, 1) = (K − E)/k²`` and ``E = cel(kc, 1, 1, kc²)``: written so, neither term
    cancels on the axis. ``A1`` comes from the same AGM run as the radial field's ``cel(kc, 1, 1, −1)``,
    so the gradient costs one more linear channel of that run, not more elliptic integrals.
    """
    a, b = float(radius), float(half_length)
    rho = np.asarray(rho, dtype=float)
    z = np.asarray(z, dtype=float)
    zeta = np.add.outer(np.array([-b, b]), z)  # both faces at once (half the Python overhead)
    z2 = zeta * zeta
    d_plus = z2 + (rho + a) ** 2
    d_minus = z2 + (a - rho) ** 2
    inv_sqrt = 1.0 / np.sqrt(d_plus)  # the α of the formula divided by a
    kc = np.sqrt(d_minus) * inv_sqrt
    gamma = (a - rho) / (a + rho)
    # one cel call for every integral: p = 1 (the radial field, and A1 for the gradient) and p = γ²
    # (the axial field), as channels (c, s) over (p, faces, ...)
    p = np.empty((2, 1) + rho.shape)
    p[0] = 1.0
    p[1] = gamma * gamma
    s = np.empty((1 + gradient, 2, 1) + rho.shape)
    s[0, 0], s[0, 1] = -1.0, gamma
    if gradient:
        s[1] = 1.0
    c = _CHANNELS_C[: 1 + gradient].reshape((1 + gradient, 1, 1) + (1,) * rho.ndim)
    out = cel(kc, p, c, s)
    c_rho, c_z = out[0, 0], out[0, 1]
    scale = polarization / np.pi
    t_rho = inv_sqrt * c_rho
    t_z = zeta * inv_sqrt * c_z
    b_rho = scale * a * (t_rho[1] - t_rho[0])
    b_z = scale * a / (a + rho) * (t_z[1] - t_z[0])
    if not gradient:
        return b_rho, b_z
    a1 = out[1, 0]
    e = c_rho + (1.0 + kc * kc) * a1  # E = cel(kc, 1, 1, kc²) = cel(kc, 1, 1, −1) + (1 + kc²) A1
    a1_term = 4.0 * a * a1 / d_plus
    e_term = 2.0 * a * e / d_minus  # d_minus > 0 off the rim's edge circle
    l_z = inv_sqrt * (rho * a1_term + (a - rho) * e_term)
    l_rho = zeta * inv_sqrt * (e_term - a1_term)
    half = 0.5 * scale  # J / (2π)
    dbz_dz = half * (l_z[1] - l_z[0])
    dbrho_dz = half * (l_rho[1] - l_rho[0])
    # near the axis Bρ/ρ is a ratio of two vanishing numbers: take its limit there
    if rho.size and rho.min() > 1e-6 * a:
        brho_over_rho = b_rho / rho
    else:
        off = rho > 1e-6 * a
        brho_over_rho = np.where(off, b_rho / np.where(off, rho, 1.0), -0.5 * dbz_dz)
    return b_rho, b_z, dbz_dz, dbrho_dz, brho_over_rho


_CHANNELS_C = np.array([1.0, 0.0])  # c of cel's (c, s) channels: the fields' integrals, then A1 = cel(kc, 1, 0, 1)


def _corner_terms(u, v, w, gradient):
    """The corner antiderivative ``(−ln(v+R), −ln(u+R), atan(uv/(wR)))`` of charged rectangle corners.

    ``u, v, w`` broadcast over the corners. With ``gradient`` also ``(∂T1/∂u, ∂T1/∂v, ∂T1/∂w,
    ∂T2/∂v, ∂T2/∂w)``: the rest of the gradient of the corner *sum* follows from its symmetry and zero
    trace (the terms of one corner are not symmetric; the asymmetric parts cancel over the corners).
    """
    uu, vv, ww = u * u, v * v, w * w
    R = np.sqrt(uu + vv + ww)
    with np.errstate(divide="ignore", invalid="ignore"):
        # v + R loses every digit for v < 0 far from the face: there use v + R = (u² + w²) / (R − v)
        v_r = np.where(v >= 0, v + R, (uu + ww) / (R - v))
        u_r = np.where(u >= 0, u + R, (vv + ww) / (R - u))
        terms = [-np.log(v_r), -np.log(u_r), np.arctan2(u * v, w * R)]
        if gradient:
            inv_r = 1.0 / R
            inv_vr = inv_r / v_r  # 1 / (R (v + R))
            inv_ur = inv_r / u_r
            terms += [-u * inv_vr, -inv_r, -w * inv_vr, -v * inv_ur, -w * inv_ur]
    return terms


def _cuboid_components(x, y, z, sides, polarization: float, gradient: bool):
    """Cuboid field ``(bx, by, bz)`` at local ``x, y, z`` (all of one shape (...)), and with ``gradient``
    the gradient's ``(xx, xy, xz, yy, yz, zz)``; T and T/m, each of shape (...)."""
    hx, hy, hz = (0.5 * float(s) for s in sides)
    shape = np.shape(x)
    lead = (1,) * len(shape)
    # the 8 corners on three leading axes: faces z0 = ±hz (charge ±), then x0 = ±hx, y0 = ±hy; the
    # integral over a face runs x' ∈ [−hx, hx]: the corner (i, j) counts with sign (−1)^(i+j)
    h = np.array([1.0, -1.0])
    u = x + hx * h.reshape((1, 2, 1) + lead)
    v = y + hy * h.reshape((1, 1, 2) + lead)
    w = z - hz * h.reshape((2, 1, 1) + lead)
    sign = (h[:, None, None] * h[None, :, None] * h[None, None, :]).ravel()
    sign *= polarization / (4.0 * np.pi)
    # each term is (2, 2, 2, ...): its signed sum over the corners is one matrix-vector product
    total = [(sign @ t.reshape(8, -1)).reshape(shape) for t in _corner_terms(u, v, w, gradient)]
    if not gradient:
        return total
    bx, by, bz, xx, xy, xz, yy, yz = total
    return bx, by, bz, xx, xy, xz, yy, yz, -(xx + yy)


def cuboid_field_local(r, sides, polarization: float, *, gradient: bool = False):
    """Field of a cuboid magnetized along its own z axis, in its own frame, and its gradient.

    Parameters
    ----------
    r : ndarray, shape (..., 3)
        Points relative to the cuboid's centre, its own axes, m.
    sides : sequence of 3 float
        Side lengths along x, y, z, m.
    polarization : float
        T.
    gradient : bool
        Also return ``∂B_i/∂r_j``.

    Returns
    -------
    ndarray, shape (..., 3)
        T.
    ndarray, shape (..., 3, 3), only with ``gradient``
        T/m, symmetric and traceless (outside the magnet).
    """
    r = np.asarray(r, dtype=float)
    c = _cuboid_components(r[..., 0], r[..., 1], r[..., 2], sides, polarization, gradient)
    B = np.stack(c[:3], axis=-1)
    if not gradient:
        return B
    xx, xy, xz, yy, yz, zz = c[3:]
    rows = [np.stack(row, axis=-1) for row in ((xx, xy, xz), (xy, yy, yz), (xz, yz, zz))]
    return B, np.stack(rows, axis=-2)


def _dot(a, b):
    return np.einsum("...i,...i->...", a, b)


def _cylinder_coordinates(r, u):
    """Axial coordinate ``z`` (...), distance ``ρ`` (...) and unit radial direction (..., 3) (zero on the
    axis) of offsets ``r`` (..., 3) from a magnet with unit axis ``u`` (broadcast)."""
    z = _dot(r, u)
    radial = r - z[..., None] * u
    rho = np.sqrt(_dot(radial, radial))
    with np.errstate(invalid="ignore", divide="ignore"):
        unit_rho = np.where(rho[..., None] > 0, radial / rho[..., None], 0.0)
    return z, rho, unit_rho


def magnet_field(spec: MagnetSpec, sensor_pos, magnet_pos, axis, moment=None):
    """Field ``(..., S, 3)`` T in the array frame of magnet ``spec`` at ``magnet_pos`` (..., 3) with unit ``axis``.

    ``moment`` (..., optional) overrides ``spec.moment`` (the field is proportional to it).
    """
    from magloc.localize.fit.dipole import dipole_field

    mom = spec.moment if moment is None else moment
    if spec.model == "dipole":
        return dipole_field(sensor_pos, magnet_pos, axis, mom)
    parts = _chunked(lambda p, u, m, _: magnet_field(spec, sensor_pos, p, u, m), sensor_pos, magnet_pos, axis, mom)
    if parts is not None:
        return parts[0]
    r, u, scale = _offsets(spec, sensor_pos, magnet_pos, axis, mom)
    if spec.model == "cylinder":
        uu = u[..., None, :]
        z, rho, unit_rho = _cylinder_coordinates(r, uu)
        b_rho, b_z = cylinder_field_local(rho, z, spec.dimensions[0] / 2, spec.dimensions[1] / 2, spec.polarization)
        return scale * (b_z[..., None] * uu + b_rho[..., None] * unit_rho)
    e1, e2, u = _cuboid_axes(u)
    c = _cuboid_components(_dot(r, e1), _dot(r, e2), _dot(r, u), spec.dimensions, spec.polarization, False)
    return scale * _to_array(c, e1, e2, u)


_CHUNK_POINTS = 8192  # frames × sensors per pass; beyond that the temporaries leave the cache (2-4× per point)


def _chunked(call, sensor_pos, magnet_pos, axis, moment, basis=None):
    """``call(magnet_pos, axis, moment, basis)`` on consecutive chunks of the frames (leading axes) when
    frames × sensors exceed :data:`_CHUNK_POINTS`: its arrays joined as a tuple; ``None`` when one pass will do."""
    p = np.asarray(magnet_pos, dtype=float)
    lead = p.shape[:-1]
    n = math.prod(lead)
    step = max(1, _CHUNK_POINTS // max(1, len(sensor_pos)))
    if n <= step:
        return None
    flat = [p.reshape(n, 3), np.broadcast_to(axis, lead + (3,)).reshape(n, 3), np.broadcast_to(moment, lead).reshape(n)]
    e = None if basis is None else [np.reshape(b, (n, 3)) for b in basis]
    out = []
    for a in range(0, n, step):
        sl = slice(a, a + step)
        got = call(*(f[sl] for f in flat), None if e is None else (e[0][sl], e[1][sl]))
        out.append(got if isinstance(got, tuple) else (got,))
    return tuple(np.concatenate(parts).reshape(lead + parts[0].shape[1:]) for parts in zip(*out))


def _offsets(spec, sensor_pos, magnet_pos, axis, moment):
    """Sensor offsets ``r`` (..., S, 3) from the centre, the axis as an array and the moment scale (..., 1, 1)."""
    p = np.asarray(magnet_pos, dtype=float)
    r = np.asarray(sensor_pos, dtype=float) - p[..., None, :]
    scale = (np.asarray(moment, dtype=float) / spec.moment)[..., None, None]
    return r, np.asarray(axis, dtype=float), scale


def _cuboid_axes(u):
    """The cuboid's own x, y, z axes in the array frame, each (..., 1, 3): the tangent basis and ``u``."""
    from magloc.localize.fit.sphere import tangent_basis

    e1, e2 = tangent_basis(u)
    return e1[..., None, :], e2[..., None, :], u[..., None, :]


def _to_array(c, e1, e2, u):
    """Array-frame vectors (..., S, 3) from components ``c[0..2]`` (..., S) along ``e1, e2, u`` (..., 1, 3)."""
    return c[0][..., None] * e1 + c[1][..., None] * e2 + c[2][..., None] * u


def magnet_jacobian(spec: MagnetSpec, sensor_pos, magnet_pos, axis, moment):
    """Field and its exact derivatives like :func:`magloc.localize.fit.dipole.dipole_jacobian`, for any model.

    For a finite magnet ``dB_daxis`` is returned as ``d1 e1ᵀ + d2 e2ᵀ`` with ``d1, d2`` the derivatives
    along the tangent basis of :func:`magloc.localize.fit.sphere.tangent_basis` (see :func:`pose_jacobian`):
    its products with that basis are those, and the unit-norm direction has none.
    """
    from magloc.localize.fit.dipole import dipole_jacobian
    from magloc.localize.fit.sphere import tangent_basis

    if spec.model == "dipole":
        return dipole_jacobian(sensor_pos, magnet_pos, axis, moment)
    B, cols = pose_jacobian(spec, sensor_pos, magnet_pos, axis, moment, fit_moment=True)
    e1, e2 = tangent_basis(np.asarray(axis, dtype=float))
    du = cols[..., 3, None] * e1[..., None, None, :] + cols[..., 4, None] * e2[..., None, None, :]
    return B, cols[..., :3], du, cols[..., 5]


def pose_jacobian(spec: MagnetSpec, sensor_pos, magnet_pos, axis, moment, fit_moment: bool, basis=None):
    """Field ``(..., S, 3)`` T and its pose columns ``(..., S, 3, 5 or 6)`` for any model, all exact.

    The columns (the point dipole's: :func:`magloc.localize.fit.dipole.dipole_pose_jacobian`, same order):
    ``∂B/∂(x, y, z)`` of the magnet's position (T/m), ``∂B/∂(t1, t2)`` of the axis moving along the
    tangent basis ``e1, e2`` (T/rad), then ``∂B/∂m = B/m`` with ``fit_moment``.

    The position derivative is ``−∂B/∂r`` from the closed-form gradients. The axis derivative is the
    field's change as the magnet turns about its centre: by a small ``ω`` it is ``ω × B − (∂B/∂r)(ω × r)``.
    Moving ``u`` along ``e1`` turns the magnet by ``ω = u × e1 = e2``, along ``e2`` by ``−e1``; for the
    cuboid also by the roll ``κ u`` the tangent basis makes meanwhile (its own x axis is ``e1``; a
    cylinder does not see the roll). Everything is assembled from per-sensor scalars in the magnet's
    axes, never from 3×3 products (a batched cylinder solve costs about 1.3× a dipole solve,
    ``benchmarks/finite.py``). ``basis``: ``tangent_basis(axis)`` when the caller has it.
    """
    from magloc.localize.fit.sphere import tangent_basis

    parts = _chunked(
        lambda p, u, m, e: pose_jacobian(spec, sensor_pos, p, u, m, fit_moment, e),
        sensor_pos,
        magnet_pos,
        axis,
        moment,
        basis,
    )
    if parts is not None:
        return parts
    if spec.model == "dipole":
        from magloc.localize.fit.dipole import dipole_pose_jacobian

        return dipole_pose_jacobian(
            sensor_pos, magnet_pos, axis, moment, fit_moment, basis or tangent_basis(np.asarray(axis, float))
        )
    r, u, scale = _offsets(spec, sensor_pos, magnet_pos, axis, moment)
    n = 5 + int(fit_moment)
    cols = np.empty(r.shape + (n,))
    e1, e2 = tangent_basis(u) if basis is None else basis
    e1, e2 = e1[..., None, :], e2[..., None, :]
    if spec.model == "cylinder":
        B = _cylinder_columns(spec, r, u, e1, e2, cols)
    else:
        B = _cuboid_columns(spec, r, u, e1, e2, cols)
    B *= scale
    cols[..., :5] *= scale[..., None]
    if fit_moment:
        cols[..., 5] = B / np.asarray(moment, dtype=float)[..., None, None]
    return B, cols


def _cylinder_columns(spec, r, u, e1, e2, cols):
    """Unit-moment-scale field of a cylinder with tangent basis ``e1, e2`` (..., 1, 3); fills
    ``cols[..., :5]`` (see :func:`pose_jacobian`)."""
    uu = u[..., None, :]
    z, rho, unit_rho = _cylinder_coordinates(r, uu)
    a, b = spec.dimensions[0] / 2, spec.dimensions[1] / 2
    b_rho, b_z, dzz, drz, phi = cylinder_field_local(rho, z, a, b, spec.polarization, gradient=True)
    B = b_z[..., None] * uu + b_rho[..., None] * unit_rho
    # ∂B/∂r = φ I + p uᵀ + q ρ̂ᵀ with φ = Bρ/ρ, p = (Gzz − φ) u + Gρz ρ̂, q = Gρz u − (Gzz + 2φ) ρ̂
    p = (dzz - phi)[..., None] * uu + drz[..., None] * unit_rho
    q = drz[..., None] * uu - (dzz + 2.0 * phi)[..., None] * unit_rho
    dpos = cols[..., :3]
    np.multiply(p[..., :, None], -uu[..., None, :], out=dpos)
    dpos -= q[..., :, None] * unit_rho[..., None, :]
    for i in range(3):
        dpos[..., i, i] -= phi
    # turning by ω_k (ω_k × u = e_k, ω_k × ρ̂ = −c_k u with c_k = ρ̂·e_k), with Bρ = φρ:
    # ω_k × B − ∂B/∂r (ω_k × r) = (Bz − φ z) e_k + c_k [(ρ Gzz − Bρ − z Gρz) u + (ρ Gρz + z (Gzz + 2φ)) ρ̂]
    alpha = (b_z - phi * z)[..., None]
    tail = (rho * dzz - b_rho - z * drz)[..., None] * uu + (rho * drz + z * (dzz + 2.0 * phi))[..., None] * unit_rho
    for k, e in enumerate((e1, e2)):
        cols[..., 3 + k] = alpha * e + _dot(unit_rho, e)[..., None] * tail
    return B


def _cuboid_columns(spec, r, u, e1, e2, cols):
    """Unit-moment-scale field of a cuboid whose own x, y axes are ``e1, e2`` (..., 1, 3); fills
    ``cols[..., :5]`` (see :func:`pose_jacobian`)."""
    frame = np.concatenate([e1, e2, u[..., None, :]], axis=-2)  # (..., 3, 3), rows: the cuboid's axes
    local = r @ np.swapaxes(frame, -1, -2)  # offsets in the cuboid's axes
    lx, ly, lz = local[..., 0], local[..., 1], local[..., 2]
    bx, by, bz, xx, xy, xz, yy, yz, zz = _cuboid_components(lx, ly, lz, spec.dimensions, spec.polarization, True)
    # ∂B/∂r = frameᵀ g frame = Σ g_kl f_k f_lᵀ over the cuboid's axes f; g is symmetric and traceless
    f = [frame[..., k, :] for k in range(3)]
    sym = lambda i, j: f[i][..., :, None] * f[j][..., None, :] + f[j][..., :, None] * f[i][..., None, :]  # noqa: E731
    zz_q = f[2][..., :, None] * f[2][..., None, :]
    q = np.stack(
        [
            f[0][..., :, None] * f[0][..., None, :] - zz_q,
            f[1][..., :, None] * f[1][..., None, :] - zz_q,
            sym(0, 1),
            sym(0, 2),
            sym(1, 2),
        ],
        axis=-3,
    )
    g5 = np.stack([xx, yy, xy, xz, yz], axis=-1)  # (..., S, 5)
    cols[..., :3] = -(g5 @ q.reshape(q.shape[:-2] + (9,))).reshape(g5.shape[:-1] + (3, 3))
    # turning the cuboid (in its own axes): along e1 by ω = e_y + κ e_z, κ the roll of the tangent basis
    # (with h the array axis it is built from, e1 = (u × h)/|u × h| gives (de1/dt1)·e2 = −(h·u)/|u × h|);
    # along e2 by ω = −e_x. Each column is ω × b − g (ω × l).
    hu = np.einsum("...i,...i->...", u, _EYE3[np.argmin(np.abs(u), axis=-1)])
    kappa = (-hu / np.sqrt(1.0 - hu * hu))[..., None]
    # e_y × v = (v_z, 0, −v_x); e_z × v = (−v_y, v_x, 0); −e_x × v = (0, v_z, −v_y)
    t1 = (bz - (xx * lz - xz * lx), -(xy * lz - yz * lx), -bx - (xz * lz - zz * lx))
    roll = (-by - (xy * lx - xx * ly), bx - (yy * lx - xy * ly), -(yz * lx - xz * ly))
    t2 = (-(xy * lz - xz * ly), bz - (yy * lz - yz * ly), -by - (yz * lz - zz * ly))
    d = np.stack([t1[i] + kappa * roll[i] for i in range(3)] + list(t2), axis=-1)  # (..., S, 6)
    d = d.reshape(d.shape[:-1] + (2, 3)) @ frame[..., None, :, :]
    cols[..., 3:5] = np.swapaxes(d, -1, -2)
    return np.stack([bx, by, bz], axis=-1) @ frame


_EYE3 = np.eye(3)
