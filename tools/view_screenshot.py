"""Screenshot of the live view for the README: `magloc demo --view` in headless Chromium.

Usage: .venv/bin/python tools/view_screenshot.py [--out docs/figures/view.png] [--after S] [--draw 3d|2d]
Needs /usr/bin/chromium and playwright (both come with `make test`).
"""

import argparse
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from playwright.sync_api import sync_playwright

ROOT = Path(__file__).resolve().parents[1]
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]  # fmt: skip


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "docs" / "figures" / "view.png"))
    ap.add_argument("--after", type=float, default=12.0, help="seconds of tracking before the shot (default 12)")
    ap.add_argument("--sigma", default="10", help="ellipsoid scale shown (1, 10 or 100)")
    ap.add_argument(
        "--draw",
        choices=("3d", "2d"),
        default="3d",
        help="the page's drawing: 3d (WebGL, as with a GPU; the default) or 2d (Canvas 2D, what a machine "
        "without a GPU shows)",
    )
    args = ap.parse_args()
    demo = subprocess.Popen(
        [sys.executable, "-m", "magloc", "demo", "--view", "--seconds", str(args.after + 30)]
        + ["--out", tempfile.mkdtemp()],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        url = None
        for line in demo.stderr:
            m = re.search(r"view: (http://\S+)", line)
            if m:
                url = m.group(1)
                break
        if url is None:
            sys.exit("the demo printed no view URL")
        with sync_playwright() as p:
            ctx = p.chromium.launch_persistent_context(
                tempfile.mkdtemp(), executable_path="/usr/bin/chromium", headless=True, args=ARGS,
                viewport={"width": 1280, "height": 720},
            )  # fmt: skip
            pg = ctx.new_page()
            pg.goto(f"{url}?draw={args.draw}")
            pg.select_option("#sigma-scale", args.sigma)
            time.sleep(args.after)
            pg.screenshot(path=args.out)
            ctx.close()
        print(args.out)
    finally:
        demo.terminate()
        demo.wait(20)


if __name__ == "__main__":
    main()
