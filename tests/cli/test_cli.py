"""`magloc solve`, `magloc crlb`, `magloc calibrate` through magloc.cli.main: return codes and output."""

import numpy as np
import pytest

from helpers.loc import random_axes, simulate
from magloc.cli import main
from magloc.layout import dump_layout
from magloc.tables import read_poses, write_samples, write_truth


@pytest.fixture
def files(tmp_path, grid_layout):
    rng = np.random.default_rng(8)
    F = 30
    t = np.arange(F) * 0.01
    pos = np.column_stack([0.02 * np.cos(5 * t), 0.02 * np.sin(5 * t), np.full(F, 0.03)])
    axis = random_axes(rng, F)
    bg = rng.normal(size=(20, 3)) * 10e-6
    lay = tmp_path / "layout.toml"
    dump_layout(grid_layout, lay)
    write_samples(tmp_path / "s.csv", t, simulate(grid_layout, pos, axis, rng) + bg, grid_layout.ids)
    write_samples(
        tmp_path / "bg.csv", t, simulate(grid_layout, pos * 0 + [0, 0, 10.0], axis, rng) + bg, grid_layout.ids
    )
    write_truth(tmp_path / "truth.csv", t, pos, axis)
    return tmp_path, pos


def magloc(d, *words, extra=(), **files) -> int:
    """Exit code of ``magloc WORDS --layout d/layout.toml --KEY d/FILE ... EXTRA``."""
    argv = [*words, "--layout", str(d / "layout.toml")]
    for key, name in files.items():
        argv += [f"--{key}", str(d / name)]
    return main(argv + list(extra))


def test_background_then_solve(files, capsys):
    d, pos = files
    assert magloc(d, "calibrate", "background", samples="bg.csv", out="bg.toml") == 0
    for mode in ("batch", "track"):
        assert magloc(d, "solve", samples="s.csv", background="bg.toml", out="p.csv", extra=["--mode", mode]) == 0
        p = read_poses(d / "p.csv")
        assert p["converged"].all()
        err = np.linalg.norm(np.column_stack([p["x"], p["y"], p["z"]]) - pos * 1e3, axis=1)
        assert err.max() < 5 * p["sigma_pos"].max()
    # stdout when no --out
    capsys.readouterr()
    assert magloc(d, "solve", samples="s.csv", background="bg.toml") == 0
    out = capsys.readouterr().out.splitlines()
    assert out[1].startswith("t,x,y,z,mx,my,mz,sigma_pos,sigma_angle,residual_rms,iterations,converged")
    assert len(out) == 2 + 30


def test_calibrate_writes_cal_and_solve_uses_it(files, capsys):
    d, _ = files
    assert magloc(d, "calibrate", samples="s.csv", truth="truth.csv", out="cal.toml") == 0
    assert "residual RMS 0.2" in capsys.readouterr().err
    assert magloc(d, "solve", samples="s.csv", calibration="cal.toml", out="p.csv") == 0
    assert read_poses(d / "p.csv")["converged"].all()


@pytest.mark.slow
def test_calibrate_refuses_undetermined(files, capsys):
    d, _ = files
    extra = ["--gain", "--positions", "--moment"]
    assert magloc(d, "calibrate", samples="s.csv", truth="truth.csv", out="cal.toml", extra=extra) == 1
    assert capsys.readouterr().err.startswith("magloc: The frames")


def test_crlb(files, capsys):
    d, _ = files
    assert main(["crlb", "--layout", str(d / "layout.toml"), "--at", "0,0,30", "--axis", "0,0,1"]) == 0
    row = capsys.readouterr().out.splitlines()[2].split(",")
    assert float(row[6]) == pytest.approx(0.267, abs=0.002)  # mm, position RMS bound
    assert main(["crlb", "--layout", str(d / "layout.toml"), "--at", "0,0,30", "--at", "0,0,60"]) == 0
    rows = capsys.readouterr().out.splitlines()[2:]
    assert len(rows) == 2 and float(rows[1].split(",")[6]) > float(rows[0].split(",")[6])


def test_bad_inputs_exit_1_with_message(files, capsys):
    d, _ = files
    (d / "bad.csv").write_text("t,s0_bx\n0,1\n")
    assert main(["solve", "--layout", str(d / "layout.toml"), "--samples", str(d / "bad.csv")]) == 1
    assert "missing column(s) s0_by" in capsys.readouterr().err
    assert main(["crlb", "--layout", str(d / "layout.toml"), "--at", "1,2"]) == 1
    assert "--at must be three comma-separated numbers" in capsys.readouterr().err
    assert main(["solve", "--layout", str(d / "nope.toml"), "--samples", str(d / "s.csv")]) == 1
    assert "cannot read layout file" in capsys.readouterr().err
