r"""Ranking: every candidate by its grid score, each rejected one with its reason."""

from __future__ import annotations

import numpy as np

from schemas.pulley_design import Candidate, PulleyDesignResult
from solvers.pulley.evaluate import CODES, REASONS
from solvers.pulley.grid import Grid
from solvers.pulley.scoring import Scored
from solvers.pulley.search import Search
from solvers.pulley.synthesis import REASONS as PULLEY_REASONS

ALL_REASONS = {**PULLEY_REASONS, **REASONS}

UNITS = {"widest_range": "deg", "smallest_radius": "m", "least_energy": "J", "most_robust": "N m"}


NOTES = (
    "the energy used over a range is the work of the torque, whatever the design; "
    "'least_energy' minimizes the peak energy stored in the springs",
    "candidates are ranked on the search grid; the winner is refined and designed exactly",
)


def ranked(search: Search, grid: Grid) -> PulleyDesignResult:
    """Ranking: every candidate by its grid score; rejected ones keep their reason.

    The result is not yet feasible: the exact design (or the approximation) completes it.
    """
    entries = [(np.inf, _screened_out(search, grid, i)) for i in np.nonzero(grid.code >= 0)[0]]
    if grid.scored is not None:
        entries += [_graded(search, grid.scored, j, grid.alive[j]) for j in range(len(grid.alive))]
    # Equal scores: fewer springs first (2 x half the rate is 1 x the rate), then by part.
    entries.sort(key=lambda e: (e[0], e[1].springs_in_parallel, e[1].part_number))
    objective = search.objective
    return PulleyDesignResult(
        feasible=False,
        objective=objective,
        objective_unit=UNITS[objective],
        candidates=[e[1] for e in entries],
        notes=list(NOTES),
    )


def _screened_out(search: Search, grid: Grid, i: np.intp) -> Candidate:
    """Candidate ``i``, rejected in closed form."""
    s = search.springs[search.cands.index[i]]
    code = CODES[grid.code[i]]
    return Candidate(
        part_number=s.part_number,
        springs_in_parallel=int(search.cands.n[i]),
        example=s.example,
        feasible=False,
        condition=code,
        reason=ALL_REASONS[code] + " (for every boundary state; closed form)",
    )


def _graded(search: Search, scored: Scored, j: int, i: np.intp) -> tuple[float, Candidate]:
    """Survivor ``i`` (row ``j`` of ``scored``) with its score and what its best row reaches."""
    s = search.springs[search.cands.index[i]]
    ok = bool(np.isfinite(scored.score[j]))
    tols = search.tols
    return (
        float(scored.score[j]),
        Candidate(
            part_number=s.part_number,
            springs_in_parallel=int(search.cands.n[i]),
            example=s.example,
            feasible=ok,
            condition=None if ok else CODES[scored.fail[j]],
            reason=None if ok else _reason(int(scored.fail[j]), float(scored.fail_theta[j])),
            objective_value=objective_value(search.objective, float(scored.score[j]))
            if ok
            else None,
            range_deg=None
            if not ok
            else [float(np.rad2deg(scored.lo[j])), float(np.rad2deg(scored.hi[j]))],
            anchor_distance=float(scored.rows.rho[j]) if ok else None,
            largest_radius=float(scored.largest_radius[j]) if ok else None,
            peak_energy=float(scored.peak_energy[j]) if ok else None,
            worst_residual=float(scored.worst_residual[j])
            if ok and tols[0] + tols[1] > 0
            else None,
        ),
    )


def _reason(code: int, theta: float) -> str:
    name = CODES[code] if code >= 0 else "none"
    return f"{ALL_REASONS[name]} (at theta = {np.rad2deg(theta):.4g} deg)"


def objective_value(objective: str, score: float) -> float:
    """The objective as reported from a score: the widest range in degrees (its score is
    minus the width in radians), else the score itself."""
    return float(np.rad2deg(-score)) if objective == "widest_range" else score
