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
symmetric about its axis; its own x axis is fixed by :func:`magloc.localize.pose.tangent_basis` of the
axis (5-DOF tracking cannot see the roll), so use a square cross-section when tracking a cuboid.

Cost (``benchmarks/calibration.py`` prints it): one cylinder field evaluation is about 6× a dipole's,
a cuboid's about 8×. The solver keeps the dipole's analytic derivatives for the step (see
:func:`magnet_jacobian`), so a solve costs about the field ratio of one evaluation per iteration.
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
]

MU0 = 4e-7 * np.pi  # T·m/A; must match magloc.localize.model.MU0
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
    kc, p, c, s : array_like (broadcast together)
        ``kc ≠ 0``; ``p`` may be ≤ 0 (Cauchy principal value) except exactly where ``p = 0`` and ``c = s``.
    """
    kc, p, c, s = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (kc, p, c, s)))
    k = np.abs(kc)
    em = np.ones_like(k)
    pos = p > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        pp_pos = np.sqrt(np.where(pos, p, 1.0))
        ss_pos = s / pp_pos
        f = kc * kc
        q = 1.0 - f
        g = 1.0 - p
        f = f - p
        q = q * (s - c * p)
        pp_neg = np.sqrt(np.where(pos, 1.0, f / g))
        cc_neg = (c - s) / g
        ss_neg = -q / (g * g * pp_neg) + cc_neg * pp_neg
    pp = np.where(pos, pp_pos, pp_neg)
    cc = np.where(pos, c, cc_neg)
    ss = np.where(pos, ss_pos, ss_neg)
    # Bulirsch's first round uses kc itself, each later one the AGM's next term 2·sqrt(kk)
    kk, k_term = k, k
    for n in range(iterations + 1):
        if n:
            k = 2.0 * np.sqrt(kk)
            k_term = k * em
            kk = k_term
        f = cc
        cc = cc + ss / pp
        ss = 2.0 * (ss + f * k_term / pp)
        pp = k_term / pp + pp
        g = em
        em = k + em
        # Bulirsch's stopping test: the AGM terms agree to sqrt(eps), so the next round is exact
        if n and np.all(np.abs(g - k) <= 1.5e-8 * g):
            break
    return 0.5 * np.pi * (ss + cc * em) / (em * (em + pp))


def cylinder_field_local(rho, z, radius: float, half_length: float, polarization: float):
    """Field of an axially magnetized cylinder in its own cylindrical coordinates.

    Parameters
    ----------
    rho, z : ndarray, shape (...)
        Distance from the axis and coordinate along it (m), from the magnet's centre.
    radius, half_length : float
        m.
    polarization : float
        ``J = μ0 M`` in T.

    Returns
    -------
    b_rho, b_z : ndarray, shape (...)
        T.
    """
    a, b = float(radius), float(half_length)
    rho = np.asarray(rho, dtype=float)
    z = np.asarray(z, dtype=float)
    zp, zm = z + b, z - b
    ap2 = (rho + a) ** 2
    am2 = (a - rho) ** 2
    alpha_p = 1.0 / np.sqrt(zp * zp + ap2)  # the α of the formula divided by a
    alpha_m = 1.0 / np.sqrt(zm * zm + ap2)
    kc_p = np.sqrt((zp * zp + am2) / (zp * zp + ap2))
    kc_m = np.sqrt((zm * zm + am2) / (zm * zm + ap2))
    gamma = (a - rho) / (a + rho)
    g2 = gamma * gamma
    # both faces in one cel call each (half the Python overhead)
    kc2 = np.stack([kc_m, kc_p])
    c_rho = cel(kc2, 1.0, 1.0, -1.0)
    c_z = cel(kc2, g2, 1.0, gamma)
    scale = polarization / np.pi
    b_rho = scale * a * (alpha_p * c_rho[1] - alpha_m * c_rho[0])
    b_z = scale * a / (a + rho) * (zp * alpha_p * c_z[1] - zm * alpha_m * c_z[0])
    return b_rho, b_z


def _face_terms(u, v, w):
    """The corner antiderivative ``(−ln(v+R), −ln(u+R), atan(uv/(wR)))`` of one charged rectangle corner."""
    R = np.sqrt(u * u + v * v + w * w)
    with np.errstate(divide="ignore", invalid="ignore"):
        # v + R loses every digit for v < 0 far from the face: use (v + R)(R − v) = u² + w²
        lv = np.where(v >= 0, np.log(v + R), np.log(u * u + w * w) - np.log(R - v))
        lu = np.where(u >= 0, np.log(u + R), np.log(v * v + w * w) - np.log(R - u))
        at = np.arctan2(u * v, w * R)
    return -lv, -lu, at


def cuboid_field_local(r, sides, polarization: float):
    """Field of a cuboid magnetized along its own z axis, in its own frame.

    Parameters
    ----------
    r : ndarray, shape (..., 3)
        Points relative to the cuboid's centre, its own axes, m.
    sides : sequence of 3 float
        Side lengths along x, y, z, m.
    polarization : float
        T.

    Returns
    -------
    ndarray, shape (..., 3)
        T.
    """
    r = np.asarray(r, dtype=float)
    hx, hy, hz = (0.5 * float(s) for s in sides)
    x, y, z = r[..., 0], r[..., 1], r[..., 2]
    B = np.zeros(r.shape)
    for face_sign, z0 in ((1.0, hz), (-1.0, -hz)):
        w = z - z0
        for i, x0 in enumerate((hx, -hx)):
            for j, y0 in enumerate((hy, -hy)):
                # the integral over the face runs x' ∈ [−hx, hx]: upper limit u = x + hx ... sign (−1)^(i+j)
                sign = face_sign * (1.0 if (i + j) % 2 == 0 else -1.0)
                tx, ty, tz = _face_terms(x + x0, y + y0, w)
                B[..., 0] += sign * tx
                B[..., 1] += sign * ty
                B[..., 2] += sign * tz
    return B * (polarization / (4.0 * np.pi))


def magnet_field(spec: MagnetSpec, sensor_pos, magnet_pos, axis, moment=None):
    """Field ``(..., S, 3)`` T in the array frame of magnet ``spec`` at ``magnet_pos`` (..., 3) with unit ``axis``.

    ``moment`` (..., optional) overrides ``spec.moment`` (the field is proportional to it).
    """
    from magloc.localize.model import dipole_field

    mom = spec.moment if moment is None else moment
    if spec.model == "dipole":
        return dipole_field(sensor_pos, magnet_pos, axis, mom)
    s = np.asarray(sensor_pos, dtype=float)
    p = np.asarray(magnet_pos, dtype=float)
    u = np.asarray(axis, dtype=float)
    r = s - p[..., None, :]  # (..., S, 3)
    scale = (np.asarray(mom, dtype=float) / spec.moment)[..., None, None]
    J = spec.polarization
    if spec.model == "cylinder":
        uu = u[..., None, :]
        z = np.einsum("...i,...i->...", r, uu)
        radial = r - z[..., None] * uu
        rho = np.sqrt(np.einsum("...i,...i->...", radial, radial))
        b_rho, b_z = cylinder_field_local(rho, z, spec.dimensions[0] / 2, spec.dimensions[1] / 2, J)
        with np.errstate(invalid="ignore", divide="ignore"):
            unit_rho = np.where(rho[..., None] > 0, radial / rho[..., None], 0.0)
        return scale * (b_z[..., None] * uu + b_rho[..., None] * unit_rho)
    from magloc.localize.pose import tangent_basis

    e1, e2 = tangent_basis(u)
    frame = np.stack([e1, e2, u], axis=-2)  # (..., 3, 3) rows = cuboid axes in the array frame
    local = np.einsum("...ij,...sj->...si", frame, r)
    b = cuboid_field_local(local, spec.dimensions, J)
    return scale * np.einsum("...ji,...sj->...si", frame, b)


def magnet_jacobian(spec: MagnetSpec, sensor_pos, magnet_pos, axis, moment, *, exact: bool = False):
    """Field and derivatives like :func:`magloc.localize.model.dipole_jacobian`, for any model.

    For ``spec.model == "dipole"`` this is the dipole's analytic Jacobian. For a finite magnet the
    field and ``∂B/∂m = B/m`` are exact; the position and axis derivatives are the dipole's
    (``exact=False``: the solver's step, cheap, and the residual it drives to its minimum is exact, so
    the fit converges to the exact model's solution; the derivatives differ by the multipole
    correction, a few % at two magnet lengths) or central differences of the exact field
    (``exact=True``: for bounds and the final covariance; 5 more field evaluations).
    """
    from magloc.localize.model import dipole_jacobian

    B_dip, dp, du, dm = dipole_jacobian(sensor_pos, magnet_pos, axis, moment)
    if spec.model == "dipole":
        return B_dip, dp, du, dm
    moment = np.asarray(moment, dtype=float)
    B = magnet_field(spec, sensor_pos, magnet_pos, axis, moment)
    dm = B / moment[..., None, None]
    if not exact:
        # the dipole's derivatives, scaled per sensor by the exact-to-dipole field ratio: the multipole
        # correction changes the field's size more than its direction, and the scaled step converges faster
        with np.errstate(invalid="ignore", divide="ignore"):
            ratio = np.sqrt(np.einsum("...i,...i->...", B, B) / np.einsum("...i,...i->...", B_dip, B_dip))
        ratio = np.where(np.isfinite(ratio), ratio, 1.0)[..., None, None]
        return B, dp * ratio, du * ratio, dm
    p = np.asarray(magnet_pos, dtype=float)
    u = np.asarray(axis, dtype=float)
    field = lambda pp, uu: magnet_field(spec, sensor_pos, pp, uu, moment)  # noqa: E731
    # forward differences from the field already computed: 5 more evaluations, ~1e-5 relative at
    # sensor distances (h / r), ample for covariances and bounds
    h = 1e-6 * max(spec.dimensions)
    eye = np.eye(3)
    dp = np.stack([(field(p + h * e, u) - B) / h for e in eye], axis=-1)
    # ∂B/∂u on the unit sphere: only the two tangent directions enter a fit (the parametrization of
    # magloc.localize.pose), so differentiate along those and express them as a 3×3 block (du @ e = dB/dt).
    from magloc.localize.pose import tangent_basis

    eps = 1e-6
    e1, e2 = tangent_basis(u)
    d1, d2 = ((field(p, _unit(u + eps * e)) - B) / eps for e in (e1, e2))
    du = d1[..., :, None] * e1[..., None, None, :] + d2[..., :, None] * e2[..., None, None, :]
    return B, dp, du, dm


def _unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)
