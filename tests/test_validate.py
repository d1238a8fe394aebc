"""Command-line number lists: one validator, clear errors, never a traceback."""

from pathlib import Path

import numpy as np
import pytest

from magloc.cli import main
from magloc.errors import InputError
from magloc.validate import floats


def test_floats_parses_and_refuses():
    assert floats("1, 2.5,-3", 3, "--at").tolist() == [1.0, 2.5, -3.0]
    for bad in ("1,2", "1,2,x", "1,2,nan", "", "1,2,3,4"):
        with pytest.raises(InputError, match=r"Input --at must be 3 comma-separated numbers; instead received"):
            floats(bad, 3, "--at")
    assert isinstance(floats("0,0,1", 3, "a"), np.ndarray)


def test_bad_workspace_is_an_error_not_a_traceback(tmp_path, capsys):
    layout = str(Path(__file__).resolve().parent / "data" / "grid4x5.toml")
    code = main(["study", "layout", "--layout", layout, "--workspace", "a,b", "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert code == 1 and "Input workspace must be x0,x1,y0,y1,z0,z1" in err and "'a,b'" in err
