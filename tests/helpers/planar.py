"""Planar arm requests and the paper's tables (Lin 2012, Table II and Sec. VI.A)."""

from __future__ import annotations

from typing import Any

from tests import contract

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
