r"""The widest range by branch and bound: each candidate's best row, scoring fewer rows on
every angle than scoring them all would."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from solvers.pulley.evaluate import Rows, evaluate, run_bound
from solvers.pulley.scoring import Scored, concat, score_rows, take
from solvers.pulley.search import Search

Array = NDArray[np.float64]
IntArray = NDArray[np.intp]

BOUND_STEP = 8
"""Every this many angles of a row's grid (and its last) bound the row's widest run."""

BOUND_ROUNDS = 2
"""Rounds of one row per candidate (the most promising) before the rest that may win."""


def score_bounded(
    search: Search, rows: Rows, theta: Array, need: tuple[object, object] | None, per: int
) -> Scored:
    """Widest range: each candidate's best row (of ``per`` consecutive rows), exactly as
    :func:`solvers.pulley.scoring.score_rows` on every row would pick it, scoring fewer rows
    on every angle.

    Branch and bound per candidate. :func:`solvers.pulley.grid.grid_search` picks the widest
    valid row, the first of equals, or when none is valid the row valid at the most angles:
    the largest key (valid, width) or (not valid, share of valid angles). Every row is
    evaluated on every :data:`BOUND_STEP`-th angle first. A valid run on the full grid lies between
    angles found invalid there, so :func:`solvers.pulley.evaluate.run_bound` bounds its
    width (-inf: certainly not valid); the angles not evaluated bound the share. Rows are
    then scored on every angle, the largest bound of each candidate first, until no row
    left has a bound above its candidate's best key (or equal to it and before it). Keys
    and bounds are differences (or counts over N) of the same angles, and rounded
    subtraction is monotone, so the comparisons need no tolerance. The rows left out are
    marked not valid with no valid angle, so that no pick falls on them.
    """
    K, N = len(rows), theta.shape[-1]
    G = K // per
    cols = np.unique(np.r_[np.arange(0, N, BOUND_STEP), N - 1]).astype(np.intp)
    # one grid for all rows stays one (the torque is evaluated once, not once per row)
    ev = evaluate(search.space, search.cands, rows, theta[..., cols])
    at = None if need is None else int(need[0])  # type: ignore[call-overload]
    width = run_bound(ev.ok, cols, theta, at)
    may = np.isfinite(width)
    up_tier = may.astype(np.intp).reshape(G, per)
    up_val = np.where(may, width, (ev.ok.sum(1) + (N - len(cols))) / N).reshape(G, per)
    tier = np.full((G, per), -1)  # the key of each scored row; -1: not scored
    val = np.full((G, per), -np.inf)
    where = np.full(K, -1)  # row -> its place in the scored parts
    parts: list[Scored] = []
    for rnd in range(BOUND_ROUNDS + 1):
        bt, bv, bj = (a[:, None] for a in _best_key(tier, val))
        col = np.arange(per)[None, :]
        left = (tier < 0) & (
            (up_tier > bt) | ((up_tier == bt) & ((up_val > bv) | ((up_val == bv) & (col < bj))))
        )
        if rnd < BOUND_ROUNDS:  # the most promising row of each candidate that has one
            t, _, j = _best_key(np.where(left, up_tier, -1), np.where(left, up_val, -np.inf))
            g = np.nonzero(t >= 0)[0]
            idx = g * per + j[g]
        else:
            idx = np.nonzero(left.ravel())[0]
        if not len(idx):
            break
        s = _score_of(search, rows, theta, need, idx)
        where[idx] = sum(len(p.score) for p in parts) + np.arange(len(idx))
        parts.append(s)
        ok = np.isfinite(s.score)
        tier.flat[idx] = ok
        val.flat[idx] = np.where(ok, -s.score, s.valid_share)
    s = concat(parts)
    first = np.repeat(where.reshape(G, per).max(1), per)  # a scored row of the same candidate
    out = take(s, np.where(where >= 0, where, first))
    skipped = where < 0
    out.score[skipped] = np.inf
    out.valid_share[skipped] = -1.0
    return out


def _best_key(tier: NDArray[np.intp], val: Array) -> tuple[NDArray[np.intp], Array, IntArray]:
    """Per row of (G, per) keys (tier, value): the largest and the first column holding it."""
    bt = tier.max(1)
    v = np.where(tier == bt[:, None], val, -np.inf)
    bv = v.max(1)
    bj = np.argmax((tier == bt[:, None]) & (v == bv[:, None]), 1)
    return bt, bv, bj


def _score_of(
    search: Search, rows: Rows, theta: Array, need: tuple[object, object] | None, idx: IntArray
) -> Scored:
    """Rows ``idx`` scored on every angle of their grid."""
    sub = Rows(rows.cand[idx], rows.rho[idx], rows.c[idx], rows.theta_b[idx], rows.x_b[idx])
    return score_rows(search, sub, theta if theta.ndim == 1 else theta[idx], need, refine=False)
