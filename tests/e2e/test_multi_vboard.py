"""K = 1, 2, 3 magnets end to end: the virtual board emulates K magnets (summed fields), `magloc run`
tracks them with labels, JSON lines and CSV in long format, checked against the board's truth."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from magloc.cli import main
from magloc.layout import MagnetSpec, dump_layout, load_layout
from magloc.tables import read_truth_multi

# Equal moments: a cold start labels the magnets by increasing x, so these start in label order.
PATHS = ["circle:-20,-30,35:15", "circle:10,30,45:15", "static:40,0,30"]
NAMES = ["thumb", "index", "ring"]


def k_layout(layout_file, tmp_path, K):
    lay = load_layout(layout_file)
    lay = lay.replace(magnets=tuple(MagnetSpec(lay.moment, name=n) for n in NAMES[:K]))
    path = tmp_path / f"k{K}.toml"
    dump_layout(lay, path)
    return path


@pytest.mark.parametrize("K", [1, 2, 3])
def test_k_magnets_on_the_virtual_board(K, make_vboard, layout_file, tmp_path, capsys):
    lay = k_layout(layout_file, tmp_path, K)
    vb = make_vboard(f"vb{K}", lay, PATHS[:K], steps=400, rate_hz=50.0)
    truth = read_truth_multi(vb.truth_path, NAMES[:K])
    assert list(truth) == NAMES[:K]
    out = tmp_path / "poses.jsonl"
    args = ["run", "--port", vb.port, "--layout", str(lay), "--cycles", "120", "--format", "jsonl", "--out", str(out)]
    assert main(args) == 0, capsys.readouterr().err
    err = capsys.readouterr().err
    rows = [json.loads(x) for x in out.read_text().splitlines()]
    assert {r["magnet"] for r in rows} == set(NAMES[:K])
    by_seq = {}
    for r in rows:
        by_seq.setdefault(r["seq"], []).append(r)
    assert all([r["magnet"] for r in rs] == NAMES[:K] for rs in by_seq.values())  # one row per magnet, in order
    ok = [r for r in rows if r["converged"]]
    assert len(ok) >= 0.95 * len(rows)
    for r in ok:
        k = NAMES.index(r["magnet"])
        p, _ = vb.truth_at(r["t_us"])
        assert np.linalg.norm(np.array([r["x"], r["y"], r["z"]]) - p[k] * 1e3) < 3.0, r
    assert "0 identity swaps corrected" in err and "0 re-acquisitions" in err


def test_two_magnets_csv_and_cv_filter(make_vboard, layout_file, tmp_path, capsys):
    lay = k_layout(layout_file, tmp_path, 2)
    vb = make_vboard("vbcv", lay, PATHS[:2], steps=400, rate_hz=50.0)
    out = tmp_path / "poses.csv"
    args = ["run", "--port", vb.port, "--layout", str(lay), "--cycles", "80", "--out", str(out), "--motion", "cv"]
    assert main(args) == 0, capsys.readouterr().err
    rows = list(csv.DictReader(line for line in out.read_text().splitlines() if not line.startswith("#")))
    assert rows[0]["magnet"] == "thumb" and rows[1]["magnet"] == "index" and "inflation" in rows[0]
    conv = [r for r in rows if r["converged"] == "1"]
    assert len(conv) >= 0.9 * len(rows)
    for r in conv:
        p, _ = vb.truth_at(int(r["t_us"]))
        k = NAMES.index(r["magnet"])
        assert np.linalg.norm(np.array([float(r[c]) for c in "xyz"]) - p[k] * 1e3) < 3.0
