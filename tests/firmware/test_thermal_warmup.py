"""A warm-up on the virtual board (`magloc vboard --warmup`'s world keys), the firmware under CPython: its TEMP
frames and the chips' drift feed `magloc calibrate thermal`, whose fit takes the drift out of the readings."""

import numpy as np
import pytest

from helpers.firmware import base_config
from magloc.cli import main
from magloc.cli.vboard import warmup_world
from magloc.device.flash import DEFAULT_LAYOUT
from magloc.errors import InputError
from magloc.layout import load_layout
from magloc.live.collect import samples_from_recording
from magloc.localize.calibration.thermal import load_thermal

FIELD = [20_000, -15_000, 30_000]  # nT, every sensor: no magnet


def test_warmup_world_keys():
    w = warmup_world("25:35:90", None, "lin")
    assert (w["temp_c"], w["warm_c"], w["warm_s"]) == (25.0, 10.0, 90.0)
    assert w["chip"] == {"tc_off_lsb": "random", "tc_sens_ppm": "random", "tc_shape": "lin"}
    assert warmup_world("20:30", 42.0)["warm_s"] == 42.0 and warmup_world("20:30", None)["warm_s"] == 600.0
    assert warmup_world(None, 10.0) == {}
    for bad in ("25", "25:x", "25:35:0", "25:200"):
        with pytest.raises(InputError, match="--warmup"):
            warmup_world(bad, None)


def test_a_vboard_warm_up_is_fitted_and_removed(vboard, tmp_path, capsys):
    c = base_config(temp_every=5)
    c["vboard"] = {"fields": {str(i): FIELD for i in range(20)}, "seed": 3, **warmup_world("25:35:1", None, "lin")}
    res = vboard(c, 1_500_000, cpython=True)
    raw = tmp_path / "warm.bin"
    raw.write_bytes(res.out)  # a raw capture of the board's serial output
    out = tmp_path / "thermal.toml"
    assert main(["calibrate", "thermal", "--recording", str(raw), "--out", str(out)]) == 0
    assert "degree 2" in capsys.readouterr().err
    layout = load_layout(DEFAULT_LAYOUT)
    th = load_thermal(out, layout)
    assert th.t_min < 26.5 and th.t_max > 34.9  # the first cycles come after the boot (80 ms: 0.8 °C)
    s = samples_from_recording(raw, layout)
    ok = np.flatnonzero(np.isfinite(s.temperature).all(axis=1))
    cold, hot = ok[:5], ok[-5:]  # about 26 °C at the start, 35 °C held after the 1 s warm-up
    assert np.nanmax(np.abs(s.temperature[hot] - 35.0)) < 0.05
    before = s.field[hot].mean(0) - s.field[cold].mean(0)
    after = th.correct(s.field[hot], s.temperature[hot]).mean(0) - th.correct(s.field[cold], s.temperature[cold]).mean(
        0
    )
    assert np.abs(before).max() > 10e-6  # the 'lin' drift at 35 °C: up to 25 µT per chip and axis
    assert np.abs(after).max() < 1.5e-6, np.abs(after).max()  # the fit removes it (sensitivity drift: < 0.2 µT)
