"""The live loop behind ``magloc run``, ``magloc record`` and ``magloc demo``.

``run_live`` is one thread that reads, records, decodes, aligns, solves and writes each frame as it
lands: no thread hands a frame to another (a hand-off waits for the GIL: up to the 5 ms switch
interval) and no queue sits between them. It reads whatever the port holds: when the solver falls
behind, the bytes wait in the port (the kernel's buffer) and the next read takes them all; the whole
backlog is recorded, decoded and aligned (so every counter stays exact) but only the newest cycle is
solved; the others are counted as skipped. The recording, written as soon as the bytes are read,
before anything else, never loses a byte. The garbage collector is kept out of the frames: frozen
at the start and run between frames (:class:`_Collector`). ``record_live`` keeps the reader thread.
"""

from __future__ import annotations

import contextlib
import gc
import os
import queue
import re
import signal
import sys
import time
from collections import deque

import numpy as np

from magloc.errors import DeviceError, InputError, OutputError, ProtocolError
from magloc.live.pacing import Pacer
from magloc.live.pipeline import Pipeline
from magloc.live.priority import NAP, RealTime
from magloc.live.rehearsal import Rehearsal
from magloc.live.report import no_pose_text
from magloc.live.serialport import PortReader, request_hello, resolve_port
from magloc.live.sinks import pose_dicts
from magloc.wire import protocol as P
from magloc.wire.align import CycleAligner
from magloc.wire.framing import FrameDecoder

__all__ = ["WAITS", "LiveStats", "counts_text", "format_summary", "record_live", "run_live", "stop_on_signals"]


def _log(msg: str) -> None:
    print(f"magloc: {msg}", file=sys.stderr, flush=True)


class _Discard:
    def write(self, _):
        pass

    def flush(self):
        pass


# Why a cycle has no pose, for the status line (codes of magloc.localize.fit.acceptance).
_NO_POSE = {-4: "no magnet", -5: "outside the visible volume", -6: "implausible fit"}


class LiveStats:
    """Rates, latencies and the status line (``quiet=True``: the figures without the line)."""

    def __init__(self, stream=None, interval: float = 0.5, quiet: bool = False, stages: bool = False):
        # sys.stderr is looked up now, not at import: it may have been replaced since.
        self.stream = _Discard() if quiet else (sys.stderr if stream is None else stream)
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.interval = interval if self.tty else max(interval, 2.0)
        self.t0 = time.monotonic()
        self._last_print = self.t0
        self._last_cycles = 0
        self.latency: deque = deque(maxlen=100_000)
        # stages=True (benchmarks/pipeline.py): per pose, the perf_counter() times it was read, taken up by
        # the loop, decoded, aligned, solved and written, and the loop thread's CPU seconds in between
        self.stages: deque | None = deque(maxlen=100_000) if stages else None
        self.last: dict | None = None
        self.rate = 0.0

    def add(self, d, latency: float) -> None:
        """``d``: the cycle's pose dict, or its list of dicts (one per magnet)."""
        self.last = d
        if np.isfinite(latency):
            self.latency.append(latency)

    def percentiles(self):
        if not self.latency:
            return float("nan"), float("nan")
        a = np.fromiter(self.latency, float)
        return float(np.median(a)), float(np.percentile(a, 99))

    def maybe_print(self, counts, force: bool = False) -> None:
        """``counts``: the pipeline's counts, or a callable giving them (called only when a line is due:
        the live loop calls this after every frame, and the counts are a dozen new dicts)."""
        now = time.monotonic()
        if not force and now - self._last_print < self.interval:
            return
        if callable(counts):
            counts = counts()
        cycles = counts["alignment"]["cycles"]
        self.rate = (cycles - self._last_cycles) / max(now - self._last_print, 1e-9)
        self._last_print, self._last_cycles = now, cycles
        rej = sum(counts["rejections"].values())
        al = counts["alignment"]
        p50, p99 = self.percentiles()
        pose = "pose: none yet"
        if isinstance(self.last, list):  # several magnets: label and position each
            parts = [
                f"{d['magnet']} ({d['x']:.1f}, {d['y']:.1f}, {d['z']:.1f}) ± {d['sigma_pos']:.2f}"
                if d["converged"]
                else f"{d['magnet']} none"
                for d in self.last
            ]
            pose = "poses mm: " + ", ".join(parts)
        elif self.last is not None:
            d = self.last
            if d["converged"]:
                pose = (
                    f"pose ({d['x']:7.2f}, {d['y']:7.2f}, {d['z']:7.2f}) mm ± {d['sigma_pos']:.2f} mm, "
                    f"axis ({d['mx']:+.2f}, {d['my']:+.2f}, {d['mz']:+.2f}) ± {d['sigma_angle']:.2f}°"
                )
            else:
                pose = f"pose: none ({_NO_POSE.get(d.get('status'), 'not converged')})"
        # Latency only where it is measured (live): a replay has none, and its line shows progress.
        lat = f" | latency p50 {p50 * 1e3:.1f} ms p99 {p99 * 1e3:.1f} ms" if self.latency else ""
        line = (
            f"{cycles} cycles @ {self.rate:5.1f} Hz | lost: {al['gap_cycles']} gap, {al['device_drops']} dev, "
            f"{rej} bad frames, {counts['skipped']} skipped{lat} | {pose}"
        )
        if self.tty:
            self.stream.write("\r\x1b[2K" + line[:200])
        else:
            self.stream.write(line + "\n")
        self.stream.flush()

    def end_line(self) -> None:
        if self.tty:
            self.stream.write("\n")
            self.stream.flush()


