"""`magloc solve --mode track` reads samples in blocks and streams poses: same poses as the whole file."""

import os

import numpy as np
import pytest

from magloc.cli import main
from magloc.layout import load_layout
from magloc.localize.solving import solve
from magloc.tables import iter_samples, read_samples, write_poses

LAYOUT = os.path.join(os.path.dirname(__file__), "..", "..", "host", "src", "magloc", "data", "grid4x5.toml")


@pytest.fixture(scope="module")
def samples_file(tmp_path_factory):
    d = tmp_path_factory.mktemp("stream")
    args = ["simulate", "--layout", LAYOUT, "--path", "circle:0,0,40:30", "--steps", "45", "--seed", "5"]
    assert main([*args, "--out", str(d / "s.csv"), "--truth", str(d / "t.csv")]) == 0
    return d / "s.csv"


def _solve(samples, out, *extra):
    return main(["solve", "--layout", LAYOUT, "--samples", str(samples), "--mode", "track", "--out", str(out), *extra])


def test_blocks_give_the_whole_file_poses(samples_file, tmp_path):
    layout = load_layout(LAYOUT)
    whole = read_samples(samples_file, layout)
    write_poses(tmp_path / "whole.csv", whole.t, solve(layout, whole.field, valid=whole.valid, mode="track"))
    assert _solve(samples_file, tmp_path / "blocks.csv", "--chunk-rows", "7") == 0  # 45 rows: 7 blocks, last short
    text = (tmp_path / "blocks.csv").read_text()
    assert text == (tmp_path / "whole.csv").read_text()
    assert len(text.splitlines()) == 2 + 45


def test_iter_samples_concatenates_to_read_samples(samples_file, tmp_path):
    layout = load_layout(LAYOUT)
    lines = samples_file.read_text().splitlines()
    cells = lines[5].split(",")
    cells[4] = ""  # a missing value, masked
    lines[5] = ",".join(cells)
    p = tmp_path / "gap.csv"
    p.write_text("\n".join(lines) + "\n")
    whole = read_samples(p, layout, nan_policy="mask")
    blocks = list(iter_samples(p, layout, nan_policy="mask", chunk_rows=10))
    assert [len(b.t) for b in blocks] == [10, 10, 10, 10, 5]
    np.testing.assert_array_equal(np.concatenate([b.t for b in blocks]), whole.t)
    np.testing.assert_array_equal(np.concatenate([b.field for b in blocks]), whole.field)
    np.testing.assert_array_equal(np.concatenate([b.valid for b in blocks]), whole.valid)
    assert not whole.valid.all()


def test_bad_row_late_in_the_file_leaves_the_old_output(samples_file, tmp_path, capsys):
    lines = samples_file.read_text().splitlines()
    bad_line = len(lines) - 3  # 1-based number of the damaged line, in the last block
    cells = lines[bad_line - 1].split(",")
    cells[2] = "abc"
    lines[bad_line - 1] = ",".join(cells)
    p = tmp_path / "bad.csv"
    p.write_text("\n".join(lines) + "\n")
    out = tmp_path / "poses.csv"
    out.write_text("old poses\n")
    assert _solve(p, out, "--chunk-rows", "8") == 1
    err = capsys.readouterr().err
    assert f"line {bad_line}" in err and "not a number" in err
    assert out.read_text() == "old poses\n"
    assert sorted(os.listdir(tmp_path)) == ["bad.csv", "poses.csv"]  # no temporary file left


def test_chunk_rows_must_be_positive(samples_file, tmp_path, capsys):
    with pytest.raises(SystemExit):
        _solve(samples_file, tmp_path / "p.csv", "--chunk-rows", "0")
    assert not (tmp_path / "p.csv").exists()
