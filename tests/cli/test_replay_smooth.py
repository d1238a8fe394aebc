"""`magloc replay --smooth` (issue 23): the filter's recorded states smoothed after the replay.

On a recording of a smooth path (tests/helpers/stream.py: the protocol's bytes, no virtual board) the
smoothed poses are clearly closer to the truth than the filtered ones, one magnet and two, with the
same rows and columns; --smooth implies --motion cv and refuses what cannot work with it.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest

from helpers.loc import registered_tool_calibration
from helpers.stream import write_recording
from magloc.cli import main
from magloc.device.flash import DEFAULT_LAYOUT
from magloc.layout import load_layout
from magloc.tables import read_table

LAYOUT = load_layout(DEFAULT_LAYOUT)
F = 400  # 2.8 s at 140.8 Hz


def smooth_path(t, centre, radius, phase=0.0):
    """A circle of ``radius`` (m) in x-y about ``centre`` at 0.25 Hz with a slow bob in z, the axis
    turning with it (F, 3) each."""
    w = 2 * np.pi * 0.25 * t + phase
    pos = np.column_stack(
        [centre[0] + radius * np.cos(w), centre[1] + radius * np.sin(w), centre[2] + 0.004 * np.sin(0.5 * w)]
    )
    ax = np.column_stack([-np.sin(w), np.cos(w), 0.3 * np.ones_like(w)])
    return pos, ax / np.linalg.norm(ax, axis=1, keepdims=True)


def table(path):
    header, rows = read_table(path)
    return header, [r[1] if isinstance(r, tuple) else r for r in rows]


def rms_error(path, truth_pos, labels):
    """RMS position error (mm) of the poses file against ``truth_pos`` (F, K, 3) m, rows by seq and magnet
    (equal moments: which label is which magnet is the cold start's convention, so the labels' order
    that fits the whole run best); and the RMS of the reported sigma_pos (mm)."""
    header, rows = table(path)
    col = {c: header.index(c) for c in ("seq", "x", "y", "z", "sigma_pos", "converged")}
    assert all(r[col["converged"]] == "1" for r in rows)
    seq = np.array([int(r[col["seq"]]) for r in rows])
    # one magnet frame by frame: the single-magnet columns, without `magnet`
    k = np.array([labels.index(r[header.index("magnet")]) if "magnet" in header else 0 for r in rows])
    p = np.array([[float(r[col[c]]) for c in "xyz"] for r in rows])
    sig = np.array([float(r[col["sigma_pos"]]) for r in rows])
    best = min(
        np.sqrt(np.mean(np.sum((p - truth_pos[seq, np.array(perm)[k]] * 1e3) ** 2, axis=1)))
        for perm in itertools.permutations(range(len(labels)))
    )
    return float(best), float(np.sqrt(np.mean(sig**2)))


def replay(rec, out, *extra, layout=None):
    argv = ["replay", str(rec), "--quiet", "--out", str(out), *extra]
    return main(argv + ([] if layout is None else ["--layout", str(layout)]))


def two_magnet_layout(tmp_path):
    text = Path(DEFAULT_LAYOUT).read_text()
    one = "[magnet]\nremanence = 1.3   # T (N42-ish NdFeB)\ndiameter = 2.0    # mm\nlength = 2.0      # mm\n"
    assert one in text
    two = "".join(f'[[magnet]]\nname = "{n}"\nremanence = 1.3\ndiameter = 2.0\nlength = 2.0\n\n' for n in ("a", "b"))
    p = tmp_path / "two.toml"
    p.write_text(text.replace(one, two))
    return p


@pytest.mark.parametrize("K", [1, 2])
def test_smoothing_a_recording_beats_the_filter(tmp_path, capsys, K):
    """K = 1 as a user runs it (the process noise estimated from the recording); K = 2 with the filter's
    defaults given (the estimate's 20-odd filter runs of two magnets would make the test slow)."""
    rng = np.random.default_rng(23 + K)
    t = np.arange(F) * 7100e-6
    if K == 1:
        lay_path, labels, noise = None, ["0"], []
        paths = [smooth_path(t, (0.0, 0.0, 0.035), 0.020)]
    else:
        lay_path, labels, noise = (
            two_magnet_layout(tmp_path),
            ["a", "b"],
            ["--accel-noise", "0.5", "--angular-noise", "20"],
        )
        paths = [smooth_path(t, (0.0, -0.030, 0.030), 0.012), smooth_path(t, (0.0, 0.030, 0.035), 0.012, np.pi)]
    layout = LAYOUT if lay_path is None else load_layout(lay_path)
    pos = np.stack([p[0] for p in paths], 1)
    ax = np.stack([p[1] for p in paths], 1)
    rec = tmp_path / "r.mlrec"
    write_recording(rec, layout, pos, ax, rng, layout_name=None if lay_path is None else str(lay_path))
    outs = {name: tmp_path / f"{name}.csv" for name in ("frames", "filtered", "smoothed")}
    assert replay(rec, outs["frames"], layout=lay_path) == 0
    assert replay(rec, outs["filtered"], "--motion", "cv", *noise, layout=lay_path) == 0
    capsys.readouterr()
    assert replay(rec, outs["smoothed"], "--smooth", *noise, layout=lay_path) == 0  # --motion cv implied
    err = capsys.readouterr().err
    assert ("process noise estimated from 400 frames" in err) == (K == 1), err
    hf, rf = table(outs["filtered"])
    hs, rs = table(outs["smoothed"])
    assert hs == hf and len(rs) == len(rf) == F * K
    keep = [hf.index(c) for c in ("seq", "t", "magnet", "status", "t_us", "n_valid")]
    assert [[r[i] for i in keep] for r in rs] == [[r[i] for i in keep] for r in rf]
    e = {name: rms_error(path, pos, labels) for name, path in outs.items()}
    print(K, {name: f"RMS error {v[0]:.3f} mm, sigma {v[1]:.3f} mm" for name, v in e.items()})
    assert e["smoothed"][0] < 0.7 * e["filtered"][0] < 0.7 * e["frames"][0], e
    # the smoother's sigma is its own (smaller) and about as honest as the filter's
    assert e["smoothed"][1] < e["filtered"][1]
    assert 0.6 < e["smoothed"][0] / e["smoothed"][1] < 1.6, e


def test_bad_combinations_are_refused(tmp_path, capsys):
    rng = np.random.default_rng(5)
    t = np.arange(40) * 7100e-6
    p, a = smooth_path(t, (0.0, 0.0, 0.035), 0.02)
    rec = tmp_path / "r.mlrec"
    write_recording(rec, LAYOUT, p[:, None], a[:, None], rng)
    out = tmp_path / "p.csv"
    assert replay(rec, out, "--smooth", "--motion", "none") == 1
    err = capsys.readouterr().err
    assert "magloc: Input --smooth" in err and "--motion cv" in err and "--motion none" in err, err
    assert replay(rec, out, "--smooth", "--view") == 1
    err = capsys.readouterr().err
    assert "magloc: Input --smooth" in err and "--view" in err, err
    assert not out.exists()
    # without --smooth nothing changes: --motion stays none (frame by frame, no filter restarts line)
    assert replay(rec, out) == 0
    assert "tracking:" not in capsys.readouterr().err


def test_smoothed_poses_are_reported_in_the_calibrations_frame(tmp_path):
    """The smoother runs in the array frame; its poses go out through the same transform as the filter's:
    with a registration and a tool, the reference-frame poses are that transform of the array-frame ones."""
    from magloc.tables import read_poses

    data = Path(__file__).resolve().parents[1] / "data"
    frame = registered_tool_calibration(tmp_path / "cal.toml", load_layout(data / "grid4x5.toml")).frame
    rec = data / "circle_4x5.bin"
    opts = ["--smooth", "--accel-noise", "0.01", "--angular-noise", "1", "--layout", str(data / "grid4x5.toml")]
    assert replay(rec, tmp_path / "raw.csv", *opts, "--frame", "array", "--point", "magnet") == 0
    assert replay(rec, tmp_path / "ref.csv", *opts, "--calibration", str(tmp_path / "cal.toml")) == 0
    assert replay(rec, tmp_path / "filtered.csv", *opts[1:], "--motion", "cv", "--frame", "array") == 0
    raw, ref, filt = (read_poses(tmp_path / f"{n}.csv") for n in ("raw", "ref", "filtered"))
    p = np.column_stack([raw["x"], raw["y"], raw["z"]]) * 1e-3
    a = np.column_stack([raw["mx"], raw["my"], raw["mz"]])
    q, b = frame.to_reference(p, a)
    np.testing.assert_allclose(np.column_stack([ref["x"], ref["y"], ref["z"]]) * 1e-3, q, atol=2e-8)
    np.testing.assert_allclose(np.column_stack([ref["mx"], ref["my"], ref["mz"]]), b, atol=2e-7)
    # and they are the smoother's, not the filter's (which differ by a fair part of the filter's sigma)
    moved = np.sqrt((raw["x"] - filt["x"]) ** 2 + (raw["y"] - filt["y"]) ** 2 + (raw["z"] - filt["z"]) ** 2)
    assert np.median(moved) > 0.2 * np.median(filt["sigma_pos"]), (np.median(moved), np.median(filt["sigma_pos"]))
