"""The view server in a process of its own (magloc.view.process): the page sees the newest cycle, the
tracker's process only stores into its slot, and a view that fails never stops the tracker."""

from __future__ import annotations

import json
import os
import signal
import socket
import threading
import time

import aiohttp
import pytest

from helpers.view import LAYOUT, counts, item, run, ws_open
from magloc.errors import InputError
from magloc.view.process import ViewProcess, fork_available
from magloc.view.slot import LatestSlot

pytestmark = pytest.mark.skipif(not fork_available(), reason="the view's own process needs os.fork (POSIX)")


def wait_for(pred, timeout=10.0, what="condition"):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if pred():
            return
        time.sleep(0.02)
    raise AssertionError(f"timeout after {timeout} s waiting for {what}")


@pytest.fixture
def view():
    logs = []
    v = ViewProcess(LatestSlot(), LAYOUT, counts=counts, rate_hz=50.0, log=logs.append)
    v.start()
    v.logs = logs
    yield v
    v.stop()


def test_a_page_gets_the_layout_and_the_newest_cycle_built_in_the_child(view):
    assert view.url.startswith("http://127.0.0.1:") and view.port == int(view.url.rsplit(":", 1)[1].strip("/"))
    assert view._child.pid != os.getpid() and view._child.is_alive()
    for n in range(1, 200):  # no page yet: nothing is sent to the child
        view.tap.put(item(n))
    time.sleep(0.3)
    assert view.fed == 0 and not view.connected.is_set()

    async def go():
        s, ws = await ws_open(view, view.url.rstrip("/"))
        try:
            lay = json.loads((await ws.receive(timeout=5)).data)
            first = json.loads((await ws.receive(timeout=5)).data)  # the newest cycle, once the page is there
            frames = []
            t0 = time.monotonic()
            while time.monotonic() - t0 < 1.0:
                for _ in range(10):
                    view.tap.put(item(view.tap.latest()[0] + 1))
                try:
                    frames.append(json.loads((await ws.receive(timeout=0.01)).data))
                except TimeoutError:
                    pass
            # what the child says it built and sent (its report, a few times a second, while the page is there)
            wait_for(lambda: view.clients == 1 and view.frames_built >= len(frames) and view.sent >= len(frames))
            return lay, first, frames
        finally:
            await ws.close()
            await s.close()

    lay, first, frames = run(go())
    assert lay["type"] == "layout" and [x["id"] for x in lay["sensors"]] == [1, 2, 3]
    assert first["type"] == "frame" and first["seq"] == 199
    # The display rate (50 Hz) over one second, not the thousands of puts; the newest at each tick.
    assert 20 <= len(frames) <= 60, len(frames)
    seqs = [f["seq"] for f in frames]
    assert all(b > a for a, b in zip(seqs, seqs[1:], strict=False)) and seqs[-1] > 199 + 10 * len(frames)
    f = frames[-1]
    assert f["sensors"]["field_ut"] == [[1.0, 1.0, 1.0]] * 3 and f["magnets"][0]["position_mm"] == [0.0, 0.0, 40.0]
    assert f["status"]["lost"] == {"gap_cycles": 1, "device_drops": 0, "bad_frames": 2, "skipped": 3}
    assert view.connected.is_set()
    wait_for(lambda: view.clients == 0, what="the page's leaving reported")
    assert view.dropped == 0 and not view.logs


def test_the_loops_pump_feeds_the_child_and_the_feeder_thread_stands_aside_until_pumps_stop(view):
    senders = []  # the thread of each cycle sent to the child
    send = view._send
    view._send = lambda it: (senders.append(threading.get_ident()), send(it))
    for n in range(1, 50):  # no page: a pump sends nothing
        view.tap.put(item(n))
        view.pump()
    assert view.fed == 0

    async def go():
        s, ws = await ws_open(view, view.url.rstrip("/"))
        try:
            await ws.receive(timeout=5)  # the layout
            frames = []

            async def take(seconds, pump):
                t0 = time.monotonic()
                while time.monotonic() - t0 < seconds:
                    view.tap.put(item(view.tap.latest()[0] + 1))
                    if pump:
                        view.pump()  # as run_live's after_cycle: right after each cycle
                    try:
                        frames.append(json.loads((await ws.receive(timeout=0.005)).data))
                    except TimeoutError:
                        pass

            await take(1.0, pump=True)
            pumped = (len(frames), list(senders))
            await take(1.5, pump=False)  # the source went quiet for the loop: the thread feeds again
            return pumped, len(frames)
        finally:
            await ws.close()
            await s.close()

    (n_pumped, by_pump), n_all = run(go())
    main = threading.get_ident()
    # pumps came every few ms: every cycle sent while they came was sent by the loop's thread itself
    assert by_pump and all(t == main for t in by_pump), by_pump
    assert 20 <= n_pumped <= 60, n_pumped  # the display rate (50 Hz), not every pump
    later = senders[len(by_pump) :]
    assert later and any(t != main for t in later), later  # the feeder thread took over
    assert n_all - n_pumped >= 20, (n_pumped, n_all)


