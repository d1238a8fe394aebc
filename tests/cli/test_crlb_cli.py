"""`magloc crlb`: one row per magnet for a K-magnet layout (joint bound and inflation), and the bound of
the unknowns `magloc solve` fits (the moment, a background per sensor group) for one magnet and for K."""

import numpy as np
import pytest

from magloc.cli import main
from magloc.layout import Layout, MagnetSpec, dump_layout
from magloc.localize.fit.crlb import crlb, joint_bound, worst_case_crlb


def test_crlb_joint_rows(tmp_path, capsys):
    lay = Layout.grid(4, 5, 0.03, noise=0.2e-6, magnets=(MagnetSpec(6.5e-3, name="a"), MagnetSpec(6.5e-3, name="b")))
    dump_layout(lay, tmp_path / "l.toml")
    assert main(["crlb", "--layout", str(tmp_path / "l.toml"), "--at", "0,0,40", "--at", "3,0,40"]) == 0
    rows = [r.split(",") for r in capsys.readouterr().out.splitlines() if not r.startswith("#")]
    assert rows[0] == ["magnet", "x", "y", "z", "position_rms", "angle_rms", "inflation"]
    assert [r[0] for r in rows[1:]] == ["a", "b"] and all(float(r[6]) > 4 for r in rows[1:])  # 3 mm: too close
    assert main(["crlb", "--layout", str(tmp_path / "l.toml"), "--at", "0,0,40"]) != 0
    assert "once per magnet of the layout (2)" in capsys.readouterr().err


def front_back(moments=(0.01,), nx=4, ny=5):
    """A grid whose front half (y < 0) is one kind of sensor (0.05 µT), the back half another (0.3 µT)."""
    base = Layout.grid(nx, ny, 0.03, magnets=tuple(MagnetSpec(m, name=n) for m, n in zip(moments, "ab")))
    front = base.positions[:, 1] < 0
    return base.replace(groups=tuple("front" if f else "back" for f in front), noise=np.where(front, 0.05e-6, 0.3e-6))


def crlb_cli(capsys, path, *args):
    """Run `magloc crlb` and return its first header line and its data rows as floats (the CSV header dropped)."""
    assert main(["crlb", "--layout", str(path), *args]) == 0
    lines = capsys.readouterr().out.splitlines()
    return lines[0], np.array([[float(v) if v[:1] not in "ab" else np.nan for v in r.split(",")] for r in lines[2:]])


def test_single_magnet_fit_background_bounds_one_background_per_group(tmp_path, capsys):
    lay = front_back()
    dump_layout(lay, tmp_path / "l.toml")
    pos = np.array([[0.01, 0.005, 0.04], [-0.02, 0.03, 0.05]])
    head, rows = crlb_cli(
        capsys, tmp_path / "l.toml", "--at", "10,5,40", "--at=-20,30,50", "--axis", "0,0,1", "--fit-background"
    )
    assert "background fitted: one per sensor group (front, back), 3 unknowns each" in head
    per = crlb(lay, pos, [0, 0, 1], fit_background=True, group_background=True)
    one = crlb(lay, pos, [0, 0, 1], fit_background=True)
    np.testing.assert_allclose(rows[:, 6], per.position_rms * 1e3, atol=1e-5)  # mm, printed to 5 decimals
    np.testing.assert_allclose(rows[:, 7:10], per.position_std * 1e3, atol=1e-5)
    np.testing.assert_allclose(rows[:, 10], np.degrees(per.angle_rms), atol=1e-5)
    assert np.all(rows[:, 6] > 1.005 * one.position_rms * 1e3)  # not the uniform one (1 % and 2 % here)
    # the worst axis too is the per-group fit's
    head, rows = crlb_cli(capsys, tmp_path / "l.toml", "--at", "10,5,40", "--fit-background")
    worst, _, _ = worst_case_crlb(lay, pos[0], fit_background=True, group_background=True)
    assert rows[0, 6] == pytest.approx(float(worst) * 1e3, abs=1e-5)
    # a layout without groups: one uniform background, said so
    plain = lay.replace(groups=None)
    dump_layout(plain, tmp_path / "p.toml")
    head, rows = crlb_cli(capsys, tmp_path / "p.toml", "--at", "10,5,40", "--axis", "0,0,1", "--fit-background")
    assert "background fitted: one uniform field" in head
    assert rows[0, 6] == pytest.approx(
        float(crlb(plain, pos[0], [0, 0, 1], fit_background=True).position_rms) * 1e3, abs=1e-5
    )


