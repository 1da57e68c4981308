r"""The verified search: which spring arrangements actually balance this arm, with how few.

N* (eq. 19) and C1-C5 count unknowns against equations; the equations can be
dependent, so the count proves neither that each admissible matrix can be solved nor
that fewer springs cannot work. Here every arrangement with C1 and C2 (the only
conditions that do not come from counting) is solved for this arm and verified by the
independent energy check, count by count from the smallest C1 and C2 allow, until a
count yields a verified design; the paper-admissible matrices (N* springs, C1-C5) are
always solved too, so that those failing for this arm are reported with the reason.
"""

from __future__ import annotations

from itertools import combinations

import numpy as np

from schemas.planar import (
    PlanarArmProblem,
    PlanarArmResult,
    PlanarCountTried,
    PlanarFailure,
    PlanarSearch,
)
from solvers.planar.arm import Arm, Pairs
from solvers.planar.design import BalanceSystem
from solvers.planar.solve import design
from solvers.planar.topology import decode, minimum_springs, ranked
from solvers.progress import Progress, no_progress

MAX_CANDIDATES = 20_000
"""Most arrangements solved in one search (n = 6 up to N* needs 4,096)."""


def candidates(n: int, count: int) -> list[Pairs]:
    """Every arrangement of ``count`` springs, one at most per pair, with C1 and C2."""
    forced = [(1, n)] + ([(2, n)] if n > 2 else [])
    free = [(u, v) for u in range(1, n + 1) for v in range(u + 1, n + 1) if (u, v) not in forced]
    if count < len(forced):
        return []
    return [tuple(sorted(forced + list(c))) for c in combinations(free, count - len(forced))]


def _rank_key(r: PlanarArmResult) -> tuple[int, int, float]:
    return (len(r.springs), r.robustness or 0, r.pretensile_energy or 0.0)


def search(
    arm: Arm, problem: PlanarArmProblem, *, progress: Progress = no_progress
) -> PlanarArmResult:
    """Run the verified search; the result's ``search`` block holds the findings."""
    assert problem.rate is not None
    n = arm.n
    Nstar = minimum_springs(n)
    npairs = n * (n - 1) // 2
    top = min(problem.max_springs or Nstar + 1, npairs)
    paper = {decode(n, int(m)) for m in ranked(n)[0]}
    lowest = 1 if n == 2 else 2
    plan = list(range(lowest, top + 1))
    total = sum(len(candidates(n, c)) for c in plan if c <= Nstar) or 1
    done = 0
    counts: list[PlanarCountTried] = []
    verified: list[PlanarArmResult] = []
    failing: list[PlanarFailure] = []
    found: int | None = None
    seen_paper = False
    for count in plan:
        if found is not None and count > Nstar:
            break
        if found is not None and count < Nstar:
            continue  # a smaller count already balances the arm; only N* is still of interest
        pool = candidates(n, count)
        if found is not None:
            pool = [p for p in pool if p in paper]
        if done + len(pool) > MAX_CANDIDATES:
            break
        here = 0
        for pairs in pool:
            k = np.full(len(pairs), problem.rate)
            is_paper = pairs in paper
            quick = not is_paper and BalanceSystem.build(arm, pairs, k).deficiency() is not None
            result, _ = design(arm, problem, pairs, k, quick=quick)
            if result.feasible:
                here += 1
                verified.append(result)
            elif is_paper:
                failing.append(PlanarFailure(springs=[list(p) for p in pairs],
                                             reason=result.reason or "not balanced"))
            done += 1
            if done % 16 == 0:
                progress(min(0.99, done / total), f"solving {count}-spring arrangements")
        seen_paper |= count == Nstar
        counts.append(PlanarCountTried(springs=count, candidates=len(pool), verified=here))
        if here and found is None:
            found = count
    if not seen_paper and found is not None and found < Nstar:
        for pairs in sorted(paper):
            k = np.full(len(pairs), problem.rate)
            result, _ = design(arm, problem, pairs, k)
            if result.feasible:
                verified.append(result)
            else:
                failing.append(PlanarFailure(springs=[list(p) for p in pairs],
                                             reason=result.reason or "not balanced"))
        counts.append(PlanarCountTried(springs=Nstar, candidates=len(paper),
                                       verified=sum(len(r.springs) == Nstar for r in verified)))
    progress(1.0, "done")
    verified.sort(key=_rank_key)
    best = verified[0] if verified else None
    block = PlanarSearch(
        minimum_springs_found=found,
        paper_minimum=Nstar,
        counts=counts,
        designs=verified[: problem.max_designs],
        paper_admissible=len(paper),
        paper_admissible_failing=failing,
    )
    if best is None:
        return PlanarArmResult(
            feasible=False,
            reason=f"no_design: no arrangement of {lowest} to {top} springs balances this arm",
            search=block,
        )
    return best.model_copy(update={"search": block})
