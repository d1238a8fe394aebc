"""Cycle-aligned scanner: SM every sensor, wait once for the conversion, RM every sensor.

All sensors of a cycle start converting within one SM pass, so they sample in the same
window. Because the RM pass visits the sensors in the same order and each RM transaction is
longer on the bus than each SM (93 vs 39 clocks), waiting until ``wait_us`` after the first SM
guarantees every sensor had its full conversion time.

The wait is measured, not assumed: every sensor's conversion time is timed at start-up (SM, then
NOP until SM_MODE clears) and one sensor is re-timed every ``remeasure_every`` cycles inside the
wait; the scanner waits max(1.10 x the datasheet time, 1.05 x the slowest measured). The chip's
oscillator is +-5 % trim and +-5 % drift (MLX90393 datasheet Rev003), so a fixed margin is not
enough. An RM that still finds no data (ERROR) is retried once after a short extra wait before it
counts; in burst mode ERROR means "no new sample yet" (STALE), never a chip fault.

Faults never stall the other sensors: a sensor that NACKs is marked MISSING and probed again
only every ``retry_every`` cycles; its re-initialisation (EX, RT, then configure one cycle
later) is spread over cycles instead of sleeping. Per-sensor status bits follow
protocol/SPEC.md §3.2.1 (must match).

A stuck bus (a device holding SDA or SCL low: every transfer waits machine.I2C's timeout, 50 ms by default)
costs one timeout, not one per transfer: a pass ends at its first timeout, a command is not retried after one,
and the cycle ends there with every sensor MISSING. Then ``busclear.clear`` reads the lines (``busctl``, given by
the board: main.py's busclear.PinBusCtl), clocks SCL nine times and sends a STOP if SDA is held (the I2C bus
clear), pulses the muxes' RESET pin if one is wired and a line is still held (that cuts a holder behind a
mux channel off; the sensors of that channel are then taken out of the scan), and reports the outcome in one
BUS_STUCK event. A bus it cannot clear is "down": no bus traffic, every sensor MISSING, a new try every
``retry_every`` cycles. A failed mux write also has the lines read (once every ``retry_every`` failed passes):
with SDA held the rp2 controller reports a lost arbitration (EIO) at once instead of a timeout.

The steady state (``cycle()`` with every sensor healthy, or a sensor merely missing between
probes) allocates nothing: ints stay small, buffers are preallocated, no tuples or slices.
"""

from array import array

import passes
from compat import const
from mlx90393 import MLX90393, RM_XYZ, SM_XYZ, ST_BURST, ST_ERROR, ST_RS, ST_SM, tconv_us
from passes import rm_process_fast as rm_process
from passes import sm_check_fast as sm_check

import wire

# Sensor states
_OK = const(0)
_LOST = const(1)  # NACKing; probed every retry_every cycles
_RESETTING = const(2)  # answered a probe, RT sent; configure once reset_wait_us passed
_NEEDCFG = const(3)  # chip reset itself (RS seen): registers are defaults, reprogram

_ERR_LIMIT = const(3)  # consecutive ERROR cycles before a sensor is reset
_ETIMEDOUT = const(110)  # machine.I2C gave up on a transfer after its timeout: the bus may be stuck


class MovingAverage:
    """Per sensor and axis integer ring buffers, window W (1 = off). Allocation-free.

    The mean is ``(sum + count // 2) // count`` (SPEC §3.2.2), with count < W while the window fills.
    """

    def __init__(self, n, w):
        self.n = n
        self.w = w
        self.buf = array("h", bytes(2 * n * 3 * w))
        self.sum = array("i", bytes(4 * n * 3))
        self.count = array("B" if w < 256 else "H", bytes(2 * n))
        self.pos = array("B" if w < 256 else "H", bytes(2 * n))
        self.x = self.y = self.z = 0

    def reset(self, i):
        self.count[i] = 0
        self.pos[i] = 0
        j = 3 * i
        self.sum[j] = self.sum[j + 1] = self.sum[j + 2] = 0

    def push(self, i, x, y, z):
        """Add a sample; the filtered values land in self.x/y/z. Returns True while filling."""
        w = self.w
        if w == 1:
            self.x = x
            self.y = y
            self.z = z
            return False
        c = self.count[i]
        p = self.pos[i]
        j = 3 * i
        k = 3 * (i * w + p)
        s = self.sum
        b = self.buf
        if c == w:
            s[j] -= b[k]
            s[j + 1] -= b[k + 1]
            s[j + 2] -= b[k + 2]
        else:
            c += 1
            self.count[i] = c
        b[k] = x
        b[k + 1] = y
        b[k + 2] = z
        s[j] += x
        s[j + 1] += y
        s[j + 2] += z
        p += 1
        self.pos[i] = 0 if p == w else p
        # Round half up, not floor: a floor biases every axis by -(W-1)/(2W) LSB, which the
        # dipole fit cannot absorb (must match protocol/SPEC.md §3.2.2).
        h = c >> 1
        self.x = (s[j] + h) // c
        self.y = (s[j + 1] + h) // c
        self.z = (s[j + 2] + h) // c
        return c < w


