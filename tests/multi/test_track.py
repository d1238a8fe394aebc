"""K-magnet tracking: identities kept by assignment, swaps and re-acquisitions counted; the CV filter."""

import numpy as np
import pytest

from magloc.errors import InputError
from magloc.layout import Layout, MagnetSpec
from magloc.localize.crlb import crlb
from magloc.localize.magnets import predict_joint
from magloc.localize.motion import CVFilter, MotionModel, posterior_bound
from magloc.localize.multitrack import MultiTracker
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
