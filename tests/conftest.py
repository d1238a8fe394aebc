"""Markers by folder (registered in pyproject.toml): tests/e2e -> e2e, tests/firmware -> firmware.

``slow`` is set on the tests themselves. ``make test-fast`` runs what is left: the host-only tests.
"""

from pathlib import Path

import pytest

_BY_FOLDER = {"e2e": pytest.mark.e2e, "firmware": pytest.mark.firmware}
_ROOT = Path(__file__).resolve().parent


def pytest_collection_modifyitems(config, items):
    for item in items:
        rel = Path(str(item.path)).resolve().relative_to(_ROOT)
        mark = _BY_FOLDER.get(rel.parts[0]) if len(rel.parts) > 1 else None
        if mark is not None:
            item.add_marker(mark)
