r"""``pulley_design``: the best spring, count, boundary state and anchor for the designer's needs.

The paper tuned its structural parameters by hand (Endo 2010, Sec. II.C: "maximized
by manually adjusting structural parameters by trial and error"). Here they are
searched (:mod:`solvers.pulley.evaluate` says which matter and why):

1. screen every (spring, count) in closed form (stroke energy, hub and radius bounds
   of a linear spring at the extreme boundary states);
2. evaluate the survivors on a grid of boundary states and anchor distances, all
   rows in one vectorized envelope evaluation per chunk (for the widest range, branch
   and bound: a row is scored on every angle only if a bound from a few angles says it
   may beat its candidate's best row, :func:`_score_bounded`);
3. refine the best by zooming the grid and bisecting the range ends;
4. design the winner with the exact envelope (:func:`solvers.pulley.synthesis.solve_envelope`)
   and verify it with the statics simulation, as every pulley design is.

Where no exact profile meets a required range, :mod:`solvers.pulley.approx` finds the
convex profile with the least worst residual torque.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from schemas.common import DesignWarning, Vec2
from schemas.pulley import Boundary, LinearSpring, PulleyProblem, PulleyResult
from schemas.pulley_design import (
    Approximation,
    Candidate,
    CatalogueSpring,
    DesignVariable,
    PulleyDesignProblem,
    PulleyDesignResult,
    Robustness,
    TradeoffRow,
)
from solvers.errors import SolverInputError
from solvers.geometry import unit
from solvers.progress import Progress, no_progress
from solvers.pulley import approx, statics
from solvers.pulley.catalogue import Candidates, candidates, single, springs_of
from solvers.pulley.evaluate import (
    CODES,
    REASONS,
    BatchLaw,
    Hardware,
    Rows,
    Space,
    clearance,
    evaluate,
    place_boundary,
    refine_ends,
    run_bound,
    runs,
    worst_tolerance_residual,
)
from solvers.pulley.profile import torque_profile
from solvers.pulley.spring import spring_law
from solvers.pulley.synthesis import REASONS as PULLEY_REASONS
from solvers.pulley.synthesis import setup_of, solve_envelope

Array = NDArray[np.float64]
IntArray = NDArray[np.intp]

ALL_REASONS = {**PULLEY_REASONS, **REASONS}
UNITS = {"widest_range": "deg", "smallest_radius": "m", "least_energy": "J",
         "most_robust": "N m"}
REFINE = 5
"""How many of the best grid rows are refined before the winner is chosen."""
COARSE_ABOVE = 64
"""Above this many screened candidates the ranking grid is coarser (10 c x 4 rho, 1 deg)."""
NEAR_MISS = 0.8
"""A candidate valid on this share of a coarse row's angles is searched again finely."""
REFINE_ROWS = 4
"""Rows of a zoom grid whose range ends are bisected."""
CHUNK_ROWS = 6000
"""Rows evaluated per vectorized call (bounds the memory of one call to a few 10 MB)."""


@dataclass(frozen=True)
class Settings:
    """Grid sizes of the search."""

    c_points: int = 24
    rho_points: int = 6
    spacing_deg: float = 0.5
    zoom_rounds: int = 12
    prune: bool = True
    """Widest range: score a row on every angle only where a bound from every
    :data:`BOUND_STEP`-th angle says it may beat its candidate's best row (the same best
    rows as scoring every row, :func:`_score_bounded`); False scores every row."""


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


@dataclass(frozen=True)
class Search:
    """What every step of one request's search reads, built once by :func:`_search_of`.

    The space (torque, sense, window, hardware), the candidates (spring x count), the
    tolerances, the anchor-distance band and the fine grid; the objective and the spring
    state are the request's.
    """

    problem: PulleyDesignProblem
    space: Space
    springs: list[CatalogueSpring]
    cands: Candidates
    required: tuple[float, float] | None  # the request's range_deg [rad]
    tols: tuple[float, float]  # relative rate and initial-tension tolerances
    rho_range: tuple[float, float]  # anchor distance [m]
    settings: Settings  # the fine grid (the ranking grid may be coarser)

    @property
    def objective(self) -> str:
        """The request's objective."""
        return self.problem.objective

    @property
    def state(self) -> str:
        """The request's spring state: 'search', 'free_length' or 'full_stroke'."""
        return self.problem.spring_state

    @property
    def widest(self) -> bool:
        """Whether the widest range is sought (the required range must then be contained)."""
        return self.problem.objective == "widest_range"


@dataclass(frozen=True)
class Grid:
    """The screening and the grid search: who passes, and each survivor's best grid row."""

    code: IntArray  # closed-form rejection per candidate (index into CODES; -1: passes)
    alive: IntArray  # the candidates that pass
    settings: Settings  # the grid the rows came from (coarser for a large catalogue)
    states: tuple[str, ...]  # the spring states searched
    per_state: list[Scored]  # one row per survivor, per state
    scored: Scored | None  # the best of them per survivor; None when none survives


def _sigma(prof_sign: float) -> float:
    return 1.0 if prof_sign >= 0 else -1.0


def _low_end_is_start(space: Space) -> bool:
    """The spring's energy T + c grows with theta when tau > 0: its low end is the start."""
    return space.sigma > 0