class Sensor:
    def __init__(self, i2c, i, sid, mux, ch, addr, retries):
        self.i = i  # scan index
        self.id = sid
        self.mux = mux
        self.ch = ch
        self.addr = addr
        self.drv = MLX90393(i2c, addr, retries)
        self.state = _LOST
        self.retry_in = 0  # cycles until the next probe while LOST (a countdown: no wrap)
        self.t_reset = 0  # ticks_us of the RT while RESETTING
        self.errs = 0  # consecutive cycles with ERROR
        self.fresh = False  # (re-)initialised: flag RESET on the next cycle
        self.before = None  # reg 0-2 as found before configure(): reported with the first RM
        self.tconv = -1  # measured conversion time, µs (-1: not measured)


def _put16(buf, off, v):
    buf[off] = v & 0xFF
    buf[off + 1] = (v >> 8) & 0xFF


# Where a scan looks: the four ordering codes' address bases 0x0C, 0x10, 0x14, 0x18, + A1 A0.
_SCAN_LO = const(0x0C)
_SCAN_HI = const(0x1B)

# Profile slots (``Scanner.prof``, app.App.prof; tools/rp2040/profile_main.py reads them): µs summed over
# the cycles counted in slot 0. Must match the names in tools/rp2040/profile_main.py.
P_CYCLES = const(0)
P_SM = const(1)  # SM phase: recovery steps, the SM pass (bus + engine), its check
P_WAIT = const(2)  # the conversion wait (and a remeasure inside it)
P_RM = const(3)  # RM phase: the RM pass (bus + engine), decode, filter, frame bytes
P_PROC = const(4)  # of P_RM: decode, flags, filter and frame bytes (rm_process and the per-sensor rest)
P_FRAME = const(5)  # app: the frame's seq and times (and the TEMP values)
P_USB = const(6)  # app._output: poll (every 8th), CRC, COBS, USB write (in P_RM: the split)
P_INPUT = const(7)  # app: the input poll
P_STEP = const(8)  # app: the whole step (the output of P_USB is in the next step's P_RM)
P_SLOTS = const(9)


class _Recorder:
    """Stands in for the bus while a plan is built: keeps the mux writes MuxSet.select makes."""

    def __init__(self):
        self.ops = []

    def writeto(self, addr, buf, stop=True):
        self.ops.append((addr, buf[0]))


