"""The arm and its springs as arrays in the paper's symbols (Lin 2012, Fig. 1 and 5).

Links are numbered 1..n with 1 the ground; arrays are indexed by link number
(entry 0 unused) so that code reads like the paper's subscripts.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from schemas.planar import PlanarArmProblem

Pairs = tuple[tuple[int, int], ...]
"""Spring positions (u*, v*), 1-based, u* < v*."""


@dataclass(frozen=True)
class Arm:
    r"""An n-link planar arm: r_u, m_u and the centre of mass s_u + i e_u along q_u.

    Attributes
    ----------
    n : int
        Number of links, the ground included.
    r, m, s, e : ndarray, shape (n + 1,)
        Link length, mass, centre of mass along and across q_u, by link number
        (entries 0 and 1 unused: the ground has no length or mass here).
    theta1 : float
        Direction of q_1 from +x [rad].
    g : float
        Magnitude of gravity [m/s^2]; it points along -y.
    """

    n: int
    r: NDArray[np.float64]
    m: NDArray[np.float64]
    s: NDArray[np.float64]
    e: NDArray[np.float64]
    theta1: float
    g: float

    @classmethod
    def from_problem(cls, problem: PlanarArmProblem) -> Arm:
        """The arm of a validated request (degrees converted to radians here, once)."""
        n = problem.n
        pad = [0.0, 0.0]
        return cls(
            n=n,
            r=np.array(pad + [lk.length for lk in problem.links]),
            m=np.array(pad + [lk.mass for lk in problem.links]),
            s=np.array(pad + [lk.com for lk in problem.links]),
            e=np.array(pad + [lk.com_offset for lk in problem.links]),
            theta1=float(np.deg2rad(problem.ground_angle_deg)),
            g=float(problem.gravity),
        )

    def gravity_scale(self) -> float:
        """Largest gravity torque about J12, arm stretched horizontally [N m] (> 0)."""
        reach = np.cumsum(self.r) - self.r + np.hypot(self.s, self.e)  # |J12 -> com_u| bound
        scale = float(self.g * np.sum(self.m[2:] * reach[2:]))
        # Zero only for one link with its centre of mass on J12 (no torque at all): then the
        # weight times the link's length keeps residuals finite.
        return scale if scale > 0 else float(self.g * np.sum(self.m[2:] * self.r[2:]))


def robustness(pairs: Pairs) -> int:
    r"""Robustness index :math:`R(\Lambda) = \sum_j {}^jn_D` with :math:`{}^jn_D = v^* - u^* + 1`.

    Eqs. (32)-(33): the number of nonzero diagonal blocks each spring adds; lower is
    more robust.
    """
    return int(sum(v - u + 1 for u, v in pairs))  # eqs. (32), (33)


def matrix(n: int, pairs: Pairs) -> list[list[int]]:
    r"""The spring configuration matrix :math:`\Lambda` (n x n, 0/1, strictly upper)."""
    lam = [[0] * n for _ in range(n)]
    for u, v in pairs:
        lam[u - 1][v - 1] = 1
    return lam


def pairs_of(lam: list[list[int]]) -> Pairs:
    r"""The spring positions of a configuration matrix :math:`\Lambda`."""
    return tuple((i + 1, j + 1) for i, row in enumerate(lam) for j, x in enumerate(row) if x)
