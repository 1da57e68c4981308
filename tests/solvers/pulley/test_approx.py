"""Convex best approximation by SCP: exact where exact exists, convex and honest where not."""

from __future__ import annotations

from dataclasses import replace

import cvxpy as cp
import numpy as np
import pytest

from schemas.pulley import LinearSpring, PulleyProblem
from schemas.pulley_design import PulleyDesignProblem
from solvers.pulley import envelope, solve_pulley, solve_pulley_design
from solvers.pulley.approx import Model, Outcome, Spec, best_convex, subproblem, to_schema
from solvers.pulley.spring import spring_law
from tests.helpers.pulley import SPRING, gravity_profile, pulley_request

PROFILE = gravity_profile(0.5 * 0.5, 9.81)  # the paper's 0.5 kg at 0.5 m
LAW = spring_law(LinearSpring.model_validate(SPRING))
PEAK = 0.5 * 9.81 * 0.5


def approximate(
    rng_deg: tuple[float, float],
    hub: float = 0.0,
    points: int = 160,
    max_radius: float | None = None,
) -> Outcome:
    return best_convex(
        Spec(
            PROFILE,
            LAW,
            rho=0.2,
            beta0=-np.pi / 2,
            sigma=1.0,
            rng=(float(np.deg2rad(rng_deg[0])), float(np.deg2rad(rng_deg[1]))),
            hub=hub,
            max_radius=max_radius,
        ),
        points=points,
    )


def _curvature(o: Outcome) -> np.ndarray:
    dphi = o.phi[1] - o.phi[0]
    return o.h[1:-1] + np.diff(o.h, 2) / dphi**2


def test_model_extension_is_the_cable_length() -> None:
    """x = C + sigma int h dphi + sqrt(rho^2 - h^2) equals the envelope's x (energy balance)."""
    setup = envelope.Setup(PROFILE, LAW, np.array([0.0, -0.2]), np.deg2rad(18.0), 0.0, 1.0)
    th = np.linspace(np.deg2rad(18.0), np.deg2rad(90.0), 2000)
    p = envelope.pitch(setup, th)
    phi = np.linspace(p.phi[0], p.phi[-1], 2000)
    h = np.interp(phi, p.phi, p.r)
    s = Model(PROFILE, LAW, 0.2, -np.pi / 2, 1.0, phi).state(h, 0.0)
    x_env = np.interp(s["theta"], th, p.x)
    assert np.ptp(s["x"] - x_env) < 1e-7  # equal up to the constant C
    assert s["theta"][[0, -1]] == pytest.approx(np.deg2rad([18.0, 90.0]), abs=1e-9)


def test_jacobian_matches_finite_differences() -> None:
    phi = np.linspace(-2.7, -1.4, 60)
    h = 0.03 + 0.01 * np.sin(phi)
    m = Model(PROFILE, LAW, 0.2, -np.pi / 2, 1.0, phi)
    C = 0.03 - float(np.mean(m.state(h, 0.0)["x"]))  # inside the stroke
    s = m.state(h, C)
    assert s["x"].min() > 0 and s["x"].max() < LAW.x_max
    d = np.random.default_rng(1).normal(size=60) * 1e-7
    dc = 3e-8
    s2 = m.state(h + d, C + dc)
    dq = np.concatenate([[0.0], np.cumsum(0.5 * m.dphi * (d[1:] + d[:-1]))])
    pred = s["P1"] * (dq + dc) + s["P2"] * d
    assert s2["R"] - s["R"] == pytest.approx(pred, abs=1e-5 * np.max(np.abs(pred)))


def test_subproblem_is_dpp() -> None:
    spec = Spec(
        PROFILE,
        replace(LAW, x_max=0.07),
        rho=0.2,
        beta0=-np.pi / 2,
        sigma=1.0,
        rng=(0.3, 1.5),
        hub=0.0,
        max_radius=0.1,
        half_thickness=0.0,
    )
    prob, *_ = subproblem(40, 0.01, spec)
    assert prob.is_dcp(dpp=True)  # type: ignore[call-arg]  # the stub lacks dpp
    assert isinstance(prob.objective, cp.Minimize)


