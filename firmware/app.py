"""The firmware main loop: configuration, HELLO, streaming DATA, commands (SPEC §3, §4).

Everything that touches hardware is injected, so the same code runs on a board (main.py)
and on the virtual board (host/src/magloc/vboard/mp/vboard_main.py):

- ``port``: CDCPort-like (writable(), write(mv), read_byte() -> int or -1)
- ``clock``: ticks_us(), ticks_diff(a, b), sleep_us(n) (the ``time`` module on a board)
- ``make_bus(cfg)``: returns the I2C bus for a validated config
- ``kbd_intr``: micropython.kbd_intr (or None)
- ``wdt_factory(timeout_ms)``: machine.WDT-like with feed(), or None
- ``engine_factory(cfg, bus)``: the engine that runs the scan passes (passes.py), or None for a
  passes.BusEngine on the bus (main.py gives the RP2040's rp2i2c.Engine)
- ``busctl_factory(cfg)``: the bus lines' control for clearing a stuck bus (busclear.PinBusCtl on a board),
  or None: a stuck bus is then only noticed, not cleared
"""

import config as configmod
from compat import const
from mlx90393 import HALLCONF, lsb_pt, tconv_us
from scanner import P_FRAME, P_INPUT, P_STEP, P_USB, Scanner
from tca9548a import MuxSet

import wire

FW_VERSION = "0.1.0"
_RX_CHUNK = 256  # bytes of input handled per loop pass, so a flood cannot stall the scan
_IDLE_US = 1000
# The port is polled (input waiting? room to write?) every _POLL_EVERY cycles, not every cycle: on a board each
# poll runs the USB stack (about 0.6 ms a run on the emulated RP2040: docs/hardware.md §16). In between a frame
# is written while the last poll found room and no write since came up short; a short write (the host stopped
# reading: the CDC gave up on the rest) stops the writing until a poll finds room again (every cycle till then).
# Commands wait at most _POLL_EVERY cycles.
_POLL_EVERY = const(8)


