"""Recording files (SPEC §8) and the `magloc decode` command."""

import json
import random
from pathlib import Path

import pytest

from magloc.cli import main
from magloc.errors import InputError
from magloc.wire.recording import RecordingWriter, is_recording, iter_chunks, read_header

VECTORS = Path(__file__).resolve().parents[2] / "protocol" / "vectors"


def test_recording_roundtrip_keeps_every_byte(tmp_path):
    data = (VECTORS / "hello_50_data.bin").read_bytes()
    path = tmp_path / "r.mlrec"
    with RecordingWriter(path, port="/dev/ttyACM0", layout="grid.toml") as w:
        for i in range(0, len(data), 333):
            w.write(data[i : i + 333], t_ns=1_000_000_000 + i)
    assert is_recording(path)
    with open(path, "rb") as f:
        assert read_header(f)["port"] == "/dev/ttyACM0"
    chunks = list(iter_chunks(path))
    assert b"".join(c for _, c in chunks) == data
    assert chunks[1][0] == 1_000_000_333


def test_truncated_last_record_is_reported_and_rest_kept(tmp_path):
    path = tmp_path / "r.mlrec"
    with RecordingWriter(path) as w:
        w.write(b"abc", t_ns=1)
        w.write(b"defgh", t_ns=2)
    blob = path.read_bytes()
    path.write_bytes(blob[:-2])
    notes = []
    chunks = list(iter_chunks(path, report=notes.append))
    assert [c for _, c in chunks] == [b"abc"]
    assert "truncated" in notes[0]


def test_raw_capture_is_detected(tmp_path):
    assert not is_recording(VECTORS / "seq_wrap.bin")
    assert [t for t, _ in iter_chunks(VECTORS / "seq_wrap.bin")] == [None]


def run_cli(args, capsys):
    code = main(args)
    out, err = capsys.readouterr()
    return code, out, err


def test_decode_prints_json_lines(capsys):
    code, out, _ = run_cli(["decode", str(VECTORS / "sensor_missing.bin")], capsys)
    lines = [json.loads(x) for x in out.splitlines()]
    doc = json.loads((VECTORS / "sensor_missing.json").read_text())
    assert code == 0 and lines == doc["frames"]


def test_decode_summary_of_recording_matches_raw(tmp_path, capsys):
    data = (VECTORS / "corrupted.bin").read_bytes()
    path = tmp_path / "c.mlrec"
    with RecordingWriter(path) as w:
        for i in range(0, len(data), 100):
            w.write(data[i : i + 100], t_ns=i)
    _, out_raw, _ = run_cli(["decode", "--summary", str(VECTORS / "corrupted.bin")], capsys)
    code, out_rec, err = run_cli(["decode", "--summary", str(path)], capsys)
    raw, rec = json.loads(out_raw), json.loads(out_rec)
    doc = json.loads((VECTORS / "corrupted.json").read_text())
    assert code == 0 and raw["format"] == "raw" and rec["format"] == "recording"
    assert rec["rejections"] == raw["rejections"] == doc["rejections"]
    assert rec["alignment"] == doc["alignment"]
    assert rec["frames"] == {"HELLO": 1, "DATA": 21}
    assert "protocol major version 2" in err


def test_decode_cycles(capsys):
    code, out, _ = run_cli(["decode", "--cycles", str(VECTORS / "seq_wrap.bin")], capsys)
    cycles = [json.loads(x) for x in out.splitlines()]
    assert code == 0 and len(cycles) == 32 and cycles[16]["seq"] == 0


def test_decode_missing_file_is_a_clear_error(tmp_path, capsys):
    code, out, err = run_cli(["decode", str(tmp_path / "nope.bin")], capsys)
    assert code == 1 and out == "" and err.startswith("magloc: cannot open") and "nope.bin" in err


def test_decode_corrupt_recording_header(tmp_path, capsys):
    path = tmp_path / "bad.mlrec"
    path.write_bytes(b"MAGLOCREC\x00\x07\x00\x00\x00")
    code, _, err = run_cli(["decode", str(path)], capsys)
    assert code == 1 and "format version 7" in err
    with pytest.raises(InputError):
        list(iter_chunks(path))


@pytest.mark.parametrize("content", [b"", random.Random(3).randbytes(200_000)])
@pytest.mark.parametrize("summary", [False, True])
def test_decode_of_garbage_or_nothing_says_no_frame(tmp_path, capsys, content, summary):
    f = tmp_path / "g.bin"
    f.write_bytes(content)
    assert main(["decode", str(f), *(["--summary"] if summary else [])]) == 1
    err = capsys.readouterr().err
    assert f"no frame found in {len(content)} bytes" in err and "rejected:" in err and "{" not in err
    if content:
        assert "cobs" in err


@pytest.mark.parametrize("bit", [0, 13, 79])
def test_recording_with_a_flipped_header_bit_is_an_error(tmp_path, capsys, bit):
    path = tmp_path / "r.mlrec"
    with RecordingWriter(path) as w:
        w.write(b"\x00" * 10)
    data = bytearray(path.read_bytes())
    data[bit // 8] ^= 1 << (bit % 8)
    path.write_bytes(bytes(data))
    assert main(["decode", str(path)]) == 1
    assert "damaged recording header" in capsys.readouterr().err
    with pytest.raises(InputError, match="damaged"):
        list(iter_chunks(path))
