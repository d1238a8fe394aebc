"""The live loop's rehearsal (``--wait spin``) runs the last frame's path again and changes nothing: the
poses, the counters and the outputs are those of a run without it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from magloc.layout import load_layout
from magloc.live.pipeline import Localizer, Pipeline
from magloc.live.rehearsal import Rehearsal
from magloc.live.sinks import PoseSink, pose_dicts
from magloc.wire.recording import iter_chunks

DATA = Path(__file__).resolve().parents[1] / "data"
LAYOUT = load_layout(DATA / "grid4x5.toml")
# reads of about a frame each, as a live port delivers them (the recording keeps 64 KiB chunks)
_BYTES = b"".join(c for _, c in iter_chunks(DATA / "circle_4x5.bin"))
CHUNKS = [_BYTES[i : i + 180] for i in range(0, 180 * 300, 180)]


def _track(motion, rehearse, tmp_path, log=None):
    pipe = Pipeline(Localizer(LAYOUT, motion=motion), newest_only=True)
    out = tmp_path / f"{motion}-{rehearse}.csv"
    sink = PoseSink(str(out), live=True)
    reh = Rehearsal(pipe, [sink], period=0.0, log=log) if rehearse else None
    poses = []
    for chunk in CHUNKS:
        for rec in pipe.feed(chunk):
            for d in pose_dicts(rec):
                sink.write(d)
            poses.append(rec.solution)
        if reh is not None:
            reh.note(chunk)
            reh.maybe_run()
            reh.maybe_run()
    sink.close()
    return pipe, poses, out.read_text(), reh


@pytest.mark.parametrize("motion", ["none", "cv"])
def test_rehearsals_change_no_pose_counter_or_output(motion, tmp_path):
    plain, want, text, _ = _track(motion, False, tmp_path)
    pipe, got, text2, reh = _track(motion, True, tmp_path)
    assert reh.runs >= 2 * (len(CHUNKS) - 10)  # two a chunk once the first cycle was solved
    assert len(got) == len(want) > 200
    for a, b in zip(got, want, strict=True):
        np.testing.assert_array_equal(a.position, b.position)
        np.testing.assert_array_equal(a.status, b.status)
        np.testing.assert_array_equal(a.chi2, b.chi2)
    assert _same_counts(pipe.counts(), plain.counts())
    assert text2 == text  # nothing written by a rehearsal (the latency column is not in these rows' values)


def _same_counts(a, b):
    return a.keys() == b.keys() and all(
        (a[k] == b[k]) or (isinstance(a[k], float) and np.isnan(a[k]) and np.isnan(b[k])) for k in a
    )


def test_a_failing_rehearsal_stops_the_rehearsals_and_nothing_else(tmp_path, monkeypatch):
    said = []
    plain, want, _, _ = _track("none", False, tmp_path)

    def broken(self):
        raise RuntimeError("no twin today")

    monkeypatch.setattr(Localizer, "twin", broken)
    pipe, got, _, reh = _track("none", True, tmp_path, log=said.append)
    assert reh.runs == 0
    assert said == ["warm-up rehearsals stopped (RuntimeError: no twin today); tracking goes on"]
    assert [int(s.status[0]) for s in got] == [int(s.status[0]) for s in want]
    np.testing.assert_array_equal(np.concatenate([s.position for s in got]), np.concatenate([s.position for s in want]))


def test_a_rehearsal_waits_for_its_period():
    pipe = Pipeline(Localizer(LAYOUT), newest_only=True)
    reh = Rehearsal(pipe, [], period=60.0)
    reh.maybe_run()  # nothing to rehearse yet
    for chunk in CHUNKS[:40]:
        pipe.feed(chunk)
        reh.note(chunk)
        reh.maybe_run()  # the period is a minute away
    assert reh.runs == 0 and pipe.solved > 0


def test_the_twin_shares_the_models_and_keeps_its_own_state():
    from magloc.live.thermal import LiveThermal

    drift = object()  # a thermal model is read, never changed, by a solve
    loc = Localizer(LAYOUT, thermal=LiveThermal(drift))
    pipe = Pipeline(loc, newest_only=True)  # gives the thermal model its aligner
    twin = loc.twin()
    assert twin.layout is loc.layout and twin.tracker.cold is loc.tracker.cold
    assert twin.tracker is not loc.tracker and twin.tracker._misfit is not loc.tracker._misfit
    assert twin.thermal is not loc.thermal  # its counters (cycles corrected, missing) are its own
    assert twin.thermal.thermal is drift and twin.thermal.aligner is pipe.aligner
