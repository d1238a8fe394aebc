"""Cycle alignment (SPEC §6): each situation gives the documented result and counter."""

import struct

import numpy as np
import pytest

from magloc.wire import protocol as P
from magloc.wire.align import CycleAligner
from magloc.wire.framing import FrameDecoder

SENSORS = [[3, 0x70, 0, 0x0C], [1, 0x70, 0, 0x0D], [2, 0x70, 1, 0x0C]]  # scan order != id order


def hello(sensors=SENSORS, lsb=(0.15, 0.242)):
    return {
        "proto": [1, 0],
        "fw": "t",
        "board": "b",
        "sensors": sensors,
        "mlx": {"gain_sel": 7, "res": [0, 0, 0], "osr": 0, "dig_filt": 2, "hallconf": 12, "osr2": 0, "burst": False},
        "lsb_ut": list(lsb),
        "filter": 1,
        "period_us": 1000,
        "tconv_us": 900,
        "ticks_bits": 30,
    }


def data(seq, raw=None, status=None, t_us=None, drops=0, n=3):
    v = seq % 1000
    raw = raw if raw is not None else [[v, -v, 2 * v]] * n
    status = bytes(status if status is not None else [0] * n)
    flat = b"".join(struct.pack("<hhh", *v) for v in raw)
    return P.encode_data(seq, (seq * 1000 if t_us is None else t_us), 500, drops, status, flat)


def run(bodies, expected_ids=None):
    dec = FrameDecoder()
    al = CycleAligner(expected_ids=expected_ids)
    stream = b"".join(P.frame(b if isinstance(b, bytes) else P.encode_hello(b)) for b in bodies)
    cycles = [c for batch in al.push(dec.feed(stream)) for c in batch]
    return al, cycles


def test_partial_first_cycle_and_data_before_hello_are_dropped():
    frame5 = P.frame(data(5))
    stream = frame5[9:] + P.frame(data(6)) + P.frame(P.encode_hello(hello())) + P.frame(data(7)) + P.frame(data(8))
    dec, al = FrameDecoder(), CycleAligner()
    cycles = [c for b in al.push(dec.feed(stream)) for c in b]
    assert sum(dec.rejections.values()) == 1
    assert al.counters["before_hello"] == 1
    assert [c.seq for c in cycles] == [7, 8]


def test_reorders_to_sensor_id_order_and_scales_to_microtesla():
    raw = [[10, 20, 30], [-1, -2, -3], [100, 0, -100]]  # scan order: ids 3, 1, 2
    al, (c,) = run([hello(), data(0, raw=raw, status=[0, P.ST_MISSING, P.ST_FILLING])])
    assert c.ids.tolist() == [1, 2, 3]
    np.testing.assert_allclose(c.field_ut, [[-0.15, -0.3, -3 * 0.242], [15.0, 0, -24.2], [1.5, 3.0, 30 * 0.242]])
    assert c.valid.tolist() == [False, True, True]
    assert c.status.tolist() == [P.ST_MISSING, P.ST_FILLING, 0]


def test_gap_duplicate_out_of_order():
    al, cycles = run([hello(), data(0), data(1), data(4), data(4), data(2), data(5)])
    assert [c.seq for c in cycles] == [0, 1, 4, 5]
    c = al.counters
    assert (c["gaps"], c["gap_cycles"], c["duplicates"], c["out_of_order"]) == (1, 2, 1, 1)


def test_restart_by_sequence_reset_and_time_restarts():
    al, cycles = run([hello(), data(1000), data(1001), data(0, t_us=50), data(1, t_us=1050)])
    assert [c.seq for c in cycles] == [1000, 1001, 0, 1]
    assert al.counters["restarts"] == 1 and al.counters["out_of_order"] == 0
    assert [round(c.t, 6) for c in cycles] == [0.0, 0.001, 0.0, 0.001]


def test_restart_by_reset_bits_with_large_seq():
    al, cycles = run([hello(), data(9000), data(5000, status=[P.ST_RESET] * 3)])
    assert [c.seq for c in cycles] == [9000, 5000]
    assert al.counters["restarts"] == 1


def test_new_hello_starts_tracking_anew():
    al, cycles = run([hello(), data(10), data(11), hello(), data(3), data(4)])
    assert [c.seq for c in cycles] == [10, 11, 3, 4]
    assert al.counters["out_of_order"] == 0 and al.counters["hellos"] == 2


def test_timestamp_unwraps_modulo_ticks():
    top = (1 << 30) - 300
    al, cycles = run([hello(), data(0, t_us=top), data(1, t_us=700), data(2, t_us=1700)])
    assert [round(c.t * 1e6) for c in cycles] == [0, 1000, 2000]


def test_layout_mismatch_refuses_map_and_data():
    al, cycles = run([hello(), data(0), data(1)], expected_ids=[1, 2, 3, 4])
    assert cycles == []
    assert al.counters["map_mismatch"] == 1 and al.counters["before_hello"] == 2
    assert "[4]" in al.mismatch


def test_wrong_sensor_count_is_bad_size():
    al, cycles = run([hello(), data(0), data(1, n=4), data(2)])
    assert [c.seq for c in cycles] == [0, 2]
    assert al.counters["bad_size"] == 1 and al.counters["gaps"] == 1


def test_map_change_splits_batches():
    dec, al = FrameDecoder(), CycleAligner()
    two = [[1, 0x70, 0, 0x0C], [2, 0x70, 0, 0x0D]]
    stream = b"".join(
        P.frame(b) for b in (P.encode_hello(hello()), data(0), P.encode_hello(hello(two)), data(0, n=2), data(1, n=2))
    )
    batches = al.push(dec.feed(stream))
    assert [len(b) for b in batches] == [1, 2]
    assert batches[0].field_ut.shape == (1, 3, 3) and batches[1].field_ut.shape == (2, 2, 3)


def test_device_drops_events_and_acks():
    bodies = [hello(), data(0, drops=3), P.encode_event(P.EV_SENSOR_LOST, 2, "gone"), P.encode_ack(P.INFO, 9)]
    al, cycles = run(bodies)
    assert al.counters["device_drops"] == 3
    assert al.events == [(P.EV_SENSOR_LOST, 2, "gone")] and al.acks == [(P.INFO, 9)]


@pytest.mark.parametrize("seq", [0xFFFFFFFE])
def test_wrap_is_not_a_restart(seq):
    al, cycles = run([hello(), data(seq), data(seq + 1), data(0), data(1)])
    assert [c.seq for c in cycles] == [seq, seq + 1, 0, 1]
    assert al.counters["restarts"] == 0 and al.counters["gaps"] == 0
