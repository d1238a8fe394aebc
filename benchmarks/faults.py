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
import stat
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


# The lines of stderr a row quotes: the message that says what went wrong.
_MESSAGES = ("disk full", "in use", "no HELLO", "reconnected", "already exists", "board event", "REPL")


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
            if any(
                k in ln
                for k in ("disk full", "in use", "no HELLO", "reconnected", "already exists", "board event", "REPL")
            )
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
    nw = re.search(r"not written: ([^;\n]*)", err)
    if nw:
        parts.append(f'"not written: {nw.group(1)}"')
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


# -- issue 21: what a careful user trips over ----------------------------------------------------------

DATA = ROOT / "tests" / "data"  # the virtual board's capture (filter 1) and the layout it ran
LAYOUT = ROOT / "host" / "src" / "magloc" / "data" / "grid4x5.toml"


def cli(*args, cwd=None, timeout=120.0) -> tuple[int, str, str]:
    """`magloc ARGS` to the end: exit code, stdout, stderr (exit None if it ran past ``timeout`` s and was killed,
    e.g. a view serving a page that never comes)."""
    try:
        p = subprocess.run(
            [sys.executable, "-m", "magloc", *map(str, args)],
            cwd=cwd or ROOT,
            capture_output=True,
            text=True,
            timeout=timeout,
        )
    except subprocess.TimeoutExpired as exc:
        err = exc.stderr.decode(errors="replace") if isinstance(exc.stderr, bytes) else exc.stderr or ""
        return None, "", err + f"\n(benchmark: still running after {timeout:g} s, killed)"
    return p.returncode, p.stdout, p.stderr


def quote(err: str, *keys: str, width: int = 90) -> str:
    """The first stderr line holding one of ``keys``, shortened, in quotes (or "nothing")."""
    lines = [ln.strip().removeprefix("magloc: ") for ln in err.splitlines() if ln.strip()]
    hit = next((ln for ln in lines if any(k in ln for k in keys)), None)
    if hit is None:
        return "nothing about it"
    return f'"{hit[:width]}{"..." if len(hit) > width else ""}"'


def scenario_negative_values(tmp):
    """Defect 1: `--at -45,-60,40`, `--axis -1,0,0` stopped with "expected one argument"."""
    rc, out, err = cli("crlb", "--layout", LAYOUT, "--at", "-45,-60,40", "--axis", "-1,0,0")
    row = out.strip().splitlines()[-1].split(",") if rc == 0 else []
    o = Outcome("negative option values (crlb --at -45,-60,40 --axis -1,0,0)", rc, err)
    o.facts = {"row": row[:6]}
    o.saw = f"exit {rc}" + (f", {quote(err, 'expected one argument')}" if rc else "")
    o.kept = f"the bound at ({', '.join(row[:3])}) mm, axis ({', '.join(row[3:6])})" if row else "nothing"
    return o


def scenario_special_outputs(vb, tmp):
    """Defect 2: solve onto a FIFO replaced it with a 0600 file; `run --out /dev/null` needed --force."""
    d = tmp / "special"
    d.mkdir()
    assert cli("simulate", "--layout", LAYOUT, "--path", "static:0,0,40", "--steps", 20, "--out", d / "s.csv")[0] == 0
    fifo = d / "poses.fifo"
    os.mkfifo(fifo)
    got = {}

    def read():
        with open(fifo, "rb") as fh:
            got["data"] = fh.read()

    th = threading.Thread(target=read, daemon=True)
    th.start()
    rc, _, err = cli("solve", "--layout", LAYOUT, "--samples", d / "s.csv", "--out", fifo)
    th.join(10)
    still = stat.S_ISFIFO(os.lstat(fifo).st_mode)
    old = os.umask(0o022)
    try:
        cli("solve", "--layout", LAYOUT, "--samples", d / "s.csv", "--out", d / "p.csv")
    finally:
        os.umask(old)
    mode = stat.S_IMODE(os.stat(d / "p.csv").st_mode) if (d / "p.csv").exists() else None
    p = start_run("--port", vb.port, "--out", "/dev/null", "--seconds", 2, "--quiet")
    rc2, err2 = finish(p)
    o = Outcome("special files as --out (a FIFO, /dev/null)", rc, err + err2)
    lines = got.get("data", b"").count(b"\n")
    o.facts = {"fifo_kept": still, "fifo_lines": lines, "mode": mode, "devnull_rc": rc2}
    o.saw = f"solve onto a FIFO: exit {rc}; `run --out /dev/null` without --force: exit {rc2}"
    o.kept = (
        f"the FIFO is still a FIFO: {still}, its reader got {lines} lines; a new file is mode "
        f"{'none' if mode is None else oct(mode)} under umask 022; /dev/null still a device: "
        f"{stat.S_ISCHR(os.stat('/dev/null').st_mode)}"
    )
    return o