class App:
    def __init__(
        self,
        port,
        clock,
        make_bus,
        cfg_source="config.json",
        board_id="unknown",
        kbd_intr=None,
        wdt_factory=None,
        watchdog_reset=False,
        engine_factory=None,
        busctl_factory=None,
    ):
        self.port = port
        self.clock = clock
        self.make_bus = make_bus
        self.cfg_source = cfg_source
        self.board_id = board_id
        self.kbd_intr = kbd_intr
        self.wdt_factory = wdt_factory
        self.wdt = None
        self.watchdog_reset = watchdog_reset
        self.engine_factory = engine_factory
        self.busctl_factory = busctl_factory
        # port.events() where the port has it: one poll a cycle for both directions (port.py)
        self._events = getattr(port, "events", None)
        self.rx_wait = True  # input may be waiting: poll it at the next step
        self.poll_in = 0  # cycles until the next poll of the port
        self.room = False  # the last poll found room to write, and no write came up short since
        self.temp_due = False  # the last cycle read the temperature: its TEMP frame goes out with its DATA
        self.prof = None  # array("i", scanner.P_SLOTS) to profile the loop (tools/rp2040/profile_main.py)
        self.cfg = None
        self.period_us = 0  # cfg["period_us"], kept apart: read every cycle
        self.scanner = None
        self.frame = None
        self.streaming = False
        self.first = True
        self.drops = 0
        self.lost_frames = 0  # non-DATA frames dropped (host not reading)
        self.rx = bytearray(wire.MAX_ENCODED)
        self.rx_n = 0
        self.rx_over = False
        self.exit = False
        self.cycles = 0  # cycles since start (tests and benchmarks; wraps)

    # --- output ---------------------------------------------------------------------------
    def send_body(self, body):
        self.flush()  # the frames keep their order
        if self.port.writable():
            self.port.write(wire.frame(body))
        else:
            self.lost_frames += 1

    def event(self, code, arg, text):
        t = text.encode()
        if len(t) > 64:
            text = str(t[:64], "utf-8")
        self.send_body(wire.packb([wire.PROTO_MAJOR, wire.EVENT, code, arg, text]))

    def ack(self, cmd, token):
        self.send_body(wire.packb([wire.PROTO_MAJOR, wire.ACK, cmd, token]))

    def hello_info(self):
        c = self.cfg
        m = c["mlx"]
        g = m["gain_sel"]
        res = m["res"]
        return wire.Map(
            [
                ("proto", [wire.PROTO_MAJOR, wire.PROTO_MINOR]),
                ("fw", FW_VERSION),
                ("board", c["board"] or self.board_id),
                ("sensors", [list(s) for s in c["sensors"]]),
                (
                    "mlx",
                    wire.Map(
                        [
                            ("gain_sel", g),
                            ("res", list(res)),
                            ("osr", m["osr"]),
                            ("dig_filt", m["dig_filt"]),
                            ("hallconf", HALLCONF),
                            ("osr2", m["osr2"]),
                            ("burst", m["burst"]),
                        ]
                    ),
                ),
                # lsb from the one sensitivity formula (pT/LSB, exact integers) -> µT.
                ("lsb_ut", [wire.F32(lsb_pt(g, res[0], False) / 1e6), wire.F32(lsb_pt(g, res[2], True) / 1e6)]),
                ("filter", c["filter"]),
                ("period_us", c["period_us"]),
                ("tconv_us", tconv_us(m["osr"], m["dig_filt"], burst=m["burst"])),
                ("ticks_bits", wire.TICKS_BITS),
                ("tconv_meas_us", self.scanner.tconv_meas if self.scanner else -1),
                ("tconv_wait_us", self.scanner.wait_us if self.scanner else -1),
                ("found", self.scanner.found if self.scanner else []),
                ("temp_every", self.scanner.temp_every if self.scanner else 0),
            ]
        )

    def hello(self):
        self.send_body(wire.packb([wire.PROTO_MAJOR, wire.HELLO, self.hello_info()]))

    # --- start-up -------------------------------------------------------------------------
    def setup(self):
        self.event(wire.EV_BOOT, -1, "magloc fw " + FW_VERSION)
        if self.watchdog_reset:
            self.event(wire.EV_WATCHDOG_RESET, -1, "watchdog reset")
        try:
            if isinstance(self.cfg_source, dict):
                cfg = configmod.validate(self.cfg_source)
            else:
                cfg = configmod.load(self.cfg_source)
        except Exception as e:  # any bad config: report it and idle, never a traceback loop
            self.reject("config: %s" % (e.args[-1] if e.args else e))
            return
        try:
            bus = self.make_bus(cfg)
        except Exception as e:
            self.reject("bus: %s" % (e,))
            return
        self.cfg = cfg
        self.period_us = cfg["period_us"]
        self.muxes = MuxSet(bus, cfg["muxes"])
        for m in self.muxes.muxes():
            try:
                m.start()
            except OSError:
                self.event(wire.EV_MUX_ERROR, m.addr, "mux 0x%02x: no answer or bad mask" % m.addr)
        engine = self.engine_factory(cfg, bus) if self.engine_factory else None
        self.scanner = Scanner(bus, self.muxes, cfg, self.clock, self.event, engine)
        self.scanner.prof = self.prof
        self.scanner.job = self._output  # (one bound method, made once)
        if self.busctl_factory is not None:
            f = self.busctl_factory
            self.scanner.busctl_factory = lambda: f(cfg)  # called at the first fault (busclear.py)
        self.frame = wire.DataFrame(self.scanner.n)
        self.tframe = wire.TempFrame(self.scanner.n)
        self.scanner.scan()
        self.scanner.init_all()
        if cfg["watchdog_ms"] and self.wdt_factory:
            self.wdt = self.wdt_factory(cfg["watchdog_ms"])
            # fed in the blocking steps too (a SET to slow settings re-times every chip: seconds)
            self.scanner.feed = self.wdt.feed
        self.hello()
        self.start_streaming()

    def reject(self, text):
        # Safe idle state: no scanning, Ctrl-C enabled, commands still answered.
        self.cfg = None
        self.streaming = False
        self._kbd(3)
        self.event(wire.EV_CONFIG_REJECTED, -1, text)

    def _kbd(self, c):
        if self.kbd_intr:
            self.kbd_intr(c)

    def start_streaming(self):
        self.flush()
        # While streaming, 0x03 bytes inside command frames must not raise KeyboardInterrupt.
        self._kbd(-1)
        self.streaming = True
        self.first = True
        self.frame.reset_seq()
        self.drops = 0
        # seq restarts at 0: RESET on every sensor lets the host see a restart (SPEC §6 rule 4).
        self.scanner.all_reset = True

    def stop_streaming(self):
        self.flush()
        self.streaming = False
        self._kbd(3)

    # --- commands -------------------------------------------------------------------------
    def poll_input(self):
        """Handle the input waiting, _RX_CHUNK bytes at most. True when it stopped there (more may be waiting)."""
        port = self.port
        rx = self.rx
        k = _RX_CHUNK
        while k:
            b = port.read_byte()
            if b < 0:
                return False
            k -= 1
            if b == 0:
                n = self.rx_n
                self.rx_n = 0
                if self.rx_over:
                    self.rx_over = False
                    self.event(wire.EV_BAD_COMMAND, -1, "oversize frame")
                elif n:
                    self.handle(bytes(rx[0:n]))
                    if self.exit:
                        return False
            elif self.rx_n < len(rx):
                rx[self.rx_n] = b
                self.rx_n += 1
            else:
                self.rx_over = True
        return True

    def handle(self, enc):
        self.flush()  # (a command may change the frame: START resets its seq)
        try:
            body = wire.decode_frame(enc)
        except ValueError as e:
            self.event(wire.EV_BAD_COMMAND, -1, "frame: %s" % (e,))
            return
        try:
            obj = wire.unpack(body)
        except Exception:
            self.event(wire.EV_BAD_COMMAND, -1, "not one msgpack object")
            return
        if (
            not isinstance(obj, list)
            or len(obj) < 3
            or not isinstance(obj[0], int)
            or not isinstance(obj[1], int)
            or not isinstance(obj[2], int)
            or isinstance(obj[2], bool)
            or not 0 <= obj[2] <= 0xFFFF
        ):
            self.event(wire.EV_BAD_COMMAND, -1, "not [major, type, token, ...]")
            return
        major, typ, token = obj[0], obj[1], obj[2]
        if major != wire.PROTO_MAJOR:
            self.event(wire.EV_BAD_COMMAND, token, "protocol major %d unknown" % major)
            return
        try:
            self.dispatch(typ, token, obj)
        except Exception as e:  # never let a command take the loop down
            self.event(wire.EV_BAD_COMMAND, token, "failed: %s" % (e,))

    def dispatch(self, typ, token, obj):
        n = len(obj)
        if typ in (wire.START, wire.STOP, wire.INFO, wire.REPL) and n != 3:
            self.event(wire.EV_BAD_COMMAND, token, "expected 3 fields")
            return
        if typ == wire.START:
            if self.cfg is None:
                self.event(wire.EV_CONFIG_REJECTED, -1, "no valid config: not starting")
                return
            self.ack(typ, token)
            self.scanner.apply(self.cfg)  # filter restarts with the stream
            self.start_streaming()
        elif typ == wire.STOP:
            self.stop_streaming()
            self.ack(typ, token)
        elif typ == wire.INFO:
            self.ack(typ, token)
            if self.cfg is None:
                self.event(wire.EV_CONFIG_REJECTED, -1, "no valid config")
            else:
                self.hello()
        elif typ == wire.REPL:
            self.stop_streaming()
            self.ack(typ, token)
            self.exit = True
        elif typ == wire.SET:
            if n != 4 or not isinstance(obj[3], dict):
                self.event(wire.EV_BAD_COMMAND, token, "SET needs [1, 0x13, token, map]")
                return
            if self.cfg is None:
                self.event(wire.EV_SET_REJECTED, token, "no valid config")
                return
            try:
                new, mlx_changed = configmod.validate_set(self.cfg, obj[3])
            except ValueError as e:
                self.event(wire.EV_SET_REJECTED, token, str(e.args[0] if e.args else e))
                return
            self.cfg = new
            self.period_us = new["period_us"]
            self.scanner.apply(new)
            if mlx_changed:
                self.scanner.init_all()
            self.ack(typ, token)
            self.hello()
            if mlx_changed and not self.streaming:
                self.start_streaming()
            else:
                self.first = True if not self.streaming else self.first
        else:
            self.event(wire.EV_BAD_COMMAND, token, "unknown command type %d" % typ)

    # --- the loop -------------------------------------------------------------------------
    def step(self):
        """One pass of the main loop: input, then one scan cycle (or an idle tick)."""
        if self.wdt is not None:
            self.wdt.feed()
        p = self.prof
        if p is not None:
            ta = self.clock.ticks_us()
        if self.rx_wait or not self.streaming:
            self.rx_wait = self.poll_input()  # (still True while a flood lasts: read on at the next step)
        if self.exit:
            return
        if not self.streaming:
            self.clock.sleep_us(_IDLE_US)
            return
        sc = self.scanner
        fr = self.frame
        if p is not None:
            tb = self.clock.ticks_us()
            p[P_INPUT] += self.clock.ticks_diff(tb, ta)
        t0 = sc.cycle(fr)  # (the previous cycle's frame went out during it: _output)
        if p is not None:
            tb = self.clock.ticks_us()
        fr.next(t0, sc.dur_us, self.drops, self.first)
        self.first = False
        if sc.tcyc:
            sc.temps_into(self.tframe, fr.status)  # now: the next cycle's answers replace these
            self.temp_due = True
        sc.job_due = True  # this frame goes out during the next cycle (or at a flush)
        self.cycles = (self.cycles + 1) & 0x3FFFFFFF
        if p is not None:
            td = self.clock.ticks_us()
            p[P_FRAME] += self.clock.ticks_diff(td, tb)
            p[P_STEP] += self.clock.ticks_diff(td, ta)
        if self.period_us:
            self._pace(t0)

    def _output(self):
        """The last cycle's frames out (Scanner.job: run during the next cycle, while an RM is on the bus): the
        port polled if due, the DATA frame's CRC and COBS and its write, the TEMP frame after it, or a drop."""
        p = self.prof
        if p is not None:
            tc = self.clock.ticks_us()
        fr = self.frame
        self.poll_in -= 1
        if self.poll_in <= 0 or not self.room:
            self.poll_in = _POLL_EVERY
            ev = self._events() if self._events is not None else 1 | (2 if self.port.writable() else 0)
            self.room = ev & 2
            self.rx_wait = ev & 1  # input is read at the next step's start
        if self.room:
            mv = fr.encode()
            n = self.port.write(mv)
            if n is not None and n < len(mv):
                # came up short: the host is not reading; the frame's rest is lost, so it counts as not sent
                self.room = False
                if self.drops < 0x3FFFFFFF:
                    self.drops += 1
            else:
                self.drops = 0
            if self.temp_due and self.room:
                # the cycle read the temperature: a TEMP frame after its DATA (SPEC §3.5)
                mv = self.tframe.encode(fr.body)
                n = self.port.write(mv)
                if n is not None and n < len(mv):
                    self.room = False
        elif self.drops < 0x3FFFFFFF:
            self.drops += 1
        self.temp_due = False
        if p is not None:
            p[P_USB] += self.clock.ticks_diff(self.clock.ticks_us(), tc)

    def flush(self):
        """The frame of the last cycle out now, if it has not gone yet (before other frames, or a stop)."""
        sc = self.scanner
        if sc is not None and sc.job_due:
            sc.job_due = False
            self._output()

    def _pace(self, t0):
        clock = self.clock
        d = self.period_us - clock.ticks_diff(clock.ticks_us(), t0)
        if d > 0:
            clock.sleep_us(d)

    def run(self):
        """setup() then loop until a REPL command. Ctrl-C is restored on the way out."""
        try:
            self.setup()
            while not self.exit:
                self.step()
        finally:
            self._kbd(3)
