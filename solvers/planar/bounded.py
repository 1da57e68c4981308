r"""Rates chosen with the attachments, inside the limits (Lin 2012, eqs. 15 and 17, bounded).

With the rates unknown too, block (u, v) of the balance equations reads

.. math:: E_{uv} = {}^gK_{1v}[u = 1] + \sum_j k_j\big(c_{j,uv} - [uv = u^*v^*]\,\bar A_j B_j
    - [u = u^*]\,r_v \bar A_j + [v = v^*]\,r_u B_j\big) = 0,

polynomial in :math:`(k, A, B)` (:class:`RatedBalance`). Each unknown has a box from the
limits (:mod:`solvers.planar.limits`). Two phases from several starts:

1. bounded least squares on E (scipy's trust-region reflective) finds a balancing point
   inside the boxes, the rates searched in log scale;
2. SLSQP moves along the solution set to the least objective (largest spring force
   :math:`\max_j k_j(a_j + b_j + \sum r)` as the epigraph min t, F_j <= t, or the
   pretensile energy of eq. 31), with the force and shortest-length limits as inequalities;

then Levenberg-Marquardt at the rates found polishes the residual to the tolerance and the
design is kept only if it is still inside every limit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import qr
from scipy.optimize import least_squares, minimize
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import maximum_bipartite_matching
from threadpoolctl import threadpool_limits

from solvers.planar.arm import Arm, Pairs
from solvers.planar.balance import BalanceSystem, levenberg_marquardt, pack, unpack
from solvers.planar.limits import Box, exceeded, fold_and_span, spans
from solvers.planar.stiffness import Complex, Real

EPS = 1e-9
"""Smoothing of |A| = sqrt(Re^2 + Im^2 + EPS^2) [m] so the force is differentiable at 0."""


@dataclass(frozen=True)
class RatedBalance:
    r"""The balance equations with the rates as unknowns: E = Cg + Cs k + (per-unit-k terms) k."""

    arm: Arm
    pairs: Pairs
    Cg: Complex
    Cs: Complex
    unit: BalanceSystem

    @classmethod
    def build(cls, arm: Arm, pairs: Pairs) -> RatedBalance:
        """Assemble the gravity part and each spring's per-unit-rate part of eqs. (15), (17)."""
        N = len(pairs)
        gravity = BalanceSystem.build(arm, pairs, np.zeros(N))
        unit = BalanceSystem.build(arm, pairs, np.ones(N))
        Cs = np.zeros((gravity.C.size, N), dtype=complex)
        for j in range(N):
            e = np.zeros(N)
            e[j] = 1.0
            Cs[:, j] = BalanceSystem.build(arm, pairs, e).C - gravity.C
        return cls(arm, pairs, gravity.C, Cs, unit)

    def system(self, k: Real) -> BalanceSystem:
        """The fixed-rate system at rates ``k`` (:class:`~solvers.planar.balance.BalanceSystem`)."""
        u = self.unit
        return BalanceSystem(u.blocks, self.Cg + self.Cs @ k, u.P * k, u.QA * k, u.QB * k)

    def dk(self, k: Real, x: Real) -> Real:
        """d(residual)/dk, shape (2M, N)."""
        A, B = unpack(x)
        u = self.unit
        d = self.Cs + u.P * (A.conj() * B) + u.QA * A.conj() + u.QB * B
        return np.vstack([d.real, d.imag])


@dataclass(frozen=True)
class Variables:
    """z = [log k of the chosen rates, x]: which rates are free and their fixed values."""

    free: np.ndarray
    k_fixed: Real

    def split(self, z: Real) -> tuple[Real, Real]:
        """(k, x) of z."""
        nf = int(self.free.sum())
        k = self.k_fixed.copy()
        k[self.free] = np.exp(z[:nf])
        return k, z[nf:]

    def join(self, k: Real, x: Real) -> Real:
        """z of (k, x)."""
        return np.concatenate([np.log(k[self.free]), x])


