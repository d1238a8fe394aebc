"""A virtual board in a process of its own (``VirtualBoard.start_in_child``, what ``magloc demo`` runs):
the port works, the truth stays with this process's object, and closing it stops the firmware and
removes the port."""

from __future__ import annotations

import os
import time
from pathlib import Path

import pytest

from magloc.layout import load_layout
from magloc.live.loop import LiveStats, run_live
from magloc.live.pipeline import Localizer, Pipeline


def _processes_in(root: Path) -> list[int]:
    """Processes whose working directory is under ``root`` (the firmware runs in the board's folder)."""
    out = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                if Path(os.readlink(d / "cwd")).is_relative_to(root):
                    out.append(int(d.name))
            except OSError:
                continue
    return out


def test_a_board_in_a_child_process_streams_and_stops(tmp_path, layout_file, make_vboard):
    if not Path("/proc/self/cwd").exists():
        pytest.skip("needs /proc to find the firmware's process")
    vb = make_vboard("vb", layout_file, "circle:0,0,40:30", realtime=True, noise_nt=0, start=False)
    vb.start_in_child()
    try:
        assert vb._child.pid != os.getpid() and vb._child.is_alive()
        assert vb._thread is None  # no bridge thread in this process
        assert Path(vb.port).exists()
        assert len(_processes_in(tmp_path / "vb")) == 1  # the firmware, started by the child
        with vb:  # entering does not start a second board here
            assert vb._thread is None
            pipe = Pipeline(Localizer(load_layout(layout_file)), newest_only=True)
            seen = []
            counts = run_live(
                vb.port,
                pipe,
                cycles=200,
                stats=LiveStats(quiet=True),
                log=lambda m: None,
                on_pose=lambda r, d: seen.append(r),
            )
        # leaving the block closed it once: the child is gone and this process's descriptors are closed
        assert vb._child is None and vb._wake_r == vb._wake_w == -1
        assert counts["alignment"]["cycles"] >= 200 and counts["converged"] >= 100, counts
        # the truth is this process's: the poses are where the path puts the magnet
        good = [r for r in seen if r.solution.status[0] > 0]
        p, _ = vb.truth_at(good[-1].t_us)
        assert abs(good[-1].solution.position[0] - p).max() < 0.005
    finally:
        vb.close()
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline and _processes_in(tmp_path / "vb"):
        time.sleep(0.1)
    assert _processes_in(tmp_path / "vb") == []  # the firmware stopped with the child
    assert not Path(vb.port).exists()  # and the port is gone
    assert vb._child is None
