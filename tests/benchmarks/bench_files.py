"""Benchmarks of the buildable files: profile.step and profile.dxf of the 2000-point pulley
(examples/pulley-endo2010-inverted.json), and mechanism.xml per family.

Run as ``python -m tests.benchmarks files``. The solve is done once and not timed; each row
is the best of a few renders of one file from the solved design. The STEP row also reports
the one-time import of build123d (a service pays it at the first STEP it writes).
"""

from __future__ import annotations

import importlib
import time
from typing import Any

from service.files import render, step
from solvers.registry import registry
from tests import contract
from tests.benchmarks.report import best_of, report

MECHANISMS = (
    "planar-arm-lin2012",
    "spherical-chain-3",
    "spherical-composition-bennett",
    "spring-fit-lin2012",
)


def _solved(name: str, **over: Any) -> tuple[str, Any, Any]:
    problem = contract.example(f"{name}.json")["problem"] | over
    solver = registry()[problem["type"]]
    model = solver.problem.model_validate(problem)
    return problem["type"], model, solver.solve(model)


def _row(
    example: str, name: str, kind: str, model: Any, result: Any, repeat: int, **extra: Any
) -> dict[str, Any]:
    size = len(render(kind, name, model, result).content)
    seconds = best_of(lambda: render(kind, name, model, result), repeat=repeat)
    return {"example": example, "file": name, "ms": seconds * 1e3, "bytes": size, **extra}


def main() -> None:
    rows = []
    kind, model, result = _solved("pulley-endo2010-inverted", points=2000)
    points = len(result.pitch_curve)
    if step.cad_missing() is None:
        t0 = time.perf_counter()
        importlib.import_module("build123d")
        load = time.perf_counter() - t0
        rows.append(
            _row(
                "pulley-endo2010-inverted",
                "profile.step",
                kind,
                model,
                result,
                3,
                points=points,
                import_build123d_s=load,
            )
        )
    rows.append(
        _row("pulley-endo2010-inverted", "profile.dxf", kind, model, result, 5, points=points)
    )
    for example in MECHANISMS:
        kind, model, result = _solved(example)
        rows.append(_row(example, "mechanism.xml", kind, model, result, 20, type=kind))
    report("bench_files", rows)


if __name__ == "__main__":
    main()
