"""A background per sensor group in the K-magnet joint fit: two kinds of sensor drifting apart, K = 2.

The K-magnet analogue of tests/fit/test_group_background.py.
"""

from dataclasses import replace

import numpy as np
import pytest

from magloc.cli import main
from magloc.errors import InputError, LocalizationError
from magloc.layout import Layout, MagnetSpec, dump_layout
from magloc.localize.fit.acceptance import NO_MAGNET
from magloc.localize.fit.coldstart import ColdStart
from magloc.localize.fit.crlb import joint_bound
from magloc.localize.fit.joint import JOINT_MESSAGES, accept_joint, check_unknowns, joint_lm, solve_joint
from magloc.localize.fit.superposition import predict_joint, predict_joint_and_jacobian
from magloc.localize.fit.unknowns import Unknowns, retract, start_params
from magloc.localize.tracking.motion import CVFilter, MotionModel, background_design, posterior_bound
from magloc.localize.tracking.multi import MultiTracker
from magloc.localize.tracking.tracker import Tracker
from magloc.sim.paths import circle
from magloc.tables import read_poses, write_samples

DRIFT = 1.0e-6  # T RMS per group and frame: the groups' drifts differ by about this much
MOMENTS = (0.01, 0.006)  # different moments: the cold start labels the magnets by moment


def two_kinds(moments=MOMENTS):
    """The 4×5 grid with two magnets, left half one kind of sensor (0.05 µT), right half another (0.25 µT)."""
    base = Layout.grid(4, 5, 0.030, noise=0.1e-6, magnets=tuple(MagnetSpec(m) for m in moments))
    left = base.positions[:, 0] < base.positions[:, 0].mean()
    return base.replace(groups=tuple("mmc" if k else "lis" for k in left), noise=np.where(left, 0.05e-6, 0.25e-6))


def poses(rng, F):
    """F pairs of magnets 30–55 mm up, at least 40 mm apart."""
    out = []
    while len(out) < F:
        p = np.column_stack([rng.uniform(-0.04, 0.04, 2), rng.uniform(-0.05, 0.05, 2), rng.uniform(0.03, 0.055, 2)])
        if np.linalg.norm(p[0] - p[1]) >= 0.04:
            out.append(p)
    ax = rng.normal(size=(F, 2, 3))
    return np.array(out), ax / np.linalg.norm(ax, axis=-1, keepdims=True)


def drifting(layout, pos, axis, rng):
    """The field of the magnets at ``pos``, ``axis`` (F, 2, 3) with each group's own drift (F, G, 3) and noise."""
    drift = rng.normal(size=(len(pos), len(layout.group_names), 3)) * DRIFT
    B = predict_joint(layout, pos, axis, np.broadcast_to(layout.moments, (len(pos), 2)))
    return drift, B + drift[:, layout.group_index] + rng.normal(size=B.shape) * layout.noise[None]


def recording(layout, rng, F=60):
    pos, axis = poses(rng, F)
    return (pos, axis, *drifting(layout, pos, axis, rng))


def two_circles(n):
    """Two magnets each on a circle of 15 mm radius (``n`` frames a turn), axes along the motion."""
    a, b = circle([-0.025, -0.02, 0.045], 0.015, n), circle([0.025, 0.02, 0.04], 0.015, n)
    return np.stack([a.position, b.position], 1), np.stack([a.axis, b.axis], 1)


def per_group_names():
    return ("bx.0", "by.0", "bz.0", "bx.1", "by.1", "bz.1")


def rms(a):
    return float(np.sqrt(np.mean(np.square(a))))


