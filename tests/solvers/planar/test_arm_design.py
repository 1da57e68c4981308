"""Table III, eq. (52) and U = 766 J from Table II (Lin 2012, Sec. VI); the solver's contract."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from schemas.planar import PlanarArmProblem
from solvers.planar import solve_planar_arm
from solvers.planar.arm import Arm
from solvers.planar.balance import BalanceSystem, levenberg_marquardt, pack
from solvers.planar.check import Springs, joint_torques, potential
from solvers.planar.stiffness import block_matrix, constant_energy
from tests.helpers import assert_verified
from tests.helpers.planar import TABLE3_SPRINGS, arm_request

TABLE3 = [  # (k, a, alpha, b, beta) of springs 1S14, 2S24, 3S13
    (1000, 0.491, 180, 0.119, 0),
    (600, 0.127, 180, 0.198, 180),
    (8000, 0.010, 180, 0.151, 180),
]
EQ52 = (241.88, 155.93, 1098.41, 37.68)
"""The paper's diagonal of K (each value appears twice in its 8 x 8 matrix)."""


def _angle_close(a: float, b: float, tol: float) -> bool:
    return abs((a - b + 180) % 360 - 180) <= tol


def test_lin2012_table3(paper_arm: PlanarArmProblem) -> None:
    r = solve_planar_arm(paper_arm)
    assert_verified(r, min_samples=1000)
    assert r.free_parameters == 0
    for s, (k, a, alpha, _b, beta) in zip(r.springs, TABLE3, strict=True):
        assert s.rate == k
        assert round(s.a, 3) == a
        assert _angle_close(s.alpha_deg, alpha, 0.5)
        assert _angle_close(s.beta_deg, beta, 0.5)
    # b: the table's b1 and b3 to its rounding; b2 = k1 b1 / k2 (eq. 45a) is .199 exactly,
    # the table's .198 is k1 * .119 / k2, i.e. it was computed from the rounded b1.
    assert round(r.springs[0].b, 3) == 0.119
    assert round(r.springs[2].b, 3) == 0.151
    assert round(r.springs[1].b, 3) == 0.199
    assert round(1000 * 0.119 / 600, 3) == 0.198


def test_lin2012_eqs44_51_closed_form(paper_arm: PlanarArmProblem) -> None:
    r = solve_planar_arm(paper_arm)
    s1, s2, s3 = r.springs
    k1, k2, k3 = 1000.0, 600.0, 8000.0
    r2, r3, m4, s4, g = 0.127, 0.757, 42.60, 0.140, 9.81
    assert s2.a == pytest.approx(r2, rel=1e-9)  # (46)
    assert _angle_close(s2.alpha_deg, 180, 1e-6)  # (47)
    assert s3.b == pytest.approx((k1 + k2) * r3 / k3, rel=1e-9)  # (49a)
    assert _angle_close(s3.beta_deg, 180, 1e-6)  # (49b)
    assert s1.b == pytest.approx(m4 * g * s4 / (k1 * s1.a), rel=1e-9)  # (51a)
    # (51b) reads beta1 = alpha1; with (40b) k1 a1 b1 sin(beta1 - alpha1) = 0 and (40a) it is
    # beta1 = alpha1 + pi: the table's own values (alpha1 = 180, beta1 = 0) say so too.
    assert _angle_close(s1.beta_deg, s1.alpha_deg + 180, 1e-6)
    assert k1 * r2 * s1.b == pytest.approx(k2 * s2.a * s2.b, rel=1e-9)  # (44a)


def test_lin2012_eq52_diagonal(paper_arm: PlanarArmProblem) -> None:
    exact = solve_planar_arm(paper_arm)
    diag = np.array(exact.stiffness_diagonal)
    np.testing.assert_allclose(diag[0::2], diag[1::2])  # each block is k I
    rounded = solve_planar_arm(_table3_rounded())
    rdiag = np.array(rounded.stiffness_diagonal)[0::2]
    # From Table III's rounded values, K11 and K44 are eq. (52)'s to its printed digits.
    assert rdiag[0] == pytest.approx(EQ52[0], abs=0.006)
    assert rdiag[3] == pytest.approx(EQ52[3], abs=0.006)
    # The exact design differs from them by no more than the table's rounding can move them:
    # |dK_uu| <= sum |dK_uu/dp| * 0.0005 m over the rounded lengths p (and b2's .198).
    bound = np.array(
        [
            2 * 1000 * 0.491 * 5e-4 + 2 * 8000 * 0.010 * 5e-4,
            2 * 600 * 0.127 * 5e-4,
            2 * 8000 * 0.151 * 5e-4,
            2 * 1000 * 0.119 * 5e-4 + 2 * 600 * 0.198 * 1e-3,
        ]
    )
    assert np.all(np.abs(diag[0::2] - rdiag) <= bound)
    # K22 and K33 of eq. (52) are not reproducible even from the rounded values (paper
    # error: 155.93 vs 154.84, 1098.41 vs 1099.29); they agree to 0.75 %.
    np.testing.assert_allclose(diag[0::2], EQ52, rtol=7.5e-3)
    assert abs(rdiag[1] - EQ52[1]) > 10 * bound[1]


