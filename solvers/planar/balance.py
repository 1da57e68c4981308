r"""The balance equations (Lin 2012, eqs. 15 and 17) and their numerical solution.

With the rates :math:`k_j` given, every off-diagonal block must vanish. In complex form
(see :mod:`solvers.planar.stiffness`) block (u, v), u < v, reads

.. math:: E_{uv} = {}^gK_{1v}[u = 1] + \sum_j k_j \bar t_{ju} t_{jv} = 0,

which is bilinear in the unknowns :math:`A_j = a_j e^{i\alpha_j}`, :math:`B_j = b_j e^{i\beta_j}`:
:math:`E = C + P(\bar A \circ B) + Q_A \bar A + Q_B B` with real coefficient matrices. The real
and imaginary parts give the paper's n(n-1) equations in 4N unknowns (Sec. III).

Here: the system (:class:`BalanceSystem`) with its analytic Jacobian and the two proofs
that no solution exists (:meth:`~BalanceSystem.inconsistency`,
:meth:`~BalanceSystem.deficiency`); the linear blocks solved once (:class:`Reduction`)
and damped complex Newton on the bilinear rest (:func:`reduced_newton`); and
Levenberg-Marquardt on the full real system (:func:`levenberg_marquardt`). The multi-start
solve is :mod:`solvers.planar.attachments`, the least-energy member of a solution family
:mod:`solvers.planar.least_energy`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import maximum_bipartite_matching

from solvers.planar.arm import Arm, Pairs
from solvers.planar.stiffness import Complex, Real, gravity_blocks

Proof = tuple[str, str]
"""Why no attachments exist: (code, detail); the result's reason is ``f"{code}: {detail}"``."""