def test_per_group_background_reaches_the_joint_bound_where_one_uniform_background_does_not():
    layout = two_kinds()
    F = 60
    pos, axis, drift, B = recording(layout, np.random.default_rng(31), F)
    per = solve_joint(layout, B, fit_background=True, group_background=True)
    one = solve_joint(layout, B, fit_background=True, acceptance=False)
    assert per.names[10:] == per_group_names() and per.covariance.shape == (F, 16, 16)
    assert one.names[10:] == ("bx", "by", "bz") and one.background.shape == (F, 3)
    assert per.converged.all() and per.background.shape == (F, 6)
    bound = joint_bound(layout, pos, axis, fit_background=True, group_background=True)[0]  # (F, K)
    err = np.linalg.norm(per.position - pos, axis=-1)
    for k in range(2):
        assert rms(err[:, k]) / rms(bound[:, k]) < 1.25
    # the covariance is honest and chi²/dof is the noise's
    assert 0.8 < rms(err) / rms(per.sigma_position) < 1.25
    assert 0.85 < np.median(per.reduced_chi2) < 1.15
    # each group's drift, within its stated uncertainty
    sd = np.sqrt(np.einsum("fii->fi", per.covariance[:, 10:, 10:]))
    assert rms((per.background - drift.reshape(F, 6)) / sd) < 1.3
    # the per-group bound is the price of the extra unknowns: above the uniform one, not far
    bound_one = joint_bound(layout, pos, axis, fit_background=True)[0]
    assert np.all(bound >= bound_one * (1 - 1e-9)) and rms(bound) < 2 * rms(bound_one)
    # one background for both kinds: the drift that differs between them lands in the poses
    err_one = np.linalg.norm(one.position - pos, axis=-1)
    assert rms(err_one) / rms(bound_one) > 3
    assert np.median(one.reduced_chi2) > 5


def test_joint_jacobian_with_group_background_matches_finite_differences():
    rng = np.random.default_rng(32)
    layout = two_kinds()
    # tilted sensors: the background columns go through each sensor's rotation
    q = np.linalg.qr(rng.normal(size=(layout.n_sensors, 3, 3)))[0]
    layout = layout.replace(rotations=q * np.sign(np.linalg.det(q))[:, None, None])
    unk = Unknowns.for_layout(layout, fit_moment=True, fit_background=True)
    assert unk.n_groups == 2
    pos, axis = poses(rng, 3)
    bg = rng.normal(size=(3, 6)) * 5e-6
    p = start_params((3, 2), pos, axis, np.array(MOMENTS) * 1.1, bg, unk)
    pred, jac = predict_joint_and_jacobian(layout, p["position"], p["axis"], p["moment"], p["background"], unk)
    N = 2 * 6 + 6
    assert jac.shape == (3, layout.n_sensors, 3, N)
    move = retract(unk)
    scale = np.array(([1e-6] * 3 + [1e-5] * 2 + [1e-7]) * 2 + [1e-8] * 6)
    for i in range(N):
        step = np.zeros((3, N))
        step[:, i] = scale[i]
        hi, lo = move(p, step), move(p, -step)
        f = lambda q: predict_joint_and_jacobian(layout, q["position"], q["axis"], q["moment"], q["background"], unk)[0]  # noqa: E731
        num = (f(hi) - f(lo)) / (2 * scale[i])
        np.testing.assert_allclose(jac[..., i], num, rtol=1e-5, atol=1e-9 * np.abs(jac[..., i]).max() + 1e-16)
    # a group's columns touch only its own sensors
    g1 = layout.group_index == 1
    assert np.all(jac[:, g1][..., 12:15] == 0) and np.all(jac[:, ~g1][..., 15:18] == 0)


