r"""Solve the balance equations (Lin 2012, eqs. 15 and 17) for the spring attachments.

With the rates :math:`k_j` given, every off-diagonal block must vanish. In complex form
(see :mod:`solvers.planar.stiffness`) block (u, v), u < v, reads

.. math:: E_{uv} = {}^gK_{1v}[u = 1] + \sum_j k_j \bar t_{ju} t_{jv} = 0,

which is bilinear in the unknowns :math:`A_j = a_j e^{i\alpha_j}`, :math:`B_j = b_j e^{i\beta_j}`:
:math:`E = C + P(\bar A \circ B) + Q_A \bar A + Q_B B` with real coefficient matrices. The real
and imaginary parts give the paper's n(n-1) equations in 4N unknowns (Sec. III).

The solver runs Levenberg-Marquardt with the analytic Jacobian from several starts, keeps
the converged points and, where the solution set has free parameters (rank of the
Jacobian < 4N), moves along it to the least total pretensile energy (eq. 31) within the
attachment bound, by SLSQP on an independent subset of the equations.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import minimize
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import maximum_bipartite_matching

from solvers.planar.arm import Arm, Pairs
from solvers.planar.stiffness import Complex, Real, gravity_blocks

REASONS = {
    "solved": "The balance equations (15) and (17) are satisfied.",
    "unloaded_gap": "A block carries a load that no spring attachment can cancel.",
    "inconsistent": "Blocks that are linear in the same attachments demand different values "
    "of them.",
    "structural": "Fewer independent unknowns reach a set of blocks than the equations "
    "they must satisfy.",
    "no_solution": "No start reached attachments satisfying the balance equations (a search "
    "result, not a proof that none exist; `inconsistent` is a proof).",
    "out_of_bounds": "Every solution found puts an attachment beyond attachment_limit.",
}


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

    def inconsistency(self, *, scale: float, tol: float) -> str | None:
        r"""An exact reason no solution exists, or None: the linear blocks contradict each other.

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
            f"inconsistent: the blocks {listed}, linear in the same attachments, contradict "
            f"each other (least-squares residual {np.max(res):.4g} N m, "
            f"{np.max(res) / scale:.3g} of the largest gravity torque)"
        )

    def deficiency(self) -> str | None:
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
                    f"unloaded_gap: block K{u}{v} carries load but no spring attachment "
                    "reaches it"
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
            f"structural: {2 * rows.size} equations but at most {2 * rows.size - unmatched.size} "
            f"can be met by the {4 * N} unknowns (first unmet: block K{blk[0]}{blk[1]})"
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
        zp = np.linalg.lstsq(L, rhs.real, rcond=None)[0] + 1j * np.linalg.lstsq(
            L, rhs.imag, rcond=None
        )[0]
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
    system: BalanceSystem, red: Reduction, y0: Complex, *, scale: float, tol: float,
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


@dataclass(frozen=True)
class Attachments:
    """A solution of the balance equations, or why there is none."""

    code: str
    message: str
    A: Complex
    B: Complex
    residual: float
    free_parameters: int


def levenberg_marquardt(
    system: BalanceSystem, x0: Real, *, scale: float, tol: float, max_iter: int = 100
) -> tuple[Real, float]:
    """Levenberg-Marquardt (Nielsen's damping update); returns (x, max |residual| / scale)."""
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
            lam *= max(1 / 3, 1 - (2 * rho - 1) ** 3)
            nu = 2.0
        else:
            lam, nu = lam * nu, nu * 2
            if nu > 1e12:
                break
    return x, float(np.max(np.abs(f))) / scale


def _rank(J: Real) -> int:
    if J.size == 0:
        return 0
    sv = np.linalg.svd(J, compute_uv=False)
    return int(np.sum(sv > sv[0] * 1e-9)) if sv[0] > 0 else 0


