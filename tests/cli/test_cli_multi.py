"""`magloc simulate` with K paths and `magloc solve` on K magnets: long-format files, labels, bad input."""

import numpy as np
import pytest

from magloc.cli import main
from magloc.layout import Layout, MagnetSpec, dump_layout
from magloc.tables import read_poses, read_truth, read_truth_multi

M = 6.5e-3


def _layout(tmp_path, K, name="lay.toml"):
    names = ["thumb", "index", "ring"][:K]
    lay = Layout.grid(4, 5, 0.03, noise=0.2e-6, magnets=tuple(MagnetSpec(M, name=n) for n in names))
    dump_layout(lay, tmp_path / name)
    return tmp_path / name


# with equal moments a cold start labels the magnets by increasing x: these start in label order
PATHS = ["line:-40,-30,30:40,-30,30", "circle:0,25,40:15", "static:35,10,25"]


def _simulate(tmp_path, lay, K, steps=40):
    args = ["simulate", "--layout", str(lay), "--steps", str(steps), "--noise", "0.2", "--filter", "1"]
    for p in PATHS[:K]:
        args += ["--path", p]
    args += ["--out", str(tmp_path / "s.csv"), "--truth", str(tmp_path / "t.csv")]
    assert main(args) == 0


def _errors(poses, truth, labels, truth_labels=None):
    """(F, K) position error in mm of the poses of ``labels`` against the truth of ``truth_labels``."""
    truth_labels = labels if truth_labels is None else truth_labels
    cols = []
    for lab, tl in zip(labels, truth_labels, strict=True):
        est = np.column_stack([poses[c][poses["magnet"] == lab] for c in "xyz"])
        cols.append(np.linalg.norm(est - truth[tl].position * 1e3, axis=1))
    return np.stack(cols, axis=1)


@pytest.mark.parametrize("mode", ["batch", "track", "cv"])
def test_two_magnets_simulate_then_solve(tmp_path, mode, capsys):
    lay = _layout(tmp_path, 2)
    _simulate(tmp_path, lay, 2)
    truth = read_truth_multi(tmp_path / "t.csv", ("thumb", "index"))
    extra = {"batch": [], "track": ["--mode", "track"], "cv": ["--mode", "track", "--motion", "cv"]}[mode]
    assert (
        main(
            ["solve", "--layout", str(lay), "--samples", str(tmp_path / "s.csv"), "--out", str(tmp_path / "p.csv")]
            + extra
        )
        == 0
    )
    poses = read_poses(tmp_path / "p.csv")
    assert list(poses["magnet"][:4]) == ["thumb", "index", "thumb", "index"]
    assert poses["converged"].all() and np.all(poses["inflation"] >= 1)
    err = _errors(poses, truth, ("thumb", "index"))
    if mode == "batch":  # equal moments: each frame's labels go by increasing x, so they may swap
        swapped = _errors(poses, truth, ("thumb", "index"), ("index", "thumb"))
        err = np.where(err.sum(1, keepdims=True) <= swapped.sum(1, keepdims=True), err, swapped)
    # tracking: the first frame's labels go by increasing x (thumb starts at x=-40), then follow the magnets
    assert err.max() < 5.0
    err = capsys.readouterr().err
    if mode != "batch":  # the paths cross in x, not in space: no identity swap
        assert "0 identity swaps corrected" in err and "0 re-acquisitions" in err


def test_three_magnets(tmp_path):
    lay = _layout(tmp_path, 3)
    _simulate(tmp_path, lay, 3, steps=8)
    truth = read_truth_multi(tmp_path / "t.csv", ("thumb", "index", "ring"))
    assert (
        main(
            [
                "solve",
                "--layout",
                str(lay),
                "--samples",
                str(tmp_path / "s.csv"),
                "--out",
                str(tmp_path / "p.csv"),
                "--mode",
                "track",
            ]
        )
        == 0
    )
    poses = read_poses(tmp_path / "p.csv")
    assert _errors(poses, truth, ("thumb", "index", "ring")).max() < 5.0


def test_wrong_k_is_reported(tmp_path, capsys):
    lay2 = _layout(tmp_path, 2)
    _simulate(tmp_path, lay2, 2, steps=5)
    lay1 = _layout(tmp_path, 1, "one.toml")
    assert (
        main(["solve", "--layout", str(lay1), "--samples", str(tmp_path / "s.csv"), "--out", str(tmp_path / "p.csv")])
        == 0
    )
    err = capsys.readouterr().err
    assert (
        "5 of 5 frames without a pose (5 implausible chi²/dof" in err and "number of magnets in the layout (1)" in err
    )
    with pytest.raises(Exception, match="wrong K"):
        read_truth_multi(tmp_path / "t.csv", ("thumb",))
    with pytest.raises(Exception, match="2 magnets"):
        read_truth(tmp_path / "t.csv")


def test_bad_k_options(tmp_path, capsys):
    lay = _layout(tmp_path, 2)
    assert main(["simulate", "--layout", str(lay), "--path", "static:0,0,30", "--out", str(tmp_path / "s.csv")]) != 0
    assert "once per magnet of the layout (2)" in capsys.readouterr().err
    small = Layout.grid(2, 2, 0.03, magnets=tuple(MagnetSpec(M) for _ in range(3)))
    dump_layout(small, tmp_path / "small.toml")
    args = ["simulate", "--layout", str(tmp_path / "small.toml"), "--out", str(tmp_path / "s2.csv")]
    assert main(args + ["--path", "static:0,0,30"] * 3) == 0
    assert main(["solve", "--layout", str(tmp_path / "small.toml"), "--samples", str(tmp_path / "s2.csv")]) != 0
    assert "15 unknowns" in capsys.readouterr().err
    (tmp_path / "k0.toml").write_text(
        (tmp_path / "small.toml").read_text().split("[[magnet]]")[0]
        + "magnet = []\n"
        + "[[sensor]]"
        + (tmp_path / "small.toml").read_text().split("[[sensor]]", 1)[1]
    )
    assert main(["solve", "--layout", str(tmp_path / "k0.toml"), "--samples", str(tmp_path / "s2.csv")]) != 0
    assert "K = 0" in capsys.readouterr().err


def test_too_many_magnets_is_reported(tmp_path, capsys):
    lay1 = _layout(tmp_path, 1, "one.toml")
    _simulate(tmp_path, lay1, 1, steps=5)
    lay2 = _layout(tmp_path, 2)
    assert (
        main(["solve", "--layout", str(lay2), "--samples", str(tmp_path / "s.csv"), "--out", str(tmp_path / "p.csv")])
        == 0
    )
    err = capsys.readouterr().err
    poses = read_poses(tmp_path / "p.csv")
    assert not poses["converged"].any()  # no silent second magnet
    assert "5 of 5 frames without a pose" in err and "number of magnets in the layout (2)" in err