def scenario_other_settings(vb, tmp):
    """Defect 3: a layout of another OSR gave converged poses and only a noise warning."""
    d = tmp / "osr"
    d.mkdir()
    other = d / "osr1.toml"
    other.write_text(LAYOUT.read_text().replace("osr = 0", "osr = 1"))
    p = start_run("--port", vb.port, "--layout", other, "--out", d / "p.csv", "--seconds", 5, "--quiet")
    rc, err = finish(p)
    rc2, _, err2 = cli("replay", DATA / "circle_4x5.bin", "--layout", d / "osr1.toml", "--quiet", "--out", d / "q.csv")
    o = Outcome("a layout of another OSR (run, replay)", rc, err + err2)
    o.facts = {"replay_rc": rc2, "files": sorted(x.name for x in d.iterdir())}
    o.saw = f"run: exit {rc}, {quote(err, 'other settings')}; replay: exit {rc2}"
    o.kept = f"no poses file: {o.facts['files'] == ['osr1.toml']}"
    return o


def scenario_other_pitch(tmp):
    """Defect 3: a layout of another pitch than the one the recording was made with."""
    from magloc.layout import dump_layout, load_layout
    from magloc.wire.recording import RecordingWriter

    d = tmp / "pitch"
    d.mkdir()
    rec = d / "r.mlrec"
    with RecordingWriter(rec, layout=str(DATA / "grid4x5.toml")) as w:  # as `run --record --layout` writes it
        w.write((DATA / "circle_4x5.bin").read_bytes())
    lay = load_layout(DATA / "grid4x5.toml")
    dump_layout(lay.replace(positions=lay.positions * 25 / 30), d / "pitch25.toml")
    rc, _, err = cli("replay", rec, "--layout", d / "pitch25.toml", "--quiet", "--out", d / "p.csv")
    o = Outcome("replay with a layout of another pitch (25 mm, recorded at 30 mm)", rc, err)
    o.facts = {"named": "was recorded with" in err}
    o.saw = f"exit {rc}, {quote(err, 'was recorded with', width=120)}"
    o.kept = "the poses (the user was told which layout the recording names)"
    return o


def scenario_background_with_magnet(tmp):
    """Defect 3: `calibrate background --recording` averaged a circling magnet in without a word."""
    out = tmp / "bg.toml"
    rec = ["--layout", DATA / "grid4x5.toml", "--recording", DATA / "circle_4x5.bin"]
    rc, _, err = cli("calibrate", "background", *rec, "--out", out)
    o = Outcome("calibrate background of a recording with the magnet", rc, err)
    o.facts = {"written": out.exists()}
    o.saw = f"exit {rc}, {quote(err, 'a magnet is in', width=110)}"
    o.kept = f"background file written: {out.exists()}"
    return o


def scenario_truth_time_base(tmp):
    """Defect 3: `view REC --truth T.csv` with a truth 100 s off held its last row (a 50 mm error)."""
    text = (DATA / "circle_4x5_truth.csv").read_text().splitlines()
    keep = [r for r in text if not r[:1].isdigit()]
    rows = [r.split(",") for r in text if r[:1].isdigit()]
    other = tmp / "truth_other_clock.csv"
    other.write_text("\n".join(keep + [",".join([f"{float(r[0]) + 100:.6f}", *r[1:]]) for r in rows]) + "\n")
    rc, _, err = cli("view", DATA / "circle_4x5.bin", "--layout", DATA / "grid4x5.toml", "--truth", other, timeout=30)
    o = Outcome("view REC --truth on another clock", rc, err)
    o.facts = {"served": "view: http" in err}
    o.saw = f"exit {rc}, {quote(err, 'the truth covers', width=110)}"
    o.kept = f"page served: {o.facts['served']}"
    return o


