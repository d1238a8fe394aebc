"""RES 0/1 outputs that wrap beyond the 16-bit range (the emulator's ``res0_wrap`` knob): the firmware marks
them SATURATED instead of streaming a valid-looking wrapped count (protocol/SPEC.md §3.2.1)."""

import pytest
from test_vboard import S, write_field_file

from helpers.firmware import P, base_config, expected_counts

DT = 20_000  # µs per field step: about three cycles each
UP = 28  # steps up, then as many down


def ramp(k, peak):
    # 1.5 mT rising by 0.5 mT a step to 15.0 mT, then back down: nT
    j = k if k < UP else 2 * UP - 1 - k
    return (1_500_000 + 500_000 * max(j, 0)) * (1 if peak > 0 else -1)


def steps():
    out = []
    for k in range(2 * UP + 8):
        row = [(2000 * i, -1500 * i, 10_000 + 500 * i) for i in range(20)]
        row[3] = (ramp(k - 4, 1), 30_000, 40_000)  # X of sensor 3 up to +15 mT
        row[9] = (-20_000, 50_000, ramp(k - 4, -1))  # Z of sensor 9 down to -15 mT
        out.append(row)
    return out


@pytest.mark.parametrize("interp", ["micropython", "cpython"])
def test_wrapped_res0_readings_are_flagged_saturated(vboard, tmp_path, interp):
    st = steps()
    ff = tmp_path / "ramp.mlxf"
    write_field_file(ff, st, DT)
    cfg = base_config()
    cfg["vboard"] = {"chips": {"3": {"res0_wrap": True}, "9": {"res0_wrap": True}}}
    res = vboard(cfg, len(st) * DT, fields=ff, cpython=interp == "cpython")
    checked = {3: [0, 0], 9: [0, 0]}  # [valid, saturated] frames compared
    for f in res.data[1:]:
        t = f[3] + 600  # each of these sensors converts about 0.4-0.8 ms into the cycle
        k = t // DT
        if t % DT < 1500 or DT - t % DT < 1500 or f[3] < S:
            continue  # too near a step's edge to say which field it sampled
        for i, axis, z in ((3, 0, False), (9, 2, True)):
            b = st[k][i][axis]
            lsb = 242 if z else 150  # nT per LSB at GAIN 7, RES 0 (Rev003 Table 14)
            beyond = abs(b) / lsb > 32767
            got = res.raw(f, i)[axis]
            if beyond:
                # 6 mT on X would read -25 536 and 15 mT +22 464, "valid", without the check
                assert f[6][i] & P.ST_SATURATED, (i, k, b, got)
                assert got == (32767 if b > 0 else -32768)
                checked[i][1] += 1
            else:
                assert f[6][i] == 0, (i, k, b, f[6][i])
                assert got == expected_counts(b, z=z)
                checked[i][0] += 1
        # the other sensors are untouched
        assert not any(f[6][j] for j in range(20) if j not in (3, 9))
    for i in (3, 9):
        assert checked[i][0] >= 10 and checked[i][1] >= 40, checked
