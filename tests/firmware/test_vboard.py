"""The real firmware on the virtual board, under the micropython unix port (and CPython)."""

import struct

import pytest

from helpers.firmware import P, base_config, command, expected_counts

FIELDS = {str(i): [1000 * i - 7000, -450 * i + 3000, 20000 + 731 * i] for i in range(20)}
# 20 sensors, 5 channels, 400 kHz: the bus time (7,100 µs); the SM -> RM wait (1.10 x 1,760 µs from the
# first acknowledged SM) is hidden by the 2,200 µs SM pass.
CYCLE_US = 7100
# Start-up before the first cycle: EX, RT, configuration, the bus scan of 0x0C-0x1B on every channel (a
# one-byte read per address) and the timing of every sensor's conversion: about 77 ms of virtual time.
# Event times below are after it.
S = 80_000


def write_field_file(path, steps, dt_us, flags=0):
    """The field-file format of firmware/README.md, written independently of emu.py."""
    out = b"MLXF" + struct.pack("<BBHIIII", 1, flags, 0, len(steps), len(steps[0]), dt_us, 0)
    for row in steps:
        for b in row:
            out += struct.pack("<iii", *b)
    path.write_bytes(out)


def cfg_with(**vb):
    c = base_config()
    c["vboard"] = dict({"fields": FIELDS}, **vb)
    return c


def check_aligned(res, n=20):
    seqs = [f[2] for f in res.data]
    assert seqs == list(range(seqs[0], seqs[0] + len(seqs))), "seq not consecutive"
    for f in res.data:
        assert len(f[6]) == n and len(f[7]) == 6 * n


def check_fields(res, frame, ids=range(20)):
    for i in ids:
        bx, by, bz = FIELDS[str(i)]
        assert res.raw(frame, i) == (expected_counts(bx), expected_counts(by), expected_counts(bz, z=True))


