"""The view server without a browser: read-only, same-origin WebSockets, Host check, per-client caps,
display-rate decimation, and a pipeline that never waits for it."""

from __future__ import annotations

import json
import time
from types import SimpleNamespace

import aiohttp
import numpy as np
import pytest

from helpers.view import LAYOUT, counts, item, run, ws_open
from magloc.errors import InputError
from magloc.view.server import ViewServer
from magloc.view.slot import LatestSlot


@pytest.fixture
def server():
    tap = LatestSlot()
    srv = ViewServer(tap, LAYOUT, counts=counts, rate_hz=50.0, max_msgs=5)
    srv.start()
    yield srv
    srv.stop()


def test_same_origin_gets_the_layout_then_decimated_frames(server):
    async def go():
        s, ws = await ws_open(server, server.url.rstrip("/"))
        try:
            lay = json.loads((await ws.receive()).data)
            assert lay["type"] == "layout" and [x["id"] for x in lay["sensors"]] == [1, 2, 3]
            # The pipeline puts 2000 items as fast as it can; the page gets only the display rate.
            t0 = time.monotonic()
            frames = []
            while time.monotonic() - t0 < 1.0:
                for _ in range(20):
                    n = server.tap.latest()[0]
                    server.tap.put(item(n + 1))
                try:
                    msg = await ws.receive(timeout=0.01)
                    frames.append(json.loads(msg.data))
                except TimeoutError:
                    pass
            return frames
        finally:
            await ws.close()
            await s.close()

    frames = run(go())
    assert 20 <= len(frames) <= 60, len(frames)  # 50 Hz display rate, not the thousands of puts
    seqs = [f["seq"] for f in frames]
    assert all(b > a for a, b in zip(seqs, seqs[1:])) and seqs[-1] - seqs[0] > 10 * len(frames)
    f = frames[-1]
    assert f["status"]["lost"] == {"gap_cycles": 1, "device_drops": 0, "bad_frames": 2, "skipped": 3}
    assert f["status"]["latency_ms"]["p50"] == 2.0
    assert f["sensors"]["status"] == [0, 0, 0] and f["magnets"][0]["position_mm"] == [0.0, 0.0, 40.0]


@pytest.mark.parametrize("origin", ["http://evil.example", "http://127.0.0.1:1", None, "null"])
def test_websocket_from_another_origin_is_refused(server, origin):
    async def go():
        with pytest.raises(aiohttp.WSServerHandshakeError) as e:
            await ws_open(server, origin)
        return e.value.status

    assert run(go()) == 403
    assert server.refused["origin"] == 1 and not server.clients


def test_unknown_host_header_is_refused_and_nothing_is_writable(server):
    async def go():
        async with aiohttp.ClientSession() as s:
            async with s.get(server.url, headers={"Host": f"rebound.example:{server.port}"}) as r:
                host = r.status
            async with s.get(server.url) as r:
                page = (r.status, r.headers["Content-Security-Policy"], await r.text())
            statuses = []
            for method in ("POST", "PUT", "DELETE"):
                async with s.request(method, server.url + "ws", data=b"x") as r:
                    statuses.append(r.status)
            async with s.get(server.url + "static/..%2Fserver.py") as r:
                statuses.append(r.status)
            async with s.get(server.url + "static/three.bundle.js") as r:
                js = (r.status, r.content_type)
            return host, page, statuses, js

    host, page, statuses, js = run(go())
    assert host == 421 and server.refused["host"] == 1
    assert page[0] == 200 and "default-src 'self'" in page[1] and "/static/three.bundle.js" in page[2]
    assert "http" not in page[2].replace("http-equiv", "")  # no absolute URL: nothing from elsewhere
    assert statuses == [405, 405, 405, 404]
    assert js == (200, "text/javascript")


def close_code_after(server, messages) -> int:
    """Connect, send ``messages``, and return the close code the server answers with."""

    async def go():
        s, ws = await ws_open(server, server.url.rstrip("/"))
        try:
            await ws.receive()
            for m in messages:
                await ws.send_str(m)
            while True:
                msg = await ws.receive(timeout=5)
                if msg.type in (aiohttp.WSMsgType.CLOSE, aiohttp.WSMsgType.CLOSED, aiohttp.WSMsgType.CLOSING):
                    return ws.close_code
        finally:
            await s.close()

    return run(go())


def test_a_client_that_keeps_talking_is_cut_off(server):
    assert close_code_after(server, ["hi"] * 10) == 1008  # over max_msgs (5 here)
    assert server.refused["inbound"] == 1


