"""One arrangement of springs on one arm: solve its attachments or check given ones."""

from __future__ import annotations

import numpy as np

from schemas.planar import PlanarArmProblem, PlanarArmResult
from solvers.planar.arm import Arm, Pairs
from solvers.planar.attachments import Attachments, solve_attachments
from solvers.planar.report import infeasible, report
from solvers.planar.stiffness import Real


def solve_arrangement(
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


def check_given(arm: Arm, problem: PlanarArmProblem) -> PlanarArmResult:
    """Check springs whose attachments the request gives (no synthesis)."""
    assert problem.springs is not None
    pairs = tuple((s.between[0], s.between[1]) for s in problem.springs)
    k = np.array([s.rate for s in problem.springs])
    polar = [(s.a, s.alpha_deg, s.b, s.beta_deg) for s in problem.springs]
    A = np.array([(a or 0.0) * np.exp(1j * np.deg2rad(al or 0.0)) for a, al, _, _ in polar])
    B = np.array([(b or 0.0) * np.exp(1j * np.deg2rad(be or 0.0)) for _, _, b, be in polar])
    return report(arm, problem, pairs, k, A, B)
