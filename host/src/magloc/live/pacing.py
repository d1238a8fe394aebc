"""``--wait hybrid``: sleep through most of the wait for a frame, and spin only where it is due.

A board sends its cycles at its own steady period. ``--wait sleep`` lets the core idle for the whole
wait, and a core that idled comes back with its caches cold: the next frame's solve runs several
times slower (docs/running.md, "Latency"). ``--wait spin`` never idles, but keeps one core busy for the
length of the run. Between the two, :class:`Pacer` learns the board's period from the cycles'
arrivals and tells the loop to sleep until shortly before the next cycle is due, then to spin (and
rehearse the last frame's path, :mod:`magloc.live.rehearsal`) until it lands.

How early the spinning starts (the lead) is learned too: a cycle that arrives late (the host was busy)
makes the next one arrive early, counted from the late one, and the lead covers the earliest
arrivals of the recent cycles (their 98th percentile) plus a margin. A cycle that has not come half a
period after it was due (the board stopped, a lost cycle) ends the spinning: the loop sleeps until
bytes come. Until the period is known (the first cycles, before the HELLO) the loop sleeps.
"""

from __future__ import annotations

from collections import deque

__all__ = ["Pacer"]

#: Cycles whose gaps and earliness the period and the lead are learned from.
WINDOW = 64
#: The period and the lead are learned again every this many cycles (a sort of ``WINDOW`` floats).
REFRESH = 16
#: Seconds: the least lead, and what is added to the learned earliness.
LEAD_MIN = 0.0012
MARGIN = 0.0005
#: The lead is at most this share of the period (beyond it spinning saves little).
LEAD_MAX = 0.6
#: Seconds the loop sleeps at most in one wait (it checks for a stop between two).
SLEEP_MAX = 0.1


class Pacer:
    """When the loop should sleep and when spin, from the arrival times of the cycles.

    ``arrived(t)`` after every read that completed a cycle (``t``: ``time.perf_counter()`` of the read);
    ``timeout(now)`` before every poll: the seconds to sleep in the port's ``select``, 0.0 to poll and
    spin. ``period`` and ``lead`` (seconds) are None until learned (``min_cycles`` cycles).
    """

    def __init__(self, min_cycles: int = 8):
        self.min_cycles = int(min_cycles)
        self.period: float | None = None
        self.lead: float | None = None
        self._gaps: deque = deque(maxlen=WINDOW)  # s between two cycles' arrivals
        self._early: deque = deque(maxlen=WINDOW)  # s a cycle came before last + period (< 0: late)
        self._last: float | None = None
        self._seen = 0
        self._spin_from = self._give_up = float("inf")

    def arrived(self, t: float) -> None:
        """A cycle was read at ``t`` (s, ``perf_counter``)."""
        last, self._last = self._last, t
        if last is None:
            return
        self._gaps.append(t - last)
        if self.period is not None:
            self._early.append(last + self.period - t)
        self._seen += 1
        if self._seen >= self.min_cycles and (self.period is None or self._seen % REFRESH == 0):
            self._learn()
        if self.period is not None:
            due = t + self.period
            self._spin_from = due - self.lead
            self._give_up = due + 0.5 * self.period

    def _learn(self) -> None:
        gaps = sorted(self._gaps)
        self.period = gaps[len(gaps) // 2]  # the median: a lost cycle (a gap of two periods) moves it not
        early = sorted(self._early)
        learned = early[min(len(early) - 1, int(0.98 * len(early)))] + MARGIN if early else 0.0
        self.lead = min(max(learned, LEAD_MIN), LEAD_MAX * self.period)

    def timeout(self, now: float) -> float:
        """Seconds to sleep waiting for bytes; 0.0: poll without blocking (spin)."""
        if now < self._spin_from:
            return min(self._spin_from - now, SLEEP_MAX)
        if now < self._give_up:
            return 0.0
        return SLEEP_MAX  # not come half a period after it was due: sleep until bytes come
