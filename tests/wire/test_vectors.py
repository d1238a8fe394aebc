"""Every golden vector of protocol/vectors decodes exactly to its JSON (SPEC §7)."""

import json
from pathlib import Path

import numpy as np
import pytest

from magloc.wire import protocol as P
from magloc.wire.align import CycleAligner
from magloc.wire.framing import FrameDecoder, frame_to_dict

VECTORS = Path(__file__).resolve().parents[2] / "protocol" / "vectors"
NAMES = sorted(p.stem for p in VECTORS.glob("*.bin"))


def load(name):
    return (VECTORS / f"{name}.bin").read_bytes(), json.loads((VECTORS / f"{name}.json").read_text())


def decode_all(data, doc, chunk=None):
    accept = P.COMMAND_TYPES if doc["direction"] == "host-to-device" else None
    dec = FrameDecoder(accept=accept)
    al = CycleAligner()
    frames, batches = [], []
    step = chunk or len(data)
    for i in range(0, len(data), step):
        got = dec.feed(data[i : i + step])
        frames += got
        if accept is None:
            batches += al.push(got)
    return dec, al, frames, batches


def test_vectors_exist():
    assert {
        "hello_50_data",
        "mid_frame_start",
        "sensor_missing",
        "seq_wrap",
        "corrupted",
        "restart",
        "commands",
    } <= set(NAMES)


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("chunk", [None, 1, 7, 64])
def test_vector_frames_and_rejections(name, chunk):
    data, doc = load(name)
    dec, al, frames, _ = decode_all(data, doc, chunk)
    assert [frame_to_dict(f) for f in frames] == doc["frames"]
    assert dec.rejections == doc["rejections"]
    if "alignment" in doc:
        assert al.counters == doc["alignment"]


@pytest.mark.parametrize("name", [n for n in NAMES if n != "commands"])
def test_vector_cycles(name):
    data, doc = load(name)
    _, _, _, batches = decode_all(data, doc, 13)
    cycles = [c for b in batches for c in b]
    assert len(cycles) == len(doc["cycles"])
    for got, want in zip(cycles, doc["cycles"]):
        assert got.seq == want["seq"]
        assert got.t == pytest.approx(want["t"], abs=1e-9)
        assert got.ids.tolist() == doc["ids"]
        assert got.status.tolist() == want["status"]
        assert got.valid.tolist() == want["valid"]
        np.testing.assert_allclose(got.field_ut, np.array(want["field_ut"]), rtol=0, atol=1e-9)


def test_canonical_encoding_reproduces_vector_bytes():
    """The canonical encoders give back the vector's bytes from its JSON (what a firmware must emit)."""
    data, doc = load("hello_50_data")
    out = bytearray()
    for f in doc["frames"]:
        if f["type"] == "HELLO":
            info = {k: v for k, v in f.items() if k != "type"}
            out += P.frame(P.encode_hello(info))
        else:
            raw = b"".join(int(v).to_bytes(2, "little", signed=True) for xyz in f["raw"] for v in xyz)
            out += P.frame(P.encode_data(f["seq"], f["t_us"], f["dur_us"], f["drops"], bytes(f["status"]), raw))
    assert bytes(out) == data


def test_data_body_layout_matches_spec():
    body = P.encode_data(0x01020304, 5, 6, 7, bytes(20), bytes(120))
    assert len(body) == 167  # SPEC §3.2: 167 bytes for N = 20
    assert body[:8] == bytes([0x98, 0x01, 0x02, 0xCE, 1, 2, 3, 4])
    big = P.encode_data(0, 0, 0, 0, bytes(50), bytes(300))
    assert big[23:25] == bytes([0xC4, 50]) and big[75:78] == bytes([0xC5, 0x01, 0x2C])


def test_a_1_0_hello_without_the_1_1_key_is_accepted():
    from magloc.wire.framing import FrameDecoder

    _, doc = load("hello_50_data")
    info = {k: v for k, v in doc["frames"][0].items() if k not in ("type", *P.HELLO_KEYS_ADDED)}
    info["proto"] = [1, 0]
    (got,) = FrameDecoder().feed(P.frame(P.encode_hello(info)))
    assert got[1] == P.HELLO and "tconv_meas_us" not in got[2]
    bad = dict(info, tconv_meas_us="soon")
    dec = FrameDecoder()
    assert dec.feed(P.frame(P.encode_hello(bad))) == [] and dec.rejections["schema"] == 1


def test_the_host_counts_what_the_spec_names_in_its_order():
    """The generator takes the rejection causes (§2.3) and alignment counters (§6) from SPEC.md's
    tables; the host's tuples must list the same names in the same order."""
    import importlib.util

    from magloc.wire.align import ALIGN_COUNTERS
    from magloc.wire.framing import REJECTION_CAUSES

    spec = importlib.util.spec_from_file_location("generate", VECTORS / "generate.py")
    gen = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(gen)
    assert gen.CAUSES == REJECTION_CAUSES and len(gen.CAUSES) == 7
    assert gen.COUNTERS == ALIGN_COUNTERS and len(gen.COUNTERS) == 13
