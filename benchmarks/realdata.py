"""Real recordings: calibrate with `--fit auto`, solve held-out frames, score them against the truth.

(1) The public permatracks recording (41 sensors of two kinds, an optical tracker's truth; not in this
    repository: --permatracks DIR, else the folder MAGLOC_PERMATRACKS names, else the developers' data
    folder beside the checkout, as tests/realdata/test_permatracks.py finds it): imported with
    `magloc import`, calibrated on the even rows, solved on the odd rows, exactly the commands of
    docs/realdata.md. Printed beside the baseline of offsets alone (`--fit offset`), measured in the
    same run: median, p90, gross errors (> 10 mm), frames without a pose, RMS error / reported σ, and
    RMS error / the Cramér-Rao bound with the noise the calibration measured. Then the same with the
    truth turned 90° about z and moved 300 mm (the calibration must not depend on the truth's frame):
    its median's ratio to the first.
(2) With --recording LAYOUT S1.csv T1.csv [S2.csv T2.csv ...]: another recording of samples and truth
    files (as `magloc solve` and `magloc calibrate` read them). One pair: calibrated on the even rows,
    solved on the odd; several: leave one file out, pooled. Out of the box too: each file solved with
    the layout alone and with the background of its frames without the magnet (truth rows left empty).

    .venv/bin/python benchmarks/realdata.py [--permatracks DIR] [--recording L S T ...] [--quick]

--quick skips the turned truth. Goals (issue 20): permatracks median <= 1.0 mm, p90 <= 4 mm, <= 5 gross,
<= 3 without a pose, the turned truth within 5 %, RMS error / reported σ within 0.7-1.5.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from magloc.cli import main
from magloc.evaluate import score_files
from magloc.layout import load_layout
from magloc.localize.calibration.result import apply_calibration, load_calibration
from magloc.localize.fit.crlb import crlb
from magloc.tables import read_samples, read_truth, row_mask, write_samples, write_truth

ROOT = Path(__file__).resolve().parents[1]
# Must match tests/realdata/test_permatracks.py (DATA).
PERMATRACKS = Path(os.environ.get("MAGLOC_PERMATRACKS", ROOT.parent / "shared" / "data" / "permatracks"))
PT_FILE = "result_6_6_6_3_150_correct_coordinate_system_corrected.csv"
PT_LAYOUT = ROOT / "docs" / "examples" / "permatracks.toml"


def magloc(*argv, quiet=True) -> tuple[int, str]:
    """Run one `magloc` command in this process; its stderr (returned) is shown only when it fails."""
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        code = main([str(a) for a in argv])
    if code != 0 or not quiet:
        sys.stderr.write(err.getvalue())
    return code, err.getvalue()


def bound_ratio(layout_path, cal_path, samples_path, truth_path, poses_path, rows) -> float:
    """RMS error of the held-out poses / RMS Cramér-Rao bound at their true poses, with the calibrated
    layout and the noise the calibration measured (the bound of the tracked point: the magnet's position
    bound and the axis bound times the tool's offset)."""
    layout = load_layout(layout_path)
    cal = load_calibration(cal_path, layout)
    _, lay = apply_calibration(layout, np.zeros((0, layout.n_sensors, 3)), cal)
    truth = read_truth(truth_path).take(rows)
    on = truth.present
    c, u = cal.frame.to_array(truth.position[on], truth.axis[on])
    b = crlb(lay, c, u, fit_background="background" in cal.fitted, group_background=True)
    lever = np.hypot(cal.frame.along, np.linalg.norm(cal.frame.across))
    bound = np.sqrt(b.position_rms**2 + (lever * b.angle_rms) ** 2) * 1e3
    sc = score_files(poses_path, truth_path, rows)
    return sc.rms / float(np.sqrt(np.mean(bound**2)))


def calibrate_and_solve(d: Path, name, layout, samples, truth, fit, rows_fit, rows_solve, solve_samples=None):
    """`calibrate` on ``samples``/``truth`` (their ``rows_fit``), then `solve` ``solve_samples`` (default the
    first samples file) at ``rows_solve``: (calibration, poses) paths or None, the calibration's seconds
    and its log."""
    cal, poses = d / f"{name}.toml", d / f"{name}.csv"
    t0 = time.monotonic()
    code, log = magloc(
        "calibrate",
        "--layout",
        layout,
        "--samples",
        *samples,
        "--truth",
        *truth,
        "--fit",
        fit,
        "--rows",
        rows_fit,
        "--out",
        cal,
    )
    took = time.monotonic() - t0
    if code != 0:
        return None, None, took, log
    code, _ = magloc(
        "solve",
        "--layout",
        layout,
        "--samples",
        solve_samples or samples[0],
        "--calibration",
        cal,
        "--rows",
        rows_solve,
        "--out",
        poses,
        "--no-progress",
    )
    return (cal if code == 0 else None), (poses if code == 0 else None), took, log


def chosen(log: str) -> str:
    for line in log.splitlines():
        if "chose " in line:
            return line.split("chose ", 1)[1].split(" (", 1)[0]
    return "-"


def permatracks(src: Path, quick: bool) -> None:
    print(f"== permatracks recording ({src / PT_FILE})")
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        s, t = d / "samples.csv", d / "truth.csv"
        code, _ = magloc("import", src / PT_FILE, "--layout", PT_LAYOUT, "--samples", s, "--truth", t)
        if code:
            raise SystemExit("import failed")
        F = len(read_truth(t).t)
        odd = row_mask("odd", F)
        results = {}
        for name, fit in (("offsets", "offset"), ("auto", "auto")):
            cal, poses, took, log = calibrate_and_solve(d, name, PT_LAYOUT, [s], [t], fit, "even", "odd")
            if poses is None:
                print(f"  --fit {fit}: failed")
                continue
            sc = score_files(poses, t, odd)
            results[name] = sc
            extra = f"; chose {chosen(log)}; calibrate {took:.1f} s" if fit == "auto" else ""
            print(f"  --fit {fit:<7} held-out (odd rows): {sc.line()}{extra}")
            if fit == "auto":
                r = bound_ratio(PT_LAYOUT, cal, s, t, poses, odd)
                print(f"    RMS error / Cramér-Rao bound with the measured noise: {r:.2f}")
        if "auto" in results and "offsets" in results:
            a, b = results["auto"], results["offsets"]
            print(f"  ratio to offsets alone: median {a.median / b.median:.3f}, p90 {a.p90 / b.p90:.3f}")
        if not quick and "auto" in results:
            tr = read_truth(t)
            Rz = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
            t2 = d / "truth_turned.csv"
            write_truth(t2, tr.t, tr.position @ Rz.T + [0.300, 0.0, 0.0], tr.axis @ Rz.T)
            _, poses, took, _ = calibrate_and_solve(d, "turned", PT_LAYOUT, [s], [t2], "auto", "even", "odd")
            if poses is None:
                print("  truth turned 90° about z, moved 300 mm: failed")
            else:
                sc = score_files(poses, t2, odd)
                print(f"  truth turned 90° about z, moved 300 mm: {sc.line()}")
                ratio = sc.median / results["auto"].median
                print(f"    ratio to the untouched truth: median {ratio:.3f} (goal 0.95-1.05)")
        if "auto" in results:
            a = results["auto"]
            ok = a.median <= 1.0 and a.p90 <= 4.0 and a.gross <= 5 and a.no_pose <= 3
            print(
                f"  goal: median <= 1.0 mm, p90 <= 4 mm, <= 5 gross, <= 3 without a pose; RMS error / σ 0.7-1.5: "
                f"{'met' if ok and 0.7 <= a.sigma_ratio <= 1.5 else 'NOT met'}"
            )


def recording(layout, pairs, quick: bool) -> None:
    print(f"== recording {' '.join(str(p) for p in pairs)}")
    samples, truths = pairs[0::2], pairs[1::2]
    lay = load_layout(layout)
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        scores = []
        if len(samples) == 1:
            F = len(read_truth(truths[0]).t)
            _, poses, took, log = calibrate_and_solve(d, "even", layout, samples, truths, "auto", "even", "odd")
            if poses is not None:
                scores.append(score_files(poses, truths[0], row_mask("odd", F)))
            print(f"  even/odd: chose {chosen(log)} in {took:.1f} s" if poses else f"  even/odd: refused\n{log}")
        else:
            for k in range(len(samples)):
                _, poses, took, log = _leave_out(d, k, layout, samples, truths)
                print(
                    f"  without {Path(samples[k]).name}: chose {chosen(log)} in {took:.1f} s"
                    if poses
                    else f"  without {Path(samples[k]).name}: refused\n{log}"
                )
                if poses is not None:
                    scores.append(score_files(poses, truths[k]))
        if scores:
            errs = _pooled(scores)
            print(f"  pooled held-out: {errs}")
        for k, (s, t) in enumerate(zip(samples, truths, strict=True)):
            print(f"  out of the box, {Path(s).name}: {_out_of_box(d, k, lay, layout, s, t)}")


def _leave_out(d, k, layout, samples, truths):
    train = [i for i in range(len(samples)) if i != k]
    return calibrate_and_solve(
        d,
        f"out{k}",
        layout,
        [samples[i] for i in train],
        [truths[i] for i in train],
        "auto",
        "all",
        "all",
        solve_samples=samples[k],
    )


def _pooled(scores) -> str:
    n = sum(s.frames for s in scores)
    return (
        f"{n} frames; medians by file {', '.join(f'{s.median:.2f}' for s in scores)} mm; "
        f"{sum(s.gross for s in scores)} gross, {sum(s.no_pose for s in scores)} without a pose"
    )


def _out_of_box(d, k, lay, layout, s, t) -> str:
    smp, tr = read_samples(s, lay), read_truth(t)
    plain = d / f"plain{k}.csv"
    magloc("solve", "--layout", layout, "--samples", s, "--out", plain, "--no-progress")
    out = f"layout alone: {score_files(plain, t).line()}"
    empty = ~tr.present
    if empty.any():
        bs, bg, poses = d / f"bg{k}.csv", d / f"bg{k}.toml", d / f"bgposes{k}.csv"
        write_samples(bs, smp.t[empty], smp.field[empty], lay.ids)
        magloc("calibrate", "background", "--layout", layout, "--samples", bs, "--out", bg)
        magloc("solve", "--layout", layout, "--samples", s, "--background", bg, "--out", poses, "--no-progress")
        out += (
            f"; with the background of its {int(empty.sum())} frames without the magnet: {score_files(poses, t).line()}"
        )
    return out


def run(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--permatracks", type=Path, default=PERMATRACKS, help="folder holding the permatracks CSV")
    ap.add_argument("--recording", nargs="+", metavar="L S T", help="a layout, then samples and truth files in pairs")
    ap.add_argument("--quick", action="store_true", help="skip the turned truth")
    args = ap.parse_args(argv)
    if (args.permatracks / PT_FILE).exists():
        permatracks(args.permatracks, args.quick)
    else:
        print(f"== permatracks recording: skipped, {args.permatracks / PT_FILE} is absent (give --permatracks DIR)")
    if args.recording:
        if len(args.recording) < 3 or len(args.recording) % 2 == 0:
            ap.error("--recording takes a layout, then samples and truth files in pairs")
        recording(args.recording[0], args.recording[1:], args.quick)
    return 0


if __name__ == "__main__":
    sys.exit(run())
