"""The host pipeline shared by ``magloc run`` and ``magloc replay``: bytes in, poses out.

``Pipeline.feed(chunk, ...)`` runs the decoder (SPEC §2), the cycle alignment (SPEC §6) and the
localizer in tracking mode, and returns one ``PoseRecord`` per solved cycle. A live run and a replay
of its recording call the same code with the same bytes, so they give the same poses (unless the
live run had to skip cycles because the solver fell behind; those are counted).
"""

from __future__ import annotations

import copy
import dataclasses
import time
from collections import Counter
from dataclasses import dataclass, field

import numpy as np

from magloc.errors import ProtocolError
from magloc.layout import Layout
from magloc.live.noisecheck import NoiseCheck
from magloc.live.report import BootCounter, ChipReport, no_pose_key, settings_differences
from magloc.localize.calibration.background import Background
from magloc.localize.calibration.result import Calibration, apply_calibration, user_frame
from magloc.localize.fit.joint import JointSolution
from magloc.localize.fit.solver import Solution
from magloc.localize.tracking.motion import MotionModel
from magloc.localize.tracking.multi import MultiTracker
from magloc.localize.tracking.tracker import Tracker
from magloc.wire import protocol as P
from magloc.wire.align import CycleAligner, SensorMap
from magloc.wire.framing import FrameDecoder

__all__ = ["FRAME_XTOL", "JOINT_XTOL", "Localizer", "Pipeline", "PoseRecord"]

#: The live tracker's stopping step, in standard deviations of the pose (see ``Localizer``): frame by
#: frame, and for joint fits and the motion filter (``magloc replay --smooth`` estimates its motion
#: model with the latter: cli/replay.py).
FRAME_XTOL = 0.15
JOINT_XTOL = 0.05


