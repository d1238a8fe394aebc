"""Run independent study tasks on the local cores, with a progress bar on stderr.

Determinism: every task carries its own seed (`task_seed`), derived from the study seed and the
task's index only, and results come back in task order. The output is therefore the same for any
number of workers.
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np

__all__ = ["Progress", "default_workers", "run_tasks", "task_seed"]


def task_seed(seed: int, *key: int) -> int:
    """A 63-bit seed for the task identified by ``key`` (ints), independent of scheduling."""
    ss = np.random.SeedSequence([int(seed), *[int(k) for k in key]])
    return int(ss.generate_state(1, dtype=np.uint64)[0] >> np.uint64(1))


def default_workers() -> int:
    """Cores this process may use (``os.sched_getaffinity`` where available)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # macOS, Windows
        return max(1, os.cpu_count() or 1)


class Progress:
    """A one-line text progress bar on a stream (stderr by default); silent when disabled."""

    def __init__(self, total: int, desc: str, *, stream=None, enabled: bool = True, width: int = 28):
        self.total, self.desc, self.width = max(1, total), desc, width
        self.stream = sys.stderr if stream is None else stream
        self.enabled = enabled
        self.done = 0
        self.t0 = time.monotonic()
        self._last = -1.0
        self._draw()

    def update(self, n: int = 1) -> None:
        self.done += n
        self._draw()

    def _draw(self) -> None:
        if not self.enabled:
            return
        now = time.monotonic()
        if self.done < self.total and now - self._last < 0.2:  # redraw at most 5 times a second
            return
        self._last = now
        frac = min(1.0, self.done / self.total)
        bar = "#" * int(frac * self.width)
        dt = time.monotonic() - self.t0
        eta = "" if self.done == 0 else f" eta {dt / self.done * (self.total - self.done):5.0f}s"
        self.stream.write(f"\r{self.desc} [{bar:<{self.width}}] {self.done}/{self.total}{eta}")
        if self.done >= self.total:
            self.stream.write(f" done in {dt:.1f}s\n")
        self.stream.flush()


def run_tasks(
    fn: Callable[[Any], Any],
    tasks: Sequence[Any] | Iterable[Any],
    *,
    workers: int | None = None,
    desc: str = "trials",
    progress: bool = True,
) -> list[Any]:
    """``[fn(t) for t in tasks]``, in parallel processes when ``workers > 1``; order kept.

    ``fn`` must be a module-level function and the tasks picklable.
    """
    tasks = list(tasks)
    workers = default_workers() if workers is None else max(1, int(workers))
    bar = Progress(len(tasks), desc, enabled=progress)
    if workers == 1 or len(tasks) <= 1:
        out = []
        for t in tasks:
            out.append(fn(t))
            bar.update()
        return out
    results: list[Any] = [None] * len(tasks)
    with ProcessPoolExecutor(max_workers=min(workers, len(tasks))) as pool:
        futures = {pool.submit(fn, t): i for i, t in enumerate(tasks)}
        from concurrent.futures import as_completed

        for fut in as_completed(futures):
            results[futures[fut]] = fut.result()
            bar.update()
    return results
