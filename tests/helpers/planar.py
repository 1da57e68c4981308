"""Planar arm requests, the paper's tables (Lin 2012, Table II and Sec. VI.A), and the
check's joint torques by differences, the reference its analytic gradient is tested against."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from solvers.planar.arm import Arm
from solvers.planar.check import Springs, potential
from tests import contract

STEP = 1e-5
"""Finite-difference step [rad] of the reference route: truncation (h^2) against round-off."""

TABLE2_LINKS = [
    {"length": 0.127, "mass": 4.55, "com": 0.127},
    {"length": 0.757, "mass": 11.42, "com": 0.378},
    {"length": 0.28, "mass": 42.60, "com": 0.140},
]
"""Table II: m_i, s_i, r_i of links 2-4 (r_4 is not in the table; 0.28 m in the contract)."""

TABLE3_SPRINGS = [
    {"between": [1, 4], "rate": 1000.0},
    {"between": [2, 4], "rate": 600.0},
    {"between": [1, 3], "rate": 8000.0},
]
"""Sec. VI.A: springs 1S14, 2S24, 3S13 with k = (1000, 600, 8000) N/m."""


def example(name: str) -> dict[str, Any]:
    """The ``problem`` of a contract example, exactly as it is."""
    return contract.example(f"{name}.json")["problem"]


def arm_request(**over: Any) -> dict[str, Any]:
    """The paper's arm with its three springs, fields replaced by ``over``."""
    req: dict[str, Any] = {
        "type": "planar_arm",
        "ground_angle_deg": 270.0,
        "links": [dict(x) for x in TABLE2_LINKS],
        "springs": [dict(s) for s in TABLE3_SPRINGS],
    }
    req.update(over)
    return {k: v for k, v in req.items() if v is not None}


def finite_difference_torques(
    arm: Arm, springs: Springs, phi: NDArray[np.float64]
) -> NDArray[np.float64]:
    """-dV/dphi by central differences of :func:`solvers.planar.check.potential`."""
    S, J = phi.shape
    out = np.empty((S, J))
    for i in range(J):
        up, down = phi.copy(), phi.copy()
        up[:, i] += STEP
        down[:, i] -= STEP
        out[:, i] = -(potential(arm, springs, up) - potential(arm, springs, down)) / (2 * STEP)
    return out