def make_rows(space: Space, cands: Candidates, cand: IntArray, param: Array, rho: Array,
              state: str, n_theta: int) -> tuple[Rows, Array, tuple[object, object] | None]:
    """Rows for (candidate, parameter, rho), their angle grid(s), and the columns they need.

    ``state`` 'search': ``param`` is c. 'free_length' / 'full_stroke': ``param`` is the
    angle where x = 0 (low-energy end) or x = x_max (high-energy end); with no required
    range each row gets its own grid from that angle, and the run must start there.
    """
    law = BatchLaw(cands.n[cand, None], cands.rate[cand, None], cands.tension[cand, None],
                   cands.x_max[cand, None])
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
    toward_end = (state == "free_length") == _low_end_is_start(space)
    if toward_end:
        theta = param[:, None] + (space.window[1] - param[:, None]) * u
        need = (0, 0)
    else:
        theta = space.window[0] + (param[:, None] - space.window[0]) * u
        need = (n_theta - 1, n_theta - 1)
    return rows, theta, need


def score_rows(search: Search, rows: Rows, theta: Array, need: tuple[object, object] | None,
               *, refine: bool) -> Scored:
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
        in_range = (np.arange(th.shape[1])[None, :] >= start[:, None]) & (
            np.arange(th.shape[1])[None, :] <= end[:, None]) & good[:, None]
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
    return Scored(rows, score, lo, hi, code_lo, code_hi, fail, th[k, first],
                  ev.ok.mean(1), largest, peak, worst, np.zeros(K))


def screen(space: Space, cands: Candidates, state: str) -> IntArray:
    """Closed-form rejections of a linear spring for a required range (-1: passes).

    Along the range :math:`F^2 = (nF_0)^2 + 2 n k (T + c)` grows with c, so the largest
    moment arm :math:`|\\tau| / F` of any boundary state is at the least c, the smallest at
    the largest c: the hub, the anchor distance and the largest radius (:math:`|q| \\ge
    |r|`) bound them.
    """
    code = np.full(len(cands), -1)
    need = space.required or space.contain
    if need is None:
        return code
    a, b = need
    th = np.linspace(a, b, 181)
    t = space.work(th)
    tau = np.abs(space.profile(th))
    emax = cands.energy_max
    code[(t.max() - t.min()) > emax * (1 + 1e-12)] = CODES.index("stroke_energy")
    c_lo, c_hi = -t.min() + 0 * emax, emax - t.max()
    if space.required is not None and state == "free_length":
        c_hi = c_lo
    elif space.required is not None and state == "full_stroke":
        c_lo = c_hi
    n, k, f0 = cands.n[:, None], cands.rate[:, None], cands.tension[:, None]
    with np.errstate(invalid="ignore"):
        # eq. (2) integrated for a linear spring (step 2): F^2 = (n F0)^2 + 2 n k (T + c)
        f_min = np.sqrt((n * f0) ** 2 + 2 * n * k * np.maximum(t + c_lo[:, None], 0))
        f_max = np.sqrt((n * f0) ** 2 + 2 * n * k * np.maximum(t + c_hi[:, None], 0))
        r_big = tau / f_min  # eq. (2)
        r_small = tau / f_max
    hw = space.hardware
    free = code < 0
    code[free & np.any(r_big < hw.hub, 1)] = CODES.index("hub")
    free = code < 0
    code[free & np.any(r_small > hw.max_radius, 1)] = CODES.index("max_radius")
    return code


