"""The live view in a real browser: Debian's Chromium, headless, driven by Playwright.

`make test` installs /usr/bin/chromium (apt) and playwright (pip, test extras); no browser is
downloaded. The page's own CSP forbids eval, so the tests read the DOM (text and data attributes)
rather than evaluating scripts in it. Virtual boards as in tests/e2e/conftest.py.
"""

from __future__ import annotations

import http.server
import json
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from magloc.layout import load_layout
from magloc.view.server import ViewServer
from magloc.view.slot import LatestSlot

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
CHROMIUM = "/usr/bin/chromium"
ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


@pytest.fixture
def browser(tmp_path):
    """browser() -> a new page in a fresh headless Chromium profile; its requests in page.requests."""
    if not Path(CHROMIUM).exists():
        pytest.skip("no /usr/bin/chromium (make test installs it with apt-get)")
    sync_playwright = pytest.importorskip("playwright.sync_api").sync_playwright
    with sync_playwright() as p:
        # A fresh --user-data-dir: Playwright passes it for a persistent context.
        ctx = p.chromium.launch_persistent_context(
            str(tmp_path / "chromium-profile"),
            executable_path=CHROMIUM,
            headless=True,
            args=ARGS,
            viewport={"width": 1280, "height": 760},
        )

        def new_page():
            pg = ctx.new_page()
            pg.requests, pg.errors = [], []
            pg.on("request", lambda r: pg.requests.append(r.url))
            pg.on("pageerror", lambda e: pg.errors.append(str(e)))
            return pg

        try:
            yield new_page
        finally:
            ctx.close()


def wait_for(pred, timeout=30.0, what="condition"):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        v = pred()
        if v:
            return v
        time.sleep(0.1)
    raise AssertionError(f"timeout after {timeout} s waiting for {what}")


def attr(pg, sel, name):
    loc = pg.locator(sel)
    return loc.first.get_attribute(name) if loc.count() else None


def frames_shown(pg) -> int:
    return int(attr(pg, "#frames", "data-count") or 0)


def renders(pg) -> int:
    """How often the flat (Canvas 2D) scene has been painted."""
    return int(attr(pg, "#scene canvas", "data-renders") or 0)


class Cli:
    """`python -m magloc ...` in a subprocess; stderr collected by a thread; the view URL parsed."""

    def __init__(self, *args):
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "magloc", *map(str, args)],
            cwd=ROOT,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            text=True,
        )
        self.lines: list[str] = []
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self):
        for line in self.proc.stderr:
            self.lines.append(line)

    def url(self, timeout=30.0) -> str:
        def find():
            for ln in self.lines:
                m = re.search(r"view: (http://\S+)", ln)
                if m:
                    return m.group(1)
            if self.proc.poll() is not None:
                raise AssertionError("magloc exited: " + "".join(self.lines))
            return None

        return wait_for(find, timeout, "the view URL on stderr")

    def stop(self, timeout=20.0) -> int:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
        try:
            return self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait(5)
            raise
        finally:
            self._reader.join(5)
            self.proc.stderr.close()

    @property
    def log(self) -> str:
        return "".join(self.lines)


def read_poses(path: Path) -> dict:
    rows = [json.loads(x) for x in path.read_text().splitlines() if x.strip()]
    return {r["seq"]: r for r in rows}


