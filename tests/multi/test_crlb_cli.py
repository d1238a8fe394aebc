"""`magloc crlb` for a K-magnet layout: one row per magnet, the joint bound and its inflation."""

import pytest

from magloc.cli import main
from magloc.layout import Layout, MagnetSpec, dump_layout


def test_crlb_joint_rows(tmp_path, capsys):
    lay = Layout.grid(4, 5, 0.03, noise=0.2e-6, magnets=(MagnetSpec(6.5e-3, name="a"), MagnetSpec(6.5e-3, name="b")))
    dump_layout(lay, tmp_path / "l.toml")
    assert main(["crlb", "--layout", str(tmp_path / "l.toml"), "--at", "0,0,40", "--at", "3,0,40"]) == 0
    rows = [r.split(",") for r in capsys.readouterr().out.splitlines() if not r.startswith("#")]
    assert rows[0] == ["magnet", "x", "y", "z", "position_rms", "angle_rms", "inflation"]
    assert [r[0] for r in rows[1:]] == ["a", "b"] and all(float(r[6]) > 4 for r in rows[1:])  # 3 mm: too close
    assert main(["crlb", "--layout", str(tmp_path / "l.toml"), "--at", "0,0,40"]) != 0
    assert "once per magnet of the layout (2)" in capsys.readouterr().err


@pytest.mark.parametrize("extra", [["--fit-moment"]])
def test_crlb_joint_refuses_options_it_does_not_bound(tmp_path, capsys, extra):
    lay = Layout.grid(4, 5, 0.03, magnets=(MagnetSpec(6.5e-3), MagnetSpec(6.5e-3)))
    dump_layout(lay, tmp_path / "l.toml")
    assert main(["crlb", "--layout", str(tmp_path / "l.toml"), "--at", "0,0,40", "--at", "30,0,40", *extra]) != 0
