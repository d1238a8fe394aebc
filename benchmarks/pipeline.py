"""Live latency, where it goes, and replay throughput of the host pipeline, on the virtual board.

1. Latency: a virtual board (`magloc vboard` in its own process: real firmware under the MicroPython
   unix port, emulated chips, behind a pty, its clock charged with the CPU time an RP2040 would take)
   runs the built-in 4×5 layout in real time at its full cycle rate (20 sensors, 400 kHz). The same
   loop as `magloc run` (``run_live``) reads, decodes, aligns, tracks and writes each pose to a CSV file,
   in a process of its own (as `magloc run` is).
   Latency = from the read that delivered a frame's last byte to its pose being written. Printed:
   median and p99 (the first 50 poses of a run, its cold start, left out), p99's ratio to the cycle
   period (goal: ≤ 25 %) by the board's clock (the period the board runs at, its CPU time charged:
   ~8.66 ms) and to the tighter bus-only cycle of the layout's settings (the rate a board without CPU
   cost would reach, 7.10 ms for the 4×5 board).
2. Stages: each pose's time split into read -> taken up by the loop (the wait between the reader
   and the loop: a thread hand-off or none), decode, align, solve, write; and the part of it the
   loop's thread did not run (wall minus its CPU time: the OS ran something else, or another thread
   held the GIL). Printed: median and p99 of each and its share of the mean latency, over all poses
   and over the slowest 1 % (the tail).
3. ``--compare REV``: the same live runs with the loop of git revision REV (its host/src, from
   `git archive`), taking turns with this tree's, ``--rounds`` times each, on the same board: the
   before and after measured side by side. ``--magnets 2``: the live runs with two magnets (a second
   board, two paths; the layout's two named magnets tracked jointly) beside one. ``--wait``: this
   tree's loop waiting by sleeping, by spinning (`--wait spin`: the core never idles, and the last
   frame's path is rehearsed every millisecond so its code and data stay in the caches,
   magloc.live.rehearsal), hybrid (`magloc run`'s default: sleeping until shortly before the next
   frame is due, spinning from there, magloc.live.pacing), or each of them (the default), taking
   turns; ``both`` is sleep and spin, ``all`` adds spinning without the rehearsals, to show what they
   buy. Each prints the CPU the loop's process used, as a share of one core. The loop's thread runs as
   `magloc run` runs it (``--priority auto``, the default: at real-time priority where this user may
   have it, magloc.live.priority, but not for spin); ``--priority normal`` or ``realtime`` (root or
   RLIMIT_RTPRIO) runs every wait at that priority, ``both`` at each, taking turns, and prints the ratio
   of the two.
4. Replay throughput: the recording made during (1) replayed through the same pipeline as fast as
   possible (`magloc replay`), in cycles per second and as a ratio to real time (the board's rate).
5. The live view's cost to the tracker (`--view`), same board, same loop, the modes taking turns
   ``--rounds`` times for --view-seconds each: no view (the baseline); view served, no browser; a
   WebSocket client in another process that reads every frame (the server's share); a headless
   Chromium showing the page (this machine has no GPU: the page paints with Canvas 2D, at most 15 times
   a second), the same page painting every frame (``?fps=30``) and told to draw in 3D (``?draw=3d``:
   WebGL rendered in software); a stalled client. Each of this
   tree's loops runs with the server as `--view` runs it (a process of its own) and in the loop's
   process (as before magloc.view.process). Printed: latency median and p99 of each, and their ratios
   to the baseline.

Usage: python benchmarks/pipeline.py [--seconds S] [--rounds N] [--magnets K] [--compare REV]
                                     [--wait sleep|hybrid|spin|both|each|all]
                                     [--priority auto|normal|realtime|both]
                                     [--view-seconds S | --no-view]
"""

import argparse
import gc
import inspect
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "host" / "src"))

