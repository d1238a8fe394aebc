"""Faults end to end on the virtual board: what the user sees, what data is kept.

Each scenario runs the real `magloc run` (a subprocess) against a virtual board (real firmware
under the MicroPython unix port, emulated chips, behind a pty) and then checks the files it left:
the recording is decoded (every record whole? as many cycles as the summary said?) and the poses
CSV is parsed (every row whole?). Printed: one table row per scenario, scenario -> what the user
saw -> data kept. The slow-consumer row also gives the RSS growth of `run` while its stdout is not
read (the issue measured about 75 KB/s before the queues were bounded).

The full-disk scenario mounts a 64 kB tmpfs (root only; the row says "skipped" otherwise).

Usage: python benchmarks/faults.py [--seconds S]
"""

from __future__ import annotations

import argparse
import contextlib
import os
import pty
import random
import re
import signal
import subprocess
import sys
import tempfile
import threading
import time
import tty
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "host" / "src"))

from magloc.live.sinks import LIVE_COLUMNS  # noqa: E402
from magloc.vboard.board import VirtualBoard  # noqa: E402
from magloc.wire.align import CycleAligner  # noqa: E402
from magloc.wire.framing import FrameDecoder  # noqa: E402
from magloc.wire.recording import iter_chunks  # noqa: E402


@dataclass
class Outcome:
    """One scenario: the command's exit code and stderr, and what its files hold."""

    name: str
    rc: int | None = None
    err: str = ""
    saw: str = ""
    kept: str = ""
    facts: dict = field(default_factory=dict)


def start_run(*args, stdout=subprocess.DEVNULL):
    """`magloc run ARGS` in its own process (stderr captured as text)."""
    return subprocess.Popen(
        [sys.executable, "-m", "magloc", "run", *map(str, args)],
        cwd=ROOT,
        stdout=stdout,
        stderr=subprocess.PIPE,
        text=True,
    )


def finish(p, timeout=40.0) -> tuple[int, str]:
    try:
        _, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        p.kill()
        _, err = p.communicate()
        err += "\n(benchmark: killed after the timeout)"
    return p.returncode, err