@pytest.mark.parametrize("interp", ["micropython", "cpython", pytest.param("mp32", marks=pytest.mark.firmware)])
def test_static_fields_streamed(vboard, interp):
    res = vboard(cfg_with(), S + 30 * CYCLE_US, cpython=interp == "cpython", mp32=interp == "mp32")
    assert res.events[0][0] == P.EV_BOOT
    assert sum(res.dec.rejections.values()) == 0
    (h,) = res.hellos
    assert h["sensors"] == [[i, 112, i // 4, 12 + i % 4] for i in range(20)]
    assert h["lsb_ut"] == pytest.approx([0.150, 0.242], rel=1e-6)
    # Rev003 Table 7 with the longest T_STBY: 600 + 8 + 3 x (2 + 2^2) x 64 µs
    assert h["tconv_us"] == 1760
    # Measured at start-up (SM, then NOP polls until SM_MODE clears): the emulated chip converts in the
    # typical time, 500 + 8 + 1,152 µs; each poll is one ~0.1 ms transaction plus a 50 µs pause.
    assert 1660 <= h["tconv_meas_us"] <= 1660 + 160
    assert h["tconv_wait_us"] == 1760 * 11 // 10  # the datasheet time + 10 % is the larger
    assert h["proto"] == [1, 3] and sorted(map(tuple, h["found"])) == [(112, i // 4, 12 + i % 4) for i in range(20)]
    assert h["temp_every"] == 100
    assert 25 <= len(res.data) <= 31
    check_aligned(res)
    assert res.data[0][2] == 0
    assert list(res.data[0][6]) == [P.ST_RESET] * 20  # restart visible to the host (SPEC §6)
    # The first cycle reads the temperature too: RM XYZT is 2 bytes (18 clocks) longer a sensor, and a TEMP
    # frame follows its DATA: the emulated chips sit at 25 °C (35 °C + (46244 - 46696) / 45.2 LSB/°C).
    # (its wait is 2**OSR2 x 192 µs x 1.1 longer too: no longer quite hidden by the 2.2 ms SM pass)
    assert 0 <= res.data[0][4] - (CYCLE_US + 20 * 18 * 2500 // 1000) <= 192 * 11 // 10
    k = res.frames.index(res.data[0])
    assert res.frames[k + 1][1] == P.TEMP and res.frames[k + 1][2] == 0
    assert [int.from_bytes(res.frames[k + 1][3][2 * i : 2 * i + 2], "little", signed=True) for i in range(20)] == [
        2500
    ] * 20
    assert sum(1 for f in res.frames if f[1] == P.TEMP) == 1  # every 100 cycles
    for f in res.data[1:]:
        assert list(f[6]) == [0] * 20
        check_fields(res, f)
        assert f[4] == CYCLE_US  # dur_us: first SM to end of last RM, in virtual µs
    ts = [f[3] for f in res.data[1:]]
    assert all(b - a == CYCLE_US for a, b in zip(ts, ts[1:]))


@pytest.mark.parametrize("interp", ["micropython", pytest.param("mp32", marks=pytest.mark.firmware)])
def test_unplug_and_replug(vboard, interp):
    cfg = cfg_with(
        faults=[{"t_us": S + 50_000, "op": "unplug", "sensor": 6}, {"t_us": S + 120_000, "op": "replug", "sensor": 6}]
    )
    cfg["retry_every"] = 3
    res = vboard(cfg, S + 220_000, mp32=interp == "mp32")
    check_aligned(res)
    lost = res.events_of(P.EV_SENSOR_LOST)
    rec = res.events_of(P.EV_SENSOR_RECOVERED)
    assert [e[1] for e in lost] == [6] and [e[1] for e in rec] == [6]
    st6 = [f[6][6] for f in res.data]
    missing = [k for k, s in enumerate(st6) if s & P.ST_MISSING]
    assert missing, "sensor 6 never flagged missing"
    assert missing == list(range(missing[0], missing[-1] + 1))
    first_back = missing[-1] + 1
    assert st6[first_back] & P.ST_RESET and not st6[first_back] & P.ST_MISSING
    for f in res.data:
        if f[6][6] & P.ST_MISSING:
            assert res.raw(f, 6) == (0, 0, 0)
        # the other sensors never stall or get flagged
        assert all(f[6][i] in (0, P.ST_RESET) for i in range(20) if i != 6)
    for f in res.data[first_back:]:
        check_fields(res, f)
    # the missing window matches the unplugged window (within retry_every cycles)
    t_missing = [res.data[k][3] for k in missing]
    assert S + 50_000 - CYCLE_US <= t_missing[0] <= S + 50_000 + CYCLE_US
    assert S + 120_000 - CYCLE_US <= t_missing[-1] <= S + 120_000 + 4 * CYCLE_US


def test_saturated_sensor(vboard):
    cfg = cfg_with(
        faults=[
            {"t_us": S + 40_000, "op": "saturate", "sensor": 3},
            {"t_us": S + 80_000, "op": "unsaturate", "sensor": 3},
        ]
    )
    cfg["filter"] = 2
    res = vboard(cfg, S + 130_000)
    check_aligned(res)
    st3 = [f[6][3] for f in res.data]
    sat = [k for k, s in enumerate(st3) if s & P.ST_SATURATED]
    assert len(sat) >= 4
    for k in sat:
        assert res.raw(res.data[k], 3) == (32767, 32767, 32767)
    after = sat[-1] + 1
    assert st3[after] == P.ST_FILLING  # the filter restarted after the saturated samples
    assert st3[after + 1] == 0
    check_fields(res, res.data[after + 1], [3])


def test_host_stops_reading(vboard):
    # The stall starts well after the first DATA frame (start-up takes ~33 ms of virtual time).
    cfg = cfg_with(faults=[{"t_us": S + 60_000, "op": "stall_out"}, {"t_us": S + 120_000, "op": "resume_out"}])
    res = vboard(cfg, S + 170_000)
    assert sum(res.dec.rejections.values()) == 0
    seqs = [f[2] for f in res.data]
    gaps = [(a, b, f[5]) for a, b, f in zip(seqs, seqs[1:], res.data[1:]) if b - a != 1]
    assert len(gaps) == 1
    a, b, drops = gaps[0]
    assert drops == b - a - 1 >= 7  # every cycle not sent is counted, none is silent
    assert all(f[5] == 0 for f in res.data if f[2] != b)


@pytest.mark.parametrize("interp", ["micropython", pytest.param("mp32", marks=pytest.mark.firmware)])
def test_garbage_and_malformed_commands(vboard, interp):
    junk = (
        b"hello\r\n\x00"  # text: a bad COBS/CRC frame
        + b"\x00\x05\x01\x02\x03\x04\x00"  # bad CRC
        + P.frame(b"\x93\x01\x55\x07")  # unknown type 0x55, token 7
        + P.frame(b"\xc1\xc1")  # invalid msgpack
        + P.frame(b"\x92\x01\x12")  # [1, INFO] without token
        + P.frame(P.encode_command(P.SET, 9, {"filter": 0}))  # out of range
        + P.frame(P.encode_command(P.SET, 10, {"bogus": 1}))
        + P.frame(b"\x94\x01\x13\x0b\x05")  # SET with a non-map
        + b"\x01" * 5000
        + b"\x00"  # oversize
        + command(P.INFO, 12)
    )
    res = vboard(cfg_with(), S + 40 * CYCLE_US, stdin=junk, hold_input_us=S + 10 * CYCLE_US, mp32=interp == "mp32")
    check_aligned(res)
    bad = res.events_of(P.EV_BAD_COMMAND)
    assert [e[1] for e in bad] == [-1, -1, 7, -1, -1, 11, -1]
    assert [e[1] for e in res.events_of(P.EV_SET_REJECTED)] == [9, 10]
    assert (P.INFO, 12) in res.acks and len(res.hellos) == 2
    assert len(res.data) >= 34  # the loop went on (start-up takes ~31 ms of the 284 ms)


@pytest.mark.parametrize("interp", ["micropython", pytest.param("mp32", marks=pytest.mark.firmware)])
def test_set_filter_window(vboard, tmp_path, interp):
    """SET filter=4 mid-run: ACK, new HELLO, FILLING, and each output is the rounded-half-up mean of the
    last 4 unfiltered samples (compared with an identical run without filter)."""
    steps = [[(300 * ((k * 7 + i) % 11) - 1500, 40 * k, -25 * k + 90 * i) for i in range(20)] for k in range(60)]
    ff = tmp_path / "ramp.mlxf"
    write_field_file(ff, steps, CYCLE_US)
    hold = S + 10 * CYCLE_US + 100
    set_cmd = command(P.SET, 33, {"filter": 4})
    info = command(P.INFO, 34)  # same bus traffic and answer length in the reference run
    m32 = interp == "mp32"
    ref = vboard(cfg_with(), S + 40 * CYCLE_US, stdin=info, fields=ff, hold_input_us=hold, mp32=m32)
    res = vboard(cfg_with(), S + 40 * CYCLE_US, stdin=set_cmd, fields=ff, hold_input_us=hold, mp32=m32)
    assert (P.SET, 33) in res.acks and [h["filter"] for h in res.hellos] == [1, 4]
    check_aligned(res)
    k0 = next(k for k, f in enumerate(res.data) if f[6][0] & P.ST_FILLING)
    assert [res.data[k0 + j][6][0] for j in range(4)] == [P.ST_FILLING] * 3 + [0]
    by_seq = {f[2]: f for f in ref.data}
    for f in res.data[k0:]:
        s = f[2]
        for i in (0, 5, 19):
            window = [ref.raw(by_seq[q], i) for q in range(max(res.data[k0][2], s - 3), s + 1)]
            n = len(window)
            want = tuple((sum(w[a] for w in window) + n // 2) // n for a in range(3))
            assert res.raw(f, i) == want
    assert any(ref.raw(by_seq[f[2]], 0) != res.raw(f, 0) for f in res.data[k0 + 4 :])


def test_bad_config_idles_and_answers(vboard):
    cfg = base_config()
    cfg["mlx"]["osr"] = 0
    cfg["mlx"]["dig_filt"] = 1  # forbidden pair
    stdin = command(P.INFO, 1) + command(P.START, 2) + command(P.STOP, 3)
    res = vboard(cfg, 50_000, stdin=stdin)
    rej = res.events_of(P.EV_CONFIG_REJECTED)
    assert len(rej) >= 3 and "osr/dig_filt" in rej[0][2]
    assert res.data == [] and res.hellos == []
    assert (P.INFO, 1) in res.acks and (P.STOP, 3) in res.acks
    res2 = vboard("{not json", 20_000, stdin=command(P.INFO, 4))
    assert res2.events_of(P.EV_CONFIG_REJECTED) and (P.INFO, 4) in res2.acks


def test_stop_start_repl(vboard):
    res = vboard(
        cfg_with(), S + 30 * CYCLE_US, stdin=command(P.STOP, 1) + command(P.START, 2), hold_input_us=S + 10 * CYCLE_US
    )
    assert res.acks == [(P.STOP, 1), (P.START, 2)]
    # START restarted seq at 0 with RESET on every sensor (SPEC §6 rule 4)
    restart = [k for k, f in enumerate(res.data) if f[2] == 0]
    assert len(restart) == 2 and all(list(res.data[k][6]) == [P.ST_RESET] * 20 for k in restart)
    assert list(res.data[restart[1] + 1][6]) == [0] * 20
    rep = vboard(cfg_with(), 10_000_000, stdin=command(P.REPL, 3), hold_input_us=S + 10 * CYCLE_US)
    assert rep.acks == [(P.REPL, 3)]
    # left the loop within a poll of the port (every 8 cycles, app._POLL_EVERY) of the input's arrival at 151 ms,
    # not at the 10 s limit
    assert 9 <= len(rep.data) <= 11 + 8


def test_inprocess_faults_and_log(inproc):
    cfg = cfg_with(
        faults=[
            # after the SET's re-initialisation (EX, RT, configure with TREF, re-timing: about 85 ms from S + 50 ms)
            {"t_us": S + 145_000, "op": "glitch", "sensor": 2},
            {"t_us": S + 160_000, "op": "mux_off", "sensor": 112},
            {"t_us": S + 195_000, "op": "mux_on", "sensor": 112},
        ]
    )
    cfg["retry_every"] = 2
    res, holder = inproc(
        cfg, S + 280_000, script=[(S + 50_000, command(P.SET, 5, {"gain_sel": 5, "res": 1}))], log_limit=100000
    )
    assert (P.SET, 5) in res.acks and res.hellos[-1]["mlx"]["res"] == [1, 1, 1]
    assert res.hellos[-1]["lsb_ut"] == pytest.approx([0.150 * 1.667 * 2, 0.242 * 1.667 * 2], rel=1e-6)
    st2 = [f[6][2] for f in res.data]
    assert any(s & P.ST_RESET and s & P.ST_STALE for s in st2)  # the chip reset itself
    assert res.events_of(P.EV_MUX_ERROR)
    # the mux is off: every sensor missing (sensor 2, reset by its glitch, waits STALE to be reconfigured)
    assert any(all(s & P.ST_MISSING for i, s in enumerate(f[6]) if i != 2) for f in res.data)
    last = res.data[-1]
    assert list(last[6]) == [0] * 20
    assert res.raw(last, 1) == (
        expected_counts(int(FIELDS["1"][0]), 5, 1),
        expected_counts(FIELDS["1"][1], 5, 1),
        expected_counts(FIELDS["1"][2], 5, 1, True),
    )
    assert holder["board"].bus.log and holder["board"].bus.nacks > 0