def least_energy(
    system: BalanceSystem, x0: Real, k: Real, *, limit: float | None, scale: float, tol: float
) -> Real | None:
    r"""Least :math:`\sum_j k_j(|A_j|^2 + |B_j|^2)/2` on the solution set, within ``limit``.

    SLSQP in the coordinates y of the linear blocks' solutions (:class:`Reduction`), so
    that only the N bilinear blocks remain as equality constraints; of those, dependent
    ones are dropped first (pivoted QR of their Jacobian at x0), since SLSQP needs
    independent constraints. Returns None when it ends off the solution set.
    """
    from scipy.linalg import qr

    red = Reduction.of(system)
    d = red.Z.shape[1]
    z0 = np.concatenate([unpack(x0)[0].conj(), unpack(x0)[1]])
    y0c = red.Z.T @ (z0 - red.zp)
    y0 = np.concatenate([y0c.real, y0c.imag])
    wz = np.concatenate([k, k])
    e0 = max(float(np.sum(wz * np.abs(z0) ** 2)), 1e-300)

    def zof(y: Real) -> Complex:
        return red.zp + red.Z @ (y[:d] + 1j * y[d:])

    def fun(y: Real) -> float:
        return float(np.sum(wz * np.abs(zof(y)) ** 2)) / e0

    def jac(y: Real) -> Real:
        g = 2 * (red.Z.T @ (wz * zof(y)))  # d/dRe y and d/dIm y of sum w |z|^2
        return np.concatenate([g.real, g.imag]) / e0

    def eq(y: Real) -> Real:
        F, _ = red.bilinear(system, y[:d] + 1j * y[d:])
        return np.concatenate([F.real, F.imag]) / scale

    def eq_jac(y: Real) -> Real:
        _, Jy = red.bilinear(system, y[:d] + 1j * y[d:])
        # F holomorphic: dF/dRe y = Jy, dF/dIm y = i Jy.
        return np.block([[Jy.real, -Jy.imag], [Jy.imag, Jy.real]]) / scale

    J0 = eq_jac(y0)
    r = _rank(J0)
    _, _, piv = qr(J0.T, pivoting=True, mode="economic")
    keep = np.sort(piv[:r])
    cons: list[dict[str, object]] = []
    if r:
        cons.append({"type": "eq", "fun": lambda y: eq(y)[keep],
                     "jac": lambda y: eq_jac(y)[keep]})
    if limit is not None:
        Zc = red.Z.astype(complex)

        def room(y: Real) -> Real:
            return 1 - np.abs(zof(y)) ** 2 / limit**2

        def room_jac(y: Real) -> Real:
            z = zof(y)
            # d|z_i|^2/dRe y = 2 Re(conj z_i Z_i), d/dIm y = 2 Re(conj z_i i Z_i).
            g = z.conj()[:, None] * Zc
            return -2 * np.hstack([g.real, -g.imag]) / limit**2

        cons.append({"type": "ineq", "fun": room, "jac": room_jac})
    res = minimize(fun, y0, jac=jac, constraints=cons, method="SLSQP",
                   options={"maxiter": 500, "ftol": 1e-12})
    x = red.point(res.x[:d] + 1j * res.x[d:])
    # Polish back onto the solution set: SLSQP meets constraints only to its own tolerance.
    x, err = levenberg_marquardt(system, x, scale=scale, tol=tol * 1e-3, max_iter=50)
    return x if err <= tol else None


def _lagrangian_hessian(system: BalanceSystem, lam: Real) -> Real:
    r"""Hessian of :math:`\lambda^T r(x)`: constant per spring, since E is bilinear.

    :math:`\bar A B = (a_r b_r + a_i b_i) + i(a_r b_i - a_i b_r)`, weighted by
    :math:`c_r = \lambda_{re}^T P` and :math:`c_i = \lambda_{im}^T P`.
    """
    M, N = system.P.shape
    cr = lam[:M] @ system.P
    ci = lam[M:] @ system.P
    H = np.zeros((4 * N, 4 * N))
    j = np.arange(N)
    ar, ai, br, bi = j, N + j, 2 * N + j, 3 * N + j
    for (p, q), c in (((ar, br), cr), ((ar, bi), ci), ((ai, bi), cr), ((ai, br), -ci)):
        H[p, q] = c
        H[q, p] = c
    return H


