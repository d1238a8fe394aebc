"""What the pipeline tells the user, from crafted byte streams of the built-in 4x5 board (issue 21).

Counters need no fit: those tests feed with ``solve=False`` (a zero field would cold-start every cycle).

- a firmware reboot mid-run (BOOT, HELLO, seq back to 0) is a restart (defect 5: `restarts 0`);
- a HELLO whose settings differ from the layout's is refused in words (defect 3: a layout of another
  OSR or filter replayed to "converged" poses with only a noise warning);
- the rate comes from the board's timestamps (a short run said 273 Hz on a 140.8 Hz board);
- cycles without a pose are counted by cause, in words;
- the CHIP events of a start are one line in words, the registers only with ``verbose``.
"""

from __future__ import annotations

import copy
import struct

import pytest

from magloc.device.flash import DEFAULT_LAYOUT, firmware_config, validate_config
from magloc.errors import ProtocolError
from magloc.layout import load_layout
from magloc.live.loop import format_summary
from magloc.live.pipeline import Localizer, Pipeline
from magloc.wire import protocol as P

LAYOUT = load_layout(DEFAULT_LAYOUT)
WIRING = firmware_config(LAYOUT)["sensors"]  # scan order
CFG = validate_config(firmware_config(LAYOUT))
N = LAYOUT.n_sensors
PERIOD_US = 7100  # 140.8 Hz


def hello(**changes) -> bytes:
    info = {
        "proto": [1, 2],
        "fw": "t",
        "board": "b",
        "sensors": [[s["id"], s["mux"], s["channel"], s["address"]] for s in WIRING],
        "mlx": {**CFG["mlx"], "hallconf": 12},
        "lsb_ut": [0.15, 0.242],
        "filter": CFG["filter"],
        "period_us": CFG["period_us"],
        "tconv_us": 2000,
        "ticks_bits": 30,
    }
    for k, v in changes.items():
        if k in info["mlx"]:
            info["mlx"][k] = v
        else:
            info[k] = v
    return P.frame(P.encode_hello(info))


def data(seq, status=0, t0=0) -> bytes:
    raw = struct.pack("<hhh", 0, 0, 0) * N
    return P.frame(P.encode_data(seq, t0 + seq * PERIOD_US, 5000, 0, bytes([status] * N), raw))


def boot() -> bytes:
    return P.frame(P.encode_event(P.EV_BOOT, -1, ""))


def chip(sid, before="607c 0000 0000", after="607c 0000 0008", rm="02") -> bytes:
    return P.frame(P.encode_event(P.EV_CHIP, sid, f"{before} -> {after} rm {rm}"))


def cycles(first, n, filling_first=3, t0=0) -> bytes:
    """``n`` cycles from seq ``first``: the first ``filling_first`` flagged FILLING (and RESET at seq 0)."""
    out = b""
    for k in range(first, first + n):
        st = (P.ST_FILLING if k - first < filling_first else 0) | (P.ST_RESET if k == 0 else 0)
        out += data(k, st, t0)
    return out


def pipeline(**kw) -> Pipeline:
    return Pipeline(Localizer(LAYOUT), **kw)


def test_a_reboot_mid_run_is_a_restart():
    p = pipeline()
    p.feed(hello() + cycles(0, 30), solve=False)
    p.feed(boot() + hello() + cycles(0, 30), solve=False)  # the firmware restarted: BOOT, HELLO, seq 0 again
    c = p.counts()
    assert c["alignment"]["cycles"] == 60
    assert c["restarts"] == 1
    assert "restarts 1;" in format_summary(c, 1.0)


def test_a_reboot_whose_hello_was_lost_is_counted_once():
    p = pipeline()
    p.feed(hello() + cycles(0, 30), solve=False)
    p.feed(boot(), solve=False)
    p.feed(cycles(0, 30), solve=False)  # seq back to 0 with RESET on every sensor: the aligner's own rule
    assert p.counts()["restarts"] == 1
    p.feed(hello() + cycles(30, 5, 0), solve=False)  # the HELLO asked for later: no second restart
    assert p.counts()["restarts"] == 1


