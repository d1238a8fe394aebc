"""The calibration's block normal equations against the same algebra on the whole dense matrix."""

import numpy as np
import pytest

from magloc.errors import LocalizationError
from magloc.localize.calibration.normal import Normal

F, S, P, NG = 7, 5, 4, 3
GROUP = np.array([0, 1, 0, 1, 1])


def problem(seed, penalty_rows=2):
    rng = np.random.default_rng(seed)
    Jl = rng.normal(size=(F, S, 3, P))
    Jg = rng.normal(size=(F, S, 3, NG))
    Jb = rng.normal(size=(F, S, 3, 3))
    r = rng.normal(size=(F, S, 3))
    w = rng.uniform(0.3, 1.0, size=(F, S, 3))
    pen = rng.normal(size=(penalty_rows, S * P + NG))
    pr, pw = rng.normal(size=penalty_rows), rng.uniform(0.5, 1, penalty_rows)
    return Jl, Jg, Jb, r, w, pen, pr, pw


def dense(Jl, Jg, Jb, pen):
    """The whole Jacobian: rows = readings then penalty rows, columns = sensor by sensor, global, background."""
    G = GROUP.max() + 1
    nr = S * P + NG
    J = np.zeros((F, S, 3, nr + 3 * F * G))
    for s in range(S):
        J[:, s, :, s * P : (s + 1) * P] = Jl[:, s]
        for f in range(F):
            b = nr + (f * G + GROUP[s]) * 3
            J[f, s, :, b : b + 3] = Jb[f, s]
    J[..., S * P : nr] = Jg
    J = J.reshape(F * S * 3, -1)
    Jp = np.zeros((pen.shape[0], J.shape[1]))
    Jp[:, :nr] = pen
    return np.vstack([J, Jp])


def test_step_is_the_damped_gauss_newton_step_of_the_whole_system():
    Jl, Jg, Jb, r, w, pen, pr, pw = problem(1)
    J = dense(Jl, Jg, Jb, pen)
    W = np.concatenate([w.ravel(), pw])
    res = np.concatenate([r.ravel(), pr])
    N = J.T @ (W[:, None] * J)
    g = J.T @ (W * res)
    lam = 0.05
    expect = np.linalg.solve(N + lam * np.diag(np.diag(N)), -g)
    dr, db = Normal(Jl, Jg, Jb, GROUP, r, w, pen, pr, pw).step(lam)
    np.testing.assert_allclose(np.concatenate([dr, db.ravel()]), expect, rtol=1e-9, atol=1e-12)
    # without a background the step is the plain damped solve
    J0 = dense(Jl, Jg, Jb * 0, pen)[:, : S * P + NG]
    N0, g0 = J0.T @ (W[:, None] * J0), J0.T @ (W * res)
    dr0, none = Normal(Jl, Jg, None, GROUP, r, w, pen, pr, pw).step(lam)
    assert none is None
    np.testing.assert_allclose(dr0, np.linalg.solve(N0 + lam * np.diag(np.diag(N0)), -g0), rtol=1e-9)


def test_variance_is_the_diagonal_of_the_gauged_inverse():
    Jl, Jg, Jb, r, w, pen, pr, pw = problem(2)
    one = np.ones_like(w)
    J = dense(Jl, Jg, Jb, pen)
    nr, G, gauge = S * P + NG, GROUP.max() + 1, 1e3
    U = np.zeros((3 * G, J.shape[1]))  # each group's background mean over the frames, weighted
    for g in range(G):
        for c in range(3):
            U[g * 3 + c, nr + (np.arange(F) * G + g) * 3 + c] = gauge / F
    C = np.linalg.inv(J.T @ J + U.T @ U)
    names_r = [f"r{i}" for i in range(nr)]
    names_b = [[f"b{f}.{g}" for g in range(G)] for f in range(F)]
    var_r, var_b = Normal(Jl, Jg, Jb, GROUP, r, one, pen, pr, np.ones(2)).variance(
        names_r, names_b, gauge, 1e10, ("t",)
    )
    np.testing.assert_allclose(var_r, np.diag(C)[:nr], rtol=1e-7)
    np.testing.assert_allclose(var_b.ravel(), np.diag(C)[nr:], rtol=1e-7)


def test_a_background_no_sensor_sees_is_refused_by_name():
    Jl, Jg, Jb, r, w, pen, pr, pw = problem(3)
    Jb[4, GROUP == 1] = 0.0  # frame 4: group 1 sees nothing
    n = Normal(Jl, Jg, Jb, GROUP, r, np.ones_like(w), pen, pr, np.ones(2))
    names_b = [[f"background frame {f} group {g}" for g in range(2)] for f in range(F)]
    with pytest.raises(LocalizationError, match="background frame 4 group 1"):
        n.variance([f"r{i}" for i in range(S * P + NG)], names_b, 1e3, 1e10, ("background",))


def test_a_parameter_without_information_is_refused_by_name():
    Jl, Jg, Jb, r, w, pen, pr, pw = problem(4, penalty_rows=0)
    Jl[:, 2, :, 1] = 0.0  # sensor 2's second term never enters
    n = Normal(Jl, Jg, None, GROUP, r, np.ones_like(w), pen, pr, pw)
    names = [f"s{s} t{k}" for s in range(S) for k in range(P)] + ["g0", "g1", "g2"]
    with pytest.raises(LocalizationError, match="no information on s2 t1"):
        n.variance(names, None, 1e3, 1e10, ("offset",))
