"""Two named magnets live (issue 23): `magloc vboard --magnets 2` and `magloc demo --magnets 2` track both
with their identities kept, each within a few mm of its own magnet's simulated truth; the view's frame
names each magnet and pairs it with its own truth."""

from __future__ import annotations

import csv
import re
import subprocess
import sys
import time

import numpy as np
import pytest

from magloc.cli import main
from magloc.device.firmware import find_tool
from magloc.layout import load_layout
from magloc.tables import read_truth_multi


def _need_tools():
    if find_tool("micropython") is None or find_tool("mpy-cross") is None:
        pytest.skip("micropython / mpy-cross not installed")


def test_demo_with_two_magnets_keeps_their_identities(tmp_path):
    _need_tools()
    out = tmp_path / "out"
    p = subprocess.run(
        [sys.executable, "-m", "magloc", "demo", "--magnets", "2", "--seconds", "6", "--out", str(out), "--every", "1"],
        capture_output=True,
        text=True,
        timeout=240,
    )
    text = p.stdout + p.stderr
    assert p.returncode == 0, text
    # one error line per magnet, by name, each small against its own truth and as large as its stated 1σ
    # (datasheet noise: ~1.1 mm for either; a swapped or lost identity would be tens of mm)
    for name in ("m1", "m2"):
        m = re.search(rf"{name}: error against the truth: position mean ([\d.]+) mm, p95 ([\d.]+) mm", text)
        assert m, text
        assert float(m.group(1)) < 2.0 and float(m.group(2)) < 4.0, text
        rms, sigma = map(
            float, re.search(rf"{name}: position RMS error ([\d.]+) mm; .* median ([\d.]+) mm", text).groups()
        )
        assert 0.6 < rms / sigma < 1.6, text
    ids = re.search(r"identities: (\d+) of (\d+) poses nearest their own magnet's truth \((\d+) swapped\)", text)
    assert ids, text
    kept, n, swapped = map(int, ids.groups())
    assert n > 200 and swapped == 0 and kept == n, text
    assert "0 identity swaps corrected" in text, text
    # the poses file: one row per cycle and magnet, the two names in the layout's order
    rows = list(csv.DictReader(r for r in (out / "poses.csv").read_text().splitlines() if not r.startswith("#")))
    assert [r["magnet"] for r in rows[:4]] == ["m1", "m2", "m1", "m2"]


def test_vboard_command_with_two_magnets_then_run(tmp_path, capsys):
    _need_tools()
    d = tmp_path / "vb"
    vb = subprocess.Popen(
        [sys.executable, "-m", "magloc", "vboard", "--magnets", "2", "--dir", str(d), "--seconds", "120"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        port = vb.stdout.readline().strip()
        assert port == str(d / "ttyVB0")
        lay = d / "layout.toml"
        deadline = time.monotonic() + 30
        while not lay.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        layout = load_layout(lay)
        assert layout.magnet_labels == ("m1", "m2")
        out = tmp_path / "p.csv"
        assert main(["run", "--port", port, "--layout", str(lay), "--cycles", "150", "--out", str(out)]) == 0
        err = capsys.readouterr().err
        assert "0 identity swaps corrected" in err, err
    finally:
        vb.terminate()
        _, vb_err = vb.communicate(timeout=20)
    assert f"--layout {lay}" in vb_err  # it says how to track both
    truth = read_truth_multi(d / "truth.csv", ["m1", "m2"])
    t = truth["m1"].t
    rows = list(csv.DictReader(r for r in out.read_text().splitlines() if not r.startswith("#")))
    conv = [r for r in rows if r["converged"] == "1"]
    assert len(conv) >= 0.9 * len(rows) and {r["magnet"] for r in conv} == {"m1", "m2"}
    errs = {"m1": [], "m2": []}
    for r in conv:
        # the truth's step at the cycle's board time (10 ms steps, looping), the magnet's own path
        k = int(int(r["t_us"]) * 1e-6 / (t[1] - t[0])) % len(t)
        own = truth[r["magnet"]].position[k] * 1e3
        other = truth["m2" if r["magnet"] == "m1" else "m1"].position[k] * 1e3
        est = np.array([float(r[c]) for c in "xyz"])
        # within 5 of its stated 1σ of its own magnet (datasheet noise: ~1.1 mm), far from the other (57 mm)
        assert np.linalg.norm(est - own) < 5 * float(r["sigma_pos"]) and np.linalg.norm(est - other) > 30, r
        errs[r["magnet"]].append(np.linalg.norm(est - own))
    # The firmware's moving average lags a moving magnet, and a loaded host slows the board's charged
    # clock (more path per cycle, more lag): 2.05 mm was seen with both cores busy, ~1.1 mm on a quiet one.
    for name, e in errs.items():
        assert np.sqrt(np.mean(np.square(e))) < 3.0, (name, np.sqrt(np.mean(np.square(e))))


def test_vboard_refuses_a_path_count_that_is_not_the_magnets(tmp_path, capsys):
    args = ["vboard", "--magnets", "2", "--path", "static:0,0,30", "--dir", str(tmp_path / "vb"), "--seconds", "1"]
    assert main(args) == 1
    err = capsys.readouterr().err
    assert err.strip().endswith("magloc: Input --path must be given once per magnet (2); instead received 1.")
    assert not (tmp_path / "vb").exists()
