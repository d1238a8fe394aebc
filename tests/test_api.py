"""The package's top-level API and its version."""

import importlib.metadata
import subprocess
import sys

import magloc


def test_curated_api_names_resolve():
    for name in magloc.__all__:
        assert getattr(magloc, name) is not None, name
    assert issubclass(magloc.InputError, magloc.MaglocError) and issubclass(magloc.InputError, ValueError)
    assert magloc.solve.__module__ == "magloc.localize.solving"


def test_version_comes_from_the_package_metadata():
    assert magloc.__version__ == importlib.metadata.version("magloc")
    out = subprocess.run([sys.executable, "-m", "magloc", "--version"], capture_output=True, text=True, check=True)
    first, kernel = out.stdout.strip().splitlines()
    assert first == f"magloc {magloc.__version__}"
    assert kernel.startswith(("fit kernel: compiled (C)", "fit kernel: numpy ("))
