"""What a live run or a replay tells the user in words: the board's settings against the layout,
the chips' configuration (CHIP events), why cycles have no pose, and firmware reboots.

The pipeline (:mod:`magloc.live.pipeline`) feeds these; the summary (:func:`magloc.live.loop.format_summary`)
prints them. Nothing here reads a port or a file.
"""

from __future__ import annotations

import re
from collections import Counter

from magloc.localize.fit.solver import TERMINATION_MESSAGES
from magloc.wire import protocol as P

__all__ = ["BootCounter", "ChipReport", "NO_POSE_WORDS", "no_pose_key", "no_pose_text", "settings_differences"]

#: Why a solved cycle has no pose, in words (codes of magloc.localize.fit.solver.TERMINATION_MESSAGES and
#: magloc.localize.fit.acceptance; ``"filling"`` is -2 while the firmware's moving averages fill).
NO_POSE_WORDS = {
    "filling": "filter filling (the first W − 1 cycles after a start, whose sensors sit out of the fit)",
    -2: "too few valid sensors for the unknowns",
    -3: "readings or model not finite",
    -4: "no magnet (the field is not above the noise)",
    -5: "outside the volume the layout sees",
    -6: "implausible chi²/dof (the field is not one magnet's with the layout's noise)",
    -7: "magnets too close to tell apart",
    0: "iteration limit reached",
}


def no_pose_key(status: int, filling: bool):
    """The key of :data:`NO_POSE_WORDS` for a cycle without a pose (``status`` ≤ 0)."""
    return "filling" if status == -2 and filling else int(status)


def no_pose_text(causes: Counter | dict) -> str:
    """``{-4: 12, "filling": 3}`` as ``3 filter filling (...), 12 no magnet (...)``, largest first."""
    parts = []
    for key, n in sorted(causes.items(), key=lambda kv: -kv[1]):
        words = NO_POSE_WORDS.get(key) or TERMINATION_MESSAGES.get(key, f"status {key}").rstrip(".")
        parts.append(f"{n} {words}")
    return ", ".join(parts)


# ----------------------------------------------------------------------------------------------
# the board's settings (HELLO) against the layout


def settings_differences(hello: dict, layout) -> tuple[list[str], list[str]]:
    """Where the board's HELLO differs from what the layout describes: ``(refused, noted)``.

    ``refused``: the sensor wiring, the MLX90393 settings and the filter window, on which the data's
    noise (the layout's stated noise comes from them) and the sensor order depend. ``noted``: the
    cycle period, which changes only the rate. A layout without wiring (made for the simulator) is
    compared on its settings only. The same comparison as ``magloc flash``'s check of the HELLO.
    """
    from magloc.device.flash import firmware_config, hello_differences
    from magloc.errors import InputError

    try:
        cfg = firmware_config(layout)
    except InputError:
        # no wiring in the layout: take the board's, so only the settings are compared
        wiring = {int(s[0]): s for s in hello.get("sensors", [])}
        if set(wiring) != {int(i) for i in layout.ids}:
            return [], []  # the sensor ids differ: the aligner refuses that in its own words
        ids = [int(i) for i in layout.ids]
        try:
            cfg = firmware_config(
                layout.replace(
                    mux=tuple(wiring[i][1] for i in ids),
                    channel=tuple(wiring[i][2] for i in ids),
                    address=tuple(wiring[i][3] for i in ids),
                )
            )
        except InputError:
            return [], []
    diffs = hello_differences(hello, cfg)
    noted = [d for d in diffs if d.startswith("period_us")]
    return [d for d in diffs if d not in noted], noted


# ----------------------------------------------------------------------------------------------
# CHIP events (SPEC §3.3): "r0 r1 r2 -> r0 r1 r2 rm ss", registers before and as read back

_REGS = r" ".join([r"([0-9a-f]{4})"] * 3)
_CHIP = re.compile(rf"^{_REGS} -> {_REGS} rm ([0-9a-f]{{2}})")
_TCMP_EN = 1 << 10  # register 1 bit 10 (docs/hardware.md §4)
_RM_ERROR = 0x10  # the status byte's ERROR bit


