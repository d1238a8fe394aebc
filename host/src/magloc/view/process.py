"""The view server in a process of its own. The tracker's process keeps a slot and feeds the child.

Why a process: in the tracker's process the server's thread built every display frame while it held
the GIL (the JSON, the rounding, each magnet's ellipsoid). A frame that landed meanwhile waited for it.
With ``--wait spin``, a client reading every frame made the p99 latency 1.9× the no-view figure
(benchmarks/pipeline.py, docs/benchmarks.md).

Now the pipeline still puts every solved cycle into a :class:`~magloc.view.slot.LatestSlot`, one store.
At the display rate, and only while a page is connected, the newest cycle and the pipeline's counters
are pickled and sent as one datagram to the child. That takes tens of µs, and the send never blocks:
a datagram the child has no room for is dropped and counted. The live loop does this itself, right
after a cycle's pose is written (:meth:`ViewProcess.pump`, ``run_live``'s ``after_cycle``): a feeder
thread that woke on its own could hold the GIL when the next frame lands. Where nothing pumps (a
replay, or the loop has gone quiet for half a second), a feeder thread does it. The child (forked,
with the layout and the truth inherited) runs the unchanged :class:`~magloc.view.server.ViewServer`,
builds the frames and serves the page. The child reports its clients and counters back a few times a
second.

Life: :meth:`ViewProcess.start` returns the URL once the child listens (or raises InputError as the
in-process server does); :meth:`ViewProcess.stop` stops it. The child ignores Ctrl-C (the parent stops
it when it is done) and ends by itself once the parent is gone. If the child dies, the tracker goes on
without a view and says so once. Where ``os.fork`` does not exist, :func:`magloc.view.launch.start_view`
runs the server in a thread of this process, as before.
"""

from __future__ import annotations

import os
import pickle
import select
import signal
import socket
import threading
import time
from dataclasses import dataclass

import numpy as np

from magloc.errors import InputError

__all__ = ["ViewProcess", "fork_available"]

STATUS_PERIOD = 0.25  # s between the child's reports (clients, frames built and sent, refusals)
_PUMP_STATUS = 0.05  # s: the loop's pump takes the child's reports at most this often
_PUMPS_LAPSE = 0.5  # s without a pump after which the feeder thread feeds again (the source went quiet)


def fork_available() -> bool:
    """Whether the view can run in a forked process here (POSIX)."""
    return hasattr(os, "fork")


@dataclass(frozen=True)
class _Cycle:
    """The part of a :class:`~magloc.live.alignment.CycleBatch` the page shows: one row (shapes (1, N, 3),
    (1, N)) and the sensor ids (N,). Must match what ``ViewServer.build`` reads from a batch."""

    ids: np.ndarray
    field_ut: np.ndarray
    status: np.ndarray