def test_run_view_on_a_virtual_board_shows_the_live_pose_and_an_unplugged_sensor(
    make_vboard, layout_file, tmp_path, browser
):
    # Sensor 7 is not on the bus (the emulated chip NACKs): the board reports it MISSING every cycle.
    vb = make_vboard("vb", layout_file, "circle:0,0,40:30", realtime=True, world={"absent": [7]})
    poses = tmp_path / "poses.jsonl"
    cli = Cli(
        "run", "--port", vb.port, "--layout", layout_file, "--view", "--quiet", "--seconds", 60,
        "--format", "jsonl", "--out", poses,
    )  # fmt: skip
    try:
        url = cli.url()
        assert url.startswith("http://127.0.0.1:")
        pg = browser()
        pg.goto(url)
        wait_for(lambda: frames_shown(pg) > 30, 30, "live frames on the page")
        n1, r1 = frames_shown(pg), renders(pg)
        time.sleep(2.0)
        n2, r2 = frames_shown(pg), renders(pg)
        assert n2 > n1 + 10  # still updating: live
        # Painted flat at most 15 times a second however many frames come (30 a second, the display rate).
        assert attr(pg, "#scene", "data-paint-hz") == "15"
        assert 10 <= r2 - r1 <= 32 and r2 - r1 < n2 - n1, (r2 - r1, n2 - n1)
        assert attr(pg, "body", "data-state") == "live"
        # No GPU here (Chromium's WebGL is SwiftShader, software): the scene is painted with Canvas 2D.
        assert attr(pg, "body", "data-draw") == "2d"
        assert "WebGL runs in software here" in attr(pg, "#help", "title")
        lock = json.loads((ROOT / "host" / "web" / "package-lock.json").read_text())
        assert attr(pg, "#help", "data-three") == lock["packages"]["node_modules/three"]["version"].split(".")[1]
        # The unplugged sensor shows as missing; every other one is fine.
        wait_for(lambda: attr(pg, '.sensor[data-sensor="7"]', "data-flags") == "missing", 10, "sensor 7 missing")
        flags = {
            int(el.get_attribute("data-sensor")): el.get_attribute("data-flags") for el in pg.locator(".sensor").all()
        }
        assert len(flags) == 20 and all(f == "" for sid, f in flags.items() if sid != 7), flags
        assert "1 missing" in pg.locator("#sensor-summary").inner_text()
        assert "19 / 20" in pg.locator("#status").inner_text()
        # The virtual board's own truth came along: truth beside the estimate and the error plot.
        wait_for(lambda: int(attr(pg, "#errplot", "data-points") or 0) > 10, 10, "the error plot")
        assert "truth (" in pg.locator("#pose-m1").inner_text()
        # Pause: the page stops changing while frames keep arriving; resume: it goes on.
        pg.click("#pause")
        held = frames_shown(pg)
        # The frame the view stops at may still be waiting for its paint (at most 1/15 s away): let it land.
        time.sleep(0.3)
        painted = renders(pg)
        time.sleep(1.0)
        assert frames_shown(pg) == held and attr(pg, "body", "data-state") == "paused"
        assert renders(pg) == painted  # nothing changes, nothing is painted
        assert int(attr(pg, "#pause", "data-held")) > 5  # ... they arrive, held back
        assert pg.locator("#pause").inner_text().startswith("Resume")
        pg.click("#pause")
        wait_for(lambda: frames_shown(pg) > held + 5, 10, "frames after resume")
        assert renders(pg) > painted
        shot = tmp_path / "view.png"
        pg.screenshot(path=str(shot))
        # The pose the page shows is the pipeline's pose of the same cycle (its --out file).
        pose = json.loads(attr(pg, "#pose-m1", "data-pose"))  # one attribute: one frame's values
        seq, shown = pose["seq"], [pose[k] for k in "xyz"]
        newest = max(read_poses(poses))  # what the pipeline has written by now
        requests = list(pg.requests)
        errors = list(pg.errors)
    finally:
        code = cli.stop()
    assert code == 0, cli.log
    solved = read_poses(poses)
    _check_same_pose(shown, solved[seq])
    assert newest - seq < 300, (newest, seq)  # the page is at most a moment (~2 s of cycles) behind
    assert not errors, errors
    # Nothing was loaded from anywhere but this server.
    assert requests and all(u.startswith((url, url.replace("http", "ws"))) for u in requests), requests
    # The screenshot shows a painted scene, not a blank canvas.
    _check_scene(shot, flat=True)


def _check_scene(shot, flat):
    """A drawn scene, not a blank canvas: many colours and the magnet's red; painted flat, also the
    board's plate and the sensor chips in their exact colours (WebGL shades them with its lights)."""
    import matplotlib.image as mpimg

    px = (mpimg.imread(str(shot))[:, :900, :3] * 255).astype(np.uint8).reshape(-1, 3)
    assert len(np.unique(px, axis=0)) > 200

    def share(rgb, tol):
        return np.mean(np.abs(px.astype(int) - rgb).max(axis=1) <= tol)

    r, g, b = px.astype(int).T
    # the magnet's north half and its trail (MAGNET_COLOURS[0], lit or flat): red pixels
    assert np.count_nonzero((r > 110) & (r - g > 60) & (r - b > 60)) > 50
    if flat:
        assert share((29, 77, 54), 12) > 0.05  # the board (flat.js plate colour)
        assert share((76, 195, 138), 25) > 1e-4  # chips with status ok (STATUS_COLOURS.ok)


def _check_same_pose(shown, row):
    assert max(abs(shown[i] - row[k]) for i, k in enumerate("xyz")) < 1e-3, (shown, row)


