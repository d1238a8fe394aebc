"""The firmware's copy of the protocol constants (firmware/wire.py) equals the host's (magloc.wire.protocol).

Both must match protocol/SPEC.md; the firmware cannot import the host package, so the copy is
checked here, by reading the firmware source (every public ``NAME = const(value)``).
"""

import ast
from pathlib import Path

from magloc.wire import protocol as P

WIRE = Path(__file__).resolve().parents[2] / "firmware" / "wire.py"
# Firmware-only names: the board's tick counter width (the host reads it from the HELLO, SPEC §3.1).
FIRMWARE_ONLY = {"TICKS_BITS", "TICKS_MASK"}
# Host-only: a union of status bits for the host's "valid reading" test (SPEC §3.2.1).
HOST_ONLY = {"ST_UNUSABLE"}


def firmware_constants() -> dict:
    out = {}
    for node in ast.parse(WIRE.read_text()).body:
        if not (isinstance(node, ast.Assign) and len(node.targets) == 1 and isinstance(node.targets[0], ast.Name)):
            continue
        call = node.value
        if isinstance(call, ast.Call) and getattr(call.func, "id", "") == "const" and len(call.args) == 1:
            name = node.targets[0].id
            if not name.startswith("_"):
                out[name] = ast.literal_eval(call.args[0])
    return out


def test_firmware_constants_equal_the_host_protocol():
    fw = firmware_constants()
    assert {"PROTO_MAJOR", "PROTO_MINOR", "HELLO", "DATA", "ST_MISSING", "EV_BOOT"} <= fw.keys()  # the parse worked
    shared = {n: v for n, v in fw.items() if n not in FIRMWARE_ONLY}
    assert {n: getattr(P, n, None) for n in shared} == shared
    assert fw["TICKS_MASK"] == (1 << fw["TICKS_BITS"]) - 1


def test_every_host_message_type_status_bit_and_event_is_in_the_firmware():
    fw = firmware_constants()
    host = {n for n in dir(P) if n.startswith(("ST_", "EV_")) and isinstance(getattr(P, n), int)}
    host |= {"HELLO", "DATA", "EVENT", "ACK", "START", "STOP", "INFO", "SET", "REPL"}
    host -= HOST_ONLY
    assert host <= fw.keys(), sorted(host - fw.keys())


def test_board_events_are_shown_by_name():
    # run and demo print events through this one function (demo printed bare codes: "board event 9").
    assert P.event_text(P.EV_CHIP, 3, "607c 0000 0000 -> 607c 0000 0008") == (
        "board event CHIP (3): 607c 0000 0000 -> 607c 0000 0008"
    )
    assert P.event_text(99, 0, "x") == "board event 99 (0): x"