STAGES = ("wait for the loop", "decode", "align", "solve", "write")
# The first poses of a run are its cold start (a global search, first calls into numpy and scipy): they
# are left out of every figure, which are the steady state's.
WARMUP = 50
# Two magnets: the default of `magloc vboard --magnets 2` and `magloc demo --magnets 2`.
TWO_PATHS = ("circle:-20,-20,25:12", "circle:20,20,25:12")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=10.0, help="each live run (default 10, x --rounds)")
    ap.add_argument("--rounds", type=int, default=3, help="turns of each comparison (default 3)")
    ap.add_argument("--magnets", type=int, default=1, choices=(1, 2), help="2: also two magnets live, beside one")
    ap.add_argument("--compare", metavar="REV", help="also the live loop of git revision REV, taking turns")
    ap.add_argument(
        "--nice",
        type=int,
        metavar="N",
        help="also this tree's loop at niceness N (below 0 needs root): how much of the tail is the OS running "
        "other processes on the shared cores",
    )
    ap.add_argument(
        "--wait",
        choices=("sleep", "hybrid", "spin", "both", "each", "all"),
        default="each",
        help="how this tree's loop waits for a frame (`magloc run --wait`); each (default): sleep, hybrid and spin, "
        "taking turns; both: sleep and spin; all: also spinning without the rehearsals",
    )
    ap.add_argument(
        "--priority",
        choices=("auto", "normal", "realtime", "both"),
        default="auto",
        help="the loop's thread as `magloc run` runs it (auto, the default: real-time priority where permitted, "
        "but not for --wait spin), at normal priority, at real-time priority (`magloc run --priority realtime`: "
        "SCHED_FIFO, needs root or RLIMIT_RTPRIO), or both of the last two, taking turns",
    )
    ap.add_argument("--view-seconds", type=float, default=5.0, help="each view comparison run (default 5)")
    ap.add_argument("--no-view", action="store_true", help="leave out the view comparison")
    ap.add_argument(
        "--view-modes",
        default="all",
        help="the view modes to run, comma-separated from: "
        + ", ".join(m for _, m in _MODES if m)
        + ", or chromium?QUERY for the page with other options (default all; no view, the baseline, always runs)",
    )
    ap.add_argument("--child", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        return _child(json.loads(args.child))
    from magloc.device import flash as flashing
    from magloc.layout import MagnetSpec, dump_layout
    from magloc.live.priority import why_not_real_time

    why = why_not_real_time()
    if args.priority in ("realtime", "both") and why is not None:
        sys.exit(f"--priority {args.priority}: {why}")
    layout = flashing.resolve_layout(None)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        tree = str(ROOT / "host" / "src")
        waits = {
            "both": ("sleep", "spin"),
            "each": ("sleep", "hybrid", "spin"),
            "all": ("sleep", "hybrid", "spin", "bare"),
        }
        srcs = {}
        for w in waits.get(args.wait, (args.wait,)):
            if w == "sleep":
                srcs["this tree"] = tree + "@wait=sleep"
            elif w == "bare":
                srcs["this tree, spin, no rehearsal"] = tree + "@wait=spin@rehearse=0"
            else:
                srcs[f"this tree, {w}"] = tree + f"@wait={w}"
        if args.priority == "auto":
            srcs = {n: s + "@priority=auto" for n, s in srcs.items()}
        elif args.priority != "normal":
            rt = {f"{n}, real-time": s + "@priority=realtime" for n, s in srcs.items()}
            srcs = rt if args.priority == "realtime" else {**srcs, **rt}
        if args.compare:
            srcs = {f"{args.compare}": _archive(args.compare, tmp / "before"), **srcs}
        base = next(n for n in srcs if n.startswith("this tree"))  # the recording, the replay, the comparison
        if args.nice is not None:
            # niceness orders only normal threads: this design's loop runs at normal priority
            srcs[f"nice {args.nice}"] = srcs[base].split("@priority=")[0] + f"@nice={args.nice}@priority=normal"
        modes = _view_modes(args.view_modes)
        n_view = 0 if args.no_view else len(modes) * len(_view_designs(srcs))
        # the boards' lifetime: every run, a view run's start-up (a browser's) included, and some slack
        total = args.rounds * (len(srcs) * (args.seconds + 2) * args.magnets + n_view * (args.view_seconds + 6)) + 300
        boards = {1: _board(tmp / "vb1", None, total)}
        lay_files = {1: None}
        if args.magnets == 2:
            lay2 = layout.replace(magnets=tuple(MagnetSpec(layout.moment, name=n) for n in ("m1", "m2")))
            lay_files[2] = str(tmp / "two.toml")
            dump_layout(lay2, lay_files[2])
            boards[2] = _board(tmp / "vb2", lay_files[2], total, TWO_PATHS)
        try:
            ports = {k: _port(b) for k, b in boards.items()}
            runs = {(name, k): [] for name in srcs for k in boards}
            for r in range(args.rounds):
                for k in boards:
                    for j, (name, src) in enumerate(srcs.items()):
                        out = tmp / f"poses-{r}-{k}-{j}.csv"
                        rec = str(tmp / "live.mlrec") if (r, k, name) == (0, 1, base) else None
                        runs[(name, k)].append(
                            _run_child(src, ports[k], lay_files[k], args.seconds, out=str(out), record=rec)
                        )
            view_rows = (
                {}
                if args.no_view
                else view_cost(
                    _view_designs(srcs),
                    ports[1],
                    args.view_seconds,
                    args.rounds,
                    modes,
                )
            )
        finally:
            for b in boards.values():
                b.terminate()
                b.wait(10)
        bus_s = _bus_cycle_s(layout)
        print(
            f"live, {args.rounds} runs of {args.seconds:g} s each taking turns; period = the board's own cycle "
            f"(its clock, CPU time charged); bus-only cycle of these settings {bus_s * 1e3:.2f} ms"
        )
        if args.priority == "auto":
            # what `magloc run --priority auto` does for each wait: the "priority:" line of each says
            print(
                "priority auto (as `magloc run`): "
                + (f"normal for every wait, {why}" if why else "real-time where the loop sleeps, normal for spin")
            )
        p99s = {}
        for (name, k), rs in runs.items():
            res = _pool(rs)
            p99s[(name, k)] = res["p99"]
            print(
                f"  {name:<10} {k} magnet{'s' if k > 1 else ' '}: {res['cycles']} cycles in {res['elapsed']:.1f} s "
                f"({res['cycles'] / res['elapsed']:.1f} Hz), period {res['period'] * 1e3:.2f} ms; solved "
                f"{res['solved']}, skipped {res['skipped']}, lost {res['lost']}; latency median "
                f"{res['p50'] * 1e3:.2f} ms, p99 {res['p99'] * 1e3:.2f} ms = {res['p99'] / res['period']:.1%} of the "
                f"period, {res['p99'] / bus_s:.1%} of the bus-only cycle (goal <= 25 %); runs' p99 "
                + ", ".join(f"{x * 1e3:.2f}" for x in res["p99_runs"])
                + " ms"
            )
            print(f"    CPU: the loop's process used {res['cpu'] / res['elapsed']:.0%} of a core")
            print(f"    priority: {res['priority']}")
            if res["pacing"]:
                pc = res["pacing"]
                print(
                    f"    hybrid: {pc['caught']} cycles came while it spun for them, {pc['missed']} while it slept "
                    f"({pc['caught'] / max(pc['caught'] + pc['missed'], 1):.1%} caught); learned period "
                    f"{pc['period_ms']:.2f} ms, lead {pc['lead_ms']:.2f} ms (the last run's)"
                )
            if res["rehearsals"]:
                per = res["rehearsals"] / max(res["solved"], 1)
                print(f"    rehearsals while waiting: {res['rehearsals']} ({per:.1f} a solved cycle)")
            if res["tracking"]:
                tr = res["tracking"]
                print(
                    f"    tracking: {tr['cold_starts']} cold starts, {tr['reacquisitions']} re-acquisitions, "
                    f"{tr['swaps']} identity swaps corrected"
                )
            n_gc, t_gc, max_gc, in_frames = res["gc"]
            print(
                f"    garbage collections: {n_gc}, {t_gc * 1e3:.1f} ms in all, the longest {max_gc * 1e3:.2f} ms; "
                + (f"{in_frames * 1e3:.1f} ms of them inside a frame" if res["stages"] is not None else "")
            )
            if res["stages"] is not None:
                _print_stages(res)
        for name in srcs:
            if (name, 2) in p99s:
                print(f"  {name}: p99 two magnets / one = {p99s[(name, 2)] / p99s[(name, 1)]:.2f}x (goal <= 2x)")
        if args.compare:
            for k in boards:
                for name in (n for n in srcs if n.startswith("this tree")):
                    old, new = p99s[(args.compare, k)], p99s[(name, k)]
                    print(
                        f"  {k} magnet(s): p99 {old * 1e3:.2f} ms ({args.compare}) -> {new * 1e3:.2f} ms ({name}), "
                        f"{new / old:.2f}x"
                    )
        for other in ("spin", "hybrid"):
            if ("this tree", 1) in p99s and (f"this tree, {other}", 1) in p99s:
                for k in boards:
                    sleep, x = p99s[("this tree", k)], p99s[(f"this tree, {other}", k)]
                    print(f"  {k} magnet(s): p99 --wait {other} / --wait sleep = {x / sleep:.2f}x")
        for name in srcs:
            if name.endswith(", real-time") and (name[: -len(", real-time")], 1) in p99s:
                for k in boards:
                    normal, rt = p99s[(name[: -len(", real-time")], k)], p99s[(name, k)]
                    print(f"  {k} magnet(s): p99 {name} / normal priority = {rt / normal:.2f}x")
        if ("this tree, spin, no rehearsal", 1) in p99s:
            for k in boards:
                bare, spin = p99s[("this tree, spin, no rehearsal", k)], p99s[("this tree, spin", k)]
                print(f"  {k} magnet(s): p99 spin with rehearsals / without = {spin / bare:.2f}x")
        from magloc.live.pipeline import Localizer, Pipeline
        from magloc.live.replay import replay

        period = _pool(runs[(base, 1)])["period"]
        n, dt = replay(tmp / "live.mlrec", Pipeline(Localizer(layout), newest_only=False))
        print(
            f"replay: {n} cycles in {dt:.2f} s = {n / dt:,.0f} cycles/s, {n / dt * period:.1f}x real time "
            f"(board {1 / period:.1f} Hz)"
        )
        for design, rows in view_rows.items():
            base = rows[0]
            print(
                f"live view cost, {design} (latency frame arrival -> pose written, same board, the modes taking turns; "
                "goal: Chromium p99 <= 1.1x no view):"
            )
            for name, p50, p99, note in rows:
                print(
                    f"  {name:<34} median {p50 * 1e3:5.2f} ms ({p50 / base[1]:4.2f}x)  p99 {p99 * 1e3:5.2f} ms "
                    f"({p99 / base[2]:4.2f}x){note}"
                )
    return 0


def _board(root, layout, seconds, paths=None):
    """A `magloc vboard` process (its own, as a real board is a separate device: in this process its
    pty bridge thread would compete with the pipeline for the GIL)."""
    cmd = [sys.executable, "-m", "magloc", "vboard", "--dir", str(root), "--seconds", str(seconds)]
    if layout:
        cmd += ["--layout", layout]
    if paths:
        cmd += [x for p in paths for x in ("--path", p)] + ["--steps", "400", "--rate", "50"]
    else:
        cmd += ["--steps", "20000", "--rate", "1000", "--axis", "tangent"]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, cwd=ROOT)