def test_too_few_components_for_the_group_unknowns():
    layout = two_kinds()
    _, _, _, B = recording(layout, np.random.default_rng(33), F=2)
    valid = np.ones((2, layout.n_sensors), bool)
    left = np.flatnonzero(layout.group_index == 0)
    right = np.flatnonzero(layout.group_index == 1)
    valid[1] = False
    valid[1, np.concatenate([left[:3], right[:2]])] = True  # 15 components: 13 uniform unknowns, not 16
    per = solve_joint(layout, B, valid=valid, fit_background=True, group_background=True)
    assert per.status[1] == -2 and per.message(1) == JOINT_MESSAGES[-2] and per.converged[0]
    one = solve_joint(layout, B, valid=valid, fit_background=True, acceptance=False)
    assert one.status[1] != -2
    # the tracker says the same
    tr = MultiTracker(layout, fit_background=True, group_background=True)
    assert tr.update(B[0], valid[0]).status[0] > 0 and tr.update(B[1], valid[1]).status[0] == -2
    # a layout too small for them is refused whole, naming the groups
    small = layout.subset(layout.ids[np.concatenate([left[:3], right[:2]])])
    with pytest.raises(LocalizationError, match=r"16 unknowns .* 2 sensor groups"):
        check_unknowns(small, Unknowns.for_layout(small, fit_background=True))
    assert check_unknowns(small, Unknowns.for_layout(small, fit_background=True, per_group=False)) == 13


def test_tracker_single_frame_fits_and_acceptance_per_group():
    layout = two_kinds()
    F = 15
    rng = np.random.default_rng(34)
    # a smooth path (1 mm a frame in opposite directions), each frame with its own drifts
    pos = np.array([[-0.025, -0.02, 0.04], [0.025, 0.02, 0.035]]) + np.arange(F)[:, None, None] * [
        [0.001, 0, 0],
        [0, -0.001, 0],
    ]
    axis = np.broadcast_to([[0.0, 0.6, 0.8], [0.8, 0.0, -0.6]], (F, 2, 3))
    drift, B = drifting(layout, pos, axis, rng)
    batch = solve_joint(layout, B, fit_background=True, group_background=True)
    tr = MultiTracker(layout, fit_background=True, group_background=True)
    tracked = [tr.update(B[f]) for f in range(F)]
    assert all(s.status[0] > 0 and s.background.shape == (1, 6) for s in tracked)
    assert tr.stats.cold_starts == 1 and tr.stats.swaps == 0
    est = np.concatenate([s.position for s in tracked])
    np.testing.assert_allclose(est, batch.position, atol=3 * batch.sigma_position.max())
    # a one-frame warm fit from the truth keeps the background per group
    one = joint_lm(layout, B[:1], pos[:1], axis[:1], unknowns=Unknowns.for_layout(layout, fit_background=True))
    assert one.converged[0] and one.background.shape == (1, 6)

    # acceptance removes each group's own background: a magnet that explains nothing beyond the
    # groups' drifts is NO_MAGNET (its chi² gain is 0), the true one is needed
    def at_truth(m1):
        mom = np.array([[MOMENTS[0], m1]])
        pred = predict_joint(layout, pos[:1], axis[:1], mom) + drift[:1, layout.group_index]
        chi2 = np.array([np.sum(np.square((B[:1] - pred) / layout.noise))])
        return replace(
            one, position=pos[:1], axis=axis[:1].copy(), moment=mom, background=drift[:1].reshape(1, 6), chi2=chi2
        )

    assert accept_joint(at_truth(MOMENTS[1]), layout, B[:1]).status[0] > 0
    assert accept_joint(at_truth(1e-12), layout, B[:1]).status[0] == NO_MAGNET


def test_a_cold_start_for_another_background_is_refused():
    layout = two_kinds()
    per_group = ColdStart(layout.single(0), fit_background=True, group_background=True)
    uniform = ColdStart(layout.single(0), fit_background=True)
    zeros = np.zeros((1, layout.n_sensors, 3))
    for make in (
        lambda: solve_joint(layout, zeros, fit_background=True, group_background=True, cold_start=uniform),
        lambda: MultiTracker(layout, fit_background=True, cold_start=per_group),
        lambda: Tracker(layout.single(0), fit_background=True, group_background=True, cold_start=uniform),
    ):
        with pytest.raises(InputError, match="same fit_background and group_background"):
            make()


