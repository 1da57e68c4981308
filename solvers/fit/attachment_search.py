"""Outer search over attachment points around the inner linear program.

The inner program's optimum is a function of the attachment coordinates only; scipy's
Powell method (derivative-free, bounded) moves every coordinate of the fixed attachments
within ``radius`` of the start, which is the zero-free-length design where one exists.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from solvers.fit import program
from solvers.fit.ideal import pack, unpack
from solvers.fit.kinematics import Array, Chain
from solvers.fit.torques import Ends, TorqueMaps, lengths_at, torque_maps
from solvers.progress import ProgressCallback, no_progress

PENALTY = 1e12
"""Objective given to attachments whose program has no solution (keeps Powell away)."""


@dataclass(frozen=True)
class SearchOutcome:
    """Best ends found, objectives at the start and the end, evaluations, scipy's message."""

    ends: list[Ends]
    start: float | None
    best: float | None
    evaluations: int
    message: str


@dataclass(frozen=True)
class SearchSetup:
    """What the search holds fixed while it moves attachments: chain, postures, program.

    The residual is taken at ``q``; the length constraints hold at ``q`` and at
    ``q_constraint`` (e.g. the fit and check postures), so the final fit stays feasible.
    ``objective``, ``residual_bound`` and ``selection_weight`` are those of
    :func:`solvers.fit.program.build`; each coordinate moves at most ``radius`` [m], and
    at most ``max_evaluations`` programs are solved.
    """

    chain: Chain
    q: Array
    columns: program.Columns
    objective: str
    residual_bound: float | None
    selection_weight: float
    radius: float
    max_evaluations: int
    q_constraint: Array | None = None


def search_attachments(
    setup: SearchSetup,
    ends: list[Ends],
    movable: list[int],
    *,
    progress: ProgressCallback = no_progress,
) -> SearchOutcome:
    """Powell search over the coordinates of ``ends[i]`` for i in ``movable``."""
    chain, q = setup.chain, setup.q
    maps = torque_maps(chain, q, ends)
    extra = q[:0] if setup.q_constraint is None else setup.q_constraint

    def lengths(trial: list[Ends], m: TorqueMaps) -> Array:
        return np.concatenate([m.lengths, lengths_at(chain, extra, trial)])

    # Infeasible attachments get a finite, graded price, so Powell can walk out of them.
    price = 1e6 * max(float(np.abs(maps.gravity).max()), 1.0)
    prog = program.build(
        maps,
        setup.columns,
        objective=setup.objective,
        residual_bound=setup.residual_bound,
        selection_weight=setup.selection_weight,
        elastic=price,
        constraint_lengths=lengths(ends, maps),
    )
    x0 = pack([ends[i] for i in movable])
    count = 0
    reported = -1
    best: tuple[float, Array] = (np.inf, x0)

    def value(x: Array) -> float:
        nonlocal count, best, reported
        count += 1
        trial = list(ends)
        for i, e in zip(movable, unpack([ends[i] for i in movable], x), strict=True):
            trial[i] = e
        m = torque_maps(chain, q, trial)
        prog.update(m, lengths(trial, m))
        sol = program.solve(prog)
        f = sol.value if sol.present and sol.value is not None else PENALTY
        if f < best[0]:
            best = (f, x.copy())
        fraction = min(count / setup.max_evaluations, 1.0)
        if int(100 * fraction) > reported:  # at most a hundred reports, not one per program
            reported = int(100 * fraction)
            progress(fraction, "searching attachments")
        return f

    start = value(x0)
    if not movable or setup.max_evaluations <= 1:
        return SearchOutcome(ends, _finite(start), _finite(start), count, "nothing to move")
    bounds = list(zip(x0 - setup.radius, x0 + setup.radius, strict=True))
    res = minimize(
        value,
        x0,
        method="Powell",
        bounds=bounds,
        options={"maxfev": setup.max_evaluations - 1, "xtol": 1e-5, "ftol": 1e-7},
    )
    out = list(ends)
    for i, e in zip(movable, unpack([ends[i] for i in movable], best[1]), strict=True):
        out[i] = e
    return SearchOutcome(out, _finite(start), _finite(best[0]), count, str(res.message))


def _finite(v: float) -> float | None:
    return None if v >= PENALTY or not np.isfinite(v) else float(v)