class ViewProcess:
    """:class:`~magloc.view.server.ViewServer`'s interface (``start``, ``stop``, ``url``, ``port``, ``tap``,
    ``connected``, ``refused``, ``frames_built``), its work done in a child process.

    Parameters are ViewServer's (``tap``, ``layout``, ``counts``, ``truth``, ``host``, ``port``,
    ``rate_hz``, ``title`` and the limits), and ``log(text)`` for the one line said if the child dies.
    ``clients`` is the number of pages connected and ``sent`` the frames sent to them, as the child last reported.
    ``dropped`` counts the cycles the child had no room for.
    """

    def __init__(self, tap, layout, *, counts=None, truth=None, log=None, **server_kw):
        from magloc.view.server import check_rate

        rate = float(server_kw.get("rate_hz", 30.0))
        check_rate(rate)  # before a process is made
        self.tap, self.layout, self.truth = tap, layout, truth
        self._counts = counts or (lambda: None)
        self._server_kw = server_kw
        self.rate_hz = rate
        self._log = log or (lambda text: None)
        self.url: str | None = None
        self.port: int | None = None
        self.connected = threading.Event()
        self.clients = 0
        self.sent = 0
        self.frames_built = 0
        self.refused: dict = {"origin": 0, "host": 0, "clients": 0, "inbound": 0}
        self.dropped = 0
        self.fed = 0
        self._child = None
        self._sock: socket.socket | None = None
        self._wake_r = self._wake_w = None
        self._feeder: threading.Thread | None = None
        self._lock = threading.Lock()  # one feeder at a time: the loop's pump or the thread
        self._pumped = -1e9  # monotonic s of the loop's last pump
        self._status_due = 0.0
        self._due = 0.0  # when the next cycle may be sent (the display rate)
        self._last_n = 0  # the tap's count of the cycle sent last
        self._stopped = False
        self._gone = False

    # -- life cycle -------------------------------------------------------------------------------
    def start(self, timeout: float = 15.0) -> str:
        import multiprocessing

        try:  # one message per datagram, and the end of the child seen as the end of the stream (Linux)
            mine, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
        except OSError:  # no SEQPACKET pairs (macOS): datagrams; a dead child is then seen by its exit code
            mine, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_DGRAM)
        ctx = multiprocessing.get_context("fork")
        child = ctx.Process(
            target=_child_main,
            args=(theirs, self.layout, self.truth, self._server_kw, os.getpid()),
            name="magloc-view",
            daemon=True,
        )
        child.start()
        theirs.close()
        mine.settimeout(timeout)
        where = f"cannot serve the view on {self._server_kw.get('host', '127.0.0.1')}:{self._server_kw.get('port', 0)}"
        try:
            data = mine.recv(1 << 16)
            # the child's own error is ViewServer.start's message, whole; an empty read: it ended first
            msg = pickle.loads(data) if data else ("error", f"{where}: its process ended (exit code {child.exitcode})")
        except OSError as exc:  # TimeoutError included
            msg = ("error", f"{where}: the view's process did not start within {timeout:g} s ({exc})")
        if msg[0] != "ready":
            child.terminate()
            child.join(5)
            mine.close()
            raise InputError(msg[1])
        _, self.url, self.port = msg
        mine.setblocking(False)
        self._sock, self._child = mine, child
        self._wake_r, self._wake_w = os.pipe()
        self._feeder = threading.Thread(target=self._feed, name="magloc-view-feed", daemon=True)
        self._feeder.start()
        return self.url

    def stop(self) -> None:
        """Stop the child and the feeder (idempotent)."""
        if self._stopped or self._child is None:
            return
        self._stopped = True
        os.write(self._wake_w, b"x")
        self._feeder.join(5.0)
        try:
            self._sock.send(pickle.dumps(("stop",)))
        except OSError:
            pass  # the child is gone already
        self._child.join(5.0)
        if self._child.is_alive():
            self._child.terminate()
            self._child.join(5.0)
        self._sock.close()
        os.close(self._wake_r)
        os.close(self._wake_w)

    def __enter__(self) -> ViewProcess:
        self.start()
        return self

    def __exit__(self, *exc) -> None:
        self.stop()

    # -- feeding the child: the tracker's loop (pump) or the feeder thread -------------------------
    def pump(self) -> None:
        """Feed the child from the tracker's own loop: call it right after a cycle was solved and its
        pose written. It takes the child's reports and, when the display rate says so and a page is
        connected, sends the newest cycle; it never blocks. The feeder thread then stands aside (for as
        long as pumps keep coming), so no second thread of the tracker's process takes the GIL when a frame
        lands; the work is done where the loop has the most time before the next frame."""
        if self._gone or self._stopped or self._sock is None or not self._lock.acquire(blocking=False):
            return
        try:
            self._pumped = now = time.monotonic()
            if now >= self._status_due:  # the reports come a few times a second: no need to look each cycle
                self._status_due = now + _PUMP_STATUS
                self._take_status()
            self._maybe_send(now)
        finally:
            self._lock.release()

    def _feed(self) -> None:
        """The feeder thread: where nothing pumps (a replay, the page's last frame held after the run)."""
        while True:
            pumped = time.monotonic() - self._pumped < _PUMPS_LAPSE
            if pumped:  # the loop feeds: sleep on the wake pipe alone, the child's reports are the loop's
                ready, _, _ = select.select([self._wake_r], [], [], _PUMPS_LAPSE / 2)
            else:
                # no page: until the child reports one (or a second passes); a page: until the next is due
                wait = 1.0 if not self.clients else min(max(self._due - time.monotonic(), 0.0), 1.0)
                ready, _, _ = select.select([self._sock, self._wake_r], [], [], wait)
            if self._wake_r in ready:
                return
            if time.monotonic() - self._pumped < _PUMPS_LAPSE:  # pumps came (or began while it waited)
                continue
            with self._lock:
                if self._sock in ready:
                    self._take_status()
                    if self._gone:
                        return
                self._maybe_send(time.monotonic())

    def _take_status(self) -> None:
        if self._read_status():
            self._last_n, self._due = 0, 0.0  # a page just connected: the newest cycle at once

    def _maybe_send(self, now: float) -> None:
        if not self.clients or now < self._due:
            return
        self._due = now + 1.0 / self.rate_hz
        n, item = self.tap.latest()
        if item is None or n == self._last_n:
            return
        self._last_n = n
        self._send(item)

    def _send(self, item) -> None:
        rec, batch, i = item
        try:
            counts = self._counts()
        except RuntimeError:  # a counter dict grew while being copied (the pipeline's thread): next time
            counts = None
        cyc = _Cycle(np.asarray(batch.ids), np.asarray(batch.field_ut[i])[None], np.asarray(batch.status[i])[None])
        try:
            self._sock.send(pickle.dumps(("cycle", rec, cyc, counts), protocol=pickle.HIGHEST_PROTOCOL))
            self.fed += 1
        except BlockingIOError:
            self.dropped += 1  # the child has not taken the last ones yet: the page skips this one
        except OSError as exc:
            self._child_gone(exc)

    def _read_status(self) -> bool:
        """Take the child's reports; True when a page has connected since the last one."""
        before = self.clients
        while True:
            try:
                data = self._sock.recv(1 << 16)
            except BlockingIOError:
                break
            except OSError as exc:
                self._child_gone(exc)
                return False
            if not data:  # the child closed its end: it has ended
                self._child_gone(None)
                return False
            msg = pickle.loads(data)
            if msg[0] == "status":
                _, self.clients, self.sent, self.frames_built, self.refused, connected = msg
                if connected:
                    self.connected.set()
        return self.clients > before

    def _child_gone(self, exc) -> None:
        if not self._gone and not self._stopped:
            self._child.join(0.2)  # it has closed its end: its exit is a moment away (this may be the loop's pump)
            code = self._child.exitcode
            why = f"exit code {code}" if code is not None else str(exc) if exc is not None else "its socket closed"
            self._log(f"view: its process ended ({why}); tracking goes on without it")
        self._gone = True
        self.clients = 0


