"""Planar arms (Lin 2012): enumeration, one verified arm solve, the verified search.

- Enumeration of the admissible matrices (C1-C5, N* springs) for n = 6..9, row by row with
  the conditions applied as the matrix is built, against the naive filter over every
  N*-subset for n = 6 and 7 in the same run (goal: n = 8 < 0.5 s, n = 9 < 1 min).
- One arm solve with its independent verification (2,000 postures): the paper's 3-DOF
  arm (n = 4, goal < 20 ms) and a 5-DOF arm (n = 6).
- The verified search for n = 5 and n = 6 (goals < 5 s and < 60 s).
- The independent check (issue 17, item 3): peak memory of one verification, each in a fresh
  subprocess (``resource.getrusage`` max RSS), at n = 8 and at the service's limits (n = 10,
  45 springs, 20k and 100k samples), and the arm solves, before (the finite differences of
  every shifted posture set at once, kept here as :func:`legacy_verify`) and after (the
  analytic gradient in chunks) in the same run. Goals: < 300 MB; n >= 5 solves 2x faster.
- ``planar_topology`` pages at n = 9 (issue 17, item 5), before (a git revision, by default
  branch ``main``: ``t("4090824")``) and after,
  each in a fresh process: the cold first page, warm pages, peak memory, and a digest of
  the pages (the same matrices in the same order). Goals: any page < 1 s warm, < 200 MB.
  Alone: ``python -c "from tests.benchmarks.bench_planar import topology_pages as t; t()"``.
- The bounded search (rates chosen, attachments in the default regions, issue 13) for
  n = 5 and n = 6 (goal n = 6 < 60 s), against the unbounded one-rate search in the same run.

Run: ``python -m tests.benchmarks.bench_planar``.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np

import solvers.planar.report as planar_report
from schemas.planar import PlanarArmProblem
from solvers.planar import solve_planar_arm
from solvers.planar.admissible import minimum_springs
from solvers.planar.arm import Arm
from solvers.planar.check import (
    Check,
    Springs,
    attachment_points,
    link_angles,
    potential,
    sample_joints,
)
from solvers.planar.topology import complete
from tests import contract
from tests.benchmarks.report import best_of, report
from tests.benchmarks.revisions import solver_tree
from tests.helpers.planar import STEP
from tests.helpers.topology import naive_admissible, naive_admissible_vectorized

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


def _row_by_row(n: int) -> np.ndarray:
    """The masks of every admissible matrix, listed row by row in search order."""
    return np.concatenate([b.mask for b in complete(n)])


def enumeration() -> None:
    """Row-by-row against the vectorized naive filter (the baseline), and the pure-Python one.

    The ratio stated is against the vectorized filter (issue 17, item 6); the pure-Python
    filter is shown for what the earlier "542x" meant.
    """
    rows: list[dict[str, Any]] = []
    naive: dict[int, float] = {}
    for n in (6, 7):
        t, found = _timed(lambda n=n: naive_admissible(n))
        rows.append(
            {
                "case": f"naive filter, pure Python n={n}",
                "n": n,
                "N*": minimum_springs(n),
                "matrices": len(found),
                "seconds": t,
            }
        )
        tv, vec = _timed(lambda n=n: naive_admissible_vectorized(n))
        naive[n] = tv
        rows.append(
            {
                "case": f"naive filter, vectorized n={n}",
                "n": n,
                "N*": minimum_springs(n),
                "matrices": int(vec.size),
                "seconds": tv,
                "pure_python_over_vectorized": t / tv,
            }
        )
    for n in (6, 7, 8, 9):
        repeat = 5 if n <= 8 else 1
        t = best_of(lambda n=n: _row_by_row(n), repeat=repeat)
        masks = _row_by_row(n)
        row: dict[str, Any] = {
            "case": f"row-by-row n={n}",
            "n": n,
            "N*": minimum_springs(n),
            "matrices": int(masks.size),
            "seconds": t,
        }
        if n in naive:
            row["speedup_vs_vectorized_naive"] = naive[n] / t
        rows.append(row)
    report("bench_planar_enumeration", rows)


def _legacy_torques(arm: Arm, springs: Springs, phi: Any) -> Any:
    """The check before issue 17: every shifted posture set built at once, then differenced."""
    S, J = phi.shape
    shifted = np.repeat(phi[None], 2 * J, axis=0)
    for i in range(J):
        shifted[2 * i, :, i] += STEP
        shifted[2 * i + 1, :, i] -= STEP
    V = potential(arm, springs, shifted.reshape(-1, J)).reshape(2 * J, S)
    return -(V[0::2] - V[1::2]).T / (2 * STEP)


def legacy_verify(
    arm: Arm, springs: Springs, *, samples: int, seed: int, tolerance: float
) -> Check:
    """:func:`solvers.planar.check.verify` as it was before issue 17 (unchunked differences)."""
    from solvers.verify import residual_verification

    phi = sample_joints(arm.n, samples, seed)
    torques = _legacy_torques(arm, springs, phi)
    V = potential(arm, springs, phi)
    scale = arm.gravity_scale()
    on_u, on_v = attachment_points(arm, springs, link_angles(arm, phi))
    lengths = np.linalg.norm(on_v - on_u, axis=-1)
    ver = residual_verification(
        torques,
        scale=scale,
        relative_to="",
        method="legacy",
        tolerance=tolerance,
        energy=V,
        energy_tolerance=tolerance * scale * np.pi * (arm.n - 1),
    )
    return Check(
        ver,
        float(np.mean(V)),
        lengths.min(axis=0),
        lengths.max(axis=0),
        springs.k * lengths.max(axis=0),
    )


@contextmanager
def _legacy() -> Iterator[None]:
    current = planar_report.verify
    planar_report.verify = legacy_verify
    try:
        yield
    finally:
        planar_report.verify = current


_MEMORY_SCRIPT = """
import json, resource, sys
import numpy as np
from schemas.planar import PlanarArmProblem
from solvers.planar.arm import Arm
from solvers.planar.check import Springs, verify
from tests.benchmarks.bench_planar import legacy_verify
n, samples, legacy = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3] == "1"
links = [{"length": 0.3, "mass": 1.0, "com": 0.15}] * (n - 1)
pairs = [(u, v) for u in range(1, n + 1) for v in range(u + 1, n + 1)]
arm = Arm.from_problem(PlanarArmProblem(
    type="planar_arm", links=links,
    springs=[{"between": list(p), "rate": 100.0} for p in pairs]))
