"""The result of one arrangement with its attachments: stiffness blocks, energies, the check.

:func:`report` builds the :class:`~schemas.planar.PlanarArmResult` of attachments
(A, B) (eqs. 11-13, 31 and the independent check of :mod:`solvers.planar.check`);
:func:`infeasible` the result when there are none.
"""

from __future__ import annotations

import numpy as np

from schemas.planar import PlanarArmProblem, PlanarArmResult, PlanarSpring
from solvers.planar.arm import Arm, Pairs, matrix, robustness
from solvers.planar.attachments import REASONS, Attachments
from solvers.planar.check import Springs, verify
from solvers.planar.limits import length_range
from solvers.planar.stiffness import (
    Complex,
    Real,
    block_matrix,
    constant_energy,
    off_diagonal_max,
    pretensile_energy,
)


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
    K = block_matrix(arm, pairs, k, A, B)  # eq. (11)
    ped = pretensile_energy(arm, pairs, k, A, B)  # eq. (31)
    springs = Springs(pairs, k, np.abs(A), np.angle(A), np.abs(B), np.angle(B))
    check = verify(
        arm, springs, samples=problem.samples, seed=problem.seed, tolerance=problem.tolerance
    )
    ver = check.verification.model_copy(update={"samples": problem.samples})
    # The workspace extremes are exact (every joint turns fully), so between the samples
    # no spring is shorter or longer than reported.
    lmin, lmax = length_range(arm, pairs, A, B)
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
                length_min=float(min(lmin[j], check.length_min[j])),
                length_max=float(max(lmax[j], check.length_max[j])),
                force_max=float(k[j] * max(lmax[j], check.length_max[j])),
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
        code=None if ver.passed else "not_balanced",
        reason=reason,
        verification=ver,
        springs=out,
        configuration=matrix(arm.n, pairs),
        robustness=robustness(pairs),  # eq. (33)
        energy=constant_energy(K),  # eq. (13)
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
        code=why.code,
        reason=why.message,
        configuration=matrix(arm.n, pairs),
        robustness=robustness(pairs),
    )


def no_spring_needed(arm: Arm, problem: PlanarArmProblem) -> PlanarArmResult:
    """The result for an arm gravity exerts no torque on: balanced with no spring, checked."""
    # The check is run on a spring of zero rate at J12 (it measures spring lengths, so it
    # needs one): its energy is zero, what is checked is gravity alone.
    none = Springs(((1, 2),), np.zeros(1), np.zeros(1), np.zeros(1), np.zeros(1), np.zeros(1))
    check = verify(
        arm, none, samples=problem.samples, seed=problem.seed, tolerance=problem.tolerance
    )
    return PlanarArmResult(
        feasible=check.verification.passed,
        code="no_spring_needed",
        reason=f"no_spring_needed: {REASONS['no_spring_needed']}",
        verification=check.verification,
        configuration=matrix(arm.n, ()),
        robustness=0,
        energy=float(check.energy_mean),
        energy_sampled_mean=check.energy_mean,
        pretensile_energy=0.0,
        free_parameters=0,
    )
