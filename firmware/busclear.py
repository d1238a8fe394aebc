"""Clearing a stuck I2C bus on a board: the lines read as GPIO, nine clocks on SCL, the muxes' RESET pin.

A device that lost its place in a transfer (a chip whose read was cut off by a reset of the board, a glitch)
holds SDA low until it gets the clocks to finish its byte; a broken one may hold SCL. Then every transfer waits
machine.I2C's timeout. The I2C bus clear (NXP UM10204 §3.1.16): with SDA released, clock SCL up to nine times
until SDA goes high, then a STOP. A device behind a TCA9548A channel can also be cut off the main bus with the
mux's RESET pin (active low, SCPS207F: every channel deselected), if the board wires it (config
``mux_reset_pin``).

``clear(sc)`` and ``stuck_cycle(sc, ...)`` are the scanner's side (scanner.Scanner, ``sc``): what to do after a
timeout, through ``sc.busctl``. ``PinBusCtl(cfg, make_bus, machine, time)`` is that control on a board:
``machine`` and ``time`` are injected (no hardware at import); the pins are taken as GPIO for the clearing and
handed back with ``make_bus(cfg)``, which on rp2 and esp32 sets up the same I2C object again (machine.I2C(id, ...)
returns the port's one object per id, re-initialised). The virtual board's is emu.BusCtl. All of it runs on the
fault path only; it allocates freely.
"""

import passes
from compat import const

import wire

_HALF_US = const(5)  # half an SCL period of the bit-banged clocks: 100 kHz, Standard mode (any device copes)
_DOWN_US = const(10000)  # a cycle while the bus is down and could not be cleared: no bus traffic, this long


def failed(sc, plan):
    """After a pass with a failed op (Scanner._failed): report a failed mux once per failure run (as
    Scanner._select does), read the lines if due (a held SDA), and forget every mux's channel, deselecting each
    unless the bus is held, so the next select writes it again."""
    res = sc.ctx.res
    last = None  # the sensor of the last sensor op before op k: a mux op that times out found its route held
    for k in range(sc.n_ops):
        r = res[k]
        si = plan[4 * k + 3]
        if r == passes.TIMEOUT:
            sc.stuck = True
            sc.stuck_at = sc.sensors[si] if si != passes.MUX else last if last is not None else sc.route_end
        elif plan[4 * k + 3] == passes.MUX and r != passes.OK and r != passes.SKIP:
            sc._mux_failed(plan[4 * k])  # a mux op's address is its TCA9548A's
        if si != passes.MUX:
            last = sc.sensors[si]
    sc.check_in -= 1
    if not sc.stuck and sc.check_in <= 0:
        # With SDA held the rp2 controller loses the arbitration at once (EIO, not a timeout): a failed pass has
        # the lines read, once every retry_every failed passes (a dead mux or chip fails every cycle till lost).
        sc.check_in = sc.retry_every
        ctl = _ctl(sc)
        if ctl is not None and ctl.lines():
            sc.stuck = True
    if not sc.stuck:  # (held: writing to the muxes now would wait a timeout each)
        for m in sc.muxes.muxes():
            try:
                m.select(-1)
            except OSError:
                pass
    forget_routes(sc)


def forget_routes(sc):
    for m in sc.muxes.muxes():
        m.channel = None
    sc.muxes.current = None
    sc.route_dirty = True


def _ctl(sc):
    if sc.busctl is None and sc.busctl_factory is not None:
        sc.busctl = sc.busctl_factory()
    return sc.busctl