N = len(pairs)
rng = np.random.default_rng(0)
springs = Springs(pairs, np.full(N, 100.0), rng.uniform(0, .3, N), rng.uniform(-3, 3, N),
                  rng.uniform(0, .3, N), rng.uniform(-3, 3, N))
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
(legacy_verify if legacy else verify)(arm, springs, samples=samples, seed=0, tolerance=1e-6)
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
print(json.dumps({"peak_mb": peak / 1024, "imports_mb": base / 1024, "springs": N}))
"""


def _peak(n: int, samples: int, legacy: bool) -> dict[str, Any]:
    out = subprocess.run(
        [sys.executable, "-c", _MEMORY_SCRIPT, str(n), str(samples), "1" if legacy else "0"],
        capture_output=True,
        text=True,
        check=True,
    )
    row: dict[str, Any] = json.loads(out.stdout)
    return row


def check_memory() -> None:
    rows: list[dict[str, Any]] = []
    # The legacy route at n = 10 and 100k samples needs about 10 GB; it is not run.
    for n, samples, run_legacy in (
        (8, 20_000, True),
        (8, 100_000, True),
        (10, 20_000, True),
        (10, 100_000, False),
    ):
        after = _peak(n, samples, legacy=False)
        row: dict[str, Any] = {
            "case": f"n={n}, {after['springs']} springs, {samples} samples",
            "imports_mb": after["imports_mb"],
        }
        if run_legacy:
            row["before_peak_mb"] = _peak(n, samples, legacy=True)["peak_mb"]
        row["after_peak_mb"] = after["peak_mb"]
        rows.append(row)
    report("bench_planar_check_memory", rows)


def arm_solves() -> None:
    paper = PlanarArmProblem.model_validate(contract.example("planar-arm-lin2012.json")["problem"])
    six_paper = [[1, 3], [1, 4], [1, 6], [2, 4], [2, 5], [2, 6], [3, 5], [5, 6]]
    six_fewest = [[1, 3], [1, 4], [1, 5], [1, 6], [2, 6]]
    cases = [
        ("n=4 Lin 2012 Table III", paper),
        (
            "n=6 paper-admissible, 8 springs",
            PlanarArmProblem(
                type="planar_arm",
                links=_arm(6),
                springs=[{"between": b, "rate": 1000.0} for b in six_paper],
            ),
        ),
        (
            "n=6 fewest found, 5 springs",
            PlanarArmProblem(
                type="planar_arm",
                links=_arm(6),
                springs=[{"between": b, "rate": 1000.0} for b in six_fewest],
            ),
        ),
    ]
    rows = []
    for name, problem in cases:
        result = solve_planar_arm(problem)
        assert result.verification is not None
        t = best_of(lambda problem=problem: solve_planar_arm(problem), repeat=15)
        with _legacy():
            before = best_of(lambda problem=problem: solve_planar_arm(problem), repeat=15)
        rows.append(
            {
                "case": name,
                "before_ms": before * 1e3,
                "ms_per_design": t * 1e3,
                "speedup": before / t,
                "samples": result.verification.samples,
                "max_residual": result.verification.max_residual,
                "free_parameters": result.free_parameters,
                "passed": result.verification.passed,
            }
        )
    report("bench_planar_arm", rows)


def searches() -> None:
    rows = []
    for n in (5, 6):
        problem = PlanarArmProblem(type="planar_arm", links=_arm(n), rate=1000.0)
        t, result = _timed(lambda problem=problem: solve_planar_arm(problem))
        s = result.search
        assert s is not None
        rows.append(
            {
                "case": f"verified search n={n}",
                "seconds": t,
                "N*": s.paper_minimum,
                "fewest_found": s.minimum_springs_found,
                "solved": sum(c.candidates for c in s.counts),
                "paper_admissible": s.paper_admissible,
                "paper_failing": len(s.paper_admissible_failing),
                "paper_failing_proved": sum(
                    f.reason.startswith("inconsistent") for f in s.paper_admissible_failing
                ),
            }
        )
    report("bench_planar_search", rows)


_TOPOLOGY_SCRIPT = """
import hashlib, json, resource, sys, time, tracemalloc
sys.path.insert(0, sys.argv[2])
from schemas.planar import PlanarTopologyProblem
from solvers.planar.topology import solve_planar_topology
n = int(sys.argv[1])
imported = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
times = []
digest = hashlib.sha256()
tracemalloc.start()
for offset in (0, 2_000_000, 4_337_500, 1_234_567):
    t0 = time.perf_counter()
    r = solve_planar_topology(PlanarTopologyProblem(type="planar_topology", links=n,
                                                    offset=offset, limit=100))
    times.append(time.perf_counter() - t0)
    if offset == 0:
        traced = tracemalloc.get_traced_memory()[1] / 2**20
        tracemalloc.stop()
    assert r.verification is not None and r.verification.passed
    digest.update(json.dumps([c.model_dump() for c in r.configurations]).encode())
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
print(json.dumps({"first_page_s": times[0], "warm_page_s_max": max(times[1:]),
                  "total": r.total, "peak_mb": peak, "imports_mb": imported,
                  "first_page_traced_mb": traced, "pages_sha256": digest.hexdigest()[:16]}))
