"""The emulated chips against the datasheet (MLX90393 Rev003, TCA9548A SCPS207F), at register level,
in-process under CPython. Expected values are the datasheet's numbers, written out here, never the
firmware's formulas."""

import pytest

from helpers.firmware import FW, VB, expected_counts


@pytest.fixture
def mods(monkeypatch):
    monkeypatch.syspath_prepend(str(FW))
    monkeypatch.syspath_prepend(str(VB))
    import emu
    import mlx90393
    import tca9548a

    return emu, mlx90393, tca9548a


def rig(emu, n=2, freq=400000, spec=None):
    clock = emu.VirtualClock()
    bus = emu.VirtualI2C(clock, freq, log_limit=1000)
    f = emu.StaticFields(n)
    mux = emu.TCA9548AEmu(0x70)
    bus.add(mux)
    chips = []
    for i in range(n):
        c = emu.MLX90393Emu(0x0C, i, f, spec)
        bus.add(c, mux, i)  # same address on two channels
        chips.append(c)
    return clock, bus, f, mux, chips


def cmd(bus, c, n=1, addr=0x0C):
    b = bytearray(n)
    bus.readfrom_mem_into(addr, c, b)
    return b


def wr(bus, reg, v, addr=0x0C):
    bus.writeto(addr, bytes([0x60, v >> 8, v & 0xFF, reg << 2]))
    return cmd_status(bus, addr)


def cmd_status(bus, addr=0x0C):
    b = bytearray(1)
    bus.readfrom_into(addr, b)
    return b[0]


def rr(bus, reg, addr=0x0C):
    b = bytearray(3)
    bus.readfrom_mem_into(addr, (0x50 << 8) | (reg << 2), b, addrsize=16)
    return b[0], (b[1] << 8) | b[2]


def sm_ready_after(clock, bus):
    """SM XYZ, then NOP until SM_MODE clears: the conversion time in µs (resolution: one NOP)."""
    assert not cmd(bus, 0x3E)[0] & 0x10
    t0 = clock.ticks_us()
    while cmd(bus, 0x00)[0] & 0x20:
        clock.sleep_us(1)
    return clock.ticks_diff(clock.ticks_us(), t0)


def test_status_rules(mods):
    emu, _, _ = mods
    clock, bus, f, mux, chips = rig(emu, 1)
    f.set(0, 15000, -3000, 24200)
    bus.writeto(0x70, b"\x01")
    assert cmd(bus, 0x80)[0] & 0x04  # first status after power-on has RS ...
    assert not cmd(bus, 0x80)[0] & 0x04  # ... and only the first
    assert cmd(bus, 0xF0)[0] & 0x04  # RT: RS again
    wr(bus, 2, 0x0002)  # OSR 2 / DF 0 (reg 2 = 0 after power-on is a forbidden pair)
    assert cmd(bus, 0x4E, 7)[0] & 0x10  # nothing measured: ERROR
    assert not cmd(bus, 0x3E)[0] & 0x10
    assert cmd(bus, 0x3E)[0] & 0x10  # SM while SM runs: mode change rejected
    assert cmd(bus, 0x4E, 7)[0] & 0x10  # RM before the conversion is done
    clock.sleep_us(3000)
    b = cmd(bus, 0x4E, 7)
    assert not b[0] & 0x10 and b[0] & 3 == 2  # D1:D0 = 2: 2 + 2*2 = 6 data bytes
    words = [(b[1 + 2 * k] << 8) | b[2 + 2 * k] for k in range(3)]
    assert [w - 65536 if w >= 32768 else w for w in words] == [100, -20, 100]
    assert cmd(bus, 0x4E, 7)[0] & 0x10  # the same measurement read twice


