"""pulley_design finds designs up to the closed-form convexity limit (issue 17, item 1).

An inverted pendulum (tau = M g l sin theta) with a linear spring at its free length at
theta_lo: the pitch curve is convex down to the theta_lo where

    k M g l c^2 + F0^2 c - k M g l = 0,   c = cos theta_lo,

so a range starting 0.1 deg above it has an exact design, and the search must find it,
not stop at a grid step short of it.
"""

from __future__ import annotations

import numpy as np
import pytest

from schemas.pulley import PulleyProblem
from schemas.pulley_design import PulleyDesignProblem
from solvers.pulley import solve_pulley, solve_pulley_design
from tests.helpers import assert_verified

G = 9.81
CASES = [  # (k [N/m], F0 [N], x_max [m], M [kg], l [m])
    (2000.0, 30.0, 0.1, 1.2, 0.35),  # the case: limit 18.76 deg
    (1150.0, 14.71, 0.07521, 0.5, 0.5),  # Endo 2010's ACM12-100: 15.77 deg
    (1500.0, 20.0, 0.12, 1.0, 0.3),
    (3000.0, 40.0, 0.08, 2.0, 0.3),
]


def limit_deg(k: float, f0: float, m: float, length: float) -> float:
    a = k * m * G * length
    c = (-(f0**2) + np.sqrt(f0**4 + 4 * a * a)) / (2 * a)
    return float(np.degrees(np.arccos(c)))


def _design(
    k: float, f0: float, x_max: float, m: float, length: float, lo: float
) -> PulleyDesignProblem:
    return PulleyDesignProblem.model_validate(
        {
            "type": "pulley_design",
            "torque": {"type": "gravity", "mass": m, "length": length},
            "gravity": G,
            "spring": {"type": "linear", "rate": k, "initial_tension": f0, "max_extension": x_max},
            "range_deg": [lo, 90.0],
            "objective": "smallest_radius",
            "spring_state": "free_length",
            "approximate": False,
            "points": 600,
        }
    )


def test_the_acm12_limit_is_the_papers_15_77() -> None:
    assert limit_deg(1150.0, 14.71, 0.5, 0.5) == pytest.approx(15.77, abs=0.01)


@pytest.mark.parametrize(("k", "f0", "x_max", "m", "length"), CASES)
def test_designs_0_1_deg_from_the_convexity_limit(
    k: float, f0: float, x_max: float, m: float, length: float
) -> None:
    lo = limit_deg(k, f0, m, length) + 0.1
    res = solve_pulley_design(_design(k, f0, x_max, m, length, lo))
    assert res.feasible, res.reason
    assert res.design is not None
    assert_verified(res.design)
    assert res.design.designed_range_deg == pytest.approx([lo, 90.0], abs=1e-6)
    # free length at theta_lo: the design starts at x = 0
    assert res.design.samples.extension[0] == pytest.approx(0.0, abs=1e-9)
    # independently: the returned request, solved by the plain pulley solver, verifies
    assert res.design_problem is not None
    assert_verified(solve_pulley(PulleyProblem.model_validate(res.design_problem.model_dump())))


@pytest.mark.parametrize(("k", "f0", "x_max", "m", "length"), CASES[:2])
def test_below_the_limit_there_is_no_exact_design(
    k: float, f0: float, x_max: float, m: float, length: float
) -> None:
    lo = limit_deg(k, f0, m, length) - 0.1
    res = solve_pulley_design(_design(k, f0, x_max, m, length, lo))
    assert not res.feasible and res.design is None
