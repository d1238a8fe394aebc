"""Board entry (RP2040 / ESP32-S3): stream the sensors named in ./config.json over USB CDC.

Ways back to the REPL (mpremote needs one: Ctrl-C is disabled while streaming, SPEC §4):
1. the REPL command (``magloc`` sends it before calling mpremote): the loop returns, the REPL starts;
2. the escape pin: hold ESCAPE_PIN (GP15 on a Pico) to GND at reset -> main.py exits at once;
3. the start-up delay: for START_DELAY_MS after reset, Ctrl-C still works (mpremote's
   ``\\r\\x03`` interrupts the sleep), before streaming disables it.
"""

import sys
import time

import machine

ESCAPE_PIN = 15  # GP15 on a Pico; pick a free GPIO on other boards
START_DELAY_MS = 1000


def _escape_requested():
    try:
        p = machine.Pin(ESCAPE_PIN, machine.Pin.IN, machine.Pin.PULL_UP)
        return p.value() == 0
    except Exception:
        return False


def main():
    if _escape_requested():
        print("magloc: escape pin held, staying in the REPL")
        return
    time.sleep_ms(START_DELAY_MS)  # Ctrl-C window (see above)
    import app
    import micropython
    import port
    import ubinascii

    def make_bus(cfg):
        c = cfg["i2c"]
        return machine.I2C(c["id"], scl=machine.Pin(c["scl"]), sda=machine.Pin(c["sda"]), freq=c["freq"])

    wdt_reset = False
    try:
        wdt_reset = machine.reset_cause() == machine.WDT_RESET
    except Exception:
        pass
    engine_factory = None
    if sys.platform == "rp2":
        try:
            import rp2i2c  # the passes on the I2C controller itself (needs its .mpy for armv6m or the .py)

            def engine_factory(cfg, bus):
                return rp2i2c.Engine(cfg["i2c"]["id"])
        except (ImportError, SyntaxError, ValueError):
            pass  # no native code: passes.BusEngine over machine.I2C (slower, same results)

    def busctl_factory(cfg):
        import busclear

        return busclear.PinBusCtl(cfg, make_bus, machine, time)

    board_id = ubinascii.hexlify(machine.unique_id()).decode()
    a = app.App(
        port.CDCPort(),
        time,
        make_bus,
        "config.json",
        board_id,
        micropython.kbd_intr,
        lambda ms: machine.WDT(timeout=ms),
        wdt_reset,
        engine_factory,
        busctl_factory,
    )
    a.run()


try:
    main()
except KeyboardInterrupt:
    pass  # Ctrl-C while stopped: fall through to the REPL
except Exception as e:  # never a traceback loop: report once and leave the REPL usable
    sys.print_exception(e)
