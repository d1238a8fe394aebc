"""Firmware wire encoding == host protocol.py, byte for byte; golden vectors; constants."""

import json
import random
import sys

import pytest

from helpers.firmware import FW, ROOT, P

sys.path.insert(0, str(FW))
import wire  # noqa: E402

VECTORS = ROOT / "protocol" / "vectors"


def test_constants_match_protocol():
    names = [
        "PROTO_MAJOR",
        "PROTO_MINOR",
        "MAX_BODY",
        "MAX_ENCODED",
        "HELLO",
        "DATA",
        "EVENT",
        "ACK",
        "TEMP",
        "NO_TEMP",
        "START",
        "STOP",
        "INFO",
        "SET",
        "REPL",
        "ST_MISSING",
        "ST_STALE",
        "ST_SATURATED",
        "ST_CHIP_ERROR",
        "ST_RESET",
        "ST_FILLING",
    ]
    names += ["EV_" + n for n in P.EVENT_NAMES.values()]
    for n in names:
        assert getattr(wire, n) == getattr(P, n), n


def fill(df, seq, t, dur, drops, status, raw):
    df.reset_seq()
    for _ in range(seq):
        df.next_seq()
    df.set_times(t, dur, drops)
    df.status[:] = status
    df.raw[:] = raw


@pytest.mark.parametrize("n", [1, 20, 42, 43, 100, 255])
def test_data_frame_matches_encode_data(n):
    rng = random.Random(n)
    df = wire.DataFrame(n)
    for seq in (0, 1, 255, 256, 70000):
        status = bytes(rng.choice([0, 1, 2, 4, 0x30]) for _ in range(n))
        raw = bytes(rng.choice([0, 0, 1, 0xFF, rng.randrange(256)]) for _ in range(6 * n))
        t = rng.randrange(1 << 30)
        fill(df, seq, t, 7100, seq % 3, status, raw)
        body = P.encode_data(seq, t, 7100, seq % 3, status, raw)
        assert bytes(df.body_mv) == body
        assert bytes(df.encode()) == P.frame(body)


@pytest.mark.parametrize("n", [1, 20, 127, 128, 255])
def test_temp_frame_matches_encode_temp(n):
    rng = random.Random(n)
    tf = wire.TempFrame(n)
    df = wire.DataFrame(n)
    for seq in (0, 99, 70000):
        vals = [rng.choice([wire.NO_TEMP, -4000, 2537, 8500, rng.randrange(-32767, 32768)]) for _ in range(n)]
        for i, v in enumerate(vals):
            tf.put(i, v)
        fill(df, seq, 0, 0, 0, bytes(n), bytes(6 * n))
        assert bytes(tf.encode(df.body)) == P.frame(P.encode_temp(seq, vals))


def test_temp_frames_of_the_golden_vector():
    from magloc.wire.framing import FrameDecoder

    data = (VECTORS / "temperature.bin").read_bytes()
    temps = [f for f in FrameDecoder().feed(data) if f[1] == P.TEMP]
    assert len(temps) == 5
    for f in temps[:4]:
        n = len(f[3]) // 2
        tf = wire.TempFrame(n)
        df = wire.DataFrame(n)
        fill(df, f[2], 0, 0, 0, bytes(n), bytes(6 * n))
        for i in range(n):
            tf.put(i, int.from_bytes(f[3][2 * i : 2 * i + 2], "little", signed=True))
        assert bytes(tf.encode(df.body)) in data


def test_seq_wraps_in_place():
    df = wire.DataFrame(2)
    df.body[4:8] = b"\xff\xff\xff\xfe"
    df.next_seq()
    assert df.seq() == 0xFFFFFFFF
    df.next_seq()
    assert df.seq() == 0


