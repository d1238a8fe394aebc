"""The live loop's own machinery (issue 23): the collector kept out of the frames, and the pose writer
that writes in the loop's thread without ever waiting for a slow reader."""

from __future__ import annotations

import fcntl
import gc
import os
import weakref

from magloc.live.loop import _Collector
from magloc.live.sinks import _RowWriter


class _Node:
    pass


def test_the_collector_is_off_inside_frozen_and_back_as_it_was_after():
    was = gc.isenabled()
    with _Collector() as col:
        assert not gc.isenabled()
        assert gc.get_freeze_count() > 1000  # the objects alive at the start are never scanned again
        col.settle()
        assert col.settled
    assert gc.isenabled() == was and gc.get_freeze_count() == 0


def test_between_frames_collects_cycles_once_the_threshold_is_reached():
    with _Collector() as col:
        dead = []
        for _ in range(gc.get_threshold()[0] + 100):  # cycles: only a collection frees them
            a = _Node()
            a.self = a
            dead.append(weakref.ref(a))
            del a
        assert all(r() is not None for r in dead)  # off: nothing collected by itself
        col.between_frames()
        assert all(r() is None for r in dead)
        assert gc.get_count()[0] < 50
        # below the threshold it does nothing (a frame's few objects cost no collection)
        b = _Node()
        b.self = b
        ref = weakref.ref(b)
        del b
        col.between_frames()
        assert ref() is not None


def test_row_writer_never_waits_keeps_lines_for_later_and_counts_what_it_drops():
    r, w = os.pipe()
    fcntl.fcntl(w, fcntl.F_SETPIPE_SZ, 4096)
    fh = os.fdopen(w, "wb")
    try:
        out = _RowWriter(fh, "pipe", maxsize=10)
        lines = [f"{i:04d}".ljust(99, "x") + "\n" for i in range(200)]  # 100 bytes each
        n = 0
        while not out._pending:  # until the pipe takes no more (a pipe full to select's eyes)
            out.put(lines[n])
            n += 1
        written_first = n - 1
        assert out.dropped == 0 and written_first >= 1
        for k in range(15):  # the reader is away: 10 wait, the rest are dropped; put returned each time
            out.put(lines[n + k])
        assert len(out._pending) == 10 and out.dropped == 15 - 9
        got = os.read(r, 1 << 16)
        assert got == "".join(lines[:written_first]).encode()
        got = b""
        for _ in range(100):  # the reader is back: each pump writes what the pipe takes, whole and in order
            out.pump()
            got += os.read(r, 1 << 16)
            if not out._pending:
                break
        assert got == "".join(lines[written_first : written_first + 10]).encode()
        out.close(timeout=0.1)
        assert out.dropped == 6 and out.failed == 0
    finally:
        fh.close()
        os.close(r)
