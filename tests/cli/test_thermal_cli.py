"""`magloc calibrate thermal` and `--thermal` on solve and replay: a warm-up recorded without the magnet gives
each sensor's offset drift; a later warm-up with the magnet is localized better with it removed.

The recordings are synthetic (tests/helpers/warmup.py: the built-in board's frames, TEMP every 10 cycles), with
drift coefficients of the datasheet band's size (up to 2.5 µT/°C: 25 µT over 10 °C against 1.5 µT of noise).
"""

from __future__ import annotations

import numpy as np
import pytest

from helpers import warmup as W
from magloc.cli import main
from magloc.device.flash import DEFAULT_LAYOUT
from magloc.localize.calibration.thermal import load_thermal
from magloc.tables import read_poses, read_samples, write_samples

L = str(DEFAULT_LAYOUT)
SEED = 5
COEF = W.drift_coefficients(SEED)


@pytest.fixture(scope="module")
def warm(tmp_path_factory):
    """A no-magnet warm-up 25 -> 35 °C (1500 cycles) and a second one with the magnet (40 poses, 25.5 -> 34 °C)."""
    d = tmp_path_factory.mktemp("warm")
    temp = W.temperatures(1500, 25.0, 35.0, SEED)
    W.write_recording(d / "warm.mlrec", W.field(1500, temp, COEF, seed=SEED), temp)
    F = 40
    temp = W.temperatures(F, 25.5, 34.0, SEED)
    poses = W.magnet_poses(F, SEED)
    W.write_recording(d / "magnet.mlrec", W.field(F, temp, COEF, seed=SEED + 1, poses=poses), temp, temp_every=3)
    # the same poses and noise without any drift: the accuracy a compensation can reach
    W.write_recording(d / "nodrift.mlrec", W.field(F, temp, 0 * COEF, seed=SEED + 1, poses=poses), temp, temp_every=3)
    return d, poses


def _errors(path, pos):
    p = read_poses(path)
    e = np.linalg.norm(np.column_stack([p["x"], p["y"], p["z"]]) * 1e-3 - pos, axis=1)
    return np.where(p["converged"] > 0, e, np.inf)


