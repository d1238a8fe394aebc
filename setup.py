"""The one build step pyproject.toml cannot state: the wheel carries the board firmware.

firmware/ (top level, the source of truth) is copied into the built package as
magloc/device/firmware_files/, where magloc.device.firmware.firmware_dir() finds it in an
ordinary install. An editable install has no copy and uses the checkout's firmware/ instead.
"""

from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

FIRMWARE = Path(__file__).resolve().parent / "firmware"
PACKAGED = Path("magloc") / "device" / "firmware_files"  # must match magloc/device/firmware.py


class BuildPyWithFirmware(build_py):
    def run(self):
        super().run()
        if self.editable_mode:
            return
        dst = Path(self.build_lib) / PACKAGED
        self.mkpath(str(dst))
        for src in sorted(FIRMWARE.iterdir()):
            if src.is_file() and src.suffix in (".py", ".json", ".md"):
                self.copy_file(str(src), str(dst / src.name))


setup(cmdclass={"build_py": BuildPyWithFirmware})
