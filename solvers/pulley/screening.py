r"""Closed-form screening: the (spring, count) pairs no boundary state can make work."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from solvers.pulley.catalogue import Candidates
from solvers.pulley.evaluate import CODES, Space

IntArray = NDArray[np.intp]


def screen(space: Space, cands: Candidates, state: str) -> IntArray:
    """Closed-form rejections of a linear spring for a required range (-1: passes).

    Along the range :math:`F^2 = (nF_0)^2 + 2 n k (T + c)` grows with c, so the largest
    moment arm :math:`|\\tau| / F` of any boundary state is at the least c, the smallest at
    the largest c: the hub, the anchor distance and the largest radius (:math:`|q| \\ge
    |r|`) bound them.
    """
    code = np.full(len(cands), -1)
    need = space.required or space.contain
    if need is None:
        return code
    a, b = need
    th = np.linspace(a, b, 181)
    t = space.work(th)
    tau = np.abs(space.profile(th))
    emax = cands.energy_max
    code[(t.max() - t.min()) > emax * (1 + 1e-12)] = CODES.index("stroke_energy")
    c_lo, c_hi = -t.min() + 0 * emax, emax - t.max()
    if space.required is not None and state == "free_length":
        c_hi = c_lo
    elif space.required is not None and state == "full_stroke":
        c_lo = c_hi
    n, k, f0 = cands.n[:, None], cands.rate[:, None], cands.tension[:, None]
    with np.errstate(invalid="ignore"):
        # eq. (2) integrated for a linear spring (step 2): F^2 = (n F0)^2 + 2 n k (T + c)
        f_min = np.sqrt((n * f0) ** 2 + 2 * n * k * np.maximum(t + c_lo[:, None], 0))
        f_max = np.sqrt((n * f0) ** 2 + 2 * n * k * np.maximum(t + c_hi[:, None], 0))
        r_big = tau / f_min  # eq. (2)
        r_small = tau / f_max
    hw = space.hardware
    free = code < 0
    code[free & np.any(r_big < hw.hub, 1)] = CODES.index("hub")
    free = code < 0
    code[free & np.any(r_small > hw.max_radius, 1)] = CODES.index("max_radius")
    return code
