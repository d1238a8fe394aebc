"""The view's HTTP + WebSocket server (aiohttp), in its own thread with its own event loop.

Read-only: ``GET /`` and ``/static/*`` serve the page from the package (nothing from the network),
``GET /ws`` streams JSON display frames; no endpoint accepts a command. Every display tick (30 Hz by
default) the server takes the newest item from the pipeline's :class:`~magloc.view.slot.LatestSlot`,
builds one frame and offers it to each client. A client that is still sending the previous frame
skips this one, so a slow browser only sees fewer frames and never queues data; the tracker never
waits for any of it.

Safety: bound to 127.0.0.1 unless told otherwise; the ``Host`` header must name this machine or the
``--host`` given (so a DNS-rebinding page cannot read it); a WebSocket's ``Origin`` must be this
server's own (other sites' pages are refused, 403); per client at most ``max_msgs`` inbound messages
of ``max_in_bytes`` each and ``max_out_bps`` outbound bytes per second; at most ``max_clients``.
"""

from __future__ import annotations

import asyncio
import ipaddress
import json
import threading
import time
from collections import deque
from importlib import resources
from urllib.parse import urlsplit

import numpy as np

from magloc.errors import InputError
from magloc.view.messages import TruthTrack, frame_message, layout_message
from magloc.view.slot import LatestSlot

__all__ = ["ViewServer", "check_rate"]

_STATIC = {
    "index.html": "text/html",
    "view.js": "text/javascript",
    "flat.js": "text/javascript",
    "view.css": "text/css",
    "three.bundle.js": "text/javascript",
}
# Scripts and connections from this server only: the page cannot load anything from elsewhere.
_CSP = "default-src 'self'; connect-src 'self'; img-src 'self' data:; object-src 'none'; base-uri 'none'"
_LOOPBACK_NAMES = {"localhost", "127.0.0.1", "::1"}


def check_rate(rate_hz) -> None:
    """Refuse a display rate outside 1-60 Hz (``--view-rate``)."""
    if not 1.0 <= rate_hz <= 60.0:
        raise InputError(f"Input view rate must be 1 to 60 Hz; instead received {rate_hz!r}.")


def _static(name: str) -> bytes:
    return (resources.files("magloc.view") / "static" / name).read_bytes()


def _hostname(hostport: str) -> str:
    """``host`` of a ``Host`` header value (``[::1]:8080`` -> ``::1``)."""
    return (urlsplit("//" + hostport).hostname or "").lower()


def _is_ip(name: str) -> bool:
    try:
        ipaddress.ip_address(name)
        return True
    except ValueError:
        return False


class _Client:
    """One WebSocket: the newest frame waiting for it, and its byte budget."""

    def __init__(self, ws, max_out_bps: float):
        self.ws = ws
        self.pending: str | None = None
        self.wake = asyncio.Event()
        self.max_out_bps = max_out_bps
        self.window: deque = deque()  # (time, bytes) sent in the last second
        self.sent = 0
        self.skipped = 0

    def offer(self, msg: str) -> None:
        if self.pending is not None:
            self.skipped += 1  # still sending the one before (slow client): this one replaces it
        self.pending = msg
        self.wake.set()

    def budget_ok(self, n: int) -> bool:
        now = time.monotonic()
        while self.window and now - self.window[0][0] > 1.0:
            self.window.popleft()
        return sum(b for _, b in self.window) + n <= self.max_out_bps


