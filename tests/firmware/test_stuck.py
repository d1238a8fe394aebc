"""A stuck bus on the virtual board, as machine.I2C meets it: every transfer waits the port's 50 ms timeout while a
device holds a line low, and nothing but the master clears it (emu.VirtualI2C). The firmware clocks a held SDA out,
resets the muxes if a RESET pin is wired, and says so in one BUS_STUCK event (protocol/SPEC.md §3.3)."""

import pytest
from test_vboard import CYCLE_US, FIELDS, S

from helpers.firmware import P, base_config, expected_counts

T = S + 40 * CYCLE_US  # the fault, after some good cycles


def cfg_with(faults, **over):
    c = base_config(**over)
    c["vboard"] = {"fields": FIELDS, "faults": faults}
    return c


def good(res, f, ids=range(20)):
    return all(f[6][i] == 0 for i in ids) and all(
        res.raw(f, i)
        == (
            expected_counts(FIELDS[str(i)][0]),
            expected_counts(FIELDS[str(i)][1]),
            expected_counts(FIELDS[str(i)][2], z=True),
        )
        for i in ids
    )


@pytest.mark.parametrize("interp", ["micropython", "cpython"])
def test_a_chip_holding_sda_is_clocked_free(vboard, interp):
    # Sensor 6 (channel 1) holds SDA as a chip whose read was cut off mid-byte. The next transfer on its
    # channel waits the 50 ms timeout; nine SCL clocks free it; the stream goes on, nobody lost.
    res = vboard(cfg_with([{"t_us": T, "op": "stuck", "sensor": 6}]), T + 400_000, cpython=interp == "cpython")
    ev = res.events_of(P.EV_BUS_STUCK)
    assert [(e[1], e[2]) for e in ev] == [(1, "bus stuck: cleared by 9 SCL clocks")]
    assert not res.events_of(P.EV_SENSOR_LOST)
    after = [f for f in res.data if f[3] > T - CYCLE_US]  # from the cycle under way at T
    bad = [k for k, f in enumerate(after) if not good(res, f)]
    assert len(bad) == 1 and all(s & P.ST_MISSING for s in after[bad[0]][6])  # the cycle that hit the timeout
    k = bad[0]
    # One timeout, not one per transfer: that cycle lasted about 50 ms, and the next one started right after
    assert 50_000 < after[k][4] < 50_000 + CYCLE_US
    assert after[k + 1][3] - after[k][3] < 50_000 + 2 * CYCLE_US
    assert len(after) > (400_000 - 50_000) // CYCLE_US - 8


def test_a_held_scl_behind_a_mux_is_cut_off_by_its_reset_pin(vboard):
    # Sensor 10 (channel 2) holds SCL for ever: clocks cannot help. The muxes' RESET (mux_reset_pin wired)
    # cuts it off; its channel's four sensors leave the scan, the other sixteen stream on.
    res = vboard(cfg_with([{"t_us": T, "op": "stuck_scl", "sensor": 10}], mux_reset_pin=6, retry_every=20), T + 800_000)
    ev = res.events_of(P.EV_BUS_STUCK)
    assert ev and ev[0][1] == 2 and ev[0][2] == "bus stuck: cleared by the mux reset; held behind 70/2"
    assert all(e[1] == 2 for e in ev)  # every later probe of the channel finds it held and cuts it off again
    assert len(ev) <= 1 + 800_000 // (20 * CYCLE_US)  # at most one per retry_every cycles
    lost = sorted(e[1] for e in res.events_of(P.EV_SENSOR_LOST))
    assert lost == [8, 9, 10, 11]
    after = [f for f in res.data if f[3] > T + 60_000]
    others = [i for i in range(20) if not 8 <= i <= 11]
    ok = [f for f in after if good(res, f, others)]
    assert len(ok) >= len(after) - 2 * len(ev) and len(ok) > 60
    assert all(f[6][i] & P.ST_MISSING for f in after for i in range(8, 12))


