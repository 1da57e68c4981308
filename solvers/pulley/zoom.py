r"""Refining: the best rows of the grid zoomed, then moved to the most compact anchor."""

from __future__ import annotations

import numpy as np

from solvers.pulley.grid import Grid, grid_size
from solvers.pulley.scoring import Scored, make_rows, score_rows, take
from solvers.pulley.search import Search, SearchOptions

REFINE = 5
"""How many of the best grid rows are refined before the winner is chosen."""

COMPACT_TOLERANCE = 1e-3
"""Share of the objective a more compact anchor may give up (0.1 %): below the grid's own
resolution, so it does not change which design is best."""


def zoomed(search: Search, grid: Grid) -> list[tuple[Scored, str]]:
    """Zoom: the few best (candidate, state) pairs of the grid refined, best first.

    The grid may misorder them, so several are refined before one is chosen.
    """
    n = len(grid.alive)
    pairs = sorted(
        (
            (float(s_q.score[j]), q, j)
            for q, s_q in enumerate(grid.per_state)
            for j in range(n)
            if np.isfinite(s_q.score[j])
        )
    )[:REFINE]
    zoomed = [
        (
            zoom(search, take(grid.per_state[q], np.array([j])), grid.states[q], grid.options, n),
            grid.states[q],
        )
        for _, q, j in pairs
    ]
    zoomed.sort(key=lambda z: float(z[0].score[0]))
    return zoomed


def zoom(
    search: Search, best: Scored, state: str, grid: SearchOptions, n_candidates: int
) -> Scored:
    """Refine one candidate's best row: a local 7 x 5 grid, halved each round, ends bisected.

    The first step is that of ``grid``, where the row came from (``n_candidates`` rows
    were ranked on it); the angles are twice as fine as the search's own grid.
    """
    space, cands, st = search.space, search.cands, search.options
    cur = best
    emax = float(cands.energy_max[best.rows.cand[0]])
    if state == "search":
        c_lo, c_hi = (float(v[0]) for v in space.c_bounds(np.array([emax])))
        p_lo, p_hi = c_lo, c_hi
    else:
        p_lo, p_hi = space.window
    g = grid  # start at the resolution of the grid the row came from
    C = grid_size(space, state, n_candidates, g)
    step_p = 0.0 if C == 1 else (p_hi - p_lo) / (C + 1 if state != "search" else C - 1)
    lr = np.log(search.rho_range)
    step_r = (lr[1] - lr[0]) / max(g.rho_points - 1, 1)
    w0, w1 = space.required if space.required is not None else space.window
    n_theta = int(np.clip(np.ceil(np.rad2deg(w1 - w0) / (0.5 * st.spacing_deg)) + 1, 16, 4000))
    cur = _rescore(search, cur, state, n_theta)
    for _ in range(st.zoom_rounds):
        p = np.clip(cur.param[0] + step_p * np.linspace(-1, 1, 7), p_lo, p_hi)
        r = np.exp(np.clip(np.log(cur.rows.rho[0]) + step_r * np.linspace(-1, 1, 5), *lr))
        pp, rr = (v.ravel() for v in np.meshgrid(np.unique(p), np.unique(r), indexing="ij"))
        cand = np.full(len(pp), cur.rows.cand[0])
        rows, theta, need = make_rows(space, cands, cand, pp, rr, state, n_theta)
        s = score_rows(search, rows, theta, need, refine=True)
        s.param = pp
        i = int(np.argmin(s.score))
        if s.score[i] < cur.score[0]:
            cur = take(s, np.array([i]))
        step_p *= 0.5
        step_r *= 0.5
    return cur


def _rescore(search: Search, s: Scored, state: str, n_theta: int) -> Scored:
    rows, theta, need = make_rows(
        search.space, search.cands, s.rows.cand, s.param, s.rows.rho, state, n_theta
    )
    out = score_rows(search, rows, theta, need, refine=True)
    out.param = s.param
    return out


def compact_anchor(search: Search, best: Scored, state: str, points: int = 24) -> Scored:
    """The row of ``best`` moved to the smallest anchor distance that keeps the objective.

    The objective is often flat in the anchor distance, and the zoom then leaves it at the
    largest allowed. Distances from the least allowed up to the zoomed one are scored with
    the same boundary state; the smallest whose row stays feasible (every margin positive
    on the fine grid, ends bisected) and within :data:`COMPACT_TOLERANCE` of the objective
    is taken.
    """
    rho0, rho_best = search.rho_range[0], float(best.rows.rho[0])
    if not np.isfinite(best.score[0]) or rho_best <= rho0 * (1 + 1e-9):
        return best
    rr = np.geomspace(rho0, rho_best, points)
    w0, w1 = search.space.required if search.space.required is not None else search.space.window
    n_theta = int(
        np.clip(np.ceil(np.rad2deg(w1 - w0) / (0.5 * search.options.spacing_deg)) + 1, 16, 4000)
    )
    pp = np.full(points, best.param[0])
    rows, theta, need = make_rows(
        search.space, search.cands, np.full(points, best.rows.cand[0]), pp, rr, state, n_theta
    )
    s = score_rows(search, rows, theta, need, refine=True)
    s.param = pp
    slack = COMPACT_TOLERANCE * max(abs(float(best.score[0])), 1e-12)
    ok = np.nonzero(np.isfinite(s.score) & (s.score <= best.score[0] + slack))[0]
    return best if not len(ok) else take(s, ok[:1])
