"""Two sensors on one mux channel and address (issue 21, defect 9): refused when the layout loads.

Two MLX90393 cannot share an address on one bus segment; the layout passed `crlb` and failed only at
`magloc flash` with the firmware's "bad two sensors at: [112, 0, 12]".
"""

from __future__ import annotations

import pytest

from magloc.cli import main
from magloc.device.flash import DEFAULT_LAYOUT
from magloc.errors import InputError
from magloc.layout import load_layout


def _write(tmp_path, text):
    p = tmp_path / "dup.toml"
    p.write_text(text)
    return p


def _with_duplicate(tmp_path):
    """The built-in grid with sensor id 5 moved onto sensor id 1's channel and address."""
    text = DEFAULT_LAYOUT.read_text()
    block = "id = 5\nposition = [-15.0, -30.0, 0.0]\nchannel = 1\naddress = 0x0D\n"
    assert block in text
    return _write(tmp_path, text.replace(block, block.replace("channel = 1", "channel = 0")))


def test_duplicate_wiring_is_refused_in_words(tmp_path):
    p = _with_duplicate(tmp_path)
    with pytest.raises(InputError) as e:
        load_layout(p)
    msg = str(e.value)
    assert str(p) in msg
    assert "sensor ids 1 and 5" in msg and "mux 0x70 channel 0 address 0x0d" in msg
    assert "own address or channel" in msg


def test_crlb_refuses_it_before_flash(tmp_path, capsys):
    assert main(["crlb", "--layout", str(_with_duplicate(tmp_path)), "--at", "0,0,40"]) == 1
    assert "sensor ids 1 and 5" in capsys.readouterr().err


def test_without_a_mux_the_bare_bus_counts(tmp_path):
    text = 'units = "mm"\n[magnet]\nmoment = 0.01\n'
    for i, x in enumerate((0, 20, 40)):
        text += f"[[sensor]]\nid = {i}\nposition = [{x}, 0, 0]\naddress = {12 + min(i, 1)}\n"
    with pytest.raises(InputError, match="sensor ids 1 and 2 .*mux 0x00 channel 0 address 0x0d"):
        load_layout(_write(tmp_path, text))


def test_distinct_wiring_and_unwired_layouts_load(tmp_path):
    assert load_layout(DEFAULT_LAYOUT).n_sensors == 20
    text = 'units = "mm"\n[magnet]\nmoment = 0.01\n'
    text += "".join(f"[[sensor]]\nid = {i}\nposition = [{20 * i}, 0, 0]\n" for i in range(3))
    assert load_layout(_write(tmp_path, text)).address is None
