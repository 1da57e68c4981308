r"""Stiffness block matrix of zero-free-length springs on a planar arm (Lin 2012, eqs. 2-13).

Every transformation matrix here is a scaled rotation, :math:`\mathbf{T} = s\mathbf{R}(\theta)`,
so it is held as the complex number :math:`t = s e^{i\theta}`: :math:`\mathbf{T}_u^T\mathbf{T}_v`
is :math:`\bar t_u t_v` and a block :math:`x + iy` is the matrix
:math:`\begin{bmatrix} x & -y \\ y & x \end{bmatrix}`.

For spring j between links u* < v* the deformation (eq. 2) is
:math:`\mathbf{x}_j = \mathbf{b}_j - \mathbf{a}_j + \sum_{u^*<u<v^*} \mathbf{r}_u`, so its
link factors are :math:`t_{u^*} = -A_j`, :math:`t_u = r_u` between, :math:`t_{v^*} = B_j`, with
:math:`A_j = a_j e^{i\alpha_j}` and :math:`B_j = b_j e^{i\beta_j}`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from solvers.planar.arm import Arm, Pairs

Complex = NDArray[np.complex128]
Real = NDArray[np.float64]


def gravity_blocks(arm: Arm) -> Complex:
    r"""Gravity blocks :math:`{}^g\mathbf{K}_{1v}` as complex numbers, indexed by v (eqs. 9, 34).

    Gravity points along -y, so :math:`{}^gU = \sum m_i g\, y_i` with
    :math:`g\hat{\mathbf{y}} = \mathbf{T}_g\mathbf{q}_1`,
    :math:`\mathbf{T}_g = g\mathbf{R}(\pi/2 - \theta_1)`:

    .. math:: {}^g\mathbf{K}_{1v} = g\, e^{i(\theta_1 - \pi/2)}
        \Big[m_v (s_v + i e_v) + r_v \sum_{i>v} m_i\Big],

    which is eq. (34), :math:`-g[\dots]\mathbf{I}`, for the paper's ground pointing down
    (:math:`\theta_1 = 270°`). Entries 0 and 1 are 0.
    """
    outboard = np.cumsum(arm.m[::-1])[::-1] - arm.m  # sum_{i > v} m_i
    tg = arm.g * np.exp(1j * (arm.theta1 - np.pi / 2))
    G = tg * (arm.m * (arm.s + 1j * arm.e) + arm.r * outboard)  # eq. (34)
    G[:2] = 0
    return G.astype(complex)


def link_factors(arm: Arm, pairs: Pairs, A: Complex, B: Complex) -> Complex:
    r"""Link factors :math:`t_{ju}` of each spring's :math:`\mathbf{T}_u` (eq. 5), (N, n+1)."""
    t = np.zeros((len(pairs), arm.n + 1), dtype=complex)
    for j, (u, v) in enumerate(pairs):
        t[j, u + 1 : v] = arm.r[u + 1 : v]
        t[j, u] = -A[j]
        t[j, v] = B[j]
    return t


def spring_blocks(arm: Arm, pairs: Pairs, k: Real, A: Complex, B: Complex) -> Complex:
    r"""All spring blocks :math:`\sum_j k_j \bar t_{ju} t_{jv}` (eqs. 5, 11), shape (n+1, n+1)."""
    t = link_factors(arm, pairs, A, B)
    return np.einsum("j,ju,jv->uv", k, t.conj(), t)  # eq. (11), each term eq. (5)


def block_matrix(arm: Arm, pairs: Pairs, k: Real, A: Complex, B: Complex) -> Real:
    r"""The 2n x 2n block matrix :math:`\mathcal{K} = {}^g\mathcal{K} + \sum_j {}^j\mathcal{K}`.

    Eq. (11); the total potential energy is :math:`\tfrac12 \mathcal{Q}^T\mathcal{K}\mathcal{Q}`
    for :math:`\mathcal{Q} = [\mathbf{q}_1, \dots, \mathbf{q}_n]` (eqs. 6, 10).
    """
    Z = spring_blocks(arm, pairs, k, A, B)[1:, 1:]
    G = gravity_blocks(arm)[1:]
    Z[0, :] += G  # eq. (9c): half the gravity energy in row 1, half in column 1
    Z[1:, 0] += G[1:].conj()
    n = arm.n
    K = np.zeros((2 * n, 2 * n))
    K[0::2, 0::2] = Z.real
    K[1::2, 1::2] = Z.real
    K[0::2, 1::2] = -Z.imag
    K[1::2, 0::2] = Z.imag
    return K


def constant_energy(K: Real) -> float:
    r"""Energy :math:`U = \operatorname{tr}(\mathcal{K})/4` of a balanced arm (eq. 13)."""
    return float(np.trace(K) / 4)  # eq. (13)


def off_diagonal_max(K: Real) -> float:
    r"""Largest norm of an off-diagonal block :math:`\mathbf{K}_{uv}` (0 when balanced, eq. 12)."""
    n = K.shape[0] // 2
    best = 0.0
    for u in range(n):
        for v in range(u + 1, n):
            best = max(best, float(np.linalg.norm(K[2 * u : 2 * u + 2, 2 * v : 2 * v + 2], 2)))
    return best


def pretensile_energy(arm: Arm, pairs: Pairs, k: Real, A: Complex, B: Complex) -> Real:
    r"""Pretensile energy of each spring (eq. 31).

    .. math:: \tfrac14\operatorname{tr}({}^j\mathcal{K}) =
        \tfrac12 k_j\Big(a_j^2 + b_j^2 + \sum_{i=u^*+1}^{v^*-1} r_i^2\Big)
    """
    span = np.array([np.sum(arm.r[u + 1 : v] ** 2) for u, v in pairs])
    return 0.5 * k * (np.abs(A) ** 2 + np.abs(B) ** 2 + span)  # eq. (31)