def counts_text(d: dict) -> str:
    """``{'cobs': 1, 'crc': 2}`` as ``cobs 1, crc 2`` (no Python reprs in messages)."""
    return ", ".join(f"{k} {v}" for k, v in d.items()) or "none"


def _rate(counts: dict, elapsed: float) -> str:
    """The board's cycle rate by its own timestamps; the host's clock only when the board's has too few
    cycles (a short run's wall clock starts after the first cycles came, and overstates the rate)."""
    rate = counts.get("board_rate", float("nan"))
    if rate == rate:
        return f"{rate:.1f} Hz by the board's clock"
    cycles = counts["alignment"]["cycles"]
    if cycles < 2:
        return "too few cycles for a rate"
    return f"{cycles / max(elapsed, 1e-9):.1f} Hz by the host's clock"


def _setup_hint(counts: dict) -> str | None:
    """Why most solved cycles fit implausibly, when they do: a field or a correction that does not
    belong to this set-up (``solve`` says the same for a samples file)."""
    bad = counts.get("no_pose", {}).get(-6, 0)
    if counts["solved"] == 0 or bad * 2 < counts["solved"]:
        return None
    setup = counts.get("setup", {})
    given = [k for k in ("calibration", "background") if setup.get(k)]
    if given:
        return (
            f"  most solved cycles ({bad} of {counts['solved']}) fit implausibly: is the {' and the '.join(given)} "
            f"from this set-up (this array, its mounting, this magnet)? Make {'them' if len(given) > 1 else 'it'} "
            "again for this one, or run without"
        )
    if not setup.get("fit_background"):
        return (
            f"  most solved cycles ({bad} of {counts['solved']}) fit implausibly: most likely an offset left in "
            "the data, uniform (the Earth's field: --fit-background) or per sensor (--background BG.toml from "
            "`magloc calibrate background`, or --calibration CAL.toml)"
        )
    return None