def test_reduces_to_exact_where_exact_is_feasible() -> None:
    """On 18-90 deg an exact profile exists: the approximation finds one (residual ~ 0) and it
    is the envelope of its own boundary state."""
    o = approximate((18.0, 90.0))
    assert o.model_residual < 1e-6 * PEAK
    assert o.residual < 2e-4 * PEAK  # statics of the 160-point polygon
    j = len(o.h) // 2
    setup = envelope.Setup(
        PROFILE, LAW, np.array([0.0, -0.2]), float(o.theta[j]), float(o.x[j]), 1.0
    )
    exact = envelope.pitch(setup, o.theta)
    assert o.h == pytest.approx(np.abs(exact.r), rel=1e-4)
    # h' is a finite difference: second order, one-sided at the ends, where h varies fastest
    assert o.points[2:-2] == pytest.approx(exact.points[2:-2], abs=2e-4)
    assert o.points == pytest.approx(exact.points, abs=4e-3)
    assert np.all(exact.rho_c > 0)  # the exact one is convex too
    assert o.history[-1] <= o.history[0]


def test_below_the_convexity_limit() -> None:
    """10-90 deg starts below the 15.77 deg limit: the exact design fails there, the
    approximation is convex, and its residual is reported in N m and as a fraction."""
    req = pulley_request(range_deg=[10.0, 90.0], boundary={"theta_deg": 10.0, "extension": 0.0})
    exact = solve_pulley(PulleyProblem.model_validate(req))
    assert not exact.feasible and exact.failure is not None
    assert exact.failure.condition == "not_convex"
    o = approximate((10.0, 90.0))
    assert np.all(_curvature(o) >= -1e-8)
    assert 0.0 < o.residual < PEAK  # better than no spring at all
    # the independent statics simulation confirms the model's worst residual
    assert o.residual == pytest.approx(o.model_residual, rel=0.05)
    assert o.theta[0] <= np.deg2rad(10.0) + 1e-6 and o.theta[-1] >= np.deg2rad(90.0) - 1e-6
    app = to_schema(o)
    assert app.residual == pytest.approx(app.residual_abs / PEAK)
    assert app.verification.max_residual_abs == pytest.approx(app.residual_abs)
    assert not app.verification.passed
    assert app.min_radius_of_curvature >= -1e-8
    assert app.stroke_excess < 1e-9 and app.range_shortfall_deg < 1e-6


def test_hub_larger_than_the_exact_smallest_radius() -> None:
    """A 40 mm hub: the exact profiles' smallest moment arm on 18-90 deg is smaller."""
    req = pulley_request()
    exact = solve_pulley(PulleyProblem.model_validate(req))
    assert min(exact.samples.moment_arm) < 0.04
    o = approximate((18.0, 90.0), hub=0.04)
    assert o.h.min() >= 0.04 - 1e-9
    assert np.all(_curvature(o) >= -1e-8)
    assert o.residual > 0.01 * PEAK
    assert o.residual == pytest.approx(o.model_residual, rel=0.05)


def test_max_radius_is_a_cone_constraint() -> None:
    o = approximate((18.0, 90.0), max_radius=0.05)
    assert np.max(np.hypot(*o.points[1:-1].T)) <= 0.05 * (1 + 1e-6)


def test_pulley_design_falls_back_to_the_approximation() -> None:
    """No exact design meets 10-90 deg: feasible false, the approximation reported, verified."""
    res = solve_pulley_design(
        PulleyDesignProblem.model_validate(
            {
                "type": "pulley_design",
                "torque": {"type": "gravity", "mass": 0.5, "length": 0.5},
                "spring": dict(SPRING),
                "objective": "smallest_radius",
                "range_deg": [10.0, 90.0],
                "anchor": {"distance": [0.2, 0.2]},
                "approximation_points": 120,
            }
        )
    )
    assert not res.feasible and res.reason
    assert res.design is None and res.approximation is not None
    app = res.approximation
    assert res.verification == app.verification
    assert 0 < app.residual < 1
    assert app.range_deg == pytest.approx([10.0, 90.0])
    assert not app.exact_feasible
