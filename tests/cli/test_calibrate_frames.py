"""Too few frames for a calibration (issue 21): refused with a clear message, before any fit.

From 1 frame, `calibrate` fitted 60 offsets to 60 readings exactly and wrote a file with "residual
RMS 0.000 µT"; from 3 frames, `--fit auto` ended with "Only 3 of 3 frames could be localized".
"""

from __future__ import annotations

import pytest

from magloc.cli import main
from magloc.device.flash import DEFAULT_LAYOUT

L = str(DEFAULT_LAYOUT)


def frames(tmp_path, n):
    argv = ["simulate", "--layout", L, "--path", "line:-20,0,30:20,0,30", "--steps", str(n)]
    assert main([*argv, "--out", str(tmp_path / "s.csv"), "--truth", str(tmp_path / "t.csv")]) == 0
    return ["--layout", L, "--samples", str(tmp_path / "s.csv"), "--truth", str(tmp_path / "t.csv")]


def test_one_frame_for_the_offsets_is_refused(tmp_path, capsys):
    out = tmp_path / "cal.toml"
    assert main(["calibrate", *frames(tmp_path, 1), "--out", str(out)]) == 1
    err = capsys.readouterr().err
    assert "1 frame gives 60 equations (readings) for 60 unknowns (offset)" in err and "nothing left to check" in err
    assert "Record more frames" in err and not out.exists()


def test_two_frames_for_the_offsets_are_enough(tmp_path, capsys):
    assert main(["calibrate", *frames(tmp_path, 2), "--out", str(tmp_path / "cal.toml")]) == 0


def test_registration_needs_six_frames_with_the_magnet(tmp_path, capsys):
    argv = ["calibrate", *frames(tmp_path, 4), "--fit", "offset,registration", "--out", str(tmp_path / "c.toml")]
    assert main(argv) == 1
    err = capsys.readouterr().err
    assert "registration needs at least 6 frames with the magnet; the truth has 4" in err
    assert "could be localized" not in err


@pytest.mark.parametrize("n", [3, 8])
def test_auto_with_too_few_frames_is_refused_up_front(tmp_path, capsys, n):
    argv = ["calibrate", *frames(tmp_path, n), "--fit", "auto", "--out", str(tmp_path / "c.toml")]
    assert main(argv) == 1
    err = capsys.readouterr().err
    assert f"--fit auto cross-validates 3 folds: with {n} frames with the magnet" in err
    assert "at least 9" in err and "could be localized" not in err and "cross-validating" not in err