def _child_main(sock: socket.socket, layout, truth, server_kw: dict, parent: int) -> None:
    """The view's process: serve, take the cycles the parent sends, report back; stop on "stop", on
    SIGTERM or when the parent is gone."""
    from magloc.view.server import ViewServer
    from magloc.view.slot import LatestSlot

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's: it stops the view when done
    signal.signal(signal.SIGTERM, lambda *_: os._exit(0))
    slot, counts = LatestSlot(), [None]
    server = ViewServer(slot, layout, counts=lambda: counts[0], truth=truth, **server_kw)
    try:
        url = server.start()
    except InputError as exc:
        sock.send(pickle.dumps(("error", str(exc))))
        return
    sock.send(pickle.dumps(("ready", url, server.port)))
    sock.settimeout(STATUS_PERIOD)
    last = None
    try:
        while os.getppid() == parent:
            try:
                msg = pickle.loads(sock.recv(1 << 18))
            except TimeoutError:
                msg = None
            except OSError:
                break  # the parent closed its end
            if msg is not None and msg[0] == "stop":
                break
            if msg is not None and msg[0] == "cycle":
                _, rec, cyc, c = msg
                if c is not None:
                    counts[0] = c
                slot.put((rec, cyc, 0))
            clients = list(server.clients)
            status = (
                "status",
                len(clients),
                sum(c.sent for c in clients),
                server.frames_built,
                dict(server.refused),
                server.connected.is_set(),
            )
            now = time.monotonic()
            # Said when it changes, and a few times a second while pages are connected (their counters).
            if last is None or status != last[0] and (status[1] != last[0][1] or now - last[1] >= STATUS_PERIOD):
                try:
                    sock.send(pickle.dumps(status))
                except OSError:
                    pass  # full (the parent reads them a few times a second): the next one says the same
                last = (status, now)
    finally:
        server.stop()
