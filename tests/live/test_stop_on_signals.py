"""Ctrl-C and SIGTERM end `run`, `record` and `replay` at a clean point (magloc.live.loop.stop_on_signals),
and a signal that lands while the loop waits on its stop flag never deadlocks it."""

import os
import signal
import threading
import time

import pytest

from magloc.live.loop import SignalStop, stop_on_signals

pytestmark = pytest.mark.skipif(not hasattr(signal, "SIGTERM") or os.name != "posix", reason="POSIX signals")


def _signal_soon(sig, after=0.02):
    t = threading.Timer(after, os.kill, (os.getpid(), sig))
    t.start()
    return t


def test_a_signal_during_a_wait_ends_it_at_once_every_time():
    # The replay's real-time pacing waits on the stop flag between every two pieces of a cycle: a
    # SIGTERM lands inside that wait nearly always. (threading.Event.set() from the handler could
    # deadlock there, on the lock the interrupted wait held.)
    for _ in range(30):
        with stop_on_signals() as stop:
            assert isinstance(stop, SignalStop)
            _signal_soon(signal.SIGTERM, 0.005)
            t0 = time.monotonic()
            while not stop.wait(0.003):  # short waits, as the replay's
                assert time.monotonic() - t0 < 2.0, "the SIGTERM was not seen"
            assert time.monotonic() - t0 < 0.2


def _second_ctrl_c():
    with stop_on_signals() as stop:
        os.kill(os.getpid(), signal.SIGINT)
        assert stop.wait(1.0) and stop.is_set()
        _signal_soon(signal.SIGINT)
        time.sleep(2.0)  # the second Ctrl-C interrupts at once, whatever the loop is doing


def test_a_second_signal_interrupts_and_the_old_handlers_come_back():
    before = signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        _second_ctrl_c()
    assert time.monotonic() - t0 < 1.5
    assert (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)) == before


def test_the_stop_flag_waits_its_timeout_and_another_thread_may_set_it():
    stop = SignalStop()
    t0 = time.monotonic()
    assert stop.wait(0.12) is False
    assert 0.12 <= time.monotonic() - t0 < 0.5
    threading.Timer(0.05, stop.set).start()
    t0 = time.monotonic()
    assert stop.wait(5.0) is True
    assert time.monotonic() - t0 < 0.05 + SignalStop.SLICE + 0.2
    assert stop.wait(0) is True