def scenario_other_calibration(vb, tmp):
    """Defect 3: `run --calibration` from another set-up gave 0 poses and no cause in the summary."""
    d = tmp / "cal"
    d.mkdir()
    sim = ["simulate", "--layout", LAYOUT, "--path", "grid:-30,30,4:-30,30,4:25,45,2", "--steps", 32]
    cli(*sim, "--offset", 20, "--seed", 3, "--out", d / "s.csv", "--truth", d / "t.csv")
    cli("calibrate", "--layout", LAYOUT, "--samples", d / "s.csv", "--truth", d / "t.csv", "--out", d / "cal.toml")
    p = start_run("--port", vb.port, "--calibration", d / "cal.toml", "--out", d / "p.csv", "--seconds", 3, "--quiet")
    rc, err = finish(p)
    o = Outcome("run --calibration from another set-up", rc, err)
    o.facts = {"named": "is the calibration from this set-up" in err, "csv": csv_facts(d / "p.csv")}
    o.saw = f"exit {rc}, {quote(err, 'is the calibration', width=120)}"
    o.kept = describe_kept({}, o.facts["csv"], None)
    return o


def scenario_readme_simulate_solve(tmp):
    """Defect 4: simulate --earth default --offset 2, then solve: every frame refused, blaming the magnets."""
    d = tmp / "readme"
    d.mkdir()
    sim = ["simulate", "--layout", LAYOUT, "--path", "circle:0,0,40:30", "--axis", "tangent", "--steps", 100]
    cli(*sim, "--filter", 4, "--earth", "default", "--offset", 2, "--out", d / "s.csv")
    rc, _, err = cli("solve", "--layout", LAYOUT, "--samples", d / "s.csv", "--out", d / "p.csv")
    rc2, _, err2 = cli("solve", "--layout", LAYOUT, "--samples", d / "s.csv", "--fit-background", "--out", d / "q.csv")
    rows = (d / "q.csv").read_text().splitlines()[2:] if rc2 == 0 else []
    poses = [r for r in rows if r.split(",")[11:12] == ["1"]]  # converged = 1
    o = Outcome("simulate with the Earth's field and offsets, then solve", rc, err)
    o.facts = {
        "named": "uniform field" in err and "--fit-background" in err,
        "blamed_magnets": "number of magnets" in err,
        "poses_suggested": len(poses),
    }
    o.saw = f"exit {rc}, {quote(err, 'in most frames', width=120)}"
    o.kept = f"with --fit-background as suggested: {len(poses)} of 100 frames a pose"
    return o


def scenario_repl(vb, tmp):
    """Defect 6: a board left at the REPL; `run --seconds 3` exited 0 with 0 cycles and no message (with 8 s:
    "no HELLO ... flash it", where a reset would do). Now `run` soft-resets it and tracks."""
    import serial

    from magloc.wire import protocol as P

    with serial.Serial(vb.port, 115200, timeout=0.1) as s:
        s.write(P.frame(P.encode_command(P.REPL, 0x0101)))  # as `magloc flash --stay` leaves it
        time.sleep(1.0)
        s.read(1 << 16)
    d = tmp / "repl"
    d.mkdir()
    p = start_run("--port", vb.port, "--seconds", 4, "--out", d / "p.csv", "--quiet")
    rc, err = finish(p)
    o = Outcome("board left at the REPL (run --seconds 4)", rc, err)
    o.facts = {
        "named": "at the MicroPython REPL" in err,
        "cycles": summary_number(err, r"summary: (\d+) cycles"),
        "csv": csv_facts(d / "p.csv"),
    }
    o.saw = f"exit {rc}, {quote(err, 'REPL', width=100)}"
    o.kept = f"tracked after the soft reset: {o.facts['cycles']} cycles; " + describe_kept({}, o.facts["csv"], None)
    return o