def _force_parts(rb: RatedBalance, k: Real, x: Real) -> tuple[Real, Real, Real]:
    """Peak force of each spring (k times its longest length) and its gradients in k and x."""
    N = len(rb.pairs)
    A, B = unpack(x)
    na = np.sqrt(np.abs(A) ** 2 + EPS**2)
    nb = np.sqrt(np.abs(B) ** 2 + EPS**2)
    length = na + nb + spans(rb.arm, rb.pairs)
    dx = np.zeros((N, 4 * N))
    idx = np.arange(N)
    dx[idx, idx] = k * A.real / na
    dx[idx, N + idx] = k * A.imag / na
    dx[idx, 2 * N + idx] = k * B.real / nb
    dx[idx, 3 * N + idx] = k * B.imag / nb
    return k * length, np.diag(length), dx


@dataclass(frozen=True)
class Bounded:
    """A balancing design inside the limits, or the best miss."""

    ok: bool
    k: Real
    A: Complex
    B: Complex
    residual: float
    objective: float


class BoundedProgram:
    """One arrangement's program in z = (log k of the free rates, x), inside the boxes: the
    residual of phase 1 (bounded least squares), the objective and inequalities of phase 2
    (SLSQP)."""

    def __init__(
        self, rb: RatedBalance, bounds: Box, objective: str, scale: float, weight: float
    ) -> None:
        self.rb, self.bounds, self.objective = rb, bounds, objective
        self.scale, self.weight = scale, weight
        free = bounds.k_hi > bounds.k_lo
        self.v = Variables(free, np.where(free, np.nan, bounds.k_lo))
        self.lo = np.concatenate([np.log(bounds.k_lo[free]), bounds.lo])
        self.hi = np.concatenate([np.log(bounds.k_hi[free]), bounds.hi])
        self.flat = self.hi <= self.lo  # a zero-width box (e.g. across = [0, 0])

    def clip(self, z: Real) -> Real:
        """z moved into the boxes."""
        return np.clip(z, self.lo, self.hi)

    def residual(self, z: Real) -> Real:
        """Residual of eqs. (15), (17) relative to the largest gravity torque."""
        k, x = self.v.split(z)
        return self.rb.system(k).residual(x) / self.scale

    def jacobian(self, z: Real) -> Real:
        """d(residual)/dz."""
        k, x = self.v.split(z)
        Jx = self.rb.system(k).jacobian(x)
        Jk = self.rb.dk(k, x)[:, self.v.free] * k[self.v.free]
        return np.hstack([Jk, Jx]) / self.scale

    def cost(self, z: Real) -> tuple[float, Real]:
        """The objective (relative to the weight, or the weight times the reach), its gradient."""
        k, x = self.v.split(z)
        if self.objective == "energy":
            A, B = unpack(x)
            # eq. (31): k (a^2 + b^2 + sum of the spanned links' r^2) / 2 per spring
            rr = np.array([float(np.sum(self.rb.arm.r[u + 1 : v] ** 2)) for u, v in self.rb.pairs])
            e = 0.5 * k * (np.abs(A) ** 2 + np.abs(B) ** 2 + rr)
            ref = self.weight * float(np.sum(self.rb.arm.r)) + 1e-300
            gk = e[self.v.free]  # d e / d log k = e
            gx = np.concatenate([k * A.real, k * A.imag, k * B.real, k * B.imag])
            return float(np.sum(e)) / ref, np.concatenate([gk, gx]) / ref
        # max force: a smooth maximum (log-sum-exp, sharp) of the peak forces
        F, dFk, dFx = _force_parts(self.rb, k, x)
        f = F / self.weight
        sharp = 40.0
        m = float(np.max(f))
        w = np.exp(sharp * (f - m))
        w /= w.sum()
        val = m + np.log(np.sum(np.exp(sharp * (f - m)))) / sharp
        gk = (w @ dFk)[self.v.free] * k[self.v.free] / self.weight
        gx = (w @ dFx) / self.weight
        return float(val), np.concatenate([gk, gx])

    def inequalities(self, z: Real) -> Real:
        """Force and shortest-length limits, >= 0 when met (relative)."""
        k, x = self.v.split(z)
        out = []
        if self.bounds.force_max is not None:
            F, _, _ = _force_parts(self.rb, k, x)
            out.append(1.0 - F / self.bounds.force_max)
        if self.bounds.length_min is not None:
            A, B = unpack(x)
            out.append(
                (_fold(self.rb.arm, self.rb.pairs, A, B) - self.bounds.length_min)
                / max(self.bounds.length_min, 1e-3)
            )
        return np.concatenate(out) if out else np.zeros(0)