def least_energy_newton(
    system: BalanceSystem, x0: Real, k: Real, *, scale: float, tol: float, max_iter: int = 40
) -> Real | None:
    r"""Newton's method on the KKT conditions of least pretensile energy on E(x) = 0.

    .. math:: W x + J^T\lambda = 0, \qquad r(x) = 0, \qquad W = \operatorname{diag}(k)

    The Hessian of the Lagrangian is exact (E is bilinear); dependent equations make the
    KKT matrix singular, so each step is a least-squares solve. Returns None when it
    does not converge to a point of no higher energy than x0.
    """
    w = np.tile(k, 4)
    x = x0.copy()
    J = system.jacobian(x)
    lam: Real = np.asarray(np.linalg.lstsq(J.T, -w * x, rcond=None)[0], dtype=float)
    n, m = x.size, lam.size
    for _ in range(max_iter):
        r = system.residual(x)
        J = system.jacobian(x)
        grad = w * x + J.T @ lam
        if np.max(np.abs(r)) <= tol * scale and np.max(np.abs(grad)) <= 1e-9 * (
            np.max(np.abs(w * x)) + 1e-300
        ):
            break
        KKT = np.zeros((n + m, n + m))
        KKT[:n, :n] = _lagrangian_hessian(system, lam)
        KKT[:n, :n] += np.diag(w)
        KKT[:n, n:] = J.T
        KKT[n:, :n] = J
        step = np.linalg.lstsq(KKT, -np.concatenate([grad, r]), rcond=None)[0]
        x = x + step[:n]
        lam = lam + step[n:]
        if not np.all(np.isfinite(x)):
            return None
    x, err = levenberg_marquardt(system, x, scale=scale, tol=tol * 1e-3, max_iter=30)
    if err > tol or float(w @ (x * x)) > float(w @ (x0 * x0)) * (1 + 1e-9):
        return None
    return x


def _within(x: Real, limit: float | None) -> bool:
    if limit is None:
        return True
    A, B = unpack(x)
    return bool(np.all(np.abs(A) <= limit * (1 + 1e-9)) and np.all(np.abs(B) <= limit * (1 + 1e-9)))