def scenario_record_dev_full(vb, tmp):
    """Defect 7: `--record /dev/full` printed only the error line and left an empty poses CSV."""
    d = tmp / "devfull"
    d.mkdir()
    p = start_run("--port", vb.port, "--record", "/dev/full", "--out", d / "p.csv", "--seconds", 5, "--quiet")
    rc, err = finish(p)
    o = Outcome("--record /dev/full", rc, err)
    o.facts = {"csv_left": (d / "p.csv").exists(), "summary": "summary:" in err, "disk_full": "disk full" in err}
    o.saw = describe_saw(rc, err)
    o.kept = f"poses CSV left behind: {o.facts['csv_left']}"
    return o


def scenario_view_sigterm(tmp):
    """Defect 8: `view REC` ended on SIGTERM without its summary (SIGINT printed it)."""
    try:
        import aiohttp
    except ModuleNotFoundError:
        return Outcome("view REC, then SIGTERM", saw="skipped: the view extra (aiohttp) is not installed", kept="-")
    import asyncio

    p = subprocess.Popen(
        [sys.executable, "-m", "magloc", "view", str(DATA / "circle_4x5.bin"), "--layout", str(DATA / "grid4x5.toml")]
        + ["--quiet"],
        cwd=tmp,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    lines: list = []
    reader = threading.Thread(target=lambda: lines.extend(iter(p.stderr.readline, "")), daemon=True)
    reader.start()

    def wait_for(text, seconds):
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline and p.poll() is None and text not in "".join(lines):
            time.sleep(0.05)
        return text in "".join(lines)

    async def page(url):  # a page connects: the replay runs, then the view holds its last frame
        async with aiohttp.ClientSession() as s, s.ws_connect(url + "ws", headers={"Origin": url[:-1]}) as ws:
            await ws.receive(timeout=10)
            await asyncio.get_running_loop().run_in_executor(None, wait_for, "the source ended", 30)

    try:
        if wait_for("view: http", 30):
            url = re.search(r"view: (http://\S+) ", "".join(lines)).group(1)
            asyncio.run(asyncio.wait_for(page(url), 60))
    except (TimeoutError, OSError, aiohttp.ClientError) as exc:
        lines.append(f"(benchmark: {exc!r})\n")
    p.send_signal(signal.SIGTERM)
    try:
        p.wait(timeout=20)
    except subprocess.TimeoutExpired:
        p.kill()
        p.wait()
        lines.append("(benchmark: killed after the timeout)\n")
    reader.join(5)
    p.stderr.close()
    err = "".join(lines)
    o = Outcome("view REC, then SIGTERM", p.returncode, err)
    o.facts = {"summary_cycles": summary_number(err, r"summary: (\d+) cycles")}
    o.saw = describe_saw(p.returncode, err)
    o.kept = "nothing to keep (no --out)"
    return o


def scenario_duplicate_wiring(tmp):
    """Defect 9: two sensors on one mux channel and address passed crlb and failed only at flash."""
    block = "id = 5\nposition = [-15.0, -30.0, 0.0]\nchannel = 1\naddress = 0x0D\n"
    dup = tmp / "dup.toml"
    dup.write_text(LAYOUT.read_text().replace(block, block.replace("channel = 1", "channel = 0")))
    rc, _, err = cli("crlb", "--layout", dup, "--at", "0,0,40")
    o = Outcome("a layout with two sensors on one channel and address (crlb)", rc, err)
    o.saw = f"exit {rc}, {quote(err, 'both wired', width=110)}"
    o.kept = "nothing written"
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
            out.append(scenario_special_outputs(vb, tmp))
            out.append(scenario_other_settings(vb, tmp))
            out.append(scenario_other_calibration(vb, tmp))
            out.append(scenario_record_dev_full(vb, tmp))
            out.append(scenario_repl(vb, tmp))
        out.append(scenario_garbage(tmp))
        out.append(scenario_negative_values(tmp))
        out.append(scenario_other_pitch(tmp))
        out.append(scenario_background_with_magnet(tmp))
        out.append(scenario_truth_time_base(tmp))
        out.append(scenario_view_sigterm(tmp))
        out.append(scenario_readme_simulate_solve(tmp))
        out.append(scenario_duplicate_wiring(tmp))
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
