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

from dataclasses import dataclass, field
from itertools import combinations

import numpy as np

from schemas.planar import (
    PlanarArmProblem,
    PlanarArmResult,
    PlanarCountTried,
    PlanarFailure,
    PlanarSearch,
)
from solvers.planar.admissible import decode, minimum_springs
from solvers.planar.arm import Arm, Pairs
from solvers.planar.arrangement import solve_arrangement
from solvers.planar.balance import BalanceSystem
from solvers.planar.topology import ranked
from solvers.progress import ProgressCallback, no_progress

MAX_CANDIDATES = 20_000
"""Most arrangements solved in one search (n = 6 up to N* needs 4,096)."""


def candidates(n: int, count: int) -> list[Pairs]:
    """Every arrangement of ``count`` springs, one at most per pair, with C1 and C2."""
    forced = [(1, n)] + ([(2, n)] if n > 2 else [])  # Lin 2012, C1 and C2
    free = [(u, v) for u in range(1, n + 1) for v in range(u + 1, n + 1) if (u, v) not in forced]
    if count < len(forced):
        return []
    return [tuple(sorted(forced + list(c))) for c in combinations(free, count - len(forced))]


def _rank_key(r: PlanarArmResult) -> tuple[int, int, float]:
    return (len(r.springs), r.robustness or 0, r.pretensile_energy or 0.0)


def _objective_key(r: PlanarArmResult) -> tuple[float, int, int]:
    """Bounded search with ``max_force`` or ``energy``: the objective first, then as
    :func:`_rank_key` (fewer springs, then the robustness index R, eq. 33)."""
    return (r.objective if r.objective is not None else np.inf, len(r.springs), r.robustness or 0)


AUGMENT_PARENTS = 2
"""Verified designs (least peak force first) that :func:`augmented` adds a spring to."""


def augmented(designs: list[PlanarArmResult], n: int, count: int) -> list[Pairs]:
    """Every arrangement of one more spring than one of the ``AUGMENT_PARENTS`` verified
    ``count``-spring designs of least peak force.

    Why: the fewest springs can force a large peak force. With the n = 6 payload arm's
    six springs, block (2, 3) of eq. (17) gets k r_2 r_3 from each ground spring past
    link 3 and only 1S3's end in link 3's tail cancels it, so 1S3 pulls 11.7 times the
    weight; a 2S3 spring with both ends behind J23 adds -k a b there and brings the peak
    to 8.3 times. One spring more than a design that balances still balances, and an
    arrangement that contains a verified one is rarely deficient.
    """
    pairs = [(u, v) for u in range(1, n + 1) for v in range(u + 1, n + 1)]
    out: set[Pairs] = set()
    parents = sorted((d for d in designs if len(d.springs) == count), key=_objective_key)
    for d in parents[:AUGMENT_PARENTS]:
        have = tuple(tuple(s.between) for s in d.springs)
        for extra in pairs:
            if extra not in have:
                out.add(tuple(sorted((*have, extra))))  # type: ignore[arg-type]
    return sorted(out)


@dataclass
class _Findings:
    """What the search has solved so far: the verified designs and the paper's failures."""

    arm: Arm
    problem: PlanarArmProblem
    paper: set[Pairs]
    progress: ProgressCallback
    total: int
    done: int = 0
    counts: list[PlanarCountTried] = field(default_factory=list)
    verified: list[PlanarArmResult] = field(default_factory=list)
    failing: list[PlanarFailure] = field(default_factory=list)

    def rates(self, count: int) -> np.ndarray:
        """The search's one rate for every spring, or NaN (chosen) when the request gives none."""
        rate = self.problem.rate
        return np.full(count, np.nan if rate is None else rate)

    def solve(self, pairs: Pairs, *, quick: bool) -> bool:
        """Solve and verify one arrangement; keep it if verified, or if the paper's, why not."""
        k = self.rates(len(pairs))
        result, _ = solve_arrangement(self.arm, self.problem, pairs, k, quick=quick)
        if result.feasible:
            self.verified.append(result)
        elif pairs in self.paper:
            self.failing.append(
                PlanarFailure(
                    springs=[list(p) for p in pairs], reason=result.reason or "not balanced"
                )
            )
        return result.feasible

    def solve_count(self, count: int, pool: list[Pairs]) -> int:
        """Solve every arrangement of ``pool`` (``count`` springs); returns how many verify.

        Arrangements outside the paper's list that fail the structural test (a count
        of unknowns reaching each block, blind to dependent equations) get the quick
        solve, 2 starts to a round instead of 8.
        """
        here = 0
        for pairs in pool:
            k = self.rates(len(pairs))
            if self.problem.bounded:
                # Bounded: every arrangement gets the quick solve, which first screens it
                # structurally with the rates as unknowns too (solvers.planar.bounded).
                quick = True
            else:
                quick = pairs not in self.paper and (
                    BalanceSystem.build(self.arm, pairs, k).deficiency() is not None
                )
            here += self.solve(pairs, quick=quick)
            self.done += 1
            if self.done % 16 == 0:
                self.progress(
                    min(0.99, self.done / self.total), f"solving {count}-spring arrangements"
                )
        self.counts.append(PlanarCountTried(springs=count, candidates=len(pool), verified=here))
        return here