"""


def topology_pages(before_rev: str = "main") -> None:
    """planar_topology at n = 9: first page, later pages (warm), peak memory (issue 17, item 5).

    Each tree in a fresh process: ``peak_mb`` is the process's largest resident set
    (``imports_mb`` of it before the first page), ``first_page_traced_mb`` the peak of
    Python's allocations during the cold page (tracemalloc), ``pages_sha256`` a digest of
    the four pages (equal when both trees list the same matrices in the same order).
    """
    from pathlib import Path

    here = str(Path(__file__).resolve().parents[2])
    rows = []
    trees = [("after", here)]
    before = solver_tree(before_rev)
    if before is not None:
        trees.insert(0, (f"before ({before_rev})", before))
    for label, tree in trees:
        out = subprocess.run(
            [sys.executable, "-c", _TOPOLOGY_SCRIPT, "9", tree],
            capture_output=True,
            text=True,
            check=True,
        )
        rows.append({"case": f"n=9 pages of 100, {label}", **json.loads(out.stdout)})
    report("bench_planar_topology_pages", rows)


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
                count += not (
                    -lim.behind_joint * r[link] - 1e-9 <= x <= r[link] + 1e-9
                    and abs(y) <= lim.bracket + 1e-9
                )
    return count


def bounded_searches() -> None:
    rows = []
    for n in (5, 6):
        weight = 9.81 * sum(lk["mass"] for lk in _arm(n))
        for name, problem in (
            (
                "unbounded one-rate search (1000 N/m)",
                PlanarArmProblem(type="planar_arm", links=_arm(n), rate=1000.0),
            ),
            (
                "bounded search (rates chosen, default limits)",
                PlanarArmProblem(type="planar_arm", links=_arm(n)),
            ),
        ):
            t, result = _timed(lambda problem=problem: solve_planar_arm(problem))
            s = result.search
            assert s is not None
            rows.append(
                {
                    "case": f"{name} n={n}",
                    "seconds": t,
                    "feasible": result.feasible,
                    "fewest_found": s.minimum_springs_found,
                    "solved": sum(c.candidates for c in s.counts),
                    "peak_force_over_weight": _largest_force(result) / weight,
                    "attachments_off_region": _outside(problem, result),
                }
            )
    report("bench_planar_bounded_search", rows)


def main() -> None:
    check_memory()
    topology_pages()
    enumeration()
    arm_solves()
    searches()
    bounded_searches()


if __name__ == "__main__":
    main()
