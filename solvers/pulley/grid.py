r"""The grid search: every screened candidate's best row on a grid of boundary states and
anchor distances.

Rows are evaluated in chunks, one vectorized envelope evaluation each. A large catalogue is
ranked on a coarser grid, and its near misses searched again on the fine one.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from solvers.progress import ProgressCallback, no_progress
from solvers.pulley.branch_and_bound import score_bounded
from solvers.pulley.catalogue import Candidates
from solvers.pulley.evaluate import Rows, Space
from solvers.pulley.scoring import Scored, concat, low_end_is_start, make_rows, score_rows, take
from solvers.pulley.screening import screen
from solvers.pulley.search import Search, SearchOptions

Array = NDArray[np.float64]
IntArray = NDArray[np.intp]

CHUNK_ROWS = 6000
"""Rows evaluated per vectorized call (bounds the memory of one call to a few 10 MB)."""

COARSE_ABOVE = 64
"""Above this many screened candidates the ranking grid is coarser (10 c x 4 rho, 1 deg)."""

NEAR_MISS = 0.8
"""A candidate valid on this share of a coarse row's angles is searched again finely."""

COARSE_ANGLES = 12
"""Angles of the pre-screen of a required range (a subset of the search grid's angles).
Most rows of a large catalogue fail on it (86 % of the candidates of the 1,300-spring
benchmark are infeasible); their share of valid angles is then the subset's."""


@dataclass(frozen=True)
class Grid:
    """The screening and the grid search: who passes, and each survivor's best grid row."""

    code: IntArray  # closed-form rejection per candidate (index into CODES; -1: passes)
    alive: IntArray  # the candidates that pass
    options: SearchOptions  # the grid the rows came from (coarser for a large catalogue)
    states: tuple[str, ...]  # the spring states searched
    per_state: list[Scored]  # one row per survivor, per state
    scored: Scored | None  # the best of them per survivor; None when none survives


def screen_and_grid(search: Search, progress: ProgressCallback) -> Grid:
    """Screening in closed form, then the grid search of the survivors in each spring state."""
    st = search.options
    code = screen(search.space, search.cands, search.state)
    alive = np.nonzero(code < 0)[0]
    # a large catalogue is ranked on a coarser grid; the best rows are refined finely
    grid_st = (
        st
        if len(alive) <= COARSE_ABOVE
        else replace(st, c_points=10, rho_points=4, spacing_deg=2 * st.spacing_deg)
    )
    # the widest range often ends where the spring is slack or at full stroke: try those too
    states = (
        ("search", "free_length", "full_stroke")
        if search.state == "search" and search.widest and len(alive)
        else (search.state,)
    )
    scored: Scored | None = None
    per_state: list[Scored] = []
    for q, st_name in enumerate(states):
        f0, f1 = 0.05 + 0.65 * q / len(states), 0.05 + 0.65 * (q + 1) / len(states)
        s_q = (
            grid_search(search, alive, st_name, grid_st, progress, (f0, f1)) if len(alive) else None
        )
        if s_q is None:
            continue
        if grid_st is not st:  # near misses of the coarse grid get the fine one
            s_q = _near_misses_refined(search, alive, st_name, s_q, f1)
        per_state.append(s_q)
        scored = s_q if scored is None else _better_of(scored, s_q)
    return Grid(code, alive, grid_st, states, per_state, scored)