@pytest.mark.parametrize(("osr", "df"), [(0, 2), (3, 7), (1, 4)])
@pytest.mark.parametrize("osc", [900, 1000, 1100])
def test_conversion_time_per_table7_and_own_oscillator(mods, osr, df, osc):
    emu, _, _ = mods
    spec = emu.ChipSpec()
    spec.osc_permille = osc
    clock, bus, f, mux, chips = rig(emu, 1, spec=spec)
    bus.writeto(0x70, b"\x01")
    wr(bus, 2, osr | (df << 2))
    t = sm_ready_after(clock, bus)
    # T_STBY (typ 500 µs, kept in 400..600) + T_ACTIVE 8 µs + 3 x (2 + 2^DF) x 2^OSR x 64 µs, x oscillator
    stby = min(600, max(400, 500 * osc // 1000))
    want = stby + (8 + 3 * (2 + 2**df) * 2**osr * 64) * osc // 1000
    assert want <= t <= want + 110  # + one NOP poll (~100 µs at 400 kHz)


def test_burst_period_rr_refusal_and_no_new_sample(mods):
    emu, _, _ = mods
    clock, bus, f, mux, chips = rig(emu, 1)
    bus.writeto(0x70, b"\x01")
    wr(bus, 2, 0x0002 | (4 << 2))  # OSR 2, DF 4
    wr(bus, 1, (0x7 << 6) | 1)  # BURST_SEL = zyx, BURST_DATA_RATE 1 (20 ms)
    assert cmd(bus, 0x1E)[0] & 0x80  # SB: BURST_MODE
    t_sb = clock.ticks_us()  # the chip got SB about 50 µs before (address + command + status)
    assert rr(bus, 1)[0] & 0x10  # RR is not accepted while burst runs
    core = 8 + 3 * 18 * 4 * 64  # T_ACTIVE + 3 T_CONVM, no T_STBY in burst
    period = core + 20000  # ODR = 1 / (T_CONV_BURST + T_INTERVAL)

    def at(t):
        clock.sleep_us(t - clock.ticks_diff(clock.ticks_us(), t_sb))

    at(core - 300)
    assert cmd(bus, 0x4E, 7)[0] & 0x10  # the first conversion is not done
    at(core + 100)
    assert not cmd(bus, 0x4E, 7)[0] & 0x10  # first sample
    assert cmd(bus, 0x4E, 7)[0] & 0x10  # no new sample yet: ERROR
    at(core + period - 300)
    assert cmd(bus, 0x4E, 7)[0] & 0x10
    at(core + period + 100)
    assert not cmd(bus, 0x4E, 7)[0] & 0x10
    assert cmd(bus, 0xF0)[0] & 0x80  # RT keeps the burst flag ...
    assert not cmd(bus, 0x80)[0] & 0x80  # ... EX leaves burst


def test_bus_time_and_nack(mods):
    emu, _, _ = mods
    clock, bus, f, mux, chips = rig(emu, 1)
    t0 = (clock.us, clock.frac_ns)
    bus.writeto(0x70, b"\x01")  # S + 2 bytes + P = 20 clocks at 2.5 µs
    assert (clock.us, clock.frac_ns) == (t0[0] + 50, 0)
    cmd(bus, 0x4E, 7)  # S addr cmd Sr addr 7 bytes P = 93 clocks = 232.5 µs
    assert (clock.us, clock.frac_ns) == (t0[0] + 282, 500)
    with pytest.raises(OSError) as e:
        cmd(bus, 0x4E, 7, addr=0x0D)
    assert e.value.args[0] == 19  # address NACK: ENODEV
    chips[0].spec.nack = True
    with pytest.raises(OSError) as e:
        cmd(bus, 0x80)
    assert e.value.args[0] == 5  # data NACK: EIO
    chips[0].spec.nack = False
    bus.stuck = True
    with pytest.raises(OSError) as e:
        cmd(bus, 0x80)
    assert e.value.args[0] == 110  # stuck line: ETIMEDOUT


def test_mux_isolation_and_collision(mods):
    emu, mlx, tca = mods
    clock, bus, f, mux, chips = rig(emu, 2)
    f.set(0, 1500, 0, 0)
    f.set(1, 3000, 0, 0)
    ms = tca.MuxSet(bus, [0x70])
    ms.get(0x70).start()
    assert mux.mask == 0
    for ch in range(2):
        ms.select(0x70, ch)
        assert mux.mask == 1 << ch
        wr(bus, 2, 0x0002)
        cmd(bus, 0x3E)
    clock.sleep_us(3000)
    for ch, want in ((0, 10), (1, 20)):
        ms.select(0x70, ch)
        b = cmd(bus, 0x4E, 7)
        assert (b[1] << 8) | b[2] == want
    n = mux.n_writes
    ms.select(0x70, 1)
    assert mux.n_writes == n  # written only on change
    bus.writeto(0x70, b"\x03")  # both channels on: the two 0x0C chips answer together
    st, v = rr(bus, 0)
    assert v == 0x607C  # wired-AND of identical registers


def test_driver_owns_every_bit_and_keeps_reserved(mods):
    emu, mlx, _ = mods
    spec = emu.ChipSpec()
    spec.tcmp_on = True
    clock, bus, f, mux, chips = rig(emu, 1, spec=spec)
    bus.writeto(0x70, b"\x01")
    r = chips[0].regs
    r[0] |= 0x0180  # BIST and Z_SERIES set
    r[1] |= 0x8800  # TRIG_INT_SEL and EXT_TRG set (TCMP_EN is set by the knob)
    r[2] |= 0xE000  # unused bits
    d = mlx.MLX90393(bus, 0x0C)
    before = d.configure(3, [1, 1, 2], 2, 5, osr2=3)
    assert before == (0x61FC, 0x8C00, 0xE000)  # what the chip held
    assert r[0] == 0x6000 | (3 << 4) | 0xC  # reserved 15:9 kept, BIST/Z_SERIES forced 0
    assert r[1] == 0  # TCMP_EN, EXT_TRG, TRIG_INT_SEL, BURST_* all written
    assert r[2] == 2 | (5 << 2) | (1 << 5) | (1 << 7) | (2 << 9) | (3 << 11)
    assert d.regs == (r[0], r[1], r[2])
    for osr, df in ((0, 0), (0, 1), (1, 0)):
        with pytest.raises(ValueError):
            d.configure(7, [0, 0, 0], osr, df)


def measure(emu, bus, clock, f, res, tcmp=False, wrap=False, gain=0, field=(0, 0, 0)):
    f.set(0, *field)
    wr(bus, 0, 0x600C | (gain << 4))
    wr(bus, 1, 0x0400 if tcmp else 0)
    wr(bus, 2, 0x0002 | (res * 0x15) << 5)  # OSR 2 / DF 0, RES x = y = z
    cmd(bus, 0x3E)
    clock.sleep_us(5000)
    b = cmd(bus, 0x4E, 7)
    return [(b[1 + 2 * k] << 8) | b[2 + 2 * k] for k in range(3)]


@pytest.mark.parametrize("res", [0, 1, 2, 3])
def test_output_encoding_and_rails_per_table18(mods, res):
    emu, _, _ = mods
    clock, bus, f, mux, chips = rig(emu, 1)
    bus.writeto(0x70, b"\x01")
    q = 751 << res  # GAIN_SEL 0, Table 14: 0.751 µT/LSB at RES 0
    w = measure(emu, bus, clock, f, res, field=(-1234 * q, 777 * q, 0))
    zero = (0, 0, 0x8000, 0x4000)[res]
    assert w[0] == (zero - 1234) & 0xFFFF and w[1] == zero + 777 and w[2] == zero
    chips[0].force_sat = 1
    w = measure(emu, bus, clock, f, res)
    assert w[0] == zero + (32767, 32767, 22000, 11000)[res]  # usable range of Table 18
    chips[0].force_sat = -1
    w = measure(emu, bus, clock, f, res)
    assert w[0] == (zero - (32768, 32768, 22000, 11000)[res]) & 0xFFFF


def test_tcmp_on_makes_res0_unsigned_and_res0_wrap_knob(mods):
    emu, _, _ = mods
    clock, bus, f, mux, chips = rig(emu, 1)
    bus.writeto(0x70, b"\x01")
    q = 751
    assert measure(emu, bus, clock, f, 0, tcmp=True, field=(-100 * q, 0, 0))[0] == 0x8000 - 100
    f.set(0, 50000 * q, 0, 0)  # 37.6 mT at GAIN 0: beyond 16 bits at RES 0
    assert measure(emu, bus, clock, f, 0, field=(50000 * q, 0, 0))[0] == 32767  # clips
    chips[0].spec.res0_wrap = True
    assert measure(emu, bus, clock, f, 0, field=(50000 * q, 0, 0))[0] == 50000 & 0xFFFF


def test_sensitivity_is_table14(mods):
    emu, _, _ = mods
    clock, bus, f, mux, chips = rig(emu, 1)
    bus.writeto(0x70, b"\x01")
    for gain in (0, 5, 7):
        w = measure(emu, bus, clock, f, 0, gain=gain, field=(40000, -40000, 40000))
        got = [v - 65536 if v >= 32768 else v for v in w]
        assert got == [
            expected_counts(40000, gain),
            expected_counts(-40000, gain),
            expected_counts(40000, gain, z=True),
        ]
    assert (emu.SENS_XY_NT[5], emu.SENS_Z_NT[5]) == (250, 403)


def test_address_by_ordering_code_and_self_reset(mods):
    emu, _, _ = mods
    cfg = {
        "i2c": {"freq": 400000},
        "muxes": [112],
        "sensors": [(0, 112, 0, 12), (1, 112, 0, 13)],
        "vboard": {"chips": {"1": {"code": 3, "self_reset_us": 5000}}},
    }
    board = emu.Board(cfg, emu.VirtualClock())
    assert board.chips[0].addr == 0x0C and board.chips[1].addr == 0x19  # 0x18 + A0
    bus = board.bus
    bus.writeto(0x70, b"\x01")
    assert bus.scan() == [0x0C, 0x19, 0x70]
    cmd(bus, 0x80, addr=0x19)
    assert not cmd(bus, 0x80, addr=0x19)[0] & 0x04
    board.clock.sleep_us(5000)
    assert cmd(bus, 0x80, addr=0x19)[0] & 0x04  # it reset itself: RS


def test_random_clock_per_chip_in_datasheet_range(mods):
    emu, _, _ = mods
    cfg = {
        "i2c": {"freq": 400000},
        "muxes": [],
        "sensors": [(i, 0, 0, 12 + i) for i in range(4)],
        "vboard": {"seed": 3, "chip": {"clock": "random"}},
    }
    osc = [c.spec.osc_permille for c in emu.Board(cfg, emu.VirtualClock()).chips.values()]
    assert all(900 <= o <= 1100 for o in osc) and len(set(osc)) == 4


def test_field_file_clamp_and_loop(mods, tmp_path):
    emu, _, _ = mods
    p = tmp_path / "f.mlxf"
    emu.write_field_file(str(p), [[(k, -k, 2 * k)] for k in range(3)], 1000)
    ff = emu.FileFields(str(p))
    assert [ff.field(0, 1, t) for t in range(0, 5000, 1000)] == [0, -1, -2, -2, -2]
    ffl = emu.FileFields(str(p), loop=True)
    assert [ffl.field(0, 2, t) for t in range(0, 5000, 1000)] == [0, 2, 4, 0, 2]
    ff.close()
    ffl.close()