def _port(proc) -> str:
    port = proc.stdout.readline().strip()
    if not port:
        sys.exit("the virtual board did not start")
    return port


def _archive(rev: str, dest: Path) -> str:
    """REV's host/src in ``dest`` (git archive): its loop, run by the same harness."""
    dest.mkdir(parents=True)
    tar = subprocess.run(["git", "archive", rev, "host/src"], cwd=ROOT, capture_output=True, check=True).stdout
    subprocess.run(["tar", "-x", "-C", str(dest)], input=tar, check=True)
    return str(dest / "host" / "src")


def _bus_cycle_s(layout) -> float:
    from magloc.device.timing import cycle_us
    from magloc.studies.settings import n_channels

    mlx, freq = layout.array["mlx"], int(layout.array["i2c"]["freq"])
    return cycle_us(layout.n_sensors, n_channels(layout), mlx["osr"], mlx["dig_filt"], freq=freq) * 1e-6


def _run_child(src, port, layout, seconds, out=None, record=None, view=None):
    # the design's options, "@NAME=VALUE" after its source tree, in any order
    src, *opts = re.split(r"@(?=(?:view|priority|nice|rehearse|wait)=)", src)
    opts = dict(o.split("=", 1) for o in opts)
    view_in, priority, nice = opts.get("view"), opts.get("priority"), opts.get("nice")
    rehearse, wait = opts.get("rehearse"), opts.get("wait")
    spec = {"src": src, "port": port, "layout": layout, "seconds": seconds, "out": out, "record": record}
    spec["nice"] = int(nice) if nice else None
    spec["priority"] = priority or None  # None: the loop's default (normal; a revision before has only that)
    spec["wait"] = wait or None  # None: the loop's default (a revision before --wait has only that)
    spec["rehearse"] = None if not rehearse else rehearse == "1"  # None: the loop's default
    spec["view"] = view
    spec["view_in"] = view_in or None  # "thread": the server in the loop's process (before the view's own)
    env = dict(os.environ, PYTHONPATH=src)
    p = subprocess.run(
        [sys.executable, __file__, "--child", json.dumps(spec)], capture_output=True, text=True, env=env, cwd=ROOT
    )
    if p.returncode != 0:
        sys.exit(f"a live run failed: {p.stderr[-2000:]}")
    return json.loads(p.stdout.splitlines()[-1])


