"""Calibration recovers known offsets, gains, positions and moment; refuses undetermined problems."""

import numpy as np
import pytest

from helpers.loc import random_axes, random_box, simulate
from magloc.errors import LocalizationError
from magloc.localize.calibration.result import (
    apply_calibration,
    dump_calibration,
    fit_calibration,
    load_calibration,
)
from magloc.localize.fit.unknowns import predict


@pytest.fixture(scope="module")
def synthetic(grid_layout):
    rng = np.random.default_rng(21)
    F = 240
    # the magnet visits the whole board at low height, so every sensor sees a strong field
    pos = random_box(rng, F, 0.05, 0.065, (0.012, 0.03))
    axis = random_axes(rng, F)
    off = rng.normal(size=(20, 3)) * 5e-6
    gain = 1 + rng.normal(size=(20, 3)) * 0.02
    gain /= gain.mean()  # the gain/moment scale convention of the calibration
    d = rng.normal(size=(20, 3)) * 0.3e-3
    moment = grid_layout.moment * 1.04
    B = predict(grid_layout.positions + d, None, pos, axis, moment)
    raw = gain * B + off + rng.normal(size=B.shape) * grid_layout.noise[0]
    return raw, pos, axis, off, gain, d, moment


@pytest.mark.slow
def test_recovers_offsets_gains_moment_positions(grid_layout, synthetic):
    raw, pos, axis, off, gain, d, moment = synthetic
    cal = fit_calibration(grid_layout, raw, pos, axis, fit_gain=True, fit_moment=True, fit_position=True)
    assert cal.residual_rms == pytest.approx(0.2e-6, rel=0.05)
    assert cal.residual_rms_before > 10 * cal.residual_rms
    np.testing.assert_allclose(cal.offset, off, atol=0.1e-6)
    np.testing.assert_allclose(cal.gain, gain, atol=0.01)
    np.testing.assert_allclose(cal.position_correction, d, atol=0.1e-3)
    assert cal.moment == pytest.approx(moment, rel=0.005)


@pytest.mark.slow
def test_offsets_only_and_apply_round_trip(grid_layout, tmp_path):
    rng = np.random.default_rng(4)
    F = 60
    pos = random_box(rng, F, 0.04, 0.05, (0.015, 0.03))
    axis = random_axes(rng, F)
    off = rng.normal(size=(20, 3)) * 3e-6
    raw = simulate(grid_layout, pos, axis, rng) + off
    cal = fit_calibration(grid_layout, raw, pos, axis)
    np.testing.assert_allclose(cal.offset, off, atol=0.15e-6)
    path = tmp_path / "cal.toml"
    dump_calibration(cal, path)
    back = load_calibration(path, grid_layout)
    np.testing.assert_allclose(back.offset, cal.offset, atol=1e-12)
    field, lay = apply_calibration(grid_layout, raw, back)
    np.testing.assert_allclose(field, raw - back.offset)
    assert lay.moment == grid_layout.moment


def test_refuses_what_data_cannot_determine(grid_layout, synthetic):
    raw, pos, axis, *_ = synthetic
    with pytest.raises(LocalizationError, match="give only 60 equations"):
        fit_calibration(grid_layout, raw[:1], pos[:1], axis[:1], fit_position=True)
    # the same pose repeated: offsets and gains are not separable
    same = np.repeat(pos[:1], 5, axis=0), np.repeat(axis[:1], 5, axis=0)
    with pytest.raises(LocalizationError, match="cannot determine offset, gain"):
        fit_calibration(grid_layout, np.repeat(raw[:1], 5, axis=0), *same, fit_gain=True)
    # magnet far above one corner: distant sensors' gains are not determined
    far = np.tile([0.045, 0.06, 0.05], (30, 1))
    rng = np.random.default_rng(0)
    with pytest.raises(LocalizationError, match="too poorly"):
        fit_calibration(
            grid_layout, simulate(grid_layout, far, random_axes(rng, 30), rng), far, random_axes(rng, 30), fit_gain=True
        )
