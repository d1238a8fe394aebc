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


# -- issue 21: each defect's row (benchmarks/faults.py prints them) -----------------------------------


def test_a_reboot_is_counted(outcomes):
    o = _get(outcomes, "killed board")
    assert "restarts 1;" in o.err, o.err


def test_negative_option_values(outcomes):
    o = _get(outcomes, "negative option values")
    assert o.rc == 0 and o.facts["row"] == ["-45.000", "-60.000", "40.000", "-1.00000", "0.00000", "0.00000"], o.err


def test_special_files_are_written_through(outcomes):
    o = _get(outcomes, "special files")
    _clean(o)
    assert o.rc == 0 and o.facts["fifo_kept"] and o.facts["fifo_lines"] >= 20
    assert o.facts["mode"] == 0o644 and o.facts["devnull_rc"] == 0


def test_a_layout_of_other_settings_is_refused_live_and_in_replay(outcomes):
    o = _get(outcomes, "a layout of another OSR")
    assert o.rc == 1 and o.facts["replay_rc"] == 1
    assert o.err.count("ran other settings than") == 2 and "mlx osr: board 0, layout 1" in o.err
    assert o.facts["files"] == ["osr1.toml"]  # no poses file created


def test_another_pitch_is_named(outcomes):
    o = _get(outcomes, "replay with a layout of another pitch")
    assert o.rc == 0 and o.facts["named"]


def test_a_calibration_from_another_setup_is_named(outcomes):
    o = _get(outcomes, "run --calibration from another set-up")
    _clean(o)
    assert o.rc == 0 and o.facts["named"] and "implausible chi²/dof" in o.err


def test_background_with_the_magnet_is_refused(outcomes):
    o = _get(outcomes, "calibrate background of a recording")
    assert o.rc == 1 and "a magnet is in this background recording" in o.err and not o.facts["written"]


def test_a_truth_of_another_clock_is_refused(outcomes):
    o = _get(outcomes, "view REC --truth")
    assert o.rc == 1 and "another time base" in o.err and not o.facts["served"]


def test_the_readme_simulate_solve_names_the_background(outcomes):
    o = _get(outcomes, "simulate with the Earth")
    assert o.facts["named"] and not o.facts["blamed_magnets"] and o.facts["poses_suggested"] == 100


def test_a_board_at_the_repl_is_reset_and_tracked(outcomes):
    o = _get(outcomes, "board left at the REPL")
    _clean(o)
    assert o.rc == 0 and o.facts["named"] and "soft reset" in o.err
    assert o.facts["cycles"] > 50 and o.facts["csv"]["rows"] > 50 and o.facts["csv"]["torn"] == 0


def test_record_onto_a_full_device_ends_with_the_summary(outcomes):
    o = _get(outcomes, "--record /dev/full")
    _clean(o)
    assert o.rc == 1 and o.facts["disk_full"] and o.facts["summary"] and not o.facts["csv_left"]


def test_a_full_disk_does_not_blame_a_slow_reader(outcomes):
    o = _get(outcomes, "full disk")
    if o.rc is None:
        pytest.skip(o.saw)
    assert "read too slowly" not in o.err


def test_view_of_a_recording_ends_on_sigterm_with_its_summary(outcomes):
    o = _get(outcomes, "view REC, then SIGTERM")
    if o.rc is None:
        pytest.skip(o.saw)
    assert o.rc == 0 and o.facts["summary_cycles"] == 413, o.err


def test_duplicate_wiring_is_refused_at_load(outcomes):
    o = _get(outcomes, "a layout with two sensors")
    assert o.rc == 1 and "sensor ids 1 and 5 are both wired to mux 0x70 channel 0 address 0x0d" in o.err