def clear(sc):
    """A transfer timed out, or a mux write failed with a line low: read the lines, clock out a held SDA, reset
    the muxes if a line is still held, and say what happened (BUS_STUCK, protocol/SPEC.md §3.3: arg 1 cleared by
    the clocks, 2 by the mux reset, 0 not cleared: the bus is down, 3 found free again while down). Bounded: at
    most three line reads, nine clocks, one reset pulse; no transfer (each would wait the timeout)."""
    sc.stuck = False
    at = sc.stuck_at
    sc.stuck_at = None
    route = (at.mux, at.ch) if at is not None and at.mux else None
    forget_routes(sc)
    ctl = _ctl(sc)
    if ctl is None:
        return  # no control of the lines here: the next transfers find out
    v = ctl.lines()
    if v == 0:
        if sc.down:
            sc.down = False
            sc.emit(wire.EV_BUS_STUCK, 3, "bus free again")
        return  # both lines high: a slow transfer or a dead device, not a held line
    how = 0
    if not v & 2:
        ctl.clock_out()  # SDA held, SCL free: nine clocks and a STOP
        v = ctl.lines()
        how = 1 if v == 0 else 0
    if v and ctl.reset_muxes():
        v = ctl.lines()
        how = 2 if v == 0 else 0
    if how:
        sc.down = False
        text = "bus stuck: cleared by " + ("9 SCL clocks" if how == 1 else "the mux reset")
        if how == 2 and route is not None:
            # The holder is behind the channel that was enabled: its sensors leave the scan (probed every
            # retry_every cycles, as any lost sensor; each probe finds the channel held and clears it again).
            text += "; held behind %02x/%d" % route
            for s in sc.sensors:
                if s.mux == route[0] and s.ch == route[1]:
                    if s.state != 1:  # 1: scanner._LOST
                        sc._lose(s, "holds the bus")
                    s.retry_in = sc.retry_every  # probed together: one timeout per retry, not one per sensor
        sc.emit(wire.EV_BUS_STUCK, how, text)
    elif not sc.down:
        sc.down = True
        sc.down_in = sc.retry_every
        sc.emit(wire.EV_BUS_STUCK, 0, "bus stuck: %s held, not cleared" % ("SCL" if v & 2 else "SDA"))
    else:
        sc.down_in = sc.retry_every


def stuck_cycle(sc, t0, status, raw):
    """The cycle after a timeout, or while the bus is down: every sensor MISSING, no bus traffic but the clearing
    (every retry_every cycles while down; a down cycle lasts _DOWN_US, so the frames still come at a bounded
    rate). Returns t0, as Scanner.cycle."""
    for s in sc.sensors:
        sc.meas[s.i] = 0
        sc._finish(s.i, s, wire.ST_MISSING, status, raw)  # (the scanner's per-sensor end of a cycle)
    if sc.stuck:
        clear(sc)
    elif sc.down:
        sc.down_in -= 1
        if sc.down_in <= 0:
            clear(sc)
        else:
            sc.clock.sleep_us(_DOWN_US)
    sc.all_reset = False
    sc.dur_us = sc.clock.ticks_diff(sc.clock.ticks_us(), t0)
    return t0


class PinBusCtl:
    def __init__(self, cfg, make_bus, machine, time):
        c = cfg["i2c"]
        self.cfg = cfg
        self.scl = c["scl"]
        self.sda = c["sda"]
        self.rst = cfg["mux_reset_pin"]
        self.make_bus = make_bus
        self.Pin = machine.Pin
        self.time = time

    def lines(self):
        """1 if SDA reads low, | 2 if SCL reads low; 0: the bus is idle."""
        P = self.Pin
        v = (0 if P(self.sda, P.IN).value() else 1) | (0 if P(self.scl, P.IN).value() else 2)
        self.make_bus(self.cfg)
        return v

    def clock_out(self):
        """Up to nine SCL clocks while SDA reads low (SDA released, open drain), then a STOP."""
        P = self.Pin
        us = self.time.sleep_us
        sda = P(self.sda, P.IN)
        scl = P(self.scl, P.OPEN_DRAIN, value=1)
        for _ in range(9):
            if sda.value():
                break
            scl.value(0)
            us(_HALF_US)
            scl.value(1)
            us(_HALF_US)
        # STOP: SDA low to high while SCL is high
        scl.value(0)
        sda = P(self.sda, P.OPEN_DRAIN, value=0)
        us(_HALF_US)
        scl.value(1)
        us(_HALF_US)
        sda.value(1)
        us(_HALF_US)
        self.make_bus(self.cfg)

    def reset_muxes(self):
        """A low pulse on the muxes' RESET (tW(L) >= 6 ns, then 500 ns to SDA clear). False when none is wired."""
        if self.rst is None:
            return False
        P = self.Pin
        p = P(self.rst, P.OPEN_DRAIN, value=0)  # the pin's pull-up (required by SCPS207F) holds it high after
        self.time.sleep_us(2)
        p.value(1)
        self.time.sleep_us(2)
        return True
