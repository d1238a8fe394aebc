"""Layout files: unknown keys name the key and the nearest known one; bytes that are not text are a
clear error with the line."""

import pytest

from magloc.cli import main
from magloc.device.flash import DEFAULT_LAYOUT
from magloc.errors import InputError
from magloc.layout import load_layout


def _edit(tmp_path, old, new, count=1):
    text = DEFAULT_LAYOUT.read_text()
    assert old in text
    path = tmp_path / "l.toml"
    path.write_text(text.replace(old, new, count))
    return path


@pytest.mark.parametrize(
    ("old", "new", "key", "near", "where"),
    [
        ("[[sensor]]\nid = 0\n", "[[sensor]]\nid = 0\nnoize = 0.43\n", "noize", "noise", "[[sensor]] number 1"),
        ("units =", "unit = 1\nunits =", "unit", "units", "top level"),
        ("[magnet]\n", "[magnet]\nmoments = 1\n", "moments", "moment", "[magnet]"),
        ("[array.mlx]\n", "[array.mlx]\ndigfilt = 2\n", "digfilt", "dig_filt", "[array.mlx]"),
        ("[array]\n", "[array]\nretry = 3\n", "retry", "retries", "[array]"),
    ],
)
def test_unknown_key_names_it_and_the_nearest(tmp_path, old, new, key, near, where):
    path = _edit(tmp_path, old, new)
    with pytest.raises(InputError) as e:
        load_layout(path)
    msg = str(e.value)
    assert f"unknown key {key} in {where}" in msg and f"did you mean {near}?" in msg


def test_the_built_in_layout_has_only_known_keys():
    assert load_layout(DEFAULT_LAYOUT).n_sensors == 20


def test_random_bytes_as_a_layout(tmp_path, capsys):
    import random

    b = tmp_path / "b.toml"
    b.write_bytes(b'units = "mm"\n# ok\n' + bytes(random.Random(0).randrange(128, 256) for _ in range(2000)))
    assert main(["crlb", "--layout", str(b), "--at", "0,0,40"]) == 1
    err = capsys.readouterr().err
    assert "line 3: not a text file" in err and "Traceback" not in err
