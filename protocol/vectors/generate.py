"""Write the golden test vectors of protocol/SPEC.md §7.

Run from the repository root: ``python protocol/vectors/generate.py`` (or ``make vectors``). Only
rerun it when SPEC.md changes, and commit the outputs.

Each vector is ``NAME.bin`` (bytes exactly as on the serial line, device → host unless stated) and
``NAME.json``. The JSON is written from what this script *intended to send*, not from any decoder,
so decoders are tested against it independently:

```
{
  "description": str,
  "direction": "device-to-host" | "host-to-device",
  "frames":      [ frame, ... ]   # every frame a receiver must accept, in order (see below)
  "rejections":  {cause: count}   # SPEC §2.3, every cause present (0 if none)
  "alignment":   {counter: count} # SPEC §6 counters, device-to-host only
  "cycles":      [ {"seq", "t", "status", "valid", "field_ut"} ... ]   # SPEC §6 output, ids ascending
  "ids": [...]                    # output sensor order (ascending ids)
}
frame (device-to-host):
  HELLO: {"type": "HELLO", <every HELLO key of SPEC §3.1>}
  DATA:  {"type": "DATA", "seq", "t_us", "dur_us", "drops", "status": [N ints], "raw": [[x, y, z] * N]}
  EVENT: {"type": "EVENT", "code", "event": name, "arg", "text"}
  ACK:   {"type": "ACK", "cmd": name, "token"}
  TEMP:  {"type": "TEMP", "seq", "temp_c": [°C or null per sensor, scan order]}
frame (host-to-device):
  {"type": "START"|"STOP"|"INFO"|"REPL", "token"} or {"type": "SET", "token", "changes": {...}}
cycle: "t" firmware time in s since the last restart; "status" and "valid" per sensor; "field_ut"
  [[bx, by, bz] * N] in µT = raw × lsb_ut (lsb_ut as the float32 values sent in HELLO).
```

The script uses only the standard library plus the ``cobs`` and ``msgpack`` packages, and the
canonical encoders of ``magloc.wire.protocol``. The rejection causes and alignment counters it counts
come from SPEC.md's tables (§2.3, §6), not from the host's decoder, which a test holds to the same.
"""

from __future__ import annotations

import json
import random
import struct
import sys
import zlib
from pathlib import Path

from cobs import cobs

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "host" / "src"))

from magloc.wire import protocol as P  # noqa: E402

SPEC = HERE.parent / "SPEC.md"


def spec_column(section: str) -> tuple:
    """The backquoted names in the first column of the first table under SPEC.md's heading ``section``
    (e.g. ``"§6"``): the vectors take their names from the document, not from a decoder."""
    lines = SPEC.read_text(encoding="utf-8").splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("#") and f" {section} " in line)
    rows = []
    for line in lines[start + 1 :]:
        if line.startswith("#"):
            break
        if line.startswith("| `"):
            rows.append(line.split("`")[1])
        elif rows:
            break  # the end of the first table
    return tuple(rows)


CAUSES = spec_column("§2.3")  # rejection causes, in checking order
COUNTERS = spec_column("§6")  # alignment counters
LSB = (struct.unpack("<f", struct.pack("<f", 0.150))[0], struct.unpack("<f", struct.pack("<f", 0.242))[0])
PERIOD_US = 7100
TICKS = 1 << 30


def sensor_map(channels=5, addresses=(0x0C, 0x0D, 0x0E, 0x0F)):
    """Scan order is by channel then address; ids number the grid by address row, so they differ."""
    return [[ai * channels + ch, 0x70, ch, addr] for ch in range(channels) for ai, addr in enumerate(addresses)]


def hello_info(sensors, filt=1):
    return {
        "proto": [P.PROTO_MAJOR, P.PROTO_MINOR],
        "fw": "0.1.0",
        "board": "vectors-0001",
        "sensors": sensors,
        "mlx": {"gain_sel": 7, "res": [0, 0, 0], "osr": 0, "dig_filt": 2, "hallconf": 12, "osr2": 0, "burst": False},
        "lsb_ut": list(LSB),
        "filter": filt,
        "period_us": PERIOD_US,
        "tconv_us": 1760,
        "ticks_bits": 30,
        "tconv_meas_us": 1707,
        "tconv_wait_us": 1936,
        "found": [s[1:] for s in sensors],
        "temp_every": 10,
    }


