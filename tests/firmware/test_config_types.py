"""config.json: every field is type-checked like its range (a float or bool where an int belongs is refused)."""

import copy
import sys

import pytest

from helpers.firmware import FW, P, base_config, command

sys.path.insert(0, str(FW))
import config  # noqa: E402

# (path into the config, a good value) for every integer field of config.json.
INT_FIELDS = [
    (("i2c", "id"), 0),
    (("i2c", "scl"), 5),
    (("i2c", "sda"), 4),
    (("i2c", "freq"), 400000),
    (("muxes", 0), 112),
    (("sensors", 0, "id"), 0),
    (("sensors", 0, "mux"), 112),
    (("sensors", 0, "channel"), 0),
    (("sensors", 0, "address"), 12),
    (("mlx", "gain_sel"), 7),
    (("mlx", "res", 0), 0),
    (("mlx", "osr"), 0),
    (("mlx", "dig_filt"), 2),
    (("mlx", "osr2"), 0),
    (("filter",), 1),
    (("period_us",), 0),
    (("retry_every",), 50),
    (("retries",), 1),
    (("watchdog_ms",), 0),
]


def _set(cfg, path, value):
    d = cfg
    for k in path[:-1]:
        d = d[k]
    d[path[-1]] = value


@pytest.mark.parametrize(("path", "good"), INT_FIELDS, ids=[".".join(map(str, p)) for p, _ in INT_FIELDS])
@pytest.mark.parametrize("kind", ["float", "bool", "str"])
def test_int_fields_refuse_other_types(path, good, kind):
    cfg = base_config()
    config.validate(copy.deepcopy(cfg))  # the untouched config is accepted
    bad = {"float": float(good), "bool": bool(good), "str": str(good)}[kind]
    _set(cfg, path, bad)
    with pytest.raises(ValueError, match="bad "):
        config.validate(cfg)


@pytest.mark.parametrize("mux", [112.0, False, True])
def test_bad_mux_type_idles_the_board(vboard, mux):
    """The board refuses the config with CONFIG_REJECTED and stays idle (no HELLO, no DATA)."""
    cfg = base_config()
    for s in cfg["sensors"]:
        s["mux"] = mux
    res = vboard(cfg, 40_000, stdin=command(P.INFO, 1) + command(P.START, 2))
    rej = res.events_of(P.EV_CONFIG_REJECTED)
    assert rej and "sensor mux" in rej[0][2]
    assert res.data == [] and res.hellos == []
    assert (P.INFO, 1) in res.acks
