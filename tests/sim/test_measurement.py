"""The MLX90393 measurement model and the firmware filter, checked exactly."""

import numpy as np
import pytest

from magloc.errors import InputError
from magloc.sim import sensor as mlx


@pytest.mark.parametrize("gain_sel", range(8))
@pytest.mark.parametrize("res", range(4))
def test_sensitivity_closed_form(gain_sel, res):
    got = mlx.sensitivity_ut(gain_sel, res)
    f = mlx.GAIN_FACTOR[gain_sel] * 2**res
    assert got.tolist() == pytest.approx([0.150 * f, 0.150 * f, 0.242 * f], rel=1e-12)


def test_sensitivity_table_spot_values():
    # docs/hardware.md §5 table: GAIN_SEL 0, RES 3 = 6.009 / 9.680; GAIN_SEL 5, RES 2 = 1.001 / 1.613
    assert mlx.sensitivity_ut(0, 3)[[0, 2]] == pytest.approx([6.0, 9.68], abs=0.01)
    assert mlx.sensitivity_ut(5, 2)[[0, 2]] == pytest.approx([1.0002, 1.6137], abs=1e-3)


def test_quantize_rounds_to_nearest_count():
    cfg = mlx.SensorConfig(gain_sel=7, res=(0, 1, 2))
    lsb = cfg.sensitivity  # 0.15, 0.30, 0.242*4
    field = np.array([[3.4 * lsb[0], -2.6 * lsb[1], 10.49 * lsb[2]], [2.5 * lsb[0], -2.5 * lsb[1], 0]])
    assert mlx.quantize(field, cfg).tolist() == [[3, -3, 10], [3, -2, 0]]  # halves up, like the emulator


@pytest.mark.parametrize(
    ("res", "lo", "hi"), [(0, -32768, 32767), (1, -32768, 32767), (2, -22000, 22000), (3, -11000, 11000)]
)
def test_saturation_rails_by_res(res, lo, hi):
    cfg = mlx.SensorConfig(gain_sel=0, res=res)
    big = 1e9 * np.ones((1, 3))
    assert mlx.quantize(big, cfg).tolist() == [[hi] * 3]
    assert mlx.quantize(-big, cfg).tolist() == [[lo] * 3]
    # just inside the rail stays exact
    inside = (hi - 1) * cfg.sensitivity
    assert mlx.quantize(inside[None], cfg).tolist() == [[hi - 1] * 3]


def test_word_encoding_round_trip():
    counts = np.array([[-32768, 0, 32767], [-5, 7, 1234]])
    for res in range(2):
        w = mlx.encode_word(counts, res)
        assert np.all((w >= 0) & (w <= 65535))
        assert mlx.decode_word(w, res).tolist() == counts.tolist()
    inside = np.array([[-22000, 0, 22000], [-5, 7, 1234]])
    assert mlx.decode_word(mlx.encode_word(inside, 2), 2).tolist() == inside.tolist()
    assert mlx.encode_word(np.array([[0, -1, 1]]), 2).tolist() == [[32768, 32767, 32769]]
    assert mlx.encode_word(np.array([[0, -1, 1]]), 3).tolist() == [[16384, 16383, 16385]]


def test_moving_average_rounds_half_up():
    rng = np.random.default_rng(3)
    x = rng.integers(-40000, 40000, size=(50, 4, 3))
    for w in (1, 2, 3, 4, 7, 16):
        got = mlx.moving_average(x, w)
        for t in range(50):
            lo = max(0, t - w + 1)
            n = t + 1 - lo
            want = (x[lo : t + 1].sum(axis=0) + n // 2) // n  # numpy // floors like Python
            assert np.array_equal(got[t], want)
    assert mlx.moving_average(np.array([-1, -2]), 2).tolist() == [-1, -1]  # (-3 + 1) // 2 = -1
    assert mlx.moving_average(np.array([1, 2]), 2).tolist() == [1, 2]  # (3 + 1) // 2 = 2


def test_noise_rms_follows_table():
    cfg = mlx.SensorConfig(osr=1, dig_filt=3, noise=mlx.NoiseTable.constant(1.5, 3.0))
    rng = np.random.default_rng(0)
    lsb = cfg.sensitivity
    counts = mlx.measure(np.zeros((40000, 3)), cfg, rng)
    rms = (counts * lsb).std(axis=0)
    want = np.sqrt(np.array([1.5, 1.5, 3.0]) ** 2 + lsb**2 / 12)
    assert rms == pytest.approx(want, rel=0.02)


def test_effective_noise_of_filtered_reading_matches_simulation():
    cfg = mlx.SensorConfig(noise=mlx.NoiseTable.constant(0.3))  # ≥ 1 LSB, where the formula holds
    rng = np.random.default_rng(1)
    w = 4
    counts = mlx.measure(np.full((80000, 3), 12.3), cfg, rng)
    filt = mlx.moving_average(counts, w)[w - 1 :: w]  # independent windows
    rms = (filt * cfg.sensitivity).std(axis=0)
    assert rms == pytest.approx(mlx.effective_noise_ut(cfg, w), rel=0.03)


@pytest.mark.parametrize(
    "kw",
    [{"gain_sel": 8}, {"res": (0, 4, 0)}, {"osr": 0, "dig_filt": 1}, {"osr": 1, "dig_filt": 0}, {"res": 1.5}],
)
def test_bad_settings_are_refused(kw):
    with pytest.raises(InputError):
        mlx.SensorConfig(**kw)


def test_same_sensitivity_rails_and_rounding_as_the_virtual_board():
    emu = pytest.importorskip("magloc.vboard.mp.emu")
    for g in range(8):
        for r in range(4):
            # the emulator converts with the datasheet's Table 14 (3 digits); the closed form agrees within them
            want = [emu.SENS_XY_NT[g] * 2**r * 1e-3] * 2 + [emu.SENS_Z_NT[g] * 2**r * 1e-3]
            assert mlx.sensitivity_ut(g, r).tolist() == pytest.approx(want, rel=3e-3)
    for r in range(4):
        lo, hi = mlx.count_limits(r)
        assert hi[0] == emu._USABLE[r] and lo[0] == -emu._USABLE[r] - (1 if r <= 1 else 0)
