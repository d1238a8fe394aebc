"""Layout TOML: parsing, defaults, validation messages, round trip through dump_layout."""

import numpy as np
import pytest

from magloc.errors import InputError
from magloc.layout import DEFAULT_NOISE, Layout, default_noise, dump_layout, load_layout
from magloc.noise import filtered_noise
from magloc.sim.sensor import sensitivity_ut

GOOD = """
units = "mm"
[magnet]
remanence = 1.3
diameter = 2.0
length = 2.0
[array]
board = "rp2040"
[array.i2c]
scl = 5
sda = 4
[array.mlx]
gain_sel = 5
[[sensor]]
id = 3
position = [-45.0, -60.0, 0.0]
noise = 0.3
channel = 1
address = 12
[[sensor]]
id = 7
position = [45.0, 60.0, 1.5]
rotation = [[0, 1, 0], [-1, 0, 0], [0, 0, 1]]
"""


def test_parse_good(tmp_path):
    p = tmp_path / "l.toml"
    p.write_text(GOOD)
    lay = load_layout(p)
    assert lay.ids.tolist() == [3, 7]
    np.testing.assert_allclose(lay.positions[1], [0.045, 0.060, 0.0015])
    np.testing.assert_allclose(lay.noise, [[0.3e-6] * 3, default_noise(lay.array)])
    assert lay.moment == pytest.approx(6.5e-3, rel=1e-9)
    np.testing.assert_allclose(lay.rotations[0], np.eye(3))
    assert lay.channel == (1, None) and lay.address == (12, None) and lay.mux is None
    assert lay.array["i2c"] == {"id": 0, "scl": 5, "sda": 4, "freq": 400000}
    assert lay.array["mlx"]["gain_sel"] == 5 and lay.array["mlx"]["osr"] == 0
    assert lay.array["filter"] == 1 and lay.array["board"] == "rp2040"


def test_round_trip(tmp_path):
    p = tmp_path / "l.toml"
    p.write_text(GOOD)
    lay = load_layout(p)
    q = tmp_path / "out.toml"
    dump_layout(lay, q)
    back = load_layout(q)
    for name in ("ids", "positions", "noise", "rotations"):
        np.testing.assert_allclose(getattr(back, name), getattr(lay, name), rtol=1e-12)
    assert back.moment == pytest.approx(lay.moment)
    assert back.array == lay.array and back.channel == lay.channel


def test_grid():
    g = Layout.grid(4, 5, 0.030)
    assert g.n_sensors == 20
    np.testing.assert_allclose(g.positions[0], [-0.045, -0.060, 0.0])
    np.testing.assert_allclose(g.positions[1], [-0.015, -0.060, 0.0])
    np.testing.assert_allclose(g.positions.mean(axis=0), 0.0, atol=1e-15)


@pytest.mark.parametrize(
    ("old", "new", "match"),
    [
        pytest.param('units = "mm"', 'units = "cm"', r"units must be \"mm\"", id="units"),
        pytest.param("remanence = 1.3", "remanence = -1.3", r"magnet.remanence must be a positive", id="remanence"),
        pytest.param("length = 2.0\n", "\n", r"diameter and length", id="no-length"),
        pytest.param("id = 7", "id = 3", r"sensor\[1\].id must be unique", id="dup-id"),
        pytest.param("[45.0, 60.0, 1.5]", "[45.0, 60.0]", r"sensor id 7 position must be a list of 3", id="pos"),
        pytest.param(
            "noise = 0.3", 'noise = "x"', r'sensor id 3 noise must be a finite number; instead received "x"', id="noise"
        ),
        pytest.param(
            "noise = 0.3", "noise = [0.3, 0.3]", r"sensor id 3 noise must be a number or a list of 3", id="noise-3"
        ),
        pytest.param("noise = 0.3", "noise = [0.3, 0.3, 0]", r"sensor id 3 noise must be a positive", id="noise-0"),
        pytest.param("[[0, 1, 0]", "[[0, 2, 0]", r"sensor id 7 rotation must be an orthonormal matrix", id="rotation"),
        pytest.param(
            "gain_sel = 5",
            "gain_sel = 9",
            r"array.mlx.gain_sel must be an integer from 0 to 7; instead received 9",
            id="gain",
        ),
        pytest.param("channel = 1", "channel = 8", r"sensor id 3 channel", id="channel"),
    ],
)
def test_bad_values_name_file_key_value(tmp_path, old, new, match):
    p = tmp_path / "bad.toml"
    assert old in GOOD
    p.write_text(GOOD.replace(old, new, 1))
    with pytest.raises(InputError, match=match) as info:
        load_layout(p)
    assert str(p) in str(info.value)


def test_not_toml(tmp_path):
    p = tmp_path / "bad.toml"
    p.write_text("units = \n")
    with pytest.raises(InputError, match="not valid TOML"):
        load_layout(p)
    with pytest.raises(InputError, match="cannot read"):
        load_layout(tmp_path / "missing.toml")


