"""A built wheel works outside the checkout: the firmware ships in it as package data.

The wheel is built with pip, installed without -e into a fresh virtual environment (its own
site-packages holds magloc; the test environment's site-packages is appended for the dependencies,
so no network is needed), and `magloc vboard`, `magloc flash`, `magloc flash --check` and a short
`magloc demo` run from a temporary directory outside the checkout, without MAGLOC_FIRMWARE.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import sysconfig
import tomllib
from pathlib import Path

import pytest

from magloc.device.firmware import ENV_VAR, find_tool

pytestmark = [pytest.mark.e2e, pytest.mark.slow]

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(python, env, cwd) of a fresh venv with the wheel installed, and a working directory outside ROOT."""
    if find_tool("micropython") is None or find_tool("mpy-cross") is None:
        pytest.skip("micropython / mpy-cross not installed")
    base = tmp_path_factory.mktemp("wheel")
    dist, venv, work = base / "dist", base / "venv", base / "work"
    work.mkdir()
    run = lambda *cmd: subprocess.run(cmd, capture_output=True, text=True, timeout=600)  # noqa: E731
    # Build from a clean copy of the source files: an in-tree build reuses build/, which may hold
    # modules deleted since, and writes into the checkout.
    src = base / "src"
    files = run("git", "-C", str(ROOT), "ls-files", "-z", "--cached", "--others", "--exclude-standard").stdout
    for name in filter(None, files.split("\0")):
        if (ROOT / name).is_file():
            (src / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, src / name)
    r = run(sys.executable, "-m", "pip", "wheel", str(src), "--no-deps", "-q", "-w", str(dist))
    assert r.returncode == 0, r.stderr[-2000:]
    (wheel,) = dist.glob("magloc-*.whl")
    r = run(sys.executable, "-m", "venv", "--without-pip", str(venv))
    assert r.returncode == 0, r.stderr
    py = venv / "bin" / "python"
    r = run(sys.executable, "-m", "pip", "--python", str(py), "install", "--no-deps", "-q", str(wheel))
    assert r.returncode == 0, r.stderr[-2000:]
    site = Path(run(str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])").stdout.strip())
    # The dependencies (numpy, pyserial, mpremote, ...) from this environment; a plain path line, so
    # the editable install's .pth in there is not processed and magloc resolves to the wheel.
    (site / "zz_test_deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    env = {k: v for k, v in os.environ.items() if k not in (ENV_VAR, "PYTHONPATH")}
    # micropython and mpy-cross from this environment, after the fresh one's bin/
    env["PATH"] = os.pathsep.join([str(venv / "bin"), str(Path(sys.executable).parent), env.get("PATH", "")])
    return py, env, work


def _magloc(installed, *args, timeout=180):
    py, env, work = installed
    return subprocess.run(
        [str(py), "-m", "magloc", *args], cwd=work, env=env, capture_output=True, text=True, timeout=timeout
    )


def test_the_installed_package_is_the_wheel_and_carries_the_firmware(installed):
    py, env, work = installed
    code = (
        "import magloc, magloc.device.firmware as f; "
        "print(magloc.__file__); print(f.firmware_dir()); print(magloc.__version__)"
    )
    r = subprocess.run([str(py), "-c", code], cwd=work, env=env, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    pkg, fw, version = r.stdout.split("\n")[:3]
    venv = py.parent.parent
    assert Path(pkg).is_relative_to(venv) and not Path(pkg).is_relative_to(ROOT)
    assert Path(fw).is_relative_to(venv) and Path(fw).name == "firmware_files"
    names = sorted(p.name for p in Path(fw).glob("*.py"))
    assert names == sorted(p.name for p in (ROOT / "firmware").glob("*.py"))
    for p in (ROOT / "firmware").glob("*.py"):
        assert (Path(fw) / p.name).read_bytes() == p.read_bytes(), p.name
    assert version == tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]


def test_vboard_flash_check_and_demo_from_the_wheel(installed):
    py, env, work = installed
    log = work / "vboard.log"
    with open(log, "w") as err:
        board = subprocess.Popen(
            [str(py), "-m", "magloc", "vboard", "--dir", str(work / "vb"), "--seconds", "120"],
            cwd=work,
            env=env,
            stdout=subprocess.PIPE,
            stderr=err,
            text=True,
        )
    try:
        port = board.stdout.readline().strip()
        assert port == str(work / "vb" / "ttyVB0"), log.read_text()
        flashed = _magloc(installed, "flash", "--port", port, "--timeout", "30")
        assert flashed.returncode == 0, flashed.stderr[-2000:]
        assert "copied" in flashed.stderr
        checked = _magloc(installed, "flash", "--port", port, "--check", "--timeout", "30")
        assert checked.returncode == 0, checked.stderr[-2000:]
    finally:
        board.send_signal(signal.SIGINT)
        try:
            board.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            board.kill()
            board.communicate()
    # the board's filesystem holds what the wheel shipped
    assert (work / "vb" / "fs" / "app.py").read_bytes() == (ROOT / "firmware" / "app.py").read_bytes()
    demo = _magloc(installed, "demo", "--seconds", "4", "--out", str(work / "demo"), timeout=240)
    assert demo.returncode == 0, demo.stderr[-2000:]
    assert "error against the truth" in demo.stdout
    assert (work / "demo" / "poses.csv").stat().st_size > 0 and (work / "demo" / "demo_track.png").exists()
