"""The offsets' thermal drift (magloc.localize.calibration.thermal): fitted from a no-magnet warm-up, removed
from later frames, refused when the warm-up cannot determine it, and its file read back exactly."""

from __future__ import annotations

import numpy as np
import pytest

from helpers import warmup as W
from magloc.errors import InputError
from magloc.localize.calibration.thermal import (
    MIN_FRAMES,
    QUAD_SPAN_C,
    ThermalDrift,
    dump_thermal,
    fit_thermal,
    load_thermal,
)

F = 600


def _warmup(t1=35.0, noise=1.0, seed=1, poses=None):
    coef = W.drift_coefficients(seed)
    temp = W.temperatures(F, 25.0, t1, seed)
    return coef, temp, W.field(F, temp, coef, seed=seed, noise=noise, poses=poses)


def test_a_quadratic_drift_is_recovered():
    coef, temp, B = _warmup(noise=0.01)  # 1 % of the layout's noise: the coefficients themselves are determined
    th = fit_thermal(B, temp, ids=W.LAYOUT.ids, noise=W.LAYOUT.noise, t_ref=W.T_REF)
    assert th.degree == 2 and th.t_ref == 25.0
    assert th.t_min == pytest.approx(temp.min()) and th.t_max == pytest.approx(temp.max())
    np.testing.assert_allclose(th.coef, coef, atol=0.005e-6)  # µT/°C against up to 2.5 µT/°C
    assert th.residual_rms.max() < 0.05e-6


def test_with_the_layout_noise_the_drift_is_removed_to_within_it():
    coef, temp, B = _warmup()
    th = fit_thermal(B, temp, ids=W.LAYOUT.ids, noise=W.LAYOUT.noise)  # t_ref: the first row's median, ≈ 25 °C
    assert abs(th.t_ref - 25.0) < 0.3
    # the drift relative to t_ref at the warm end: what the correction must get right
    T = np.full((1, W.N), 35.0)
    true = W.field(1, T, coef, noise=0) - W.field(1, np.full((1, W.N), th.t_ref), coef, noise=0)
    err = th.drift(T) - true[0]
    assert np.abs(true).max() > 20e-6  # the drift is well above the noise ...
    # ... and the fit within a third of one reading's noise (1.5 µT X/Y) at the span's end, where it is least sure
    assert np.sqrt(np.mean(err**2)) < 0.5e-6
    # the residual is the noise: the drift model explains the rest
    np.testing.assert_allclose(np.sqrt(np.mean(th.residual_rms**2, axis=0)), W.LAYOUT.noise[0], rtol=0.1)


def test_correct_subtracts_the_drift_and_holds_it_outside_the_span():
    coef, temp, B = _warmup(noise=0.01)
    th = fit_thermal(B, temp, ids=W.LAYOUT.ids, t_ref=W.T_REF)
    corrected = th.correct(B, temp)
    np.testing.assert_allclose(corrected, np.broadcast_to(W.EARTH, B.shape), atol=0.1e-6)
    hot = np.full(W.N, 50.0)  # beyond t_max: the drift at t_max, not the polynomial's extrapolation
    np.testing.assert_allclose(th.drift(hot), th.drift(np.full(W.N, th.t_max)))
    cold = np.full(W.N, 0.0)
    np.testing.assert_allclose(th.drift(cold), th.drift(np.full(W.N, th.t_min)))
    unknown = np.full(W.N, np.nan)  # no temperature yet: uncorrected
    assert not th.drift(unknown).any()
    t = np.array([[np.nan, 30.0, 50.0, 0.0]])
    assert th.outside(t) == (1, 2)


def test_the_degree_follows_the_span():
    _, temp, B = _warmup(t1=25.0 + QUAD_SPAN_C - 1.5)  # 3.5 °C (+-0.3 per sensor): linear
    assert fit_thermal(B, temp, ids=W.LAYOUT.ids).degree == 1
    _, temp, B = _warmup(t1=25.0 + QUAD_SPAN_C + 1)
    assert fit_thermal(B, temp, ids=W.LAYOUT.ids).degree == 2
    assert fit_thermal(B, temp, ids=W.LAYOUT.ids, degree=1).degree == 1