def _by_count(f: _Findings, n: int, plan: list[int], Nstar: int) -> tuple[int | None, bool]:
    """Solve count by count; returns the fewest springs verified and whether N* was tried."""
    found: int | None = None
    seen_paper = False
    for count in plan:
        if found is not None and count > Nstar:
            break
        if found is not None and count < Nstar:
            continue  # a smaller count already balances the arm; only N* is still of interest
        pool = candidates(n, count)
        if found is not None:
            pool = [p for p in pool if p in f.paper]
        if f.done + len(pool) > MAX_CANDIDATES:
            break
        here = f.solve_count(count, pool)
        seen_paper |= count == Nstar
        if here and found is None:
            found = count
            if f.problem.bounded:
                # Bounded: the fewest springs found is the answer; the paper's matrices are
                # not re-solved (their failures are the fixed-rate search's report). The
                # least peak force may need one spring more (:func:`augmented`).
                if f.problem.limits_or_default.objective == "max_force" and count < plan[-1]:
                    f.solve_count(count + 1, augmented(f.verified, n, count))
                break
    return found, seen_paper


def _paper_admissible(f: _Findings, Nstar: int) -> None:
    """Solve the paper's matrices (N* springs, C1-C5) when the count search stopped short."""
    for pairs in sorted(f.paper):
        f.solve(pairs, quick=False)
    f.counts.append(
        PlanarCountTried(
            springs=Nstar,
            candidates=len(f.paper),
            verified=sum(len(r.springs) == Nstar for r in f.verified),
        )
    )


def search(
    arm: Arm, problem: PlanarArmProblem, *, progress: ProgressCallback = no_progress
) -> PlanarArmResult:
    """Run the verified search; the result's ``search`` block holds the findings.

    Counts from the smallest C1 and C2 allow up to ``max_springs`` (default N* + 1,
    eq. 19): every arrangement of a count is solved and verified, until a count yields
    a verified design; then the paper-admissible matrices are solved too. Bounded (rates
    chosen): the search stops at the fewest springs; with the ``max_force`` objective it
    also tries one spring more on the best designs (:func:`augmented`), and ranks by the
    objective (``springs``: by the count, then the largest force).
    """
    n = arm.n
    Nstar = minimum_springs(n)  # eq. (19)
    npairs = n * (n - 1) // 2
    top = min(problem.max_springs or Nstar + 1, npairs)
    paper = {decode(n, int(m)) for m in ranked(n)[0]}
    lowest = 1 if n == 2 else 2  # Lin 2012, C1 and C2: springs 1Sn and 2Sn
    plan = list(range(lowest, top + 1))
    total = sum(len(candidates(n, c)) for c in plan if c <= Nstar) or 1
    f = _Findings(arm, problem, paper, progress, total)
    found, seen_paper = _by_count(f, n, plan, Nstar)
    if not seen_paper and found is not None and found < Nstar and not problem.bounded:
        _paper_admissible(f, Nstar)
    progress(1.0, "done")
    if not problem.bounded:
        f.verified.sort(key=_rank_key)
    elif problem.limits_or_default.objective == "springs":
        f.verified.sort(key=lambda r: (len(r.springs), *_objective_key(r)))
    else:
        f.verified.sort(key=_objective_key)
    block = PlanarSearch(
        minimum_springs_found=found,
        paper_minimum=Nstar,
        counts=f.counts,
        designs=f.verified[: problem.max_designs],
        paper_admissible=len(paper),
        paper_admissible_failing=f.failing,
    )
    if not f.verified:
        return PlanarArmResult(
            feasible=False,
            code="no_design",
            reason=f"no_design: no arrangement of {lowest} to {top} springs balances this arm",
            search=block,
        )
    return f.verified[0].model_copy(update={"search": block})