def test_lin2012_eq52_energy_766(paper_arm: PlanarArmProblem) -> None:
    r = solve_planar_arm(paper_arm)
    assert r.energy == pytest.approx(sum(r.stiffness_diagonal) / 4)  # eq. (13)
    assert r.energy == pytest.approx(r.pretensile_energy)  # tr(gK) = 0: U is all eq. (31)
    assert r.energy == pytest.approx(r.energy_sampled_mean, abs=1e-6)  # independent route
    assert r.energy == pytest.approx(766, abs=1.5)  # 767.31 J exact
    rounded = solve_planar_arm(_table3_rounded())
    assert rounded.energy == pytest.approx(766, abs=1.0)  # 766.85 J from Table III's digits


def _table3_rounded() -> PlanarArmProblem:
    springs = [
        {"between": s["between"], "rate": k, "a": a, "alpha_deg": al, "b": b, "beta_deg": be}
        for s, (k, a, al, b, be) in zip(TABLE3_SPRINGS, TABLE3, strict=True)
    ]
    return PlanarArmProblem.model_validate(arm_request(springs=springs))


def test_lin2012_table3_rounded_is_reported_unbalanced() -> None:
    r = solve_planar_arm(_table3_rounded())
    assert r.verification is not None
    assert not r.feasible and not r.verification.passed
    assert (r.reason or "").startswith("not_balanced")
    # What three-digit rounding leaves: about 1.4 N m (0.3 % of the 490 N m scale), 3 J.
    assert 0.5 < r.verification.max_residual_abs < 5.0
    assert 1.0 < (r.verification.energy_spread or 0) < 10.0
    assert (r.off_diagonal_max or 0) > 0.1


def test_gravity_sign_in_postures_that_cannot_be_mistaken(paper_arm: PlanarArmProblem) -> None:
    r = solve_planar_arm(paper_arm)
    arm = Arm.from_problem(paper_arm)
    sp = Springs(
        ((1, 4), (2, 4), (1, 3)),
        np.array([s.rate for s in r.springs]),
        np.array([s.a for s in r.springs]),
        np.deg2rad([s.alpha_deg for s in r.springs]),
        np.array([s.b for s in r.springs]),
        np.deg2rad([s.beta_deg for s in r.springs]),
    )
    bare = Springs((), np.zeros(0), np.zeros(0), np.zeros(0), np.zeros(0), np.zeros(0))
    # All links straight up: q1 points down, so each joint turns by 180 deg, then 0, 0.
    up = np.array([[np.pi, 0.0, 0.0]])
    heights = np.array([0.127, 0.127 + 0.378, 0.127 + 0.757 + 0.14])  # com heights
    m = np.array([4.55, 11.42, 42.60])
    assert potential(arm, bare, up)[0] == pytest.approx(9.81 * float(m @ heights))
    assert potential(arm, sp, up)[0] == pytest.approx(r.energy)
    # The ground end of 1S14 is a1 above J12 (alpha1 = 180 deg from q1, which points down).
    assert r.springs[0].point_on_u[0] == pytest.approx(-r.springs[0].a)
    # Leaning 10 deg right of upright, gravity turns the arm clockwise about J12 with
    # g sin(10 deg) sum m_i h_i, and with the springs nothing is left at any joint.
    lean = np.array([[np.pi - np.deg2rad(10), 0.0, 0.0]])
    tau = joint_torques(arm, bare, lean)[0]
    assert tau[0] == pytest.approx(-9.81 * np.sin(np.deg2rad(10)) * float(m @ heights), rel=1e-6)
    assert np.max(np.abs(joint_torques(arm, sp, lean)[0])) < 1e-6 * abs(tau[0])


@given(st.integers(0, 2**31))
def test_paper_arrangement_balances_any_three_link_arm(seed: int) -> None:
    rng = np.random.default_rng(seed)
    links = []
    for _ in range(3):
        length = float(rng.uniform(0.1, 1.0))
        links.append(
            {
                "length": length,
                "mass": float(rng.uniform(0.5, 40)),
                "com": float(length * rng.uniform(0.05, 1)),
                "com_offset": float(rng.uniform(-0.05, 0.05)),
            }
        )
    springs = [
        {"between": s["between"], "rate": float(rng.uniform(200, 9000))} for s in TABLE3_SPRINGS
    ]
    p = PlanarArmProblem(
        type="planar_arm", links=links, springs=springs, ground_angle_deg=float(rng.uniform(0, 360))
    )
    assert_verified(solve_planar_arm(p), min_samples=1000)


