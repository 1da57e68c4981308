"""Problem type -> (schema, solve function, version): the service's only door to the solvers.

A solver family registers itself by listing :class:`Solver` entries in a module-level
``SOLVERS`` of its package and naming the package in :data:`FAMILIES`. Nothing in the
service changes when a problem type is added.
"""

from __future__ import annotations

import importlib
import os
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from typing import Any

from pydantic import BaseModel

from solvers.progress import Progress
from solvers.warnings import WarningLimits

FAMILIES: tuple[str, ...] = (
    "solvers.pulley",
    "solvers.planar",
    "solvers.fit",
    "solvers.spherical",
)
"""Packages whose ``SOLVERS`` lists are registered, in the order they are listed."""

PLUGINS_ENV = "EQUIPOISE_SOLVER_PLUGINS"
"""Comma-separated extra modules with ``SOLVERS`` lists (set by the operator, e.g. for tests)."""


ModelClass = type[BaseModel]  # named here: inside Solver, `type` is a field

LIMITS = ("links", "points", "samples", "enumeration")
"""The size measures a deployment can bound (``EQUIPOISE_MAX_LINKS`` and so on)."""

Sizes = Callable[[Any], dict[str, tuple[str, int]]]
Inspect = Callable[[Any, Any, WarningLimits], list[Any]]
"""``warnings(problem, result, limits) -> [DesignWarning, ...]``: a pure inspection
(:mod:`solvers.warnings`), run after the solve."""
"""``sizes(problem) -> {limit: (field path, value)}`` for the limits of :data:`LIMITS`
that apply to a problem type: how big this request is, and which field makes it so."""


@dataclass(frozen=True)
class Solver:
    """One problem type: its request and result schemas and the function from one to the other.

    ``solve(problem, *, progress)`` must return ``result`` for every valid ``problem``;
    it raises only :class:`solvers.errors.SolverInputError` (an input the schema could
    not judge) or on a bug. ``warnings(problem, result, limits)``, when given, lists the
    result's questionable numbers; :meth:`run` adds them to ``result.warnings``.
    """

    type: str
    problem: ModelClass
    result: ModelClass
    solve: Callable[..., BaseModel]
    version: str
    summary: str
    sizes: Sizes | None = None
    warnings: Inspect | None = None

    def measure(self, problem: BaseModel) -> dict[str, tuple[str, int]]:
        """The request's sizes by limit name (empty when the type declares none)."""
        return {} if self.sizes is None else self.sizes(problem)

    def run(self, problem: BaseModel, *, progress: Progress | None = None,
            limits: WarningLimits | None = None) -> BaseModel:
        """Solve ``problem`` (reporting progress when a callback is given), then add the
        warnings of :mod:`solvers.warnings` judged by ``limits`` (default thresholds when
        None)."""
        result = self.solve(problem) if progress is None else self.solve(problem,
                                                                          progress=progress)
        if self.warnings is None:
            return result
        found = self.warnings(problem, result, limits or WarningLimits())
        if not found:
            return result
        return result.model_copy(update={"warnings": [*getattr(result, "warnings", []), *found]})


@cache
def registry() -> dict[str, Solver]:
    """Every registered solver by problem type (imported once, on first use)."""
    found: dict[str, Solver] = {}
    plugins = [m.strip() for m in os.environ.get(PLUGINS_ENV, "").split(",") if m.strip()]
    for name in (*FAMILIES, *plugins):
        module = importlib.import_module(name)
        for solver in module.SOLVERS:
            if solver.type in found:
                raise RuntimeError(f"problem type {solver.type!r} registered twice")
            found[solver.type] = solver
    return found


def get_solver(problem_type: str) -> Solver:
    """The solver for ``problem_type``; ``KeyError`` when none is registered."""
    return registry()[problem_type]


def solve(problem: Any, *, progress: Progress | None = None,
          limits: WarningLimits | None = None) -> BaseModel:
    """Solve a validated problem model by its ``type`` (as ``equipoise solve`` and workers do),
    with its warnings."""
    return get_solver(problem.type).run(problem, progress=progress, limits=limits)
