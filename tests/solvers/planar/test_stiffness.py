"""The stiffness block matrix (eqs. 4-13) against the point-position energy (no shared formula)."""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from schemas.planar import PlanarArmProblem
from solvers.planar.arm import Arm
from solvers.planar.check import Springs, link_angles, potential, sample_joints
from solvers.planar.stiffness import block_matrix, pretensile_energy, spring_blocks


@st.composite
def arms_and_springs(
    draw: st.DrawFn,
) -> tuple[Arm, tuple[tuple[int, int], ...], np.ndarray, np.ndarray, np.ndarray]:
    n = draw(st.integers(2, 6))
    seed = draw(st.integers(0, 2**31))
    rng = np.random.default_rng(seed)
    links = []
    for _ in range(n - 1):
        length = float(rng.uniform(0.1, 1.0))
        links.append(
            {
                "length": length,
                "mass": float(rng.uniform(0.5, 30)),
                "com": float(length * rng.uniform(0, 1)),
                "com_offset": float(rng.uniform(-0.1, 0.1)),
            }
        )
    p = PlanarArmProblem(
        type="planar_arm", links=links, rate=1.0, ground_angle_deg=float(rng.uniform(0, 360))
    )
    arm = Arm.from_problem(p)
    allp = [(u, v) for u in range(1, n + 1) for v in range(u + 1, n + 1)]
    pick = rng.choice(len(allp), size=int(rng.integers(1, len(allp) + 1)), replace=False)
    pairs = tuple(allp[i] for i in sorted(pick))
    N = len(pairs)
    k = rng.uniform(100, 5000, N)
    A = rng.uniform(0, 0.5, N) * np.exp(1j * rng.uniform(-np.pi, np.pi, N))
    B = rng.uniform(0, 0.5, N) * np.exp(1j * rng.uniform(-np.pi, np.pi, N))
    return arm, pairs, k, A, B


@given(arms_and_springs())
def test_eq6_eq10_quadratic_form_is_the_point_energy(case: tuple) -> None:
    arm, pairs, k, A, B = case
    K = block_matrix(arm, pairs, k, A, B)
    assert np.allclose(K, K.T)  # K_vu = K_uv^T (Sec. II.A)
    phi = sample_joints(arm.n, 50, 1)
    theta = link_angles(arm, phi)[:, 1:]
    Q = np.stack([np.cos(theta), np.sin(theta)], axis=-1).reshape(len(phi), -1)
    quad = 0.5 * np.einsum("si,ij,sj->s", Q, K, Q)
    springs = Springs(pairs, k, np.abs(A), np.angle(A), np.abs(B), np.angle(B))
    np.testing.assert_allclose(quad, potential(arm, springs, phi), rtol=1e-10, atol=1e-9)


@given(arms_and_springs())
def test_eq31_pretensile_energy_is_a_quarter_trace(case: tuple) -> None:
    arm, pairs, k, A, B = case
    for j in range(len(pairs)):
        one = (pairs[j],)
        Z = spring_blocks(arm, one, k[j : j + 1], A[j : j + 1], B[j : j + 1])
        # tr of the 2x2 diagonal blocks is twice the real diagonal of Z.
        assert np.isclose(
            2 * np.trace(Z).real / 4,
            pretensile_energy(arm, one, k[j : j + 1], A[j : j + 1], B[j : j + 1])[0],
        )


def test_lin2012_eq34_gravity_blocks(paper_arm: PlanarArmProblem) -> None:
    arm = Arm.from_problem(paper_arm)
    K = block_matrix(arm, (), np.zeros(0), np.zeros(0, complex), np.zeros(0, complex))
    g = 9.81
    m2, m3, m4 = 4.55, 11.42, 42.60
    expect = {
        (0, 1): -(m2 * g * 0.127 + (m3 + m4) * g * 0.127),  # (34a)
        (0, 2): -(m3 * g * 0.378 + m4 * g * 0.757),  # (34b)
        (0, 3): -m4 * g * 0.140,  # (34c)
    }
    for (u, v), val in expect.items():
        np.testing.assert_allclose(
            K[2 * u : 2 * u + 2, 2 * v : 2 * v + 2], val * np.eye(2), atol=1e-9
        )
    for u, v in [(1, 2), (1, 3), (2, 3)]:  # (34d)
        assert not K[2 * u : 2 * u + 2, 2 * v : 2 * v + 2].any()
