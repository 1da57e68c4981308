"""Planar arms (Lin 2012): enumeration, one verified arm solve, the verified search.

- Enumeration of the admissible matrices (C1-C5, N* springs) for n = 6..9, row by row with
  the conditions applied as the matrix is built, against the naive filter over every
  N*-subset for n = 6 and 7 in the same run (goal: n = 8 < 0.5 s, n = 9 < 1 min).
- One arm solve with its independent verification (2,000 postures): the paper's 3-DOF
  arm (n = 4, goal < 20 ms) and a 5-DOF arm (n = 6).
- The verified search for n = 5 and n = 6 (goals < 5 s and < 60 s).
- The bounded search (rates chosen, attachments in the default regions, issue 13) for
  n = 5 and n = 6 (goal n = 6 < 60 s), against the unbounded one-rate search in the same run.

Run: ``python -m tests.benchmarks.bench_planar``.
"""

from __future__ import annotations

import time
from typing import Any

from schemas.planar import PlanarArmProblem
from solvers.planar import solve_planar_arm
from solvers.planar.topology import enumerate_admissible, minimum_springs, naive_admissible
from tests import contract
from tests.benchmarks.report import best_of, report

LINKS = [
    {"length": 0.127, "mass": 4.55, "com": 0.127},
    {"length": 0.757, "mass": 11.42, "com": 0.378},
    {"length": 0.5, "mass": 6.0, "com": 0.25},
    {"length": 0.4, "mass": 3.0, "com": 0.2},
    {"length": 0.28, "mass": 20.0, "com": 0.14},
]
"""Table II's arm with links inserted before the end link (n = 5: the first three + last)."""


def _arm(n: int) -> list[dict[str, float]]:
    return LINKS[: n - 2] + LINKS[-1:]


def _timed(fn: Any) -> tuple[float, Any]:
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def enumeration() -> None:
    rows: list[dict[str, Any]] = []
    naive: dict[int, float] = {}
    for n in (6, 7):
        t, found = _timed(lambda n=n: naive_admissible(n))
        naive[n] = t
        rows.append({"case": f"naive filter n={n}", "n": n, "N*": minimum_springs(n),
                     "matrices": len(found), "seconds": t})
    for n in (6, 7, 8, 9):
        repeat = 5 if n <= 8 else 1
        t = best_of(lambda n=n: enumerate_admissible(n), repeat=repeat)
        masks, _ = enumerate_admissible(n)
        row: dict[str, Any] = {"case": f"row-by-row n={n}", "n": n, "N*": minimum_springs(n),
                               "matrices": int(masks.size), "seconds": t}
        if n in naive:
            row["speedup_vs_naive"] = naive[n] / t
        rows.append(row)
    report("bench_planar_enumeration", rows)


def arm_solves() -> None:
    paper = PlanarArmProblem.model_validate(
        contract.example("planar-arm-lin2012.json")["problem"])
    six_paper = [[1, 3], [1, 4], [1, 6], [2, 4], [2, 5], [2, 6], [3, 5], [5, 6]]
    six_fewest = [[1, 3], [1, 4], [1, 5], [1, 6], [2, 6]]
    cases = [
        ("n=4 Lin 2012 Table III", paper),
        ("n=6 paper-admissible, 8 springs",
         PlanarArmProblem(type="planar_arm", links=_arm(6),
                          springs=[{"between": b, "rate": 1000.0} for b in six_paper])),
        ("n=6 fewest found, 5 springs",
         PlanarArmProblem(type="planar_arm", links=_arm(6),
                          springs=[{"between": b, "rate": 1000.0} for b in six_fewest])),
    ]
    rows = []
    for name, problem in cases:
        result = solve_planar_arm(problem)
        assert result.verification is not None
        t = best_of(lambda problem=problem: solve_planar_arm(problem), repeat=15)
        rows.append({"case": name, "ms_per_design": t * 1e3,
                     "samples": result.verification.samples,
                     "max_residual": result.verification.max_residual,
                     "free_parameters": result.free_parameters,
                     "passed": result.verification.passed})
    report("bench_planar_arm", rows)


def searches() -> None:
    rows = []
    for n in (5, 6):
        problem = PlanarArmProblem(type="planar_arm", links=_arm(n), rate=1000.0)
        t, result = _timed(lambda problem=problem: solve_planar_arm(problem))
        s = result.search
        assert s is not None
        rows.append({"case": f"verified search n={n}", "seconds": t, "N*": s.paper_minimum,
                     "fewest_found": s.minimum_springs_found,
                     "solved": sum(c.candidates for c in s.counts),
                     "paper_admissible": s.paper_admissible,
                     "paper_failing": len(s.paper_admissible_failing),
                     "paper_failing_proved": sum(f.reason.startswith("inconsistent")
                                                 for f in s.paper_admissible_failing)})
    report("bench_planar_search", rows)


def _largest_force(result: Any) -> float:
    return max((sp.force_max for sp in result.springs), default=float("nan"))


def _outside(problem: PlanarArmProblem, result: Any) -> int:
    """Attachments off the default regions (counted, as the unbounded search returns many)."""
    lim = problem.limits_or_default
    r = [0.0, 0.0] + [lk.length for lk in problem.links]
    count = 0
    for sp in result.springs:
        for link, (x, y) in ((sp.between[0], sp.point_on_u), (sp.between[1], sp.point_on_v)):
            if link == 1:
                count += abs(x) > max(r) + 1e-9 or abs(y) > max(r) + 1e-9
            else:
                count += not (-lim.behind_joint * r[link] - 1e-9 <= x <= r[link] + 1e-9
                              and abs(y) <= lim.bracket + 1e-9)
    return count


def bounded_searches() -> None:
    rows = []
    for n in (5, 6):
        weight = 9.81 * sum(lk["mass"] for lk in _arm(n))
        for name, problem in (
            ("unbounded one-rate search (1000 N/m)",
             PlanarArmProblem(type="planar_arm", links=_arm(n), rate=1000.0)),
            ("bounded search (rates chosen, default limits)",
             PlanarArmProblem(type="planar_arm", links=_arm(n))),
        ):
            t, result = _timed(lambda problem=problem: solve_planar_arm(problem))
            s = result.search
            assert s is not None
            rows.append({"case": f"{name} n={n}", "seconds": t, "feasible": result.feasible,
                         "fewest_found": s.minimum_springs_found,
                         "solved": sum(c.candidates for c in s.counts),
                         "peak_force_over_weight": _largest_force(result) / weight,
                         "attachments_off_region": _outside(problem, result)})
    report("bench_planar_bounded_search", rows)


def main() -> None:
    enumeration()
    arm_solves()
    searches()
    bounded_searches()


if __name__ == "__main__":
    main()