def format_summary(counts: dict, elapsed: float, stats: LiveStats | None = None) -> str:
    al = counts["alignment"]
    rej = {k: v for k, v in counts["rejections"].items() if v}
    lines = [
        f"summary: {al['cycles']} cycles in {elapsed:.1f} s ({_rate(counts, elapsed)}); "
        f"solved {counts['solved']} ({counts['converged']} converged), skipped {counts['skipped']} (solver behind)",
        f"  lost cycles: {al['gap_cycles']} in {al['gaps']} gaps; device drops {al['device_drops']}; "
        f"duplicates {al['duplicates']}; out of order {al['out_of_order']}; "
        f"restarts {counts.get('restarts', al['restarts'])}; before HELLO {al['before_hello']}",
        f"  rejected frames by cause: {counts_text(rej)}",
    ]
    if counts.get("no_pose"):
        lines.append(
            f"  no pose in {sum(counts['no_pose'].values())} of {counts['solved']} solved cycles: "
            + no_pose_text(counts["no_pose"])
        )
    hint = _setup_hint(counts)
    if hint:
        lines.append(hint)
    slow, failed = counts.get("poses_dropped", 0), counts.get("poses_failed", 0)
    if slow or failed or counts.get("queue_dropped"):
        parts = []
        if slow:
            parts.append(f"{slow} poses (output read too slowly)")
        if failed:
            parts.append(f"{failed} poses after the poses output failed")
        parts.append(
            f"not decoded: {counts.get('queue_dropped', 0)} chunks (decoder behind; they are in the recording)"
        )
        lines.append("  not written: " + "; ".join(parts))
    if counts.get("tracking"):
        tr = counts["tracking"]
        lines.append(
            f"  tracking: {tr['cold_starts']} cold starts, {tr['reacquisitions']} re-acquisitions, "
            f"{tr['swaps']} identity swaps corrected, {tr['filter_restarts']} filter restarts"
        )
    if stats is not None and stats.latency:
        p50, p99 = stats.percentiles()
        lat = f"  latency (frame arrival to pose written): median {p50 * 1e3:.2f} ms, p99 {p99 * 1e3:.2f} ms"
        lines.append(lat + (f"; the loop at {counts['priority']} priority" if "priority" in counts else ""))
    return "\n".join(lines)


# What a MicroPython REPL sends back: its prompt, its banner, or the line editor's cursor moves as it
# echoes the INFO command's bytes (and completes its tab); the firmware itself never echoes.
_REPL = re.compile(rb">>> |\x1b\[\d*D|MicroPython v\d|raw REPL|Type \"help\(\)\"")
_TAIL = 4096  # bytes kept from before the first HELLO, to tell a REPL from other noise


class _PreHello:
    """The last bytes received before the first HELLO (bounded)."""

    def __init__(self):
        self.data = b""

    def add(self, chunk: bytes) -> None:
        self.data = (self.data + chunk)[-_TAIL:]


def _wait_problem(
    port: str, reader: PortReader, dec: FrameDecoder, waited: float, tail: bytes = b"", soft_reset: bool = False
) -> Exception:
    if dec.version_problem():
        return ProtocolError(f"{port}: {dec.version_problem()}")
    if soft_reset:
        return DeviceError(
            f"no HELLO from {port} within {waited:.0f} s: the board was at the MicroPython REPL, and after a soft "
            "reset (Ctrl-D) it still sends none. Give it longer (--hello-timeout), or its main.py does not start "
            f"the magloc firmware: flash it, `magloc flash --port {port} --layout L`."
        )
    if _REPL.search(tail):
        return DeviceError(
            f"no HELLO from {port} within {waited:.0f} s: the board is at the MicroPython REPL (it echoes what is "
            "sent), not running the firmware. Reset it (its reset button, or Ctrl-D at its REPL) and it starts "
            f"the firmware; if it still sends no HELLO, flash it: `magloc flash --port {port} --layout L`."
        )
    rej = {k: v for k, v in dec.rejections.items() if v}
    return DeviceError(
        f"no HELLO from {port} within {waited:.0f} s (received {reader.bytes} bytes, rejected frames "
        f"{counts_text(rej)}): "
        "is it a MicroPython board running magloc firmware? Flash it with `magloc flash --port P --layout L`."
    )


def _check_hello(
    reader: PortReader, dec: FrameDecoder, t0: float, hello_timeout: float | None, tail: bytes = b""
) -> None:
    """Raise the reason when no HELLO came within ``hello_timeout`` s of the first connection."""
    waited = time.monotonic() - t0
    if hello_timeout is not None and waited > hello_timeout and not reader.reconnects:
        raise _wait_problem(reader.path, reader, dec, waited, tail)