class Localizer:
    """Cycle fields (µT, sensor-id order) to poses, with background and calibration applied.

    Parameters
    ----------
    layout : Layout
    background : Background, optional
        Subtracted from every cycle (it holds the sensor offsets too).
    calibration : Calibration, optional
        Offsets, gains, position corrections and moment (see :mod:`magloc.localize.calibration.result`).
    fit_background : bool
        Estimate a uniform background per frame as well (3 more unknowns; 3 per sensor group when the
        layout names groups; for one magnet or K, with or without the motion filter).
    lost_factor : float
        Track-loss threshold, see :class:`magloc.localize.tracking.tracker.Tracker`.
    frame, point : str, optional
        Frame and point of the poses returned (see :func:`magloc.localize.calibration.result.user_frame`;
        default: the reference frame's tracked point when the calibration has a registration or tool).
    motion : {'none', 'cv'}
        ``'cv'``: the constant-velocity filter (:mod:`magloc.localize.tracking.motion`) with process noise ``model``.
        A layout with several (or named) magnets, or ``'cv'``, tracks with
        :class:`magloc.localize.tracking.multi.MultiTracker` and returns joint solutions.
    thermal : magloc.live.thermal.LiveThermal, optional
        The sensors' thermal drift, removed before the background and calibration.
    record : bool
        With ``'cv'``: the tracker keeps the filter's states for the smoother
        (:func:`magloc.localize.tracking.multi.smoothed_segments`; ``magloc replay --smooth``).
    """

    def __init__(
        self,
        layout: Layout,
        *,
        background: Background | None = None,
        calibration: Calibration | None = None,
        fit_background: bool = False,
        lost_factor: float = 3.0,
        frame: str | None = None,
        point: str | None = None,
        motion: str = "none",
        model: MotionModel | None = None,
        thermal=None,
        record: bool = False,
    ):
        self.layout = layout
        self.thermal = thermal  # magloc.live.thermal.LiveThermal or None: the drift removed first
        self.frame, self.point = frame, point
        self.frame_description = user_frame(None, calibration, frame, point)[1]
        self.background = background
        self.calibration = calibration
        _, corrected = apply_calibration(layout, np.zeros((1, layout.n_sensors, 3)), calibration, background)
        # xtol: stop once the next step is below this many standard deviations of the pose (the
        # solver's default 1e-3 is for certified fits). The pose is then that close to the frame's own
        # optimum, a fraction of its uncertainty. Frame by frame, 0.15 instead of 0.05 takes 2.3
        # trials per frame instead of 2.9 at the datasheet noise and the same RMS error (5.04 vs
        # 5.09 mm on a simulated circle, 1,500 frames; on the real permatracks recording, tracked frame
        # by frame, median 0.699 vs 0.697 mm, no pose moved by more than 0.13σ). The joint fits and the
        # motion filter keep 0.05: the filter weighs each fit.
        self.joint = layout.magnet_labels != ("0",) or motion != "none"
        self.tracker_fit_background = fit_background
        kw = {"fit_background": fit_background, "group_background": True, "lost_factor": lost_factor}
        if self.joint:
            self.tracker = MultiTracker(corrected, motion=motion, model=model, record=record, xtol=JOINT_XTOL, **kw)
        else:
            self.tracker = Tracker(corrected, xtol=FRAME_XTOL, **kw)
        self._index: np.ndarray | None = None
        self._ids: tuple | None = None

    def twin(self) -> Localizer:
        """A copy with its own tracking state (the live loop's rehearsal solves on it), sharing what no
        solve changes: the layout, calibration, background, the cold start's tables, the thermal model and
        the aligner it reads the temperatures from (the twin's thermal counters are its own)."""
        shared = [self.layout, self.calibration, self.background, self.tracker.layout, self.tracker.cold]
        if self.thermal is not None:
            shared += [self.thermal.thermal, self.thermal.aligner]
        return copy.deepcopy(self, {id(o): o for o in shared if o is not None})

    def bind(self, ids) -> None:
        """Map the cycle's sensor order (ascending ids, SPEC §6) to the layout's order."""
        ids = tuple(int(i) for i in ids)
        if ids == self._ids:
            return
        pos = {sid: k for k, sid in enumerate(ids)}
        missing = [int(i) for i in self.layout.ids if int(i) not in pos]
        if missing or len(ids) != self.layout.n_sensors:
            extra = sorted(set(ids) - {int(i) for i in self.layout.ids})
            raise ProtocolError(
                f"the board's sensors {list(ids)} do not match the layout: missing {missing}, not in layout {extra}"
            )
        self._index = np.array([pos[int(i)] for i in self.layout.ids])
        self._ids = ids
        self.tracker.reset()

    def solve(self, field_ut: np.ndarray, valid: np.ndarray, t: float | None = None) -> Solution | JointSolution:
        """Fit one cycle: ``field_ut`` (N, 3) µT and ``valid`` (N,) in the bound sensor order; ``t`` (s,
        the firmware time) paces the motion filter."""
        idx = self._index
        f = field_ut[idx] * 1e-6
        if self.thermal is not None:
            f = self.thermal.correct(f, idx)
        if self.calibration is not None or self.background is not None:
            f = apply_calibration(self.layout, f[None], self.calibration, self.background)[0][0]
        # the tracker keeps its own (array-frame) state; only the reported pose is transformed
        if not self.joint:
            return user_frame(self.tracker.update_solution(f, valid[idx]), self.calibration, self.frame, self.point)[0]
        sol = self.tracker.update(f, valid[idx], t)
        if self.calibration is None or not self.calibration.has_frame:
            return sol
        per = [
            user_frame(sol.magnet_solution(k), self.calibration, self.frame, self.point)[0]
            for k in range(sol.n_magnets)
        ]
        return dataclasses.replace(
            sol, position=np.stack([p.position for p in per], 1), axis=np.stack([p.axis for p in per], 1)
        )


@dataclass
class PoseRecord:
    """One solved cycle. ``t`` firmware time (s, 0 at the first cycle received or the last restart),
    ``t_us`` its raw timestamp (SPEC §3.2), ``t_host`` host receive time (s, epoch), ``latency`` s
    from the frame's last byte arriving to this record being made (``nan`` when unknown), ``solution`` of length 1."""

    seq: int
    t: float
    t_us: int
    t_host: float
    n_valid: int
    solution: Solution
    latency: float = float("nan")


