"""The wheel's build hook (pyproject.toml, [tool.hatch.build.targets.wheel.hooks.custom]): compiles the
one-frame fit kernel with tools/build_kernel.py.

An editable install (`make`) loads the library from the checkout, where it is built; a wheel carries it
and is tagged for this platform. Without a C compiler the wheel is pure Python and magloc runs its numpy
path (magloc --version says so).
"""

import sys
from pathlib import Path

from hatchling.builders.hooks.plugin.interface import BuildHookInterface


class KernelBuildHook(BuildHookInterface):
    PLUGIN_NAME = "custom"

    def initialize(self, version, build_data):
        sys.path.insert(0, str(Path(self.root) / "tools"))
        from build_kernel import build

        lib = build(quiet=True)
        if lib is None or version == "editable":
            return
        build_data["force_include"][str(lib)] = f"magloc/localize/fit/{lib.name}"
        build_data["pure_python"] = False
        build_data["infer_tag"] = True