def _take_all(q: queue.Queue, timeout: float) -> list:
    """Everything queued: wait up to ``timeout`` s for the first item, then take the rest without waiting."""
    try:
        items = [q.get(timeout=timeout)]
    except queue.Empty:
        return []
    while True:
        try:
            items.append(q.get_nowait())
        except queue.Empty:
            return items


class _Collector:
    """The garbage collector out of the frames' way, for the length of a live run.

    Automatic collections start at any allocation, in the middle of a frame's solve: a full one over
    the objects numpy, scipy and the layout leave takes milliseconds, the tail of the latency. Here
    the collector is off. Entering collects once and freezes what is left (:func:`gc.freeze`: never
    scanned again), before the board's first frame (30-150 ms on a loaded machine: it would hold up the
    frames behind it); :meth:`settle`, after the first pose, freezes the solver's caches made since
    (cheap: only those are scanned). :meth:`between_frames` (after each frame's pose is written, the
    board's next frame a cycle away) runs what the thresholds would have run, the same generations at
    the same counts, so memory behaves as before. The process's own settings come back at the end.
    """

    def __init__(self):
        self.threshold = gc.get_threshold()
        self.was_enabled = gc.isenabled()
        self.was_frozen = gc.get_freeze_count() > 0  # the program froze its own: leave them so
        self.settled = False

    def __enter__(self) -> _Collector:
        gc.disable()
        gc.collect()
        gc.freeze()
        return self

    def settle(self) -> None:
        gc.collect()
        gc.freeze()
        self.settled = True

    def between_frames(self) -> None:
        t0, t1, t2 = self.threshold
        c0, c1, c2 = gc.get_count()
        if c0 < t0:
            return
        # collect(g) counts one collection of g + 1, as the automatic ones do
        gc.collect(2 if c1 + 1 >= t1 and c2 + 1 >= t2 else 1 if c1 + 1 >= t1 else 0)

    def __exit__(self, *exc) -> None:
        if not self.was_frozen:
            gc.unfreeze()
        if self.was_enabled:
            gc.enable()


#: How ``run_live`` waits for a frame (``magloc run --wait``, ``magloc demo --wait``).
WAITS = ("sleep", "hybrid", "spin")

# While the loop runs, another thread that holds the GIL (the view's server building a frame) keeps it
# at most this long once the loop's read returns, not the default 5 ms.
_SWITCH_INTERVAL = 0.0005


