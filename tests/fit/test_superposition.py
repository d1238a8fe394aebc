"""[[magnet]] layouts: K magnets, names, validation, round trip; the summed forward model."""

import numpy as np
import pytest

from magloc.errors import InputError
from magloc.layout import Layout, MagnetSpec, dump_layout, load_layout, parse_layout
from magloc.localize.fit.dipole import moment_from_cylinder
from magloc.localize.fit.sphere import exp_axis
from magloc.localize.fit.superposition import joint_names, predict_joint, predict_joint_and_jacobian
from magloc.localize.fit.unknowns import Unknowns, predict

SENSOR = """
[[sensor]]
id = 0
position = [0.0, 0.0, 0.0]
[[sensor]]
id = 1
position = [30.0, 0.0, 0.0]
"""


def _doc(magnets: str) -> str:
    return 'units = "mm"\n' + magnets + SENSOR


def test_two_named_magnets(tmp_path):
    p = tmp_path / "l.toml"
    p.write_text(
        _doc('[[magnet]]\nname = "thumb"\nmoment = 6.5e-3\n[[magnet]]\nremanence = 1.3\ndiameter = 2.0\nlength = 2.0\n')
    )
    lay = load_layout(p)
    assert lay.n_magnets == 2
    assert lay.magnet_labels == ("thumb", "1")
    np.testing.assert_allclose(lay.moments, [6.5e-3, moment_from_cylinder(1.3, 2e-3, 2e-3)])
    assert lay.moment == 6.5e-3  # the single-magnet API sees the first magnet
    out = tmp_path / "o.toml"
    dump_layout(lay, out)
    back = load_layout(out)
    assert back.magnet_labels == lay.magnet_labels
    np.testing.assert_allclose(back.moments, lay.moments)


def test_single_table_is_k1_and_round_trips_as_single(tmp_path):
    p = tmp_path / "l.toml"
    p.write_text(_doc("[magnet]\nmoment = 6.5e-3\n"))
    lay = load_layout(p)
    assert lay.n_magnets == 1 and lay.magnet_labels == ("0",)
    out = tmp_path / "o.toml"
    dump_layout(lay, out)
    assert "[magnet]\n" in out.read_text() and "[[magnet]]" not in out.read_text()
    # replace(moment=...) on a one-magnet layout changes the magnet too (calibration relies on it)
    assert lay.replace(moment=1e-3).magnets[0].moment == 1e-3


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        ("magnet = []\n", "K = 0"),
        ('[[magnet]]\nname = "a"\nmoment = 1e-3\n[[magnet]]\nname = "a"\nmoment = 1e-3\n', "unique"),
        ('[[magnet]]\nmoment = 1e-3\n[[magnet]]\nname = "0"\nmoment = 1e-3\n', "unique"),
        ('[[magnet]]\nname = "a b"\nmoment = 1e-3\n', "magnet[0].name"),
        ("[[magnet]]\nmoment = -1\n", "magnet[0].moment"),
        ("[[magnet]]\nmoment = 1e-3\ncolour = 1\n", "colour"),
    ],
)
def test_bad_magnet_tables(text, needle):
    import tomllib

    with pytest.raises(InputError, match=None) as exc:
        parse_layout(tomllib.loads(_doc(text)), "x.toml")
    assert needle in str(exc.value) and "x.toml" in str(exc.value)


def test_api_refuses_k0_and_duplicates():
    lay = Layout.grid(2, 2, 0.03)
    with pytest.raises(InputError, match="K = 0"):
        lay.replace(magnets=())
    with pytest.raises(InputError, match="unique"):
        lay.replace(magnets=(MagnetSpec(1e-3, name="a"), MagnetSpec(2e-3, name="a")))


def test_summed_model_and_jacobian():
    rng = np.random.default_rng(3)
    lay = Layout.grid(4, 5, 0.03, magnets=(MagnetSpec(6.5e-3, name="a"), MagnetSpec(3e-3, name="b")))
    F, K = 4, 2
    pos = rng.uniform([-0.04, -0.04, 0.02], [0.04, 0.04, 0.06], (F, K, 3))
    ax = rng.normal(size=(F, K, 3))
    ax /= np.linalg.norm(ax, axis=-1, keepdims=True)
    mom = np.broadcast_to(lay.moments, (F, K)).copy()
    bg = rng.normal(size=(F, 3)) * 1e-5
    want = sum(predict(lay.positions, None, pos[:, k], ax[:, k], mom[:, k]) for k in range(K)) + bg[:, None]
    np.testing.assert_allclose(predict_joint(lay, pos, ax, mom, bg), want, rtol=1e-12)
    unk = Unknowns(fit_moment=True, fit_background=True)
    pred, jac = predict_joint_and_jacobian(lay, pos, ax, mom, bg, unk)
    np.testing.assert_allclose(pred, want, rtol=1e-12)
    names = joint_names(K, unk, lay.magnet_labels)
    assert jac.shape == (F, lay.n_sensors, 3, len(names)) and names[6] == "b.x" and names[-1] == "bz"
    # finite differences, column by column
    h = 1e-7
    for c in range(len(names)):
        k, j = divmod(c, 6) if c < 12 else (None, c - 12)
        p2, a2, m2, b2 = pos.copy(), ax.copy(), mom.copy(), bg.copy()
        if k is None:
            b2[:, j] += h * 1e-5
            step = h * 1e-5
        elif j < 3:
            p2[:, k, j] += h * 1e-2
            step = h * 1e-2
        elif j < 5:
            t = np.zeros((F, 2))
            t[:, j - 3] = h
            a2[:, k] = exp_axis(ax[:, k], t)
            step = h
        else:
            m2[:, k] += h * 1e-3
            step = h * 1e-3
        fd = (predict_joint(lay, p2, a2, m2, b2) - want) / step
        np.testing.assert_allclose(jac[..., c], fd, rtol=1e-4, atol=1e-6 * np.abs(fd).max())


def test_sensor_fields_sums_k_paths():
    from magloc.sim import sensor_fields, simulate, static

    lay = Layout.grid(4, 5, 0.03, magnets=(MagnetSpec(6.5e-3, name="a"), MagnetSpec(3e-3, name="b")))
    pa, pb = static([0.01, 0.0, 0.03], [0, 0, 1.0], n=3), static([-0.02, 0.01, 0.04], [1.0, 0, 0], n=3)
    B = sensor_fields(lay, [pa, pb], earth=np.array([0, 2e-5, -4e-5]))
    want = predict(lay.positions, None, pa.position, pa.axis, 6.5e-3) + predict(
        lay.positions, None, pb.position, pb.axis, 3e-3
    )
    np.testing.assert_allclose(B, want + [0, 2e-5, -4e-5], rtol=1e-12)
    sim = simulate(lay, [pa, pb], seed=1)
    assert sim.field_ut.shape == (3, 20, 3) and len(sim.truth) == 2
    with pytest.raises(InputError, match="pair up"):
        sensor_fields(lay, [pa, pb, pa])
