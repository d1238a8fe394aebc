"""Replay of a stream captured once from the virtual board (tests/data, tools/make_test_streams.py)."""

import json
from pathlib import Path

import numpy as np

from magloc.cli import main
from magloc.layout import load_layout
from magloc.live.pipeline import Localizer, Pipeline
from magloc.live.replay import replay
from magloc.tables import read_truth
from magloc.wire.recording import RecordingWriter

DATA = Path(__file__).resolve().parents[1] / "data"
DT_US = 10_000  # must match tools/make_test_streams.py


class Collect:
    def __init__(self):
        self.rows = []

    def write(self, d):
        self.rows.append(d)


def errors_vs_truth(rows):
    truth = read_truth(DATA / "circle_4x5_truth.csv")
    step = np.array([r["t_us"] for r in rows]) // DT_US
    pos = np.array([[r["x"], r["y"], r["z"]] for r in rows])
    return np.linalg.norm(pos - truth.position[step] * 1e3, axis=1)


def test_replay_of_virtual_board_capture_tracks_the_truth():
    layout = load_layout(DATA / "grid4x5.toml")
    pipe = Pipeline(Localizer(layout))
    sink = Collect()
    n, _ = replay(DATA / "circle_4x5.bin", pipe, [sink])
    c = pipe.counts()
    assert n == c["alignment"]["cycles"] == len(sink.rows) > 400
    assert sum(c["rejections"].values()) == 0 and c["alignment"]["gap_cycles"] == 0
    assert all(r["converged"] for r in sink.rows)
    err = errors_vs_truth(sink.rows)
    # Quantization (0.15/0.24 µT LSB) is the only noise here; the circle is 40 mm up.
    assert err.mean() < 0.4 and err.max() < 1.5, (err.mean(), err.max())
    assert [r["seq"] for r in sink.rows] == list(range(len(sink.rows)))


def test_replay_cli_and_recording_give_the_same_poses(tmp_path, capsys):
    raw = (DATA / "circle_4x5.bin").read_bytes()
    rec = tmp_path / "c.mlrec"
    with RecordingWriter(rec) as w:
        for i in range(0, len(raw), 777):  # chunk boundaries anywhere
            w.write(raw[i : i + 777], t_ns=1_700_000_000_000_000_000 + i * 1000)
    out_a, out_b = tmp_path / "a.jsonl", tmp_path / "b.jsonl"
    layout = str(DATA / "grid4x5.toml")
    assert (
        main(
            [
                "replay",
                str(DATA / "circle_4x5.bin"),
                "--layout",
                layout,
                "--quiet",
                "--format",
                "jsonl",
                "--out",
                str(out_a),
            ]
        )
        == 0
    )
    assert main(["replay", str(rec), "--layout", layout, "--quiet", "--format", "jsonl", "--out", str(out_b)]) == 0
    a = [json.loads(x) for x in out_a.read_text().splitlines()]
    b = [json.loads(x) for x in out_b.read_text().splitlines()]
    assert len(a) == len(b) > 400
    keys = ("seq", "x", "y", "z", "mx", "my", "mz", "sigma_pos", "converged")
    assert [tuple(r[k] for k in keys) for r in a] == [tuple(r[k] for k in keys) for r in b]
    assert "summary:" in capsys.readouterr().err


def test_replay_with_mismatched_layout_is_a_clear_error(tmp_path, capsys):
    lay = (DATA / "grid4x5.toml").read_text().replace("id = 19", "id = 99")
    bad = tmp_path / "bad.toml"
    bad.write_text(lay)
    code = main(
        ["replay", str(DATA / "circle_4x5.bin"), "--layout", str(bad), "--quiet", "--out", str(tmp_path / "p.csv")]
    )
    err = capsys.readouterr().err
    assert code == 1 and "does not match the layout" in err and "[19]" in err and "[99]" in err


def test_replay_of_a_file_without_cycles_is_an_error_and_writes_no_poses(tmp_path, capsys):
    junk = tmp_path / "junk.bin"
    junk.write_bytes(bytes(range(1, 256)) * 12)
    out = tmp_path / "p.csv"
    code = main(["replay", str(junk), "--layout", str(DATA / "grid4x5.toml"), "--quiet", "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 1 and "no aligned cycle" in err and "junk.bin" in err
    assert "{" not in err  # counts in words, not a Python dict
    assert not out.exists() and sorted(p.name for p in tmp_path.iterdir()) == ["junk.bin"]
    # An existing poses file is left as it was (it was emptied before the replay failed).
    out.write_text("keep\n")
    assert main(["replay", str(junk), "--quiet", "--out", str(out)]) == 1
    assert out.read_text() == "keep\n" and sorted(p.name for p in tmp_path.iterdir()) == ["junk.bin", "p.csv"]
