"""Pulley design optimization: widest range for one spring, a 1,300-spring catalogue, SCP.

1. Widest inverted range for the paper's pendulum and spring (Endo 2010, Sec. II.C:
   0.5 kg at 0.5 m, ACM12-100), anchor distance free in 0.1-0.4 m. Goal < 0.5 s.
2. A synthetic 1,300-spring catalogue (seeded), up to 2 springs in parallel, for the
   smallest pulley that compensates 20-90 deg. Goal < 10 s.
3. The convex best approximation at 500 profile points over 10-90 deg (below the
   15.77 deg convexity limit, so no exact profile exists). Goal < 2 s.

Times include the exact design of the winner, its statics verification and the
trade-off table.

Issue 17, before (branch ``main``, from ``git archive`` when git has it) and after, each in
a fresh subprocess of the same run (:data:`ROUNDS` alternating rounds, the least time of
each): both 1,300-spring cases (goal < 5 s; ``result_sha256``
is a digest of the whole result, equal when both trees return the same design, ranking
and candidates), and whether
``pulley_design`` finds the designs near the convexity limit (1.2 kg at 0.35 m, 2000 N/m,
30 N, free length at theta_lo; the limit is 18.76 deg).

Run: ``python -m tests.benchmarks.bench_pulley_design``.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from schemas.pulley import LinearSpring
from schemas.pulley_design import PulleyDesignProblem
from solvers.pulley import solve_pulley_design
from solvers.pulley.approx import Spec, best_convex
from solvers.pulley.spring import spring_law
from tests.benchmarks.report import best_of, report
from tests.benchmarks.revisions import solver_tree
from tests.helpers.pulley import gravity_profile, synthetic_catalogue

ACM12_100 = {"type": "linear", "rate": 1150.0, "initial_tension": 14.71, "max_extension": 0.07521}
PENDULUM = {"type": "gravity", "mass": 0.5, "length": 0.5}


def _timed(fn: Any) -> tuple[Any, float]:
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


_ISSUE17_SCRIPT = """
import hashlib, json, sys, time
sys.path[:0] = [sys.argv[1], sys.argv[2]]  # the tree's solvers, this tree's tests
import numpy as np
from schemas.pulley_design import PulleyDesignProblem
from solvers.pulley import solve_pulley_design
from tests.helpers.pulley import synthetic_catalogue
out = {}
pend = {"type": "gravity", "mass": 0.5, "length": 0.5}
springs = [s.model_dump() for s in synthetic_catalogue(1300, seed=2010)]
small = PulleyDesignProblem.model_validate({
    "type": "pulley_design", "torque": pend, "catalogue": {"springs": springs},
    "max_springs_in_parallel": 2, "range_deg": [20.0, 90.0],
    "objective": "smallest_radius", "anchor": {"distance": [0.05, 0.4]}})
wide = small.model_copy(update={"objective": "widest_range", "range_deg": None,
                                "within_deg": [0.0, 90.0]})
for name, p in (("smallest_radius", small), ("widest_range", wide)):
    t0 = time.perf_counter()
    r = solve_pulley_design(p)
    out[name] = {"s": time.perf_counter() - t0, "part": f"{r.part_number} x{r.springs_in_parallel}",
                 "objective": r.objective_value,
                 "feasible_candidates": sum(c.feasible for c in r.candidates),
                 "result_sha256": hashlib.sha256(r.model_dump_json().encode()).hexdigest()[:16]}
a = 2000.0 * 1.2 * 9.81 * 0.35
limit = float(np.degrees(np.arccos((-900.0 + np.sqrt(900.0**2 + 4 * a * a)) / (2 * a))))
for lo in (limit + 0.1, 18.91, 19.3, 20.0):
    p = PulleyDesignProblem.model_validate({
        "type": "pulley_design", "torque": {"type": "gravity", "mass": 1.2, "length": 0.35},
        "spring": {"type": "linear", "rate": 2000.0, "initial_tension": 30.0,
                   "max_extension": 0.1},
        "range_deg": [lo, 90.0], "objective": "smallest_radius",
        "spring_state": "free_length", "approximate": False})
    out[f"near_limit_{lo:.2f}"] = bool(solve_pulley_design(p).feasible)
