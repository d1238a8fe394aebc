"""CSV I/O: round trips and malformed inputs with precise messages."""

import numpy as np
import pytest

from magloc.errors import InputError
from magloc.layout import Layout
from magloc.localize.solving import solve
from magloc.tables import read_poses, read_samples, read_truth, write_poses, write_samples, write_truth

LAY = Layout.grid(2, 2, 0.03)


def _write(tmp_path, text, name="s.csv"):
    p = tmp_path / name
    p.write_text(text)
    return p


def _good_rows():
    head = "t," + ",".join(f"s{i}_b{c}" for i in range(4) for c in "xyz")
    return head, [f"{k * 0.01}," + ",".join(str(1.0 + j) for j in range(12)) for k in range(3)]


def test_round_trip(tmp_path):
    rng = np.random.default_rng(0)
    field = rng.normal(size=(5, 4, 3)) * 1e-5
    write_samples(tmp_path / "s.csv", np.arange(5) * 0.1, field, LAY.ids)
    s = read_samples(tmp_path / "s.csv", LAY)
    np.testing.assert_allclose(s.field, field, atol=1e-10)
    assert s.valid.all()
    write_truth(tmp_path / "t.csv", np.arange(2), np.array([[0.01, 0.02, 0.03]] * 2), np.array([[0, 0, 2.0]] * 2))
    tr = read_truth(tmp_path / "t.csv")
    np.testing.assert_allclose(tr.position[0], [0.01, 0.02, 0.03])
    np.testing.assert_allclose(tr.axis[0], [0, 0, 1])


def test_columns_in_any_order_and_extra_columns(tmp_path):
    head, rows = _good_rows()
    cols = head.split(",")
    perm = [0] + list(range(12, 0, -1))
    text = ",".join([cols[i] for i in perm] + ["seq"]) + "\n"
    for r in rows:
        f = r.split(",")
        text += ",".join([f[i] for i in perm] + ["7"]) + "\n"
    s = read_samples(_write(tmp_path, "# comment\n" + text), LAY)
    assert s.field[0, 0, 0] == pytest.approx(1e-6)
    assert s.field[0, 3, 2] == pytest.approx(12e-6)


@pytest.mark.parametrize(
    ("mutate", "match"),
    [
        pytest.param(
            lambda h, r: (h.replace(",s2_by", ",s2_bq"), r), r"missing column\(s\) s2_by", id="missing-column"
        ),
        pytest.param(
            lambda h, r: (h.replace("s3_bz", "s9_bz"), r),
            r"column 13 \(s9_bz\): sensor id 9 is not in the layout",
            id="unknown-id",
        ),
        pytest.param(
            lambda h, r: (h, [r[0], r[1].replace(",5.0,", ",nan,"), r[2]]),
            r"line 3, column 6 \(s1_by\): non-finite value 'nan'",
            id="nan",
        ),
        pytest.param(
            lambda h, r: (h, [r[0], r[1].replace(",5.0,", ",,"), r[2]]),
            r"line 3, column 6 \(s1_by\): missing value",
            id="empty",
        ),
        pytest.param(
            lambda h, r: (h, [r[0], r[1], r[2].replace(",5.0,", ",abc,")]),
            r"line 4, column 6 \(s1_by\): not a number: 'abc'",
            id="text",
        ),
        pytest.param(
            lambda h, r: (h, [r[0], r[1] + ",1"]),
            r"line 3: expected 13 columns as in the header, found 14",
            id="ragged",
        ),
        pytest.param(lambda h, r: (h.replace("t,", "time,"), r), r"missing column\(s\) t", id="no-t"),
    ],
)
def test_malformed_samples(tmp_path, mutate, match):
    head, rows = mutate(*_good_rows())
    p = _write(tmp_path, head + "\n" + "\n".join(rows) + "\n")
    with pytest.raises(InputError, match=match) as info:
        read_samples(p, LAY)
    assert str(p) in str(info.value)


def test_nan_mask_policy(tmp_path):
    head, rows = _good_rows()
    rows[1] = rows[1].replace(",5.0,", ",nan,")
    s = read_samples(_write(tmp_path, head + "\n" + "\n".join(rows) + "\n"), LAY, nan_policy="mask")
    assert s.valid.tolist() == [[True] * 4, [True, False, True, True], [True] * 4]
    with pytest.raises(InputError, match="nan_policy must be one of"):
        read_samples(tmp_path / "s.csv", LAY, nan_policy="omit")


def test_poses_failed_frame_has_converged_zero_and_nan_pose(tmp_path):
    field = np.zeros((2, 4, 3))
    valid = np.array([[True] * 4, [True, False, False, False]])
    sol = solve(LAY, field + 1e-6, valid=valid)
    write_poses(tmp_path / "p.csv", [0.0, 0.1], sol)
    text = (tmp_path / "p.csv").read_text()
    assert text.startswith("# magloc poses: t [s]; x,y,z [mm]")
    poses = read_poses(tmp_path / "p.csv")
    assert poses["converged"][1] == 0 and np.isnan(poses["x"][1]) and poses["status"][1] == -2
