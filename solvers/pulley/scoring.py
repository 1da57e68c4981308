r"""Rows of the search, built on their angle grid and scored for the request's objective.

A row is one design of a candidate (spring x count): an anchor distance rho and the energy
constant c of eq. (2) integrated, :math:`E(x(\theta)) = T(\theta) + c` (or, for a slack or
full spring, the angle where it is so). A score is smaller when better and inf when the row
is infeasible; :class:`Scored` also keeps what the row reaches and why it fails.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
from numpy.typing import NDArray

from solvers.pulley.catalogue import Candidates
from solvers.pulley.evaluate import (
    CODES,
    BatchLaw,
    Rows,
    Space,
    evaluate,
    place_boundary,
    refine_ends,
    runs,
    worst_tolerance_residual,
)
from solvers.pulley.search import Search

Array = NDArray[np.float64]
IntArray = NDArray[np.intp]

REFINE_ROWS = 4
"""Rows of a zoom grid whose range ends are bisected."""


@dataclass
class Scored:
    """Rows with their objective (smaller is better; inf when infeasible) and what they reach."""

    rows: Rows
    score: Array
    lo: Array  # range start [rad] (NaN when none)
    hi: Array
    code_lo: IntArray
    code_hi: IntArray
    fail: IntArray  # most frequent failing code of the row (-1 when feasible)
    fail_theta: Array
    valid_share: Array
    largest_radius: Array
    peak_energy: Array
    worst_residual: Array
    param: Array  # what was gridded: c [J], or the end angle [rad] for a fixed spring state


def low_end_is_start(space: Space) -> bool:
    """The spring's energy T + c grows with theta when tau > 0: its low end is the start."""
    return space.sigma > 0


def make_rows(
    space: Space,
    cands: Candidates,
    cand: IntArray,
    param: Array,
    rho: Array,
    state: str,
    n_theta: int,
) -> tuple[Rows, Array, tuple[object, object] | None]:
    """Rows for (candidate, parameter, rho), their angle grid(s), and the columns they need.

    ``state`` 'search': ``param`` is c. 'free_length' / 'full_stroke': ``param`` is the
    angle where x = 0 (low-energy end) or x = x_max (high-energy end); with no required
    range each row gets its own grid from that angle, and the run must start there.
    """
    law = BatchLaw(
        cands.n[cand, None],
        cands.rate[cand, None],
        cands.tension[cand, None],
        cands.x_max[cand, None],
    )
    w0, w1 = space.required if space.required is not None else space.window
    if state == "search":
        c = param
    elif state == "free_length":
        c = -space.work(param)
    else:
        c = law.energy_max[:, 0] - space.work(param)
    rows = place_boundary(space, cands, Rows(cand, rho, c))
    u = np.linspace(0.0, 1.0, n_theta)
    need: tuple[object, object] | None = None
    if space.required is not None or state == "search":
        theta = np.linspace(w0, w1, n_theta)
        if space.required is not None:
            need = (0, n_theta - 1)
        elif space.contain is not None:
            i, j = np.searchsorted(theta, space.contain)
            need = (min(int(i), n_theta - 1), min(int(j), n_theta - 1))
        return rows, theta, need
    # the end angle is at the low-energy end (free_length) or the high-energy end (full_stroke)
    toward_end = (state == "free_length") == low_end_is_start(space)
    if toward_end:
        theta = param[:, None] + (space.window[1] - param[:, None]) * u
        need = (0, 0)
    else:
        theta = space.window[0] + (param[:, None] - space.window[0]) * u
        need = (n_theta - 1, n_theta - 1)
    return rows, theta, need


