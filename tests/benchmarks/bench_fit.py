"""Benchmarks of spring_fit: the inner linear program and the full fit with the outer search.

Run as ``python -m tests.benchmarks.bench_fit``. Goals (issue 7): the inner LP for a 3-link
arm with 3 springs over 2,000 postures under 0.2 s; the full fit under 20 s.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from schemas.fit import SpringFitProblem
from solvers.fit import program, solve_spring_fit
from solvers.fit.mechanism import chain_of, ends_of, fit_postures
from solvers.fit.torques import torque_maps
from tests.benchmarks.report import best_of, report

LINKS = [
    {"length": 0.127, "mass": 4.55, "com": 0.127},
    {"length": 0.757, "mass": 11.42, "com": 0.378},
    {"length": 0.28, "mass": 42.60, "com": 0.140},
]
TABLE3 = [
    ([1, 4], 1000.0, 0.491, 180.0, 0.119, 0.0),
    ([2, 4], 600.0, 0.127, 180.0, 0.198, 180.0),
    ([1, 3], 8000.0, 0.010, 180.0, 0.151, 180.0),
]


def lin_problem(
    samples: int, *, ratio: float = 0.2, tension: float = 300.0, evaluations: int = 600
) -> SpringFitProblem:
    """Lin 2012's arm (Tables II, III), real springs: L0 >= ratio * longest length."""
    springs = [
        {
            "attachment": {"between": b, "a": a, "alpha_deg": al, "b": bb, "beta_deg": be},
            "rate": {"min": k / 2, "max": 2 * k},
            "free_length": {"min": 0.0, "max": 1.0},
            "initial_tension": {"min": 0.0, "max": tension},
            "min_free_length_ratio": ratio,
        }
        for b, k, a, al, bb, be in TABLE3
    ]
    return SpringFitProblem.model_validate(
        {
            "type": "spring_fit",
            "mechanism": {"kind": "planar_arm", "ground_angle_deg": 270.0, "links": LINKS},
            "springs": springs,
            "workspace": {
                "joints": [{"min_deg": -60, "max_deg": 60}] * 3,
                "samples": samples,
                "check_samples": 2000,
            },
            "search": {
                "start": "zero_free_length",
                "radius": 0.1,
                "max_evaluations": evaluations,
                "samples": 150,
            },
        }
    )


def inner_lp(samples: int) -> dict[str, Any]:
    """Torque maps + cvxpy build + HiGHS solve, cold, and a warm re-solve (parameters)."""
    problem = lin_problem(samples)
    mech = problem.mechanism
    chain = chain_of(mech, problem.gravity)
    q = fit_postures(problem.workspace)[:samples]
    ends = [ends_of(mech, s.attachment) for s in problem.springs if s.attachment is not None]
    one = np.ones(3)
    cols = program.Columns(
        one * 100,
        one * 2e4,
        one * 0.0,
        one * 1.0,
        one * 0.0,
        one * 300,
        np.full(3, np.inf),
        one * 0.0,
        np.zeros(3, dtype=bool),
    )
    status: list[str] = []

    def cold() -> None:
        prog = program.build(torque_maps(chain, q, ends), cols)
        status.append(program.solve(prog).status)

    t_cold = best_of(cold, repeat=5)
    prog = program.build(torque_maps(chain, q, ends), cols)
    program.solve(prog)

    def warm() -> None:
        prog.update(torque_maps(chain, q, ends))
        status.append(program.solve(prog).status)

    t_warm = best_of(warm, repeat=5)
    return {
        "case": f"inner LP, 3 links, 3 springs, {samples} postures",
        "seconds": t_cold,
        "warm_seconds": t_warm,
        "goal_s": 0.2,
        "met": t_cold < 0.2,
        "status": status[-1],
    }


def full_fit() -> dict[str, Any]:
    problem = lin_problem(300)
    t0 = time.perf_counter()
    res = solve_spring_fit(problem)
    dt = time.perf_counter() - t0
    assert res.check is not None
    return {
        "case": "full fit + Powell search, Lin arm, L0 >= 20 % of length, F0 <= 300 N",
        "seconds": dt,
        "goal_s": 20.0,
        "met": dt < 20.0,
        "status": res.status,
        "evaluations": res.search.evaluations,
        "torque_reduction": res.check.torque_reduction,
        "rms_torque_reduction": res.check.rms_torque_reduction,
    }


def main() -> None:
    rows = [inner_lp(2000), inner_lp(500), full_fit()]
    report("bench_fit", rows)


if __name__ == "__main__":
    main()
