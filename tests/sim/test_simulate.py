"""The simulator end to end: exact repeatability, the filter in the stream, files in the engine's formats."""

import numpy as np
import pytest

from magloc import tables
from magloc.cli import main
from magloc.layout import Layout, dump_layout
from magloc.sim import NoiseTable, SensorConfig, line, moving_average, sensor_fields, simulate, static
from magloc.sim.sensor import quantize


def _layout():
    return Layout.grid(4, 5, 0.030, magnet_diameter=2e-3, magnet_length=2e-3)


def test_same_seed_same_output_other_seed_differs():
    lay, path = _layout(), line([-0.02, 0, 0.03], [0.02, 0, 0.04], 30)
    a = simulate(lay, path, seed=7, window=3)
    b = simulate(lay, path, seed=7, window=3)
    c = simulate(lay, path, seed=8, window=3)
    assert np.array_equal(a.counts, b.counts)
    assert not np.array_equal(a.counts, c.counts)


def test_noiseless_simulation_is_quantized_field_then_filter():
    lay, path = _layout(), line([-0.02, 0, 0.03], [0.02, 0, 0.04], 12)
    cfg = SensorConfig(gain_sel=5, res=(1, 1, 2))
    sim = simulate(lay, path, config=cfg, window=4, seed=None)
    want = moving_average(quantize(sensor_fields(lay, path) * 1e6, cfg), 4)
    assert np.array_equal(sim.counts, want)
    np.testing.assert_allclose(sim.field_ut, want * cfg.sensitivity)


def test_saturation_flag_near_the_magnet():
    lay = _layout()
    sim = simulate(lay, static([-0.045, -0.06, 0.002], n=2), config=SensorConfig(gain_sel=0, res=0), seed=None)
    assert sim.saturated[:, 0].all() and not sim.saturated[:, -1].any()
    assert sim.counts[:, 0].max() == 32767 or sim.counts[:, 0].min() == -32768


def test_measured_noise_matches_configuration():
    lay = _layout()
    cfg = SensorConfig(noise=NoiseTable.constant(0.5))
    sim = simulate(lay, static([0, 0, 0.05], n=4000), config=cfg, seed=3)
    sd = sim.field_ut.std(axis=0).mean(axis=0)
    want = np.sqrt(0.25 + cfg.sensitivity**2 / 12)
    np.testing.assert_allclose(sd, want, rtol=0.05)


def test_cli_writes_engine_formats(tmp_path):
    lay = _layout()
    dump_layout(lay, tmp_path / "l.toml")
    argv = [
        "simulate",
        "--layout",
        str(tmp_path / "l.toml"),
        "--path",
        "line:-20,0,30:20,0,40",
        "--steps",
        "9",
        "--seed",
        "5",
        "--out",
        str(tmp_path / "s.csv"),
        "--truth",
        str(tmp_path / "t.csv"),
        "--filter",
        "2",
    ]
    assert main(argv) == 0
    s = tables.read_samples(tmp_path / "s.csv", lay)
    t = tables.read_truth(tmp_path / "t.csv")
    assert s.field.shape == (9, 20, 3)
    np.testing.assert_allclose(t.position[[0, -1]], [[-0.02, 0, 0.03], [0.02, 0, 0.04]], atol=1e-8)
    first = (tmp_path / "s.csv").read_bytes()
    assert main(argv) == 0
    assert (tmp_path / "s.csv").read_bytes() == first  # exact repeatability through the files


def test_cli_bad_path_is_an_input_error(tmp_path, capsys):
    dump_layout(_layout(), tmp_path / "l.toml")
    assert main(["simulate", "--layout", str(tmp_path / "l.toml"), "--path", "spiral:1"]) != 0
    assert "magloc: Input path must be one of" in capsys.readouterr().err


@pytest.mark.parametrize("magnet", ["dipole", "cylinder"])
def test_solver_error_is_within_a_small_factor_of_the_bound(magnet):
    from magloc.localize.fit import crlb
    from magloc.localize.solving import solve

    noise = 0.3  # µT, above one LSB so quantization adds ~LSB²/12 as the bound assumes
    cfg = SensorConfig(noise=NoiseTable.constant(noise))
    eff = np.sqrt(noise**2 + np.mean(cfg.sensitivity**2) / 12) * 1e-6
    lay = _layout().replace(noise=np.full(20, eff))
    pose = ([0.01, -0.02, 0.035], [0.6, 0.0, 0.8])
    sim = simulate(lay, static(*pose, n=300), magnet, config=cfg, seed=11)
    sol = solve(lay, sim.field_ut * 1e-6)
    assert sol.converged.all()
    rms = np.sqrt(np.mean(np.sum((sol.position - pose[0]) ** 2, axis=1)))
    bound = crlb.crlb(lay, np.array(pose[0]), np.array(pose[1])).position_rms
    assert 0.8 < rms / bound < 1.25
