"""The committed three.js bundle is the one package-lock.json pins (rebuild: `make view-bundle`), and the
page needs nothing outside the package."""

from __future__ import annotations

import json
import re
from importlib import resources
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
WEB = ROOT / "host" / "web"
STATIC = resources.files("magloc.view") / "static"


def locked(name: str) -> str:
    lock = json.loads((WEB / "package-lock.json").read_text())
    return lock["packages"][f"node_modules/{name}"]["version"]


def test_bundle_banner_matches_the_lockfile():
    first = (STATIC / "three.bundle.js").read_text(encoding="utf-8").splitlines()[0]
    m = re.fullmatch(r"/\* magloc view bundle: three@(\S+) esbuild@(\S+) \*/", first)
    assert m, first
    assert m.groups() == (locked("three"), locked("esbuild"))
    pkg = json.loads((WEB / "package.json").read_text())
    assert pkg["devDependencies"] == {"three": locked("three"), "esbuild": locked("esbuild")}  # exact pins


def test_the_bundle_carries_the_locked_three_revision():
    js = (STATIC / "three.bundle.js").read_text(encoding="utf-8")
    rev = locked("three").split(".")[1]  # three 0.187.0 is REVISION "187"
    assert f'="{rev}"' in js
    assert len(js) > 300_000  # the whole library, not a stub


def test_the_page_references_only_its_own_files():
    html = (STATIC / "index.html").read_text(encoding="utf-8")
    refs = [r for r in re.findall(r'(?:src|href)="([^"]+)"', html) if r != "data:,"]  # data:, = no favicon
    assert refs and all(r.startswith("/static/") for r in refs), refs
    for r in refs:
        assert (STATIC / r.removeprefix("/static/")).is_file(), r
    for name in ("view.js", "view.css", "index.html"):
        text = (STATIC / name).read_text(encoding="utf-8")
        assert not re.search(r"https?://(?!\$\{)", text.replace("ws://${location.host}", "")), name