class _Run:
    """One ``run_live``: the port's reads through the pipeline into the sinks, until told to stop."""

    def __init__(self, reader, pipeline, sinks, stats, on_pose, hello_timeout, open_outputs=None, log=_log):
        self.reader, self.pipeline, self.sinks, self.stats = reader, pipeline, list(sinks), stats
        self.on_pose, self.hello_timeout = on_pose, hello_timeout
        self.open_outputs = open_outputs
        self.problem: Exception | None = None  # what stopped the run early (disk full, reader gone)
        self.t0 = self.last_info = time.monotonic()
        self.pre_hello = _PreHello()
        self.soft_reset = 0.0  # when a REPL was soft-reset (0: not)
        self._log = log
        self.rehearsal: Rehearsal | None = None  # --wait spin: the last frame rehearsed while waiting
        self.pacer: Pacer | None = None  # --wait hybrid: when to sleep and when to spin

    def done(self, seconds, cycles, stop) -> bool:
        return (
            (seconds is not None and time.monotonic() - self.t0 >= seconds)
            or (cycles is not None and self.pipeline.aligner.counters["cycles"] >= cycles)
            or (stop is not None and stop.is_set())
            or self.problem is not None
            or self.reader.error is not None
        )

    def await_hello(self) -> None:
        now = time.monotonic()
        if not self.soft_reset and _REPL.search(self.pre_hello.data):
            self._soft_reset()
        if now - self.last_info > 1.0:  # ask again: the first INFO may have been lost in a reset
            self.reader.send_command(P.INFO, 0)
            self.last_info = now
        if self.soft_reset:  # the HELLO timeout counts from the reset
            waited = now - self.soft_reset
            if self.hello_timeout is not None and waited > self.hello_timeout:
                raise self._no_hello(waited)
            return
        _check_hello(self.reader, self.pipeline.decoder, self.t0, self.hello_timeout, self.pre_hello.data)

    def _soft_reset(self) -> None:
        """The board sits at the MicroPython REPL (left there by `magloc flash --stay`, mpremote, a
        crash): a soft reset runs its main.py, which starts the firmware. Ctrl-C ends a paste mode or a
        half-typed line (the INFO commands' bytes can start either), Ctrl-B a raw REPL, Ctrl-D resets."""
        self._log(f"{self.reader.path} is at the MicroPython REPL: a soft reset (Ctrl-D) to start the firmware")
        self.reader.write(b"\r\x03\x03\x02\x04")
        self.soft_reset = time.monotonic()
        self.pre_hello.data = b""

    def _no_hello(self, waited: float) -> Exception:
        return _wait_problem(
            self.reader.path,
            self.reader,
            self.pipeline.decoder,
            waited,
            self.pre_hello.data,
            soft_reset=bool(self.soft_reset),
        )

    def never_said_hello(self) -> Exception | None:
        """Why the run ended without a HELLO (a --seconds shorter than the HELLO timeout), or None."""
        if self.pipeline.aligner.counters["hellos"] or self.problem is not None or self.reader.error is not None:
            return None
        return self._no_hello(time.monotonic() - self.t0)

    def process(self, items: list) -> int:
        """Decode, align and solve one batch of reads ``(t_ns, t_perf, bytes)``; the poses go to the sinks and
        ``on_pose``. Returns the number of cycles it completed."""
        t_got = time.perf_counter()
        cpu0 = time.thread_time() if self.stats.stages is not None else 0.0  # a system call: only when asked
        chunk = b"".join(i[2] for i in items)
        if self.pipeline.aligner.sensor_map is None:
            self.pre_hello.add(chunk)
        t_ns, t_perf = items[-1][0], items[-1][1]
        records = self.pipeline.feed(chunk, t_ns * 1e-9, t_perf)
        if self.open_outputs is not None and self.pipeline.aligner.sensor_map is not None:
            self._open_outputs()
        for rec in records:
            ds = pose_dicts(rec)  # one per magnet
            for d in ds:
                for s in self.sinks:
                    s.write(d)
            t_written = time.perf_counter()
            rec.latency = t_written - t_perf
            if self.stats.stages is not None:
                p = self.pipeline
                self.stats.stages.append(
                    (t_perf, t_got, p.t_decoded, p.t_aligned, p.t_solved, t_written, time.thread_time() - cpu0)
                )
            for d in ds:
                d["latency_ms"] = round(rec.latency * 1e3, 3)
            self.stats.add(ds if "magnet" in ds[0] else ds[0], rec.latency)
            if self.on_pose is not None:
                self.on_pose(rec, ds[0])
        if records and self.rehearsal is not None:
            self.rehearsal.note(chunk)
        if self.problem is None:  # the first problem stays the one reported (an output that failed to open)
            self.problem = next((s.error for s in self.sinks if getattr(s, "error", None) is not None), None)
        return len(records)

    def pump(self) -> None:
        """Poses a slow reader left waiting: written as far as their outputs take them now."""
        for s in self.sinks:
            pump = getattr(s, "pump", None)
            if pump is not None:
                pump()

    def _open_outputs(self) -> None:
        """The first HELLO passed the layout check: create the outputs now (see ``run_live``). An output
        that cannot be created or written (``--record /dev/full``) stops the run with the summary."""
        opener, self.open_outputs = self.open_outputs, None
        try:
            sinks, recorder = opener()
        except OutputError as exc:
            self.problem = exc
            return
        self.sinks += sinks
        if recorder is not None:
            try:
                self.reader.attach_recorder(recorder)
            except OutputError as exc:  # disk full while writing the bytes held until the HELLO
                self.problem = exc

    def count_backlog(self) -> None:
        """Bytes read before the stop but not yet processed: count their cycles (they are recorded)."""
        for _, _, data in _take_all(self.reader.queue, timeout=0):
            try:
                self.pipeline.feed(data, solve=False)
            except ProtocolError:
                break

    def counts(self, interrupted: bool) -> dict:
        counts = self.pipeline.counts()
        counts["elapsed"] = time.monotonic() - self.t0
        counts["interrupted"] = interrupted
        counts["stopped_by"] = self.problem if self.problem is not None else self.reader.error
        counts["queue_dropped"] = self.reader.queue_dropped
        counts["bytes"] = self.reader.bytes
        counts["reconnects"] = self.reader.reconnects
        counts["latency_p50"], counts["latency_p99"] = self.stats.percentiles()
        counts["rehearsals"] = 0 if self.rehearsal is None else self.rehearsal.runs
        if self.pacer is not None:  # --wait hybrid: how many cycles came while it spun for them
            counts["pacing"] = {
                "caught": self.pacer.caught,
                "missed": self.pacer.missed,
                "period_ms": None if self.pacer.period is None else self.pacer.period * 1e3,
                "lead_ms": None if self.pacer.lead is None else self.pacer.lead * 1e3,
            }
        return counts


