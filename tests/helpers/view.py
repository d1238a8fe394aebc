"""Helpers for tests/view (a unique module name, not conftest): synthetic solutions, a small layout and
its pipeline items, and a WebSocket client."""

import asyncio
from types import SimpleNamespace

import aiohttp
import numpy as np

from magloc.layout import Layout
from magloc.live.pipeline import PoseRecord
from magloc.localize.fit.solver import Solution


def solution(pos_m, axis, cov, status=1):
    k = len(pos_m)
    return Solution(
        position=np.array(pos_m, float),
        axis=np.array(axis, float),
        moment=np.full(k, 0.01),
        background=np.zeros((k, 3)),
        covariance=np.array(cov, float),
        residual_rms=np.full(k, 0.5e-6),
        chi2=np.full(k, 34.0),
        dof=np.full(k, 17.0),
        iterations=np.full(k, 3),
        status=np.full(k, status),
        names=("x", "y", "z", "theta", "phi"),
    )


LAYOUT = Layout(ids=[1, 2, 3], positions=[[0, 0, 0], [0.03, 0, 0], [0, 0.03, 0]], noise=1e-7, moment=0.01)


def item(seq):
    rec = PoseRecord(seq, seq * 0.01, seq * 10_000, 0.0, 3, solution([[0, 0, 0.04]], [[0, 0, 1]], [np.eye(5) * 1e-8]))
    rec.latency = 0.002
    batch = SimpleNamespace(ids=np.array([3, 1, 2]), field_ut=np.ones((1, 3, 3)), status=np.zeros((1, 3), np.uint8))
    return rec, batch, 0


def counts():
    al = {"cycles": 10, "gap_cycles": 1, "device_drops": 0}
    return {"alignment": al, "rejections": {"crc": 2}, "skipped": 3, "solved": 7, "converged": 7}


def run(coro):
    return asyncio.run(asyncio.wait_for(coro, 20))


async def ws_open(srv, origin, **kw):
    s = aiohttp.ClientSession()
    headers = {} if origin is None else {"Origin": origin}
    try:
        return s, await s.ws_connect(srv.url + "ws", headers=headers, **kw)
    except BaseException:
        await s.close()
        raise
