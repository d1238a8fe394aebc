"""The temperature on the virtual board: every temp_every-th cycle reads T with X Y Z and a TEMP frame follows
its DATA (protocol/SPEC.md §3.5); the emulated chips warm up and drift as the datasheet's bands allow."""

import pytest
from test_vboard import CYCLE_US, S

from helpers.firmware import P, base_config, expected_counts

FIELD = [20_000, -15_000, 30_000]  # nT, every sensor


def temps(f):
    return [int.from_bytes(f[3][2 * i : 2 * i + 2], "little", signed=True) for i in range(len(f[3]) // 2)]


@pytest.mark.parametrize("interp", ["micropython", "cpython"])
def test_a_warm_up_is_streamed_and_drifts_the_readings(vboard, interp):
    # 25 °C rising 10 °C in 1 s. Sensor 0: offset drift at the datasheet's band edge (+1000 LSB at 85 °C) with
    # the straight-line shape; sensor 1: -3 % sensitivity at 85 °C; the rest do not drift.
    c = base_config(temp_every=10)
    c["vboard"] = {
        "fields": {str(i): FIELD for i in range(20)},
        "temp_c": 25,
        "warm_c": 10,
        "warm_s": 1,
        "chips": {
            "0": {"tc_off_lsb": [1000, 0, 0], "tc_shape": "lin"},
            "1": {"tc_sens_ppm": [0, 0, -30000], "tc_shape": "lin"},
        },
    }
    res = vboard(c, 1_300_000, cpython=interp == "cpython")
    (h,) = res.hellos
    assert h["temp_every"] == 10
    tf = [f for f in res.frames if f[1] == P.TEMP]
    by_seq = {f[2]: f for f in res.data}
    assert len(tf) >= (1_300_000 - S) // (10 * CYCLE_US) - 2
    for f in tf:
        d = by_seq[f[2]]  # the DATA frame of the cycle that measured it
        assert d[2] % 10 == 0
        # the board's temperature when the RM pass read it, within the cycle: 25 + 10 °C * t / 1 s (the emulator's
        # linear warm-up, in 10 ms steps), to within the chip's resolution, 1/45.2 °C
        lo, hi = (2500 + 1000 * min(t // 10_000, 100) // 100 for t in (d[3], d[3] + d[4]))
        assert all(lo - 3 <= v <= hi + 1 for v in temps(f)), (d[3], temps(f)[:3], lo, hi)
    last = res.data[-1]
    assert temps(tf[-1]) == [3500] * 20  # 35.00 °C once the warm-up is over
    # at 35 °C, 10/60 of the way to 85 °C on the straight line: sensor 0's X offset is 1000 / 6 LSB, sensor 1's Z
    # sensitivity 0.5 % low; the others read the field
    x0 = expected_counts(FIELD[0])
    assert res.raw(last, 0)[0] == x0 + 166  # 1000 x 150 nT x 100 / 600 = 25 000 nT: 166.7 LSB, floored in nT
    z1 = res.raw(last, 1)[2]
    assert z1 == expected_counts(FIELD[2] - FIELD[2] * 500 // 100_000, z=True)
    assert res.raw(last, 2) == (expected_counts(FIELD[0]), expected_counts(FIELD[1]), expected_counts(FIELD[2], z=True))


def test_burst_mode_streams_no_temperature(vboard):
    c = base_config(temp_every=10)
    c["mlx"]["burst"] = True
    c["vboard"] = {"fields": {str(i): FIELD for i in range(20)}}
    res = vboard(c, 300_000)
    (h,) = res.hellos
    assert h["temp_every"] == 0 and len(res.data) > 20
    assert not [f for f in res.frames if f[1] == P.TEMP]


def test_no_temp_when_off_and_none_for_a_missing_sensor(vboard):
    c = base_config(temp_every=0)
    c["vboard"] = {"fields": {str(i): FIELD for i in range(20)}}
    res = vboard(c, 200_000)
    assert res.hellos[0]["temp_every"] == 0 and not [f for f in res.frames if f[1] == P.TEMP]
    c = base_config(temp_every=5)
    c["vboard"] = {"fields": {str(i): FIELD for i in range(20)}, "absent": [7]}
    res = vboard(c, 200_000)
    tf = [f for f in res.frames if f[1] == P.TEMP]
    assert len(tf) >= 3
    assert all(temps(f)[7] == P.NO_TEMP and temps(f)[6] == 2500 for f in tf)
