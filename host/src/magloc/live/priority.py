"""``--priority``: the loop's thread at real-time priority, so that no other program delays a frame.

Beside a busy desktop (a browser showing the view, a compiler) the OS shares the cores between the
loop and everything else. A frame that lands while another program holds the core waits until the
scheduler hands the core back: on this project's 2-core build machine, with headless Chromium
showing the view, the loop's thread was not running for 2–4 ms of the slowest 1 % of frames.

A thread under ``SCHED_FIFO`` (Linux's fixed-priority real-time class) is run the moment it can run,
ahead of every ordinary process. Only the loop's thread is raised, and only for the run: the view's
feeder thread, the view's process and any child start at normal priority
(``SCHED_RESET_ON_FORK``), and the thread's old priority comes back when the run ends. The priority
is :data:`RT_PRIORITY`, the low end of the real-time range: the kernel's interrupt threads (50)
still come first, so the serial port's own work is never held up by the loop.

A real-time thread that never blocks would keep ordinary programs off its core: ``sched_yield``
yields only to other real-time threads. ``--wait hybrid`` spins only where each frame is due (at
most 1.1 periods, then it sleeps), so it spins as before. ``--wait spin`` never ends its spinning,
so at real-time priority it waits in ``select`` for at most :data:`NAP` seconds where it would
yield: other programs run in the gaps, and the loop takes the core back the moment bytes come.
``--priority auto`` leaves a spinning loop at normal priority: it holds its core already.

Linux lets root (``CAP_SYS_NICE``) do this, and any user whose ``RLIMIT_RTPRIO`` allows it
(``ulimit -r``; set in ``/etc/security/limits.conf``, as audio software asks). docs/running.md,
"Real-time priority", says how.
"""

from __future__ import annotations

import os
import threading

from magloc.errors import InputError, PermissionDeniedError

__all__ = ["NAP", "PRIORITIES", "RT_PRIORITY", "RealTime", "why_not_real_time"]

#: ``--priority`` choices: auto (real-time where this user may have it, else normal), normal, realtime
#: (an error where it may not be had).
PRIORITIES = ("auto", "normal", "realtime")
#: The ``SCHED_FIFO`` priority asked for (1–99; the kernel's interrupt threads run at 50).
RT_PRIORITY = 10
#: Seconds: the longest wait in ``select`` where the loop would otherwise spin, at real-time priority.
NAP = 0.0002


def _rtprio_limit() -> int | None:
    """This process's soft ``RLIMIT_RTPRIO`` (None where there is none to read)."""
    try:
        import resource

        soft = resource.getrlimit(resource.RLIMIT_RTPRIO)[0]
        return 99 if soft == resource.RLIM_INFINITY else int(soft)
    except (ImportError, AttributeError, OSError, ValueError):
        return None


class RealTime:
    """A context that raises the calling thread to ``SCHED_FIFO`` for its length (``priority``:
    one of :data:`PRIORITIES`), and puts the thread's old policy back on leaving.

    ``active`` is True inside where the thread runs at real-time priority; ``text`` says which
    priority the thread runs at (``"normal"`` or ``"real-time (SCHED_FIFO N)"``), ``why`` why not
    real-time where it was asked for with ``"auto"`` (None otherwise).
    ``"realtime"`` where it cannot be had raises :class:`~magloc.errors.PermissionDeniedError`
    (an ``OSError``) on entering, naming the limit and how to raise it.
    """

    def __init__(self, priority: str = "normal"):
        if priority not in PRIORITIES:
            raise InputError(f"Input priority must be one of {list(PRIORITIES)}; instead received {priority!r}.")
        self.priority = priority
        self.active = False
        self.text = "normal"
        self.why: str | None = None
        self._old = None

    def __enter__(self) -> RealTime:
        if self.priority == "normal":
            return self
        problem = self._raise()
        if problem is None:
            return self
        if self.priority == "realtime":
            raise PermissionDeniedError(f"--priority realtime: {problem}")
        self.why = problem
        return self

    def __exit__(self, *exc) -> None:
        if self._old is not None:
            policy, param = self._old
            self._old = None
            self.active = False
            try:
                os.sched_setscheduler(0, policy, param)
            except OSError:  # lowering one's own priority is always allowed; nothing else to do here
                pass

    def _raise(self) -> str | None:
        """Raise the calling thread; None, or why it could not be raised."""
        if not hasattr(os, "sched_setscheduler") or not hasattr(os, "SCHED_FIFO"):
            return "this platform has no SCHED_FIFO (Linux only)"
        flags = getattr(os, "SCHED_RESET_ON_FORK", 0)  # children (the view's process) start normal
        old = (os.sched_getscheduler(0), os.sched_getparam(0))
        tried = RT_PRIORITY
        try:
            os.sched_setscheduler(0, os.SCHED_FIFO | flags, os.sched_param(RT_PRIORITY))
        except PermissionError:
            # An unprivileged user may go up to RLIMIT_RTPRIO: use what it allows, if anything.
            limit = _rtprio_limit()
            if not limit or limit >= RT_PRIORITY:
                return self._why_not(limit)
            tried = limit
            try:
                os.sched_setscheduler(0, os.SCHED_FIFO | flags, os.sched_param(limit))
            except PermissionError:
                return self._why_not(limit)
        except OSError as exc:
            return f"SCHED_FIFO refused: {exc}"
        self._old = old
        self.active = True
        self.text = f"real-time (SCHED_FIFO {tried})"
        return None

    @staticmethod
    def _why_not(limit: int | None) -> str:
        held = "0" if not limit else str(limit)
        return (
            f"real-time priority is not permitted for this user (RLIMIT_RTPRIO {held}); run as root, or "
            f"allow it with `ulimit -r {RT_PRIORITY}` (limits.conf: `<user> - rtprio {RT_PRIORITY}`), "
            "see docs/running.md"
        )


def why_not_real_time() -> str | None:
    """None where this process may raise a thread to real-time priority, else why not.

    Tried for real, in a thread of its own that ends at once: the caller's thread is never raised."""
    out = []

    def probe():
        with RealTime("auto") as rt:
            out.append(None if rt.active else rt.why)

    t = threading.Thread(target=probe, name="magloc-priority-probe")
    t.start()
    t.join()
    return out[0]