def _fold(arm: Arm, pairs: Pairs, A: Complex, B: Complex) -> Real:
    """2 max(l) - sum(l) of each spring's chain (:func:`~solvers.planar.limits.fold_and_span`):
    the shortest length over the workspace where positive (``length_range`` clips it at
    0). Unclipped and smoothed, so that a spring that folds to zero still has a gradient
    towards the ends that stop it folding: clipped, SLSQP sees a flat constraint at 0 and
    never leaves it (a 5 cm ``length_min`` on a two-link arm went unmet)."""
    return fold_and_span(arm, pairs, A, B, smooth=EPS)[0]


def _feasible_point(p: BoundedProgram, z0: Real) -> tuple[Real, float]:
    """Bounded least squares from z0; returns (z, max relative residual)."""
    lo, hi = p.lo.copy(), p.hi.copy()
    hi[p.flat] = lo[p.flat] + 1e-12  # least_squares needs lo < hi
    z0 = np.clip(z0, lo, hi)
    try:
        # Loose tolerances: this phase only has to land near the solution set (the LM
        # polish reaches 1e-10); a start that is not there in 60 evaluations rarely gets there.
        sol = least_squares(
            p.residual,
            z0,
            jac=p.jacobian,
            bounds=(lo, hi),
            method="trf",
            xtol=1e-10,
            ftol=1e-10,
            gtol=1e-10,
            max_nfev=60,
        )
        z = np.clip(sol.x, p.lo, p.hi)
    except (ValueError, np.linalg.LinAlgError):
        return z0, float("inf")
    return z, float(np.max(np.abs(p.residual(z))))


def _independent_rows(J: Real) -> np.ndarray:
    """Rows of J that are linearly independent (pivoted QR of J^T)."""
    if J.size == 0:
        return np.zeros(0, dtype=int)
    _, R, piv = qr(J.T, pivoting=True, mode="economic")
    d = np.abs(np.diag(R))
    rank = int(np.sum(d > d[0] * 1e-9)) if d.size and d[0] > 0 else 0
    return np.sort(piv[:rank])


def _improve_max_force(p: BoundedProgram, z0: Real, rows: np.ndarray) -> Real:
    r"""SLSQP on the epigraph of the largest force: min t subject to F_j / (m g) <= t.

    The exact largest force, where the smooth maximum (log-sum-exp, :meth:`BoundedProgram.cost`)
    overstates it by up to log(N) / 40 of the weight and blurs which forces tie at the
    optimum; with t a variable every F_j <= t is smooth. (On the n = 5 and 6 payload arms
    both reach the same optima, 3.16 and 8.32 times the weight, in about the same time.)
    """
    nz = z0.size
    force = lambda z: _force_parts(p.rb, *p.v.split(z))  # noqa: E731

    def ineq(w: Real) -> Real:
        F, _, _ = force(w[:nz])
        return np.concatenate([w[nz] - F / p.weight, p.inequalities(w[:nz])])

    def ineq_jac(w: Real) -> Real:
        k, _ = p.v.split(w[:nz])
        F, dFk, dFx = force(w[:nz])
        jz = -np.hstack([(dFk * k)[:, p.v.free], dFx]) / p.weight
        top = np.hstack([jz, np.ones((F.size, 1))])
        extra = _numeric_jacobian(p.inequalities, w[:nz])
        return np.vstack([top, np.hstack([extra, np.zeros((extra.shape[0], 1))])])

    F0, _, _ = force(z0)
    w0 = np.concatenate([z0, [float(np.max(F0)) / p.weight]])
    cons = [
        {
            "type": "eq",
            "fun": lambda w: p.residual(w[:nz])[rows],
            "jac": lambda w: np.hstack([p.jacobian(w[:nz])[rows], np.zeros((rows.size, 1))]),
        },
        {"type": "ineq", "fun": ineq, "jac": ineq_jac},
    ]
    grad = np.zeros(nz + 1)
    grad[-1] = 1.0
    try:
        sol = minimize(
            lambda w: w[-1],
            w0,
            jac=lambda w: grad,
            method="SLSQP",
            bounds=[*zip(p.lo, p.hi, strict=True), (0.0, None)],
            constraints=cons,
            options={"maxiter": 200, "ftol": 1e-10},
        )
    except (ValueError, np.linalg.LinAlgError):
        return z0
    return p.clip(sol.x[:nz])


