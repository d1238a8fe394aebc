"""Compile the one-frame fit kernel (host/src/magloc/localize/fit/_framefit.c) into a shared library
beside its source, where magloc.localize.fit.lm_frame loads it with ctypes.

Run by `make` (the install step of `make test` and `make demo`) and by the wheel's build hook
(tools/hatch_build.py). Without a C compiler nothing is built and magloc runs the numpy path, which
gives the same fits more slowly. Plain C99 and libm: no Python headers are needed.

Usage: python tools/build_kernel.py [--quiet]
"""

from __future__ import annotations

import os
import shlex
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SOURCE = ROOT / "host" / "src" / "magloc" / "localize" / "fit" / "_framefit.c"
# must match magloc/localize/fit/lm_frame.py (KERNEL_LIB)
LIB_NAME = "_framefit.dll" if sys.platform == "win32" else "_framefit.so"
# -O2 without -ffast-math: the kernel's NaN and infinity tests are part of the algorithm (a trial step
# that overflows is rejected), and -march is left to the compiler's default so a wheel runs anywhere.
FLAGS = ["-O2", "-std=c99", "-fPIC", "-shared"]


def build(source: Path = SOURCE, quiet: bool = False) -> Path | None:
    """Compile ``source`` to its directory's LIB_NAME (written whole: a temporary file, then renamed,
    so a running magloc keeps the library it loaded). Returns the path, or None without a compiler or
    when it fails (the message goes to stderr)."""
    cc = shlex.split(os.environ.get("CC", "cc"))
    if shutil.which(cc[0]) is None:
        print(f"build_kernel: no C compiler ({cc[0]!r} not found): magloc will use its numpy path", file=sys.stderr)
        return None
    dest = source.with_name(LIB_NAME)
    fd, tmp = tempfile.mkstemp(prefix=".framefit-", suffix=".so", dir=source.parent)
    os.close(fd)
    try:
        p = subprocess.run([*cc, *FLAGS, "-o", tmp, str(source), "-lm"], capture_output=True, text=True)
        if p.returncode != 0:
            print(f"build_kernel: {cc[0]} failed, magloc will use its numpy path:\n{p.stderr}", file=sys.stderr)
            return None
        os.chmod(tmp, 0o755)
        os.replace(tmp, dest)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    if not quiet:
        print(f"build_kernel: built {dest.relative_to(ROOT) if dest.is_relative_to(ROOT) else dest}", file=sys.stderr)
    return dest


if __name__ == "__main__":
    sys.exit(0 if build(quiet="--quiet" in sys.argv[1:]) is not None or "--optional" in sys.argv[1:] else 1)
