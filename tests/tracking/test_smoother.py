"""The smoother (Rauch-Tung-Striebel over the filter's states), the axis rate's transport, and the process
noise estimated from a recording."""

import numpy as np
import pytest

from magloc.cli import main
from magloc.layout import Layout, MagnetSpec
from magloc.localize.fit.crlb import crlb
from magloc.localize.fit.superposition import predict_joint
from magloc.localize.tracking.motion import MotionModel
from magloc.localize.tracking.multi import MultiTracker, track
from magloc.localize.tracking.tuning import estimate_motion_model

RATE = 140.0
M = 6.5e-3


def _layout(noise):
    return Layout.grid(4, 5, 0.030, noise=noise, moment=M, magnets=(MagnetSpec(M),))


def _path(n, amp=0.015, seed=0):
    """A bounded smooth path over the board (sums of slow sinusoids), the axis swinging about +z."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) / RATE
    p = np.zeros((n, 3))
    p[:, 2] = 0.040
    for c in range(3):
        for _ in range(3):
            p[:, c] += amp / 3 * np.sin(2 * np.pi * rng.uniform(0.1, 0.4) * t + rng.uniform(0, 6.3))
    a = np.column_stack([0.3 * np.sin(2 * np.pi * 0.2 * t), 0.3 * np.cos(2 * np.pi * 0.15 * t), np.ones(n)])
    return t, p, a / np.linalg.norm(a, axis=1, keepdims=True)


def _measure(lay, p, a, seed):
    b = predict_joint(lay, p[:, None], a[:, None], np.full((len(p), 1), M))
    return b + np.random.default_rng(seed).normal(size=b.shape) * lay.noise


def test_the_smoother_beats_the_filter_with_an_honest_sigma():
    lay = _layout(0.5e-6)
    t, p, a = _path(600)
    b = _measure(lay, p, a, 1)
    model = MotionModel(accel=0.05, angular=0.5)
    sl = slice(50, None)
    single = np.sqrt(np.mean(crlb(lay, p, a).position_rms[sl] ** 2))
    out = {}
    for smooth in (False, True):
        sol, st = track(lay, b, t=t, motion="cv", model=model, dt=1 / RATE, smooth=smooth)
        assert st.filter_restarts == 0
        e = np.linalg.norm(sol.position[:, 0] - p, axis=1)[sl]
        sig = np.sqrt(np.einsum("fii->f", sol.covariance[:, :3, :3]))[sl]
        out[smooth] = np.sqrt(np.mean(e**2))
        assert 0.7 <= out[smooth] / np.sqrt(np.mean(sig**2)) <= 1.4
    assert out[True] < 0.75 * out[False] < 0.75 * single


def test_a_turning_axis_keeps_its_rate_on_noisy_frames():
    """The axis turns at 0.628 rad/s in place; each update's rate increment is carried to the moved axis by
    parallel transport, so its rate stays the motion's on noisy frames."""
    n = 1400
    t = np.arange(n) / RATE
    p = np.tile([0.0, 0.0, 0.040], (n, 1))
    a = np.column_stack([np.cos(0.628 * t), np.sin(0.628 * t), np.zeros(n)])
    lay = _layout(1.5e-6)
    b = _measure(lay, p, a, 2)
    tr = MultiTracker(lay, motion="cv", model=MotionModel(accel=0.05, angular=0.04), dt=1 / RATE)
    rate = []
    for f in range(n):
        tr.update(b[f], t=t[f])
        rate.append(np.linalg.norm(tr.filter.w[0]))
    assert tr.stats.filter_restarts == 0
    # the mean over the last 5 s (one frame's estimate has a 1σ of about 0.04 rad/s); the old update gave 0.593
    assert np.mean(rate[700:]) == pytest.approx(0.628, rel=0.015)


def test_the_estimated_process_noise_follows_the_motion():
    lay = _layout(0.3e-6)
    got = {}
    for amp in (0.004, 0.030):
        t, p, a = _path(500, amp=amp, seed=3)
        got[amp] = estimate_motion_model(lay, _measure(lay, p, a, 4), t, dt=1 / RATE, max_frames=500)
    assert got[0.030].accel > 2 * got[0.004].accel


def test_solve_smooth_needs_the_filter_and_smooths(tmp_path, capsys):
    lay_path = tmp_path / "grid.toml"
    from magloc.layout import dump_layout
    from magloc.tables import write_samples, write_truth

    lay = _layout(0.5e-6)
    dump_layout(lay.replace(magnets=None), lay_path)
    t, p, a = _path(300, seed=5)
    s, tr = tmp_path / "s.csv", tmp_path / "t.csv"
    write_samples(s, t, _measure(lay, p, a, 6), lay.ids)
    write_truth(tr, t, p, a)
    base = ["solve", "--layout", str(lay_path), "--samples", str(s), "--no-progress"]
    assert main([*base, "--smooth", "--out", str(tmp_path / "x.csv")]) == 1
    assert "--smooth needs --mode track --motion cv" in capsys.readouterr().err
    from magloc.evaluate import score_files

    rms = {}
    for name, extra in (("filter", []), ("smoother", ["--smooth"])):
        out = tmp_path / f"{name}.csv"
        assert main([*base, "--mode", "track", "--motion", "cv", *extra, "--out", str(out)]) == 0
        rms[name] = score_files(out, tr).rms
    assert "process noise estimated from 300 frames" in capsys.readouterr().err
    assert rms["smoother"] < rms["filter"]