class SignalStop:
    """A stop flag that a signal handler may set: ``is_set()``, ``set()`` and ``wait(timeout)``, as
    ``threading.Event`` has them.

    ``threading.Event.set()`` takes the event's lock. A signal handler runs in the main thread
    between two bytecodes, so if that thread was inside ``Event.wait()`` at the moment it held that
    same lock (it is not re-entrant), ``set()`` waited for itself forever: `magloc replay --realtime`
    hung so on a SIGTERM (twice, in fresh-clone CI runs; faulthandler showed the handler in
    ``Event.set`` above ``Event.wait``). Here ``set()`` only stores a flag, and ``wait()`` sleeps in
    slices of at most :attr:`SLICE` seconds, looking at the flag between two (a signal cuts a slice
    short: the handler runs, and the sleep goes on for the rest of the slice)."""

    SLICE = 0.05

    def __init__(self):
        self._set = False

    def is_set(self) -> bool:
        return self._set

    def set(self) -> None:
        self._set = True

    def wait(self, timeout: float | None = None) -> bool:
        end = None if timeout is None else time.monotonic() + timeout
        while not self._set:
            left = self.SLICE if end is None else min(self.SLICE, end - time.monotonic())
            if left <= 0:
                break
            time.sleep(left)
        return self._set


@contextlib.contextmanager
def stop_on_signals():
    """Ctrl-C and SIGTERM end a live loop at a clean point, between two reads: ``with stop_on_signals()
    as stop: run_live(..., stop=stop)``. A KeyboardInterrupt raised anywhere (inside a decode) could
    leave the counters one cycle behind the recording; a second Ctrl-C still interrupts at once.
    ``stop`` is a :class:`SignalStop` (an Event's set from a handler can deadlock)."""
    stop = SignalStop()

    def handler(signum, frame):
        if stop.is_set():
            raise KeyboardInterrupt
        stop.set()

    try:
        old = {s: signal.signal(s, handler) for s in (signal.SIGINT, signal.SIGTERM)}
    except ValueError:  # not the main thread (tests): signals stay as they are
        yield stop
        return
    try:
        yield stop
    finally:
        for s, h in old.items():
            signal.signal(s, h)


