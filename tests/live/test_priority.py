"""``--priority``: the loop's thread at real-time priority (magloc.live.priority), against the real OS.

Where this user may raise a thread (root here and in CI), the tests raise one and check the kernel's
own answer; where a user may not, a child process gives up the right (RLIMIT_RTPRIO 0, and root's
capabilities with ``setuid``) and checks what it is told."""

import json
import os
import subprocess
import sys
import textwrap
import threading

import pytest

from magloc.errors import InputError, PermissionDeniedError
from magloc.live.priority import RT_PRIORITY, RealTime, why_not_real_time

pytestmark = pytest.mark.skipif(not hasattr(os, "sched_setscheduler"), reason="SCHED_FIFO is Linux's")
RESET = getattr(os, "SCHED_RESET_ON_FORK", 0)


def _in_thread(fn):
    """``fn()``'s result, run in a thread of its own (so the test's own thread is never raised)."""
    out = []
    t = threading.Thread(target=lambda: out.append(fn()))
    t.start()
    t.join()
    return out[0]


def test_normal_leaves_the_thread_as_it_is_and_a_bad_choice_is_refused():
    def run():
        before = (os.sched_getscheduler(0), os.sched_getparam(0).sched_priority)
        with RealTime("normal") as rt:
            inside = (os.sched_getscheduler(0), os.sched_getparam(0).sched_priority)
        return before, inside, rt.active, rt.text, rt.why

    before, inside, active, text, why = _in_thread(run)
    assert inside == before and before[0] == os.SCHED_OTHER
    assert (active, text, why) == (False, "normal", None)
    with pytest.raises(InputError, match=r"priority must be one of \['auto', 'normal', 'realtime'\]; .*'high'"):
        RealTime("high")


@pytest.mark.skipif(why_not_real_time() is not None, reason="this user may not raise a thread to real-time priority")
@pytest.mark.parametrize("choice", ["auto", "realtime"])
def test_the_thread_runs_under_sched_fifo_for_the_run_only_and_its_children_start_normal(choice):
    def run():
        with RealTime(choice) as rt:
            inside = (os.sched_getscheduler(0), os.sched_getparam(0).sched_priority)
            # a child (the view's process, a subprocess) is not raised with it: SCHED_RESET_ON_FORK
            child = subprocess.run(
                [sys.executable, "-c", "import os; print(os.sched_getscheduler(0))"],
                capture_output=True,
                text=True,
                check=True,
            ).stdout.strip()
        after = os.sched_getscheduler(0)
        return inside, child, after, rt.active, rt.text, rt.why

    (policy, prio), child, after, active, text, why = _in_thread(run)
    assert policy & ~RESET == os.SCHED_FIFO and prio == RT_PRIORITY
    assert int(child) == os.SCHED_OTHER
    assert after == os.SCHED_OTHER and active is False  # the old policy is back once the run ends
    assert text == f"real-time (SCHED_FIFO {RT_PRIORITY})" and why is None


def _as_unprivileged(limit: int) -> dict:
    """What RealTime says in a child that gave up the right to real-time priority but ``limit``."""
    code = textwrap.dedent(
        f"""
        import json, os, resource
        from magloc.errors import PermissionDeniedError
        from magloc.live.priority import RealTime, why_not_real_time
        try:
            resource.setrlimit(resource.RLIMIT_RTPRIO, ({limit}, {limit}))
        except ValueError as exc:  # above the hard limit, without CAP_SYS_RESOURCE (a container's root)
            print(json.dumps({{"skip": f"RLIMIT_RTPRIO cannot be set to {limit} here: {{exc}}"}}))
            raise SystemExit(0)
        if os.geteuid() == 0:  # root may do anything whatever the limit: become nobody, with no capabilities
            os.setgid(65534)
            os.setuid(65534)
        out = {{"probe": why_not_real_time()}}
        with RealTime("auto") as rt:
            out["auto"] = [rt.active, rt.text, rt.why, os.sched_getscheduler(0), os.sched_getparam(0).sched_priority]
        try:
            with RealTime("realtime") as rt:
                out["realtime"] = ["raised", rt.text]
        except PermissionDeniedError as exc:
            out["realtime"] = ["refused", str(exc), isinstance(exc, PermissionError)]
        print(json.dumps(out))
        """
    )
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout)
    if "skip" in out:
        pytest.skip(out["skip"])
    return out