def _numeric_jacobian(fun: object, z: Real, step: float = 1e-7) -> Real:
    """Forward differences of the few limit inequalities (force_max, length_min)."""
    f0 = fun(z)  # type: ignore[operator]
    out = np.zeros((f0.size, z.size))
    for i in range(z.size if f0.size else 0):
        dz = np.zeros_like(z)
        dz[i] = step * max(1.0, abs(z[i]))
        out[:, i] = (fun(z + dz) - f0) / dz[i]  # type: ignore[operator]
    return out


def _improve(p: BoundedProgram, z0: Real) -> Real:
    """SLSQP from a balancing point to the least objective on the solution set."""
    rows = _independent_rows(p.jacobian(z0))
    if rows.size == 0:
        return z0
    if p.objective == "max_force":
        return _improve_max_force(p, z0, rows)
    cons = [
        {"type": "eq", "fun": lambda z: p.residual(z)[rows], "jac": lambda z: p.jacobian(z)[rows]}
    ]
    if p.bounds.force_max is not None or p.bounds.length_min is not None:
        cons.append({"type": "ineq", "fun": p.inequalities})
    try:
        sol = minimize(
            lambda z: p.cost(z)[0],
            z0,
            jac=lambda z: p.cost(z)[1],
            method="SLSQP",
            bounds=list(zip(p.lo, p.hi, strict=True)),
            constraints=cons,
            options={"maxiter": 200, "ftol": 1e-10},
        )
    except (ValueError, np.linalg.LinAlgError):
        return z0
    return p.clip(sol.x)


def _polish(p: BoundedProgram, z: Real, tol: float) -> tuple[Real, Real, float]:
    """LM at the rates of z to the tolerance: returns (k, x, relative residual)."""
    k, x = p.v.split(z)
    system = p.rb.system(k)
    x, err = levenberg_marquardt(system, x, scale=p.scale, tol=tol, max_iter=50)
    return k, x, err


def starts(
    p: BoundedProgram, x_ref: Real | None, count: int, rng: np.random.Generator
) -> list[Real]:
    """Where the phases start: the fixed-rate solution at the reference rate, then random."""
    out: list[Real] = []
    nf = int(p.v.free.sum())
    mid = 0.5 * (p.lo[:nf] + p.hi[:nf])
    if x_ref is not None:
        out.append(p.clip(np.concatenate([mid, x_ref])))
    while len(out) < count:
        out.append(rng.uniform(p.lo, p.hi))
    return out