def score_rows(
    search: Search, rows: Rows, theta: Array, need: tuple[object, object] | None, *, refine: bool
) -> Scored:
    """Evaluate rows on ``theta`` and score them for the search's objective."""
    space, cands, objective, tols = search.space, search.cands, search.objective, search.tols
    ev = evaluate(space, cands, rows, theta)
    K = len(rows)
    k = np.arange(K)
    th = np.broadcast_to(theta, ev.ok.shape)
    if space.required is not None:
        start = np.zeros(K, dtype=np.intp)
        end = np.full(K, th.shape[1] - 1)
        good: NDArray[np.bool_] = np.asarray(ev.ok.all(1))
        in_range = np.ones_like(ev.ok)
    else:
        start, end, length = runs(ev.ok, need)  # type: ignore[arg-type]
        good = length > 1
        in_range = (
            (np.arange(th.shape[1])[None, :] >= start[:, None])
            & (np.arange(th.shape[1])[None, :] <= end[:, None])
            & good[:, None]
        )
    lo, hi = th[k, start], th[k, end]
    code_lo = np.full(K, -1)
    code_hi = np.full(K, -1)
    if refine and space.required is None and np.any(good):
        # bisect the ends of the widest few only: the others cannot overtake them by more
        # than the grid step
        width = np.where(good, hi - lo, -np.inf)
        sel = np.argsort(-width)[:REFINE_ROWS]
        sel = sel[good[sel]]
        sub = Rows(rows.cand[sel], rows.rho[sel], rows.c[sel], rows.theta_b[sel], rows.x_b[sel])
        tsub = theta if theta.ndim == 1 else theta[sel]
        a, b, ca, cb = refine_ends(space, cands, sub, tsub, start[sel], end[sel])
        lo, hi = lo.astype(float).copy(), hi.astype(float).copy()
        lo[sel], hi[sel], code_lo[sel], code_hi[sel] = a, b, ca, cb
    if space.contain is not None:
        good &= (lo <= space.contain[0] + 1e-9) & (hi >= space.contain[1] - 1e-9)
    lo = np.where(good, lo, np.nan)
    hi = np.where(good, hi, np.nan)
    largest = np.where(good, np.max(np.where(in_range, ev.radius, 0.0), 1), np.nan)
    work = np.broadcast_to(space.work(theta), th.shape)  # once per grid, not per row
    peak = np.where(good, np.max(np.where(in_range, work, -np.inf), 1) + rows.c, np.nan)
    worst = np.where(good, worst_tolerance_residual(ev, cands, rows, in_range, *tols), np.nan)
    if objective == "widest_range":
        score = -(hi - lo)
    elif objective == "smallest_radius":
        score = largest
    elif objective == "least_energy":
        score = peak
    else:
        score = worst
    score = np.where(good, score, np.inf)
    bad = ~ev.ok
    # failures per row and code, in one pass (bincount of row * codes + code)
    nc = len(CODES)
    flat = np.where(bad, ev.code + nc * k[:, None], K * nc)
    counts = np.bincount(flat.ravel(), minlength=K * nc + 1)[: K * nc].reshape(K, nc)
    fail = np.where(good, -1, np.argmax(counts, 1))
    first = np.argmax(bad & (ev.code == fail[:, None]), 1)
    return Scored(
        rows,
        score,
        lo,
        hi,
        code_lo,
        code_hi,
        fail,
        th[k, first],
        ev.ok.mean(1),
        largest,
        peak,
        worst,
        np.zeros(K),
    )


def _fields(of: type) -> tuple[str, ...]:
    """The dataclass ``of``'s field names, in order (``Scored``'s less its ``rows``)."""
    return tuple(f.name for f in fields(of) if f.name != "rows")


def take(s: Scored, i: IntArray) -> Scored:
    """The rows ``i`` of ``s``."""
    rows = Rows(*(getattr(s.rows, f)[i] for f in _fields(Rows)))
    return Scored(rows, *(getattr(s, f)[i] for f in _fields(Scored)))


def concat(parts: list[Scored]) -> Scored:
    """The rows of ``parts``, in order."""
    rows = Rows(*(np.concatenate([getattr(p.rows, f) for p in parts]) for f in _fields(Rows)))
    return Scored(rows, *(np.concatenate([getattr(p, f) for p in parts]) for f in _fields(Scored)))