@dataclass(frozen=True)
class BalanceSystem:
    r"""Coefficients of :math:`E = C + P(\bar A \circ B) + Q_A \bar A + Q_B B`, a row per block.

    Attributes
    ----------
    blocks : list of (u, v)
        The upper off-diagonal blocks, u < v, in row order.
    C : complex ndarray, shape (M,)
        Gravity (eq. 34) plus the products :math:`k_j r_u r_v` of springs spanning both links.
    P, QA, QB : ndarray, shape (M, N)
        :math:`-k_j` at :math:`(u^*, v^*)`; :math:`-k_j r_v` at :math:`(u^*, v)`;
        :math:`k_j r_u` at :math:`(u, v^*)`.
    """

    blocks: list[tuple[int, int]]
    C: Complex
    P: Real
    QA: Real
    QB: Real

    @classmethod
    def build(cls, arm: Arm, pairs: Pairs, k: Real) -> BalanceSystem:
        """Assemble eqs. (15) and (17) for springs ``pairs`` of rates ``k``."""
        n = arm.n
        blocks = [(u, v) for u in range(1, n + 1) for v in range(u + 1, n + 1)]
        row = {b: i for i, b in enumerate(blocks)}
        M, N = len(blocks), len(pairs)
        G = gravity_blocks(arm)
        C = np.zeros(M, dtype=complex)
        for v in range(2, n + 1):
            C[row[(1, v)]] += G[v]  # eq. (15)
        P, QA, QB = np.zeros((M, N)), np.zeros((M, N)), np.zeros((M, N))
        for j, (us, vs) in enumerate(pairs):
            # Spring j's block (u, v) is k_j conj(t_u) t_v (eq. 5), added to eq. (15) when
            # u = 1 and to eq. (17) otherwise.
            for u in range(us, vs):
                for v in range(u + 1, vs + 1):
                    i = row[(u, v)]
                    if u == us and v == vs:
                        P[i, j] = -k[j]
                    elif u == us:
                        QA[i, j] = -k[j] * arm.r[v]
                    elif v == vs:
                        QB[i, j] = k[j] * arm.r[u]
                    else:
                        C[i] += k[j] * arm.r[u] * arm.r[v]
        return cls(blocks, C, P, QA, QB)

    def residual(self, x: Real) -> Real:
        """Re and Im of every :math:`E_{uv}` [N m], for x = [Re A, Im A, Re B, Im B]."""
        A, B = unpack(x)
        E = self.C + self.P @ (A.conj() * B) + self.QA @ A.conj() + self.QB @ B
        return np.concatenate([E.real, E.imag])

    def jacobian(self, x: Real) -> Real:
        """Analytic d(residual)/dx, shape (2M, 4N)."""
        A, B = unpack(x)
        dA = self.P * B + self.QA  # d E / d conj(A_j)
        dB = self.P * A.conj() + self.QB  # d E / d B_j
        # conj(A) = ReA - i ImA, B = ReB + i ImB.
        top = np.hstack([dA.real, dA.imag, dB.real, -dB.imag])
        bot = np.hstack([dA.imag, -dA.real, dB.imag, dB.real])
        return np.vstack([top, bot])

    def inconsistency(self, *, scale: float, tol: float) -> Proof | None:
        r"""A proof that no solution exists, or None: the linear blocks contradict each other.

        Only block :math:`(u^*_j, v^*_j)` holds the product :math:`\bar A_j B_j`; every other
        block is linear in :math:`(\bar A, B)` with real coefficients. When that linear
        system has no solution, neither has the whole; this is a proof for this arm, not a
        count (e.g. K12 and K13 reached only by the same ground springs need
        :math:`{}^gK_{12}/r_2 = {}^gK_{13}/r_3`).
        """
        lin = ~np.any(self.P != 0, axis=1)
        if not lin.any():
            return None
        L = np.hstack([self.QA, self.QB])[lin]
        rhs = -self.C[lin]
        if not L.any():
            res = np.abs(rhs)
        else:
            zr = np.linalg.lstsq(L, rhs.real, rcond=None)[0]
            zi = np.linalg.lstsq(L, rhs.imag, rcond=None)[0]
            res = np.abs(L @ (zr + 1j * zi) - rhs)
        if np.max(res) <= tol * scale * 1e3:
            return None
        names = [self.blocks[i] for i in np.flatnonzero(lin)]
        worst = [names[i] for i in np.argsort(-res)[:4] if res[i] > tol * scale * 1e3]
        listed = ", ".join(f"K{u}{v}" for u, v in worst)
        return (
            "inconsistent",
            f"the blocks {listed}, linear in the same attachments, contradict each other "
            f"(least-squares residual {np.max(res):.4g} N m, "
            f"{np.max(res) / scale:.3g} of the largest gravity torque)",
        )

    def deficiency(self) -> Proof | None:
        """A structural reason no solution can exist, or None (a necessary test only).

        An equation row needs an unknown; 2 real equations per loaded block are matched
        to the 2 real unknowns of each A_j, B_j that reaches it (a bipartite matching,
        which generalizes the paper's row and column counts C3 and C4).
        """
        touch = (self.P != 0) | (self.QA != 0) | (self.QB != 0)
        live = np.abs(self.C) > 0
        for i, (u, v) in enumerate(self.blocks):
            if live[i] and not touch[i].any():
                return (
                    "unloaded_gap",
                    f"block K{u}{v} carries load but no spring attachment reaches it",
                )
        needs = touch.any(axis=1) | live
        rows = np.flatnonzero(needs)
        if rows.size == 0:
            return None
        N = self.P.shape[1]
        # Unknown columns: A_j (2 reals) and B_j (2 reals); equations: 2 per block.
        reachA = (self.P != 0) | (self.QA != 0)
        reachB = (self.P != 0) | (self.QB != 0)
        reach = np.hstack([reachA, reachA, reachB, reachB])[rows]  # (R, 4N)
        graph = csr_matrix(np.vstack([reach, reach]).astype(np.int8))
        match = maximum_bipartite_matching(graph, perm_type="column")
        unmatched = np.flatnonzero(match < 0)
        if unmatched.size == 0:
            return None
        blk = self.blocks[rows[unmatched[0] % rows.size]]
        return (
            "structural",
            f"{2 * rows.size} equations but at most {2 * rows.size - unmatched.size} can be met "
            f"by the {4 * N} unknowns (first unmet: block K{blk[0]}{blk[1]})",
        )


@dataclass(frozen=True)
class Reduction:
    r"""The linear blocks solved once: :math:`z = (\bar A, B) = z_p + Z y`.

    Every block but the springs' own :math:`(u^*_j, v^*_j)` is linear in z with real
    coefficients, so its solutions form an affine subspace; what is left are the N
    bilinear blocks, holomorphic polynomials in the complex coordinates y, which
    Newton's method in complex arithmetic solves from most starts.
    """

    zp: Complex
    Z: Real
    rows: NDArray[np.intp]

    @classmethod
    def of(cls, system: BalanceSystem) -> Reduction:
        lin = ~np.any(system.P != 0, axis=1)
        L = np.hstack([system.QA, system.QB])[lin]
        n2 = L.shape[1]
        if L.shape[0] == 0 or not L.any():
            return cls(np.zeros(n2, dtype=complex), np.eye(n2), np.flatnonzero(~lin))
        _, sv, Vt = np.linalg.svd(L)
        rank = int(np.sum(sv > sv[0] * 1e-10))
        rhs = -system.C[lin]
        zp = (
            np.linalg.lstsq(L, rhs.real, rcond=None)[0]
            + 1j * np.linalg.lstsq(L, rhs.imag, rcond=None)[0]
        )
        return cls(zp, Vt[rank:].T, np.flatnonzero(~lin))

    def bilinear(self, system: BalanceSystem, y: Complex) -> tuple[Complex, Complex]:
        """The bilinear blocks F(y) and their complex Jacobian dF/dy."""
        N = system.P.shape[1]
        z = self.zp + self.Z @ y
        cA, B = z[:N], z[N:]
        P, QA, QB = system.P[self.rows], system.QA[self.rows], system.QB[self.rows]
        F = system.C[self.rows] + P @ (cA * B) + QA @ cA + QB @ B
        dz = np.hstack([P * B + QA, P * cA + QB])
        return F, dz @ self.Z

    def point(self, y: Complex) -> Real:
        """x = [Re A, Im A, Re B, Im B] of the coordinates y."""
        z = self.zp + self.Z @ y
        N = z.size // 2
        return pack(z[:N].conj(), z[N:])