class Scanner:
    """Scans the sensors of a validated config in its scan order.

    ``emit(code, arg, text)`` reports SENSOR_LOST / SENSOR_RECOVERED / MUX_ERROR / CHIP / SCAN events;
    it is called only on changes, so it may allocate. ``engine`` runs the passes (passes.py); default a
    passes.BusEngine on ``i2c``.

    The healthy sensors' SM and RM passes each run as one plan (passes.py), built again whenever the set of
    healthy sensors changes; a sensor the plan cannot take (a failed op, RS, ERROR, its first RM after
    configuring) is handled per sensor in Python, as every sensor that is not healthy is.
    """

    def __init__(self, i2c, muxset, cfg, clock, emit, engine=None):
        self.i2c = i2c
        self.muxes = muxset
        self.clock = clock
        self.emit = emit
        self.sensors = [Sensor(i2c, i, s[0], s[1], s[2], s[3], cfg["retries"]) for i, s in enumerate(cfg["sensors"])]
        n = self.n = len(self.sensors)
        self.mux_bad = 0  # address of a mux whose last select failed (one event per failure run)
        self.all_reset = True  # next cycle flags RESET on every sensor (SPEC §6 rule 4)
        self.found = []  # [mux, channel, address] of the scan at start-up
        self.late = 0  # RMs that found no data at the wait's end (retried); wraps at 2**30
        self.reburst = 0  # burst mode: chips found out of burst mode and started again; wraps at 2**30
        self.engine = engine or passes.BusEngine(i2c, clock)
        ctx = self.ctx = passes.Context(n)  # plans, answers, per-sensor flags (passes.py)
        self.buf = ctx.buf
        self.tm = ctx.tm  # op stamps; tm[ctx.m + i]: sensor i's SM; tm[self.t_first]: the first SM, or -1
        self.t_first = ctx.m + n
        self.rx = ctx.rx  # answers by sensor: rx[10 i] status, then (T cycles: T) X Y Z
        self.healthy = ctx.healthy  # 1: in the plans (state _OK when they were built)
        self.meas = ctx.meas  # 1: converting this cycle (an SM was accepted)
        self.special = ctx.special  # 1: its RM is handled per sensor (CHIP report, errors, RESET due)
        self.attn = ctx.attn  # set by sm_check / rm_process: handle per sensor now
        self.engine.bind(ctx)
        self.n_ops = 0
        self.plan_dirty = True
        self.route_end = None  # the last planned sensor: a pass ends on its route and starts from it
        self.route_dirty = True  # the muxes may not be on route_end (something else selected a route)
        self.unhealthy = []  # scan indices not in the plans
        self.feed = None  # the watchdog's feed(), fed in the blocking start-up steps (app.py)
        self.busctl_factory = None  # makes the board's line control (busclear.PinBusCtl; app.py); None: no clearing
        self.busctl = None  # made at the first fault
        self.stuck = False  # a transfer timed out since the last busclear.clear
        self.stuck_at = None  # the sensor whose transfer timed out, if one did (its route may hold the line)
        self.down = False  # the bus stayed held after busclear.clear: no traffic until the next try
        self.down_in = 0  # cycles to the next try while down
        self.check_in = 0  # failed passes before a failed mux write may have the lines read again (busclear)
        self.prof = None  # array("i", P_SLOTS) to profile (tools/rp2040/profile_main.py), or None
        # The previous cycle's output (app.App._output: its frame's CRC, COBS and USB write) runs during this cycle,
        # while an RM goes over the bus (the split, passes.py): ``job`` is set by the app, ``job_due`` after each
        # cycle. It must run before anything writes the next frame into the body (the status and raw views): at
        # the cycle's start when a sensor is not healthy, before the per-sensor paths, at a timeout.
        self.job = None
        self.job_due = False
        self.split_k = -1
        self.apply(cfg)

    def apply(self, cfg):
        """Take the settings of cfg (filter, period, mlx); the caller re-initialises sensors."""
        m = cfg["mlx"]
        self.mlx = m
        self.burst = m["burst"]
        r = m["res"]
        self.resw = r[0] | (r[1] << 2) | (r[2] << 4)
        self.retries = cfg["retries"]
        self.retry_every = cfg["retry_every"]
        self.reset_wait_us = cfg["reset_wait_us"]
        self.margin_us = cfg["tconv_margin_us"]
        self.remeasure_every = cfg["remeasure_every"]
        # The temperature: every temp_every-th cycle converts and reads T with X Y Z (SM/RM mode only: in burst
        # mode the chips' conversions are set up without it). The T conversion adds 2**OSR2 x 192 µs (Rev003
        # Table 7) to that cycle's wait, with the oscillator's 10 %.
        self.temp_every = 0 if self.burst else cfg["temp_every"]
        self.temp_in = 1  # the first cycle measures it
        self.tcyc = False  # this cycle reads the temperature
        self.t_extra = (192 << m["osr2"]) * 11 // 10
        self.ctx.set_temp(False)
        self.ctx.set_mode(self.retries, self.burst, self.resw)
        self.remeasure_in = self.remeasure_every
        self.remeasure_next = 0
        # Datasheet time + 10 %: the oscillator may run 10 % slow (Rev003: +-5 % trim, +-5 % drift).
        self.tconv = tconv_us(m["osr"], m["dig_filt"], burst=self.burst)
        self.tconv_meas = -1
        self._set_wait()
        # The RM pass may start this long before its first command reaches the chip: address and
        # command byte, 9 clocks each plus start. Used in the SM -> RM wait.
        self.rm_lead = 19 * 1000000 // cfg["i2c"]["freq"]
        self.filter = MovingAverage(self.n, cfg["filter"])
        for i in range(self.n):
            self.ctx.forget(i)  # RES may have changed: no wrap state carries over
        self.t_last = None  # burst mode: start of the previous RM pass
        self.plan_dirty = True

    def _set_wait(self):
        w = self.tconv * 11 // 10
        m = self.tconv_meas
        if m > 0 and m * 21 // 20 > w:
            w = m * 21 // 20
        self.wait_us = w + self.margin_us
        # An RM that found no data is retried once after this much more (a twentieth, >= 100 µs).
        x = w // 20
        self.retry_us = x if x > 100 else 100

    # --- sensor lifecycle ---------------------------------------------------------------
    def _select(self, s):
        """Route the bus to s. Returns False (and reports MUX_ERROR once) when the mux fails."""
        self.route_dirty = True
        try:
            self.muxes.select(s.mux, s.ch)
            if self.mux_bad == s.mux:
                self.mux_bad = 0
            return True
        except OSError as e:
            if not self._timed_out(e):
                self._mux_failed(s.mux)
            return False

    def _timed_out(self, e, s=None):
        """True (and the bus is suspect: ``stuck``, on sensor s's route if given) when OSError e is a timeout."""
        if e.args and e.args[0] == _ETIMEDOUT:
            self.stuck = True
            self.stuck_at = s
            return True
        return False

    def _mux_failed(self, mux):
        if self.mux_bad != mux:
            self.mux_bad = mux
            self.emit(wire.EV_MUX_ERROR, mux, "mux 0x%02x select failed" % mux)

    def _configure(self, s):
        m = self.mlx
        s.before = s.drv.configure(m["gain_sel"], m["res"], m["osr"], m["dig_filt"], m["osr2"], m["burst"])
        self.special[s.i] = 1  # the CHIP report goes with its first RM
        if m["burst"]:
            st = s.drv.start_burst()
            if st & ST_ERROR:
                raise OSError(5, "SB rejected")

    def _report(self, s, rm_status):
        """CHIP event: the registers found, the read-back after writing, the first RM's raw status."""
        b = s.before
        r = s.drv.regs
        s.before = None
        self.emit(
            wire.EV_CHIP,
            s.id,
            "%04x %04x %04x -> %04x %04x %04x rm %02x" % (b[0], b[1], b[2], r[0], r[1], r[2], rm_status),
        )

    def _lose(self, s, why):
        was_ok = s.state != _LOST
        s.state = _LOST
        self.meas[s.i] = 0
        self.plan_dirty = True
        s.retry_in = self.retry_every
        self.filter.reset(s.i)
        self.ctx.forget(s.i)
        if was_ok:
            self.emit(wire.EV_SENSOR_LOST, s.id, "sensor %d 0x%02x: %s" % (s.id, s.addr, why))

    def _needcfg(self, s):
        # The chip reset itself (brown-out): its registers are defaults now.
        s.state = _NEEDCFG
        self.meas[s.i] = 0
        self.plan_dirty = True

    def scan(self):
        """Start-up: every channel of every mux (and the bare bus) scanned for 0x0C-0x1B; the result
        goes to ``found`` (HELLO) and one SCAN event says what differs from the config."""
        i2c = self.i2c
        found = []
        routes = [(0, 0)]
        for m in self.muxes.muxes():
            for ch in range(8):
                routes.append((m.addr, ch))
        b = bytearray(1)
        self.route_dirty = True
        for mux, ch in routes:
            if not self._settle_bus():
                break  # a held line nothing clears: no point in waiting a timeout per address
            try:
                self.muxes.select(mux, ch)
            except OSError as e:
                self._timed_out(e)
                continue
            # Each address is probed with a one-byte read, not I2C.scan(): rp2's scan bit-bangs zero-length
            # writes on the pins, which a bus without pull-up modelling (the emulated RP2040) never ACKs, and a
            # stuck line would make it hang; a read is an ordinary transfer with the port's timeout. An MLX90393
            # answers a read without a command with its last response; nothing changes state.
            for a in range(_SCAN_LO, _SCAN_HI + 1):
                try:
                    i2c.readfrom_into(a, b)
                except OSError as e:
                    if self._timed_out(e):
                        break  # cleared (or not) before the next route
                    continue
                if mux == 0 or [0, 0, a] not in found:
                    found.append([mux, ch, a])
        if self._settle_bus():
            try:
                self.muxes.select(0, 0)
            except OSError as e:
                self._timed_out(e)
        want = [[s.mux, s.ch, s.addr] for s in self.sensors]
        missing = [w for w in want if w not in found]
        extra = [f for f in found if f not in want]
        self.found = found
        text = "%d of %d found" % (len(want) - len(missing), len(want))
        for f in extra:
            text += "; extra %02x/%d/%02x" % (f[0], f[1], f[2])
        self.emit(wire.EV_SCAN, len(extra), text)

    def init_all(self):
        """Blocking start-up of every sensor (not steady state): EX, RT, wait, configure, time."""
        clock = self.clock
        self.plan_dirty = True
        if self.feed is not None:
            self.feed()
        for s in self.sensors:
            s.state = _OK
            self.meas[s.i] = 0
            if not self._settle_bus() or not self._select(s):
                self._lose(s, "mux" if not self.down else "bus down")
                continue
            try:
                # EX first: RT does not leave burst mode.
                s.drv.exit_mode()
            except OSError as e:
                self._lose(s, "bus stuck" if self._timed_out(e, s) else "no answer")
        clock.sleep_us(1000)
        for s in self.sensors:
            if s.state == _OK and self._settle_bus() and self._select(s):
                try:
                    s.drv.reset()
                except OSError as e:
                    self._timed_out(e, s)
                    self._lose(s, "no answer to RT")
        # Power-on reset completes in 1.5 ms at most (datasheet Rev003); reset_wait_us defaults to 2000.
        clock.sleep_us(self.reset_wait_us)
        for i, s in enumerate(self.sensors):
            if s.state != _OK:
                continue
            self.filter.reset(i)
            self.ctx.forget(i)
            try:
                if not self._settle_bus() or not self._select(s):
                    raise OSError(5, "mux")
                self._configure(s)
                s.fresh = True
                s.errs = 0
            except OSError as e:
                self._timed_out(e, s)
                self._lose(s, "configure failed")
        self._settle_bus()
        self.t_last = None
        self.measure_all()

    def _time_one(self, s, t_sm, limit):
        """NOP until SM_MODE clears; µs since t_sm (the SM's acknowledge), or -1 past limit or when
        the first poll finds it done already (then the time is only an upper bound: no figure).
        The poll interval is 1/200 of the datasheet time (>= 50 µs): a 0.5 % resolution."""
        clock = self.clock
        step = self.tconv // 200
        if step < 50:
            step = 50
        first = True
        feed = self.feed
        while True:
            if feed is not None:
                feed()  # one conversion may take 220 ms, a poll up to 4 of them
            st = s.drv.nop()
            dt = clock.ticks_diff(clock.ticks_us(), t_sm)
            if not st & ST_SM:
                return -1 if first else dt
            first = False
            if dt > limit:
                return -1
            clock.sleep_us(step)

    def measure_all(self):
        """Time every healthy sensor's conversion, one at a time (start-up and after SET). Sets
        ``tconv_meas`` (the slowest, µs; -1 in burst mode or when none answered) and the wait."""
        self.tconv_meas = -1
        if not self.burst:
            limit = 4 * self.tconv + 20000
            for s in self.sensors:
                if s.state != _OK or not self._settle_bus() or not self._select(s):
                    continue
                try:
                    if s.drv.start_measurement() & ST_ERROR:
                        continue
                    s.tconv = self._time_one(s, self.clock.ticks_us(), limit)
                    s.drv.read_measurement()  # take the sample, so the first cycle starts from idle
                except OSError as e:
                    self._timed_out(e, s)
                    s.tconv = -1
                if s.tconv > self.tconv_meas:
                    self.tconv_meas = s.tconv
        self._set_wait()

    def _recover_step(self, i, s):
        """One non-blocking step of bringing a sensor back (SM phase). Returns True if it
        is healthy again and should be measured this cycle."""
        if s.state == _LOST:
            s.retry_in -= 1
            if s.retry_in > 0:
                return False
            s.retry_in = self.retry_every
            if not self._select(s):
                return False
            try:
                s.drv.exit_mode()
                s.drv.reset()
            except OSError as e:
                self._timed_out(e, s)
                return False
            s.state = _RESETTING
            s.t_reset = self.clock.ticks_us()
            return False
        if s.state == _RESETTING:
            if self.clock.ticks_diff(self.clock.ticks_us(), s.t_reset) < self.reset_wait_us:
                return False
        # _RESETTING after the wait, or _NEEDCFG
        if not self._select(s):
            return False
        was_lost = s.state == _RESETTING
        try:
            self._configure(s)
        except OSError as e:
            self._timed_out(e, s)
            s.state = _OK  # so _lose reports it if it was NEEDCFG
            self._lose(s, "re-init failed")
            return False
        s.state = _OK
        self.plan_dirty = True
        s.errs = 0
        s.fresh = True
        self.filter.reset(i)
        self.ctx.forget(i)
        if was_lost:
            self.emit(wire.EV_SENSOR_RECOVERED, s.id, "sensor %d back" % s.id)
        return True

    # --- the plans -------------------------------------------------------------------------
    def _build_plan(self):
        """The SM and RM plans of the healthy sensors, in scan order, with the mux writes between them
        that MuxSet.select makes (recorded from it, so the plans route exactly as select does). A pass
        starts on the route the previous one ended on (the last planned sensor's), so the plan's first ops
        move from there to the first sensor. Runs on a change of the healthy set only: it allocates."""
        self.plan_dirty = False
        sensors = self.sensors
        ctx = self.ctx
        hl = self.healthy
        ok = []
        self.unhealthy = []
        for i in range(self.n):
            good = sensors[i].state == _OK
            hl[i] = 1 if good else 0
            self.meas[i] = 0
            if good:
                ok.append(i)
            else:
                self.unhealthy.append(i)
        self.n_ops = 0
        ctx.set_ops(0)
        if not ok:
            return
        muxes = self.muxes
        cur = muxes.current
        saved = [(m, m.i2c, m.channel) for m in muxes.muxes()]
        rec = _Recorder()
        for m in muxes.muxes():
            m.i2c = rec
        end = sensors[ok[-1]]
        try:
            muxes.select(end.mux, end.ch)  # where the previous pass ended
            rec.ops = []
            k = 0
            for i in ok:
                s = sensors[i]
                muxes.select(s.mux, s.ch)
                for a, v in rec.ops:
                    k = self._put_op(k, a, passes.MUX, v, v)
                rec.ops = []
                k = self._put_op(k, s.addr, i, SM_XYZ, RM_XYZ)
        finally:
            for m, bus, ch in saved:
                m.i2c = bus
                m.channel = ch
            muxes.current = cur
        self.n_ops = k
        ctx.set_ops(k)
        # the RM pass's split (passes.Context.split): the first sensor op, whose 10 bytes (about 230 µs at 400 kHz)
        # are on the bus while the previous cycle's frame goes out (``job``)
        self.split_k = -1
        for q in range(k):
            if ctx.plan_rm[4 * q + 3] != passes.MUX:
                self.split_k = q
                break
        self.route_end = end
        self.route_dirty = True  # the real muxes are not there yet: _restore selects route_end

    def _put_op(self, k, addr, si, sm_out, rm_out):
        # op k of both plans: a mux write (si = MUX, the control byte in sm_out), or the sensor's SM / RM
        j = 4 * k
        mux = si == passes.MUX
        for plan, out, nrd in ((self.ctx.plan_sm, sm_out, 1), (self.ctx.plan_rm, rm_out, 7)):
            plan[j] = addr
            plan[j + 1] = out
            plan[j + 2] = 0 if mux else nrd
            plan[j + 3] = si
        return k + 1

    def _restore(self):
        """Put the muxes on route_end (a pass starts there). False when its mux does not answer: then
        every op of the pass is SKIP."""
        if self._select(self.route_end):
            self.route_dirty = False
            return True
        res = self.ctx.res
        for k in range(self.n_ops):
            res[k] = passes.SKIP
        return False

    def _failed(self, plan):
        import busclear

        busclear.failed(self, plan)

    # --- a stuck bus (busclear.py) ----------------------------------------------------------
    # busclear.py is the fault path only: imported when a fault first needs it (the heap of a board that never
    # sees one does not hold it).
    def _settle_bus(self):
        """After a timeout (``stuck``): clear the bus now. False while it is down."""
        if self.stuck:
            import busclear

            busclear.clear(self)
        return not self.down

    def run_job(self):
        """The previous cycle's output, if it has not gone out yet (``job``)."""
        if self.job_due:
            self.job_due = False
            self.job()

    def _stuck_cycle(self, t0, status, raw):
        self.run_job()
        import busclear

        return busclear.stuck_cycle(self, t0, status, raw)

    # --- the cycle ------------------------------------------------------------------------
    def cycle(self, frame):
        """One scan cycle into frame (a wire.DataFrame): SM phase, wait, RM phase. Returns t0
        (ticks_us of the cycle start); the duration is in self.dur_us.

        The steady state (every sensor healthy, muxes where the last pass left them) is a handful of
        calls: each interpreter operation costs microseconds on an RP2040 (passes.py)."""
        clock = self.clock
        t0 = clock.ticks_us()
        status = frame.status
        raw = frame.raw
        p = self.prof
        te = self.temp_every
        if te:
            self.temp_in -= 1
            tc = self.temp_in <= 0
            if tc:
                self.temp_in = te
            if tc != self.tcyc:
                self.tcyc = tc
                self.ctx.set_temp(tc)
        if self.down:
            return self._stuck_cycle(t0, status, raw)
        if self.plan_dirty or self.unhealthy:
            self.run_job()
            self._sm_prep(status, raw)
        t_sm = -1
        if self.n_ops and not self.burst and not self.stuck:
            if (not self.route_dirty or self._restore()) and self.engine.run(self.buf, self.tm, 0):
                self._failed(self.ctx.plan_sm)
            if sm_check(self.buf, self.tm):
                self.run_job()
                self._sm_attn(status, raw)
            t_sm = self.tm[self.t_first]
        if self.stuck:
            return self._stuck_cycle(t0, status, raw)
        if p is not None:
            t1 = clock.ticks_us()
            p[P_SM] += clock.ticks_diff(t1, t0)
        t0 = self._wait(t0, t_sm)
        if p is not None:
            t2 = clock.ticks_us()
            p[P_WAIT] += clock.ticks_diff(t2, t1)
        if self.stuck:
            return self._stuck_cycle(t0, status, raw)
        if self.n_ops:
            if not self.route_dirty or self._restore():
                b = self.buf
                if self.job_due:
                    self.ctx.split(self.split_k)
                f = self.engine.run(b, self.tm, 1)
                if b[7]:  # returned with the split's op on the bus: the output meanwhile
                    self.run_job()
                    f += self.engine.run(b, self.tm, 1)
                b[6] = 0
                self.run_job()  # (an engine that does not split: after the pass)
                if f:
                    self._failed(self.ctx.plan_rm)
            else:
                self.run_job()
            if p is not None:
                t = clock.ticks_us()
            if rm_process(self.buf, status, raw, self.filter):
                self._rm_attn(status, raw)
            if p is not None:
                p[P_PROC] += clock.ticks_diff(clock.ticks_us(), t)
            if self.stuck:
                return self._stuck_cycle(t0, status, raw)
        if self.all_reset:
            self.all_reset = False
            for s in self.sensors:
                status[s.i] |= wire.ST_RESET
                s.fresh = False
                self._mark(s)
        t3 = clock.ticks_us()
        self.dur_us = clock.ticks_diff(t3, t0)
        if p is not None:
            p[P_RM] += clock.ticks_diff(t3, t2)
            p[P_CYCLES] += 1
        return t0

    def _sm_prep(self, status, raw):
        """Before the SM pass, when not every sensor is healthy or the plans are stale: recovery steps for
        the sensors not in the plans (a recovered one joins them and is measured this cycle)."""
        if self.plan_dirty:
            self._build_plan()
        for i in self.unhealthy:
            if self.stuck:
                break  # a probe found the bus held: the cycle ends (every sensor MISSING), no more timeouts
            s = self.sensors[i]
            if self._recover_step(i, s):
                continue  # healthy again: in the plans rebuilt below
            self._finish(i, s, wire.ST_MISSING if s.state != _NEEDCFG else wire.ST_STALE, status, raw)
        if self.plan_dirty:
            self._build_plan()

    def _sm_attn(self, status, raw):
        """The SM pass's sensors that sm_check left: unrouted (MISSING), NACK (lost), RS, ERROR."""
        plan = self.ctx.plan_sm
        res = self.ctx.res
        attn = self.attn
        for k in range(self.n_ops):
            si = plan[4 * k + 3]
            if si == passes.MUX or not attn[si]:
                continue
            attn[si] = 0
            s = self.sensors[si]
            r = res[k]
            if r == passes.SKIP or r == passes.TIMEOUT or (r != passes.OK and self.stuck):
                st = wire.ST_MISSING  # its mux did not answer (not routed), or the bus is held: not the chip's fault
            elif r != passes.OK:
                self._lose(s, "NACK on SM")
                st = wire.ST_MISSING
            elif self.rx[passes.RX * si] & ST_RS:
                self._needcfg(s)
                st = wire.ST_STALE | wire.ST_RESET
            else:
                st = wire.ST_CHIP_ERROR | wire.ST_STALE
            self._finish(si, s, st, status, raw)

    def _wait(self, t0, t_sm):
        """Wait for the conversion; returns the cycle start (burst mode may move it)."""
        clock = self.clock
        if self.burst:
            # A new sample each burst period: wait since the previous RM pass.
            tl = self.t_last
            if tl is not None:
                d = clock.ticks_diff(t0, tl)
                if d < self.wait_us:
                    clock.sleep_us(self.wait_us - d)
                    t0 = clock.ticks_us()
            self.t_last = t0
            return t0
        if t_sm < 0:
            return t0
        if self.remeasure_every and not self.tcyc:  # (a T cycle's conversion is longer: not a figure to keep)
            self.remeasure_in -= 1
            if self.remeasure_in <= 0:
                self.remeasure_in = self.remeasure_every
                self._remeasure()
        # Count from the acknowledged first SM, not from the cycle start. The chip got SM before its
        # status byte came back, and RM reaches it rm_lead after the pass starts.
        d = clock.ticks_diff(clock.ticks_us(), t_sm)
        w = self.wait_us - self.rm_lead
        if self.tcyc:
            w += self.t_extra
        if d < w:
            clock.sleep_us(w - d)
        return t0

    def _remeasure(self):
        """Inside the wait: time one sensor's running conversion (round robin) and update the wait.
        The sensor is polled with NOP until SM_MODE clears, then read as usual by the RM pass. At fast
        settings the sensors early in the SM pass are done before the poll starts: they give no figure
        (only the late ones are re-timed); at slow settings every sensor is."""
        n = self.n
        k = self.remeasure_next
        for _ in range(n):
            i = k
            k = k + 1 if k + 1 < n else 0
            if self.meas[i]:
                break
        else:
            return
        self.remeasure_next = k
        s = self.sensors[i]
        if not self._select(s):
            return
        try:
            t = self._time_one(s, self.tm[self.ctx.m + i], 4 * self.tconv + 20000)
        except OSError as e:
            self._timed_out(e, s)
            return
        if t > 0:
            s.tconv = t
            m = -1
            for x in self.sensors:
                if x.tconv > m:
                    m = x.tconv
            self.tconv_meas = m
            self._set_wait()

    def _rm_attn(self, status, raw):
        """The RM pass's sensors that rm_process left, each as the per-sensor path has it."""
        plan = self.ctx.plan_rm
        res = self.ctx.res
        gate = self.healthy if self.burst else self.meas
        attn = self.attn
        for k in range(self.n_ops):
            si = plan[4 * k + 3]
            if si == passes.MUX or not gate[si] or not attn[si]:
                continue
            attn[si] = 0
            s = self.sensors[si]
            r = res[k]
            if r == passes.SKIP or r == passes.TIMEOUT or (r != passes.OK and self.stuck):
                st = wire.ST_MISSING  # its mux did not answer (not routed), or the bus is held: not the chip's fault
            elif r != passes.OK:
                self._lose(s, "NACK on RM")
                st = wire.ST_MISSING
            else:
                st = self._rm_sensor(si, s, raw)
            self._finish(si, s, st, status, raw)

    def _rm_sensor(self, i, s, raw):
        """One sensor's RM answer (in rx), with the retry of a late one; returns its status bits."""
        flt = self.filter
        burst = self.burst
        drv = s.drv
        off = 6 * i
        st = 0
        tc = self.tcyc
        rx = self.rx
        try:
            drv.take(rx, passes.RX * i, tc)
            r = drv.status
            if r & ST_ERROR and not burst and not r & ST_RS:
                # No data yet: a slow chip. Retry once after a short extra wait.
                self.late = (self.late + 1) & 0x3FFFFFFF
                self.clock.sleep_us(self.retry_us)
                if not self._select(s):
                    return wire.ST_MISSING
                r = drv.read_measurement(tc)
                if tc:  # its T where temps_into looks
                    rx[passes.RX * i + 1] = (drv.t_raw >> 8) & 0xFF
                    rx[passes.RX * i + 2] = drv.t_raw & 0xFF
            if s.before is not None:
                self._report(s, r)
            if burst and not r & (ST_BURST | ST_RS):
                # The chip left burst mode without a reset (its status says so; Rev003 p.13): it would give
                # no new sample again, ever. Start the burst again; this cycle's reading is not new.
                if not self._select(s):
                    return wire.ST_MISSING
                if s.drv.start_burst() & ST_ERROR:
                    raise OSError(5, "SB rejected")
                self.reburst = (self.reburst + 1) & 0x3FFFFFFF
                return wire.ST_STALE
            if r & ST_RS:
                self._needcfg(s)
                st |= wire.ST_STALE | wire.ST_RESET
            elif r & ST_ERROR:
                # burst: no new sample since the last read, never a fault
                st |= wire.ST_STALE if burst else wire.ST_CHIP_ERROR | wire.ST_STALE
            elif (r & 3) != (3 if tc else 2):
                st |= wire.ST_STALE  # D1:D0 says not the data bytes asked for: no new data
            elif passes.wrapped(self.buf, i, drv.x, drv.y, drv.z) or drv.saturated:
                # Unusable: report the raw sample (a wrapped axis at its rail), restart the filter after it.
                wr = self.buf[self.ctx.wrap_off + 2 * i]
                st |= wire.ST_SATURATED
                flt.reset(i)
                _put16(raw, off, 32767 if wr & 1 else -32768 if wr & 8 else drv.x)
                _put16(raw, off + 2, 32767 if wr & 2 else -32768 if wr & 16 else drv.y)
                _put16(raw, off + 4, 32767 if wr & 4 else -32768 if wr & 32 else drv.z)
            else:
                if flt.push(i, drv.x, drv.y, drv.z):
                    st |= wire.ST_FILLING
                _put16(raw, off, flt.x)
                _put16(raw, off + 2, flt.y)
                _put16(raw, off + 4, flt.z)
        except OSError as e:
            if not self._timed_out(e, s):
                self._lose(s, "NACK on RM")
            st = wire.ST_MISSING
        return st

    def temps_into(self, tf, status):
        """After a cycle that read the temperature (``tcyc``): each sensor's, 0.01 °C, into TempFrame tf; NO_TEMP
        for a sensor without a fresh answer this cycle (MISSING, STALE, CHIP_ERROR in its status). The chip's
        T = 35 °C + (raw - TREF) / 45.2 LSB/°C (docs/hardware.md §17), rounded half up."""
        rx = self.rx
        for s in self.sensors:
            i = s.i
            if status[i] & (wire.ST_MISSING | wire.ST_STALE | wire.ST_CHIP_ERROR):
                tf.put(i, wire.NO_TEMP)
            else:
                d = ((rx[passes.RX * i + 1] << 8) | rx[passes.RX * i + 2]) - s.drv.tref
                tf.put(i, 3500 + (2000 * d + 452) // 904)

    def _finish(self, i, s, st, status, raw):
        """The end of one sensor's cycle on the per-sensor path: error count, zeroed reading, RESET."""
        off = 6 * i
        if st & wire.ST_CHIP_ERROR:
            s.errs += 1
            if s.errs >= _ERR_LIMIT:
                # Persistent ERROR (ECC fault, stuck mode): reset it like a lost sensor.
                s.state = _OK
                self._lose(s, "repeated ERROR")
                s.retry_in = 1
        elif s.state == _OK:
            s.errs = 0
        if st & wire.ST_MISSING:
            raw[off] = raw[off + 1] = raw[off + 2] = raw[off + 3] = raw[off + 4] = raw[off + 5] = 0
        if s.fresh or self.all_reset:
            st |= wire.ST_RESET
            s.fresh = False
        status[i] = st
        self._mark(s)

    def _mark(self, s):
        # Whether the sensor's next RM needs the per-sensor path: a CHIP report, an error count, a RESET.
        self.special[s.i] = 1 if (s.before is not None or s.errs or s.fresh) else 0
