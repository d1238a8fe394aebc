"""While ``--wait spin`` waits for the next frame: the last frame's path run again on copies, so that the
core's caches hold that path's code and data when the next frame lands.

Measured on this project's 2-core build machine (a virtual one), the live loop ran every stage 3-5
times slower than the same code in a tight loop, spinning or not: a numpy call took about 4x its tight
time right after a wait, a pure-Python loop 1.2x. Whatever the core ran meanwhile (the kernel, another
tenant's work on a shared core) had evicted the code and data the frame needs, and only what ran
recently was still cached: warming one numpy operation made that operation fast and nothing else.
So the loop keeps the whole path warm. Every ``period`` seconds of waiting it decodes the last chunk
read again with a fresh decoder, builds its cycle's arrays (``CycleAligner.rehearse``), solves the
cycle on a twin of the localizer (its own tracking state: ``Localizer.twin``) and formats its pose
lines (``PoseSink.rehearse``). Nothing it makes is kept, counted or written, and the real pipeline's
state is never touched: a rehearsal that fails stops the rehearsals (the message goes to the log) and
leaves the run alone.

The price is CPU time, which ``--wait spin`` spends anyway, and a frame that lands during a rehearsal
waits for it to end (one rehearsal is one warm frame's work: median 0.26 ms, p99 1.2 ms here, measured
live beside a replayed recording).
"""

from __future__ import annotations

import time

from magloc.live.pipeline import Pipeline, PoseRecord
from magloc.live.sinks import pose_dicts
from magloc.wire import protocol as P
from magloc.wire.framing import FrameDecoder

__all__ = ["PERIOD", "Rehearsal"]

#: Seconds of waiting between two rehearsals: at about 0.26 ms each, a quarter of the wait is rehearsing.
PERIOD = 0.001


class Rehearsal:
    """Rehearse the last frame's path while the loop waits (module docstring).

    Parameters
    ----------
    pipeline : Pipeline
        The live pipeline (read only: its last chunk's cycle, its aligner's map, its localizer).
    sinks : list
        The run's pose sinks (those with a ``rehearse`` method format the poses).
    period : float
        Seconds between rehearsals.
    log : callable(str)
        Where a failed rehearsal says why (once; the rehearsals stop).
    """

    def __init__(self, pipeline: Pipeline, sinks, period: float = PERIOD, log=None):
        self.pipeline, self.sinks, self.period, self.log = pipeline, sinks, float(period), log
        self.runs = 0
        self._twin = None
        self._twin_of = None  # (localizer, sensor map) the twin copies: a new binding makes a new twin
        self._last: tuple | None = None  # (chunk, batch, row) of the last solved cycle
        self._due = 0.0
        self._stopped = False

    def note(self, chunk: bytes) -> None:
        """After a frame: ``chunk`` (the bytes read) and the pipeline's last solved cycle are what to
        rehearse; the next rehearsal is one period away."""
        if self._stopped or self.pipeline.last_cycle is None:
            return
        self._last = (chunk, *self.pipeline.last_cycle)
        self._due = time.perf_counter() + self.period

    def maybe_run(self) -> None:
        """One rehearsal when one is due (call it while waiting)."""
        if self._last is None or time.perf_counter() < self._due:
            return
        try:
            self._run(*self._last)
        except Exception as exc:  # noqa: BLE001 (a rehearsal may not stop the real run, whatever it hit)
            self._stopped, self._last = True, None
            if self.log is not None:
                self.log(f"warm-up rehearsals stopped ({type(exc).__name__}: {exc}); tracking goes on")
            return
        self.runs += 1
        self._due = time.perf_counter() + self.period

    def _run(self, chunk: bytes, batch, i: int) -> None:
        p = self.pipeline
        of = (p.localizer, p.sensor_map)
        if self._twin is None or self._twin_of[0] is not of[0] or self._twin_of[1] is not of[1]:
            self._twin, self._twin_of = p.localizer.twin(), of
        for frame in FrameDecoder().feed(chunk):
            if frame[1] == P.DATA:
                p.aligner.rehearse(frame)
        fit = batch.valid[i] & ((batch.status[i] & P.ST_FILLING) == 0)
        sol = self._twin.solve(batch.field_ut[i], fit, float(batch.t[i]))
        rec = PoseRecord(int(batch.seq[i]), float(batch.t[i]), int(batch.t_us[i]), 0.0, int(batch.valid[i].sum()), sol)
        for d in pose_dicts(rec):
            for s in self.sinks:
                if hasattr(s, "rehearse"):
                    s.rehearse(d)
