"""The envelope method: analytic derivatives, geometry, sides, tables, infeasible requests."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from schemas.pulley import PulleyProblem, PulleyResult
from solvers.geometry import rotate
from solvers.pulley import REASONS, envelope, solve_pulley
from solvers.pulley.synthesis import setup_of
from tests.helpers.pulley import SPRING, example, pulley_request


@pytest.mark.parametrize("name", ["pulley-endo2010-inverted", "pulley-endo2010-ordinary"])
def test_contract_examples_verify(name: str) -> None:
    problem = PulleyProblem.model_validate(example(name))
    res = solve_pulley(problem)
    assert res.feasible and res.verification is not None and res.verification.passed
    assert res.verification.max_residual <= problem.tolerance
    dumped = res.model_dump(mode="json")
    for key in (
        "range_deg",
        "anchor",
        "boundary",
        "pitch_curve",
        "samples",
        "feasible",
        "reason",
        "verification",
    ):
        assert key in dumped
    assert set(dumped["samples"]) >= {"theta_deg", "extension", "moment_arm", "force", "torque"}
    assert PulleyResult.model_validate_json(res.model_dump_json()) == res


def _fd(f: np.ndarray, h: float) -> np.ndarray:
    return (f[2:] - f[:-2]) / (2 * h)


def test_analytic_derivatives_match_finite_differences() -> None:
    """phi_theta and the radius of curvature against differences of phi and of the points."""
    setup = setup_of(PulleyProblem.model_validate(pulley_request()))
    h = 1e-5
    th = np.deg2rad(30.0) + h * np.arange(-1, 2)
    p = envelope.pitch(setup, th)
    assert p.phi_t[1] == pytest.approx(_fd(p.phi, h)[0], rel=1e-6)
    # dx/dtheta = r (eq. 2 from the energy balance)
    assert p.r[1] == pytest.approx(_fd(p.x, h)[0], rel=1e-6)
    # curvature of the point curve: |q' x q''| / |q'|^3 = 1 / rho_c
    q1 = (p.points[2] - p.points[0]) / (2 * h)
    q2 = (p.points[2] - 2 * p.points[1] + p.points[0]) / h**2
    kappa = (q1[0] * q2[1] - q1[1] * q2[0]) / np.hypot(*q1) ** 3
    assert 1 / kappa == pytest.approx(p.rho_c[1], rel=1e-4)


def test_pitch_points_lie_on_their_cable_lines() -> None:
    """Each envelope point is on the line through the turned anchor at distance |r| from O."""
    setup = setup_of(PulleyProblem.model_validate(pulley_request()))
    th = np.deg2rad(np.linspace(18, 90, 50))
    p = envelope.pitch(setup, th)
    anchor = rotate(setup.anchor, th)
    d = anchor - p.points
    d /= np.hypot(d[:, 0], d[:, 1])[:, None]
    dist = p.points[:, 0] * d[:, 1] - p.points[:, 1] * d[:, 0]  # signed distance of the line
    assert dist == pytest.approx(p.r, rel=1e-10)
    # the point is the tangent point: it lies beyond the foot of the perpendicular toward -P
    assert np.all(p.phi_t > 0) and np.all(p.rho_c > 0)


def test_negative_torque_runs_on_the_right() -> None:
    """The mirror image (arm at -90..-18 deg, tau < 0): cable on the other side, verified."""
    left = solve_pulley(PulleyProblem.model_validate(pulley_request()))
    req = pulley_request(range_deg=[-90.0, -18.0], boundary={"theta_deg": -18.0, "extension": 0.0})
    right = solve_pulley(PulleyProblem.model_validate(req))
    assert right.feasible and right.side == "right" and right.cable_torque == "clockwise"
    assert right.verification is not None and right.verification.passed
    # the mirror image x -> -x of the left design, traversed the other way
    lp, rp = np.array(left.pitch_curve), np.array(right.pitch_curve)[::-1]
    assert rp[:, 0] == pytest.approx(-lp[:, 0], abs=1e-12)
    assert rp[:, 1] == pytest.approx(lp[:, 1], abs=1e-12)


def test_table_torque_and_spring_match_closed_forms() -> None:
    """A fine table of m g l sin(theta) and of k x + F0 reproduce the closed-form design."""
    ref = solve_pulley(PulleyProblem.model_validate(pulley_request(points=300)))
    th = np.linspace(10, 100, 400)
    ext = np.linspace(0, 0.07521, 200)
    req = pulley_request(
        points=300,
        torque={
            "type": "table",
            "theta_deg": th.tolist(),
            "torque": (0.5 * 9.81 * 0.5 * np.sin(np.deg2rad(th))).tolist(),
        },
        spring={"type": "table", "extension": ext.tolist(), "force": (1150 * ext + 14.71).tolist()},
    )
    tab = solve_pulley(PulleyProblem.model_validate(req))
    assert tab.feasible, tab.reason
    assert np.array(tab.pitch_curve) == pytest.approx(np.array(ref.pitch_curve), abs=1e-7)
    assert tab.samples.extension == pytest.approx(ref.samples.extension, abs=1e-8)


def test_sum_of_profiles_is_one_profile() -> None:
    two = pulley_request(
        torque={
            "type": "sum",
            "terms": [
                {"type": "gravity", "mass": 0.25, "length": 0.5},
                {"type": "gravity", "mass": 0.125, "length": 1.0},
            ],
        }
    )
    a = solve_pulley(PulleyProblem.model_validate(two))
    b = solve_pulley(PulleyProblem.model_validate(pulley_request()))
    assert np.array(a.pitch_curve) == pytest.approx(np.array(b.pitch_curve), abs=1e-12)


def test_compensation_ratio_scales_the_torque() -> None:
    """ratio 1.25: a net lifting force of m g / 4 at the end (Sec. II.A's example)."""
    res = solve_pulley(
        PulleyProblem.model_validate(
            pulley_request(
                torque={"type": "gravity", "mass": 0.5, "length": 0.5, "ratio": 1.25},
                range_deg=[17.0, 60.0],
                boundary={"theta_deg": 17.0, "extension": 0.0},
            )
        )
    )
    th = np.deg2rad(np.array(res.samples.theta_deg))
    assert res.samples.torque == pytest.approx(1.25 * 0.5 * 9.81 * 0.5 * np.sin(th))
    assert res.verification is not None and res.verification.passed


def test_overstretched_is_infeasible_with_angle() -> None:
    """18-150 deg: the stroke runs out where k x^2/2 + F0 x = E(x_max)."""
    res = solve_pulley(PulleyProblem.model_validate(pulley_request(range_deg=[18.0, 150.0])))
    assert not res.feasible and res.failure is not None
    assert res.failure.condition == "overstretched" and res.failure.side == "end"
    e_max = 0.5 * 1150 * 0.07521**2 + 14.71 * 0.07521
    th = np.rad2deg(np.arccos(np.cos(np.deg2rad(18)) - e_max / (0.5 * 9.81 * 0.5)))
    assert res.failure.theta_deg == pytest.approx(th, abs=1e-3)
    assert res.range_deg is not None and res.range_deg[1] == pytest.approx(th, abs=1e-3)
    assert "maximum extension" in (res.reason or "")
    assert res.verification is not None and res.verification.passed  # the valid part verifies


def test_torque_sign_change_needs_the_other_side() -> None:
    th = np.linspace(0, 120, 50)
    req = pulley_request(
        torque={
            "type": "table",
            "theta_deg": th.tolist(),
            "torque": (2.0 * np.sin(np.deg2rad(th - 60.0))).tolist(),
        },
        range_deg=[50.0, 100.0],
        boundary={"theta_deg": 100.0, "extension": 0.05},
    )
    problem = PulleyProblem.model_validate(req)
    res = solve_pulley(problem)
    # r = tau / F shrinks to zero at the sign change, so the profile stops being a valid
    # (convex, tangent) curve before 60 deg is reached; beyond it the torque margin is negative
    assert not res.feasible and res.failure is not None
    assert res.failure.condition in {"not_convex", "anchor_inside"}
    assert res.failure.theta_deg > 60.0
    margins = envelope.pitch(setup_of(problem), np.deg2rad(np.array([55.0, 65.0]))).margins(
        setup_of(problem)
    )
    assert margins["torque_sign"][0] < 0 < margins["torque_sign"][1]
    assert "other side" in REASONS["torque_sign"]


@given(mass=st.floats(0.2, 1.2), y=st.floats(-0.35, -0.12), points=st.integers(200, 3000))
def test_feasible_designs_verify(mass: float, y: float, points: int) -> None:
    """Whatever the mass and anchor, a design found valid passes the statics simulation."""
    c = 1150 * mass * 9.81 * 0.5 / 14.71**2
    lower = np.rad2deg(np.arccos((-1 + np.sqrt(1 + 4 * c**2)) / (2 * c)))
    req = pulley_request(
        torque={"type": "gravity", "mass": mass, "length": 0.5},
        anchor={"x": 0.0, "y": y},
        range_deg=[lower + 0.5, 80.0],
        boundary={"theta_deg": lower + 0.5, "extension": 0.0},
        points=points,
    )
    res = solve_pulley(PulleyProblem.model_validate(req))
    if res.pitch_curve:
        assert res.verification is not None
        assert res.verification.max_residual < 50.0 / points**2
    if res.feasible:
        assert res.verification is not None and res.verification.passed


def test_cable_thickness_offsets_inward() -> None:
    res = solve_pulley(
        PulleyProblem.model_validate(pulley_request(cable_thickness=0.002, points=200))
    )
    p, s = np.array(res.pitch_curve), np.array(res.surface_curve)
    assert np.hypot(*(p - s).T) == pytest.approx(0.001)
    assert np.all(np.hypot(*s.T) < np.hypot(*p.T))


def test_linear_spring_defaults() -> None:
    p = PulleyProblem.model_validate(pulley_request(spring={**SPRING}))
    assert (
        p.method,
        p.points,
        p.step_deg,
        p.springs_in_parallel,
        p.cable_thickness,
        p.gravity,
    ) == ("envelope", 2000, 1.0, 1, 0.0, 9.81)