def test_noise_per_axis_and_default_from_array_settings(tmp_path):
    doc = GOOD.replace("noise = 0.3", "noise = [0.3, 0.3, 0.45]").replace("gain_sel = 5", "dig_filt = 2")
    doc = doc.replace('board = "rp2040"', 'board = "rp2040"\nfilter = 4')
    p = tmp_path / "l.toml"
    p.write_text(doc)
    lay = load_layout(p)
    assert lay.noise.shape == (2, 3)
    np.testing.assert_allclose(lay.noise[0], [0.3e-6, 0.3e-6, 0.45e-6])
    # no noise given: the datasheet table at OSR 0 / DIG_FILT 2, LSB of GAIN_SEL 7 / RES 0, filter 4
    np.testing.assert_allclose(lay.noise[1], filtered_noise(0, 2, 4, sensitivity_ut(7, 0) * 1e-6))
    np.testing.assert_allclose(lay.noise[1], [1.50e-6, 1.50e-6, 2.30e-6], rtol=2e-3)
    q = tmp_path / "out.toml"
    dump_layout(lay, q)
    np.testing.assert_allclose(load_layout(q).noise, lay.noise, rtol=1e-12)
    assert "noise = 0.3  #" not in q.read_text() and "noise = [0.3, 0.3, 0.45]" in q.read_text()


def test_noise_shapes_and_defaults():
    g = Layout.grid(2, 2, 0.03)
    np.testing.assert_allclose(g.noise, np.broadcast_to(DEFAULT_NOISE, (4, 3)))
    np.testing.assert_allclose(DEFAULT_NOISE, [0.6e-6, 0.6e-6, 0.9e-6], rtol=0.01)  # OSR 0 / DIG_FILT 7
    np.testing.assert_allclose(Layout.grid(2, 2, 0.03, noise=[1e-6, 1e-6, 2e-6]).noise[3], [1e-6, 1e-6, 2e-6])
    np.testing.assert_allclose(g.replace(noise=[1e-6, 2e-6, 3e-6, 4e-6]).noise[:, 2], [1e-6, 2e-6, 3e-6, 4e-6])
    with pytest.raises(InputError, match=r"noise must be .* for 4 sensors; instead received shape \(3, 2\)"):
        g.replace(noise=np.ones((3, 2)))


def test_axes_map_describes_a_board_that_swaps_x_and_y(tmp_path):
    """A firmware reporting (by, bx, bz) is a mirrored frame (det −1): `axes = "y,x,z"` says so, and the
    fit of such readings finds the magnet where a layout without it cannot."""
    from helpers.loc import simulate
    from magloc.localize.solving import solve

    grid = Layout.grid(4, 4, 0.030, moment=6.5e-3, noise=0.1e-6)
    p = tmp_path / "swapped.toml"
    dump_layout(grid, p)
    text = p.read_text()
    p.write_text(text.replace('units = "mm"', 'units = "mm"\naxes = "y,x,z"', 1))
    swapped = load_layout(p)
    assert np.linalg.det(swapped.rotations).round(6).tolist() == [-1.0] * 16
    np.testing.assert_array_equal(swapped.rotations[0], [[0, 1, 0], [1, 0, 0], [0, 0, 1]])
    rng = np.random.default_rng(3)
    pos = np.array([[0.01, -0.005, 0.035], [-0.012, 0.02, 0.03]])
    axis = np.array([[1.0, 0.0, 0.0], [0.0, 0.6, 0.8]])
    field = simulate(swapped, pos, axis, rng, noise=0.1e-6)  # what the board reports, x and y swapped
    ok = solve(swapped, field)
    assert (ok.status > 0).all()
    np.testing.assert_allclose(ok.position, pos, atol=1e-3)
    plain = solve(grid, field)  # the layout without the map: no pose, or one far off
    assert not ((plain.status > 0) & (np.linalg.norm(plain.position - pos, axis=1) < 2e-3)).all()
    dump_layout(swapped, tmp_path / "back.toml")  # the mirrored frame survives a round trip
    np.testing.assert_array_equal(load_layout(tmp_path / "back.toml").rotations, swapped.rotations)


@pytest.mark.parametrize("bad", ['"x,x,z"', '"x,y"', '"a,b,c"', "3"])
def test_axes_map_refuses_what_is_not_a_signed_permutation(tmp_path, bad):
    p = tmp_path / "bad.toml"
    p.write_text(GOOD.replace("noise = 0.3", f"noise = 0.3\naxes = {bad}", 1))
    with pytest.raises(InputError, match=r"sensor id 3 axes must be three of x, y, z"):
        load_layout(p)


def test_sign_in_axes_map(tmp_path):
    p = tmp_path / "l.toml"
    p.write_text(GOOD.replace("noise = 0.3", 'noise = 0.3\naxes = "-x,y,-z"', 1))
    np.testing.assert_array_equal(load_layout(p).rotations[0], np.diag([-1.0, 1.0, -1.0]))
