"""One arrangement of springs on one arm: solve or check it, verify it, report it."""

from __future__ import annotations

import numpy as np

from schemas.planar import (
    PlanarArmProblem,
    PlanarArmResult,
    PlanarConfiguration,
    PlanarSpring,
    PlanarTopologyProblem,
    PlanarTopologyResult,
)
from solvers.planar.arm import Arm, Pairs, matrix, robustness
from solvers.planar.check import Springs, verify
from solvers.planar.design import REASONS, Attachments, solve_attachments
from solvers.planar.stiffness import (
    Complex,
    Real,
    block_matrix,
    constant_energy,
    off_diagonal_max,
    pretensile_energy,
)
from solvers.planar.topology import conditions, decode, minimum_springs, ranked
from solvers.progress import Progress, no_progress
from solvers.verify import residual_verification

LISTED_UP_TO = 9
"""Largest n whose admissible matrices are listed (n = 10 has of the order of 1e9)."""


def _deg(z: complex) -> float:
    if abs(z) < 1e-12:
        return 0.0
    d = float(np.degrees(np.angle(z))) % 360.0
    return 0.0 if d > 360.0 - 1e-9 else d


def report(
    arm: Arm,
    problem: PlanarArmProblem,
    pairs: Pairs,
    k: Real,
    A: Complex,
    B: Complex,
    *,
    free: int | None = None,
) -> PlanarArmResult:
    """The result for attachments (A, B): stiffness blocks, energies, independent check."""
    K = block_matrix(arm, pairs, k, A, B)
    ped = pretensile_energy(arm, pairs, k, A, B)
    springs = Springs(pairs, k, np.abs(A), np.angle(A), np.abs(B), np.angle(B))
    check = verify(arm, springs, samples=problem.samples, seed=problem.seed,
                   tolerance=problem.tolerance)
    ver = check.verification.model_copy(update={"samples": problem.samples})
    out = []
    for j, (u, v) in enumerate(pairs):
        on_u = arm.r[u] + A[j] if u > 1 else A[j]
        span = float(np.sum(arm.r[u + 1 : v]))
        out.append(
            PlanarSpring(
                between=[u, v],
                rate=float(k[j]),
                a=float(abs(A[j])),
                alpha_deg=_deg(A[j]),
                b=float(abs(B[j])),
                beta_deg=_deg(B[j]),
                point_on_u=[float(on_u.real), float(on_u.imag)],
                point_on_v=[float(B[j].real), float(B[j].imag)],
                pretensile_energy=float(ped[j]),
                length_stretched=float(abs(A[j]) + abs(B[j]) + span),
                length_min=float(check.length_min[j]),
                length_max=float(check.length_max[j]),
                force_max=float(check.force_max[j]),
            )
        )
    reason = None
    if not ver.passed:
        reason = (
            f"not_balanced: the independent check leaves {ver.max_residual_abs:.4g} N m of joint "
            f"torque ({ver.max_residual:.3g} of {ver.scale:.4g} N m) and an energy spread of "
            f"{ver.energy_spread:.4g} J over {problem.samples} postures"
        )
    return PlanarArmResult(
        feasible=ver.passed,
        reason=reason,
        verification=ver,
        springs=out,
        configuration=matrix(arm.n, pairs),
        robustness=robustness(pairs),
        energy=constant_energy(K),
        energy_sampled_mean=check.energy_mean,
        stiffness_diagonal=[float(x) for x in np.diag(K)],
        off_diagonal_max=off_diagonal_max(K),
        pretensile_energy=float(ped.sum()),
        free_parameters=free,
    )


def infeasible(arm: Arm, pairs: Pairs, why: Attachments) -> PlanarArmResult:
    """The result when no attachments balance the arm (no design, so no verification)."""
    return PlanarArmResult(
        feasible=False,
        reason=why.message,
        configuration=matrix(arm.n, pairs),
        robustness=robustness(pairs),
    )


def design(
    arm: Arm, problem: PlanarArmProblem, pairs: Pairs, k: Real, *, quick: bool = False
) -> tuple[PlanarArmResult, Attachments]:
    """Solve eqs. (15), (17) for ``pairs`` of rates ``k`` and verify the design."""
    att = solve_attachments(
        arm, pairs, k, limit=problem.attachment_limit, seed=problem.seed,
        starts=2 if quick else 8, screen=False,
    )
    if att.code != "solved":
        return infeasible(arm, pairs, att), att
    return report(arm, problem, pairs, k, att.A, att.B, free=att.free_parameters), att


