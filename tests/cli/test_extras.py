"""Optional dependencies: a missing extra is a clear error naming it."""

import sys

from magloc.cli import main


def test_study_without_matplotlib_names_the_plot_extra_before_computing(monkeypatch, tmp_path, capsys):
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import matplotlib -> ModuleNotFoundError
    out = tmp_path / "paper"
    assert main(["study", "paper", "--out", str(out), "--quick", "--no-progress"]) == 1
    err = capsys.readouterr().err
    assert err.startswith("magloc: ") and "pip install 'magloc[plot]'" in err and "Traceback" not in err
    assert not out.exists()  # refused before any work or output