class ViewServer:
    """Serve the live view of one pipeline.

    Parameters
    ----------
    tap : LatestSlot
        Where the pipeline puts ``(PoseRecord, CycleBatch, row)`` for every solved cycle.
    layout : Layout
    counts : callable, optional
        ``counts() -> dict`` as :meth:`magloc.live.pipeline.Pipeline.counts` (read from the server's
        thread; a dict that changes size meanwhile is read again next tick).
    truth : TruthTrack, optional
    host, port : str, int
        Where to listen (port 0: any free port; see :attr:`url`).
    rate_hz : float
        Display rate, 1-60 Hz (default 30).
    """

    def __init__(
        self,
        tap: LatestSlot,
        layout,
        *,
        counts=None,
        truth: TruthTrack | None = None,
        host: str = "127.0.0.1",
        port: int = 0,
        rate_hz: float = 30.0,
        title: str = "magloc",
        max_clients: int = 8,
        max_in_bytes: int = 1024,
        max_msgs: int = 64,
        max_out_bps: float = 4e6,
    ):
        check_rate(rate_hz)
        self.tap, self.layout, self.truth = tap, layout, truth
        self._counts = counts or (lambda: None)
        self.host, self.port, self.rate_hz = host, int(port), float(rate_hz)
        self.max_clients, self.max_in_bytes, self.max_msgs, self.max_out_bps = (
            max_clients,
            max_in_bytes,
            max_msgs,
            max_out_bps,
        )
        self.title = title
        self.clients: set[_Client] = set()
        self.refused = {"origin": 0, "host": 0, "clients": 0, "inbound": 0}
        self.frames_built = 0
        self.url: str | None = None
        self._loop: asyncio.AbstractEventLoop | None = None
        self._thread: threading.Thread | None = None
        self._ready = threading.Event()
        self.connected = threading.Event()  # set when the first page has connected
        self._stop: asyncio.Event | None = None
        self._error: BaseException | None = None
        self._last_counts: dict | None = None
        self._rate = deque(maxlen=64)  # (time, cycles) for the cycle rate
        self._latency = deque(maxlen=300)  # latencies of the displayed records (s)
        self._extra_hosts = set() if host in ("0.0.0.0", "::", "") else {host.lower()}

    # -- life cycle -------------------------------------------------------------------------------
    def start(self, timeout: float = 10.0) -> str:
        """Start serving; return the page's URL. Raises InputError if the address cannot be bound."""
        self._thread = threading.Thread(target=self._main, name="magloc-view", daemon=True)
        self._thread.start()
        if not self._ready.wait(timeout):
            raise InputError(f"the view server did not start within {timeout:g} s")
        if self._error is not None:
            raise InputError(f"cannot serve the view on {self.host}:{self.port}: {self._error}") from self._error
        return self.url

    def stop(self) -> None:
        if self._loop is not None and self._stop is not None:
            self._loop.call_soon_threadsafe(self._stop.set)
        if self._thread is not None:
            self._thread.join(5.0)

    def __enter__(self) -> ViewServer:
        self.start()
        return self

    def __exit__(self, *exc) -> None:
        self.stop()

    def _main(self) -> None:
        try:
            asyncio.run(self._serve())
        except BaseException as exc:  # reported by start(); the tracker goes on without a view
            self._error = exc
            self._ready.set()

    async def _serve(self) -> None:
        from aiohttp import web

        self._loop = asyncio.get_running_loop()
        self._stop = asyncio.Event()
        self._has_client = asyncio.Event()

        @web.middleware
        async def guard(request, handler):
            if not self.host_allowed(request.host):
                self.refused["host"] += 1
                return web.Response(status=421, text="magloc view: unknown Host\n")
            return await handler(request)

        app = web.Application(middlewares=[guard], client_max_size=self.max_in_bytes)
        app.router.add_get("/", self._index)
        app.router.add_get("/static/{name}", self._file)
        app.router.add_get("/ws", self._ws)
        runner = web.AppRunner(app, access_log=None, handle_signals=False)
        await runner.setup()
        site = web.TCPSite(runner, self.host, self.port, reuse_address=True)
        await site.start()
        sock = site._server.sockets[0]  # the real port when 0 was asked
        self.port = sock.getsockname()[1]
        shown = f"[{self.host}]" if ":" in self.host else self.host
        if self.host in ("0.0.0.0", "::", ""):
            shown = "127.0.0.1"
        self.url = f"http://{shown}:{self.port}/"
        self._ready.set()
        ticker = asyncio.create_task(self._tick())
        try:
            await self._stop.wait()
        finally:
            ticker.cancel()
            for c in list(self.clients):
                await c.ws.close()
            await runner.cleanup()

    # -- HTTP -------------------------------------------------------------------------------------
    def host_allowed(self, host_header: str) -> bool:
        name = _hostname(host_header)
        return name in _LOOPBACK_NAMES or name in self._extra_hosts or _is_ip(name)

    def origin_allowed(self, origin: str | None, host_header: str) -> bool:
        """Same origin only: ``http://`` + the ``Host`` this request was sent to."""
        return bool(origin) and origin.lower() == f"http://{host_header.lower()}"

    async def _index(self, request):
        return self._respond("index.html")

    async def _file(self, request):
        from aiohttp import web

        name = request.match_info["name"]
        if name not in _STATIC:
            raise web.HTTPNotFound()
        return self._respond(name)

    def _respond(self, name: str):
        from aiohttp import web

        return web.Response(
            body=_static(name),
            content_type=_STATIC[name],
            charset="utf-8",
            headers={"Content-Security-Policy": _CSP, "Cache-Control": "no-store", "X-Content-Type-Options": "nosniff"},
        )

    # -- WebSocket --------------------------------------------------------------------------------
    async def _ws(self, request):
        from aiohttp import WSMsgType, web

        if not self.origin_allowed(request.headers.get("Origin"), request.host):
            self.refused["origin"] += 1
            return web.Response(status=403, text="magloc view: WebSocket from another origin refused\n")
        if len(self.clients) >= self.max_clients:
            self.refused["clients"] += 1
            return web.Response(status=503, text="magloc view: too many clients\n")
        ws = web.WebSocketResponse(max_msg_size=self.max_in_bytes, heartbeat=10.0, compress=False)
        await ws.prepare(request)
        client = _Client(ws, self.max_out_bps)
        self.clients.add(client)
        self._has_client.set()
        sender = asyncio.create_task(self._send_loop(client))
        try:
            await ws.send_str(
                json.dumps(
                    layout_message(
                        self.layout, title=self.title, rate_hz=self.rate_hz, has_truth=self.truth is not None
                    )
                )
            )
            _, item = self.tap.latest()
            if item is not None:  # the newest frame at once (also after the source ended)
                client.offer(self._safe_build(item))
            self.connected.set()
            n_in = 0
            async for msg in ws:  # the page sends nothing that changes anything; only counted
                n_in += 1
                if msg.type == WSMsgType.ERROR or n_in > self.max_msgs:
                    self.refused["inbound"] += 1
                    await ws.close(code=1008, message=b"too many messages")
                    break
        finally:
            sender.cancel()
            self.clients.discard(client)
        return ws

    async def _send_loop(self, c: _Client) -> None:
        while not c.ws.closed:
            await c.wake.wait()
            c.wake.clear()
            msg, c.pending = c.pending, None
            if msg is None:
                continue
            n = len(msg)
            if not c.budget_ok(n):
                c.skipped += 1
                continue
            try:
                # A browser that stops reading (hidden tab, stalled tunnel) is dropped, not waited for.
                await asyncio.wait_for(c.ws.send_str(msg), timeout=5.0)
            except (TimeoutError, ConnectionError, RuntimeError):
                await c.ws.close()
                return
            c.window.append((time.monotonic(), n))
            c.sent += 1

    # -- frames -----------------------------------------------------------------------------------
    async def _tick(self) -> None:
        last_n = 0
        period = 1.0 / self.rate_hz
        while True:
            if not self.clients:  # no page: the thread sleeps until one connects (not even a timer)
                self._has_client.clear()
                await self._has_client.wait()
            await asyncio.sleep(period)
            n, item = self.tap.latest()
            if n == last_n or item is None or not self.clients:  # no page: no work at all
                continue
            last_n = n
            msg = self._safe_build(item)
            for c in list(self.clients):
                c.offer(msg)

    def _safe_build(self, item) -> str:
        try:
            return self.build(item)
        except Exception as exc:  # a frame the page cannot show must not stop the view
            return json.dumps({"type": "error", "text": f"{type(exc).__name__}: {exc}"})

    def stats(self, rec) -> dict:
        """The status figures for a frame: cycle rate, losses by cause, latency, χ²/dof."""
        try:
            counts = self._counts()
        except RuntimeError:  # a counter dict grew while being copied (other thread): use the last
            counts = self._last_counts
        self._last_counts = counts = counts or self._last_counts
        now = time.monotonic()
        out: dict = {"rate_hz": None, "latency_ms": None}
        if np.isfinite(rec.latency):
            self._latency.append(rec.latency)
        if self._latency:
            a = np.fromiter(self._latency, float) * 1e3
            out["latency_ms"] = {
                "last": round(float(a[-1]), 3),
                "p50": round(float(np.median(a)), 3),
                "p99": round(float(np.percentile(a, 99)), 3),
                "of": len(a),
            }
        if counts:
            al = counts["alignment"]
            self._rate.append((now, al["cycles"]))
            t0, c0 = self._rate[0]
            if now - t0 > 0.2:
                out["rate_hz"] = round((al["cycles"] - c0) / (now - t0), 2)
            out.update(
                cycles=al["cycles"],
                solved=counts["solved"],
                converged=counts["converged"],
                lost={
                    "gap_cycles": al["gap_cycles"],
                    "device_drops": al["device_drops"],
                    "bad_frames": sum(counts["rejections"].values()),
                    "skipped": counts["skipped"],
                },
                rejections={k: v for k, v in counts["rejections"].items() if v},
            )
        return out

    def build(self, item) -> str:
        """The JSON display frame for one ``(PoseRecord, CycleBatch, row)`` item."""
        rec, batch, i = item
        idx = _layout_order(self.layout, batch.ids)
        msg = frame_message(rec, batch.field_ut[i][idx], batch.status[i][idx], self.layout, self.stats(rec), self.truth)
        msg["clients"] = len(self.clients)
        self.frames_built += 1
        return json.dumps(msg, separators=(",", ":"))


def _layout_order(layout, ids) -> np.ndarray:
    """Indices that put the cycle's sensor-id order into the layout's order."""
    pos = {int(s): k for k, s in enumerate(ids)}
    return np.array([pos[int(s)] for s in layout.ids])
