"""Virtual board: the real firmware (firmware/*.py) on emulated chips, stdin/stdout as USB CDC.

    micropython -X heapsize=160k host/src/magloc/vboard/mp/vboard_main.py --config CFG.json \\
        [--fields FILE [--loop]] [--realtime] [--until-us N] [--hold-input-us N]
        [--board-id ID] [--fw DIR]

From an interactive ``micropython`` (e.g. behind a pty for mpremote), with this directory and
firmware/ on sys.path::

    import vboard_main; vboard_main.run(config="config.json", realtime=True)

``run`` returns when the host sends REPL (SPEC §4), like main.py on a board.
Runs under CPython too (tests, coverage). The board's "filesystem" is the working directory:
without --config the firmware reads ./config.json, as on a board.
"""

import sys

_HERE = __file__.rpartition("/")[0] if "/" in __file__ else "."


def _default_fw():
    # host/src/magloc/vboard -> repository root -> firmware
    parts = _HERE.split("/")
    if len(parts) >= 4:
        return "/".join(parts[:-4] + ["firmware"]) if parts[:-4] else "firmware"
    return _HERE + "/../../../../firmware"


def _paths(fw):
    for p in (fw, _HERE):
        if p not in sys.path:
            sys.path.insert(0, p)


class HeldInput:
    """Wraps a port so no input byte is seen before virtual time hold_us (deterministic
    mid-run commands in tests: the whole script is on stdin from the start)."""

    def __init__(self, port, clock, hold_us):
        self.p = port
        self.clock = clock
        self.hold_us = hold_us

    def writable(self):
        return self.p.writable()

    def write(self, mv):
        return self.p.write(mv)

    def read_byte(self):
        if self.clock.now_us() < self.hold_us:
            return -1
        return self.p.read_byte()


class HostPort:
    """Wraps the port when the CPU cost model is on: the host's own I/O (pty reads, writes and polls: system
    calls) is not the firmware's time, so it is bracketed like a call into the emulated hardware. The model's
    factor was measured with a port that costs nothing (bench_mp.NullPort); the RP2040's USB time is in it."""

    def __init__(self, port, clock):
        self.p = port
        self.clock = clock
        if hasattr(port, "events"):
            self.events = self._events

    def _events(self):
        self.clock.enter()
        try:
            return self.p.events()
        finally:
            self.clock.leave()

    def writable(self):
        self.clock.enter()
        try:
            return self.p.writable()
        finally:
            self.clock.leave()

    def write(self, mv):
        self.clock.enter()
        try:
            return self.p.write(mv)
        finally:
            self.clock.leave()

    def read_byte(self):
        self.clock.enter()
        try:
            return self.p.read_byte()
        finally:
            self.clock.leave()


def make(
    config="config.json",
    fields=None,
    loop=None,
    realtime=False,
    until_us=0,
    board_id="vboard-0",
    fw=None,
    log_limit=0,
    port=None,
    cfg_dict=None,
    hold_input_us=0,
    vboard=None,
    cpu=None,
    clock=None,
    board=None,
    watchdog_reset=False,
):
    """Build (app, holder) without running. holder["board"] is the emulated Board once the
    firmware has asked for its bus (tests use it for faults and the transaction log).
    ``vboard``: a world map (the config's "vboard" key) that replaces the config's own, so the
    emulated world (noise, faults) survives a config.json written by ``magloc flash``. ``cpu``: (factor,
    reference µs) turns the CPU cost model on (emu.VirtualClock.set_cpu): the clock then runs at the rate a
    Pico would, not at the bus-only rate."""
    _paths(fw or _default_fw())
    import app as appmod
    import emu
    import port as portmod

    # clock, board, watchdog_reset: a restart after the emulated watchdog reset the board (run()); the chips
    # keep their state, as a watchdog reset does not cut their power.
    clock = clock or emu.VirtualClock(realtime=realtime, limit_us=until_us)
    if cpu:
        # the CPU cost model: (factor, reference µs) as magloc.vboard.rp2040_figures has them
        clock.set_cpu(cpu[0], cpu[1])
    p = port or portmod.CDCPort()
    holder = {"clock": clock, "port": p, "board": None}
    outer = HeldInput(p, clock, hold_input_us) if hold_input_us else p
    if cpu:
        outer = HostPort(outer, clock)

    def on_fault(op, arg):
        if op == "stall_out":
            p.stalled = True
        elif op == "resume_out":
            p.stalled = False
        else:
            raise ValueError("unknown fault op " + str(op))

    def make_bus(cfg):
        if board is not None:
            holder["board"] = board
            return board.bus
        if vboard is not None:
            cfg = dict(cfg)
            cfg["vboard"] = vboard
        b = emu.Board(cfg, clock, fields, loop, log_limit, on_fault)
        holder["board"] = b
        return b.bus

    try:
        import micropython

        kbd = micropython.kbd_intr
    except (ImportError, AttributeError):
        kbd = None
    a = appmod.App(
        outer,
        clock,
        make_bus,
        cfg_dict if cfg_dict is not None else config,
        board_id,
        kbd,
        lambda ms: emu.VirtualWDT(clock, ms),
        watchdog_reset,
        None,
        lambda cfg: holder["board"].busctl,
    )
    holder["app"] = a
    return a, holder


def run(**kw):
    a, holder = make(**kw)
    import emu  # (on the path once make() has put it there)

    resets = 0
    while True:
        try:
            a.run()
        except SystemExit:
            pass  # --until-us reached
        except emu.WatchdogReset:
            # As a board does: the firmware starts again (reset cause WDT), the chips and the clock go on.
            resets += 1
            sys.stderr.write("vboard: watchdog reset at %d us\n" % holder["clock"].now_us())
            b = holder["board"]
            kw2 = dict(kw, clock=holder["clock"], board=b, watchdog_reset=True, port=holder["port"])
            a, holder = make(**kw2)
            continue
        break
    holder["watchdog_resets"] = resets
    return holder


def main(argv):
    kw = {}
    i = 1
    flags = {"--realtime": "realtime", "--loop": "loop"}
    opts = {
        "--config": "config",
        "--fields": "fields",
        "--until-us": "until_us",
        "--board-id": "board_id",
        "--fw": "fw",
        "--hold-input-us": "hold_input_us",
    }
    while i < len(argv):
        a = argv[i]
        if a in flags:
            kw[flags[a]] = True
            i += 1
        elif a in opts and i + 1 < len(argv):
            v = argv[i + 1]
            kw[opts[a]] = int(v) if a in ("--until-us", "--hold-input-us") else v
            i += 2
        else:
            sys.stderr.write(
                "usage: vboard_main.py [--config CFG.json] [--fields FILE [--loop]] "
                "[--realtime] [--until-us N] [--hold-input-us N] [--board-id ID] [--fw DIR]\n"
            )
            return 2
    run(**kw)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
