"""K-magnet tracking: identities kept by assignment, swaps and re-acquisitions counted; the CV filter."""

import numpy as np
import pytest

from magloc.errors import InputError
from magloc.layout import Layout, MagnetSpec
from magloc.localize.fit.crlb import crlb
from magloc.localize.fit.superposition import predict_joint
from magloc.localize.tracking.motion import CVFilter, MotionModel, posterior_bound
from magloc.localize.tracking.multi import MultiTracker
from magloc.sim.paths import circle, line

M = 6.5e-3
NOISE = 0.2e-6


def two_magnets():
    return Layout.grid(4, 5, 0.03, noise=NOISE, magnets=(MagnetSpec(M, name="a"), MagnetSpec(M, name="b")))


def test_labels_follow_magnets_on_parallel_paths():
    lay = two_magnets()
    rng = np.random.default_rng(0)
    pa = line([-0.04, -0.03, 0.03], [0.04, -0.03, 0.03], 60)
    pb = line([0.04, 0.03, 0.04], [-0.04, 0.03, 0.04], 60, axis=(1.0, 0, 0))
    pos = np.stack([pa.position, pb.position], 1)
    ax = np.stack([pa.axis, pb.axis], 1)
    b = predict_joint(lay, pos, ax, np.full((60, 2), M)) + rng.normal(size=(60, 20, 3)) * NOISE
    tr = MultiTracker(lay)
    est = np.array([tr.update(b[f]).position[0] for f in range(60)])
    # the first frame's labels are arbitrary (equal moments); after it each label stays on its magnet
    first = 0 if np.linalg.norm(est[0, 0] - pos[0, 0]) < 0.01 else 1
    est = est[:, [first, 1 - first]]
    assert np.linalg.norm(est - pos, axis=-1).max() < 0.005
    assert tr.stats.frames == 60 and tr.stats.cold_starts == 1 and tr.stats.reacquisitions == 0


def test_labels_follow_the_prediction_through_a_cold_start():
    lay = two_magnets()
    rng = np.random.default_rng(4)
    pos = np.array([[[-0.03, 0.0, 0.03], [0.03, 0.0, 0.03]]])
    ax = np.array([[[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]]])
    b = predict_joint(lay, pos, ax, np.full((1, 2), M))[0]
    tr = MultiTracker(lay)
    s0 = tr.update(b + rng.normal(size=b.shape) * NOISE)
    for order in ([1, 0], [0, 1]):
        tr._prev = s0.permuted(np.array([order]))  # a track with these labels
        tr.lost_factor = 0.0  # every warm fit counts as lost: a cold start, then the match
        s1 = tr.update(b + rng.normal(size=b.shape) * NOISE)
        np.testing.assert_allclose(s1.position[0], s0.position[0, order], atol=1e-3)
    assert tr.stats.reacquisitions == 2 and tr.stats.cold_starts == 3


def test_cv_filter_beats_single_frame_on_a_circle_and_meets_its_bound():
    lay = Layout.grid(4, 5, 0.03, noise=NOISE, moment=M)
    n = 400
    path = circle([0, 0, 0.045], 0.03, n, rate_hz=50.0)
    rng = np.random.default_rng(2)
    b = predict_joint(lay, path.position[:, None], path.axis[:, None], np.full((n, 1), M))
    b = b + rng.normal(size=b.shape) * NOISE
    model = MotionModel(accel=0.02, angular=0.5)
    cv = MultiTracker(lay, motion="cv", model=model, dt=0.02)
    plain = MultiTracker(lay)
    e_cv, e_none, sig = [], [], []
    for f in range(n):
        s = cv.update(b[f], t=path.t[f])
        e_cv.append(np.linalg.norm(s.position[0, 0] - path.position[f]))
        sig.append(s.sigma_position[0, 0])
        e_none.append(np.linalg.norm(plain.update(b[f]).position[0, 0] - path.position[f]))
    sl = slice(100, None)  # after the filter settled
    rms = lambda e: float(np.sqrt(np.mean(np.square(e[sl]))))  # noqa: E731
    bound = float(np.sqrt(np.mean(crlb(lay, path.position, path.axis).position_rms[sl] ** 2)))
    pcrb, _ = posterior_bound(lay, path.position[:, None], path.axis[:, None], 0.02, model)
    pcrb = float(np.sqrt(np.mean(pcrb[sl] ** 2)))
    assert rms(e_none) == pytest.approx(bound, rel=0.25)
    assert pcrb < 0.8 * bound
    assert rms(e_cv) < 0.85 * rms(e_none)
    assert rms(e_cv) == pytest.approx(pcrb, rel=0.3)
    assert float(np.sqrt(np.mean(np.square(sig[100:])))) == pytest.approx(pcrb, rel=0.3)
    assert cv.stats.filter_restarts == 0