def grid_search(
    search: Search,
    sel: IntArray,
    state: str,
    st: SearchOptions,
    progress: ProgressCallback,
    frac: tuple[float, float],
) -> Scored:
    """The best row on grid ``st`` of every selected candidate (one row per candidate)."""
    space, cands, rho_range = search.space, search.cands, search.rho_range
    C = grid_size(space, state, len(sel), st)
    R = st.rho_points if rho_range[1] > rho_range[0] else 1
    rhos = np.geomspace(*rho_range, R)
    w0, w1 = space.required if space.required is not None else space.window
    n_theta = int(np.clip(np.ceil(np.rad2deg(w1 - w0) / st.spacing_deg) + 1, 16, 2000))
    per = C * R
    chunk = max(CHUNK_ROWS // per, 1)
    best: list[Scored] = []
    for i0 in range(0, len(sel), chunk):
        part = sel[i0 : i0 + chunk]
        cand = np.repeat(part, per)
        param = parameter_grid(space, cands, part, state, C).ravel()
        rho = np.broadcast_to(rhos, (len(part), C, R)).ravel()
        param = np.repeat(param, R)
        rows, theta, need = make_rows(space, cands, cand, param, rho, state, n_theta)
        full = np.ones(len(rows), dtype=bool)
        pre: Scored | None = None
        if space.required is not None and n_theta > 3 * COARSE_ANGLES:
            # a required range is met only where every grid angle is: a row that fails on
            # a subset of those angles fails on all of them, and keeps the subset's score
            coarse = theta[
                np.unique(np.linspace(0, n_theta - 1, COARSE_ANGLES).round().astype(int))
            ]
            pre = score_rows(search, rows, coarse, (0, len(coarse) - 1), refine=False)
            pre.param = param
            full = np.isfinite(pre.score)
        if search.widest and st.prune:
            s = score_bounded(search, rows, theta, need, per)
        else:
            s = _score_some(search, rows, theta, need, full, pre)
        s.param = param
        # keep per candidate the best row; if none is feasible, the one nearest to it
        key = np.where(np.isfinite(s.score), s.score, np.inf).reshape(len(part), per)
        share = s.valid_share.reshape(len(part), per)
        pick = np.where(np.isfinite(key).any(1), np.argmin(key, 1), np.argmax(share, 1))
        best.append(take(s, np.arange(len(part)) * per + pick))
        progress(
            frac[0] + (frac[1] - frac[0]) * min(i0 + chunk, len(sel)) / len(sel), "grid search"
        )
    return concat(best)


def _score_some(
    search: Search,
    rows: Rows,
    theta: Array,
    need: tuple[object, object] | None,
    full: NDArray[np.bool_],
    pre: Scored | None,
) -> Scored:
    """The rows marked ``full`` scored on ``theta``; the others keep their pre-screen ``pre``."""
    if pre is None:
        return score_rows(search, rows, theta, need, refine=False)
    idx = np.nonzero(full)[0]
    if not len(idx):
        return pre
    sub = Rows(rows.cand[idx], rows.rho[idx], rows.c[idx], rows.theta_b[idx], rows.x_b[idx])
    fine = score_rows(search, sub, theta, need, refine=False)
    fine.param = pre.param[idx]
    order = np.arange(len(rows))
    order[idx] = len(rows) + np.arange(len(idx))
    return take(concat([pre, fine]), order)


def grid_size(space: Space, state: str, n_candidates: int, st: SearchOptions) -> int:
    """Points of the searched parameter: c, or the end angle of a fixed spring state.

    The angles where a slack (or full) spring can start a convex profile form a narrow
    band (15.8-21 deg for the paper's pendulum), so a few candidates get a 1 deg grid.
    """
    if state != "search" and space.required is not None:
        return 1
    if state != "search" and n_candidates <= 64:
        span = np.rad2deg(space.window[1] - space.window[0])
        step = 2 * st.spacing_deg if n_candidates <= 16 else 4 * st.spacing_deg
        return int(max(st.c_points, np.ceil(span / step)))
    return st.c_points


def parameter_grid(space: Space, cands: Candidates, part: IntArray, state: str, C: int) -> Array:
    """Grid of the searched parameter per candidate (len(part), C)."""
    emax = cands.energy_max[part]
    if state == "search":
        c_lo, c_hi = space.c_bounds(emax)
        return c_lo[:, None] + (c_hi - c_lo)[:, None] * np.linspace(0, 1, C)[None, :]
    if space.required is not None:
        a, b = space.required
        low_end = a if low_end_is_start(space) else b
        high_end = b if low_end_is_start(space) else a
        ang = low_end if state == "free_length" else high_end
        return np.full((len(part), 1), ang)
    w0, w1 = space.window
    return np.broadcast_to(np.linspace(w0, w1, C + 2)[1:-1], (len(part), C)).copy()


def _near_misses_refined(
    search: Search, alive: IntArray, state: str, s_q: Scored, frac: float
) -> Scored:
    """Survivors valid on most of a coarse row, searched again on the fine grid if better."""
    near = np.nonzero(~np.isfinite(s_q.score) & (s_q.valid_share >= NEAR_MISS))[0]
    if not len(near):
        return s_q
    fine = grid_search(search, alive[near], state, search.options, no_progress, (frac, frac))
    better_fine = fine.score < s_q.score[near]
    idx = np.arange(len(alive))
    idx[near[better_fine]] = len(alive) + np.nonzero(better_fine)[0]
    return take(concat([s_q, fine]), idx)


def _better_of(a: Scored, b: Scored) -> Scored:
    """Per candidate, the row of ``b`` where it scores better than ``a``'s, else ``a``'s."""
    n = len(a.score)
    pick = np.where(b.score < a.score, np.arange(n) + n, np.arange(n))
    return take(concat([a, b]), pick)