def test_a_bus_nothing_clears_is_down_and_the_stream_goes_on(vboard):
    # SCL held and no RESET pin: one BUS_STUCK 0; the board keeps streaming (every sensor MISSING, a cycle
    # of 10 ms without bus traffic), trying again every retry_every cycles without a timeout each cycle.
    res = vboard(cfg_with([{"t_us": T, "op": "stuck_scl", "sensor": 10}], retry_every=20), T + 800_000)
    ev = res.events_of(P.EV_BUS_STUCK)
    assert [(e[1], e[2]) for e in ev] == [(0, "bus stuck: SCL held, not cleared")]
    after = [f for f in res.data if f[3] > T + 60_000]
    assert all(all(s & P.ST_MISSING for s in f[6]) for f in after)
    assert len(after) > 60  # about 10 ms a cycle (the timeouts of the first cycle aside)
    assert not res.events_of(P.EV_SENSOR_LOST)


def test_a_held_sda_that_fails_fast_with_eio_is_found_by_the_failed_mux_write(vboard):
    # As the rp2 controller may report a held SDA: a lost arbitration (EIO) at once, no timeout. The mux write
    # fails, the firmware reads the lines (SDA low) and clocks it free.
    c = cfg_with([{"t_us": T, "op": "stuck", "sensor": 6}])
    c["vboard"]["stuck_eio"] = True
    res = vboard(c, T + 300_000)
    assert [e[1] for e in res.events_of(P.EV_BUS_STUCK)] == [1]
    assert res.events_of(P.EV_MUX_ERROR)  # what the failed write looked like
    after = [f for f in res.data if f[3] > T + 30_000]
    assert len(after) > 20 and all(good(res, f) for f in after)


def test_a_bus_stuck_at_boot_is_cleared_before_the_scan(vboard):
    c = base_config()
    c["vboard"] = {"fields": FIELDS, "stuck": True}  # SDA held on the main bus from power-up
    res = vboard(c, 400_000)
    assert [e[1] for e in res.events_of(P.EV_BUS_STUCK)] == [1]
    scan = res.events_of(P.EV_SCAN)
    assert scan and scan[0][2].startswith("20 of 20 found")
    assert res.data and good(res, res.data[-1])
    assert not res.events_of(P.EV_SENSOR_LOST)


def test_pin_bus_ctl_clocks_until_sda_is_released(monkeypatch):
    # firmware/busclear.PinBusCtl on a fake machine.Pin: a device holds SDA until it has seen 5 falling edges of
    # SCL; the clearing stops clocking once SDA reads high, ends with a STOP, and hands the pins back to I2C.
    from helpers.firmware import FW

    monkeypatch.syspath_prepend(str(FW))
    import busclear

    class Wire:
        def __init__(self):
            self.level = {4: 0, 5: 1}  # GPIO 4 SDA (held), 5 SCL
            self.falls = 0
            self.log = []

    w = Wire()

    class Pin:
        IN, OPEN_DRAIN = 0, 1

        def __init__(self, n, mode, value=None):
            self.n = n
            w.log.append(("mode", n, mode))
            if value is not None:
                self.value(value)

        def value(self, v=None):
            if v is None:
                return w.level[self.n]
            if self.n == 5 and w.level[5] and not v:
                w.falls += 1
                if w.falls >= 5:
                    w.level[4] = 1  # the holder finished its byte
            if self.n == 5 or w.falls >= 5 or not v:
                w.level[self.n] = v
            w.log.append(("set", self.n, v))

    class Machine:
        pass

    Machine.Pin = Pin

    class Time:
        @staticmethod
        def sleep_us(us):
            pass

    rebuilt = []
    cfg = {"i2c": {"id": 0, "scl": 5, "sda": 4, "freq": 400000}, "mux_reset_pin": None}
    ctl = busclear.PinBusCtl(cfg, rebuilt.append, Machine, Time)
    assert ctl.lines() == 1  # SDA low, SCL high
    ctl.clock_out()
    assert w.falls == 6  # five clocks freed it, the sixth falling edge is the STOP's set-up
    assert ctl.lines() == 0
    assert len(rebuilt) == 3  # the I2C set up again after each use of the pins
    assert ctl.reset_muxes() is False  # no RESET pin wired
    cfg["mux_reset_pin"] = 6
    w.level[6] = 1
    assert busclear.PinBusCtl(cfg, rebuilt.append, Machine, Time).reset_muxes() is True
    assert [e for e in w.log if e[1] == 6] == [("mode", 6, 1), ("set", 6, 0), ("set", 6, 1)]
