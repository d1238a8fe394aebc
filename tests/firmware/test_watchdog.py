"""The watchdog on the virtual board (emu.VirtualWDT): the firmware feeds it, in the blocking steps too."""

from helpers.firmware import P, base_config, command

S = 80_000  # start-up, as test_vboard.py


def slow_set_config(watchdog_ms):
    # every chip 10 % slow; a SET to OSR 3 / DF 7 re-times every chip's 242 ms conversion one by one: seconds
    c = base_config(watchdog_ms=watchdog_ms)
    c["vboard"] = {"chip": {"clock": 1100}}
    return c


def test_a_set_to_slow_settings_feeds_the_watchdog(vboard):
    # watchdog_ms 3000: the SET blocks about 5 s; fed only once per main-loop step, the board would reset
    res = vboard(
        slow_set_config(3000),
        S + 7_000_000,
        stdin=command(P.SET, 21, {"osr": 3, "dig_filt": 7}),
        hold_input_us=S + 50_000,
    )
    assert (P.SET, 21) in res.acks
    assert not res.events_of(P.EV_WATCHDOG_RESET) and b"watchdog reset" not in res.err
    assert [h["mlx"]["osr"] for h in res.hellos] == [0, 3]
    assert res.hellos[1]["tconv_meas_us"] > 220_000  # it did re-time the slow chips
    assert res.data and res.data[-1][6] == bytes(20)


def test_the_emulated_watchdog_resets_a_board_it_does_not_hear_from(vboard):
    # 100 ms: the re-timing after the SET feeds it between its polls (1.2 ms apart), but a cycle at OSR 3 /
    # DF 7 is one 266 ms conversion wait with one feed per step: a 100 ms watchdog resets the board.
    res = vboard(
        slow_set_config(100),
        S + 8_000_000,
        stdin=command(P.SET, 22, {"osr": 3, "dig_filt": 7}),
        hold_input_us=S + 50_000,
    )
    assert b"vboard: watchdog reset at" in res.err
    # the firmware starts again and says why (SPEC §3.3 WATCHDOG_RESET), the chips kept their power
    assert res.events_of(P.EV_WATCHDOG_RESET)
    assert sum(1 for e in res.events if e[0] == P.EV_BOOT) >= 2
