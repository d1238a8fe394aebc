"""``--wait hybrid``'s pacer: it learns the board's period and how early cycles come, and tells the loop
to sleep until shortly before the next cycle is due, to spin until it lands, and to sleep again when it
does not come."""

import numpy as np
import pytest

from magloc.live.pacing import LEAD_MAX, LEAD_MIN, MARGIN, SLEEP_MAX, Pacer

PERIOD = 0.00866  # s: the virtual board's period at the 4x5 layout's settings


def _feed(pacer, times):
    for t in times:
        pacer.arrived(float(t))


def test_sleeps_until_the_period_is_known():
    p = Pacer(min_cycles=8)
    assert p.timeout(0.0) == SLEEP_MAX
    _feed(p, np.arange(8) * PERIOD)  # 7 gaps: one short of the 8 it waits for
    assert p.period is None and p.timeout(8 * PERIOD) == SLEEP_MAX
    p.arrived(8 * PERIOD)
    assert p.period == pytest.approx(PERIOD)


def test_sleeps_then_spins_where_the_next_cycle_is_due_then_sleeps_again():
    p = Pacer()
    last = 40 * PERIOD
    _feed(p, np.arange(41) * PERIOD)  # a steady board
    assert p.period == pytest.approx(PERIOD)
    # steady arrivals are never early: the lead is the least one
    assert p.lead == pytest.approx(LEAD_MIN)
    due = last + PERIOD
    # right after a cycle: sleep until the spinning starts, one lead before the next is due
    assert p.timeout(last + 1e-4) == pytest.approx(due - LEAD_MIN - (last + 1e-4))
    assert p.timeout(due - LEAD_MIN - 1e-6) > 0
    assert p.timeout(due - LEAD_MIN) == 0.0
    assert p.timeout(due + 0.4 * PERIOD) == 0.0  # late a little: still spinning
    assert p.timeout(due + 0.5 * PERIOD) == SLEEP_MAX  # half a period late: lost, or the board stopped


def test_a_long_sleep_is_cut_to_the_most_one_wait_sleeps():
    p = Pacer()
    slow = 0.5  # a board at 2 Hz
    _feed(p, np.arange(20) * slow)
    assert p.timeout(19 * slow + 0.01) == SLEEP_MAX


def test_the_lead_covers_cycles_that_come_early_after_a_late_one():
    rng = np.random.default_rng(7)
    # the board's clock is steady; the host reads each cycle 0-0.2 ms late, and one in ten 2 ms late
    delay = rng.uniform(0, 2e-4, 400) + np.where(rng.random(400) < 0.1, 2e-3, 0.0)
    t = np.arange(400) * PERIOD + delay
    p = Pacer()
    _feed(p, t)
    assert p.period == pytest.approx(PERIOD, abs=2e-4)
    # a cycle that follows a 2 ms late one comes up to 2.2 ms early counted from it
    assert 2.0e-3 + MARGIN - 1e-4 < p.lead < 2.2e-3 + MARGIN + 1e-4
    # and most of the next cycles land inside the spinning the pacer asked for
    p2, landed = Pacer(), 0
    for i, ti in enumerate(t):
        if p2.period is not None and i > 100:
            landed += p2.timeout(ti) == 0.0
        p2.arrived(float(ti))
    assert landed >= 0.97 * (len(t) - 101)


def test_a_lost_cycle_moves_neither_the_period_nor_the_lead_much():
    t = list(np.arange(60) * PERIOD)
    del t[30]  # one cycle lost: a gap of two periods
    p = Pacer()
    _feed(p, t)
    assert p.period == pytest.approx(PERIOD)
    assert p.lead == pytest.approx(LEAD_MIN)  # a late cycle is not an early one


def test_the_lead_is_at_most_its_share_of_the_period():
    rng = np.random.default_rng(3)
    t = np.arange(200) * PERIOD + rng.uniform(0, 3 * PERIOD, 200)  # arrivals all over the place
    p = Pacer()
    _feed(p, np.sort(t))
    assert p.lead <= LEAD_MAX * p.period + 1e-12