@pytest.mark.parametrize("extra", [["--fit-moment"], ["--fit-background"], ["--fit-moment", "--fit-background"]])
def test_joint_bound_of_the_moment_and_per_group_background(tmp_path, capsys, extra):
    lay = front_back((0.01, 0.006))
    dump_layout(lay, tmp_path / "l.toml")
    at = ["--at=-20,-10,40", "--at", "25,15,45", "--axis", "0.3,0,1"]
    pos = np.array([[-0.02, -0.01, 0.04], [0.025, 0.015, 0.045]])
    axis = np.broadcast_to(np.array([0.3, 0, 1]) / np.hypot(0.3, 1), pos.shape)
    _, pose_only = crlb_cli(capsys, tmp_path / "l.toml", *at)
    head, rows = crlb_cli(capsys, tmp_path / "l.toml", *at, *extra)
    kw = {"fit_moment": "--fit-moment" in extra, "fit_background": "--fit-background" in extra}
    assert ("moment fitted" in head) == kw["fit_moment"]
    assert ("one per sensor group (front, back)" in head) == kw["fit_background"]
    pr, ar, inf = joint_bound(lay, pos, axis, group_background=True, **kw)
    np.testing.assert_allclose(rows[:, 4], pr * 1e3, atol=1e-5)
    np.testing.assert_allclose(rows[:, 5], np.degrees(ar), atol=1e-5)
    np.testing.assert_allclose(rows[:, 6], inf, atol=1e-4)
    assert np.all(rows[:, 4] > 1.02 * pose_only[:, 4]) and np.all(rows[:, 5] > pose_only[:, 5])
    if kw["fit_background"]:  # per group, not one uniform background
        uniform, _, _ = joint_bound(lay, pos, axis, **kw)
        assert np.all(rows[:, 4] > 1.02 * uniform * 1e3)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--at", "0,0,40", "--at", "30,0,40", "--fit-moment", "--fit-background"], "the layout gives only 12 sensor"),
        (["--at", "0,0,40", "--fit-background"], "once per magnet of the layout (2)"),
        (["--at", "0,0,40", "--at", "15,15,0"], "--at must not coincide with a sensor"),
        (["--at", "0,0,40", "--at", "30,0,40", "--axis", "0,0,0", "--fit-moment"], "--axis must be a non-zero vector"),
    ],
)
def test_joint_bad_combinations_are_refused_clearly(tmp_path, capsys, args, message):
    # 2×2 sensors in two groups: 12 components, enough for two poses (10), not with moments and
    # per-group backgrounds (2 × 6 + 2 × 3 = 18)
    lay = front_back((0.01, 0.01), nx=2, ny=2)
    dump_layout(lay, tmp_path / "l.toml")
    assert main(["crlb", "--layout", str(tmp_path / "l.toml"), *args]) == 1
    err = capsys.readouterr().err
    assert err.startswith("magloc: ") and message in err and "Traceback" not in err


def test_two_magnets_at_one_point_are_not_determined():
    """Two dipoles at one point add up to one moment vector: the information matrix is singular, and
    the bound says so (infinite), as the single-magnet crlb does, rather than a pseudo-inverse's finite numbers."""
    lay = Layout.grid(4, 5, 0.03, noise=0.2e-6, magnets=(MagnetSpec(6.5e-3), MagnetSpec(6.5e-3)))
    pos = np.array([[0.0, 0.0, 0.04], [0.0, 0.0, 0.04]])
    axis = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])
    pr, ar, _ = joint_bound(lay, pos, axis)
    assert np.isinf(pr).all() and np.isinf(ar).all()
    apart = pos + [[0.0, -0.03, 0.0], [0.0, 0.03, 0.0]]
    pr, ar, _ = joint_bound(lay, apart, axis)
    assert np.isfinite(pr).all() and (pr < 1e-3).all()
