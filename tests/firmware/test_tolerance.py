"""The firmware against the chip's tolerances on the virtual board (MLX90393 datasheet Rev003): slow and
fast oscillators, burst mode, the RES 2/3 output range, TCMP_EN left on, another ordering code. Run
against the previous firmware (typical time + a fixed 816 µs overhead, int16 rails at RES 2/3, reg 1 kept
as found, no scan), these fail: 93 of 124 cycles with CHIP_ERROR and 620 SENSOR_LOST at OSR 3 / DF 7
10 % slow, a CHIP_ERROR in burst, RES 2 never SATURATED, TCMP_EN read as -32748. The OSR 0 / DF 2 case
passed there too (its fixed overhead exceeded 10 % of a 1.7 ms conversion) and guards the new wait."""

import pytest

from helpers.firmware import P, base_config, expected_counts

FIELDS = {str(i): [1000 * i - 7000, -450 * i + 3000, 20000 + 731 * i] for i in range(20)}


def cfg_with(osr=0, df=2, burst=False, **vb):
    c = base_config()
    c["mlx"].update(osr=osr, dig_filt=df, burst=burst)
    c["vboard"] = dict({"fields": FIELDS}, **vb)
    return c


def streams_clean(res, min_frames, allow_stale=0.0):
    """Whole cycles, no CHIP_ERROR, no sensor lost, and fresh correct data in (1 - allow_stale) of them."""
    assert sum(res.dec.rejections.values()) == 0
    assert len(res.data) >= min_frames
    assert not res.events_of(P.EV_SENSOR_LOST)
    assert not any(s & P.ST_CHIP_ERROR for f in res.data for s in f[6])
    fresh = 0
    for f in res.data[1:]:
        for i in range(20):
            if f[6][i] & P.ST_STALE:
                continue
            assert f[6][i] == 0
            bx, by, bz = FIELDS[str(i)]
            assert res.raw(f, i) == (expected_counts(bx), expected_counts(by), expected_counts(bz, z=True))
            fresh += 1
    assert fresh >= (1 - allow_stale) * 20 * (len(res.data) - 1)


@pytest.mark.parametrize(
    ("osr", "df", "until_us", "mp32"),
    [(3, 7, 7_000_000, False), (0, 2, 300_000, False), pytest.param(0, 2, 300_000, True, marks=pytest.mark.firmware)],
    ids=["osr3-df7", "osr0-df2", "osr0-df2-mp32"],
)
def test_every_chip_10_percent_slow(vboard, osr, df, until_us, mp32):
    res = vboard(cfg_with(osr, df, chip={"clock": 1100}), until_us, mp32=mp32)
    streams_clean(res, 8)
    (h,) = res.hellos
    # measured about 10 % above the typical time (+ the poll resolution: 0.5 %, at least ~150 µs)
    typ = 500 + 8 + 3 * (2 + 2**df) * 2**osr * 64
    assert typ * 1.09 <= h["tconv_meas_us"] <= typ * 1.105 + 160
    assert h["tconv_wait_us"] >= h["tconv_meas_us"] * 1.05 - 1


@pytest.mark.parametrize(("osr", "df", "until_us"), [(0, 2, 300_000), (2, 5, 1_500_000)])
def test_a_random_clock_factor_per_chip(vboard, osr, df, until_us):
    res = vboard(cfg_with(osr, df, seed=11, chip={"clock": "random"}), until_us)
    streams_clean(res, 8)


def test_fast_clock_keeps_the_datasheet_wait(vboard):
    res = vboard(cfg_with(1, 4, chip={"clock": 900}), 400_000)
    streams_clean(res, 10)
    (h,) = res.hellos
    assert h["tconv_wait_us"] == h["tconv_us"] * 11 // 10  # 1.05 x a fast chip is below the floor


@pytest.mark.parametrize("mp32", [False, pytest.param(True, marks=pytest.mark.firmware)], ids=["unix", "mp32"])
def test_burst_mode_with_a_slow_clock(vboard, mp32):
    res = vboard(cfg_with(1, 4, burst=True, chip={"clock": 1100}), 600_000, mp32=mp32)
    streams_clean(res, 20, allow_stale=0.2)  # a read that finds no new sample is STALE, never a fault


def test_res2_chip_in_a_strong_field_is_saturated(vboard):
    c = cfg_with()
    c["mlx"]["res"] = [2, 2, 2]
    c["vboard"]["fields"] = {"3": [15_000_000, 0, 0], "4": [-15_000_000, 0, 0], "5": [10_000_000, 0, 0]}
    res = vboard(c, 200_000)
    for f in res.data[1:]:
        # 15 mT at 0.601 µT/LSB is 24,958 counts: the chip reads its usable limit, 22,000
        assert f[6][3] & P.ST_SATURATED and res.raw(f, 3)[0] == 22000
        assert f[6][4] & P.ST_SATURATED and res.raw(f, 4)[0] == -22000
        assert f[6][5] == 0 and res.raw(f, 5)[0] == expected_counts(10_000_000, res=2)


def test_tcmp_en_left_on_is_corrected_and_reported(vboard):
    res = vboard(cfg_with(chips={"5": {"tcmp_on": True}}), 200_000)
    chip = {e[1]: e[2] for e in res.events_of(P.EV_CHIP)}
    assert sorted(chip) == list(range(20))
    # the first RM's status: D = 3, eight data bytes: the first cycle reads the temperature too (temp_every)
    assert chip[5] == "607c 0400 0000 -> 607c 0000 0008 rm 03"  # TCMP_EN (reg 1 bit 10) found on, now off
    assert chip[4] == "607c 0000 0000 -> 607c 0000 0008 rm 03"
    streams_clean(res, 10)  # with TCMP_EN on, sensor 5 would read about -32768 + its field


def test_a_chip_at_0x18_is_found_and_reported(vboard):
    # sensor 7 is configured at 0x0F (channel 1); its chip has ordering code -014: 0x18 + A1A0 = 0x1B
    res = vboard(cfg_with(chips={"7": {"code": 3}}), 200_000)
    (h,) = res.hellos
    assert [112, 1, 0x1B] in h["found"] and [112, 1, 0x0F] not in h["found"]
    (scan,) = res.events_of(P.EV_SCAN)
    assert scan == (P.EV_SCAN, 1, "19 of 20 found; extra 70/1/1b")
    assert all(f[6][7] & P.ST_MISSING for f in res.data)
    # configured where it is, it streams
    c = cfg_with(chips={"7": {"code": 3}})
    c["sensors"][7]["address"] = 0x1B
    res = vboard(c, 200_000)
    assert res.events_of(P.EV_SCAN) == [(P.EV_SCAN, 0, "20 of 20 found")]
    assert not any(f[6][7] & P.ST_MISSING for f in res.data)


def test_datasheet_noise_per_axis_on_the_board(vboard):
    import numpy as np

    from magloc.noise import chip_noise
    from magloc.vboard.world import noise_table_nt

    res = vboard(cfg_with(seed=5, noise_table_nt=noise_table_nt()), 100_000 + 60 * 7100)
    raw = np.array([[res.raw(f, i) for i in range(20)] for f in res.data[1:]], float)  # (T, 20, 3)
    want = chip_noise(0, 2) * 1e9 / np.array([150, 150, 242])  # counts RMS: 20, 20, 19
    got = raw.std(axis=0).mean(axis=0)
    assert got == pytest.approx(want, rel=0.12)
