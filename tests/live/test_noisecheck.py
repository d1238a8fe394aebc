"""The run-time noise check: chi²/dof of converged fits against the layout's noise (magloc.live.noisecheck)."""

from pathlib import Path

import numpy as np
import pytest

from magloc.errors import InputError
from magloc.layout import Layout, load_layout
from magloc.live.noisecheck import NoiseCheck
from magloc.live.pipeline import Localizer, Pipeline
from magloc.live.replay import replay

DATA = Path(__file__).resolve().parents[1] / "data"


def feed(check, ratio, n, dof=55, seed=0):
    rng = np.random.default_rng(seed)
    return [m for c in rng.chisquare(dof, n) * ratio**2 if (m := check.add(float(c), dof, True)) is not None]


@pytest.mark.parametrize("ratio", [0.5, 0.8, 1.0, 1.2, 2.0])
def test_ratio_estimates_the_noise_scale(ratio):
    check = NoiseCheck(Layout.grid(4, 5, 0.03), window=200)
    feed(check, ratio, 2000)
    assert check.windows == 10
    assert check.ratio == pytest.approx(ratio, rel=0.06)


def test_warns_once_beyond_30_percent_and_names_the_direction():
    check = NoiseCheck(Layout.grid(4, 5, 0.03, noise=[1.5e-6, 1.5e-6, 2.3e-6]))
    assert feed(check, 1.2, 1000) == []  # within 30 %
    msgs = feed(check, 1.6, 1000, seed=1)
    assert len(msgs) == 1 and check.warned
    assert "1.6" in msgs[0] and "1.50 µT X/Y, 2.30 µT Z" in msgs[0] and "too low" in msgs[0]
    low = NoiseCheck(Layout.grid(4, 5, 0.03))
    assert "too high" in feed(low, 0.5, 200)[0]


def test_ignores_failed_fits_and_bad_values():
    check = NoiseCheck(Layout.grid(2, 2, 0.03), window=10)
    for _ in range(50):
        assert check.add(1e6, 7, False) is None
        assert check.add(float("nan"), 7, True) is None
        assert check.add(3.0, 0, True) is None
    assert check.windows == 0 and check.ratio is None
    with pytest.raises(InputError):
        NoiseCheck(Layout.grid(2, 2, 0.03), window=5)


def test_recorded_capture_against_its_real_noise():
    # The committed capture (real firmware on the virtual board, no emulated noise) holds only the
    # rounding to 0.150 / 0.242 µT counts: LSB / sqrt(12). Its layout states 0.2 µT, about 4x too much.
    lay = load_layout(DATA / "grid4x5.toml")
    warnings = []
    pipe = Pipeline(Localizer(lay), on_warning=warnings.append)
    replay(DATA / "circle_4x5.bin", pipe, [], False, None, warnings.append)
    assert len(warnings) == 1 and "too high" in warnings[0]
    assert pipe.noise_check.ratio == pytest.approx(0.27, abs=0.05)
    rounding = np.array([0.150, 0.150, 0.242]) * 1e-6 / np.sqrt(12)
    warnings.clear()
    pipe = Pipeline(Localizer(lay.replace(noise=rounding[None])), on_warning=warnings.append)
    replay(DATA / "circle_4x5.bin", pipe, [], False, None, warnings.append)
    assert warnings == [] and pipe.noise_check.ratio == pytest.approx(1.0, abs=0.1)
