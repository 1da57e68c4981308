"""Planar serial arms balanced by zero-free-length springs (Lin, Shieh and Chen 2012).

``planar_topology``: N* (eq. 19) and the admissible configuration matrices (C1-C5),
ranked by the robustness index R (eq. 33). ``planar_arm``: the attachments that zero
every off-diagonal block of the stiffness block matrix (eqs. 15, 17), or, without
``springs``, the verified search over arrangements. Every design is checked by a
point-position energy over random postures (:mod:`solvers.planar.check`).
"""

from __future__ import annotations

from schemas.planar import (
    PlanarArmProblem,
    PlanarArmResult,
    PlanarTopologyProblem,
    PlanarTopologyResult,
)
from solvers.planar.arm import Arm
from solvers.planar.search import search
from solvers.planar.solve import analyse, solve_arm, solve_topology
from solvers.progress import Progress, no_progress
from solvers.registry import Solver

VERSION = "1.0.0"


def solve_planar_arm(
    problem: PlanarArmProblem, *, progress: Progress = no_progress
) -> PlanarArmResult:
    r"""Attachment points zeroing every off-diagonal stiffness block, or the verified search.

    Solves eqs. (15) and (17) of [1]_ for :math:`(a_j, \alpha_j, b_j, \beta_j)` with the
    rates given; where the solutions form a family, returns the least total pretensile
    energy (eq. 31) within ``attachment_limit``. With attachments given, only checks
    them. Without ``springs`` or ``configuration``, runs the verified search
    (:mod:`solvers.planar.search`). Reproduces Table III of [1]_ from its Table II
    (tests/solvers/planar/test_design.py).

    .. math:: \mathbf{K}_{uv} = \sum_{j=1}^{N} {}^j\mathbf{K}_{uv} + {}^g\mathbf{K}_{uv}
        = \mathbf{0}, \quad u < v

    Parameters
    ----------
    problem : PlanarArmProblem
        Links 2..n (length [m], mass [kg], com [m]); springs (``between``, ``rate`` [N/m]).
    progress : callable, optional
        ``progress(fraction, stage)``, called during the search.

    Returns
    -------
    PlanarArmResult
        ``springs``, ``energy`` = tr(K)/4 (eq. 13), ``stiffness_diagonal``, pretensile
        energies, ``feasible``, ``reason``, ``verification``; ``search`` for the search.

    References
    ----------
    .. [1] P.-Y. Lin, W.-B. Shieh, D.-Z. Chen, "Design of Statically Balanced Planar
       Articulated Manipulators With Spring Suspension", IEEE T-RO 28(1), 2012.
    """
    arm = Arm.from_problem(problem)
    if problem.springs is not None and problem.springs[0].attached:
        return analyse(arm, problem)
    if problem.springs is None and problem.configuration is None:
        return search(arm, problem, progress=progress)
    return solve_arm(arm, problem)


def solve_planar_topology(
    problem: PlanarTopologyProblem, *, progress: Progress = no_progress
) -> PlanarTopologyResult:
    r"""N* and a page of the configuration matrices satisfying C1-C5, ranked by R.

    .. math:: N^* = \lceil n(n-1)/4 \rceil, \qquad R(\Lambda) = \sum_j (v^*_j - u^*_j + 1)

    Parameters
    ----------
    problem : PlanarTopologyProblem
        ``links`` = n (ground included), ``offset`` and ``limit`` of the page.
    progress : callable, optional
        ``progress(fraction, stage)``.

    Returns
    -------
    PlanarTopologyResult
        ``minimum_springs``, ``total``, ``configurations`` ranked best (lowest R) first.
    """
    return solve_topology(problem, progress=progress)


def _arm_sizes(problem: PlanarArmProblem) -> dict[str, tuple[str, int]]:
    return {"links": ("links", len(problem.links) + 1), "samples": ("samples", problem.samples)}


def _topology_sizes(problem: PlanarTopologyProblem) -> dict[str, tuple[str, int]]:
    return {"links": ("links", problem.links), "enumeration": ("limit", problem.limit)}


SOLVERS = [
    Solver(
        type="planar_topology",
        problem=PlanarTopologyProblem,
        result=PlanarTopologyResult,
        solve=solve_planar_topology,
        version=VERSION,
        summary="Lin 2012: minimum spring count N* and admissible configurations ranked by R.",
        sizes=_topology_sizes,
    ),
    Solver(
        type="planar_arm",
        problem=PlanarArmProblem,
        result=PlanarArmResult,
        solve=solve_planar_arm,
        version=VERSION,
        summary="Lin 2012: spring attachments balancing a planar arm, or the verified search "
        "for the fewest springs that do.",
        sizes=_arm_sizes,
    ),
]

__all__ = ["SOLVERS", "solve_planar_arm", "solve_planar_topology"]
