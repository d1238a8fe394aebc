"""The datasheet noise table (magloc.noise): values read off Figures 2/3, interpolation, filtering."""

import numpy as np
import pytest

from magloc import noise as N
from magloc.errors import InputError
from magloc.sim import sensor as mlx

UT = 1e-6


@pytest.mark.parametrize(("df", "xy_mg"), sorted(N.XY_OSR0_MG.items()))
def test_osr0_points_are_the_figure_readings(df, xy_mg):
    s = N.chip_noise(0, df)
    assert s[0] == s[1] == pytest.approx(xy_mg * 1e-7, rel=1e-12)


def test_known_points_in_microtesla():
    np.testing.assert_allclose(N.chip_noise(0, 2) / UT, [3.0, 3.0, 4.6])
    np.testing.assert_allclose(N.chip_noise(0, 7) / UT, [0.6, 0.6, 0.9])


def test_interpolated_points_lie_between_neighbours():
    # DIG_FILT 1 and 3 were not read: log-log interpolation between the neighbours (n = 3, 4, 6 and 6, 10, 18)
    assert N.chip_noise(0, 1)[0] == pytest.approx(5.1e-6 * (30 / 51) ** (np.log(4 / 3) / np.log(2)))
    assert 1.6e-6 < N.chip_noise(0, 3)[0] < 3.0e-6


def test_monotonic_in_conversion_time_and_same_curve_for_all_osr():
    t = N.noise_table()  # (4, 8, 3)
    assert t.shape == (4, 8, 3)
    assert np.all(np.diff(t, axis=1) < 0) and np.all(np.diff(t, axis=0) < 0)
    # equal conversion time -> equal noise: OSR 1 / DF 0 has n = 6, like OSR 0 / DF 2
    np.testing.assert_allclose(N.chip_noise(1, 0), N.chip_noise(0, 2))
    # beyond the last reading (n = 130) white noise: OSR 3 / DF 7 is n = 1040, 8x longer -> /sqrt(8)
    np.testing.assert_allclose(N.chip_noise(3, 7), N.chip_noise(0, 7) / np.sqrt(8))


def test_z_over_xy_ratio():
    r = N.noise_table()[..., 2] / N.noise_table()[..., 0]
    assert np.all((r > 1.45) & (r < 1.55))
    assert N.chip_noise(0, 2)[2] / N.chip_noise(0, 2)[0] == pytest.approx(46 / 30)


def test_filtered_noise_adds_quantization_and_divides_by_sqrt_window():
    raw = N.chip_noise(0, 2)
    np.testing.assert_allclose(N.filtered_noise(0, 2, 4), raw / 2)
    lsb = np.array([0.15, 0.15, 0.242]) * UT
    want = np.sqrt((raw**2 + lsb**2 / 12) / 4 + lsb**2 * 15 / (12 * 16))
    np.testing.assert_allclose(N.filtered_noise(0, 2, 4, lsb), want)


def test_simulated_filtered_readings_match_filtered_noise():
    cfg = mlx.SensorConfig(gain_sel=7, res=2, osr=0, dig_filt=5)  # LSB 0.6 µT against 1.15 µT noise
    rng = np.random.default_rng(4)
    w = 4
    counts = mlx.measure(np.full((60000, 3), 7.7), cfg, rng)
    filt = mlx.moving_average(counts, w)[w - 1 :: w]
    rms = (filt * cfg.sensitivity).std(axis=0)
    want = N.filtered_noise(0, 5, w, cfg.sensitivity * UT) / UT
    assert rms == pytest.approx(want, rel=0.03)


def test_simulator_default_is_the_datasheet_table():
    cfg = mlx.SensorConfig(osr=0, dig_filt=2)
    np.testing.assert_allclose(cfg.sigma_ut, N.chip_noise(0, 2) / UT)
    assert "Rev003" in cfg.noise.source


@pytest.mark.parametrize(("osr", "df", "w"), [(4, 0, 1), (0, 8, 1), (0, 2, 0), (0, 2, 65), (True, 2, 1), (0.5, 2, 1)])
def test_bad_settings_are_refused(osr, df, w):
    with pytest.raises(InputError):
        N.filtered_noise(osr, df, w)