print(json.dumps(out))
"""


ROUNDS = 2
"""Fresh subprocesses per tree, alternating (before, after, before, ...); each case's time
is the least of its rounds, so that a load that comes and goes favours neither tree."""


def issue17(before_rev: str = "main") -> None:
    """The 1,300-spring cases and the near-limit designs, before (git revision
    ``before_rev``) and after (this tree), one run."""
    root = str(Path(__file__).resolve().parents[2])
    trees = [("after", root)]
    before = solver_tree(before_rev)
    if before is not None:
        trees.insert(0, (f"before ({before_rev})", before))
    runs: dict[str, list[dict[str, Any]]] = {label: [] for label, _ in trees}
    for _ in range(ROUNDS):
        for label, tree in trees:
            runs[label].append(
                json.loads(
                    subprocess.run(
                        [sys.executable, "-c", _ISSUE17_SCRIPT, tree, root],
                        capture_output=True,
                        text=True,
                        check=True,
                    ).stdout
                )
            )
    rows: list[dict[str, Any]] = []
    near: list[dict[str, Any]] = []
    for label, _ in trees:
        got = runs[label][0]
        for case in ("smallest_radius", "widest_range"):
            times = [r[case]["s"] for r in runs[label]]
            rows.append(
                {
                    "case": f"1,300 springs x 2, {case}",
                    "tree": label,
                    "goal_s": 5.0,
                    **got[case],
                    "s": min(times),
                    "s_rounds": times,
                }
            )
        near.append({"tree": label, **{k: v for k, v in got.items() if k.startswith("near")}})
    report("bench_pulley_design_catalogue", rows)
    report("bench_pulley_design_near_limit", near)


def main() -> None:
    issue17()
    rows = []
    widest = PulleyDesignProblem.model_validate(
        {
            "type": "pulley_design",
            "torque": PENDULUM,
            "spring": ACM12_100,
            "within_deg": [0.0, 90.0],
            "anchor": {"distance": [0.1, 0.4]},
        }
    )
    res = solve_pulley_design(widest)
    t = best_of(lambda: solve_pulley_design(widest), repeat=3)
    assert res.design is not None and res.design.designed_range_deg is not None
    rows.append(
        {
            "case": "widest range, 1 spring",
            "goal_s": 0.5,
            "s": t,
            "result": "{:.3f}-{:.3f} deg".format(*res.design.designed_range_deg),
            "verified": bool(res.verification and res.verification.passed),
        }
    )

    springs = [s.model_dump() for s in synthetic_catalogue(1300, seed=2010)]
    catalogue = PulleyDesignProblem.model_validate(
        {
            "type": "pulley_design",
            "torque": PENDULUM,
            "catalogue": {"springs": springs},
            "max_springs_in_parallel": 2,
            "range_deg": [20.0, 90.0],
            "objective": "smallest_radius",
            "anchor": {"distance": [0.05, 0.4]},
        }
    )
    stages: list[str] = []
    res, t = _timed(lambda: solve_pulley_design(catalogue, progress=lambda f, s: stages.append(s)))
    feasible = sum(c.feasible for c in res.candidates)
    screened = sum(1 for c in res.candidates if c.reason and "closed form" in c.reason)
    rows.append(
        {
            "case": "1,300 springs x 2 parallel, smallest radius 20-90 deg",
            "goal_s": 10.0,
            "s": t,
            "result": f"{res.part_number} x{res.springs_in_parallel}, "
            f"r_max {1e3 * (res.objective_value or 0):.1f} mm; {feasible} of "
            f"{len(res.candidates)} feasible, {screened} rejected in closed form",
            "verified": bool(res.verification and res.verification.passed),
        }
    )

    wide_cat = catalogue.model_copy(
        update={"objective": "widest_range", "range_deg": None, "within_deg": [0.0, 90.0]}
    )
    res, t = _timed(lambda: solve_pulley_design(wide_cat))
    rng = res.design.designed_range_deg if res.design else None
    rows.append(
        {
            "case": "1,300 springs x 2 parallel, widest range",
            "goal_s": 10.0,
            "s": t,
            "result": f"{res.part_number} x{res.springs_in_parallel}, "
            + ("none" if rng is None else "{:.2f}-{:.2f} deg".format(*rng)),
            "verified": bool(res.verification and res.verification.passed),
        }
    )

    law = spring_law(LinearSpring.model_validate(ACM12_100))
    prof = gravity_profile(0.25, 9.81)

    def scp() -> Any:
        return best_convex(
            Spec(
                prof,
                law,
                rho=0.2,
                beta0=-np.pi / 2,
                sigma=1.0,
                rng=(float(np.deg2rad(10.0)), float(np.deg2rad(90.0))),
            ),
            points=500,
        )

    out = scp()
    t = best_of(scp, repeat=3)
    rows.append(
        {
            "case": "convex approximation, 500 points, 10-90 deg",
            "goal_s": 2.0,
            "s": t,
            "result": f"residual {out.residual:.4f} N m ({out.residual / out.peak:.2%} of "
            f"peak), {out.iterations} SCP steps",
            "verified": "statics",
        }
    )
    report("bench_pulley_design", rows)


if __name__ == "__main__":
    main()