def _child(spec) -> int:
    """One live run in this process, with ``spec["src"]``'s magloc; its figures as one JSON line."""
    if spec["nice"] is not None:
        os.nice(spec["nice"])  # PermissionError below 0 without root: the run fails, saying so
    sys.path.insert(0, spec["src"])
    for m in [m for m in sys.modules if m == "magloc" or m.startswith("magloc.")]:
        del sys.modules[m]
    import magloc

    assert Path(magloc.__file__).resolve().is_relative_to(Path(spec["src"]).resolve()), magloc.__file__
    from magloc.device import flash as flashing
    from magloc.live.loop import LiveStats, run_live
    from magloc.live.pipeline import Localizer, Pipeline
    from magloc.live.sinks import PoseSink
    from magloc.wire.recording import RecordingWriter

    layout = flashing.resolve_layout(spec["layout"])
    pipe = Pipeline(Localizer(layout), newest_only=True)
    try:
        stats = LiveStats(quiet=True, stages=True)
    except TypeError:  # a revision without the stage figures
        stats = LiveStats(quiet=True)
    view = None
    if spec["view"]:
        view = _ViewMode(spec["view"], layout, pipe, spec["view_in"])
    t_us = []
    gc_pauses = []  # (perf_counter at the start, seconds) of every collection during the run
    gc_t0 = [0.0]

    def on_gc(phase, info):
        if phase == "start":
            gc_t0[0] = time.perf_counter()
        else:
            gc_pauses.append((gc_t0[0], time.perf_counter() - gc_t0[0]))

    gc.callbacks.append(on_gc)
    sinks = [PoseSink(spec["out"], live=True)] if spec["out"] else []
    rec = RecordingWriter(spec["record"]) if spec["record"] else None
    extra = {}
    if view is not None and "after_cycle" in inspect.signature(run_live).parameters:
        extra["after_cycle"] = getattr(view.view, "pump", None)  # the loop feeds the view's process
    if spec["priority"]:
        extra["priority"] = spec["priority"]
    cpu0 = time.process_time()
    try:
        counts = run_live(
            spec["port"],
            pipe,
            sinks=sinks,
            recorder=rec,
            seconds=spec["seconds"],
            stats=stats,
            on_pose=lambda r, d: t_us.append(r.t_us),
            log=lambda m: None,
            **({"wait": spec["wait"]} if spec["wait"] else {}),
            **({"rehearse": spec["rehearse"]} if spec["rehearse"] is not None else {}),
            **extra,
        )
    finally:
        cpu = time.process_time() - cpu0
        for s in sinks:
            s.close()
        if rec is not None:
            rec.close()
        notes = view.finish() if view is not None else None
        gc.callbacks.remove(on_gc)
    st = getattr(stats, "stages", None)
    warm = min(WARMUP, len(stats.latency) // 4)  # a short run (the view's 1 s smoke test) keeps 3/4
    # a collection inside a frame: between its read and its pose written (the stage times say when)
    frames = [(s[0], s[5]) for s in list(st)[warm:]] if st is not None else []
    starts = np.array([a for a, _ in frames])
    inside = 0.0
    for t, d in gc_pauses:
        k = np.searchsorted(starts, t) - 1
        if k >= 0 and t < frames[k][1]:
            inside += d
    out = {
        "latency": list(stats.latency)[warm:],
        "period": float(np.median(np.diff(np.array(t_us)))) * 1e-6,
        "cycles": counts["alignment"]["cycles"],
        "elapsed": counts["elapsed"],
        "cpu": cpu,
        "solved": counts["solved"],
        "skipped": counts["skipped"],
        "lost": counts["alignment"]["gap_cycles"],
        "stages": None if st is None else [_stage_row(s) for s in list(st)[warm:]],
        "tracking": counts.get("tracking"),
        "rehearsals": counts.get("rehearsals", 0),
        "pacing": counts.get("pacing"),
        "priority": counts.get("priority", "normal"),
        "gc": [len(gc_pauses), sum(d for _, d in gc_pauses), max((d for _, d in gc_pauses), default=0.0), inside],
        "view": notes,
    }
    print(json.dumps(out))
    return 0


def _stage_row(s):
    """(wait, decode, align, solve, write, not run) s from the loop's times (see LiveStats.stages)."""
    t_read, t_got, t_dec, t_al, t_sol, t_wr, cpu = s
    return [t_got - t_read, t_dec - t_got, t_al - t_dec, t_sol - t_al, t_wr - t_sol, max(t_wr - t_got - cpu, 0.0)]


def _pool(rs):
    lat = np.concatenate([np.asarray(r["latency"], float) for r in rs])
    st = [r["stages"] for r in rs if r["stages"]]
    return {
        "p50": float(np.median(lat)),
        "p99": float(np.percentile(lat, 99)),
        "p99_runs": [float(np.percentile(r["latency"], 99)) for r in rs],
        "period": float(np.median([r["period"] for r in rs])),
        "stages": np.concatenate([np.asarray(s, float) for s in st]) if st else None,
        **{
            k: sum(r.get(k, 0) for r in rs)
            for k in ("cycles", "elapsed", "solved", "skipped", "lost", "rehearsals", "cpu")
        },
        "gc": [sum(r["gc"][0] for r in rs), sum(r["gc"][1] for r in rs), max(r["gc"][2] for r in rs)]
        + [sum(r["gc"][3] for r in rs)],
        "priority": rs[-1].get("priority", "normal"),
        "pacing": None
        if not rs[0].get("pacing")
        else {
            "caught": sum(r["pacing"]["caught"] for r in rs),
            "missed": sum(r["pacing"]["missed"] for r in rs),
            "period_ms": rs[-1]["pacing"]["period_ms"] or float("nan"),
            "lead_ms": rs[-1]["pacing"]["lead_ms"] or float("nan"),
        },
        "tracking": None
        if not rs[0].get("tracking")
        else {k: sum(r["tracking"][k] for r in rs) for k in ("cold_starts", "reacquisitions", "swaps")},
    }


def _print_stages(res) -> None:
    a = res["stages"]
    total = a[:, :5].sum(1)
    tail = total >= np.percentile(total, 99)
    own = a[:, :5].sum(1) - a[:, 5]
    print(
        f"    the loop's own time (latency minus its thread not running): median {np.median(own) * 1e3:.2f} ms, "
        f"p99 {np.percentile(own, 99) * 1e3:.2f} ms"
    )
    print(f"    {'stage':<34} median     p99   share of mean   share in the slowest 1 %")
    for j, name in enumerate((*STAGES, "(of those: the loop's thread not running)")):
        col = a[:, j]
        print(
            f"    {name:<34} {np.median(col) * 1e3:5.3f} {np.percentile(col, 99) * 1e3:7.3f} ms "
            f"{col.mean() / total.mean():8.1%} {col[tail].mean() / total[tail].mean():18.1%}"
        )


class _ViewMode:
    """A view server beside the child's pipeline and the client a mode asks for. The server runs as
    `magloc run --view` runs it (in a process of its own where the tree has magloc.view.process), or in
    the loop's process (``where="thread"``, and any tree before the view's own process)."""

    def __init__(self, mode, layout, pipe, where=None):
        from magloc.view.server import ViewServer
        from magloc.view.slot import LatestSlot

        try:
            from magloc.view.process import ViewProcess
        except ImportError:  # a revision before it
            ViewProcess = None
        if ViewProcess is not None and where != "thread":
            self.view = ViewProcess(LatestSlot(), layout, counts=pipe.counts)
        else:
            self.view = ViewServer(LatestSlot(), layout, counts=pipe.counts)
        self.view.start()
        pipe.tap = self.view.tap
        self.proc = self.sock = self.tmp = None
        chromium = shutil.which("chromium") or "/usr/bin/chromium"
        if mode.startswith("chromium"):
            self.tmp = tempfile.mkdtemp()
            url = self.view.url + mode[len("chromium") :]  # the page's options (?draw=3d, ?fps=N)
            self.proc = subprocess.Popen(
                [
                    chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                    "--no-first-run", "--disable-background-networking", "--disable-component-update",
                    "--disable-sync", f"--user-data-dir={self.tmp}", url,
                ],
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )  # fmt: skip
        elif mode == "reader":
            # Another process that reads and parses every frame: the server's side of a browser,
            # without a browser's rendering on these same cores.
            self.proc = subprocess.Popen([sys.executable, "-c", _READER, self.view.url], stdout=subprocess.DEVNULL)
        elif mode == "stalled":
            self.sock = _stalled_client(self.view)
        elif mode == "busy":
            # No page: a process using the CPU a browser showing it uses (Chromium painting the flat
            # page: about a quarter of a core here), in bursts at the display rate.
            self.proc = subprocess.Popen([sys.executable, "-c", _BUSY], stdout=subprocess.DEVNULL)
        if mode not in ("served", "busy"):
            deadline = time.monotonic() + 30
            while not self._clients() and time.monotonic() < deadline:
                time.sleep(0.1)
            time.sleep(0.5)

    def _clients(self) -> int:
        c = self.view.clients
        return c if isinstance(c, int) else len(c)  # the view's process reports a count; the server has the set

    def finish(self):
        time.sleep(0.3)  # the view's process reports its counters a few times a second
        c = self.view.clients
        sent = self.view.sent if isinstance(c, int) else sum(x.sent for x in c)
        notes = [self.view.frames_built, sent]
        if self.proc is not None:
            self.proc.terminate()
            self.proc.wait(10)
        if self.sock is not None:
            self.sock.close()
        self.view.stop()
        if self.tmp is not None:
            shutil.rmtree(self.tmp, ignore_errors=True)
        return notes


def _stalled_client(view) -> socket.socket:
    """A same-origin WebSocket client that completes the handshake and then never reads."""
    s = socket.create_connection(("127.0.0.1", view.port))
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    host = f"127.0.0.1:{view.port}"
    s.sendall(
        (
            f"GET /ws HTTP/1.1\r\nHost: {host}\r\nOrigin: http://{host}\r\nUpgrade: websocket\r\n"
            "Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n"
        ).encode()
    )
    return s


_READER = """
import asyncio, json, sys, aiohttp
async def main(url):
    async with aiohttp.ClientSession() as s:
        async with s.ws_connect(url + "ws", headers={"Origin": url.rstrip("/")}) as ws:
            async for m in ws:
                json.loads(m.data)
asyncio.run(main(sys.argv[1]))
"""

_BUSY = """
import time
while True:
    t = time.perf_counter()
    while time.perf_counter() - t < 0.0083:
        pass
    time.sleep(0.025)
"""

_MODES = (
    ("no view", None),
    ("served, no browser", "served"),
    ("a client reading every frame", "reader"),
    ("Chromium showing the page", "chromium"),
    ("Chromium, the page drawn in 3D", "chromium?draw=3d"),
    ("Chromium, painting every frame", "chromium?fps=30"),
    ("stalled client", "stalled"),
    ("no page; a process busy 25 % of a core", "busy"),
)


def _view_designs(srcs: dict) -> dict:
    """The loops the view is measured beside: each wait of this tree with the view as `--view` runs it
    (its own process) and with the server in the loop's process (as before), and a --compare revision."""
    out = {}
    for name, src in srcs.items():
        if "@nice=" in src or "@rehearse=" in src:
            continue
        out[name] = src
        if name.startswith("this tree"):
            out[f"{name}, view server in the loop's process"] = src + "@view=thread"
    return out


def _view_modes(spec: str) -> tuple:
    """The ``_MODES`` that ``--view-modes`` names (the baseline, no view, always first)."""
    if spec == "all":
        return _MODES
    names = {m for _, m in _MODES if m}
    asked = [x.strip() for x in spec.split(",") if x.strip()]
    unknown = [x for x in asked if x not in names and not x.startswith("chromium?")]
    if unknown:
        choose = ", ".join(sorted(names))
        sys.exit(f"--view-modes: unknown {', '.join(unknown)}; choose from {choose} or chromium?QUERY")
    known = {m: name for name, m in _MODES}
    return (_MODES[0], *((known.get(m, f"Chromium, the page with {m[len('chromium') :]}"), m) for m in asked))


def view_cost(srcs, port, seconds, rounds=3, modes=_MODES):
    """``{design: rows (name, p50 s, p99 s, note)}`` for the live view comparison (module docstring, 5).

    The modes (and designs) take turns, ``rounds`` times ``seconds`` each, so that a change in the
    machine's load (2 shared cores) falls on all of them alike; each mode's latencies are pooled over
    its rounds."""
    has_chromium = Path(shutil.which("chromium") or "/usr/bin/chromium").exists()
    lat = {(d, m): [] for d in srcs for m, _ in modes}
    notes = {(d, m): [0, 0] for d in srcs for m, _ in modes}  # frames built, frames sent
    for _ in range(rounds):
        for name, mode in modes:
            if mode and mode.startswith("chromium") and not has_chromium:
                continue
            for design, src in srcs.items():
                r = _run_child(src, port, None, seconds, view=mode)
                lat[(design, name)] += r["latency"]
                if r["view"]:
                    notes[(design, name)] = [a + b for a, b in zip(notes[(design, name)], r["view"], strict=True)]
    out = {}
    for design in srcs:
        rows = []
        for name, mode in modes:
            if not lat[(design, name)]:
                rows.append((name, float("nan"), float("nan"), "  (skipped: no chromium)"))
                continue
            a = np.array(lat[(design, name)])
            note = f"  ({notes[(design, name)][0]} frames built, {notes[(design, name)][1]} sent)" if mode else ""
            rows.append((name, float(np.median(a)), float(np.percentile(a, 99)), note))
        out[design] = rows
    return out


if __name__ == "__main__":
    sys.exit(main())