def test_motion_options_are_validated():
    lay = Layout.grid(4, 5, 0.03)
    with pytest.raises(InputError, match="motion"):
        MultiTracker(lay, motion="ca")
    with pytest.raises(InputError, match="accel"):
        MotionModel(accel=-1.0)
    with pytest.raises(InputError, match="cannot be combined"):
        MultiTracker(lay, motion="cv", fit_moment=True)


def test_filter_prediction_moves_along_velocity_and_great_circle():
    lay = Layout.grid(4, 5, 0.03)
    f = CVFilter(lay, MotionModel())
    f.start([[0.0, 0.0, 0.03]], [[1.0, 0.0, 0.0]], np.eye(5) * 1e-8)
    f.v[:] = [0.1, 0.0, 0.0]
    f.w[:] = [0.0, np.pi / 2, 0.0]  # quarter turn per second towards +y
    f.predict(1.0)
    np.testing.assert_allclose(f.p[0], [0.1, 0.0, 0.03], atol=1e-12)
    np.testing.assert_allclose(f.u[0], [0.0, 1.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(f.w[0], [-np.pi / 2, 0.0, 0.0], atol=1e-12)
    assert np.all(np.linalg.eigvalsh(f.P) > 0)


@pytest.mark.parametrize("K", [1, 2])
def test_filter_update_in_the_pose_subspace_equals_the_full_state_update(K):
    """One linearization (iterations=1): the pose-subspace update is the textbook 10K-state EKF update."""
    from magloc.localize.fit.sphere import exp_axis
    from magloc.localize.fit.superposition import predict_joint_and_jacobian
    from magloc.localize.fit.unknowns import Unknowns

    mags = tuple(MagnetSpec(M) for _ in range(K))
    lay = Layout.grid(4, 5, 0.03, noise=NOISE, magnets=mags)
    rng = np.random.default_rng(3)
    pos = np.array([[0.005, -0.01, 0.035], [-0.02, 0.03, 0.045]])[:K]
    ax = np.array([[0.3, 0.2, 0.93], [1.0, 0.1, 0.2]])[:K]
    ax /= np.linalg.norm(ax, axis=1, keepdims=True)
    f = CVFilter(lay, MotionModel(accel=0.3, angular=5.0), iterations=1)
    A0 = rng.normal(size=(5 * K, 5 * K)) * 1e-4
    f.start(pos, ax, A0 @ A0.T + np.eye(5 * K) * 1e-8)
    f.v[:] = rng.normal(size=(K, 3)) * 0.01
    f.w[:] = np.cross(f.u, rng.normal(size=(K, 3))) * 0.5
    f.predict(0.02)
    p0, u0, v0, w0, P0 = f.p.copy(), f.u.copy(), f.v.copy(), f.w.copy(), f.P.copy()
    truth = p0 + rng.normal(size=(K, 3)) * 2e-4
    b = predict_joint(lay, truth[None], u0[None], np.full((1, K), M))[0] + rng.normal(size=(20, 3)) * NOISE
    chi2, n = f.update(b)
    # reference: information-form update of the whole 10K state, measurement Jacobian zero off the pose
    pred, jac = predict_joint_and_jacobian(lay, p0[None], u0[None], np.full((1, K), M), None, Unknowns())
    wt = 1.0 / NOISE
    H = np.zeros((60, 10 * K))
    pi = (np.arange(K)[:, None] * 10 + np.array([0, 1, 2, 6, 7])).reshape(-1)
    H[:, pi] = jac.reshape(60, 5 * K) * wt
    r = (b - pred[0]).reshape(-1) * wt
    A = np.linalg.inv(P0) + H.T @ H
    x = np.linalg.solve(A, H.T @ r).reshape(K, 10)
    np.testing.assert_allclose(f.p, p0 + x[:, :3], atol=1e-9)
    np.testing.assert_allclose(f.v, v0 + x[:, 3:6], atol=1e-7)
    from magloc.localize.fit.sphere import tangent_basis

    e1, e2 = tangent_basis(u0)
    np.testing.assert_allclose(f.u, exp_axis(u0, x[:, 6:8], (e1, e2)), atol=1e-9)
    np.testing.assert_allclose(f.w, w0 + x[:, 8:9] * e1 + x[:, 9:10] * e2, atol=1e-6)
    np.testing.assert_allclose(f.P, np.linalg.inv(A), rtol=1e-6, atol=1e-12 * np.abs(P0).max())
    r_after = r - H @ x.reshape(-1)
    assert chi2 == pytest.approx(float(r_after @ r_after), rel=1e-9)
    assert n == 60


def test_filter_relinearizes_only_when_the_step_is_nonlinear():
    lay = Layout.grid(4, 5, 0.03, noise=NOISE, moment=M)
    rng = np.random.default_rng(4)
    f = CVFilter(lay, MotionModel())
    f.start([[0.0, 0.0, 0.03]], [[0.0, 0.0, 1.0]], np.eye(5) * 1e-4)
    true_p = np.array([[0.0005, 0.0, 0.03]])  # 0.5 mm from the prediction: a near-linear step
    b = predict_joint(lay, true_p[None], f.u[None], np.full((1, 1), M))[0] + rng.normal(size=(20, 3)) * NOISE
    f.update(b)
    assert f.last_iterations == 1
    f.start([[0.0, 0.0, 0.03]], [[0.0, 0.0, 1.0]], np.eye(5) * 1e-4)
    true_p = np.array([[0.008, -0.006, 0.026]])  # 10 mm off at 30 mm: the first linearization is poor
    b = predict_joint(lay, true_p[None], f.u[None], np.full((1, 1), M))[0] + rng.normal(size=(20, 3)) * NOISE
    f.update(b)
    assert f.last_iterations > 1
    np.testing.assert_allclose(f.p, true_p, atol=1e-3)


def _crossing(rng):
    """Two magnets crossing at one height (the benchmark's crossing, its middle 140 frames at 50 Hz:
    25 mm apart at both ends, on top of each other in the middle)."""
    lay = two_magnets()
    a = line([-0.045, -0.040, 0.035], [0.045, 0.040, 0.035], 500)
    b = line([0.045, -0.040, 0.035], [-0.045, 0.040, 0.035], 500, axis=(1.0, 0.0, 0.0))
    sl = slice(180, 320)
    pos = np.stack([a.position[sl], b.position[sl]], 1)
    ax = np.stack([a.axis[sl], b.axis[sl]], 1)
    field = predict_joint(lay, pos, ax, np.full((len(pos), 2), M)) + rng.normal(size=(len(pos), 20, 3)) * NOISE
    return lay, pos, field, a.t[sl]


def test_crossing_frame_by_frame_flags_what_it_cannot_separate_and_the_filter_keeps_labels():
    lay, pos, field, t = _crossing(np.random.default_rng(5))  # a noise draw where poses were 30 mm off
    gap = np.linalg.norm(pos[:, 0] - pos[:, 1], axis=-1)
    out = {}
    for motion in ("none", "cv"):
        tr = MultiTracker(lay, motion=motion, model=MotionModel(accel=0.05, angular=0.5), dt=0.02)
        sols = [tr.update(field[f], t=t[f]) for f in range(len(t))]
        est = np.array([s.position[0] for s in sols])
        posed = np.array([s.status[0] > 0 for s in sols])
        err_same = np.linalg.norm(est - pos, axis=-1).max(axis=1)
        err_swap = np.linalg.norm(est[:, ::-1] - pos, axis=-1).max(axis=1)
        out[motion] = posed, err_same, err_swap
    posed, same, swap = out["none"]
    # frame by frame: while the magnets overlap some frames get no pose, and no pose is a wrong answer
    assert not posed[gap < 0.005].all()
    assert (np.minimum(same, swap)[posed] < 0.010).all()
    posed, same, swap = out["cv"]
    # the filter: a pose every frame, each label on its own magnet before and after the crossing
    assert posed.all()
    apart = gap >= 0.010
    assert (same[apart] < 0.005).all() or (swap[apart] < 0.005).all()
    assert np.sqrt(np.mean(np.minimum(same, swap)[gap < 0.010] ** 2)) < 0.003