def _settings(r0: int, r1: int, r2: int) -> str:
    """The settings registers 0-2 hold (MLX90393 datasheet Rev003 §15.2), in words."""
    res = f"{(r2 >> 5) & 3}/{(r2 >> 7) & 3}/{(r2 >> 9) & 3}"
    words = f"GAIN_SEL {(r0 >> 4) & 7}, RES {res}, OSR {r2 & 3}, DIG_FILT {(r2 >> 2) & 7}, HALLCONF 0x{r0 & 0xF:X}"
    if (r1 >> 6) & 0xF:
        words += ", burst"
    if r1 & _TCMP_EN:
        words += ", temperature compensation on"
    return words


def _ids(ids) -> str:
    return ", ".join(str(i) for i in sorted(ids))


class ChipReport:
    """Collects CHIP events and says them once, in words: ``20 sensors configured: GAIN_SEL 7, ...``.

    The firmware sends one per sensor after each (re)configuration, with the registers it found and
    read back; printed raw that is a screen of hex at every start (``-v`` still shows it).
    """

    def __init__(self):
        self.pending: list[tuple[int, str]] = []

    def add(self, sensor_id: int, text: str) -> None:
        self.pending.append((int(sensor_id), text))

    def line(self) -> str | None:
        """The pending events as one line (and forget them), or None when there are none."""
        if not self.pending:
            return None
        events, self.pending = self.pending, []
        by_setting: dict[str, list[int]] = {}
        had_tcmp, errors, unread = [], [], []
        for sid, text in events:
            m = _CHIP.match(text)
            if m is None:
                unread.append(sid)
                continue
            b0, b1, _, r0, r1, r2, rm = (int(g, 16) for g in m.groups())
            by_setting.setdefault(_settings(r0, r1, r2), []).append(sid)
            if b1 & _TCMP_EN and not r1 & _TCMP_EN:
                had_tcmp.append(sid)
            if rm & _RM_ERROR:
                errors.append(sid)
        n = len(events)
        groups = sorted(by_setting.items(), key=lambda kv: -len(kv[1]))
        if not groups:
            head = f"{n} sensor{'s' * (n != 1)} configured"
        else:
            common, ids = groups[0]
            head = f"{n} sensor{'s' * (n != 1)} configured: {common}"
            if len(groups) > 1:
                head += f" ({len(ids)} of them); " + "; ".join(f"sensor ids {_ids(i)}: {s}" for s, i in groups[1:])
        notes = [head + " (as each chip read back; -v shows the registers)"]
        if had_tcmp:
            notes.append(f"temperature compensation was on in sensor ids {_ids(had_tcmp)} and is now off")
        if errors:
            notes.append(f"sensor ids {_ids(errors)} flagged an error in their first reading")
        if unread:
            notes.append(f"sensor ids {_ids(unread)} sent a CHIP event this host cannot read")
        return "; ".join(notes)


# ----------------------------------------------------------------------------------------------
# firmware reboots


class BootCounter:
    """Firmware restarts that the alignment's ``restarts`` misses.

    The aligner counts a restart from ``seq`` going back to 0 (SPEC §6 rule 4), but a rebooted
    firmware sends BOOT and HELLO first, and a HELLO starts sequence tracking anew: the restart went
    uncounted. Here a BOOT event after the first HELLO is a restart, unless the aligner counted it
    itself (the HELLO was lost, so ``seq`` went backwards under the old map).
    """

    def __init__(self):
        self.hidden = 0  # restarts the aligner did not count
        self._pending = 0  # BOOTs not yet matched by the aligner's count or a HELLO

    def update(self, events: list, counters_before: dict, counters_after: dict, had_hello: bool) -> None:
        """After one ``push``: ``events`` the new EVENT frames, the aligner's counters around it."""
        if had_hello:
            self._pending += sum(1 for code, _, _ in events if code == P.EV_BOOT)
        counted = counters_after["restarts"] - counters_before["restarts"]
        self._pending -= min(self._pending, counted)
        if self._pending and counters_after["hellos"] > counters_before["hellos"]:
            self.hidden += self._pending
            self._pending = 0
