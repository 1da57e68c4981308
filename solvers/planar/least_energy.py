r"""The least pretensile energy (Lin 2012, eq. 31) on a family of balancing attachments.

Where the balance equations leave free parameters (rank of their Jacobian < 4N), every
point of the solution set balances the arm, and the paper asks for the one of least
pretensile energy

.. math:: \sum_j \tfrac12 k_j \big(a_j^2 + b_j^2 + \textstyle\sum_{u^*<i<v^*} r_i^2\big),

whose spanned links' part is fixed by the arrangement, so what is minimized is
:math:`\sum_j k_j(|A_j|^2 + |B_j|^2)/2`. :func:`kkt_newton` finds the nearest stationary
point; :func:`bounded_least_energy` (SLSQP) moves inside ``attachment_limit`` when that
point lies outside; :func:`least_energy_member` chooses among the solutions found.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import qr
from scipy.optimize import minimize

from solvers.planar.balance import (
    BalanceSystem,
    Reduction,
    jacobian_rank,
    levenberg_marquardt,
    unpack,
)
from solvers.planar.stiffness import Complex, Real


def bounded_least_energy(
    system: BalanceSystem, x0: Real, k: Real, *, limit: float | None, scale: float, tol: float
) -> Real | None:
    r"""Least :math:`\sum_j k_j(|A_j|^2 + |B_j|^2)/2` on the solution set, within ``limit``.

    SLSQP in the coordinates y of the linear blocks' solutions (:class:`Reduction`), so
    that only the N bilinear blocks remain as equality constraints; of those, dependent
    ones are dropped first (pivoted QR of their Jacobian at x0), since SLSQP needs
    independent constraints. Returns None when it ends off the solution set.
    """
    red = Reduction.of(system)
    d = red.Z.shape[1]
    z0 = np.concatenate([unpack(x0)[0].conj(), unpack(x0)[1]])
    y0c = red.Z.T @ (z0 - red.zp)
    y0 = np.concatenate([y0c.real, y0c.imag])
    wz = np.concatenate([k, k])  # eq. (31) is sum k |z|^2 / 2 plus a fixed part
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
    r = jacobian_rank(J0)
    _, _, piv = qr(J0.T, pivoting=True, mode="economic")
    keep = np.sort(piv[:r])
    cons: list[dict[str, object]] = []
    if r:
        cons.append({"type": "eq", "fun": lambda y: eq(y)[keep], "jac": lambda y: eq_jac(y)[keep]})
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
    res = minimize(
        fun, y0, jac=jac, constraints=cons, method="SLSQP", options={"maxiter": 500, "ftol": 1e-12}
    )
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


def kkt_newton(
    system: BalanceSystem, x0: Real, k: Real, *, scale: float, tol: float, max_iter: int = 40
) -> Real | None:
    r"""Newton's method on the KKT conditions of least pretensile energy on E(x) = 0.

    .. math:: W x + J^T\lambda = 0, \qquad r(x) = 0, \qquad W = \operatorname{diag}(k)

    The Hessian of the Lagrangian is exact (E is bilinear); dependent equations make the
    KKT matrix singular, so each step is a least-squares solve. Returns None when it
    does not converge to a point of no higher energy than x0.
    """
    w = np.tile(k, 4)  # W: eq. (31) is x^T W x / 2 plus a fixed part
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


def within(x: Real, limit: float | None) -> bool:
    """True when every |A_j| and |B_j| is at most ``limit`` (to a relative 1e-9)."""
    if limit is None:
        return True
    A, B = unpack(x)
    return bool(np.all(np.abs(A) <= limit * (1 + 1e-9)) and np.all(np.abs(B) <= limit * (1 + 1e-9)))


def least_energy_member(
    system: BalanceSystem,
    found: list[Real],
    k: Real,
    *,
    free: int,
    limit: float | None,
    scale: float,
    tol: float,
) -> tuple[Real | None, float]:
    """The solution of least pretensile energy within ``limit``, from the solutions found.

    Each solution of a family (``free`` > 0) first moves to its nearest least-energy
    point (:func:`kkt_newton`); one beyond ``limit`` moves inside it by
    :func:`bounded_least_energy`, or is dropped. Returns the chosen point (None when
    none is within ``limit``) and the smallest largest attachment among the solutions,
    the bound that would have been needed [m].
    """
    w = np.tile(k, 4)
    candidates: list[Real] = []
    need = float("inf")
    for x in found:
        if free > 0:
            y = kkt_newton(system, x, k, scale=scale, tol=tol)
            x = x if y is None else y
        A_, B_ = unpack(x)
        need = min(need, float(max(np.max(np.abs(A_)), np.max(np.abs(B_)))))
        if not within(x, limit):
            y = bounded_least_energy(system, x, k, limit=limit, scale=scale, tol=tol)
            if y is None:
                continue
            x = y
        candidates.append(x)
    candidates = [x for x in candidates if within(x, limit)]
    if not candidates:
        return None, need
    return min(candidates, key=lambda y: float(np.sum(w * y * y))), need