def analyse(arm: Arm, problem: PlanarArmProblem) -> PlanarArmResult:
    """Check springs whose attachments the request gives (no synthesis)."""
    assert problem.springs is not None
    pairs = tuple((s.between[0], s.between[1]) for s in problem.springs)
    k = np.array([s.rate for s in problem.springs])
    polar = [(s.a, s.alpha_deg, s.b, s.beta_deg) for s in problem.springs]
    A = np.array([(a or 0.0) * np.exp(1j * np.deg2rad(al or 0.0)) for a, al, _, _ in polar])
    B = np.array([(b or 0.0) * np.exp(1j * np.deg2rad(be or 0.0)) for _, _, b, be in polar])
    return report(arm, problem, pairs, k, A, B)


def solve_arm(arm: Arm, problem: PlanarArmProblem) -> PlanarArmResult:
    """Solve the attachments of the springs or configuration the request gives."""
    if problem.springs is not None:
        pairs = tuple((s.between[0], s.between[1]) for s in problem.springs)
        k = np.array([s.rate for s in problem.springs])
    else:
        assert problem.configuration is not None and problem.rate is not None
        pairs = tuple(
            (i + 1, j + 1)
            for i, row in enumerate(problem.configuration)
            for j, x in enumerate(row)
            if x
        )
        k = np.full(len(pairs), problem.rate)
    result, att = design(arm, problem, pairs, k)
    if att.code != "solved":
        # Say which counting condition the arrangement breaks, if any: a hint, not a proof.
        broken = conditions(arm.n, pairs, count=len(pairs))
        if broken:
            result = result.model_copy(
                update={"reason": f"{result.reason} (the arrangement violates {', '.join(broken)})"}
            )
    return result


def solve_topology(
    problem: PlanarTopologyProblem, *, progress: Progress = no_progress
) -> PlanarTopologyResult:
    """N* and a page of the admissible matrices ranked by R (Lin 2012, Sec. III-V)."""
    n = problem.links
    N = minimum_springs(n)
    if n > LISTED_UP_TO:
        return PlanarTopologyResult(
            feasible=False,
            reason=f"too_many: n = {n} has of the order of 1e9 admissible matrices; they are "
            f"listed up to n = {LISTED_UP_TO}. N* = {N}.",
            minimum_springs=N,
            total=None,
            count=0,
        )
    progress(0.0, "enumerating")
    masks, R = ranked(n)
    progress(0.9, "paging")
    lo = min(problem.offset, masks.size)
    hi = min(lo + problem.limit, masks.size)
    page = [
        PlanarConfiguration(
            rank=i, springs=[list(p) for p in decode(n, int(masks[i]))], robustness=int(R[i])
        )
        for i in range(lo, hi)
    ]
    # Independent recount of C1-C5 on every listed matrix, by direct counting.
    bad = np.array([len(conditions(n, decode(n, int(masks[i])))) for i in range(lo, hi)])
    ver = residual_verification(
        bad if bad.size else np.zeros(1),
        scale=1.0,
        relative_to="one violated condition",
        unit="conditions",
        method="direct recount of C1-C5 (eqs. 20, 30) on every matrix of the page",
        tolerance=0.0,
    ).model_copy(update={"samples": int(bad.size)})
    values, counts = np.unique(R, return_counts=True)
    progress(1.0, "done")
    return PlanarTopologyResult(
        feasible=True,
        verification=ver,
        minimum_springs=N,
        total=int(masks.size),
        offset=lo,
        count=len(page),
        next_offset=hi if hi < masks.size else None,
        robustness_counts={int(v): int(c) for v, c in zip(values, counts, strict=True)},
        configurations=page,
        remark=_remark(n, N),
    )


def _remark(n: int, N: int) -> str | None:
    """Where eq. (19) overcounts: n - 1 springs balanced every arm the verified search tried."""
    if n - 1 >= N:
        return None
    fewest = ", ".join([f"1S1{v}" for v in range(3, n + 1)] + [f"2S2{n}"])
    return (
        f"N* = {N} counts {n * (n - 1)} equations as independent; many are not (blocks K_uv "
        f"of links u that no spring starts from repeat, scaled by r_u). The verified search "
        f"(planar_arm with one rate and no springs) finds {n - 1} springs ({fewest}) balancing "
        f"every arm tried, and some matrices listed here fail for every arm."
    )


__all__ = ["REASONS", "analyse", "design", "report", "solve_arm", "solve_topology"]