def test_an_oversized_message_closes_the_client(server):
    assert close_code_after(server, ["x" * 5000]) == 1009  # over max_in_bytes (1024): message too big


def test_put_never_waits_for_a_stalled_client(server):
    """A client that connects and never reads: the pipeline's put stays a plain store."""

    async def go():
        s, ws = await ws_open(server, server.url.rstrip("/"), max_msg_size=0)
        t0 = time.perf_counter()
        for k in range(200_000):
            server.tap.put(k)
        dt = time.perf_counter() - t0
        await s.close()
        return dt

    assert run(go()) < 2.0  # 200 000 puts; a blocked put would hang here


def test_bad_rate_and_busy_port_are_clear_errors():
    with pytest.raises(InputError, match="1 to 60 Hz"):
        ViewServer(LatestSlot(), LAYOUT, rate_hz=500)
    a = ViewServer(LatestSlot(), LAYOUT)
    a.start()
    try:
        with pytest.raises(InputError, match="cannot serve the view"):
            ViewServer(LatestSlot(), LAYOUT, port=a.port).start()
    finally:
        a.stop()


def test_start_view_warns_off_loopback_opens_the_browser_and_sets_the_tap(monkeypatch):
    from argparse import Namespace

    import magloc.view.launch as launch

    opened, logs = [], []
    monkeypatch.setattr(launch.webbrowser, "open", opened.append)
    pipe = SimpleNamespace(counts=counts, tap=None)
    args = Namespace(view=True, host="127.0.0.2", http_port=0, view_rate=30.0, open=True)
    srv = launch.start_view(args, pipe, LAYOUT, log=logs.append)
    try:
        assert srv.url.startswith("http://127.0.0.2:") and opened == [srv.url]
        assert pipe.tap is srv.tap
        assert any(m.startswith("warning: serving the view on 127.0.0.2") for m in logs)
        assert any(srv.url in m for m in logs)
    finally:
        srv.stop()
    logs.clear()
    args = Namespace(view=True, host="127.0.0.1", http_port=0, view_rate=30.0, open=False)
    srv = launch.start_view(args, pipe, LAYOUT, log=logs.append)
    srv.stop()
    assert not any("warning" in m for m in logs) and opened == [opened[0]]
    assert launch.start_view(Namespace(view=False), pipe, LAYOUT) is None


def test_a_virtual_boards_truth_is_found_from_its_port(tmp_path):
    from magloc.tables import write_truth
    from magloc.vboard.board import write_fields
    from magloc.view.launch import board_truth

    t = np.arange(5) * 0.01
    write_truth(tmp_path / "truth.csv", t, np.tile([0, 0, 0.04], (5, 1)), np.tile([0, 0, 1.0], (5, 1)))
    write_fields(tmp_path / "fields.mlxf", np.zeros((5, 3, 3), int), 10_000, loop=True)
    tr = board_truth(str(tmp_path / "ttyVB0"))
    assert tr is not None and tr.period == pytest.approx(0.05)
    write_fields(tmp_path / "fields.mlxf", np.zeros((5, 3, 3), int), 10_000, loop=False)
    assert board_truth(str(tmp_path / "ttyVB0")).period is None
    assert board_truth(str(tmp_path / "ttyACM0")) is None  # not a virtual board's port


def test_no_page_no_work(server):
    """Without a page the server builds nothing, however many cycles the pipeline puts."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < 0.3:
        server.tap.put(item(server.tap.latest()[0] + 1))
        time.sleep(0.001)
    assert server.frames_built == 0

    async def go():
        s, ws = await ws_open(server, server.url.rstrip("/"))
        try:
            await ws.receive()  # layout
            return json.loads((await ws.receive(timeout=5)).data)  # the newest frame, at once
        finally:
            await ws.close()
            await s.close()

    assert run(go())["seq"] == server.tap.latest()[0]
    assert server.frames_built >= 1


def test_without_aiohttp_the_view_names_its_extra(monkeypatch):
    from argparse import Namespace

    from magloc.errors import MissingExtraError
    from magloc.view.launch import start_view

    monkeypatch.setitem(__import__("sys").modules, "aiohttp", None)  # as if not installed
    args = Namespace(view=True, host="127.0.0.1", http_port=0, view_rate=30.0, open=False)
    with pytest.raises(MissingExtraError, match=r"magloc\[view\]"):
        start_view(args, SimpleNamespace(counts=counts, tap=None), LAYOUT)
