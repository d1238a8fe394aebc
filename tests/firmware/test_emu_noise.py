"""The emulator's Gaussian noise is unbiased with the configured σ (a bias would read as a field)."""

import numpy as np

from fwhelpers import VB


def test_noise_is_zero_mean_with_configured_sigma(monkeypatch):
    monkeypatch.syspath_prepend(str(VB))
    import emu

    chip = emu.MLX90393Emu(0x0C, 0, emu.StaticFields(1), noise_nt=500, seed=7)
    x = np.array([chip._noise() for _ in range(20000)], float)
    assert abs(x.mean()) < 500 * 0.03  # 3 standard errors is 500 * 3 / sqrt(20000) = 10.6 nT
    assert 0.95 * 500 < x.std() < 1.05 * 500
