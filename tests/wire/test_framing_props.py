"""Property tests: the decoder under any corruption a serial line can produce (SPEC §2).

The decoder never raises, never emits a frame that differs from one that was sent, and emits
every frame the corruption did not touch, in order, whatever the chunk boundaries.
"""

import struct

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from magloc.wire import protocol as P
from magloc.wire.framing import FrameDecoder

SETTINGS = settings(
    max_examples=300,
    derandomize=True,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)


@st.composite
def bodies(draw):
    kind = draw(st.sampled_from(["data", "data", "data", "event", "ack"]))
    if kind == "data":
        n = draw(st.integers(1, 48))
        status = bytes(draw(st.lists(st.integers(0, 0x3F), min_size=n, max_size=n)))
        raw = b"".join(
            struct.pack("<h", v) for v in draw(st.lists(st.integers(-32768, 32767), min_size=3 * n, max_size=3 * n))
        )
        seq = draw(st.integers(0, 2**32 - 1))
        return P.encode_data(seq, draw(st.integers(0, 2**30 - 1)), 6800, draw(st.integers(0, 5)), status, raw)
    if kind == "event":
        return P.encode_event(draw(st.integers(1, 8)), draw(st.integers(-1, 300)), draw(st.text(max_size=20)))
    return P.encode_ack(draw(st.sampled_from([P.START, P.STOP, P.SET])), draw(st.integers(0, 65535)))


@st.composite
def corrupted_streams(draw):
    sent = draw(st.lists(bodies(), min_size=1, max_size=12, unique=True))  # distinct, so matching is exact
    stream = bytearray()
    spans = []
    for b in sent:
        start = len(stream)
        stream += P.frame(b)
        spans.append((start, len(stream)))  # includes both of the frame's own delimiters
    ops = draw(
        st.lists(
            st.tuples(
                st.sampled_from(["flip", "delete", "insert", "zero", "truncate"]),
                st.integers(0, len(stream) - 1),
                st.integers(0, 255),
            ),
            max_size=6,
            unique_by=lambda op: op[1],
        )
    )  # distinct positions: applied top-down, none shifts another
    touched = set()
    # Apply from the highest position down so earlier positions keep their meaning.
    for kind, pos, val in sorted(ops, key=lambda o: -o[1]):
        pos = min(pos, len(stream) - 1)
        if pos < 0:
            break
        if kind == "flip":
            stream[pos] ^= 1 << (val % 8)
        elif kind == "delete":
            del stream[pos]
        elif kind == "insert":
            stream.insert(pos, val)
        elif kind == "zero":
            stream[pos] = 0
        else:
            del stream[pos:]
        for i, (a, b) in enumerate(spans):
            if kind == "truncate" and b > pos or a <= pos < b or (kind == "insert" and pos == b):
                touched.add(i)
    cuts = sorted(draw(st.lists(st.integers(0, max(len(stream), 1)), max_size=10)))
    return sent, bytes(stream), touched, cuts


@pytest.mark.slow
@SETTINGS
@given(corrupted_streams())
def test_decoder_under_corruption(case):
    import msgpack

    sent, stream, touched, cuts = case
    dec = FrameDecoder()
    out = []
    prev = 0
    for c in cuts + [len(stream)]:
        out += dec.feed(stream[prev:c])
        prev = max(prev, c)
    sent_objs = [msgpack.unpackb(b, raw=False) for b in sent]
    # Never a frame that was not sent, and order preserved: output is a subsequence of sent.
    it = iter(range(len(sent_objs)))
    matched = []
    for obj in out:
        for i in it:
            if sent_objs[i] == obj:
                matched.append(i)
                break
        else:
            raise AssertionError(f"decoder emitted a frame that was not sent (or out of order): {obj!r}")
    # Every untouched frame comes out.
    missing = [i for i in range(len(sent)) if i not in touched and i not in matched]
    assert not missing, f"untouched frames lost: {missing}"


@SETTINGS
@given(st.binary(max_size=3000), st.lists(st.integers(1, 500), max_size=8))
def test_decoder_never_raises_on_garbage(data, sizes):
    dec = FrameDecoder()
    pos = 0
    for s in sizes + [len(data)]:
        for fr in dec.feed(data[pos : pos + s]):
            assert fr[0] == P.PROTO_MAJOR  # anything accepted passed every check
        pos += s
    assert dec.buffered <= P.MAX_ENCODED


def test_oversize_is_bounded_and_recovers():
    dec = FrameDecoder()
    good = P.frame(P.encode_ack(P.START, 1))
    for _ in range(10):
        assert dec.feed(b"\x55" * 1000) == []
        assert dec.buffered <= P.MAX_ENCODED
    got = dec.feed(b"\x00" + good)
    assert dec.rejections["oversize"] == 1
    assert [g[1] for g in got] == [P.ACK]


def test_all_causes_counted_individually():
    dec = FrameDecoder()
    dec.feed(P.frame(P.encode_ack(P.START, 1))[:-3] + b"\x00")  # cut: cobs or crc
    dec.feed(P.frame(b"\xc1"))  # msgpack
    dec.feed(P.frame(P._packb({"a": 1})))  # schema
    dec.feed(P.frame(P._packb([9, 2])))  # version
    dec.feed(P.frame(P._packb([1, 0x10, 1])))  # a command: wrong direction -> type
    r = dec.rejections
    assert r["cobs"] + r["crc"] == 1
    assert (r["msgpack"], r["schema"], r["version"], r["type"]) == (1, 1, 1, 1)
    assert dec.last_version == 9


def test_non_canonical_data_takes_the_general_path_and_decodes_the_same():
    import msgpack

    status, raw = bytes([0, 1, 2]), bytes(range(18))
    canonical = P.encode_data(5, 6, 7, 8, status, raw)
    compact = msgpack.packb([1, 2, 5, 6, 7, 8, status, raw], use_bin_type=True)  # fixints, not uint 32
    assert compact != canonical
    a, b = FrameDecoder(), FrameDecoder()
    assert a.feed(P.frame(canonical)) == b.feed(P.frame(compact)) == [[1, 2, 5, 6, 7, 8, status, raw]]
    # A canonical-looking prefix with a wrong inner length is refused, not misparsed.
    bad = bytearray(canonical)
    bad[24] = 4  # status length byte says 4, but 3 bytes follow before the raw header
    assert FrameDecoder().feed(P.frame(bytes(bad))) == []
