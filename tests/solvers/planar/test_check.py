"""The independent check: analytic torques against central differences, stiff springs, chunks."""

from __future__ import annotations

import numpy as np
import pytest

from schemas.planar import PlanarArmProblem
from solvers.planar import solve_planar_arm
from solvers.planar.arm import Arm
from solvers.planar.check import (
    CHUNK,
    Springs,
    joint_torques,
    potential,
    sample_joints,
    verify,
)
from tests.helpers.planar import finite_difference_torques

LINKS = [
    {"length": 0.3, "mass": 0.4, "com": 0.15, "com_offset": 0.02},
    {"length": 0.25, "mass": 0.55, "com": 0.12},
    {"length": 0.2, "mass": 0.3, "com": 0.1, "com_offset": -0.01},
]


def _random_springs(n: int, rng: np.random.Generator, rate: float) -> Springs:
    pairs = tuple((u, v) for u in range(1, n + 1) for v in range(u + 1, n + 1))
    N = len(pairs)
    return Springs(
        pairs,
        rng.uniform(0.2, 1.0, N) * rate,
        rng.uniform(0, 0.3, N),
        rng.uniform(-np.pi, np.pi, N),
        rng.uniform(0, 0.3, N),
        rng.uniform(-np.pi, np.pi, N),
    )


def _arm() -> Arm:
    return Arm.from_problem(PlanarArmProblem(type="planar_arm", links=LINKS, rate=100.0))


def test_analytic_torques_match_central_differences() -> None:
    """Every spring pair of a 4-link arm, arbitrary attachments: gradient = -dV/dphi."""
    arm = _arm()
    springs = _random_springs(arm.n, np.random.default_rng(3), 200.0)
    phi = sample_joints(arm.n, 300, 1)
    exact = joint_torques(arm, springs, phi)
    fd = finite_difference_torques(arm, springs, phi)
    assert np.max(np.abs(exact)) > 1.0  # unbalanced springs: a real torque to compare
    assert np.max(np.abs(exact - fd)) < 1e-6 * np.max(np.abs(exact))


def test_gravity_only_torque_is_the_weight_moment() -> None:
    """No springs, arm stretched horizontally: J12 carries -g sum m_u x_Gu (statics by hand)."""
    arm = Arm.from_problem(
        PlanarArmProblem(
            type="planar_arm",
            ground_angle_deg=0.0,
            rate=100.0,
            links=[
                {"length": 0.3, "mass": 2.0, "com": 0.1},
                {"length": 0.2, "mass": 1.0, "com": 0.2},
            ],
        )
    )
    none = Springs((), np.zeros(0), np.zeros(0), np.zeros(0), np.zeros(0), np.zeros(0))
    # theta1 = 0: ground along +x, link 2 at phi_2, link 3 at phi_2 + phi_3.
    tau = joint_torques(arm, none, np.zeros((1, 2)))
    g = arm.g
    assert tau[0, 0] == pytest.approx(-g * (2.0 * 0.1 + 1.0 * 0.5), rel=1e-12)
    assert tau[0, 1] == pytest.approx(-g * 1.0 * 0.2, rel=1e-12)


def test_stiff_springs_verify_when_they_balance() -> None:
    """Issue 13: 1e6 N/m springs on a 0.4 + 0.55 kg arm balance; differences of V lost it."""
    p = PlanarArmProblem.model_validate({"type": "planar_arm", "rate": 1e6, "links": LINKS[:2]})
    r = solve_planar_arm(p)
    assert r.feasible and r.verification is not None and r.verification.passed
    assert r.verification.max_residual_abs < 1e-9
    arm = Arm.from_problem(p)
    ks = np.array([s.rate for s in r.springs])
    springs = Springs(
        tuple((s.between[0], s.between[1]) for s in r.springs),
        ks,
        np.array([s.a for s in r.springs]),
        np.radians([s.alpha_deg for s in r.springs]),
        np.array([s.b for s in r.springs]),
        np.radians([s.beta_deg for s in r.springs]),
    )
    phi = sample_joints(arm.n, 500, 7)
    # The same springs by differences: the spring energy (~k r^2) swamps the digits.
    V = potential(arm, springs, phi)
    assert np.max(np.abs(V)) > 1e3
    assert np.max(np.abs(joint_torques(arm, springs, phi))) < 1e-9


def test_chunked_verify_equals_one_pass() -> None:
    """A sample count over several chunks gives the same block as one unchunked evaluation."""
    arm = _arm()
    springs = _random_springs(arm.n, np.random.default_rng(5), 50.0)
    samples = 2 * CHUNK + 17
    c = verify(arm, springs, samples=samples, seed=4, tolerance=1e-6)
    phi = sample_joints(arm.n, samples, 4)
    tau = joint_torques(arm, springs, phi)
    assert c.verification.max_residual_abs == pytest.approx(np.max(np.abs(tau)), rel=1e-12)
    assert c.energy_mean == pytest.approx(np.mean(potential(arm, springs, phi)), rel=1e-12)
    assert c.verification.samples == samples * (arm.n - 1)