def test_hello_event_ack_match_protocol(tmp_path, monkeypatch):
    monkeypatch.syspath_prepend(str(FW))
    import app as appmod
    import config

    cfg = config.validate(json.loads((FW / "config.json").read_text()))
    a = appmod.App(None, None, None, cfg, "board-x")
    a.cfg = cfg
    for g in range(8):
        for res in ([0, 0, 0], [3, 3, 1], [2, 2, 2]):
            cfg["mlx"]["gain_sel"] = g
            cfg["mlx"]["res"] = res
            info = a.hello_info()
            d = dict(info)
            d["mlx"] = dict(d["mlx"])
            d["lsb_ut"] = [f.v for f in d["lsb_ut"]]
            assert bytes(appmod.wire.packb([1, 1, info])) == P.encode_hello(d)
    for code, arg, text in [(1, 7, "x"), (5, -1, "bad frame"), (8, 0x70, "é" * 20), (3, -1, "")]:
        assert bytes(wire.packb([1, 3, code, arg, text])) == P.encode_event(code, arg, text)
    assert bytes(wire.packb([1, 4, 0x13, 65535])) == P.encode_ack(0x13, 65535)


def test_unpack_roundtrip_and_rejects():
    import msgpack

    for obj in [
        [1, 0x13, 5, {"filter": 4, "res": [1, 2, 3]}],
        [1, 0x10, 65535],
        -5,
        "x" * 40,
        2.5,
        None,
        True,
        b"\x00\x01",
        [-200, -40000, 2**40, {"a": [1.5]}],
    ]:
        assert wire.unpack(msgpack.packb(obj, use_bin_type=True)) == obj
    for bad in [b"", b"\xc1", b"\x92\x01", b"\x01\x02", b"\xa5ab"]:
        with pytest.raises(ValueError):
            wire.unpack(bad)
    for bad in [b"\x05\x01\x02\x03\x04", b"\x02\x01", b"\x01\x01\x01\x01\x01\x01"]:
        with pytest.raises(ValueError):
            wire.decode_frame(bad)
    assert wire.decode_frame(P.frame(b"\x93\x01\x12\x07")[1:-1]) == b"\x93\x01\x12\x07"


def test_cobs_matches_reference():
    from cobs import cobs

    rng = random.Random(3)
    for n in [1, 253, 254, 255, 508, 600]:
        for zeros in (0.0, 0.1, 0.5):
            src = bytearray(0 if rng.random() < zeros else rng.randrange(1, 256) for _ in range(n))
            dst = bytearray(wire.cobs_max(n) + 1)
            end = wire.cobs_encode_into(src, n, dst, 0)
            assert bytes(dst[:end]) == cobs.encode(bytes(src))
            assert wire.cobs_decode(dst[:end]) == src


def test_golden_vector_data_frames():
    js = VECTORS / "hello_50_data.json"
    bn = VECTORS / "hello_50_data.bin"
    if not js.exists() or not bn.exists():
        pytest.skip("protocol/vectors/hello_50_data.* not generated yet")
    vec = json.loads(js.read_text())
    wire_bytes = bn.read_bytes()
    datas = [f for f in vec["frames"] if f["type"] == "DATA"]
    assert len(datas) == 50
    df = wire.DataFrame(len(datas[0]["status"]))
    pos = 0
    for f in datas:
        raw = b"".join(int(v).to_bytes(2, "little", signed=True) for xyz in f["raw"] for v in xyz)
        fill(df, 0, f["t_us"], f["dur_us"], f["drops"], bytes(f["status"]), raw)
        df.body[4:8] = f["seq"].to_bytes(4, "big")
        enc = bytes(df.encode())
        k = wire_bytes.find(enc, pos)
        assert k >= 0, "firmware DATA frame seq %d not in the golden stream (in order)" % f["seq"]
        pos = k + len(enc) - 1


def test_host_accepts_the_1_3_hello_and_the_older_minors():
    from magloc.wire.framing import FrameDecoder

    doc = json.loads((VECTORS / "hello_50_data.json").read_text())
    info = {k: v for k, v in doc["frames"][0].items() if k != "type"}
    assert info["proto"] == [1, 3] and info["found"][0] == [112, 0, 12] and info["temp_every"] == 10
    for minor, drop in ((3, ()), (2, ("temp_every",)), (1, ("tconv_wait_us", "found", "temp_every"))):
        old = {k: v for k, v in info.items() if k not in drop}
        old["proto"] = [1, minor]
        (got,) = FrameDecoder().feed(P.frame(P.encode_hello(old)))
        assert got[1] == P.HELLO and all(k not in got[2] for k in drop)