@dataclass
class Pipeline:
    """Decoder + alignment + localizer.

    Parameters
    ----------
    localizer : Localizer
    newest_only : bool
        Live mode: when several cycles arrive in one ``feed`` (the solver fell behind), solve only the
        newest and count the others in ``skipped``. Replays solve every cycle.
    on_event : callable(code, arg, text), optional
        Called for each EVENT frame (SPEC §3.3).
    tap : magloc.view.slot.LatestSlot, optional
        Gets ``(record, batch, row)`` of every solved cycle with one non-blocking ``put`` (the live view
        reads it from its own thread; nothing is copied here).
    on_warning : callable(text), optional
        Called once if the data's noise disagrees with the layout's by more than 30 %
        (:class:`magloc.live.noisecheck.NoiseCheck`, from the chi²/dof of converged fits), and for a
        board setting that differs from the layout's without changing the poses (the cycle period).
    on_chips : callable(text), optional
        Called with one line in words for the CHIP events of a (re)configuration
        (:class:`magloc.live.report.ChipReport`); the events themselves go to ``on_event`` only when
        ``verbose``.
    source : str
        What sent the bytes, for messages: "the board" (live) or "the recording".
    """

    localizer: Localizer
    newest_only: bool = False
    on_event: object = None
    tap: object = None
    on_warning: object = None
    on_chips: object = None
    verbose: bool = False
    source: str = "the board"
    decoder: FrameDecoder = field(default_factory=FrameDecoder)
    skipped: int = 0
    solved: int = 0
    converged: int = 0
    # perf_counter() when the last feed had decoded, aligned, and solved its last cycle: the live loop's
    # stage figures (benchmarks/pipeline.py); three floats overwritten per feed, nothing kept
    t_decoded: float = 0.0
    t_aligned: float = 0.0
    t_solved: float = 0.0
    # (batch, row) of the last cycle solved: what the live loop's rehearsal runs again
    last_cycle: tuple | None = None

    def __post_init__(self):
        self.aligner = CycleAligner(expected_ids=[int(i) for i in self.localizer.layout.ids])
        if self.localizer.thermal is not None:
            self.localizer.thermal.aligner = self.aligner  # its temperatures: the latest TEMP frame's
        self._events_seen = 0
        self.sensor_map: SensorMap | None = None
        self.noise_check = NoiseCheck(self.localizer.layout)
        self.no_pose: Counter = Counter()  # solved cycles without a pose, by cause (magloc.live.report)
        self.boots = BootCounter()
        self.chips = ChipReport()
        self._checked: dict | None = None  # the last HELLO checked against the layout
        # the board's own cycle rate: seq steps over firmware time between consecutive cycles
        self._fw_steps = 0
        self._fw_seconds = 0.0
        self._fw_last: tuple | None = None  # (sensor map, seq, t) of the last cycle

    def feed(
        self, chunk: bytes, t_host: float = float("nan"), t_arrival: float | None = None, solve: bool = True
    ) -> list[PoseRecord]:
        """Process one chunk as read from the port. ``t_arrival`` is ``time.perf_counter()`` when the
        chunk was read, for the latency figure. ``solve=False`` only decodes and aligns (counting
        the cycles as skipped), e.g. for what is still queued when a live run stops."""
        frames = self.decoder.feed(chunk)
        self.t_decoded = time.perf_counter()
        if not frames:
            return []
        before = dict(self.aligner.counters)
        batches = self.aligner.push(frames, t_host)
        self.t_aligned = time.perf_counter()
        self._report_events(before)
        if self.aligner.mismatch:
            raise ProtocolError(self.aligner.mismatch)
        self._check_settings()
        for b in batches:
            self._clock(b)
        if batches:
            self._say_chips()
        jobs = [(b, i) for b in batches for i in range(len(b))]
        if not solve:
            self.skipped += len(jobs)
            return []
        if self.newest_only and len(jobs) > 1:
            self.skipped += len(jobs) - 1
            jobs = jobs[-1:]
        out = []
        for batch, i in jobs:
            if batch.sensor_map is not self.sensor_map:
                self.sensor_map = batch.sensor_map
                self.localizer.bind(batch.ids)
            # A FILLING sensor's value is the mean of fewer samples than the window: its noise is up to
            # sqrt(W) times the layout's, which the fit cannot weigh, so it sits out until its window is
            # full (W − 1 cycles after a start); on an empty board it would otherwise pass for a magnet.
            fit = batch.valid[i] & ((batch.status[i] & P.ST_FILLING) == 0)
            sol = self.localizer.solve(batch.field_ut[i], fit, float(batch.t[i]))
            self.solved += 1
            self.converged += int(sol.status[0] > 0)
            if sol.status[0] <= 0:
                self.no_pose[no_pose_key(int(sol.status[0]), bool((batch.status[i] & P.ST_FILLING).any()))] += 1
            msg = self.noise_check.add(float(sol.chi2[0]), float(sol.dof[0]), bool(sol.status[0] > 0))
            if msg is not None and self.on_warning is not None:
                self.on_warning(msg)
            rec = PoseRecord(
                int(batch.seq[i]),
                float(batch.t[i]),
                int(batch.t_us[i]),
                float(batch.t_host[i]),
                int(batch.valid[i].sum()),
                sol,
            )
            self.t_solved = time.perf_counter()
            if t_arrival is not None:
                rec.latency = self.t_solved - t_arrival
            if self.tap is not None:
                self.tap.put((rec, batch, i))
            self.last_cycle = (batch, i)
            out.append(rec)
        return out

    def _report_events(self, before: dict) -> None:
        ev = self.aligner.events
        n = self.aligner.counters["events"]
        new = ev[len(ev) - min(n - self._events_seen, len(ev)) :] if n > self._events_seen else []
        self._events_seen = n
        self.boots.update(new, before, self.aligner.counters, before["hellos"] > 0)
        for code, arg, text in new:
            if code == P.EV_CHIP:
                self.chips.add(arg, text)
                if not self.verbose:
                    continue
            if self.on_event is not None:
                self.on_event(code, arg, text)

    def _say_chips(self) -> None:
        """The CHIP events of a configuration in one line, once its first cycle came (all sensors
        report with their first reading, before that cycle's DATA)."""
        line = self.chips.line()
        if line is not None and self.on_chips is not None:
            self.on_chips(line)

    def _check_settings(self) -> None:
        """A new HELLO against the layout: the wiring, MLX90393 settings and filter must be the layout's
        (the stated noise comes from them), as ``magloc flash`` checks; the period is only noted."""
        smap = self.aligner.sensor_map
        if smap is None or smap.hello is self._checked:
            return
        self._checked = smap.hello
        refused, noted = settings_differences(smap.hello, self.localizer.layout)
        src = self.localizer.layout.source or "the layout"
        if refused:
            raise ProtocolError(
                f"{self.source} ran other settings than {src} describes: {'; '.join(refused)}. The layout must "
                "describe the board as it was flashed: give the layout it was flashed with, or flash this one "
                "(magloc flash --port P --layout L)"
            )
        if noted and self.on_warning is not None:
            self.on_warning(f"{self.source} ran another cycle period than {src} says ({'; '.join(noted)})")

    def _clock(self, batch) -> None:
        """Add a batch's cycles to the board's rate: seq steps over firmware time, within one HELLO's
        cycles and never across a restart (its time starts again at 0)."""
        if not len(batch):
            return
        # in scalars: a live batch is one cycle, for which numpy's diff and concatenate cost 20x more
        last = self._fw_last
        prev = last[1:] if last is not None and last[0] is batch.sensor_map else None
        for seq, t in zip(batch.seq.tolist(), batch.t.tolist()):
            if prev is not None:
                step, dt = (seq - prev[0]) % (1 << 32), t - prev[1]
                if dt > 0 and 1 <= step < P.SEQ_HALF:
                    self._fw_steps += step
                    self._fw_seconds += dt
            prev = (seq, t)
        self._fw_last = (batch.sensor_map, *prev)

    def board_rate(self) -> float:
        """Cycles per second by the board's own clock (nan before two consecutive cycles)."""
        return self._fw_steps / self._fw_seconds if self._fw_seconds > 0 else float("nan")

    def counts(self) -> dict:
        """Every counter: frames by type, rejections by cause, alignment, skipped and solved cycles."""
        return {
            "frames": {P.TYPE_NAMES.get(k, str(k)): v for k, v in sorted(self.decoder.accepted.items())},
            "rejections": dict(self.decoder.rejections),
            "alignment": dict(self.aligner.counters),
            "skipped": self.skipped,
            "solved": self.solved,
            "converged": self.converged,
            "tracking": dataclasses.asdict(self.localizer.tracker.stats) if self.localizer.joint else None,
            "decoder_bytes": self.decoder.bytes_in,
            "no_pose": dict(self.no_pose),
            "restarts": self.aligner.counters["restarts"] + self.boots.hidden,
            "board_rate": self.board_rate(),
            "setup": {
                "background": self.localizer.background is not None,
                "calibration": self.localizer.calibration is not None,
                "fit_background": bool(self.localizer.tracker_fit_background),
            },
        }

    def version_problem(self) -> str | None:
        """A message if the device speaks a protocol major version this host does not know."""
        if self.aligner.sensor_map is None:
            return self.decoder.version_problem()
        return None