def wait_rows(path: Path, n: int, timeout: float = 20.0) -> None:
    """Wait until the poses file has ``n`` lines (the run is tracking)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if path.exists() and path.read_text().count("\n") >= n:
            return
        time.sleep(0.1)


def recording_facts(path: Path) -> dict:
    """Bytes, cycles and damaged records of a recording (as `magloc decode` would count them)."""
    if not path.exists():
        return {"exists": False}
    problems: list = []
    dec, al = FrameDecoder(), CycleAligner()
    n = 0
    for t_ns, chunk in iter_chunks(path, report=problems.append):
        n += len(chunk)
        al.push(dec.feed(chunk), t_ns * 1e-9)
    return {"exists": True, "bytes": n, "cycles": al.counters["cycles"], "torn": len(problems)}


def csv_facts(path: Path) -> dict:
    """Rows and torn rows (wrong column count, or no final newline) of a poses CSV."""
    if not path.exists():
        return {"exists": False}
    text = path.read_text()
    rows = [r for r in text.splitlines() if r and not r.startswith("#")][1:]
    torn = sum(len(r.split(",")) != len(LIVE_COLUMNS) for r in rows) + int(bool(text) and not text.endswith("\n"))
    return {"exists": True, "rows": len(rows), "torn": torn}


def summary_number(err: str, pattern: str) -> int | None:
    m = re.search(pattern, err)
    return int(m.group(1)) if m else None


def describe_saw(rc, err) -> str:
    lines = [ln.removeprefix("magloc: ") for ln in err.splitlines() if ln.strip()]
    if "Traceback" in err:
        return f"exit {rc}, a TRACEBACK"
    if not lines:
        return f"exit {rc}, nothing"
    summ = next((ln for ln in lines if ln.startswith("summary:")), None)
    msg = next(
        (
            ln
            for ln in lines
            if any(k in ln for k in ("disk full", "in use", "no HELLO", "reconnected", "already exists", "board event"))
        ),
        None,
    )
    parts = [f"exit {rc}"]
    if msg:
        parts.append(f'"{msg[:70]}"')
    if summ:
        parts.append(f'"{summ[:60]}..."')
    restarts = summary_number(err, r"restarts (\d+)")
    if restarts:
        parts.append(f"summary counts {restarts} board restart(s)")
    nw = re.search(r"not written: (\d+) poses", err)
    if nw:
        parts.append(f"{nw.group(1)} poses counted as not written")
    return ", ".join(parts)


def describe_kept(rec: dict, csv: dict, summary_cycles: int | None) -> str:
    out = []
    if rec.get("exists"):
        same = (
            ""
            if summary_cycles is None
            else (" = summary" if rec["cycles"] == summary_cycles else " (summary differs)")
        )
        out.append(f"recording {rec['bytes']} B, {rec['cycles']} cycles{same}, {rec['torn']} torn records")
    if csv.get("exists"):
        out.append(f"CSV {csv['rows']} rows, {csv['torn']} torn")
    return "; ".join(out) or "no files (none were created)"


def run_scenario(name, vb_port, tmp: Path, action, *, seconds=None, extra=(), stdout=subprocess.DEVNULL) -> Outcome:
    """Start `run --record --out` on ``vb_port``, let ``action(proc)`` do the fault, collect the outcome."""
    d = tmp / name.replace(" ", "_")
    d.mkdir(exist_ok=True)
    rec, out = d / "r.mlrec", d / "p.csv"
    args = ["--port", vb_port, "--record", rec, "--quiet", *extra]
    if stdout is subprocess.DEVNULL:
        args += ["--out", out]
    if seconds is not None:
        args += ["--seconds", seconds]
    p = start_run(*args, stdout=stdout)
    facts = action(p, d) or {}
    rc, err = finish(p)
    o = Outcome(name, rc, err, facts=facts)
    o.facts["rec"] = recording_facts(rec)
    o.facts["csv"] = csv_facts(out) if stdout is subprocess.DEVNULL else facts.get("csv", {"exists": False})
    o.facts["summary_cycles"] = summary_number(err, r"summary: (\d+) cycles")
    o.saw = describe_saw(rc, err)
    o.kept = describe_kept(o.facts["rec"], o.facts["csv"], o.facts["summary_cycles"])
    return o


def _signal_after_rows(sig):
    def action(p, d):
        wait_rows(d / "p.csv", 100)
        p.send_signal(sig)

    return action


def scenario_sigint(vb, tmp):
    return run_scenario("SIGINT (Ctrl-C)", vb.port, tmp, _signal_after_rows(signal.SIGINT))


def scenario_sigterm(vb, tmp):
    return run_scenario("SIGTERM", vb.port, tmp, _signal_after_rows(signal.SIGTERM))


def scenario_killed_run(vb, tmp):
    return run_scenario("killed run (SIGKILL)", vb.port, tmp, _signal_after_rows(signal.SIGKILL))


def scenario_killed_board(vb, tmp, seconds):
    def action(p, d):
        wait_rows(d / "p.csv", 100)
        vb.reboot()  # the firmware process is killed and the board boots again (power cycle)

    return run_scenario("killed board (reboot)", vb.port, tmp, action, seconds=seconds)


def scenario_slow_consumer(vb, tmp, seconds):
    """stdout is a pipe nobody reads during the run; RSS sampled from /proc."""

    def action(p, d):
        rss = []
        t0 = time.monotonic()
        tracking = None  # when the recording appeared: the HELLO passed and the run tracks
        while p.poll() is None and time.monotonic() - t0 < seconds + 30:
            now = time.monotonic()
            if tracking is None and (d / "r.mlrec").exists():
                tracking = now
            with contextlib.suppress(OSError, ValueError, IndexError):  # IndexError: exited (no VmRSS)
                kb = Path(f"/proc/{p.pid}/status").read_text().split("VmRSS:")[1].split()[0]
                if tracking is not None:
                    rss.append((now - tracking, int(kb)))
            time.sleep(0.25)
        elapsed = time.monotonic() - t0
        got = p.stdout.read()
        rows = [r for r in got.splitlines() if r and not r.startswith("#")][1:]
        torn = sum(len(r.split(",")) != len(LIVE_COLUMNS) for r in rows)
        # RSS growth while the consumer is stalled, from 8 s after tracking began (the pipe and the
        # bounded queue of 512 rows are full after about 5 s) to 1 s before --seconds ends.
        half = [(t, k) for t, k in rss if 8.0 <= t <= seconds - 1.0]
        growth = (half[-1][1] - half[0][1]) / max(half[-1][0] - half[0][0], 1e-9) if len(half) > 1 else float("nan")
        return {"elapsed": elapsed, "csv": {"exists": True, "rows": len(rows), "torn": torn}, "rss_kb_s": growth}

    o = run_scenario("slow consumer (stdout unread)", vb.port, tmp, action, seconds=seconds, stdout=subprocess.PIPE)
    o.saw += f"; process ran {o.facts['elapsed']:.1f} s in all (start-up and exit included) for --seconds {seconds:g}"
    o.kept += f"; RSS growth {o.facts['rss_kb_s']:.1f} KB/s (before: ~75 KB/s)"
    return o


def scenario_full_disk(vb, tmp):
    d = tmp / "disk"
    d.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(d)], capture_output=True, text=True)
    if r.returncode != 0:
        return Outcome("full disk (64 kB tmpfs)", saw="skipped: cannot mount a tmpfs here", kept="-")
    try:
        p = start_run("--port", vb.port, "--record", d / "r.mlrec", "--out", d / "p.csv", "--seconds", 30, "--quiet")
        rc, err = finish(p)
        o = Outcome("full disk (64 kB tmpfs)", rc, err)
        o.facts = {"rec": recording_facts(d / "r.mlrec"), "csv": csv_facts(d / "p.csv"), "summary_cycles": None}
        o.saw = describe_saw(rc, err)
        o.kept = describe_kept(o.facts["rec"], o.facts["csv"], None)
        return o
    finally:
        subprocess.run(["umount", "-l", str(d)], check=False)


def scenario_two_readers(vb, tmp):
    d = tmp / "two"
    d.mkdir()
    first = start_run("--port", vb.port, "--out", d / "a.csv", "--quiet")
    try:
        wait_rows(d / "a.csv", 100)
        second = start_run("--port", vb.port, "--out", d / "b.csv", "--quiet")
        rc2, err2 = finish(second)
        first.send_signal(signal.SIGINT)
        rc1, err1 = finish(first)
    finally:
        first.kill()
    o = Outcome("two readers on one port", rc2, err2)
    lost = summary_number(err1, r"lost cycles: (\d+)")
    o.facts = {"first_rc": rc1, "first_lost": lost, "second_csv": (d / "b.csv").exists()}
    o.saw = "second: " + describe_saw(rc2, err2)
    o.kept = f"first run: exit {rc1}, {lost} cycles lost; second wrote no file: {not o.facts['second_csv']}"
    return o


def scenario_garbage(tmp):
    """A port that sends random bytes (a wrong device, a wrong baud rate)."""
    master, slave = pty.openpty()
    tty.setraw(slave)
    stop = threading.Event()
    rng = random.Random(7)

    def spew():
        while not stop.is_set():
            with contextlib.suppress(OSError):
                os.write(master, rng.randbytes(512))
            stop.wait(0.01)

    th = threading.Thread(target=spew, daemon=True)
    th.start()
    d = tmp / "garbage"
    d.mkdir()
    keep = d / "p.csv"
    keep.write_text("an older poses file\n")
    try:
        p = start_run("--port", os.ttyname(slave), "--out", keep, "--force", "--hello-timeout", 2, "--quiet")
        rc, err = finish(p)
    finally:
        stop.set()
        th.join(2)
        os.close(master)
        os.close(slave)
    o = Outcome("garbage on the port", rc, err)
    o.facts = {"kept_old": keep.read_text() == "an older poses file\n"}
    o.saw = describe_saw(rc, err)
    o.kept = f"existing --out left as it was: {o.facts['kept_old']}"
    return o


def all_scenarios(seconds: float = 4.0, slow_seconds: float = 20.0) -> list[Outcome]:
    out = []
    with tempfile.TemporaryDirectory(prefix="magloc-faults-") as t:
        tmp = Path(t)
        vb = VirtualBoard.create(tmp / "vb", None, "circle:0,0,40:30", realtime=True)
        with vb:
            out.append(scenario_killed_board(vb, tmp, seconds))
            out.append(scenario_killed_run(vb, tmp))
            out.append(scenario_sigint(vb, tmp))
            out.append(scenario_sigterm(vb, tmp))
            out.append(scenario_full_disk(vb, tmp))
            out.append(scenario_slow_consumer(vb, tmp, slow_seconds))
            out.append(scenario_two_readers(vb, tmp))
        out.append(scenario_garbage(tmp))
    return out


def table(rows: list[Outcome]) -> str:
    lines = ["| scenario | what the user saw | data kept |", "| --- | --- | --- |"]
    lines += [f"| {o.name} | {o.saw} | {o.kept} |" for o in rows]
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=4.0, help="length of the timed runs (default 4)")
    ap.add_argument(
        "--slow-seconds", type=float, default=20.0, help="length of the slow-consumer run (default 20; RSS from 8 s)"
    )
    args = ap.parse_args(argv)
    print(table(all_scenarios(args.seconds, args.slow_seconds)))


if __name__ == "__main__":
    main()