def reduced_newton(
    system: BalanceSystem,
    red: Reduction,
    y0: Complex,
    *,
    scale: float,
    tol: float,
    max_iter: int = 60,
) -> tuple[Real, float]:
    """Damped complex Newton on the bilinear blocks; returns (x, max |residual| / scale)."""
    y = y0.copy()
    F, Jy = red.bilinear(system, y)
    norm = float(np.linalg.norm(F))
    for _ in range(max_iter):
        if F.size == 0 or np.max(np.abs(F)) <= tol * scale * 1e-2:
            break
        step = np.linalg.lstsq(Jy, -F, rcond=None)[0]
        t = 1.0
        for _ in range(12):
            Fn, Jn = red.bilinear(system, y + t * step)
            nn = float(np.linalg.norm(Fn))
            if nn < norm:
                break
            t *= 0.5
        else:
            break
        y, F, Jy, norm = y + t * step, Fn, Jn, nn
    x = red.point(y)
    return x, float(np.max(np.abs(system.residual(x)))) / scale


def unpack(x: Real) -> tuple[Complex, Complex]:
    """(A, B) from x = [Re A, Im A, Re B, Im B]."""
    N = x.size // 4
    return x[:N] + 1j * x[N : 2 * N], x[2 * N : 3 * N] + 1j * x[3 * N :]


def pack(A: Complex, B: Complex) -> Real:
    """x = [Re A, Im A, Re B, Im B] from (A, B)."""
    return np.concatenate([A.real, A.imag, B.real, B.imag])


def levenberg_marquardt(
    system: BalanceSystem, x0: Real, *, scale: float, tol: float, max_iter: int = 100
) -> tuple[Real, float]:
    """Levenberg-Marquardt (Nielsen's damping update); returns (x, max |residual| / scale).

    Hand-written rather than :func:`scipy.optimize.least_squares` because it stops at an
    absolute residual (``tol * scale``), which least_squares cannot: in the n = 6 verified
    search least_squares took 3 (starts) to 10 (polishes) times as long a call, the search
    twice as long, and 9 of 719 polishes ended above tol against 1 here (issue 11).
    """
    x = x0.copy()
    f = system.residual(x)
    cost = float(f @ f)
    J = system.jacobian(x)
    H = J.T @ J
    lam = 1e-3
    nu = 2.0
    for _ in range(max_iter):
        if np.max(np.abs(f)) <= tol * scale:
            break
        g = J.T @ f
        try:
            D = np.maximum(np.diag(H), 1e-12 * (float(np.max(np.diag(H))) + 1e-300))
            step = np.linalg.solve(H + lam * np.diag(D), -g)
        except np.linalg.LinAlgError:
            lam, nu = lam * nu, nu * 2
            continue
        xn = x + step
        fn = system.residual(xn)
        cn = float(fn @ fn)
        predicted = -float(step @ g) - 0.5 * float(step @ (H @ step))
        rho = (cost - cn) / predicted if predicted > 0 else -1.0
        if rho > 0:
            x, f, cost = xn, fn, cn
            J = system.jacobian(x)
            H = J.T @ J
            # rho is capped at 1 before the cube: a huge rho (stiff springs, tiny predicted
            # decrease) raised OverflowError in Python floats, and gives 1/3 either way.
            lam *= max(1 / 3, 1 - (2 * min(rho, 1.0) - 1) ** 3)
            nu = 2.0
        else:
            lam, nu = lam * nu, nu * 2
            if nu > 1e12:
                break
    return x, float(np.max(np.abs(f))) / scale


def jacobian_rank(J: Real) -> int:
    """Numerical rank of a Jacobian (singular values above 1e-9 of the largest)."""
    if J.size == 0:
        return 0
    sv = np.linalg.svd(J, compute_uv=False)
    return int(np.sum(sv > sv[0] * 1e-9)) if sv[0] > 0 else 0