def test_a_user_without_the_right_runs_normal_under_auto_and_is_told_why_under_realtime():
    out = _as_unprivileged(0)
    active, text, why, policy, _ = out["auto"]
    assert (active, text, policy) == (False, "normal", os.SCHED_OTHER)
    assert "not permitted for this user (RLIMIT_RTPRIO 0)" in why and "ulimit -r 10" in why
    assert out["probe"] == why  # why_not_real_time() says the same, before anything is raised
    kind, msg, is_permission = out["realtime"]
    assert kind == "refused" and is_permission
    assert msg.startswith("--priority realtime: real-time priority is not permitted") and "docs/running.md" in msg


def test_a_user_whose_limit_is_below_the_priority_gets_the_limit():
    # RLIMIT_RTPRIO 5 (below RT_PRIORITY): SCHED_FIFO at 5, the most this user may have
    out = _as_unprivileged(5)
    active, text, why, policy, prio = out["auto"]
    assert active and policy & ~RESET == os.SCHED_FIFO and prio == 5
    assert text == "real-time (SCHED_FIFO 5)" and why is None
    assert out["realtime"] == ["raised", "real-time (SCHED_FIFO 5)"]


def test_a_raised_thread_that_fails_still_gets_its_old_priority_back():
    if why_not_real_time() is not None:
        pytest.skip("this user may not raise a thread to real-time priority")

    def run():
        try:
            with RealTime("realtime"):
                raise PermissionDeniedError("inside")
        except PermissionDeniedError:
            pass
        return os.sched_getscheduler(0)

    assert _in_thread(run) == os.SCHED_OTHER


class _RefusingKernel:
    """``os.sched_setscheduler`` as Linux answers a user without ``CAP_SYS_NICE`` whose
    ``RLIMIT_RTPRIO`` is ``limit``: a real-time priority above it is refused (EPERM), any other
    request is taken. It records every request, and changes nothing."""

    def __init__(self, limit):
        self.limit, self.calls = limit, []

    def __call__(self, pid, policy, param):
        fifo = policy & ~RESET == os.SCHED_FIFO
        ok = not fifo or param.sched_priority <= self.limit
        self.calls.append((policy & ~RESET, param.sched_priority, ok))
        if not ok:
            raise PermissionError(1, "Operation not permitted")


@pytest.mark.parametrize("limit", [5, 0])
def test_the_limit_fallback_against_a_kernel_that_refuses_above_the_limit(monkeypatch, limit):
    # The real-kernel test above needs a hard RLIMIT_RTPRIO of 5, which this VM's root may not set
    # (no CAP_SYS_RESOURCE): here the kernel's refusal is simulated, so RealTime's own fallback runs.
    import magloc.live.priority as priority

    kernel = _RefusingKernel(limit)
    monkeypatch.setattr(os, "sched_setscheduler", kernel)
    monkeypatch.setattr(priority, "_rtprio_limit", lambda: limit)
    with RealTime("auto") as rt:
        inside = (rt.active, rt.text, rt.why)
    if limit:
        # refused at 10, raised at the limit, then put back to the thread's old policy
        assert inside == (True, "real-time (SCHED_FIFO 5)", None)
        assert kernel.calls[:2] == [(os.SCHED_FIFO, RT_PRIORITY, False), (os.SCHED_FIFO, 5, True)]
        assert kernel.calls[2][0] == os.sched_getscheduler(0) and len(kernel.calls) == 3
    else:
        # refused at 10, and with no limit to fall back to nothing more is asked; normal, saying why
        assert inside[:2] == (False, "normal") and "(RLIMIT_RTPRIO 0)" in inside[2]
        assert kernel.calls == [(os.SCHED_FIFO, RT_PRIORITY, False)]
        with pytest.raises(PermissionDeniedError, match=r"^--priority realtime: .*RLIMIT_RTPRIO 0"):
            RealTime("realtime").__enter__()