def test_a_hello_on_request_is_no_restart():
    p = pipeline()
    p.feed(boot() + hello() + cycles(0, 30), solve=False)  # the boot before the first HELLO is the start, not a restart
    p.feed(hello() + cycles(30, 30, 0), solve=False)  # INFO answered mid-run: seq goes on
    assert p.counts()["restarts"] == 0


def test_the_rate_is_the_boards_own():
    p = pipeline()
    p.feed(hello() + cycles(0, 40), solve=False)
    c = p.counts()
    assert c["board_rate"] == pytest.approx(1e6 / PERIOD_US)
    # 40 cycles seen in 0.1 s of wall clock would be 400 Hz; the board says 140.8
    assert "40 cycles in 0.1 s (140.8 Hz by the board's clock)" in format_summary(c, 0.1)


def test_the_rate_skips_a_restart_and_counts_lost_cycles():
    p = pipeline()
    p.feed(hello() + cycles(0, 20) + data(25) + data(26), solve=False)  # 4 cycles lost: still one step per board cycle
    p.feed(boot() + hello() + cycles(0, 20, t0=123_456), solve=False)
    assert p.counts()["board_rate"] == pytest.approx(1e6 / PERIOD_US)


def test_cycles_without_a_pose_are_counted_by_cause_in_words():
    p = pipeline()
    p.feed(hello() + cycles(0, 20))  # no magnet: a zero field
    c = p.counts()
    assert c["no_pose"] == {"filling": 3, -4: 17}
    s = format_summary(c, 1.0)
    assert "no pose in 20 of 20 solved cycles: 17 no magnet (the field is not above the noise), 3 filter filling" in s


@pytest.mark.parametrize(
    ("change", "words"),
    [({"osr": 1}, "mlx osr: board 1, layout 0"), ({"filter": 1}, "filter: board 1, layout 4")],
)
def test_a_board_with_other_settings_than_the_layout_is_refused(change, words):
    p = pipeline(source="the recording's board")
    with pytest.raises(ProtocolError) as e:
        p.feed(hello(**change) + cycles(0, 5))
    msg = str(e.value)
    assert msg.startswith("the recording's board ran other settings than") and words in msg
    assert "magloc flash" in msg and p.counts()["solved"] == 0


def test_another_period_is_only_noted():
    notes = []
    p = pipeline(on_warning=notes.append)
    p.feed(hello(period_us=10_000) + cycles(0, 5))
    assert p.counts()["solved"] == 5
    assert len(notes) == 1 and "period_us: board 10000, layout 0" in notes[0]


def test_a_layout_without_wiring_is_compared_on_its_settings():
    bare = copy.copy(LAYOUT).replace(mux=None, channel=None, address=None)
    Pipeline(Localizer(bare)).feed(hello() + cycles(0, 3))
    with pytest.raises(ProtocolError, match="dig_filt: board 7, layout 2"):
        Pipeline(Localizer(bare)).feed(hello(dig_filt=7) + cycles(0, 3))


def test_chip_events_are_one_line_in_words():
    events, chips = [], []
    p = pipeline(on_event=lambda *e: events.append(e), on_chips=chips.append)
    odd = chip(5, before="607c 0400 0000", after="607c 0000 0009")  # TCMP_EN was on; reads back OSR 1
    p.feed(hello() + b"".join(chip(int(i)) for i in LAYOUT.ids if i != 5) + odd + cycles(0, 2))
    assert events == []  # no register dump
    assert len(chips) == 1
    line = chips[0]
    assert line.startswith("20 sensors configured: GAIN_SEL 7, RES 0/0/0, OSR 0, DIG_FILT 2, HALLCONF 0xC (19 of them)")
    assert "sensor ids 5: GAIN_SEL 7, RES 0/0/0, OSR 1, DIG_FILT 2" in line
    assert "temperature compensation was on in sensor ids 5 and is now off" in line
    assert "-v shows the registers" in line


def test_verbose_shows_the_registers_too():
    events, chips = [], []
    p = pipeline(on_event=lambda *e: events.append(e), on_chips=chips.append, verbose=True)
    p.feed(hello() + b"".join(chip(int(i)) for i in LAYOUT.ids) + cycles(0, 1))
    assert len(events) == 20 and all(e[0] == P.EV_CHIP for e in events) and len(chips) == 1
