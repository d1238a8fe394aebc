"""The fault scenarios of benchmarks/faults.py end to end, with what each must keep.

Real `magloc run` processes on one virtual board; the benchmark prints the same scenarios as a table.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
import faults  # noqa: E402


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory):
    from magloc.device.firmware import find_tool

    if find_tool("micropython") is None or find_tool("mpy-cross") is None:
        pytest.skip("micropython / mpy-cross not installed")
    rows = faults.all_scenarios(3.0, 12.0)
    print("\n" + faults.table(rows))
    return rows


def _get(outcomes, prefix):
    return next(o for o in outcomes if o.name.startswith(prefix))


def _clean(o):
    assert "Traceback" not in o.err and "Exception in thread" not in o.err, o.err


def _complete(o):
    rec, csv = o.facts["rec"], o.facts["csv"]
    assert rec["exists"] and rec["torn"] == 0 and csv["torn"] == 0
    return rec, csv


@pytest.mark.parametrize("name", ["SIGINT", "SIGTERM", "killed board"])
def test_stops_print_the_summary_and_keep_everything(outcomes, name):
    o = _get(outcomes, name)
    _clean(o)
    assert o.rc == 0 and "summary:" in o.err
    rec, _ = _complete(o)
    assert rec["cycles"] == o.facts["summary_cycles"] > 50


def test_killed_run_leaves_whole_records_and_rows(outcomes):
    o = _get(outcomes, "killed run")
    rec, csv = _complete(o)
    assert rec["cycles"] > 50 and csv["rows"] > 50


def test_full_disk(outcomes):
    o = _get(outcomes, "full disk")
    if o.rc is None:
        pytest.skip(o.saw)
    _clean(o)
    assert o.rc == 1 and "disk full" in o.err and "summary:" in o.err
    _complete(o)


def test_slow_consumer(outcomes):
    o = _get(outcomes, "slow consumer")
    _clean(o)
    assert o.rc == 0 and "summary:" in o.err and "not written:" in o.err
    rec, csv = _complete(o)
    assert rec["cycles"] == o.facts["summary_cycles"]
    assert o.facts["elapsed"] < 12.0 + 10  # --seconds is a wall-clock promise (start-up is on top)
    # Bounded: the queue of rows is full after ~4 s; from 8 s on, memory stays flat (75 KB/s before).
    assert o.facts["rss_kb_s"] < 40


def test_two_readers(outcomes):
    o = _get(outcomes, "two readers")
    _clean(o)
    assert o.rc == 1 and "in use by another program" in o.err
    assert o.facts["first_rc"] == 0 and o.facts["first_lost"] == 0 and not o.facts["second_csv"]


def test_garbage_on_the_port(outcomes):
    o = _get(outcomes, "garbage on")
    _clean(o)
    assert o.rc == 1 and "no HELLO" in o.err and "cobs" in o.err and "{" not in o.err
    assert o.facts["kept_old"]
