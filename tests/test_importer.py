"""`magloc import`: a wide recording to samples and truth, with clear errors on a wrong unit or column."""

import numpy as np
import pytest

from magloc.cli import main
from magloc.layout import Layout, dump_layout
from magloc.tables import read_samples, read_truth


@pytest.fixture
def wide(tmp_path):
    lay = Layout.grid(2, 2, 0.030, moment=1e-2, noise=0.1e-6)
    lp = tmp_path / "l.toml"
    dump_layout(lay, lp)
    rng = np.random.default_rng(0)
    rows = ["x0,y0,z0,x1,y1,z1,x2,y2,z2,x3,y3,z3,mag_x0,mag_y0,mag_z0,mag_mx0,mag_my0,mag_mz0"]
    for k in range(5):
        field = rng.normal(size=12) * 20e-6 + 40e-6  # T, about the Earth's field
        pose = ["", "", "", "", "", ""] if k == 0 else [0.01 * k, 0.0, 0.05, 0.0, 0.0, 1.0]  # m
        rows.append(",".join(repr(float(v)) for v in field) + "," + ",".join(str(v) for v in pose))
    src = tmp_path / "wide.csv"
    src.write_text("\n".join(rows) + "\n")
    return lp, src, lay


def test_import_writes_samples_and_truth_in_the_edges_units(wide, tmp_path):
    lp, src, lay = wide
    s, t = tmp_path / "s.csv", tmp_path / "t.csv"
    assert main(["import", str(src), "--layout", str(lp), "--samples", str(s), "--truth", str(t)]) == 0
    smp, tr = read_samples(s, lay), read_truth(t)
    raw = np.loadtxt(src, delimiter=",", skiprows=1, usecols=range(12))
    np.testing.assert_allclose(smp.field.reshape(5, 12), raw, atol=1e-10)  # written in µT to 4 decimals
    assert tr.present.tolist() == [False, True, True, True, True]  # the first row has no magnet
    np.testing.assert_allclose(tr.position[1:, 0], [0.01, 0.02, 0.03, 0.04])
    # an existing output is refused, --force replaces it
    assert main(["import", str(src), "--layout", str(lp), "--samples", str(s), "--truth", str(t)]) == 1
    assert main(["import", str(src), "--layout", str(lp), "--samples", str(s), "--truth", str(t), "--force"]) == 0


def test_a_wrong_unit_or_column_is_named(wide, tmp_path, capsys):
    lp, src, _ = wide
    s = tmp_path / "s.csv"
    argv = ["import", str(src), "--layout", str(lp), "--samples", str(s)]
    assert main([*argv, "--field-unit", "uT"]) == 1  # a file in T read as µT
    assert "Is --field-unit uT right?" in capsys.readouterr().err
    assert main([*argv, "--field-columns", "bx{i},by{i},bz{i}"]) == 1
    assert "no column 'bx0'" in capsys.readouterr().err
    assert not s.exists()
