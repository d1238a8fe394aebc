"""The public permatracks recording (41 real sensors, an optical tracker's truth), through the commands a user
runs (docs/realdata.md): `magloc import`, `calibrate --fit auto` on the even rows, `solve` on the odd rows.

The recording is test data kept outside the repository, in shared/data/permatracks beside the checkout
(or the folder MAGLOC_PERMATRACKS names); where it is absent these tests skip and say so.
"""

import os
from pathlib import Path

import numpy as np
import pytest

from magloc.cli import main
from magloc.evaluate import score_files
from magloc.tables import read_truth, row_mask, write_truth

ROOT = Path(__file__).resolve().parents[2]
DATA = Path(os.environ.get("MAGLOC_PERMATRACKS", ROOT.parent / "shared" / "data" / "permatracks"))
CSV = DATA / "result_6_6_6_3_150_correct_coordinate_system_corrected.csv"
LAYOUT = ROOT / "docs" / "examples" / "permatracks.toml"

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(not CSV.exists(), reason=f"the permatracks recording is not at {CSV} (set MAGLOC_PERMATRACKS)"),
]


@pytest.fixture(scope="module")
def imported(tmp_path_factory):
    d = tmp_path_factory.mktemp("permatracks")
    s, t = d / "samples.csv", d / "truth.csv"
    assert main(["import", str(CSV), "--layout", str(LAYOUT), "--samples", str(s), "--truth", str(t)]) == 0
    return d, s, t


def _auto(d, s, t, name):
    cal, poses = d / f"{name}.toml", d / f"{name}.csv"
    argv = ["calibrate", "--layout", str(LAYOUT), "--samples", str(s), "--truth", str(t), "--fit", "auto"]
    assert main([*argv, "--rows", "even", "--out", str(cal)]) == 0
    argv = ["solve", "--layout", str(LAYOUT), "--samples", str(s), "--calibration", str(cal), "--rows", "odd"]
    assert main([*argv, "--out", str(poses), "--no-progress"]) == 0
    return score_files(poses, t, row_mask("odd", len(read_truth(t).t)))


@pytest.fixture(scope="module")
def auto(imported):
    return _auto(*imported, "auto")


def test_import_reads_every_frame_and_sensor(imported):
    _, s, t = imported
    truth = read_truth(t)
    assert len(truth.t) == 648 and truth.present.all()
    # the tracker's grid: x 2–155 mm, y 10–167 mm, z 55–218 mm
    np.testing.assert_allclose(truth.position.min(axis=0) * 1e3, [1.5, 10.4, 55.3], atol=0.1)
    np.testing.assert_allclose(truth.position.max(axis=0) * 1e3, [155.4, 167.1, 217.8], atol=0.1)
    header = next(line for line in s.read_text().splitlines() if not line.startswith("#"))
    assert header.split(",")[-1] == "s40_bz" and len(header.split(",")) == 1 + 41 * 3


def test_auto_calibration_localizes_held_out_frames_at_the_datas_limit(auto):
    """Issue 20's acceptance split: median ≤ 1.0 mm, p90 ≤ 4 mm, ≤ 5 gross, ≤ 3 frames without a pose,
    and the reported σ honest (RMS error / RMS σ within 0.7–1.5)."""
    assert auto.frames == 324
    assert auto.median <= 1.0
    assert auto.p90 <= 4.0
    assert auto.gross <= 5
    assert auto.no_pose <= 3
    assert 0.7 <= auto.sigma_ratio <= 1.5


def test_the_calibration_does_not_depend_on_the_truths_frame(imported, auto):
    """The truth turned 90° about z and moved 300 mm: the same held-out figures within 5 %."""
    d, s, t = imported
    tr = read_truth(t)
    Rz = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    turned = d / "turned_truth.csv"
    write_truth(turned, tr.t, tr.position @ Rz.T + [0.300, 0.0, 0.0], tr.axis @ Rz.T)
    sc = _auto(d, s, turned, "turned")
    assert sc.median == pytest.approx(auto.median, rel=0.05)
    assert sc.p90 == pytest.approx(auto.p90, rel=0.05)
    assert sc.gross <= 5 and sc.no_pose <= 3


def test_auto_does_better_than_offsets_alone(imported, auto):
    d, s, t = imported
    cal, poses = d / "offsets.toml", d / "offsets.csv"
    base = ["--layout", str(LAYOUT), "--samples", str(s)]
    assert main(["calibrate", *base, "--truth", str(t), "--fit", "offset", "--rows", "even", "--out", str(cal)]) == 0
    assert main(["solve", *base, "--calibration", str(cal), "--rows", "odd", "--out", str(poses), "--no-progress"]) == 0
    offsets = score_files(poses, t, row_mask("odd", 648))
    assert auto.median < 0.2 * offsets.median and auto.gross < offsets.gross


def test_another_runs_truth_is_refused(imported, capsys):
    """The truth of other rows (the poses shifted by 100 frames): `--fit auto` exits non-zero, says why,
    and writes no calibration."""
    d, s, t = imported
    tr = read_truth(t)
    wrong = d / "wrong_truth.csv"
    write_truth(wrong, tr.t, np.roll(tr.position, 100, axis=0), np.roll(tr.axis, 100, axis=0))
    out = d / "wrong.toml"
    argv = ["calibrate", "--layout", str(LAYOUT), "--samples", str(s), "--truth", str(wrong), "--fit", "auto"]
    assert main([*argv, "--rows", "even", "--out", str(out)]) == 1
    assert "No term set localizes the held-out frames" in capsys.readouterr().err
    assert not out.exists()
