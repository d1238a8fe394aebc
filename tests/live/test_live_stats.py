"""The live status line: redrawn in place on a terminal, one line per report otherwise."""

import io
import sys

from magloc.live.loop import LiveStats


class _Terminal(io.StringIO):
    def isatty(self):
        return True


def _counts(cycles=10):
    return {
        "alignment": {"cycles": cycles, "gap_cycles": 1, "device_drops": 0},
        "rejections": {"crc": 2},
        "skipped": 3,
    }


def test_status_line_redraws_in_place_on_the_default_terminal(monkeypatch):
    term = _Terminal()
    monkeypatch.setattr(sys, "stderr", term)
    stats = LiveStats()  # no stream given: stderr, looked up now
    assert stats.tty and stats.interval == 0.5
    stats.maybe_print(_counts(), force=True)
    out = term.getvalue()
    assert out.startswith("\r\x1b[2K") and not out.endswith("\n")
    assert "10 cycles" in out and "1 gap" in out and "2 bad frames" in out and "3 skipped" in out
    stats.end_line()
    assert term.getvalue().endswith("\n")


def test_status_line_is_plain_lines_on_a_pipe():
    pipe = io.StringIO()
    stats = LiveStats(stream=pipe, interval=0.5)
    assert not stats.tty and stats.interval == 2.0
    stats.maybe_print(_counts(), force=True)
    assert pipe.getvalue().endswith("| pose: none yet\n") and "\x1b" not in pipe.getvalue()


def test_quiet_writes_nothing(monkeypatch):
    term = _Terminal()
    monkeypatch.setattr(sys, "stderr", term)
    stats = LiveStats(quiet=True)
    stats.maybe_print(_counts(), force=True)
    stats.end_line()
    assert term.getvalue() == "" and not stats.tty


def test_no_latency_shown_where_none_was_measured_and_why_no_pose():
    """A replay measures no latency: its line shows cycles and the last pose, not `latency nan`."""
    pipe = io.StringIO()
    stats = LiveStats(stream=pipe)
    stats.add({"converged": 0, "status": -4}, float("nan"))
    stats.maybe_print(_counts(), force=True)
    line = pipe.getvalue()
    assert "latency" not in line and "nan" not in line and line.endswith("| pose: none (no magnet)\n")
    stats.add({"converged": 0, "status": -4}, 0.002)
    stats.maybe_print(_counts(), force=True)
    assert "latency p50 2.0 ms" in pipe.getvalue().splitlines()[-1]