def run_live(
    port: str,
    pipeline: Pipeline,
    *,
    sinks=(),
    recorder=None,
    open_outputs=None,
    seconds: float | None = None,
    cycles: int | None = None,
    hello_timeout: float = 5.0,
    stats: LiveStats | None = None,
    on_pose=None,
    log=_log,
    stop=None,
    wait: str = "sleep",
    rehearse: bool = True,
    after_cycle=None,
    priority: str = "normal",
) -> dict:
    """Run until Ctrl-C, ``seconds`` (wall clock) or ``cycles``; return the counts plus elapsed time
    and latency.

    ``wait``: how the loop waits for the next frame. ``"sleep"`` blocks in the port's ``select``
    (the core idles). ``"spin"`` polls the port without blocking and yields the core between polls
    (``sched_yield``, which releases the GIL and lets any other runnable process run) but never lets
    it idle: one core stays busy for the length of the run. A core that idles between two frames (for
    50 µs or 10 ms alike) comes back with its caches cold. ``"hybrid"`` sleeps until shortly before the
    next cycle is due and spins from there until it lands (:mod:`magloc.live.pacing` learns the board's
    period and how early its cycles come). ``rehearse`` (spin and hybrid): while spinning, run the
    last frame's path again on copies every millisecond, so the next frame finds it in the caches
    (:mod:`magloc.live.rehearsal`; nothing it makes is kept or written). Live beside the virtual board
    (this project's 2-core build machine, a virtual one), the latency's p99 was 0.9–5.0 ms sleeping
    (10–24 % of a core), 0.6–2.5 ms hybrid (27–54 %) and 0.6–1.7 ms spinning (100 %) over the runs of
    2026-12-21, at either priority, the host's load moving all three. See docs/running.md, "Latency".

    ``after_cycle()`` is called right after each read that completed a cycle (its poses written): the
    view's feeder (:meth:`magloc.view.process.ViewProcess.pump`) does its work there, the longest way
    from the next frame.

    ``priority``: ``"realtime"`` runs the loop's thread under ``SCHED_FIFO`` for the run (an
    error where this user may not), ``"auto"`` does where it may, ``"normal"`` never
    (:mod:`magloc.live.priority`), but not for ``wait="spin"``, whose thread holds its core
    already; ``counts["priority"]`` says which it ran at. ``wait="spin"`` at real-time priority
    waits in ``select`` for 0.2 ms at most where it would yield.

    ``open_outputs()`` -> ``(sinks, recorder or None)`` is called once, when the board's first
    HELLO has passed the checks against the layout: outputs are created only once the port and
    the board are known good, so a bad port or a wrong board leaves existing files alone. The
    recording still holds every byte from the port's opening (the reader holds them until then).
    A sink or the recording failing (disk full, reader gone) stops the run; ``counts["stopped_by"]``
    is the error. ``on_pose(record, pose_dict)`` is called for every solved cycle, after the sinks.
    ``stop`` is an optional ``threading.Event`` (or the flag :func:`stop_on_signals` yields) that ends the run.
    """
    if wait not in WAITS:
        raise InputError(f"Input wait must be one of {list(WAITS)}; instead received {wait!r}.")
    # The choice checked before the port opens; the thread raised (or refused) as it opens. A spinning
    # loop holds its core already: raised by "auto", it would only keep other programs off it.
    spin_auto = priority == "auto" and wait == "spin"
    rt = RealTime("normal" if spin_auto else priority)
    if spin_auto:
        rt.why = "--wait spin holds its core already; --priority realtime raises it too"
    stats = stats if stats is not None else LiveStats()
    interrupted = False
    hold = open_outputs is not None
    reader = PortReader(
        resolve_port(port), recorder=recorder, log=log, on_open=request_hello, hold=hold, threaded=False
    )
    pacer = Pacer() if wait == "hybrid" else None
    fixed = 0.0 if wait == "spin" else 0.1  # the poll's timeout, unless the pacer sets it
    switch = sys.getswitchinterval()
    with rt, _Collector() as collector, reader:
        # A real-time thread spinning with sched_yield keeps ordinary programs off its core (it yields
        # only to real-time ones). Hybrid's spinning ends with each frame (at most 1.1 periods, then
        # it sleeps); spin's never does, so a real-time spin naps in select instead, woken the moment
        # bytes come. (Hybrid's p99 was lower yielding than napping in the one run that compared them
        # here, with Chromium showing the view and without.)
        nap = NAP if rt.active and wait == "spin" else 0.0
        if priority != "normal" or rt.why:
            log(f"priority: {rt.text}" + (f" ({rt.why})" if rt.why else ""))
        run = _Run(reader, pipeline, sinks, stats, on_pose, hello_timeout, open_outputs, log)
        run.pacer = pacer
        if wait != "sleep" and rehearse:
            run.rehearsal = Rehearsal(pipeline, run.sinks, log=log)
        rehearsal = run.rehearsal
        sys.setswitchinterval(_SWITCH_INTERVAL)
        try:
            while not run.done(seconds, cycles, stop):
                if pipeline.aligner.sensor_map is None:
                    run.await_hello()
                timeout = fixed if pacer is None else pacer.timeout(time.perf_counter())
                got = reader.poll(timeout or nap)
                if got is not None:
                    if run.process((got,)):
                        if pacer is not None:
                            pacer.arrived(got[1])
                        if after_cycle is not None:
                            after_cycle()
                    if not collector.settled and pipeline.solved:
                        collector.settle()
                elif timeout == 0.0:
                    if rehearsal is not None:
                        rehearsal.maybe_run()
                    if not nap:
                        os.sched_yield()
                run.pump()
                stats.maybe_print(pipeline.counts)
                collector.between_frames()
            stopped = stop is not None and stop.is_set()
            if not stopped and (problem := run.never_said_hello()) is not None:
                raise problem  # --seconds ended before the HELLO timeout: still say why nothing came
        except KeyboardInterrupt:
            interrupted = True
        finally:
            sys.setswitchinterval(switch)
            stats.end_line()
        stopped = interrupted or (stop is not None and stop.is_set())
    run.count_backlog()
    counts = run.counts(stopped)
    counts["priority"] = rt.text
    return counts