class Stream:
    """Builds a byte stream and the JSON a receiver must decode from it."""

    def __init__(self, description, seed=1):
        self.out = bytearray()
        self.frames = []
        self.rej = dict.fromkeys(CAUSES, 0)
        self.cnt = dict.fromkeys(COUNTERS, 0)
        self.cycles = []
        self.rng = random.Random(seed)
        self.description = description
        self.sensors = None
        self.last_seq = None
        self.t_acc = 0
        self.last_tus = 0

    # -- raw pieces -----------------------------------------------------------------------------
    def put(self, body):
        self.out += P.frame(body)

    def hello(self, sensors, filt=1):
        info = hello_info(sensors, filt)
        self.put(P.encode_hello(info))
        self.frames.append({"type": "HELLO", **info})
        self.cnt["hellos"] += 1
        self.sensors = sensors
        self.last_seq = None
        return info

    def event(self, code, arg, text):
        self.put(P.encode_event(code, arg, text))
        self.frames.append({"type": "EVENT", "code": code, "event": P.EVENT_NAMES[code], "arg": arg, "text": text})
        self.cnt["events"] += 1

    def ack(self, cmd, token):
        self.put(P.encode_ack(cmd, token))
        self.frames.append({"type": "ACK", "cmd": P.TYPE_NAMES[cmd], "token": token})
        self.cnt["acks"] += 1

    def temp(self, seq, centi):
        """A TEMP frame (SPEC §3.5): centi-°C per sensor in scan order, None for no reading."""
        vals = [P.NO_TEMP if v is None else v for v in centi]
        self.put(P.encode_temp(seq, vals))
        self.frames.append({"type": "TEMP", "seq": seq, "temp_c": [None if v is None else v / 100 for v in centi]})
        self.cnt["temps"] += 1

    def data_body(self, seq, status, raw, drops=0, t_us=None):
        if t_us is None:
            t_us = (123456 + seq * PERIOD_US) % TICKS
        flat = b"".join(struct.pack("<hhh", *v) for v in raw)
        body = P.encode_data(seq, t_us, 6800, drops, bytes(status), flat)
        frame = {
            "type": "DATA",
            "seq": seq,
            "t_us": t_us,
            "dur_us": 6800,
            "drops": drops,
            "status": list(status),
            "raw": [list(v) for v in raw],
        }
        return body, frame

    def random_raw(self, n):
        return [[self.rng.randint(-3000, 3000) for _ in range(3)] for _ in range(n)]

    def data(self, seq, status=None, raw=None, drops=0, t_us=None, expect="cycle", restart=False):
        """Send one DATA frame. ``expect``: how alignment must treat it ('cycle', 'before_hello',
        'duplicate', 'out_of_order'); a cycle also accounts gaps and restarts as SPEC §6 says."""
        n = len(self.sensors) if self.sensors else 20
        status = [0] * n if status is None else status
        raw = self.random_raw(n) if raw is None else raw
        body, frame = self.data_body(seq, status, raw, drops, t_us)
        self.put(body)
        self.frames.append(frame)
        if expect == "before_hello":
            self.cnt["before_hello"] += 1
            return
        if expect == "duplicate":
            self.cnt["duplicates"] += 1
            return
        if expect == "out_of_order":
            self.cnt["out_of_order"] += 1
            return
        assert expect == "cycle"
        if self.last_seq is not None and not restart:
            d = (seq - self.last_seq) % (1 << 32)
            assert 1 <= d < (1 << 31)
            if d > 1:
                self.cnt["gaps"] += 1
                self.cnt["gap_cycles"] += d - 1
            self.t_acc += (frame["t_us"] - self.last_tus) % TICKS
        else:
            if restart:
                self.cnt["restarts"] += 1
            self.t_acc = 0
        self.last_seq = seq
        self.last_tus = frame["t_us"]
        self.cnt["device_drops"] += drops
        self.cnt["cycles"] += 1
        order = sorted(range(n), key=lambda i: self.sensors[i][0])
        unusable = P.ST_UNUSABLE
        self.cycles.append(
            {
                "seq": seq,
                "t": self.t_acc * 1e-6,
                "status": [status[i] for i in order],
                "valid": [not (status[i] & unusable) for i in order],
                "field_ut": [[raw[i][0] * LSB[0], raw[i][1] * LSB[0], raw[i][2] * LSB[1]] for i in order],
            }
        )

    def garbage(self, data, cause):
        """Insert bytes that a receiver must reject, as one frame, under ``cause``."""
        self.out += data
        self.rej[cause] += 1

    def write(self, name, direction="device-to-host"):
        (HERE / f"{name}.bin").write_bytes(bytes(self.out))
        doc = {
            "description": self.description,
            "direction": direction,
            "frames": self.frames,
            "rejections": self.rej,
        }
        if direction == "device-to-host":
            doc["alignment"] = self.cnt
            doc["ids"] = sorted(s[0] for s in self.sensors) if self.sensors else []
            doc["cycles"] = self.cycles
        (HERE / f"{name}.json").write_text(_dump(doc))
        print(f"{name}: {len(self.out)} bytes, {len(self.frames)} frames")


