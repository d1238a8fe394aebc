"""Burst mode (SB): the chips convert continuously and each cycle is an RM pass only."""

from helpers.firmware import P, base_config, expected_counts

FIELDS = {str(i): [900 * i - 6000, -400 * i + 2500, 15000 + 611 * i] for i in range(20)}


def test_burst_mode_streams_whole_cycles_with_fresh_data(vboard):
    cfg = base_config()
    cfg["mlx"]["burst"] = True
    cfg["vboard"] = {"fields": FIELDS}
    res = vboard(cfg, 300_000)
    (h,) = res.hellos
    assert h["mlx"]["burst"] is True
    assert sum(res.dec.rejections.values()) == 0
    seqs = [f[2] for f in res.data]
    assert len(seqs) > 20 and seqs == list(range(seqs[0], seqs[0] + len(seqs)))
    good = [f for f in res.data[1:] if not any(f[6])]
    assert len(good) >= len(res.data) - 3  # start-up cycles aside, every sensor fresh and valid
    for f in good:
        for i in (0, 7, 19):
            bx, by, bz = FIELDS[str(i)]
            assert res.raw(f, i) == (expected_counts(bx), expected_counts(by), expected_counts(bz, z=True))
    # No SM in the cycle: the burst cycle is shorter than the SM + RM cycle (7.1 ms for this topology).
    durs = sorted(f[4] for f in good)
    assert durs[len(durs) // 2] < 7100
    assert not res.events_of(P.EV_SENSOR_LOST)


def test_a_chip_that_leaves_burst_mode_is_started_again(vboard):
    # Out of burst mode without a reset (no RS: an EX, a glitch), a chip answers every RM with ERROR: "no
    # new sample" in burst mode, STALE forever. Its status byte lacks BURST_MODE: the firmware sends SB again.
    cfg = base_config()
    cfg["mlx"]["burst"] = True
    t = 120_000
    cfg["vboard"] = {"fields": FIELDS, "faults": [{"t_us": t, "op": "exit_burst", "sensor": 5}]}
    res = vboard(cfg, 300_000)
    after = [f for f in res.data if f[3] > t - 7000]  # the cycle under way at t too
    st5 = [f[6][5] for f in after]
    assert len(after) > 20
    assert 1 <= sum(1 for s in st5 if s & P.ST_STALE) <= 2  # the RM that found it out of burst mode
    assert st5[-10:] == [0] * 10  # then fresh samples again
    bx, by, bz = FIELDS["5"]
    assert res.raw(after[-1], 5) == (expected_counts(bx), expected_counts(by), expected_counts(bz, z=True))
    assert all(not any(f[6][i] for i in range(20) if i != 5) for f in after)
