"""Option values that start with ``-`` (issue 21, defect 1): coordinates are given as written.

argparse takes ``-60,60,...`` for an option and stops with "expected one argument"; only
``--workspace=-60,...`` worked. Every coordinate-like option must take a negative value as typed.
"""

from __future__ import annotations

import pytest

from magloc.cli import build_parser, main

CASES = [
    (["study", "layout", "--layout", "L", "--out", "o", "--workspace", "-60,60,-80,80,10,100"], "workspace"),
    (["study", "design", "--sensors", "4", "--out", "o", "--workspace", "-36,36,-36,36,10,60"], "workspace"),
    (["crlb", "--layout", "L", "--at", "-45,-60,40"], "at"),
    (["crlb", "--layout", "L", "--at", "0,0,40", "--axis", "-1,0,0"], "axis"),
    (["simulate", "--layout", "L", "--path", "static:0,0,40", "--axis", "-1,0,0"], "axis"),
    (["simulate", "--layout", "L", "--path", "static:0,0,40", "--earth", "-20,0,-40"], "earth"),
    (["simulate", "--layout", "L", "--path", "static:0,0,40", "--registration", "-1.5,15"], "registration"),
    (["vboard", "--axis", "-1,0,0"], "axis"),
    (["study", "settings", "--at", "-10,0,40"], "at"),
    (["crlb", "--layout", "L", "--at", "-1e1,0,40"], "at"),
    (["crlb", "--layout", "L", "--at", "-.5,0,40"], "at"),
]


@pytest.mark.parametrize(("argv", "dest"), CASES, ids=[" ".join(a[:2]) + " " + d for a, d in CASES])
def test_negative_value_is_taken_as_written(argv, dest):
    args = build_parser().parse_args(argv)
    value = getattr(args, dest)
    value = value[-1] if isinstance(value, list) else value
    assert value == argv[argv.index(f"--{dest}") + 1]


def test_an_option_name_is_still_an_option(capsys):
    """A real option after one that takes a value is still refused as a missing value."""
    with pytest.raises(SystemExit):
        build_parser().parse_args(["crlb", "--layout", "L", "--at", "--axis", "0,0,1"])
    assert "--at: expected one argument" in capsys.readouterr().err


def test_crlb_at_a_negative_position_runs(tmp_path, capsys):
    from magloc.device.flash import DEFAULT_LAYOUT

    assert main(["crlb", "--layout", str(DEFAULT_LAYOUT), "--at", "-45,-60,40", "--axis", "-1,0,0"]) == 0
    row = capsys.readouterr().out.strip().splitlines()[-1].split(",")
    assert [float(v) for v in row[:6]] == [-45.0, -60.0, 40.0, -1.0, 0.0, 0.0]