def test_a_linear_drift_fitted_linear_over_a_short_warm_up():
    coef = W.drift_coefficients(2)
    coef[..., 1] = 0
    temp = W.temperatures(F, 25.0, 28.0, 2)
    B = W.field(F, temp, coef, seed=2, noise=0.01)
    th = fit_thermal(B, temp, ids=W.LAYOUT.ids, t_ref=25.0)
    assert th.degree == 1
    np.testing.assert_allclose(th.coef[..., 0], coef[..., 0], atol=0.005e-6)


@pytest.mark.parametrize(
    ("case", "words"),
    [
        ("few", f"a thermal fit needs at least {MIN_FRAMES}"),
        ("narrow", "the temperature spans only"),
        ("no_temperature", "rows with every sensor valid and a temperature"),
        ("magnet", "Was a magnet near the array?"),
        ("held", "distinct temperature readings"),
    ],
)
def test_refusals(case, words):
    coef, temp, B = _warmup()
    if case == "few":
        temp, B = temp[: MIN_FRAMES - 1], B[: MIN_FRAMES - 1]
    elif case == "narrow":
        temp = W.temperatures(F, 25.0, 26.0, 1)
    elif case == "no_temperature":
        temp = np.full_like(temp, np.nan)
    elif case == "magnet":
        B = B + W.predict(W.LAYOUT.positions, W.LAYOUT.rotations, *W.magnet_poses(F, 1), W.LAYOUT.moment)
    elif case == "held":
        temp = np.repeat(temp[::200], 200, axis=0)  # three readings, held
    with pytest.raises(InputError, match=words):
        fit_thermal(B, temp, ids=W.LAYOUT.ids, noise=W.LAYOUT.noise, source="warm.mlrec")


def test_a_still_magnet_is_no_drift():
    """A magnet parked during the whole warm-up adds a constant field: the constant is the background's, not
    the drift's (nothing refused, the coefficients unchanged)."""
    coef, temp, B = _warmup(noise=0.01)
    pos, axis = W.magnet_poses(1, 4)
    still = B + W.predict(W.LAYOUT.positions, W.LAYOUT.rotations, pos, axis, W.LAYOUT.moment)
    th = fit_thermal(still, temp, ids=W.LAYOUT.ids, noise=W.LAYOUT.noise, t_ref=25.0)
    np.testing.assert_allclose(th.coef, coef, atol=0.005e-6)


def test_the_file_round_trips(tmp_path):
    coef, temp, B = _warmup()
    th = fit_thermal(B, temp, ids=W.LAYOUT.ids)
    path = tmp_path / "thermal.toml"
    dump_thermal(th, path)
    back = load_thermal(path, W.LAYOUT)
    assert isinstance(back, ThermalDrift)
    assert (back.degree, back.frames) == (th.degree, th.frames)
    assert back.t_min == pytest.approx(th.t_min, abs=1e-4) and back.t_max == pytest.approx(th.t_max, abs=1e-4)
    np.testing.assert_allclose(back.coef, th.coef, rtol=1e-5, atol=1e-15)
    np.testing.assert_allclose(back.residual_rms, th.residual_rms, atol=1e-10)
    np.testing.assert_allclose(back.correct(B, temp), th.correct(B, temp), atol=1e-10)


@pytest.mark.parametrize(
    ("edit", "words"),
    [
        (lambda s: s.replace('"magloc-thermal"', '"magloc-background"'), 'input format must be "magloc-thermal"'),
        (lambda s: s.replace("degree = 2", "degree = 3"), "input degree must be 1 or 2"),
        (lambda s: s.replace("t_max = ", "t_max = -1000.0 #"), "t_min must not exceed t_max"),
        (lambda s: s.replace("id = 3\n", "id = 99\n"), "sensor.*99.*is not in the layout"),
        (
            lambda s: s.split("[[sensor]]")[0] + "[[sensor]]" + "[[sensor]]".join(s.split("[[sensor]]")[2:]),
            r"no x for sensor id\(s\) \[0\]",
        ),
        (lambda s: s.replace("x = [", "x = [1.0, ", 1), "must be a list of 2 finite numbers"),
        (lambda s: "\x00\xff" + s, "not"),
    ],
)
def test_a_bad_file_is_a_clear_error(tmp_path, edit, words):
    coef, temp, B = _warmup()
    path = tmp_path / "thermal.toml"
    dump_thermal(fit_thermal(B, temp, ids=W.LAYOUT.ids), path)
    path.write_text(edit(path.read_text()))
    with pytest.raises(InputError, match=words):
        load_thermal(path, W.LAYOUT)