def record_live(
    port: str,
    recorder=None,
    *,
    open_recorder=None,
    seconds=None,
    expected_ids=None,
    log=_log,
    hello_timeout=5.0,
    stop=None,
) -> dict:
    """Record a port until Ctrl-C or ``seconds``, decoding only to show progress (no solving).

    Give an open ``recorder``, or ``open_recorder()`` to create it once the first HELLO came (the
    bytes before it are held and recorded too). A recording error (disk full) ends the recording;
    it is returned as ``stopped_by``.
    """
    dec = FrameDecoder()
    al = CycleAligner(expected_ids=expected_ids)
    interrupted = False
    problem = None
    hold = open_recorder is not None
    pre = _PreHello()
    with PortReader(resolve_port(port), recorder=recorder, log=log, on_open=request_hello, hold=hold) as reader:
        t0 = last = time.monotonic()
        try:
            while (
                (seconds is None or time.monotonic() - t0 < seconds)
                and reader.error is None
                and not (stop is not None and stop.is_set())
            ):
                for _, _, data in _take_all(reader.queue, timeout=0.2):
                    if al.sensor_map is None:
                        pre.add(data)
                    al.push(dec.feed(data))
                if al.sensor_map is None:
                    _check_hello(reader, dec, t0, hello_timeout, pre.data)
                elif open_recorder is not None:
                    reader.attach_recorder(open_recorder())
                    open_recorder = None
                if time.monotonic() - last > 2.0:
                    log(f"recording: {reader.bytes} bytes, {al.counters['cycles']} cycles")
                    last = time.monotonic()
        except KeyboardInterrupt:
            interrupted = True
        except OutputError as exc:
            problem = exc
    # Count what was read (and recorded) but not decoded yet, as `decode` of the file will.
    for _, _, data in _take_all(reader.queue, timeout=0):
        al.push(dec.feed(data))
    return {
        "bytes": reader.bytes,
        "cycles": al.counters["cycles"],
        "alignment": dict(al.counters),
        "rejections": dict(dec.rejections),
        "elapsed": time.monotonic() - t0,
        "interrupted": interrupted or (stop is not None and stop.is_set()),
        "stopped_by": problem if problem is not None else reader.error,
        "queue_dropped": reader.queue_dropped,
    }