def test_calibrate_thermal_then_solve_with_it_localizes_better(warm, capsys):
    d, (pos, _) = warm
    out = d / "thermal.toml"
    assert main(["calibrate", "thermal", "--recording", str(d / "warm.mlrec"), "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert "thermal drift from" in err and "degree 2" in err and str(out) in err
    th = load_thermal(out, W.LAYOUT)
    assert abs(th.t_ref - 25.0) < 0.3 and 34.5 < th.t_max < 35.4
    assert np.abs(th.drift(np.full(W.N, 35.0))).max() > 20e-6  # it holds the drift, not noise
    base = ["solve", "--layout", L, "--recording", str(d / "magnet.mlrec"), "--fit-background", "--no-progress"]
    assert main([*base, "--out", str(d / "plain.csv")]) == 0
    assert main([*base, "--thermal", str(out), "--out", str(d / "comp.csv")]) == 0
    base[4] = str(d / "nodrift.mlrec")
    assert main([*base, "--out", str(d / "nodrift.csv")]) == 0
    plain, comp = _errors(d / "plain.csv", pos), _errors(d / "comp.csv", pos)
    ideal = _errors(d / "nodrift.csv", pos)
    print(
        "median position error, mm: no drift",
        np.median(ideal) * 1e3,
        "compensated",
        np.median(comp) * 1e3,
        "uncompensated",
        np.median(plain) * 1e3,
    )
    # without it the drift (up to 23 µT per chip at 34 °C) moves or refuses most poses; with it, as without drift
    assert np.median(comp) < 1.2 * np.median(ideal)
    assert np.median(comp) < 0.5 * np.median(plain)
    assert np.count_nonzero(np.isfinite(comp)) > np.count_nonzero(np.isfinite(plain))


def test_replay_with_thermal_agrees_with_solve(warm, capsys):
    d, (pos, _) = warm
    out = d / "thermal2.toml"
    assert main(["calibrate", "thermal", "--recording", str(d / "warm.mlrec"), "--out", str(out)]) == 0
    poses = d / "replay.csv"
    rec = str(d / "magnet.mlrec")
    assert main(["replay", rec, "--thermal", str(out), "--fit-background", "--quiet", "--out", str(poses)]) == 0
    err = capsys.readouterr().err
    assert "thermal drift removed" in err and "in 40 cycles" in err
    e = _errors(poses, pos)
    plain = d / "replay_plain.csv"
    assert main(["replay", rec, "--fit-background", "--quiet", "--out", str(plain)]) == 0
    assert np.median(e) < 0.5 * np.median(_errors(plain, pos))


def test_samples_csv_carries_temperatures_and_solve_uses_them(warm, tmp_path, capsys):
    """The s<id>_t columns: empty cells hold the last reading; solve --thermal takes them as a recording's."""
    d, (pos, axis) = warm
    out = tmp_path / "thermal.toml"
    assert main(["calibrate", "thermal", "--recording", str(d / "warm.mlrec"), "--out", str(out)]) == 0
    F = len(pos)
    temp = W.temperatures(F, 25.5, 34.0, SEED)
    held = temp.copy()
    held[1::2] = np.nan  # every other row without a reading: the one before holds
    B = W.field(F, temp, COEF, seed=SEED + 1, poses=(pos, axis))
    write_samples(tmp_path / "s.csv", np.arange(F) * 0.01, B, W.LAYOUT.ids, temperature=held)
    s = read_samples(tmp_path / "s.csv", W.LAYOUT)
    np.testing.assert_allclose(s.temperature[1::2], np.round(temp[0::2], 2))
    base = ["solve", "--layout", L, "--samples", str(tmp_path / "s.csv"), "--fit-background", "--no-progress"]
    ideal = tmp_path / "ideal.csv"
    argv = ["solve", "--layout", L, "--recording", str(d / "nodrift.mlrec"), "--fit-background", "--no-progress"]
    assert main([*argv, "--out", str(ideal)]) == 0
    for mode in ("batch", "track"):  # track streams blocks (--chunk-rows): the held temperature crosses them
        dest = tmp_path / f"{mode}.csv"
        assert main([*base, "--mode", mode, "--chunk-rows", "7", "--thermal", str(out), "--out", str(dest)]) == 0
        plain = tmp_path / f"{mode}_plain.csv"
        assert main([*base, "--mode", mode, "--chunk-rows", "7", "--out", str(plain)]) == 0
        e = np.median(_errors(dest, pos))
        assert e < 1.2 * np.median(_errors(ideal, pos)) and e < 0.5 * np.median(_errors(plain, pos))


def test_refusals_leave_the_old_file(warm, tmp_path, capsys):
    d, _ = warm
    out = tmp_path / "thermal.toml"
    out.write_text("kept\n")
    # a warm-up with the magnet moving over the array: refused, nothing written
    argv = ["calibrate", "thermal", "--recording", str(d / "magnet.mlrec"), "--out", str(out)]
    assert main(argv) == 1
    err = capsys.readouterr().err
    assert err.startswith("magloc: ") and "a thermal fit needs at least" in err
    assert out.read_text() == "kept\n"
    # a recording without TEMP frames
    temp = W.temperatures(200, 25.0, 35.0, SEED)
    W.write_recording(tmp_path / "notemp.mlrec", W.field(200, temp, COEF), temp, temp_every=0)
    assert main(["calibrate", "thermal", "--recording", str(tmp_path / "notemp.mlrec"), "--out", str(out)]) == 1
    assert "no temperatures in it" in capsys.readouterr().err and out.read_text() == "kept\n"
    # solve --thermal on samples without temperatures
    write_samples(tmp_path / "s.csv", np.arange(3) * 0.01, np.zeros((3, W.N, 3)), W.LAYOUT.ids)
    good = tmp_path / "good.toml"
    assert main(["calibrate", "thermal", "--recording", str(d / "warm.mlrec"), "--out", str(good)]) == 0
    poses = tmp_path / "poses.csv"
    poses.write_text("old poses\n")
    argv = ["solve", "--layout", L, "--samples", str(tmp_path / "s.csv"), "--thermal", str(good), "--out", str(poses)]
    assert main(argv) == 1
    assert "no temperatures in it, so --thermal has nothing" in capsys.readouterr().err
    assert poses.read_text() == "old poses\n"


def test_a_moving_magnet_in_a_long_warm_up_is_refused(tmp_path, capsys):
    F = 300
    temp = W.temperatures(F, 25.0, 35.0, SEED)
    B = W.field(F, temp, COEF, seed=SEED, poses=W.magnet_poses(F, SEED))
    W.write_recording(tmp_path / "m.mlrec", B, temp)
    out = tmp_path / "t.toml"
    assert main(["calibrate", "thermal", "--recording", str(tmp_path / "m.mlrec"), "--out", str(out)]) == 1
    err = capsys.readouterr().err
    assert "Was a magnet near the array?" in err and "no file written" in err and not out.exists()


def test_a_bad_thermal_file_is_a_clear_error(warm, tmp_path, capsys):
    d, _ = warm
    bad = tmp_path / "bad.toml"
    bad.write_text('format = "magloc-thermal"\nversion = 1\ndegree = 2\nt_ref = 25.0\nt_min = 25.0\n')
    poses = tmp_path / "poses.csv"
    poses.write_text("old poses\n")
    argv = ["solve", "--layout", L, "--recording", str(d / "magnet.mlrec"), "--thermal", str(bad), "--out", str(poses)]
    assert main(argv) == 1
    err = capsys.readouterr().err
    assert err.startswith("magloc: ") and "t_max must be a finite number" in err and "Traceback" not in err
    assert poses.read_text() == "old poses\n"
    assert main(["replay", str(d / "magnet.mlrec"), "--thermal", str(tmp_path / "none.toml"), "--quiet"]) == 1
    assert "cannot read thermal file" in capsys.readouterr().err


def test_help_states_the_units(capsys):
    with pytest.raises(SystemExit):
        main(["calibrate", "--help"])
    text = capsys.readouterr().out
    assert "thermal" in text and "°C" in text and "µT" in text
    for cmd in (["solve", "--help"], ["run", "--help"], ["replay", "--help"]):
        with pytest.raises(SystemExit):
            main(cmd)
        text = " ".join(capsys.readouterr().out.split())
        assert "--thermal" in text and "°C" in text and "(µT)" in text