def _dump(doc: dict) -> str:
    """JSON with one frame or cycle per line: compact, yet readable in a diff."""
    lines = ["{"]
    items = list(doc.items())
    for i, (key, value) in enumerate(items):
        comma = "," if i < len(items) - 1 else ""
        if isinstance(value, list) and value and isinstance(value[0], dict):
            inner = ",\n".join("  " + json.dumps(v, separators=(",", ":")) for v in value)
            lines.append(f" {json.dumps(key)}: [\n{inner}\n ]{comma}")
        else:
            lines.append(f" {json.dumps(key)}: {json.dumps(value)}{comma}")
    lines.append("}")
    return "\n".join(lines) + "\n"


def classify(enc: bytes) -> str:
    """The SPEC §2.3 cause for an encoded frame known to be damaged (reference libraries only)."""
    try:
        dec = cobs.decode(enc)
    except cobs.DecodeError:
        return "cobs"
    if len(dec) < 5:
        return "cobs"
    if zlib.crc32(dec[:-4]) != int.from_bytes(dec[-4:], "little"):
        return "crc"
    raise AssertionError("damage left a valid frame; choose another")


def main():
    sensors = sensor_map()

    s = Stream("HELLO then 50 DATA frames of 20 sensors (scan order differs from id order)", seed=1)
    s.hello(sensors)
    for seq in range(50):
        s.data(seq)
    s.write("hello_50_data")

    s = Stream("starts in the middle of a DATA frame; DATA before HELLO is dropped; then HELLO and 20 cycles", seed=2)
    s.sensors = sensors
    body, _ = s.data_body(7, [0] * 20, s.random_raw(20))
    whole = P.frame(body)
    cut = whole[37:]  # the tail of frame 7 (it still ends with its delimiter)
    s.garbage(cut, classify(cut[:-1]))
    for seq in range(8, 12):
        s.data(seq, expect="before_hello")
    s.hello(sensors)
    for seq in range(12, 32):
        s.data(seq)
    s.write("mid_frame_start")

    s = Stream("sensor id 5 goes missing for cycles 10-19 and comes back (filter W=4: RESET then FILLING)", seed=3)
    s.hello(sensors, filt=4)
    idx = next(i for i, m in enumerate(sensors) if m[0] == 5)
    last_raw = None
    for seq in range(40):
        st = [0] * 20
        raw = s.random_raw(20)
        if seq < 3:
            st = [P.ST_FILLING | (P.ST_RESET if seq == 0 else 0)] * 20
        if 10 <= seq < 20:
            st[idx] = P.ST_MISSING
            raw[idx] = [0, 0, 0]
        elif seq == 20:
            st[idx] = P.ST_RESET | P.ST_FILLING
        elif 21 <= seq < 23:
            st[idx] = P.ST_FILLING
        s.data(seq, st, raw)
        if seq == 10:
            s.event(P.EV_SENSOR_LOST, 5, "sensor 5 (mux 0x70 ch 0 addr 0x0d) NACK")
        if seq == 19:
            s.event(P.EV_SENSOR_RECOVERED, 5, "sensor 5 back, re-initialized")
        last_raw = raw
    assert last_raw is not None
    s.write("sensor_missing")

    s = Stream("sequence number and timestamp wrap: seq 0xFFFFFFF0 .. 0x0000000F, t_us wraps at 2^30", seed=4)
    s.hello(sensors)
    t0 = TICKS - 16 * PERIOD_US + 55
    for k in range(32):
        seq = (0xFFFFFFF0 + k) % (1 << 32)
        s.data(seq, t_us=(t0 + k * PERIOD_US) % TICKS)
    s.write("seq_wrap")

    s = Stream("every kind of damage a serial line and a confused sender can produce, between good frames", seed=5)
    text = b"MicroPython v1.29.0 on 2026-12-01; Raspberry Pi Pico with RP2040\r\n>>> "
    s.garbage(text, classify(text))
    s.out += b"\x00"
    s.hello(sensors)
    seq = 0
    for k in range(30):
        if k == 3:  # bit flip inside a frame
            body, _ = s.data_body(seq, [0] * 20, s.random_raw(20))
            enc = bytearray(P.frame(body))
            enc[40] ^= 0x10
            if enc[40] == 0:
                enc[40] = 0x5A
            s.garbage(bytes(enc), classify(bytes(enc[1:-1])))
            seq += 1
        elif k == 6:  # frame cut short by the USB CDC write timeout: no trailing delimiter
            body, _ = s.data_body(seq, [0] * 20, s.random_raw(20))
            enc = P.frame(body)[:-60]
            s.garbage(enc, classify(enc[1:]))
            seq += 1
        elif k == 9:  # a deleted byte
            body, _ = s.data_body(seq, [0] * 20, s.random_raw(20))
            enc = P.frame(body)
            enc = enc[:70] + enc[71:]
            s.garbage(enc, classify(enc[1:-1]))
            seq += 1
        elif k == 12:  # an inserted byte
            body, _ = s.data_body(seq, [0] * 20, s.random_raw(20))
            enc = P.frame(body)
            enc = enc[:50] + b"\x77" + enc[50:]
            s.garbage(enc, classify(enc[1:-1]))
            seq += 1
        elif k == 14:  # valid CRC, not msgpack
            s.garbage(P.frame(b"\xc1\xc1\xc1"), "msgpack")
        elif k == 15:  # valid msgpack, wrong schema (DATA with 7 fields)
            s.garbage(P.frame(P._packb([1, 2, 0, 0, 0, 0, b"\x00"])), "schema")
        elif k == 16:  # unknown major version
            s.garbage(P.frame(P._packb([2, 2, seq, 0, 0, 0, bytes(20), bytes(120)])), "version")
        elif k == 17:  # unknown frame type
            s.garbage(P.frame(P._packb([1, 0x7F, 0])), "type")
        elif k == 18:  # a run longer than any frame
            s.garbage(bytes([0x55]) * 5000 + b"\x00", "oversize")
        elif k == 20:  # duplicate of the previous cycle
            prev = s.frames[-1]
            s.data(prev["seq"], prev["status"], prev["raw"], t_us=prev["t_us"], expect="duplicate")
        elif k == 22:  # two cycles the firmware skipped (not sent): a gap of 2, with drops reported
            seq += 2
            s.data(seq, drops=2)
            seq += 1
        elif k == 24:  # a stale frame from long ago arriving late
            s.data((seq - 1000) % (1 << 32), expect="out_of_order")
        else:
            s.data(seq)
            seq += 1
    s.write("corrupted")

    s = Stream("firmware restarts: once with BOOT+HELLO, once with seq back to 0 and every sensor RESET", seed=6)
    s.hello(sensors)
    for seq in range(20):
        s.data(seq)
    s.event(P.EV_BOOT, -1, "magloc fw 0.1.0 boot")
    s.hello(sensors)
    for seq in range(10):
        st = [P.ST_RESET] * 20 if seq == 0 else None
        s.data(seq, st)
    for seq in range(5):
        st = [P.ST_RESET] * 20 if seq == 0 else None
        s.data(seq, st, restart=(seq == 0))
    s.ack(P.INFO, 7)
    s.write("restart")

    s = Stream("temperature: a TEMP frame after every 10th DATA (temp_every 10), sensor id 3 missing in one", seed=8)
    s.hello(sensors)
    idx3 = next(i for i, m in enumerate(sensors) if m[0] == 3)
    for seq in range(31):
        st = [0] * 20
        raw = s.random_raw(20)
        if seq == 20:
            st[idx3] = P.ST_MISSING
            raw[idx3] = [0, 0, 0]
        s.data(seq, st, raw)
        if seq % 10 == 0:
            centi = [2500 + 10 * seq + 7 * i for i in range(20)]
            if seq == 20:
                centi[idx3] = None
            s.temp(seq, centi)
    s.put(P.encode_temp(31, [2500] * 19))  # a TEMP whose length is not 2·N: dropped (bad_size)
    s.frames.append({"type": "TEMP", "seq": 31, "temp_c": [25.0] * 19})
    s.cnt["bad_size"] += 1
    s.write("temperature")

    s = Stream("host-to-device commands, with garbage between them", seed=7)
    for kind, token, changes in (
        (P.INFO, 1, None),
        (P.START, 2, None),
        (P.SET, 3, {"filter": 4}),
        (P.SET, 4, {"period_us": 10000, "gain_sel": 5, "res": [0, 0, 1]}),
        (P.STOP, 5, None),
        (P.REPL, 6, None),
    ):
        s.put(P.encode_command(kind, token, changes))
        fr = {"type": P.TYPE_NAMES[kind], "token": token}
        if kind == P.SET:
            fr["changes"] = changes
        s.frames.append(fr)
        if token == 2:
            junk = b"\x03\x03\r\x01garbage\r\n"
            s.garbage(junk + b"\x00", classify(junk))
    s.write("commands", direction="host-to-device")


if __name__ == "__main__":
    main()
