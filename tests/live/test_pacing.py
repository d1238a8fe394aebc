"""``--wait hybrid``'s pacer: it learns the board's period and how early cycles come and tells the loop
to sleep until shortly before the next cycle is due, to spin until it lands, and to sleep again when
the board stops."""

import numpy as np
import pytest

from magloc.live.pacing import GIVE_UP, LEAD_MAX, LEAD_MIN, MARGIN, SKIP_MAX, SLEEP_MAX, Pacer

PERIOD = 0.00866  # s: the virtual board's period at the 4x5 layout's settings


def _feed(pacer, times):
    for t in times:
        pacer.arrived(float(t))


def _loop(pacer, times, step=5e-5):
    """The live loop's waits, simulated: from each arrival to the next it sleeps as long as the pacer
    says (a sleep ends early when bytes come) or, told 0, polls every ``step`` s."""
    now = float(times[0])
    for t in times:
        while now < t:
            wait = pacer.timeout(now)
            now = min(now + (wait if wait > 0 else step), t)
        pacer.arrived(float(t))


def test_sleeps_until_the_period_is_known():
    p = Pacer(min_cycles=8)
    assert p.timeout(0.0) == SLEEP_MAX
    _feed(p, np.arange(8) * PERIOD)  # 7 gaps: one short of the 8 it waits for
    assert p.period is None and p.timeout(8 * PERIOD) == SLEEP_MAX
    p.arrived(8 * PERIOD)
    assert p.period == pytest.approx(PERIOD)


def test_sleeps_then_spins_where_the_next_cycle_is_due_then_sleeps_when_the_board_stops():
    p = Pacer()
    last = 40 * PERIOD
    _feed(p, np.arange(41) * PERIOD)  # a steady board
    assert p.period == pytest.approx(PERIOD)
    assert p.lead == pytest.approx(LEAD_MIN)  # steady arrivals are never early: the least lead
    due = last + PERIOD
    # right after a cycle: sleep until the spinning starts, one lead before the next is due
    assert p.timeout(last + 1e-4) == pytest.approx(due - LEAD_MIN - (last + 1e-4))
    assert p.timeout(due - LEAD_MIN - 1e-6) > 0
    assert p.timeout(due - LEAD_MIN) == 0.0
    assert p.timeout(due + 0.7 * PERIOD) == 0.0  # late a little: still spinning
    # GIVE_UP periods late: taken as lost, the loop sleeps until the next one is due, and spins for it
    t = due + GIVE_UP * PERIOD
    assert p.timeout(t) == pytest.approx(due + PERIOD - LEAD_MIN - t)
    assert p.timeout(due + PERIOD) == 0.0
    # SKIP_MAX cycles in a row not come: the board stopped, sleep until bytes come
    assert p.timeout(due + (SKIP_MAX + 1) * PERIOD) == SLEEP_MAX
    assert p.timeout(due + (SKIP_MAX + 5) * PERIOD) == SLEEP_MAX
    p.arrived(due + 7 * PERIOD)  # it starts again: the schedule follows
    assert p.timeout(due + 8 * PERIOD) == 0.0


def test_a_long_sleep_is_cut_to_the_most_one_wait_sleeps():
    p = Pacer()
    slow = 0.5  # a board at 2 Hz
    _feed(p, np.arange(20) * slow)
    assert p.timeout(19 * slow + 0.01) == SLEEP_MAX


def test_the_lead_covers_cycles_that_come_early_after_a_late_one_and_nearly_all_are_spun_for():
    rng = np.random.default_rng(7)
    n = 600
    # the board's clock is steady; the host reads each cycle 0-0.2 ms late, and one in ten 2 ms late
    delay = rng.uniform(0, 2e-4, n) + np.where(rng.random(n) < 0.1, 2e-3, 0.0)
    t = np.arange(n) * PERIOD + delay
    p = Pacer()
    _loop(p, t)
    assert p.period == pytest.approx(PERIOD, abs=2e-4)
    # A cycle that follows a 2 ms late one comes up to 2.2 ms early, counted from it. That is the late
    # one's lateness, not a lead to learn: the lead stays at the jitter (0.2 ms) and its margin, and
    # only the wait after a late cycle starts spinning earlier, by its lateness.
    assert p.lead == pytest.approx(max(LEAD_MIN, 2e-4 + MARGIN), abs=1e-4)
    assert p.caught >= 0.99 * (p.caught + p.missed) and p.caught + p.missed >= n - 10
    q = Pacer()
    _feed(q, np.arange(40) * PERIOD)
    late = 40 * PERIOD + 2e-3
    q.arrived(late)
    due = late + PERIOD  # the next, 2 ms early counted from the late one, is spun for from 2 ms + lead before
    assert q.timeout(due - 2e-3 - q.lead - 1e-4) > 0 and q.timeout(due - 2e-3 - q.lead + 1e-5) == 0.0


def test_cycles_that_keep_coming_early_lengthen_the_lead():
    # the cycles' gaps jitter by 0.8 ms after a steady start: many come before one period after the last
    rng = np.random.default_rng(5)
    t = np.cumsum(np.r_[np.full(40, PERIOD), PERIOD + rng.normal(0, 8e-4, 400)])
    p = Pacer()
    _feed(p, t)
    assert LEAD_MIN < p.lead <= LEAD_MAX * p.period
    p2 = Pacer()
    _loop(p2, t)
    assert p2.caught >= 0.9 * (p2.caught + p2.missed)


def test_a_lost_cycle_is_spun_for_again_and_moves_neither_the_period_nor_the_lead():
    t = list(np.arange(60) * PERIOD)
    del t[30]  # one cycle lost: a gap of two periods
    p = Pacer()
    _loop(p, t)
    assert p.period == pytest.approx(PERIOD)
    assert p.lead == pytest.approx(LEAD_MIN)  # a late cycle is not an early one
    assert p.missed == 0  # the cycle after the lost one was spun for too


def test_the_lead_is_at_most_its_share_of_the_period():
    rng = np.random.default_rng(3)
    t = np.sort(np.arange(200) * PERIOD + rng.uniform(0, 3 * PERIOD, 200))  # arrivals all over the place
    p = Pacer()
    _feed(p, t)
    assert p.lead <= LEAD_MAX * p.period + 1e-12