def test_solve_cli_fits_two_magnets_per_group_when_the_layout_names_groups(tmp_path, capsys):
    layout = two_kinds().replace(magnets=(MagnetSpec(MOMENTS[0], name="tool"), MagnetSpec(MOMENTS[1], name="marker")))
    F = 30
    pos, axis = two_circles(F * 10)
    pos, axis = pos[:F], axis[:F]  # 30 frames at 50 Hz
    _, B = drifting(layout, pos, axis, np.random.default_rng(35))
    dump_layout(layout, tmp_path / "l.toml")
    assert "[[magnet]]" in (tmp_path / "l.toml").read_text() and 'group = "mmc"' in (tmp_path / "l.toml").read_text()
    write_samples(tmp_path / "s.csv", np.arange(F) * 0.02, B, layout.ids)
    args = ["solve", "--layout", str(tmp_path / "l.toml"), "--samples", str(tmp_path / "s.csv"), "--fit-background"]
    bound = joint_bound(layout, pos, axis, fit_background=True, group_background=True)[0]
    for mode in (["--mode", "batch"], ["--mode", "track"], ["--mode", "track", "--motion", "cv"]):
        assert main(args + mode + ["--out", str(tmp_path / "p.csv")]) == 0
        p = read_poses(tmp_path / "p.csv")
        assert list(p["magnet"][:2]) == ["tool", "marker"] and p["converged"].all()
        for k, name in enumerate(("tool", "marker")):
            rows = p["magnet"] == name
            est = np.column_stack([p["x"][rows], p["y"][rows], p["z"][rows]]) * 1e-3
            assert rms(np.linalg.norm(est - pos[:, k], axis=1)) / rms(bound[:, k]) < 1.4
        assert "chi²/dof" not in capsys.readouterr().err  # the groups' drifts are explained


def test_filter_update_with_group_background_equals_the_joint_information_update():
    """One linearization: profiling the per-group background out of the update is the update of the
    10K-state with each group's background as unknowns of no prior information."""
    layout = two_kinds()
    rng = np.random.default_rng(36)
    q = np.linalg.qr(rng.normal(size=(layout.n_sensors, 3, 3)))[0]
    layout = layout.replace(rotations=q * np.sign(np.linalg.det(q))[:, None, None])
    f = CVFilter(layout, MotionModel(accel=0.3, angular=5.0), iterations=1, fit_background=True, group_background=True)
    ax = np.array([[0.3, 0.2, 0.93], [1.0, 0.1, 0.2]])
    A0 = rng.normal(size=(10, 10)) * 1e-4
    f.start([[0.005, -0.01, 0.035], [-0.02, 0.03, 0.045]], ax / np.linalg.norm(ax, axis=1, keepdims=True), A0 @ A0.T)
    f.v[:] = rng.normal(size=(2, 3)) * 0.01
    f.predict(0.02)
    p0, u0, v0, P0 = f.p.copy(), f.u.copy(), f.v.copy(), f.P.copy()
    _, b = drifting(layout, p0[None] + rng.normal(size=(1, 2, 3)) * 2e-4, u0[None], rng)
    chi2, n = f.update(b[0])
    # reference: the information form of the 20 states and the 6 background unknowns
    pred, jac = predict_joint_and_jacobian(layout, p0[None], u0[None], layout.moments[None], None, Unknowns())
    wt = (1.0 / layout.noise).reshape(-1)
    H = np.zeros((60, 26))
    pi = (np.arange(2)[:, None] * 10 + np.array([0, 1, 2, 6, 7])).reshape(-1)
    H[:, pi] = jac.reshape(60, 10) * wt[:, None]
    H[:, 20:] = background_design(layout, f.unknowns) * wt[:, None]
    r = (b[0] - pred[0]).reshape(-1) * wt
    info = H.T @ H
    info[:20, :20] += np.linalg.inv(P0)
    x = np.linalg.solve(info, H.T @ r)
    cov = np.linalg.inv(info)
    np.testing.assert_allclose(f.p, p0 + x[:20].reshape(2, 10)[:, :3], atol=1e-9)
    np.testing.assert_allclose(f.v, v0 + x[:20].reshape(2, 10)[:, 3:6], atol=1e-7)
    np.testing.assert_allclose(f.background, x[20:], rtol=1e-6, atol=1e-12)
    np.testing.assert_allclose(f.P, cov[:20, :20], rtol=1e-6, atol=1e-12 * np.abs(P0).max())
    np.testing.assert_allclose(f.background_cov, cov[20:, 20:], rtol=1e-6)
    np.testing.assert_allclose(f.cross_cov, cov[pi, 20:], rtol=1e-5, atol=1e-9 * np.abs(cov[pi, 20:]).max())
    r_after = r - H @ x
    assert chi2 == pytest.approx(float(r_after @ r_after), rel=1e-9) and n == 60