def test_a_refused_origin_is_counted_by_the_child_and_reported(view):
    async def go():
        with pytest.raises(aiohttp.WSServerHandshakeError) as e:
            await ws_open(view, "http://evil.example")
        return e.value.status

    assert run(go()) == 403
    wait_for(lambda: view.refused["origin"] == 1, what="the refusal reported")
    assert view.clients == 0


def test_stop_ends_the_child_and_frees_the_port(view):
    child, port = view._child, view.port
    view.stop()
    assert not child.is_alive() and child.exitcode == 0
    with pytest.raises(ConnectionRefusedError):
        socket.create_connection(("127.0.0.1", port), timeout=1).close()
    view.stop()  # twice: nothing more to do


def test_ctrl_c_is_left_to_the_parent(view):
    os.kill(view._child.pid, signal.SIGINT)
    time.sleep(0.3)
    assert view._child.is_alive()
    socket.create_connection(("127.0.0.1", view.port), timeout=2).close()  # still serving


def test_a_view_process_that_dies_is_said_once_and_the_tracker_goes_on(view):
    async def connect():  # a page, so that the feeder sends
        s, ws = await ws_open(view, view.url.rstrip("/"))
        await ws.receive(timeout=5)
        return s, ws

    async def go():
        s, ws = await connect()
        try:
            view.tap.put(item(1))
            wait_for(lambda: view.fed >= 1, what="a cycle fed")
            os.kill(view._child.pid, signal.SIGKILL)
            for n in range(2, 400):  # the pipeline goes on putting; nothing raises
                view.tap.put(item(n))
                time.sleep(0.002)
        finally:
            await s.close()

    run(go())
    wait_for(lambda: view.logs, what="the log line")
    assert len(view.logs) == 1 and view.logs[0].startswith("view: its process ended (exit code -9)"), view.logs
    assert view.clients == 0
    view.stop()  # returns: nothing waits for the dead child


def test_a_port_in_use_is_refused_with_its_address():
    busy = socket.socket()
    busy.bind(("127.0.0.1", 0))
    busy.listen()
    port = busy.getsockname()[1]
    try:
        with pytest.raises(InputError, match=rf"cannot serve the view on 127\.0\.0\.1:{port}: "):
            ViewProcess(LatestSlot(), LAYOUT, port=port).start()
    finally:
        busy.close()


def test_a_bad_rate_is_refused_before_any_process():
    with pytest.raises(InputError, match="1 to 60 Hz; instead received 0.5"):
        ViewProcess(LatestSlot(), LAYOUT, rate_hz=0.5)


def test_start_view_runs_the_server_in_its_own_process_or_else_in_a_thread(monkeypatch):
    from argparse import Namespace
    from types import SimpleNamespace

    import magloc.view.launch as launch
    import magloc.view.process as process
    from magloc.view.server import ViewServer

    args = Namespace(view=True, host="127.0.0.1", http_port=0, view_rate=30.0, open=False)
    pipe = SimpleNamespace(counts=counts, tap=None)
    srv = launch.start_view(args, pipe, LAYOUT, log=lambda m: None)
    try:
        assert isinstance(srv, ViewProcess) and pipe.tap is srv.tap
    finally:
        srv.stop()
    monkeypatch.setattr(process, "fork_available", lambda: False)
    srv = launch.start_view(args, pipe, LAYOUT, log=lambda m: None)
    try:
        assert isinstance(srv, ViewServer) and pipe.tap is srv.tap
    finally:
        srv.stop()
