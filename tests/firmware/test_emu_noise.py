"""The emulator's noise is the datasheet's (magloc.noise, per axis and setting), unbiased, and allocation-free
integer arithmetic."""

import numpy as np
import pytest

from helpers.firmware import FW, VB


@pytest.fixture
def emu(monkeypatch):
    monkeypatch.syspath_prepend(str(VB))
    monkeypatch.syspath_prepend(str(FW))
    import emu

    return emu


@pytest.mark.parametrize(("osr", "df"), [(0, 2), (0, 7), (2, 4)])
def test_noise_is_zero_mean_with_the_datasheet_sigma_per_axis(emu, osr, df):
    from magloc.noise import chip_noise
    from magloc.vboard.world import noise_table_nt

    spec = emu.ChipSpec()
    spec.noise_nt = noise_table_nt()
    chip = emu.MLX90393Emu(0x0C, 0, emu.StaticFields(1), spec, seed=7)
    chip.regs[2] = osr | (df << 2)
    want = chip_noise(osr, df) * 1e9  # nT RMS (x, y, z)
    x = np.array([[chip.rng.gauss(spec.noise_nt[osr][df][a]) for a in range(3)] for _ in range(6000)], float)
    assert np.all(np.abs(x.mean(axis=0)) < want * 0.05)  # 3.9 standard errors
    assert x.std(axis=0) == pytest.approx(want, rel=0.05)
    assert want[2] > 1.4 * want[0]  # Z is the noisier axis (Figure 3 vs Figure 2)


def test_virtual_board_with_datasheet_noise(tmp_path):
    from magloc.noise import noise_table
    from magloc.vboard.board import VirtualBoard

    vb = VirtualBoard.create(tmp_path, noise_nt="datasheet", start=False)
    t = np.array(vb.world["noise_table_nt"])
    assert t.shape == (4, 8, 3) and np.allclose(t, noise_table() * 1e9, atol=0.5)
    assert "noise_table_nt" in vb.boot_line() and "noise_nt'" not in vb.boot_line()
