"""Pulley synthesis: time per verified design and the residual it reaches.

The envelope method at 200, 2,000 and 20,000 pitch points and the paper's polygon
(endo2010) at 1 deg and 0.1 deg steps, on the contract's inverted example (Endo 2010,
Sec. II.C: 0.5 kg at 0.5 m, 18-90 deg). Times include the statics verification and
building the result. Run: ``python -m tests.benchmarks.bench_pulley``.
"""

from __future__ import annotations

from typing import Any

from schemas.pulley import PulleyProblem
from solvers.pulley import solve_pulley
from tests import contract
from tests.benchmarks.report import best_of, report


def main() -> None:
    body = contract.example("pulley-endo2010-inverted.json")
    base = PulleyProblem.model_validate(body["problem"])
    cases: list[tuple[str, dict[str, Any]]] = [
        ("envelope 200 points", {"method": "envelope", "points": 200}),
        ("envelope 800 points", {"method": "envelope", "points": 800}),
        ("envelope 2000 points", {"method": "envelope", "points": 2000}),
        ("envelope 20000 points", {"method": "envelope", "points": 20000}),
        ("endo2010 1 deg", {"method": "endo2010", "step_deg": 1.0}),
        ("endo2010 0.1 deg", {"method": "endo2010", "step_deg": 0.1}),
    ]
    rows = []
    for name, update in cases:
        problem = base.model_copy(update=update)
        result = solve_pulley(problem)
        assert result.verification is not None
        t = best_of(lambda problem=problem: solve_pulley(problem), repeat=15)
        rows.append(
            {
                "case": name,
                "ms_per_design": t * 1e3,
                "max_residual": result.verification.max_residual,
                "rms_residual": result.verification.rms_residual,
                "vertices": len(result.pitch_curve),
                "passed": result.verification.passed,
            }
        )
    report("bench_pulley", rows)


if __name__ == "__main__":
    main()
