"""The shared Levenberg-Marquardt core on a model that is not a magnet: batched and single-frame
drivers agree step for step, and both reach scipy's MINPACK minimum."""

import numpy as np
from scipy.optimize import least_squares

from magloc.localize.fit.lm import Damping, Stopping, iterate, iterate_one

T = np.linspace(0.0, 4.0, 30)


def _decay(a, k, c):
    """y = a exp(−k t) + c over T for F frames: prediction (F, 30) and Jacobian (F, 30, 3)."""
    e = np.exp(-k[:, None] * T)
    pred = a[:, None] * e + c[:, None]
    jac = np.stack([e, -a[:, None] * T * e, np.ones_like(e)], axis=-1)
    return pred, jac


def _problem(F, seed=3):
    rng = np.random.default_rng(seed)
    truth = np.column_stack([rng.uniform(1, 3, F), rng.uniform(0.3, 2, F), rng.uniform(-1, 1, F)])
    y = _decay(*truth.T)[0] + rng.normal(0, 0.01, (F, T.size))
    start = truth * rng.uniform(0.6, 1.4, truth.shape)
    return y / 0.01, start  # whitened data (σ = 0.01)


def _evaluate(yw):
    def evaluate(idx, p):
        pred, jac = _decay(*p["x"].T)
        return yw[idx] - pred / 0.01, jac / 0.01

    return evaluate


def _retract(p, step):
    return {"x": p["x"] + step}


def test_batched_and_single_frame_drivers_agree_and_reach_scipys_minimum():
    yw, start = _problem(12)
    params = {"x": start.copy()}
    status = np.zeros(12, int)
    run = iterate(_evaluate(yw), _retract, params, status, Stopping())
    assert (status > 0).all()
    for f in range(12):
        one = iterate_one(
            lambda x, f=f: (*(a[0] for a in _evaluate(yw[f : f + 1])([0], {"x": x[None]})), None),
            lambda x, _aux, step: x + step,
            start[f],
            0,
            Stopping(),
        )
        assert one.status == status[f] and one.iterations == run.iterations[f]
        np.testing.assert_allclose(one.x, params["x"][f], rtol=1e-12)
        ref = least_squares(lambda x, f=f: yw[f] - _decay(*x[:, None])[0][0] / 0.01, start[f], method="lm")
        np.testing.assert_allclose(params["x"][f], ref.x, rtol=1e-5)
        # ftol = 1e-9 stops a hair above MINPACK's minimum, never below it
        assert ref.cost * (1 - 1e-12) <= run.cost[f] <= ref.cost * (1 + 1e-7)


def test_each_frame_stops_by_its_own_test():
    yw, start = _problem(3)
    status = np.array([0, -2, 0])  # frame 1 is not fitted
    params = {"x": start.copy()}
    run = iterate(_evaluate(yw), _retract, params, status, Stopping(max_iter=2))
    assert status[1] == -2 and run.iterations[1] == 0 and np.array_equal(params["x"][1], start[1])
    assert list(status[[0, 2]]) == [0, 0] and list(run.iterations[[0, 2]]) == [2, 2]  # out of trials
    # a start at the minimum stops on xtol at once, without spending a trial
    at_min = {"x": params["x"].copy()}
    iterate(_evaluate(yw), _retract, at_min, np.zeros(3, int), Stopping())
    status = np.zeros(3, int)
    run = iterate(_evaluate(yw), _retract, {"x": at_min["x"].copy()}, status, Stopping())
    assert list(status) == [2, 2, 2] and list(run.iterations) == [0, 0, 0]


def test_no_downhill_step_is_status_3_and_a_non_finite_start_is_minus_3():
    yw, start = _problem(2)

    def uphill(idx, p):  # the Jacobian's sign flipped: every step goes uphill
        r, J = _evaluate(yw)(idx, p)
        return r, -J

    status = np.zeros(2, int)
    bad = start.copy()
    bad[1, 0] = np.nan
    params = {"x": bad}
    run = iterate(uphill, _retract, params, status, Stopping(), Damping(ceiling=1e3))
    assert list(status) == [3, -3]
    assert 0 < run.iterations[0] < 100 and np.array_equal(params["x"][0], start[0])  # nothing was taken