def deficient(rb: RatedBalance) -> bool:
    """A structural proof that no rates and attachments balance the arm (generic rates).

    As :meth:`~solvers.planar.balance.BalanceSystem.deficiency`, with each spring's rate
    as one more real unknown reaching every block the spring reaches: two real equations
    per loaded block must be matched to distinct unknowns that reach it.
    """
    u = rb.unit
    touchA = (u.P != 0) | (u.QA != 0)
    touchB = (u.P != 0) | (u.QB != 0)
    touchK = touchA | touchB | (rb.Cs != 0)
    live = np.abs(rb.Cg) > 0
    rows = np.flatnonzero(touchK.any(axis=1) | live)
    if rows.size == 0:
        return False
    if np.any(live & ~touchK.any(axis=1)):
        return True
    reach = np.hstack([touchA, touchA, touchB, touchB, touchK])[rows]
    graph = csr_matrix(np.vstack([reach, reach]).astype(np.int8))
    match = maximum_bipartite_matching(graph, perm_type="column")
    return bool(np.any(match < 0))


def solve_bounded(
    arm: Arm,
    pairs: Pairs,
    bounds: Box,
    *,
    objective: str,
    x_ref: Real | None = None,
    count: int = 4,
    tol: float = 1e-10,
    seed: int = 0,
) -> Bounded:
    """The least-objective balancing design inside ``bounds``, from ``count`` starts.

    Parameters
    ----------
    arm, pairs : the arm and the arrangement.
    bounds : Box
        Boxes of the unknowns (:func:`solvers.planar.limits.box`).
    objective : {"max_force", "energy", "springs"}
        What to minimize ("springs" is the search's: the largest force here).
    x_ref : ndarray, optional
        A fixed-rate solution to start from (clipped into the boxes).
    count : int
        Number of starts.
    tol : float
        Largest residual of (15) and (17) accepted, relative to the largest gravity torque.
    seed : int
        Seed of the random starts.

    Returns
    -------
    Bounded
        ``ok`` when a design inside every limit balances to ``tol``; else the start that
        came closest (least residual).
    """
    rb = RatedBalance.build(arm, pairs)
    weight = arm.g * float(np.sum(arm.m[2:]))
    p = BoundedProgram(
        rb, bounds, "energy" if objective == "energy" else "max_force", arm.gravity_scale(), weight
    )
    rng = np.random.default_rng(seed)
    # One BLAS thread: SLSQP's subproblems are a few dozen unknowns, and on a loaded machine
    # BLAS threads waiting for each other made them 5 to 10 times slower (n = 6 search:
    # 90 s against 18 s at a load of 6 on 2 cores).
    with threadpool_limits(limits=1, user_api="blas"):
        return _best_of(p, arm, pairs, bounds, starts(p, x_ref, count, rng), tol)


def _best_of(
    p: BoundedProgram, arm: Arm, pairs: Pairs, bounds: Box, zs: list[Real], tol: float
) -> Bounded:
    """The best design of the phases run from each start of ``zs``."""
    best: Bounded | None = None
    for z0 in zs:
        z, err = _feasible_point(p, z0)
        if err > 1e-4:
            cand = _candidate(p, z, err, ok=False)
        else:
            z = _improve(p, z)
            k, x, err = _polish(p, z, tol)
            A, B = unpack(x)
            inside = err <= tol and not exceeded(arm, pairs, k, A, B, bounds)
            if not inside:
                k, x, err = _polish(p, _feasible_point(p, z)[0], tol)
                A, B = unpack(x)
                inside = err <= tol and not exceeded(arm, pairs, k, A, B, bounds)
            cand = _candidate(p, p.v.join(k, x), err, ok=inside)
        if best is None or _better(cand, best):
            best = cand
    assert best is not None
    return best


def _candidate(p: BoundedProgram, z: Real, err: float, *, ok: bool) -> Bounded:
    k, x = p.v.split(z)
    A, B = unpack(x)
    return Bounded(ok, k, A, B, err, p.cost(p.v.join(k, x))[0])


def _better(a: Bounded, b: Bounded) -> bool:
    if a.ok != b.ok:
        return a.ok
    if a.ok:
        return a.objective < b.objective
    return a.residual < b.residual


__all__ = ["Bounded", "RatedBalance", "pack", "solve_bounded"]