def grid_search(search: Search, sel: IntArray, state: str, st: Settings, progress: Progress,
                frac: tuple[float, float]) -> Scored:
    """The best row on grid ``st`` of every selected candidate (one row per candidate)."""
    space, cands, rho_range = search.space, search.cands, search.rho_range
    C = _grid_size(space, state, len(sel), st)
    R = st.rho_points if rho_range[1] > rho_range[0] else 1
    rhos = np.geomspace(*rho_range, R)
    w0, w1 = space.required if space.required is not None else space.window
    n_theta = int(np.clip(np.ceil(np.rad2deg(w1 - w0) / st.spacing_deg) + 1, 16, 2000))
    per = C * R
    chunk = max(CHUNK_ROWS // per, 1)
    best: list[Scored] = []
    for i0 in range(0, len(sel), chunk):
        part = sel[i0:i0 + chunk]
        cand = np.repeat(part, per)
        param = _params(space, cands, part, state, C).ravel()
        rho = np.broadcast_to(rhos, (len(part), C, R)).ravel()
        param = np.repeat(param, R)
        rows, theta, need = make_rows(space, cands, cand, param, rho, state, n_theta)
        full = np.ones(len(rows), dtype=bool)
        pre: Scored | None = None
        if space.required is not None and n_theta > 3 * COARSE_ANGLES:
            # a required range is met only where every grid angle is: a row that fails on
            # a subset of those angles fails on all of them, and keeps the subset's score
            coarse = theta[np.unique(np.linspace(0, n_theta - 1, COARSE_ANGLES).round()
                                     .astype(int))]
            pre = score_rows(search, rows, coarse, (0, len(coarse) - 1), refine=False)
            pre.param = param
            full = np.isfinite(pre.score)
        if search.widest and st.prune:
            s = _score_bounded(search, rows, theta, need, per)
        else:
            s = _score_some(search, rows, theta, need, full, pre)
        s.param = param
        # keep per candidate the best row; if none is feasible, the one nearest to it
        key = np.where(np.isfinite(s.score), s.score, np.inf).reshape(len(part), per)
        share = s.valid_share.reshape(len(part), per)
        pick = np.where(np.isfinite(key).any(1), np.argmin(key, 1), np.argmax(share, 1))
        best.append(_take(s, np.arange(len(part)) * per + pick))
        progress(frac[0] + (frac[1] - frac[0]) * min(i0 + chunk, len(sel)) / len(sel),
                 "grid search")
    return _concat(best)


COARSE_ANGLES = 12
"""Angles of the pre-screen of a required range (a subset of the search grid's angles).
Most rows of a large catalogue fail on it (86 % of the candidates of the 1,300-spring
benchmark are infeasible); their share of valid angles is then the subset's."""


def _score_some(search: Search, rows: Rows, theta: Array, need: tuple[object, object] | None,
                full: NDArray[np.bool_], pre: Scored | None) -> Scored:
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
    return _take(_concat([pre, fine]), order)


BOUND_STEP = 8
"""Every this many angles of a row's grid (and its last) bound the row's widest run."""
BOUND_ROUNDS = 2
"""Rounds of one row per candidate (the most promising) before the rest that may win."""


def _score_bounded(search: Search, rows: Rows, theta: Array, need: tuple[object, object] | None,
                   per: int) -> Scored:
    """Widest range: each candidate's best row (of ``per`` consecutive rows), exactly as
    :func:`score_rows` on every row would pick it, scoring fewer rows on every angle.

    Branch and bound per candidate. :func:`grid_search` picks the widest valid row, the
    first of equals, or when none is valid the row valid at the most angles: the largest
    key (valid, width) or (not valid, share of valid angles). Every row is evaluated on
    every :data:`BOUND_STEP`-th angle first. A valid run on the full grid lies between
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
        left = (tier < 0) & ((up_tier > bt) | ((up_tier == bt) & (
            (up_val > bv) | ((up_val == bv) & (col < bj)))))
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
    s = _concat(parts)
    first = np.repeat(where.reshape(G, per).max(1), per)  # a scored row of the same candidate
    out = _take(s, np.where(where >= 0, where, first))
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


def _score_of(search: Search, rows: Rows, theta: Array, need: tuple[object, object] | None,
              idx: IntArray) -> Scored:
    """Rows ``idx`` scored on every angle of their grid."""
    sub = Rows(rows.cand[idx], rows.rho[idx], rows.c[idx], rows.theta_b[idx], rows.x_b[idx])
    return score_rows(search, sub, theta if theta.ndim == 1 else theta[idx], need, refine=False)


def _grid_size(space: Space, state: str, n_candidates: int, st: Settings) -> int:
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


def _params(space: Space, cands: Candidates, part: IntArray, state: str, C: int) -> Array:
    """Grid of the searched parameter per candidate (len(part), C)."""
    emax = cands.energy_max[part]
    if state == "search":
        c_lo, c_hi = space.c_bounds(emax)
        return c_lo[:, None] + (c_hi - c_lo)[:, None] * np.linspace(0, 1, C)[None, :]
    if space.required is not None:
        a, b = space.required
        low_end = a if _low_end_is_start(space) else b
        high_end = b if _low_end_is_start(space) else a
        ang = low_end if state == "free_length" else high_end
        return np.full((len(part), 1), ang)
    w0, w1 = space.window
    return np.broadcast_to(np.linspace(w0, w1, C + 2)[1:-1], (len(part), C)).copy()


def _take(s: Scored, i: IntArray) -> Scored:
    r = s.rows
    rows = Rows(r.cand[i], r.rho[i], r.c[i], r.theta_b[i], r.x_b[i])
    return Scored(rows, *(getattr(s, f)[i] for f in (
        "score", "lo", "hi", "code_lo", "code_hi", "fail", "fail_theta", "valid_share",
        "largest_radius", "peak_energy", "worst_residual", "param")))


def _concat(parts: list[Scored]) -> Scored:
    rows = Rows(*(np.concatenate([getattr(p.rows, f) for p in parts])
                  for f in ("cand", "rho", "c", "theta_b", "x_b")))
    return Scored(rows, *(np.concatenate([getattr(p, f) for p in parts]) for f in (
        "score", "lo", "hi", "code_lo", "code_hi", "fail", "fail_theta", "valid_share",
        "largest_radius", "peak_energy", "worst_residual", "param")))


def zoom(search: Search, best: Scored, state: str, grid: Settings, n_candidates: int) -> Scored:
    """Refine one candidate's best row: a local 7 x 5 grid, halved each round, ends bisected.

    The first step is that of ``grid``, where the row came from (``n_candidates`` rows
    were ranked on it); the angles are twice as fine as the search's own grid.
    """
    space, cands, st = search.space, search.cands, search.settings
    cur = best
    emax = float(cands.energy_max[best.rows.cand[0]])
    if state == "search":
        c_lo, c_hi = (float(v[0]) for v in space.c_bounds(np.array([emax])))
        p_lo, p_hi = c_lo, c_hi
    else:
        p_lo, p_hi = space.window
    g = grid  # start at the resolution of the grid the row came from
    C = _grid_size(space, state, n_candidates, g)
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
            cur = _take(s, np.array([i]))
        step_p *= 0.5
        step_r *= 0.5
    return cur


def _rescore(search: Search, s: Scored, state: str, n_theta: int) -> Scored:
    rows, theta, need = make_rows(search.space, search.cands, s.rows.cand, s.param, s.rows.rho,
                                  state, n_theta)
    out = score_rows(search, rows, theta, need, refine=True)
    out.param = s.param
    return out


def _reason(code: int, theta: float) -> str:
    name = CODES[code] if code >= 0 else "none"
    return f"{ALL_REASONS[name]} (at theta = {np.rad2deg(theta):.4g} deg)"


# --------------------------------------------------------------------------- final design


def design_problem(problem: PulleyDesignProblem, spring: CatalogueSpring, n: int, rho: float,
                   c: float, rng: tuple[float, float], beta_deg: float) -> PulleyProblem:
    """The `pulley` request of a found design: boundary at mid-range, x from the energy T + c."""
    prof = torque_profile(problem.torque, problem.gravity)
    mid = 0.5 * (rng[0] + rng[1])
    law = spring_law(LinearSpring(type="linear", rate=spring.rate,
                                  initial_tension=spring.initial_tension,
                                  max_extension=spring.max_extension), n)
    e = c + float(prof(np.array(mid), -1))  # eq. (2) integrated: E = T + c
    x = float(np.clip(law.extension(np.array(np.clip(e, 0, law.energy_max))), 0,
                      spring.max_extension))
    anchor = rho * unit(np.deg2rad(beta_deg))
    return PulleyProblem(
        type="pulley", torque=problem.torque, gravity=problem.gravity,
        range_deg=[float(np.rad2deg(rng[0])), float(np.rad2deg(rng[1]))],
        spring=LinearSpring(type="linear", rate=spring.rate,
                            initial_tension=spring.initial_tension,
                            max_extension=spring.max_extension),
        springs_in_parallel=n,
        anchor=Vec2(x=float(anchor[0]), y=float(anchor[1])),
        boundary=Boundary(theta_deg=float(np.rad2deg(mid)), extension=x),
        points=problem.points, cable_thickness=problem.cable_thickness,
        tolerance=problem.tolerance)


def tolerance_residual(pp: PulleyProblem, res: PulleyResult, rate_tol: float,
                       tension_tol: float, *, samples: int = 800) -> tuple[float, float]:
    """Worst residual [N m] and its fraction of max |tau| by the statics simulation, with the
    rate and initial tension moved to each corner of their tolerance box."""
    setup = setup_of(pp)
    th = np.deg2rad(np.array(res.samples.theta_deg))
    t = np.linspace(th[0], th[-1], samples + 1)
    mid = 0.5 * (t[1:] + t[:-1])
    tau = setup.profile(mid)
    n = pp.springs_in_parallel
    assert isinstance(pp.spring, LinearSpring)
    worst = 0.0
    for dk in (-rate_tol, rate_tol):
        for df in (-tension_tol, tension_tol):
            k = pp.spring.rate * (1 + dk)
            f0 = pp.spring.initial_tension * (1 + df)
            law = spring_law(LinearSpring(type="linear", rate=k, initial_tension=f0,
                                          max_extension=pp.spring.max_extension), n)
            torque, _ = statics.spring_torque(
                np.array(res.pitch_curve), setup.anchor, mid, setup.sigma,
                (setup.theta_b, setup.x_b), law.force)
            worst = max(worst, float(np.max(np.abs(torque - tau))))
    return worst, worst / float(np.max(np.abs(tau)))


def _variables(problem: PulleyDesignProblem, pp: PulleyProblem | None,
               state: str, clearance_deg: float | None) -> list[DesignVariable]:
    b = pp.boundary if pp is not None else None
    rho = float(np.hypot(pp.anchor.x, pp.anchor.y)) if pp is not None else None
    beta = float(np.rad2deg(np.arctan2(pp.anchor.y, pp.anchor.x))) if pp is not None else None
    return [
        DesignVariable(
            name="boundary state", role="given" if state != "search" else "matters",
            value=None if b is None else b.extension, unit="m",
            why="E(x(theta)) = T(theta) + c: the one constant c sets where the spring goes "
                "slack or overstretches and the force level F = sqrt((n F0)^2 + 2 n k E), hence "
                "r = tau / F and the convexity" + ("" if b is None else
                f"; reported as the extension at theta = {b.theta_deg:.4g} deg")),
        DesignVariable(
            name="anchor distance", role="matters", value=rho, unit="m",
            why="|r| < rho (a tangent exists), phi' = 1 + r'/sqrt(rho^2 - r^2) > 0 (the anchor "
                "lies beyond the tangent point), and the curvature and size of the pitch curve"),
        DesignVariable(
            name="spring", role="matters" if problem.catalogue is not None else "given",
            value=None, why="k, F0 and x_max set the stroke energy and the force along the range"),
        DesignVariable(
            name="springs in parallel",
            role="matters" if problem.max_springs_in_parallel > 1 else "given",
            value=None if pp is None else pp.springs_in_parallel,
            why="n multiplies k and F0: more force, a smaller moment arm, more stroke energy"),
        DesignVariable(
            name="anchor direction", role="free", value=beta, unit="deg",
            why="phi = beta0 + theta - sigma arccos(h / rho): it turns the pitch curve rigidly "
                "and changes no margin; chosen within anchor.direction_deg farthest from the "
                "arm" + ("" if clearance_deg is None else
                         f" (clearance {clearance_deg:.4g} deg)")),
    ]


def _tradeoff(search: Search, cand: int, top: float) -> list[TradeoffRow]:
    """Widest range within the window per cap on the largest radius, up to ``top`` [m].

    One grid of boundary states (c, slack start, full-stroke end) and anchor distances
    for the chosen spring and count; each cap keeps the longest valid run under it.
    """
    space, cands, rho_range = search.space, search.cands, search.rho_range
    rows_n, st = search.problem.tradeoff_rows, search.settings
    wide = Space(space.profile, space.sigma, space.window, Hardware(
        space.hardware.hub, np.inf, space.hardware.spring_fit, space.hardware.half_thickness))
    R = st.rho_points if rho_range[1] > rho_range[0] else 1
    rhos = np.geomspace(*rho_range, R)
    n_theta = int(np.clip(np.ceil(np.rad2deg(space.window[1] - space.window[0])
                                  / st.spacing_deg) + 1, 16, 2000))
    evs = []
    for state in ("search", "free_length", "full_stroke"):
        C = _grid_size(wide, state, 1, st)
        param = _params(wide, cands, np.array([cand]), state, C)[0]
        pp, rr = (v.ravel() for v in np.meshgrid(param, rhos, indexing="ij"))
        rows, theta, need = make_rows(wide, cands, np.full(len(pp), cand), pp, rr, state, n_theta)
        evs.append((rows, np.broadcast_to(theta, (len(rows), n_theta)), need,
                    evaluate(wide, cands, rows, theta)))
    radii = np.concatenate([np.where(ev.ok, ev.radius, np.inf).min(1) for *_, ev in evs])
    bottom = float(np.min(radii))
    if not np.isfinite(bottom) or top <= bottom:
        return []
    out: list[TradeoffRow] = []
    for cap in np.geomspace(bottom, top, rows_n + 1)[1:]:
        best: tuple[float, float, float, float, float] | None = None
        for rows, th, need, ev in evs:
            ok = ev.ok & (ev.radius <= cap)
            s0, e0, length = runs(ok, need)  # type: ignore[arg-type]
            k = np.arange(len(rows))
            width = np.where(length > 1, th[k, e0] - th[k, s0], 0.0)
            i = int(np.argmax(width))
            if width[i] > 0 and (best is None or width[i] > best[0]):
                best = (float(width[i]), float(th[i, s0[i]]), float(th[i, e0[i]]),
                        float(rows.rho[i]), float(np.max(ev.radius[i, s0[i]:e0[i] + 1])))
        if out and out[-1].width_deg > (best[0] if best is not None else 0.0) * 180 / np.pi:
            out.append(out[-1].model_copy(update={"max_radius": float(cap)}))  # still fits
        elif best is None:
            out.append(TradeoffRow(max_radius=float(cap), range_deg=None, width_deg=0.0))
        else:
            out.append(TradeoffRow(max_radius=float(cap),
                                   range_deg=[float(np.rad2deg(best[1])),
                                              float(np.rad2deg(best[2]))],
                                   width_deg=float(np.rad2deg(best[0])),
                                   anchor_distance=best[3], largest_radius=best[4]))
    return out


def solve_pulley_design(problem: PulleyDesignProblem, *, progress: Progress = no_progress,
                        settings: Settings | None = None) -> PulleyDesignResult:
    r"""Search spring, count, boundary state and anchor distance; design and verify the best.

    The paper tuned these parameters by hand (Sec. II.C of [1]_). Here every (spring,
    count) is screened in closed form, the survivors are evaluated on a grid of boundary
    states c and anchor distances :math:`\rho`, the best few are zoomed, and the winner is
    designed by the exact envelope and verified by the statics simulation. The boundary
    state is the one constant of the integrated balance, eq. (2) of [1]_ with
    :math:`r = dx/d\theta`:

    .. math:: F(x)\, r = \tau(\theta) \iff E(x(\theta)) = T(\theta) + c, \qquad
              T(\theta) = \int \tau\, d\theta

    Parameters
    ----------
    problem : PulleyDesignProblem
        Torque, required range (or none: the widest), spring or catalogue, hardware limits.
    progress : Progress, optional
        Called with the fraction done and the stage (screening, grid search, refining, ...).
    settings : Settings, optional
        Grid sizes of the search; default :class:`Settings`.

    Returns
    -------
    PulleyDesignResult
        The best design as a full ``pulley`` result (statics-verified), the variables that
        matter and the free ones, the range-radius trade-off, every candidate ranked with
        the reason each rejected one fails, the robustness under the tolerances, and, where
        no exact profile meets the required range, the convex best approximation.

    References
    ----------
    .. [1] G. Endo, H. Yamada, A. Yajima, M. Ogata, S. Hirose, "A Passive Weight
       Compensation Mechanism with a Non-Circular Pulley and a Spring", IEEE ICRA, 2010.
    """
    search = _search_of(problem, settings or Settings())
    progress(0.0, "screening")
    grid = _screen_and_grid(search, progress)
    result = _ranked(search, grid)
    progress(0.7, "refining")
    for best, state in _zoomed(search, grid):  # the best that designs and verifies
        # the most compact anchor that keeps the objective, else the zoomed row itself
        for row in (compact_anchor(search, best, state), best):
            designed = _exact_design(search, row, result, progress)
            if designed is not None:
                progress(1.0, "done")
                return _coded(problem, designed)
    result = _no_exact_design(search, grid, result, progress)
    progress(1.0, "done")
    return _coded(problem, result)


# --------------------------------------------------------------------------- the steps


def _search_of(problem: PulleyDesignProblem, st: Settings) -> Search:
    """Setup: the request in SI and radians, its candidates, and the space they are searched in."""
    prof = torque_profile(problem.torque, problem.gravity)
    w_deg = problem.window_deg()
    window = (float(np.deg2rad(w_deg[0])), float(np.deg2rad(w_deg[1])))
    required = None if problem.range_deg is None else (
        float(np.deg2rad(problem.range_deg[0])), float(np.deg2rad(problem.range_deg[1])))
    ref = required or window
    sigma = _sigma(float(prof(np.array(0.5 * (ref[0] + ref[1])))))
    springs = (springs_of(problem.catalogue) if problem.catalogue is not None
               else [single(problem.spring, problem.spring_free_length)])  # type: ignore[arg-type]
    if problem.exclude_examples:
        springs = [s for s in springs if not s.example]
        if not springs:
            raise SolverInputError("every spring of the catalogue is an invented example; "
                                   "exclude_examples leaves none", field="exclude_examples")
    cands = candidates(springs, problem.max_springs_in_parallel)
    hw = Hardware(problem.hub_radius, problem.max_radius or np.inf, problem.spring_on_cable,
                  0.5 * problem.cable_thickness)
    widest = problem.objective == "widest_range"
    space = Space(prof, sigma, (window[0], window[1]), hw,
                  None if widest else required, required if widest else None)
    tols = (problem.rate_tolerance or 0.0,
            problem.tension_tolerance if problem.tension_tolerance is not None else 0.0)
    rho_range = (problem.anchor.distance[0], problem.anchor.distance[1])
    return Search(problem, space, springs, cands, required, tols, rho_range, st)


def _screen_and_grid(search: Search, progress: Progress) -> Grid:
    """Screening in closed form, then the grid search of the survivors in each spring state."""
    st = search.settings
    code = screen(search.space, search.cands, search.state)
    alive = np.nonzero(code < 0)[0]
    # a large catalogue is ranked on a coarser grid; the best rows are refined finely
    grid_st = st if len(alive) <= COARSE_ABOVE else replace(
        st, c_points=10, rho_points=4, spacing_deg=2 * st.spacing_deg)
    # the widest range often ends where the spring is slack or at full stroke: try those too
    states = (("search", "free_length", "full_stroke")
              if search.state == "search" and search.widest and len(alive) else (search.state,))
    scored: Scored | None = None
    per_state: list[Scored] = []
    for q, st_name in enumerate(states):
        f0, f1 = 0.05 + 0.65 * q / len(states), 0.05 + 0.65 * (q + 1) / len(states)
        s_q = grid_search(search, alive, st_name, grid_st, progress,
                          (f0, f1)) if len(alive) else None
        if s_q is None:
            continue
        if grid_st is not st:  # near misses of the coarse grid get the fine one
            s_q = _near_misses_refined(search, alive, st_name, s_q, f1)
        per_state.append(s_q)
        scored = s_q if scored is None else _better_of(scored, s_q)
    return Grid(code, alive, grid_st, states, per_state, scored)


def _near_misses_refined(search: Search, alive: IntArray, state: str, s_q: Scored,
                         frac: float) -> Scored:
    """Survivors valid on most of a coarse row, searched again on the fine grid if better."""
    near = np.nonzero(~np.isfinite(s_q.score) & (s_q.valid_share >= NEAR_MISS))[0]
    if not len(near):
        return s_q
    fine = grid_search(search, alive[near], state, search.settings, no_progress, (frac, frac))
    better_fine = fine.score < s_q.score[near]
    idx = np.arange(len(alive))
    idx[near[better_fine]] = len(alive) + np.nonzero(better_fine)[0]
    return _take(_concat([s_q, fine]), idx)


def _better_of(a: Scored, b: Scored) -> Scored:
    """Per candidate, the row of ``b`` where it scores better than ``a``'s, else ``a``'s."""
    n = len(a.score)
    pick = np.where(b.score < a.score, np.arange(n) + n, np.arange(n))
    return _take(_concat([a, b]), pick)


NOTES = (
    "the energy used over a range is the work of the torque, whatever the design; "
    "'least_energy' minimizes the peak energy stored in the springs",
    "candidates are ranked on the search grid; the winner is refined and designed exactly",
)


def _ranked(search: Search, grid: Grid) -> PulleyDesignResult:
    """Ranking: every candidate by its grid score; rejected ones keep their reason.

    The result is not yet feasible: the exact design (or the approximation) completes it.
    """
    entries = [(np.inf, _screened_out(search, grid, i)) for i in np.nonzero(grid.code >= 0)[0]]
    if grid.scored is not None:
        entries += [_graded(search, grid.scored, j, grid.alive[j]) for j in range(len(grid.alive))]
    entries.sort(key=lambda e: (e[0], e[1].part_number, e[1].springs_in_parallel))
    objective = search.objective
    return PulleyDesignResult(feasible=False, objective=objective,
                              objective_unit=UNITS[objective], candidates=[e[1] for e in entries],
                              notes=list(NOTES))


def _screened_out(search: Search, grid: Grid, i: np.intp) -> Candidate:
    """Candidate ``i``, rejected in closed form."""
    s = search.springs[search.cands.index[i]]
    code = CODES[grid.code[i]]
    return Candidate(
        part_number=s.part_number, springs_in_parallel=int(search.cands.n[i]), example=s.example,
        feasible=False, condition=code,
        reason=ALL_REASONS[code] + " (for every boundary state; closed form)")


def _graded(search: Search, scored: Scored, j: int, i: np.intp) -> tuple[float, Candidate]:
    """Survivor ``i`` (row ``j`` of ``scored``) with its score and what its best row reaches."""
    s = search.springs[search.cands.index[i]]
    ok = bool(np.isfinite(scored.score[j]))
    tols = search.tols
    return (float(scored.score[j]), Candidate(
        part_number=s.part_number, springs_in_parallel=int(search.cands.n[i]),
        example=s.example, feasible=ok,
        condition=None if ok else CODES[scored.fail[j]],
        reason=None if ok else _reason(int(scored.fail[j]), float(scored.fail_theta[j])),
        objective_value=_objective_value(search.objective, float(scored.score[j])) if ok
        else None,
        range_deg=None if not ok else [float(np.rad2deg(scored.lo[j])),
                                        float(np.rad2deg(scored.hi[j]))],
        anchor_distance=float(scored.rows.rho[j]) if ok else None,
        largest_radius=float(scored.largest_radius[j]) if ok else None,
        peak_energy=float(scored.peak_energy[j]) if ok else None,
        worst_residual=float(scored.worst_residual[j]) if ok and tols[0] + tols[1] > 0
        else None))


def _zoomed(search: Search, grid: Grid) -> list[tuple[Scored, str]]:
    """Zoom: the few best (candidate, state) pairs of the grid refined, best first.

    The grid may misorder them, so several are refined before one is chosen.
    """
    n = len(grid.alive)
    pairs = sorted(((float(s_q.score[j]), q, j) for q, s_q in enumerate(grid.per_state)
                    for j in range(n) if np.isfinite(s_q.score[j])))[:REFINE]
    zoomed = [(zoom(search, _take(grid.per_state[q], np.array([j])), grid.states[q],
                    grid.settings, n), grid.states[q]) for _, q, j in pairs]
    zoomed.sort(key=lambda z: float(z[0].score[0]))
    return zoomed


COMPACT_TOLERANCE = 1e-3
"""Share of the objective a more compact anchor may give up (0.1 %): below the grid's own
resolution, so it does not change which design is best."""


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
    w0, w1 = (search.space.required if search.space.required is not None
              else search.space.window)
    n_theta = int(np.clip(np.ceil(np.rad2deg(w1 - w0) / (0.5 * search.settings.spacing_deg))
                          + 1, 16, 4000))
    pp = np.full(points, best.param[0])
    rows, theta, need = make_rows(search.space, search.cands, np.full(points, best.rows.cand[0]),
                                  pp, rr, state, n_theta)
    s = score_rows(search, rows, theta, need, refine=True)
    s.param = pp
    slack = COMPACT_TOLERANCE * max(abs(float(best.score[0])), 1e-12)
    ok = np.nonzero(np.isfinite(s.score) & (s.score <= best.score[0] + slack))[0]
    return best if not len(ok) else _take(s, ok[:1])


def _exact_design(search: Search, best: Scored, result: PulleyDesignResult,
                  progress: Progress) -> PulleyDesignResult | None:
    """Exact design: the zoomed row designed by the envelope and verified by statics, with
    its robustness and trade-off; None when it fails to design."""
    if not np.isfinite(best.score[0]):
        return None
    problem, cands = search.problem, search.cands
    i_best = int(best.rows.cand[0])
    spring = search.springs[int(cands.index[i_best])]
    n = int(cands.n[i_best])
    lo, hi = float(best.lo[0]), float(best.hi[0])
    rng: tuple[float, float]
    if search.widest or search.required is None:
        shrink = min(1e-6, 0.01 * (hi - lo))
        rng = (lo + shrink, hi - shrink)
    else:
        rng = search.required
    beta, gap = clearance(rng, (problem.anchor.direction_deg[0],
                                problem.anchor.direction_deg[1]))
    pp = design_problem(problem, spring, n, float(best.rows.rho[0]), float(best.rows.c[0]),
                        rng, beta)
    progress(0.8, "exact design and statics verification")
    res = solve_envelope(pp)
    if not res.feasible:
        return None
    failed = _hardware_check(problem, res)
    value = _objective_value(search.objective, float(best.score[0]))
    invented = problem.catalogue is not None and spring.example
    result = result.model_copy(update={
        "feasible": failed is None, "reason": failed, "verification": res.verification,
        "objective_value": value, "design": res, "design_problem": pp,
        "part_number": spring.part_number if problem.catalogue is not None else None,
        "example_choice": invented,
        "warnings": [*result.warnings, *([_example_warning(result, spring)] if invented
                                         else [])],
        "springs_in_parallel": n, "anchor_direction_deg": beta, "anchor_clearance_deg": gap,
        "min_moment_arm": float(min(res.samples.moment_arm)),
        "peak_energy": float(best.peak_energy[0]),
        "variables": _variables(problem, pp, search.state, gap)})
    if problem.rate_tolerance is not None:
        result.robustness = _robustness(search, pp, res)
    progress(0.9, "trade-off")
    result.tradeoff = _tradeoff_of_design(search, i_best, pp, res)
    return result


def _example_warning(result: PulleyDesignResult, spring: CatalogueSpring) -> DesignWarning:
    """The chosen spring is invented: say so, and name the best real part the ranking found."""
    real = next((c for c in result.candidates if c.feasible and not c.example), None)
    tail = (f"; the best real part on the search grid is {real.part_number} x "
            f"{real.springs_in_parallel}" if real is not None else
            "; no real part of the catalogue was feasible on the search grid")
    return DesignWarning(
        code="example_part",
        message=f"the chosen spring {spring.part_number} is an invented example of the "
                f"catalogue, not a part that can be bought{tail}; set exclude_examples to "
                "choose among real parts only")


def _robustness(search: Search, pp: PulleyProblem, res: PulleyResult) -> Robustness:
    """Robustness: the designed pulley's statics at the corners of the tolerance box."""
    worst, frac = tolerance_residual(pp, res, *search.tols)
    return Robustness(
        rate_tolerance=search.tols[0], tension_tolerance=search.tols[1],
        worst_residual_abs=worst, worst_residual=frac,
        method="statics simulation of the designed pulley with the spring rate and "
               "initial tension at each corner of their tolerance box")


def _tradeoff_of_design(search: Search, cand: int, pp: PulleyProblem, res: PulleyResult
                        ) -> list[TradeoffRow]:
    """Trade-off: the search's table for the chosen spring, with the exact design as the row
    of its own size (the grid only approaches it)."""
    top = max(float(res.max_radius or 0.0), 1e-9)
    cap = search.problem.max_radius
    table = _tradeoff(search, cand, top if cap is None else cap)
    designed = res.designed_range_deg or [0.0, 0.0]
    width = designed[1] - designed[0]
    return [
        row if row.width_deg >= width or row.max_radius < top else TradeoffRow(
            max_radius=row.max_radius, range_deg=designed, width_deg=width,
            anchor_distance=float(np.hypot(pp.anchor.x, pp.anchor.y)), largest_radius=top)
        for row in table]


def _no_exact_design(search: Search, grid: Grid, result: PulleyDesignResult,
                     progress: Progress) -> PulleyDesignResult:
    """No exact design: say why, and approximate where a range is required."""
    problem, ranked = search.problem, result.candidates
    why = ("no spring and count meets the requirement exactly (see candidates)"
           if problem.catalogue is not None else
           (ranked[0].reason if ranked and ranked[0].reason else
            "no exact design verified on the search grid"))
    result = result.model_copy(update={"reason": why,
                                       "variables": _variables(problem, None, search.state,
                                                               None)})
    if search.required is None or not problem.approximate:
        return result
    progress(0.8, "convex best approximation")
    app = _approximation(search, search.required, grid.scored)
    return result.model_copy(update={
        "approximation": app, "verification": app.verification,
        "springs_in_parallel": app.springs_in_parallel,
        "notes": [*result.notes, "no exact profile meets range_deg; the approximation is the "
                                 "convex profile with the least worst residual torque"]})


def _approximation(search: Search, required: tuple[float, float], scored: Scored | None
                   ) -> Approximation:
    """Approximation: the convex best profile for the candidate that came closest."""
    problem, cands = search.problem, search.cands
    closest = _nearest(scored) if scored is not None else None
    if scored is not None and closest is not None:
        i_near, rho = int(scored.rows.cand[closest]), float(scored.rows.rho[closest])
    else:
        i_near, rho = int(np.argmax(cands.energy_max)), search.rho_range[1]
    spring = search.springs[int(cands.index[i_near])]
    beta, _ = clearance(required, (problem.anchor.direction_deg[0],
                                   problem.anchor.direction_deg[1]))
    law = spring_law(LinearSpring(type="linear", rate=spring.rate,
                                  initial_tension=spring.initial_tension,
                                  max_extension=spring.max_extension), int(cands.n[i_near]))
    ap = approx.best_convex(
        approx.Spec(search.space.profile, law, rho=rho, beta0=float(np.deg2rad(beta)),
                    sigma=search.space.sigma, rng=required, hub=problem.hub_radius,
                    max_radius=problem.max_radius, half_thickness=0.5 * problem.cable_thickness),
        points=problem.approximation_points, tolerance=problem.tolerance)
    return approx.to_schema(ap, part_number=spring.part_number if problem.catalogue else None)


def _nearest(scored: Scored) -> int | None:
    """The screened candidate that came closest (largest share of valid grid angles)."""
    if len(scored.score) == 0:
        return None
    return int(np.argmax(scored.valid_share))


def _objective_value(objective: str, score: float) -> float:
    return float(np.rad2deg(-score)) if objective == "widest_range" else score


def _hardware_check(problem: PulleyDesignProblem, res: PulleyResult) -> str | None:
    """Re-check the hardware limits on the exact design (the search saw them on its grid)."""
    if min(res.samples.moment_arm) < problem.hub_radius * (1 - 1e-9):
        return REASONS["hub"] + " (exact design)"
    if problem.max_radius is not None and (res.max_radius or 0) > problem.max_radius * (1 + 1e-6):
        return REASONS["max_radius"] + " (exact design)"
    return None


def _coded(problem: PulleyDesignProblem, result: PulleyDesignResult) -> PulleyDesignResult:
    """The result with its ``code`` (a key of :data:`ALL_REASONS`; null when feasible):
    ``hub`` or ``max_radius`` when the exact design breaks that limit, ``no_exact_design``
    when no candidate designs (each candidate's ``condition`` says why)."""
    if result.feasible:
        code = None
    elif result.design is not None:
        low = result.min_moment_arm is not None and (
            result.min_moment_arm < problem.hub_radius * (1 - 1e-9))
        code = "hub" if low else "max_radius"
    else:
        code = "no_exact_design"
    return result.model_copy(update={"code": code})
