"""The code paths a jig recording takes, on its simulated twin (jigtwin.py): leave-one-file-out `--fit auto`
over files that each hold one kind of pose, frames without the magnet, a board with x and y swapped, and
the acceptance test out of the box."""

from pathlib import Path

import numpy as np
import pytest

from helpers.jigtwin import write_jig_twin  # noqa: E402
from magloc.cli import main
from magloc.evaluate import score_files
from magloc.layout import load_layout
from magloc.tables import read_samples, read_truth, write_samples


@pytest.fixture(scope="module")
def jig(tmp_path_factory):
    return write_jig_twin(tmp_path_factory.mktemp("jig"))


def test_leave_one_file_out_auto_is_never_refused(jig, tmp_path):
    """Each file lacks the other files' orientations, and every pose is at one height: the sets with a
    registration and tool may be undeterminable, but auto has sets without them and folds that each see
    every kind of pose, so no split is refused; held-out poses lie within the twin's limit."""
    layout, samples, truths = jig
    scores = []
    for k in range(4):
        rest = [i for i in range(4) if i != k]
        cal, poses = tmp_path / f"cal{k}.toml", tmp_path / f"poses{k}.csv"
        argv = ["calibrate", "--layout", str(layout), "--samples", *[str(samples[i]) for i in rest]]
        argv += ["--truth", *[str(truths[i]) for i in rest], "--fit", "auto", "--out", str(cal)]
        assert main(argv) == 0
        argv = ["solve", "--layout", str(layout), "--samples", str(samples[k]), "--calibration", str(cal)]
        assert main([*argv, "--out", str(poses), "--no-progress"]) == 0
        scores.append(score_files(poses, truths[k]))
    assert sum(s.frames for s in scores) == 36  # the rows without the magnet are not scored
    assert sum(s.gross for s in scores) == 0 and sum(s.no_pose for s in scores) == 0
    assert np.median([s.median for s in scores]) <= 1.5


def test_frames_without_the_magnet_give_the_background_and_no_pose(jig, tmp_path, capsys):
    layout, samples, truths = jig
    lay = load_layout(layout)
    smp, tr = read_samples(samples[0], lay), read_truth(truths[0])
    assert (~tr.present).tolist() == [True] + [False] * 9
    empty = tmp_path / "empty.csv"
    write_samples(empty, smp.t[:1], smp.field[:1], lay.ids)
    bg = tmp_path / "bg.toml"
    assert main(["calibrate", "background", "--layout", str(layout), "--samples", str(empty), "--out", str(bg)]) == 0
    poses = tmp_path / "poses.csv"
    argv = ["solve", "--layout", str(layout), "--samples", str(samples[0]), "--background", str(bg)]
    assert main([*argv, "--out", str(poses), "--no-progress"]) == 0
    sc = score_files(poses, truths[0])
    # out of the box: the nominal moment 15 % high and the sensors' own errors leave residuals far above
    # the noise, yet every frame with the magnet is a pose (the test allows for the model error)
    assert sc.no_pose == 0 and sc.gross == 0
    assert "without a pose (1 no magnet" in capsys.readouterr().err  # the background row itself


def test_the_swapped_axes_matter(jig, tmp_path):
    """Without `axes = "y,x,z"` the same readings give no plausible pose."""
    layout, samples, truths = jig
    plain = tmp_path / "plain.toml"
    plain.write_text(Path(layout).read_text().replace('axes = "y,x,z"\n', ""))
    poses = tmp_path / "poses.csv"
    argv = ["solve", "--layout", str(plain), "--samples", str(samples[2]), "--fit-background"]
    assert main([*argv, "--out", str(poses), "--no-progress"]) == 0
    sc = score_files(poses, truths[2])
    assert sc.no_pose + sc.gross >= 6


def test_one_file_of_ten_rows_calibrates_without_a_traceback(jig, tmp_path, capsys):
    """One file: 9 frames of one kind of pose and its background row. Its background row, the offsets
    subtracted, is nothing; a fit of it whose moment goes to zero has a non-finite model (status -3
    there), which stopped the whole calibration with a LinAlgError before."""
    layout, samples, truths = jig
    out = tmp_path / "cal.toml"
    argv = ["calibrate", "--layout", str(layout), "--samples", str(samples[0]), "--truth", str(truths[0])]
    code = main([*argv, "--fit", "auto", "--out", str(out)])
    err = capsys.readouterr().err
    assert "Traceback" not in err
    assert code == 0 and out.exists(), err[-2000:]
