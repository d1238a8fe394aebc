"""Emulator and driver behaviour at register level (CPython, in-process)."""

import pytest

from fwhelpers import FW, VB


@pytest.fixture
def mods(monkeypatch):
    monkeypatch.syspath_prepend(str(FW))
    monkeypatch.syspath_prepend(str(VB))
    import emu
    import mlx90393
    import tca9548a

    return emu, mlx90393, tca9548a


def rig(emu, n=2, freq=400000):
    clock = emu.VirtualClock()
    bus = emu.VirtualI2C(clock, freq, log_limit=1000)
    f = emu.StaticFields(n)
    mux = emu.TCA9548AEmu(0x70)
    bus.add(mux)
    chips = []
    for i in range(n):
        c = emu.MLX90393Emu(0x0C, i, f)
        bus.add(c, mux, i)  # same address on two channels
        chips.append(c)
    return clock, bus, f, mux, chips


def test_status_rules_and_timing(mods):
    emu, mlx, _ = mods
    clock, bus, f, mux, chips = rig(emu, 1)
    f.set(0, 15000, -3000, 24200)
    bus.writeto(0x70, b"\x01")
    d = mlx.MLX90393(bus, 0x0C, retries=0)
    assert d.exit_mode() & mlx.ST_RS  # first status after power-on has RS ...
    assert not d.exit_mode() & mlx.ST_RS  # ... and only the first
    assert d.reset() & mlx.ST_RS
    d.configure(7, [0, 0, 0], 0, 2)
    assert d.read_measurement() & mlx.ST_ERROR  # nothing measured: ERROR
    d.start_measurement()
    assert d.read_measurement() & mlx.ST_ERROR  # before the conversion is done
    clock.sleep_us(mlx.tconv_us(0, 2))
    st = d.read_measurement()
    assert not st & mlx.ST_ERROR and st & 3 == 2
    assert (d.x, d.y, d.z) == (100, -20, 100)
    assert d.read_measurement() & mlx.ST_ERROR  # the same measurement read twice


def test_bus_time_and_nack(mods):
    emu, mlx, _ = mods
    clock, bus, f, mux, chips = rig(emu, 1)
    t0 = clock.t_ns
    bus.writeto(0x70, b"\x01")  # S + 2 bytes + P = 20 clocks at 2.5 µs
    assert clock.t_ns - t0 == 20 * 2500
    b = bytearray(7)
    t0 = clock.t_ns
    bus.readfrom_mem_into(0x0C, 0x4E, b)  # S addr cmd Sr addr 7 bytes P = 93 clocks
    assert clock.t_ns - t0 == 93 * 2500
    with pytest.raises(OSError) as e:
        bus.readfrom_mem_into(0x0D, 0x4E, b)
    assert e.value.args[0] == 19
    chips[0].present = False
    with pytest.raises(OSError):
        bus.readfrom_mem_into(0x0C, 0x80, bytearray(1))


def test_mux_isolation_and_collision(mods):
    emu, mlx, tca = mods
    clock, bus, f, mux, chips = rig(emu, 2)
    f.set(0, 1500, 0, 0)
    f.set(1, 3000, 0, 0)
    ms = tca.MuxSet(bus, [0x70])
    ms.get(0x70).start()
    assert mux.mask == 0
    drivers = []
    for ch in range(2):
        ms.select(0x70, ch)
        assert mux.mask == 1 << ch
        d = mlx.MLX90393(bus, 0x0C)
        d.exit_mode()
        d.reset()
        d.configure(7, [0, 0, 0], 0, 2)
        d.start_measurement()
        drivers.append(d)
    clock.sleep_us(3000)
    for ch, want in ((0, 10), (1, 20)):
        ms.select(0x70, ch)
        drivers[ch].read_measurement()
        assert drivers[ch].x == want
    n = mux.n_writes
    ms.select(0x70, 1)
    assert mux.n_writes == n  # written only on change
    bus.writeto(0x70, b"\x03")  # both channels on: the two 0x0C chips answer together
    b = bytearray(3)
    bus.readfrom_mem_into(0x0C, 0x5000, b, addrsize=16)
    assert b[1:] == bytes([0x60 & 0x60, 0x7C])  # wired-AND of identical registers


def test_rmw_keeps_reserved_bits_and_refuses_forbidden(mods):
    emu, mlx, _ = mods
    clock, bus, f, mux, chips = rig(emu, 1)
    bus.writeto(0x70, b"\x01")
    d = mlx.MLX90393(bus, 0x0C)
    d.configure(3, [1, 1, 2], 2, 5, osr2=3)
    r = chips[0].regs
    assert r[0] == (0x607C & ~0x7F) | (3 << 4) | 0xC
    assert r[2] == 0xA000 | 2 | (5 << 2) | (1 << 5) | (1 << 7) | (2 << 9) | (3 << 11)
    for osr, df in ((0, 0), (0, 1), (1, 0)):
        with pytest.raises(ValueError):
            d.configure(7, [0, 0, 0], osr, df)
    assert mlx.tconv_us(3, 7) == 816 + 3 * (67 + 64 * 8 * 130)


@pytest.mark.parametrize("res", [0, 1, 2, 3])
def test_encoding_and_saturation_per_res(mods, res):
    emu, mlx, _ = mods
    clock, bus, f, mux, chips = rig(emu, 1)
    bus.writeto(0x70, b"\x01")
    d = mlx.MLX90393(bus, 0x0C)
    d.configure(0, [res, res, res], 0, 2)
    lsb = 150 * 5000 << res
    f.set(0, -1234 * lsb // 1000, 777 * lsb // 1000, 0)
    d.start_measurement()
    clock.sleep_us(3000)
    d.read_measurement()
    assert (d.x, d.y, d.saturated) == (-1234, 777, False)
    chips[0].force_sat = -1
    d.start_measurement()
    clock.sleep_us(3000)
    d.read_measurement()
    assert d.saturated and d.x == mlx.RAIL_LO[res]


def test_field_file_clamp_and_loop(mods, tmp_path):
    emu, _, _ = mods
    p = tmp_path / "f.mlxf"
    emu.write_field_file(str(p), [[(k, -k, 2 * k)] for k in range(3)], 1000)
    ff = emu.FileFields(str(p))
    assert [ff.field(0, 1, t * 1000) for t in range(0, 5000, 1000)] == [0, -1, -2, -2, -2]
    ffl = emu.FileFields(str(p), loop=True)
    assert [ffl.field(0, 2, t * 1000) for t in range(0, 5000, 1000)] == [0, 2, 4, 0, 2]
    ff.close()
    ffl.close()
