"""Every command block of README.md and docs/*.md runs as written, so an example that breaks fails `make test`.

What counts as a command block: a fenced block marked ``sh``. How each is checked:

- **Run**: by ``bash -e`` (``pipefail`` on), with the venv's ``magloc`` first on PATH, in one temporary
  folder per page, the page's blocks in order (a block may use what an earlier one wrote); a non-zero
  exit fails the test. The folder holds what the examples name as the user's own files:

  - ``my.toml``, ``L.toml``: the built-in 4×5 layout (host/src/magloc/data/grid4x5.toml);
    ``other.toml``: the same at a 25 mm pitch; ``two.toml``: the same with the two ``[[magnet]]``
    tables of docs/localization.md's ``toml`` block; ``docs/examples/``: the checkout's;
  - from ``magloc simulate`` on that layout: ``empty.csv`` (no magnet; the Earth's field and 2 µT
    offsets), ``S.csv`` / ``T.csv`` (400 random poses 15–35 mm above the array, the same field and offsets),
    and a tracked set-up (registration 1.5° / 15 mm, tool 6 mm): ``cal.csv`` / ``cal_truth.csv`` and
    ``rec.csv`` / ``rec_truth.csv`` (such random poses), ``test.csv`` (a circle 30 mm up).
- **Not run**, checked against ``--help``: a block with a comment line ``# needs ...`` (``# needs a
  board``; ``# needs the permatracks recording``: something CI does not have). Every ``--option`` of
  each ``magloc`` command in it (``[--opt]`` as well) must be in that command's ``--help``.
- **make**: a block of ``make`` lines only (``make test`` would run this test inside itself): each
  target must be one of the Makefile's.

Marked ``slow``: the blocks take about two minutes here.
"""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
BUILTIN = ROOT / "host" / "src" / "magloc" / "data" / "grid4x5.toml"
NEEDS = re.compile(r"^\s*#\s*needs\b", re.M)
FENCE = re.compile(r"^( *)```sh\n(.*?)^\1```", re.M | re.S)
BIN = Path(sys.executable).parent


def blocks(page: Path) -> list[str]:
    """The ``sh`` blocks of a page, their indentation (inside a list item) removed."""
    out = []
    for m in FENCE.finditer(page.read_text()):
        indent = len(m.group(1))
        out.append("".join(line[indent:] if line[:indent].isspace() else line for line in m.group(2).splitlines(True)))
    return out


def commands(block: str) -> list[list[str]]:
    """The block's command lines as words (continuations joined, comments dropped)."""
    text = block.replace("\\\n", " ")
    out = []
    for line in text.splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        words = shlex.split(line, comments=True)
        if words:
            out.append(words)
    return out


def magloc(*argv, cwd=None) -> subprocess.CompletedProcess:
    return subprocess.run([str(BIN / "magloc"), *map(str, argv)], capture_output=True, text=True, cwd=cwd, timeout=300)


def _help(sub: list[str]) -> str:
    p = magloc(*sub, "--help")
    assert p.returncode == 0, f"magloc {' '.join(sub)} --help: {p.stderr}"
    return p.stdout


def check_against_help(block: str) -> None:
    """A block that is not run: its magloc commands' options against ``--help``, its make targets
    against the Makefile; a shell variable may be set for them."""
    for words in commands(block):
        if words[0] == "make":
            check_targets(words)
            continue
        if re.match(r"^[A-Za-z_]\w*=", words[0]):
            continue
        assert words[0] == "magloc", f"a block marked '# needs ...' holds magloc and make commands only: {words}"
        sub = words[1:3] if words[1] == "study" else words[1:2]
        text = _help(sub)
        for w in words[len(sub) + 1 :]:
            opt = w.strip("[]").split("=", 1)[0]
            if opt.startswith("-") and len(opt) > 1:
                assert re.search(rf"(^|[\s,\[]){re.escape(opt)}([\s,=\]]|$)", text, re.M), (
                    f"`magloc {' '.join(sub)}` has no option {opt} (used in: {' '.join(words)})"
                )


def check_targets(words: list[str]) -> None:
    targets = make_targets()
    for t in words[1:]:
        assert "=" in t or t in targets, f"make {t}: not a target of the Makefile ({' '.join(words)})"


def make_targets() -> set:
    return set(re.findall(r"^([A-Za-z][\w.-]*):", (ROOT / "Makefile").read_text(), re.M))


def _simulate(d: Path, *argv):
    p = magloc("simulate", "--layout", "L.toml", *argv, cwd=d)
    assert p.returncode == 0, p.stderr


@pytest.fixture(scope="module")
def user_files(tmp_path_factory) -> Path:
    """A folder with the files the examples name as the user's (see the module docstring); copied per page."""
    from magloc.layout import dump_layout, load_layout

    d = tmp_path_factory.mktemp("user")
    for name in ("my.toml", "L.toml"):
        shutil.copy(BUILTIN, d / name)
    grid = load_layout(BUILTIN)
    dump_layout(grid.replace(positions=grid.positions * 25 / 30), d / "other.toml")
    magnets = next(
        m.group(1)
        for m in re.finditer(r"^```toml\n(.*?)^```", (ROOT / "docs" / "localization.md").read_text(), re.M | re.S)
        if "[[magnet]]" in m.group(1)
    )
    text = BUILTIN.read_text()
    head, rest = text.split("[magnet]", 1)
    (d / "two.toml").write_text(head + magnets + "\n[array]" + rest.split("[array]", 1)[1])
    shutil.copytree(ROOT / "docs" / "examples", d / "docs" / "examples")
    field = ["--earth", "default", "--offset", "2"]
    _simulate(d, "--path", "static:0,0,2000", "--steps", "200", *field, "--out", "empty.csv")
    poses = ["--path", "random:-45,-60,15:45,60,35", "--axis", "random", "--steps", "400"]
    _simulate(d, *poses, *field, "--out", "S.csv", "--truth", "T.csv")
    tracked = ["--registration", "1.5,15", "--tool-offset", "6"]
    _simulate(d, *poses, *tracked, "--out", "cal.csv", "--truth", "cal_truth.csv")
    _simulate(d, *poses, *tracked, "--seed", "1", "--out", "rec.csv", "--truth", "rec_truth.csv")
    _simulate(d, "--path", "circle:0,0,30:25", "--axis", "tangent", "--steps", "100", *tracked, "--out", "test.csv")
    return d


def _page_id(p: Path) -> str:
    return str(p.relative_to(ROOT))


def test_every_page_is_seen():
    assert any(blocks(p) for p in PAGES)
    names = {_page_id(p) for p in PAGES if blocks(p)}
    assert {"README.md", "docs/simulation.md", "docs/localization.md", "docs/calibration.md"} <= names


@pytest.mark.parametrize("page", [p for p in PAGES if blocks(p)], ids=_page_id)
def test_the_pages_command_blocks_run_as_written(page, user_files, tmp_path):
    work = tmp_path / "work"
    shutil.copytree(user_files, work)
    env = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}", MPLBACKEND="Agg")
    for k, block in enumerate(blocks(page), 1):
        where = f"{_page_id(page)}, block {k}:\n{block}"
        words = commands(block)
        if NEEDS.search(block):
            check_against_help(block)
        elif words and all(w[0] == "make" for w in words):
            for w in words:
                check_targets(w)
        else:
            p = subprocess.run(
                ["bash", "-e", "-o", "pipefail", "-c", block],
                cwd=work,
                env=env,
                capture_output=True,
                text=True,
                timeout=600,
            )
            assert p.returncode == 0, f"{where}\nexit {p.returncode}\n{p.stderr[-3000:]}"
