"""Builders for pulley requests: the paper's spring and pendulum (Endo 2010, Sec. II.C)."""

from __future__ import annotations

from typing import Any

import pytest

from tests import contract

SPRING = {"type": "linear", "rate": 1150.0, "initial_tension": 14.71, "max_extension": 0.07521}
"""MISUMI ACM12-100: k = 1.15 N/mm, F0 = 14.71 N, x_max = 75.21 mm (Sec. II.C)."""


def pulley_request(**over: Any) -> dict[str, Any]:
    """The paper's inverted pendulum (0.5 kg at 0.5 m) with fields replaced by ``over``."""
    req: dict[str, Any] = {
        "type": "pulley",
        "torque": {"type": "gravity", "mass": 0.5, "length": 0.5},
        "range_deg": [18.0, 90.0],
        "spring": dict(SPRING),
        "anchor": {"x": 0.0, "y": -0.2},
        "boundary": {"theta_deg": 18.0, "extension": 0.0},
    }
    req.update(over)
    return req


def example(name: str) -> dict[str, Any]:
    """The ``problem`` of a contract example, exactly as stored."""
    return contract.example(f"{name}.json")["problem"]


@pytest.fixture
def request_factory() -> Any:
    return pulley_request
