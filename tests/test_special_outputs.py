"""Outputs onto special files (issue 21, defect 2): devices, FIFOs, symlinks, ``-`` and the umask.

Whole-file outputs (``solve``, ``replay``, ``calibrate --out``) are written to a temporary file and
renamed over the target; done to a FIFO, a device or a symlink that replaced it with a regular file
of mode 0600 (as root, ``--out /dev/null`` would have replaced the system's /dev/null). Now only a
regular file (or a new one) is written atomically; a device, a FIFO, ``/dev/fd/N`` and ``-`` are
written through; a symlink is followed to its target; a new file gets the user's umask.
"""

from __future__ import annotations

import contextlib
import os
import stat
import threading
from pathlib import Path

import pytest

from magloc.atomicio import atomic_output, check_new, open_stream, write_text_atomic
from magloc.cli import main
from magloc.device.flash import DEFAULT_LAYOUT
from magloc.errors import InputError

DATA = Path(__file__).resolve().parent / "data"


@pytest.fixture(scope="module")
def samples(tmp_path_factory):
    d = tmp_path_factory.mktemp("special")
    argv = ["simulate", "--layout", str(DEFAULT_LAYOUT), "--path", "static:0,0,40", "--steps", "4"]
    assert main([*argv, "--out", str(d / "s.csv"), "--truth", str(d / "t.csv")]) == 0
    return d / "s.csv"


@contextlib.contextmanager
def umask(mask):
    old = os.umask(mask)
    try:
        yield
    finally:
        os.umask(old)


class Reader(threading.Thread):
    """Reads a FIFO (or a pipe's read end) to its end."""

    def __init__(self, path=None, fd=None):
        super().__init__(daemon=True)
        self.path, self.fd, self.data = path, fd, b""
        self.start()

    def run(self):
        with open(self.path if self.fd is None else self.fd, "rb") as fh:
            self.data = fh.read()

    def result(self) -> bytes:
        self.join(10)
        assert not self.is_alive(), "the FIFO's writer never closed it"
        return self.data


def solve(samples, out):
    return main(["solve", "--layout", str(DEFAULT_LAYOUT), "--samples", str(samples), "--out", str(out)])


def test_solve_onto_a_fifo_writes_through(tmp_path, samples):
    fifo = tmp_path / "poses.fifo"
    os.mkfifo(fifo)
    reader = Reader(fifo)
    assert solve(samples, fifo) == 0
    text = reader.result().decode()
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)  # still a FIFO, not a regular file
    assert text.count("\n") >= 5 and "t,x,y,z" in text
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


def test_solve_onto_dev_fd_writes_through(samples):
    """``--out >(wc -l)``: the shell passes /dev/fd/N (it said "folder /dev/fd does not exist")."""
    r, w = os.pipe()
    reader = Reader(fd=r)
    try:
        assert solve(samples, f"/dev/fd/{w}") == 0
    finally:
        os.close(w)
    assert b"t,x,y,z" in reader.result()


def test_replay_onto_a_fifo_writes_through(tmp_path):
    fifo = tmp_path / "poses.fifo"
    os.mkfifo(fifo)
    reader = Reader(fifo)
    argv = ["replay", str(DATA / "circle_4x5.bin"), "--layout", str(DATA / "grid4x5.toml"), "--quiet"]
    assert main([*argv, "--out", str(fifo)]) == 0
    assert reader.result().count(b"\n") > 100
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)


def test_a_symlink_is_followed_to_its_target(tmp_path, samples):
    target = tmp_path / "real" / "poses.csv"
    target.parent.mkdir()
    target.write_text("old\n")
    link = tmp_path / "link.csv"
    link.symlink_to(target)
    assert solve(samples, link) == 0
    assert link.is_symlink() and os.readlink(link) == str(target)
    assert "t,x,y,z" in target.read_text()


@pytest.mark.skipif(os.geteuid() != 0, reason="mknod needs root")
def test_calibrate_background_onto_a_character_device(tmp_path, samples):
    """A copy of /dev/null (same device numbers) in tmp_path stands for /dev/null itself."""
    dev = tmp_path / "null"
    os.mknod(dev, stat.S_IFCHR | 0o666, os.stat("/dev/null").st_rdev)
    argv = ["calibrate", "background", "--layout", str(DEFAULT_LAYOUT), "--samples", str(samples)]
    assert main([*argv, "--out", str(dev)]) == 0
    st = os.lstat(dev)
    assert stat.S_ISCHR(st.st_mode) and st.st_rdev == os.stat("/dev/null").st_rdev


def test_new_files_get_the_umask(tmp_path, samples):
    with umask(0o022):
        assert solve(samples, tmp_path / "p.csv") == 0
        write_text_atomic(tmp_path / "x.toml", "a = 1\n")
    assert stat.S_IMODE(os.stat(tmp_path / "p.csv").st_mode) == 0o644
    assert stat.S_IMODE(os.stat(tmp_path / "x.toml").st_mode) == 0o644
    with umask(0o077):
        write_text_atomic(tmp_path / "y.toml", "a = 1\n")
    assert stat.S_IMODE(os.stat(tmp_path / "y.toml").st_mode) == 0o600


def test_a_replaced_file_keeps_its_mode(tmp_path):
    p = tmp_path / "cal.toml"
    p.write_text("old\n")
    os.chmod(p, 0o640)
    write_text_atomic(p, "new\n")
    assert p.read_text() == "new\n" and stat.S_IMODE(os.stat(p).st_mode) == 0o640


def test_a_failed_write_through_is_still_an_error_and_a_regular_file_is_kept(tmp_path):
    p = tmp_path / "keep.csv"
    p.write_text("old\n")
    # The failure must come from inside the open output: the with block is what is tested.
    with pytest.raises(RuntimeError, match="late failure"), atomic_output(p) as fh:  # noqa: PT012
        fh.write("half")
        raise RuntimeError("late failure")
    assert p.read_text() == "old\n"


def test_dash_is_standard_output(capsys):
    write_text_atomic("-", "to stdout\n")
    assert capsys.readouterr().out == "to stdout\n"


def test_streams_write_through_to_devices_without_force(tmp_path):
    """`run --out /dev/null` needed --force; a device is not a file that could be destroyed."""
    check_new("/dev/null", force=False)
    with open_stream("/dev/null", force=False) as fh:
        fh.write("x\n")
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)
    p = tmp_path / "exists.csv"
    p.write_text("old\n")
    with pytest.raises(InputError, match="already exists"):
        check_new(p, force=False)
    link = tmp_path / "link.csv"
    link.symlink_to(p)
    with pytest.raises(InputError, match="already exists"):  # a link to a regular file: the file is what counts
        check_new(link, force=False)
