"""Cycle timing (magloc.device.timing) and the settings study (magloc study settings)."""

import numpy as np
import pytest

from magloc.cli import main
from magloc.device.flash import resolve_layout
from magloc.device.timing import conversion_us, cycle_us
from magloc.studies.settings import pareto, recommend, settings_table


def test_cycle_is_bus_bound_at_short_conversions_and_conversion_bound_at_long():
    clock = 2.5  # µs at 400 kHz
    bus = (2 * 5 * 20 + 20 * (39 + 93)) * clock  # the topology minimum of benchmarks/firmware.py: 7100 µs
    assert cycle_us(20, 5, 0, 2) == pytest.approx(bus)
    assert conversion_us(3, 7) == pytest.approx(508 + 3 * 64 * 130 * 8)
    long = (20 + 39) * clock + 1.10 * conversion_us(3, 7) - 19 * clock + (5 * 20 + 20 * 93) * clock
    assert cycle_us(20, 5, 3, 7) == pytest.approx(long)
    assert cycle_us(20, 5, 3, 7, margin=1.0) < long
    t = [cycle_us(20, 5, 0, d) for d in range(2, 8)]
    assert np.all(np.diff(t) >= 0)


def test_settings_table_rows_rates_noise_and_bound():
    lay = resolve_layout(None)
    rows = settings_table(lay, [0, 0, 0.04], windows=(1, 4), n_axes=16)
    assert len(rows) == 29 * 2  # 32 OSR/DIG_FILT pairs less the 3 the chip refuses
    by = {(r.osr, r.dig_filt, r.window): r for r in rows}
    one, four = by[(0, 7, 1)], by[(0, 7, 4)]
    assert one.cycle_hz == four.cycle_hz and four.independent_hz == pytest.approx(one.cycle_hz / 4)
    assert (one.noise_xy_ut, one.noise_z_ut) == pytest.approx((0.60, 0.90), rel=0.01)
    assert four.crb_mm / one.crb_mm == pytest.approx(0.5, rel=0.02)  # the bound scales with the noise
    front = pareto(rows)
    assert np.all(np.diff([r.independent_hz for r in front]) <= 0) and np.all(np.diff([r.crb_mm for r in front]) < 0)
    for hz, r in recommend(rows, (100, 10)):
        assert r.independent_hz >= hz
        assert r.crb_mm == min(x.crb_mm for x in rows if x.independent_hz >= hz)


def test_study_settings_cli(tmp_path, capsys):
    out = tmp_path / "s.md"
    assert main(["study", "settings", "--windows", "1,4", "--out", str(out)]) == 0
    text = out.read_text(encoding="utf-8")
    assert "| 0 | 2 | 4 | 140.8 | 35.2 | 1.50 / 2.30 |" in text and "(the layout's setting)" in text
    assert "Choose by the independent rate you need" in text
    assert main(["study", "settings", "--windows", "0,4"]) != 0
    assert "--windows must be comma-separated integers 1..64" in capsys.readouterr().err
