"""`simulate --help` and the README agree on where the noise comes from (issue 21): the datasheet's
plots, read off them, not an "UNVERIFIED" assumption."""

from __future__ import annotations

import pytest

from magloc.cli import main


def test_the_noise_is_the_datasheets_read_off_its_plots(capsys):
    with pytest.raises(SystemExit):
        main(["simulate", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "UNVERIFIED" not in text and "assumption" not in text
    assert "MLX90393 datasheet's (Rev003, Figures 2 and 3) as read off its plots" in text
    assert "magloc.noise says which value is which" in text