@pytest.mark.parametrize(("command", "draw"), [(("replay", "--view"), ""), (("view",), "?draw=3d")])
def test_replay_with_truth_draws_the_error_plot(tmp_path, browser, command, draw):
    """Also: the page drawn in 3D when asked (?draw=3d: WebGL, in software here), else flat."""
    poses = tmp_path / "poses.jsonl"
    cli = Cli(
        command[0], DATA / "circle_4x5.bin", "--layout", DATA / "grid4x5.toml", *command[1:], "--quiet",
        "--truth", DATA / "circle_4x5_truth.csv", "--format", "jsonl", "--out", poses,
    )  # fmt: skip
    try:
        url = cli.url()
        pg = browser()
        pg.goto(url + draw)  # the replay starts when the page connects, in real time (~3 s of cycles)
        wait_for(lambda: "source ended" in cli.log, 30, "the end of the replay")
        drawn, why = attr(pg, "body", "data-draw"), attr(pg, "#help", "title")
        points = int(attr(pg, "#errplot", "data-points") or 0)
        assert pg.locator("#err-section").is_visible()
        text = pg.locator("#pose-m1").inner_text()
        shot = tmp_path / "replay.png"
        pg.screenshot(path=str(shot))
        errors = list(pg.errors)
    finally:
        code = cli.stop()
    assert code == 0, cli.log
    assert not errors, errors
    n = len(read_poses(poses))
    # The page saw the replay go by at the display rate (30 Hz over ~3 s), not just its last frame.
    assert n > 400 and 40 <= points <= n, (points, n)
    err = [float(x) for x in re.findall(r"error ([\d.]+) mm", text)]
    assert len(err) == 1 and err[0] < 1.5, text  # quantization-only recording: sub-mm errors
    if draw and "no WebGL in this browser" in why:
        pytest.skip(f"this Chromium has no WebGL at all, not even in software ({why})")
    assert drawn == ("3d" if draw else "2d"), why
    _check_scene(shot, flat=not draw)


def test_a_page_from_another_origin_cannot_open_the_websocket(browser):
    layout = load_layout(DATA / "grid4x5.toml")
    srv = ViewServer(LatestSlot(), layout)
    url = srv.start()
    try:
        ws_url = url.replace("http://", "ws://") + "ws"
        probe = (
            "<!doctype html><p id=r>pending</p><script>"
            f"const w = new WebSocket('{ws_url}');"
            "w.onopen = () => { document.getElementById('r').textContent = 'open'; };"
            "w.onerror = () => { document.getElementById('r').textContent = 'refused'; };"
            "</script>"
        )
        # Another site on this machine (another port is another origin): a plain HTTP server with the probe.
        # (A public origin would be stopped by Chromium's own local-network rules before reaching the server.)
        other = http.server.ThreadingHTTPServer(("127.0.0.1", 0), _probe_handler(probe))
        threading.Thread(target=other.serve_forever, daemon=True).start()
        pg = browser()
        try:
            pg.goto(f"http://127.0.0.1:{other.server_address[1]}/")
            wait_for(lambda: pg.locator("#r").inner_text() != "pending", 15, "the WebSocket outcome")
        finally:
            other.shutdown()
            other.server_close()
        assert pg.locator("#r").inner_text() == "refused"
        assert srv.refused["origin"] == 1 and not srv.clients
        # The same page served from the view's own origin connects (so the refusal is the Origin check).
        same = browser()
        same.goto(url)
        wait_for(lambda: attr(same, "body", "data-state") == "live", 15, "the same-origin page to connect")
        assert srv.refused["origin"] == 1
    finally:
        srv.stop()


def _probe_handler(body: str):
    class Handler(http.server.BaseHTTPRequestHandler):
        def do_GET(self):
            data = body.encode()
            self.send_response(200)
            self.send_header("Content-Type", "text/html")
            self.send_header("Content-Length", str(len(data)))
            self.end_headers()
            self.wfile.write(data)

        def log_message(self, *a):
            pass

    return Handler


def test_demo_with_two_magnets_shows_both_by_name_each_beside_its_own_truth(browser):
    cli = Cli("demo", "--magnets", "2", "--view", "--seconds", 60, "--every", 100)
    try:
        url = cli.url(60)
        pg = browser()
        pg.goto(url)
        wait_for(lambda: frames_shown(pg) > 30, 40, "live frames on the page")
        shown = {}
        for name in ("m1", "m2"):
            wait_for(lambda n=name: "truth (" in pg.locator(f"#pose-{n}").inner_text(), 10, f"{name} and its truth")
            text = pg.locator(f"#pose-{name}").inner_text()
            err = [float(x) for x in re.findall(r"error ([\d.]+) mm", text)]
            # its own truth (1σ ~1.1 mm at the datasheet noise); the other magnet is 57 mm away
            assert len(err) == 1 and err[0] < 6.0, text
            shown[name] = json.loads(attr(pg, f"#pose-{name}", "data-pose"))
        errors = list(pg.errors)
    finally:
        cli.stop()
    assert not errors, errors
    a, b = (np.array([shown[n][k] for k in "xyz"]) for n in ("m1", "m2"))
    assert a[0] < 0 < b[0] and np.linalg.norm(a - b) > 30, shown  # two magnets, apart, each where its path is
