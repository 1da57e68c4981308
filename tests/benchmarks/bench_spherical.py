"""Benchmarks of spherical_chain: design plus verification over sampled postures.

Run as ``python -m tests.benchmarks.bench_spherical``. Goal (issue 5): a 6-link chain,
verified over 1,000 random postures (energy spread and central-difference joint
torques, 2n + 1 potentials per posture), under 5 ms; a 12-link chain reported too.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from schemas.spherical import SphericalChainProblem
from solvers.spherical import solve_spherical_chain
from solvers.spherical.chain import design_chain, point_model
from solvers.spherical.energy import sample, sample_postures
from tests.benchmarks.report import best_of, report

GOAL_6_MS = 5.0


def random_chain(n: int, samples: int = 1000, seed: int = 0) -> SphericalChainProblem:
    """n links with random twists, masses and centres of mass; one rate for all."""
    rng = np.random.default_rng(seed)
    links = [
        {
            "twist_deg": float(rng.uniform(-180, 180)),
            "mass": float(rng.uniform(0.2, 3)),
            "com": [float(x) for x in rng.uniform(-0.3, 0.3, 3)],
        }
        for _ in range(n)
    ]
    return SphericalChainProblem.model_validate(
        {"type": "spherical_chain", "links": links, "rate": 300.0, "samples": samples}
    )


def row(n: int, samples: int = 1000) -> dict[str, Any]:
    problem = random_chain(n, samples)
    result = solve_spherical_chain(problem)
    assert result.feasible and result.verification is not None and result.verification.passed
    rates = problem.stiffness()
    designs = design_chain(problem.links, rates, problem.gravity)
    model = point_model(problem.links, rates, designs, problem.gravity)
    thetas = sample_postures(n, samples, 0)
    total = best_of(lambda: solve_spherical_chain(problem), repeat=30)
    design = best_of(lambda: design_chain(problem.links, rates, problem.gravity), repeat=30)
    check = best_of(lambda: sample(model, thetas), repeat=30)
    out: dict[str, Any] = {
        "links": n,
        "postures": samples,
        "solve_ms": total * 1e3,
        "design_ms": design * 1e3,
        "verification_ms": check * 1e3,
        "energy_spread_J": result.verification.energy_spread,
        "max_residual": result.verification.max_residual,
    }
    if n == 6:
        out["goal_ms"] = GOAL_6_MS
        out["meets_goal"] = total * 1e3 < GOAL_6_MS
    return out


def main() -> None:
    report("bench_spherical", [row(3), row(6), row(12), row(32)])


if __name__ == "__main__":
    main()
