"""firmware/mlx90393.py against the emulated chip: the one bounded retry of every command, WR included."""

import pytest

from helpers.firmware import FW, VB


@pytest.fixture
def mods(monkeypatch):
    monkeypatch.syspath_prepend(str(FW))
    monkeypatch.syspath_prepend(str(VB))
    import emu
    import mlx90393

    return emu, mlx90393


class Flaky:
    """A bus that fails the next ``fail`` transfers (any kind) with EIO, then passes them on."""

    def __init__(self, bus):
        self.bus = bus
        self.fail = 0
        self.calls = 0

    def _maybe(self):
        self.calls += 1
        if self.fail:
            self.fail -= 1
            raise OSError(5)

    def readfrom_mem_into(self, addr, memaddr, buf, addrsize=8):
        self._maybe()
        return self.bus.readfrom_mem_into(addr, memaddr, buf, addrsize=addrsize)

    def writeto(self, addr, buf, stop=True):
        self._maybe()
        return self.bus.writeto(addr, buf, stop)

    def readfrom_into(self, addr, buf, stop=True):
        self._maybe()
        return self.bus.readfrom_into(addr, buf, stop)


def rig(emu, mlx90393, retries):
    clock = emu.VirtualClock()
    bus = emu.VirtualI2C(clock)
    chip = emu.MLX90393Emu(0x0C, 0, emu.StaticFields(1))
    bus.add(chip)
    flaky = Flaky(bus)
    return flaky, chip, mlx90393.MLX90393(flaky, 0x0C, retries)


@pytest.mark.parametrize("kind", ["rr", "wr", "nop"])
def test_every_command_is_retried_once_then_raises(mods, kind):
    emu, mlx90393 = mods
    flaky, chip, drv = rig(emu, mlx90393, retries=1)
    drv.nop()  # the RS of the power-on
    op = {
        "rr": lambda: drv.read_reg(2),
        "wr": lambda: drv.write_reg(2, 0x0008),
        "nop": drv.nop,
    }[kind]
    flaky.fail = 1
    op()  # one failure: the retry carries it
    if kind == "wr":
        assert chip.regs[2] == 0x0008
    flaky.fail = 2
    with pytest.raises(OSError):
        op()  # two failures: bounded, the error reaches the caller
    assert flaky.fail == 0


def test_no_retry_with_retries_0(mods):
    emu, mlx90393 = mods
    flaky, chip, drv = rig(emu, mlx90393, retries=0)
    flaky.fail = 1
    with pytest.raises(OSError):
        drv.write_reg(2, 0x0008)
    assert chip.regs[2] == 0


def test_sensitivity_constants_are_nt_per_lsb(mods):
    # 0.150 / 0.242 µT per LSB at gain 1x, RES 0 (Rev003 Table 14): the names say nT, the values are nT.
    _, mlx90393 = mods
    assert (mlx90393.BASE_NT_XY, mlx90393.BASE_NT_Z) == (150, 242)
    assert mlx90393.lsb_pt(7, 0, False) == 150_000  # pT
    assert mlx90393.lsb_pt(0, 3, True) == 242 * 5000 * 8