def solve_attachments(
    arm: Arm,
    pairs: Pairs,
    k: Real,
    *,
    limit: float | None = None,
    starts: int = 8,
    enough: int = 3,
    tol: float = 1e-10,
    seed: int = 0,
    screen: bool = True,
) -> Attachments:
    r"""Attachments :math:`(A_j, B_j)` zeroing every off-diagonal block, least pretensile energy.

    Parameters
    ----------
    arm : Arm
    pairs : tuple of (u*, v*)
        Spring positions (1-based, 1 = ground).
    k : ndarray, shape (N,)
        Spring rates [N/m].
    limit : float, optional
        Largest |A_j| and |B_j| accepted [m].
    starts, enough : int
        Levenberg-Marquardt starts tried; stop after ``enough`` of them converge.
    tol : float
        Largest residual of (15) and (17) accepted, relative to the largest m g l.
    screen : bool
        Run the structural test first and give up at once when it fails.

    Returns
    -------
    Attachments
        ``code`` is a key of :data:`REASONS`.
    """
    system = BalanceSystem.build(arm, pairs, k)
    N = len(pairs)
    nothing = np.zeros(N, dtype=complex)
    scale = arm.gravity_scale()
    why = system.inconsistency(scale=scale, tol=tol)
    if why is not None:
        return Attachments("inconsistent", why, nothing, nothing, float("inf"), 0)
    if screen:
        why = system.deficiency()
        if why is not None:
            code = why.split(":", 1)[0]
            return Attachments(code, why, nothing, nothing, float("inf"), 0)
    rng = np.random.default_rng(seed)
    # Two length scales for the starts: the links', and the one that balances the largest
    # gravity block with the mean rate (|G| ~ k a b), which matters for soft springs.
    size = float(np.mean(arm.r[2:])) if arm.n > 2 else 0.1
    reach_g = float(np.sqrt(np.max(np.abs(system.C)) / np.mean(k)))
    bases = (size, max(reach_g, 1e-3))
    found: list[Real] = []
    best, reach = float("inf"), 0.0
    free: int | None = None
    red = Reduction.of(system)
    d = red.Z.shape[1]
    s = 0
    # Reduced complex Newton first: `starts` tries, up to 4 times as many while the best
    # residual is small (a solution family with small basins); then, only when it found
    # nothing, Levenberg-Marquardt on the full real system.
    newton = starts
    for s in range(6 * starts):
        if s == newton and not found and best < 1e-2 and newton < 4 * starts:
            newton += starts
        if s >= newton and (found or s >= newton + starts):
            break
        base = bases[s % 2]
        if s < newton:
            # From the least-norm point of the linear blocks' solutions, then from random
            # points at scales from a tenth to ten times the arm's.
            spread = 0.0 if s == 0 else base * np.exp(rng.uniform(np.log(0.1), np.log(10.0)))
            y0 = spread * (rng.standard_normal(d) + 1j * rng.standard_normal(d)) / np.sqrt(2)
            x, err = reduced_newton(system, red, y0, scale=scale, tol=tol)
        else:
            mag = base * np.exp(rng.uniform(np.log(0.3), np.log(3.0), 2 * N))
            z = mag * np.exp(1j * rng.uniform(-np.pi, np.pi, 2 * N))
            x, err = levenberg_marquardt(system, pack(z[:N], z[N:]), scale=scale, tol=tol)
        if err > tol and err < 1e-3:
            x, err = levenberg_marquardt(system, x, scale=scale, tol=tol, max_iter=20)
        if err < best:
            best, reach = err, float(np.max(np.abs(x)))
        if err <= tol:
            found.append(x)
            if free is None:
                free = 4 * N - _rank(system.jacobian(x))
            # Isolated solutions: a few agreeing starts suffice. A family of solutions may
            # have several local minima of the energy on it: try every start.
            if free == 0 and len(found) >= enough:
                break
    if not found:
        msg = (
            f"no_solution: none of {s + 1} starts reached a solution; the best leaves "
            f"{best:.3g} of the largest gravity torque, with attachments up to {reach:.3g} m"
        )
        return Attachments("no_solution", msg, nothing, nothing, best, 0)
    free = free or 0
    w = np.tile(k, 4)
    candidates: list[Real] = []
    need = float("inf")  # the smallest largest-attachment among the solutions found
    for x in found:
        if free > 0:
            y = least_energy_newton(system, x, k, scale=scale, tol=tol)
            x = x if y is None else y
        A_, B_ = unpack(x)
        need = min(need, float(max(np.max(np.abs(A_)), np.max(np.abs(B_)))))
        if not _within(x, limit):
            y = least_energy(system, x, k, limit=limit, scale=scale, tol=tol)
            if y is None:
                continue
            x = y
        candidates.append(x)
    candidates = [x for x in candidates if _within(x, limit)]
    if not candidates:
        return Attachments(
            "out_of_bounds",
            f"out_of_bounds: every solution found has an attachment beyond {limit} m "
            f"(the least needs {need:.4g} m)",
            nothing, nothing, best, free,
        )
    x = min(candidates, key=lambda y: float(np.sum(w * y * y)))
    err = float(np.max(np.abs(system.residual(x)))) / scale
    A, B = unpack(x)
    return Attachments("solved", REASONS["solved"], A, B, err, free)
