"""``--wait hybrid``: sleep through most of the wait for a frame, and spin only where it is due.

A board sends its cycles at its own period. ``--wait sleep`` lets the core idle for the whole wait,
and a core that idled comes back with its caches cold: the next frame's solve runs several times
slower (docs/running.md, "Latency"). ``--wait spin`` never idles, but keeps one core busy for the
length of the run. Between the two, :class:`Pacer` learns the period from the cycles' arrivals and
tells the loop to sleep until shortly before the next cycle is due (one period after the last one
came), then to spin (and rehearse the last frame's path, :mod:`magloc.live.rehearsal`) until it lands.

How early the spinning starts (the lead) is learned too. The arrivals are not on a steady clock: a
cycle read late (the host was busy) makes the next one come early counted from it, and the virtual
board's own pace wanders with the host's load (its gaps spread from 0.75 to 1.6 periods here). So the
wait after a cycle that came late (counted from one period after the one before) starts spinning
earlier by its lateness, and the lead is learned from the rest: the 99th percentile of how early the
recent cycles came beyond the lateness of the one before, plus a margin. A cycle that has not come
``GIVE_UP`` of a period after it was due is taken as lost and the loop spins for the next one; after
``SKIP_MAX`` in a row (the board stopped) it sleeps until bytes come. Until the period is known (the
first cycles, before the HELLO) the loop sleeps.

Two sets of arrivals recorded from the virtual board (20 s each), replayed through the pacer and a
simulated loop: the lead learned from the earliness alone and a give-up at half a period (this
pacer's previous version) caught 98.4 % and 98.7 % of the cycles, spinning for 35 % and 31 % of the
time; the lateness counted off, 98.8 % and 99.5 % (33 % and 29 %); with the give-up at 0.75 periods
too, 99.4 % and 99.8 % (33 % and 29 %). Phase-locking the schedule to the earliest arrivals instead,
which suits a steady crystal with delays, caught as many cycles on the virtual board as this pacer's
first version (96.8 % against 96.3 %) and spun longer (a lead of 4.9 ms against 3.3 ms).
"""

from __future__ import annotations

from collections import deque

__all__ = ["Pacer"]

#: Cycles whose gaps and early arrivals the period and the lead are learned from.
WINDOW = 128
#: The period and the lead are learned again every this many cycles (two sorts of ``WINDOW`` floats).
REFRESH = 16
#: Seconds: the least lead, and what is added to the learned earliness.
LEAD_MIN = 0.001
MARGIN = 0.0005
#: The lead is at most this share of the period (beyond it spinning saves little).
LEAD_MAX = 0.6
#: A cycle not come this share of a period after it was due is taken as lost (the loop spins for the next).
GIVE_UP = 0.75
#: Cycles that may not come in a row (lost on the way) before the loop sleeps until bytes come.
SKIP_MAX = 3
#: Seconds the loop sleeps at most in one wait (it checks for a stop between two).
SLEEP_MAX = 0.1


class Pacer:
    """When the loop should sleep and when spin, from the arrival times of the cycles.

    ``arrived(t)`` after every read that completed a cycle (``t``: ``time.perf_counter()`` of the read);
    ``timeout(now)`` before every poll: the seconds to sleep in the port's ``select``, 0.0 to poll and
    spin. ``period`` and ``lead`` (seconds) are None until learned (``min_cycles`` gaps). ``caught`` and
    ``missed`` count the cycles that came while the loop spun for them and while it slept.
    """

    def __init__(self, min_cycles: int = 8):
        self.min_cycles = int(min_cycles)
        self.period: float | None = None
        self.lead: float | None = None
        self._gaps: deque = deque(maxlen=WINDOW)  # s between two cycles' arrivals
        # s a cycle came before last + period, beyond what the one before it came late (0: on time or late)
        self._early: deque = deque(maxlen=WINDOW)
        self._late = 0.0  # s the last cycle came after the one before it + period (0: on time or early)
        self._last: float | None = None
        self._due = 0.0  # when the next cycle is due: one period after the last
        self._seen = 0
        self._skipped = 0  # cycles due that did not come, since the last that did
        self._spin_from = self._give_up = float("inf")
        self.caught = 0
        self.missed = 0

    def arrived(self, t: float) -> None:
        """A cycle was read at ``t`` (s, ``perf_counter``)."""
        if self._spin_from <= t < self._give_up:
            self.caught += 1
        elif self.period is not None:
            self.missed += 1
        last, self._last = self._last, t
        self._skipped = 0
        if last is None:
            return
        self._gaps.append(t - last)
        if self.period is not None:
            early = last + self.period - t
            # cycles lost on the way since the last one: counted off, so a lost one is not a late one
            if early < -0.75 * self.period:
                early -= round(early / self.period) * self.period
            # A cycle that comes late (the host read it late, or the board fell behind) is mostly followed
            # by one on the board's own time, early counted from it by as much: that part of the next
            # one's earliness is the lateness seen now, not a lead to learn.
            self._early.append(max(early - self._late, 0.0))
            self._late = max(-early, 0.0)
        self._seen += 1
        if self._seen >= self.min_cycles and (self.period is None or self._seen % REFRESH == 0):
            self._learn()
        if self.period is not None:
            self._due = t + self.period
            self._window()

    def _window(self) -> None:
        self._spin_from = self._due - min(self.lead + self._late, LEAD_MAX * self.period)
        self._give_up = self._due + GIVE_UP * self.period

    def _learn(self) -> None:
        gaps = sorted(self._gaps)
        self.period = gaps[len(gaps) // 2]  # the median: a lost cycle (a gap of two periods) moves it not
        early = sorted(self._early)
        learned = early[min(len(early) - 1, int(0.99 * len(early)))] + MARGIN if early else 0.0
        self.lead = min(max(learned, LEAD_MIN), LEAD_MAX * self.period)

    def timeout(self, now: float) -> float:
        """Seconds to sleep waiting for bytes; 0.0: poll without blocking (spin)."""
        if now < self._spin_from:
            return min(self._spin_from - now, SLEEP_MAX)
        if now < self._give_up:
            return 0.0
        if self._skipped < SKIP_MAX:  # not come GIVE_UP periods after it was due: lost; spin for the next
            self._skipped += 1
            self._due += self.period
            self._window()
            return self.timeout(now)
        return SLEEP_MAX  # several in a row: the board stopped; sleep until bytes come