def test_cv_filter_with_group_background_meets_its_posterior_bound():
    layout = two_kinds()
    n = 300
    pos, ax = two_circles(n)
    t = np.arange(n) * 0.02
    drift, B = drifting(layout, pos, ax, np.random.default_rng(37))
    model = MotionModel(accel=0.02, angular=0.5)
    tr = MultiTracker(layout, motion="cv", model=model, dt=0.02, fit_background=True, group_background=True)
    sols = [tr.update(B[f], t=t[f]) for f in range(n)]
    assert tr.stats.cold_starts == 1 and tr.stats.filter_restarts == 0 and tr.stats.swaps == 0
    sl = slice(100, None)  # after the filter settled
    err = np.linalg.norm(np.concatenate([s.position for s in sols]) - pos, axis=-1)[sl]
    pcrb = posterior_bound(layout, pos, ax, 0.02, model, fit_background=True, group_background=True)[0][sl]
    single = joint_bound(layout, pos, ax, fit_background=True, group_background=True)[0][sl]
    for k in range(2):
        assert rms(err[:, k]) == pytest.approx(rms(pcrb[:, k]), rel=0.3)
        assert rms(pcrb[:, k]) < 0.8 * rms(single[:, k])  # the motion model helps with the drifts fitted too
    assert 0.85 < np.median([s.reduced_chi2[0] for s in sols[100:]]) < 1.2
    # the filtered frame's background per group, within its stated uncertainty
    bg = np.concatenate([s.background for s in sols[100:]])
    sd = np.sqrt(np.concatenate([np.diagonal(s.covariance[0])[None, 10:] for s in sols[100:]]))
    assert sols[-1].covariance.shape == (1, 16, 16) and sols[-1].names[10:] == per_group_names()
    assert rms((bg - drift[100:].reshape(-1, 6)) / sd) < 1.3
    # one background for both kinds: the filter's residual says so, and it keeps restarting
    one = MultiTracker(layout, motion="cv", model=model, dt=0.02, fit_background=True)
    red = [one.update(B[f], t=t[f]).reduced_chi2[0] for f in range(40)]
    assert np.median(red) > 5


@pytest.mark.parametrize("motion", ["none", "cv"])
def test_live_localizer_fits_two_magnets_per_group(motion):
    """`run` and `replay` go through the Localizer: the same background per sensor group as solve."""
    from magloc.live.pipeline import Localizer

    layout = two_kinds()
    pos, axis = two_circles(300)
    _, B = drifting(layout, pos[:6], axis[:6], np.random.default_rng(38))
    loc = Localizer(layout, fit_background=True, motion=motion)
    loc.bind(layout.ids)
    for f in range(6):
        sol = loc.solve(B[f] * 1e6, np.ones(layout.n_sensors, bool), t=0.02 * f)
        assert sol.converged[0] and sol.names[10:] == per_group_names() and sol.background.shape == (1, 6)
        assert np.linalg.norm(sol.position[0] - pos[f], axis=-1).max() < 3 * sol.sigma_position.max()
    if motion == "cv":  # the later frames are the filter's
        assert loc.tracker.filter.initialized and loc.tracker.stats.cold_starts == 1