def test_free_parameters_give_the_least_pretensile_energy() -> None:
    links = [
        {"length": 0.3, "mass": 5.0, "com": 0.15},
        {"length": 0.6, "mass": 8.0, "com": 0.3},
        {"length": 0.5, "mass": 4.0, "com": 0.2},
        {"length": 0.3, "mass": 10.0, "com": 0.1},
    ]
    pairs = [[1, 3], [1, 4], [1, 5], [2, 4], [2, 5]]  # Table I, n = 5: 2 free parameters
    p = PlanarArmProblem(
        type="planar_arm", links=links, springs=[{"between": b, "rate": 2000.0} for b in pairs]
    )
    r = solve_planar_arm(p)
    assert_verified(r, min_samples=1000)
    assert r.free_parameters == 2
    arm = Arm.from_problem(p)
    tp = tuple((u, v) for u, v in pairs)
    k = np.full(5, 2000.0)
    system = BalanceSystem.build(arm, tp, k)
    rng = np.random.default_rng(3)
    others = []
    for _ in range(20):
        z = 0.4 * rng.standard_normal(10) * np.exp(1j * rng.uniform(-3, 3, 10))
        x, err = levenberg_marquardt(
            system, pack(z[:5], z[5:]), scale=arm.gravity_scale(), tol=1e-11
        )
        if err < 1e-10:
            others.append(float(0.5 * np.sum(np.tile(k, 4) * x * x)))
    assert len(others) >= 5
    span = sum(2000.0 * 0.5 * sum(arm.r[u + 1 : v] ** 2) for u, v in tp)
    assert r.pretensile_energy is not None
    assert r.pretensile_energy <= min(others) + span + 1e-6
    assert max(others) + span > r.pretensile_energy + 1.0  # the family is not flat


def test_attachment_limit_makes_it_infeasible(paper_arm: PlanarArmProblem) -> None:
    r = solve_planar_arm(paper_arm.model_copy(update={"attachment_limit": 0.3}))
    assert not r.feasible and (r.reason or "").startswith("out_of_bounds")
    ok = solve_planar_arm(paper_arm.model_copy(update={"attachment_limit": 0.5}))
    assert_verified(ok, min_samples=1000)


def test_two_blocks_only_the_same_springs_touch_is_infeasible() -> None:
    # n = 4 with 1S14 and 2S24 only: K12 and K13 both need k1 a1 = gK1v / r_v.
    p = PlanarArmProblem.model_validate(
        arm_request(
            springs=None,
            configuration=[[0, 0, 0, 1], [0, 0, 0, 1], [0, 0, 0, 0], [0, 0, 0, 0]],
            rate=1000.0,
        )
    )
    r = solve_planar_arm(p)
    assert not r.feasible and r.verification is None
    assert "inconsistent" in (r.reason or "") and "K12" in (r.reason or "")


def test_configuration_route_matches_springs_route(paper_arm: PlanarArmProblem) -> None:
    lam = [[0, 0, 1, 1], [0, 0, 0, 1], [0, 0, 0, 0], [0, 0, 0, 0]]
    p = PlanarArmProblem.model_validate(arm_request(springs=None, configuration=lam, rate=1000.0))
    r = solve_planar_arm(p)
    assert_verified(r, min_samples=1000)
    assert r.configuration == lam and r.robustness == 10


def test_block_matrix_of_solution_is_block_diagonal(paper_arm: PlanarArmProblem) -> None:
    r = solve_planar_arm(paper_arm)
    arm = Arm.from_problem(paper_arm)
    A = np.array([s.a * np.exp(1j * np.deg2rad(s.alpha_deg)) for s in r.springs])
    B = np.array([s.b * np.exp(1j * np.deg2rad(s.beta_deg)) for s in r.springs])
    K = block_matrix(arm, ((1, 4), (2, 4), (1, 3)), np.array([1000.0, 600, 8000]), A, B)
    off = K - np.kron(np.eye(4), np.ones((2, 2))) * K
    assert np.max(np.abs(off)) < 1e-6  # eq. (12)
    assert constant_energy(K) == pytest.approx(r.energy)
    for s in r.springs:
        assert s.length_min <= s.length_max <= s.length_stretched + 1e-12
        assert s.force_max == pytest.approx(s.rate * s.length_max)
