"""Markers by folder (registered in pyproject.toml): tests/e2e -> e2e, tests/firmware -> firmware.

``slow`` is set on the tests themselves. ``make test-fast`` runs what is left: the host-only tests.
"""

import sys
from pathlib import Path

import pytest

# The developer tools the tests drive (tools/mp32.py: the 32-bit MicroPython; tools/rp2040_host.py), which
# need the checkout and so are not in the package; and tests/ itself, for the shared helpers package.
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from helpers.loc import grid_layout  # noqa: E402, F401 (a fixture for every folder)

_BY_FOLDER = {"e2e": pytest.mark.e2e, "firmware": pytest.mark.firmware}
_ROOT = Path(__file__).resolve().parent


def pytest_collection_modifyitems(config, items):
    for item in items:
        rel = Path(str(item.path)).resolve().relative_to(_ROOT)
        mark = _BY_FOLDER.get(rel.parts[0]) if len(rel.parts) > 1 else None
        if mark is not None:
            item.add_marker(mark)
