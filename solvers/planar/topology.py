r"""Admissible spring configuration matrices (Lin 2012, Sec. III-V).

The minimum number of springs is :math:`N^* = \lceil n(n-1)/4 \rceil` (eq. 19). A matrix
:math:`\Lambda` with :math:`N^*` springs, one at most per pair, is admissible when

- C1: :math:`\lambda_{1n} = 1`; C2: :math:`\lambda_{2n} = 1` (n > 2);
- C3 (row :math:`u^*`, eq. 20): :math:`4\,\mathrm{out}(u^*) + 2\,\mathrm{span}(u^*) \ge 2(n - u^*)`;
- C4 (column :math:`v^*`): :math:`4\,\mathrm{in}(v^*) + 2\,\mathrm{span}(v^*) \ge 2(v^* - 1)`;
- C5 (eq. 30): the superdiagonal holds 0 springs when :math:`n(n-1)/4` is an integer, else 1;

where out(w) and in(w) count springs leaving and entering link w and span(w) the springs
passing over it (u* < w < v*). Ranked by the robustness index R (eq. 33), lowest first.

Matrices are built row by row, and every condition is applied as soon as the rows
it depends on are complete: out(w) and span(w) are final with row w, in(w+1) and
span(w+1) with row w too. The search is depth first over rows, vectorized over the
partial matrices of a batch, so that n = 9 (4.3 million matrices) is listed in seconds.

A page is found without listing the matrices (:mod:`solvers.planar.topology_paging`:
the counts by R and the page's matrices from the graph of row states; n = 9 in 0.3 s
and 15 MB from a cold start). The whole list, :func:`ranked`, is one sorted key per
matrix (R << 40 | mask), built once per process in small batches (issue 17: it was
the only way to a page, 8.5-16 s and 480 MB at n = 9; now the independent route the
pages are tested against).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass
from functools import lru_cache
from itertools import chain, combinations, islice

import numpy as np
from numpy.typing import NDArray

from schemas.planar import PlanarConfiguration, PlanarTopologyProblem, PlanarTopologyResult
from solvers.errors import SolverLimitError
from solvers.planar.arm import Pairs
from solvers.progress import Progress, no_progress
from solvers.verify import residual_verification

BATCH = 200_000
"""Partial matrices expanded together; bounds the memory of one level of the search."""

MAX_TOTAL = 20_000_000
"""Most admissible matrices enumerated (n = 9 has 4.3 million)."""

REASONS = {
    "too_many": "n is beyond the arm sizes whose admissible matrices are listed.",
}
"""Outcome code -> sentence (a ``planar_topology`` result's ``code``; null when listed)."""

COUNTER = np.int16
"""Dtype of the spring counts, spans and R of partial matrices (all < 200 up to n = 9):
a quarter of int64's memory in the row expansions."""

LISTED_UP_TO = 9
"""Largest n whose admissible matrices are listed (n = 10 has of the order of 1e9)."""


def minimum_springs(n: int) -> int:
    r""":math:`N^* = \lceil n(n-1)/4 \rceil` (eq. 19)."""
    return math.ceil(n * (n - 1) / 4)  # eq. (19)


def superdiagonal_required(n: int) -> int:
    """Springs on the superdiagonal (monoarticular) that C5 requires (eq. 30)."""
    return 0 if (n * (n - 1)) % 4 == 0 else 1  # eq. (30)


def pair_index(n: int) -> dict[tuple[int, int], int]:
    """Bit of each pair (u, v), u < v, in a configuration mask (row-major)."""
    pairs = [(u, v) for u in range(1, n + 1) for v in range(u + 1, n + 1)]
    return {p: i for i, p in enumerate(pairs)}


def decode(n: int, mask: int) -> Pairs:
    """The spring positions of a configuration mask."""
    return tuple(p for p, i in pair_index(n).items() if mask >> i & 1)


def encode(n: int, pairs: Pairs) -> int:
    """The configuration mask of spring positions."""
    idx = pair_index(n)
    return sum(1 << idx[p] for p in pairs)


def conditions(n: int, pairs: Pairs, count: int | None = None) -> list[str]:
    """The conditions C1-C5 that ``pairs`` violates (direct recount, for checks and reasons).

    ``count`` is the spring count required (default N*); pass ``len(pairs)`` to judge
    only the structure.
    """
    s = set(pairs)
    bad = []
    if len(s) != (minimum_springs(n) if count is None else count):
        bad.append("count")
    if (1, n) not in s:  # Lin 2012, C1
        bad.append("C1")
    if n > 2 and (2, n) not in s:  # Lin 2012, C2
        bad.append("C2")
    for w in range(1, n):
        out = sum(1 for u, _ in s if u == w)
        span = sum(1 for u, v in s if u < w < v)
        if 4 * out + 2 * span < 2 * (n - w):  # Lin 2012, C3: eq. (20)
            bad.append(f"C3 row {w}")
            break
    for w in range(2, n + 1):
        inn = sum(1 for _, v in s if v == w)
        span = sum(1 for u, v in s if u < w < v)
        if 4 * inn + 2 * span < 2 * (w - 1):  # Lin 2012, C4
            bad.append(f"C4 column {w}")
            break
    if sum((u, u + 1) in s for u in range(1, n)) != superdiagonal_required(n):  # Lin 2012, C5
        bad.append("C5")
    return bad


@dataclass(frozen=True)
class _Row:
    """Every choice of springs leaving link u that C1 and C2 allow, as arrays."""

    count: NDArray[np.int16]
    sup: NDArray[np.int16]
    inn: NDArray[np.int16]  # (O, n+1): in(v) added
    span: NDArray[np.int16]  # (O, n+1): span(w) added
    mask: NDArray[np.int64]
    R: NDArray[np.int16]


def _rows(n: int) -> dict[int, _Row]:
    idx = pair_index(n)
    rows = {}
    for u in range(1, n):
        cols = list(range(u + 1, n + 1))
        # Lin 2012, C1 (row 1 holds 1Sn) and C2 (row 2 holds 2Sn, n > 2): pruned here, as
        # no row without its forced spring is ever generated.
        forced = [n] if (u == 1 or (u == 2 and n > 2)) else []
        free = [c for c in cols if c not in forced]
        opts = [tuple(forced) + c for r in range(len(free) + 1) for c in combinations(free, r)]
        size = len(opts)
        row = _Row(
            count=np.array([len(o) for o in opts], dtype=COUNTER),
            sup=np.array([int(u + 1 in o) for o in opts], dtype=COUNTER),
            inn=np.zeros((size, n + 1), dtype=COUNTER),
            span=np.zeros((size, n + 1), dtype=COUNTER),
            mask=np.zeros(size, dtype=np.int64),
            R=np.array([sum(v - u + 1 for v in o) for o in opts], dtype=COUNTER),  # (32), (33)
        )
        for i, o in enumerate(opts):
            for v in o:
                row.inn[i, v] += 1
                row.span[i, u + 1 : v] += 1
                row.mask[i] |= 1 << idx[(u, v)]
        rows[u] = row
    return rows


@dataclass
class _Batch:
    used: NDArray[np.int16]
    sup: NDArray[np.int16]
    inn: NDArray[np.int16]
    span: NDArray[np.int16]
    mask: NDArray[np.int64]
    R: NDArray[np.int16]

    def take(self, i: NDArray[np.intp]) -> _Batch:
        return _Batch(self.used[i], self.sup[i], self.inn[i], self.span[i], self.mask[i], self.R[i])

    def __len__(self) -> int:
        return int(self.used.size)


def _extend(b: _Batch, row: _Row, u: int, n: int, N: int, rest: int, need_sup: int) -> _Batch:
    """Every admissible way to fill row u of each partial matrix in ``b``."""
    used = b.used[:, None] + row.count[None, :]
    ok = (used <= N) & (used + rest >= N)  # N* springs (eq. 19) still reachable
    # Lin 2012, C5 (eq. 30): never more superdiagonal springs than it allows; the exact
    # count is required when the matrix is complete (enumerate_admissible).
    ok &= b.sup[:, None] + row.sup[None, :] <= need_sup
    # C3 and C4 are halved: 2 out + span >= n - u is eq. (20)'s 4 out + 2 span >= 2(n - u).
    ok &= 2 * row.count[None, :] + b.span[:, u, None] >= n - u  # Lin 2012, C3, row u final
    w = u + 1  # Lin 2012, C4, column u + 1 final
    ok &= 2 * (b.inn[:, w, None] + row.inn[None, :, w]) + b.span[:, w, None] + row.span[
        None, :, w
    ] >= w - 1
    si, oi = np.nonzero(ok)
    return _Batch(
        used=used[si, oi],
        sup=b.sup[si] + row.sup[oi],
        inn=b.inn[si] + row.inn[oi],
        span=b.span[si] + row.span[oi],
        mask=b.mask[si] | row.mask[oi],
        R=b.R[si] + row.R[oi],
    )


def _room(n: int) -> list[int]:
    """``room[u]``: the most springs rows u .. n - 1 can hold (row u has n - u places), so
    that N* (eq. 19) is still reachable after row u - 1 only if used + room[u] >= N*."""
    room = [0] * (n + 1)
    for u in range(n - 1, 0, -1):
        room[u] = room[u + 1] + (n - u)
    return room


def _complete(n: int, *, batch: int = BATCH, progress: Progress = no_progress) -> Iterator[_Batch]:
    """The admissible matrices (C1-C5, N* springs), batch by batch in search order.

    Depth first over rows, so that at most ``batch`` partial matrices per row are held.
    """
    N = minimum_springs(n)
    need_sup = superdiagonal_required(n)
    rows = _rows(n)
    rest = _room(n)
    z = np.zeros(1, dtype=COUNTER)
    root = _Batch(z, z, np.zeros((1, n + 1), dtype=COUNTER),
                  np.zeros((1, n + 1), dtype=COUNTER), np.zeros(1, dtype=np.int64), z)
    first = _extend(root, rows[1], 1, n, N, rest[2], need_sup)

    def walk(b: _Batch, u: int) -> Iterator[_Batch]:
        if u == n:
            keep = (b.used == N) & (b.sup == need_sup)  # eq. (19); Lin 2012, C5 (eq. 30)
            yield b.take(np.flatnonzero(keep))
            return
        nxt = _extend(b, rows[u], u, n, N, rest[u + 1], need_sup)
        for i in range(0, len(nxt), batch):
            yield from walk(nxt.take(np.arange(i, min(i + batch, len(nxt)))), u + 1)

    step = max(1, len(first) // 50)
    for i in range(0, len(first), step):
        yield from walk(first.take(np.arange(i, min(i + step, len(first)))), 2)
        progress(min(1.0, (i + step) / max(1, len(first))), "enumerating")


def enumerate_admissible(
    n: int, *, progress: Progress = no_progress, max_total: int = MAX_TOTAL
) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """Masks and R of every admissible matrix (C1-C5, N* springs), in search order.

    Raises
    ------
    SolverLimitError
        When more than ``max_total`` matrices exist.
    """
    if n == 2:
        return np.array([encode(2, ((1, 2),))]), np.array([2])
    masks: list[NDArray[np.int64]] = []
    Rs: list[NDArray[np.int64]] = []
    total = 0
    for done in _complete(n, progress=progress):
        masks.append(done.mask)
        Rs.append(done.R.astype(np.int64))
        total += len(done)
        if total > max_total:
            raise SolverLimitError(
                f"more than {max_total} admissible matrices for n = {n}", field="links"
            )
    return np.concatenate(masks), np.concatenate(Rs)


PAGING_BATCH = 50_000
"""Partial matrices per row when listing for pages: keeps the row expansion's temporaries
(batch x 2^(n-2) choices) near 100 MB at n = 9."""

_KEY_SHIFT = 40
"""A ranked key is R << 40 | mask: masks have n(n-1)/2 <= 36 bits, R < 2^7 up to n = 9."""


@dataclass(frozen=True)
class _Ranked:
    keys: NDArray[np.int64]  # R << 40 | mask, sorted
    counts: tuple[tuple[int, int], ...]  # (R, matrices with it), R ascending


@lru_cache(maxsize=4)
def _ranked_keys(n: int) -> _Ranked:
    """R << 40 | mask of every admissible matrix, sorted (R ascending, then mask), and the
    count at each R.

    One int64 per matrix (35 MB at n = 9), sorted in place, so no index array or second
    copy is made; cached per process, so every later page is a slice.
    """
    if n == 2:
        keys = np.array([(2 << _KEY_SHIFT) | encode(2, ((1, 2),))], dtype=np.int64)
        return _Ranked(keys, ((2, 1),))
    parts: list[NDArray[np.int64]] = []
    per_R = np.zeros(1, dtype=np.int64)
    for d in _complete(n, batch=PAGING_BATCH):
        parts.append((d.R.astype(np.int64) << _KEY_SHIFT) | d.mask)
        c = np.bincount(d.R)
        per_R = np.pad(per_R, (0, max(0, c.size - per_R.size)))
        per_R[: c.size] += c
    keys = np.concatenate(parts)
    del parts
    keys.sort()
    keys.flags.writeable = False
    counts = tuple((int(r), int(c)) for r, c in enumerate(per_R.tolist()) if c)
    return _Ranked(keys, counts)


def _split(keys: NDArray[np.int64]) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    return keys & ((1 << _KEY_SHIFT) - 1), keys >> _KEY_SHIFT


def ranked(n: int) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """Masks and R of every admissible matrix, best (lowest R) first, then by mask.

    Cached (as one sorted key per matrix), so that paging through a large n enumerates it
    once per process.
    """
    return _split(_ranked_keys(n).keys)


def robustness_counts(n: int) -> tuple[tuple[int, int], ...]:
    """(R, how many admissible matrices have it), R ascending, counted without listing them
    (:func:`solvers.planar.topology_paging.counts`)."""
    if n == 2:
        return _ranked_keys(2).counts
    # imported here: the paging module builds on this one's row expansion
    from solvers.planar.topology_paging import counts

    return counts(n)


def ranked_page(n: int, offset: int, limit: int) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """Masks and R of ranks ``offset`` .. ``offset + limit - 1`` of :func:`ranked`, found
    without listing the others (:func:`solvers.planar.topology_paging.page`)."""
    if n == 2:
        return _split(_ranked_keys(2).keys[offset : offset + limit])
    from solvers.planar.topology_paging import page

    return page(n, offset, limit)


def naive_admissible(n: int) -> list[Pairs]:
    """Every admissible matrix by filtering all N*-subsets (the baseline; slow past n = 7)."""
    pairs = [(u, v) for u in range(1, n + 1) for v in range(u + 1, n + 1)]
    return [c for c in combinations(pairs, minimum_springs(n)) if not conditions(n, c)]


def naive_admissible_vectorized(n: int, *, chunk: int = 200_000) -> NDArray[np.int64]:
    """Masks of every admissible matrix by filtering all N*-subsets, vectorized (the baseline).

    The honest naive baseline of the row-by-row search: every N*-subset of the pairs, C1-C5
    counted for a chunk of subsets at once by incidence products (out, in and span of each
    link as integer matrix products), nothing pruned early.
    """
    pairs = [(u, v) for u in range(1, n + 1) for v in range(u + 1, n + 1)]
    M, N = len(pairs), minimum_springs(n)
    out_of = np.zeros((M, n + 1), dtype=np.int64)
    into = np.zeros((M, n + 1), dtype=np.int64)
    over = np.zeros((M, n + 1), dtype=np.int64)
    for i, (u, v) in enumerate(pairs):
        out_of[i, u] = into[i, v] = 1
        over[i, u + 1 : v] = 1
    sup = np.array([int(v == u + 1) for u, v in pairs])
    bit = np.array([1 << i for i in range(M)], dtype=np.int64)
    w = np.arange(n + 1)
    found: list[NDArray[np.int64]] = []
    combos = combinations(range(M), N)
    while True:
        idx = np.fromiter(chain.from_iterable(islice(combos, chunk)), dtype=np.int64)
        if idx.size == 0:
            break
        X = np.zeros((idx.size // N, M), dtype=np.int64)
        np.put_along_axis(X, idx.reshape(-1, N), 1, axis=1)
        span = X @ over
        ok = (X[:, pairs.index((1, n))] == 1) & (X @ sup == superdiagonal_required(n))
        if n > 2:
            ok &= X[:, pairs.index((2, n))] == 1
        ok &= np.all((4 * (X @ out_of) + 2 * span >= 2 * (n - w))[:, 1:n], axis=1)  # C3
        ok &= np.all((4 * (X @ into) + 2 * span >= 2 * (w - 1))[:, 2:], axis=1)  # C4
        found.append(X[ok] @ bit)
    return np.concatenate(found) if found else np.zeros(0, dtype=np.int64)


def solve_planar_topology(
    problem: PlanarTopologyProblem, *, progress: Progress = no_progress
) -> PlanarTopologyResult:
    r"""N* and a page of the configuration matrices satisfying C1-C5, ranked by R.

    Lists every spring configuration matrix :math:`\Lambda` of [1]_ with the minimum
    number of springs :math:`N^*` (eq. 19), one at most per pair, satisfying its
    characteristics C1-C5 (Sec. IV), ranked by the robustness index R (eqs. 32, 33),
    lowest first, then by mask; each matrix of the page is recounted independently.
    Reproduces Table I of [1]_ and its robustness indexes 19, 19, 19, 18 for n = 5
    (tests/solvers/planar/test_topology.py).

    .. math:: N^* = \lceil n(n-1)/4 \rceil, \qquad R(\Lambda) = \sum_j (v^*_j - u^*_j + 1)

    Parameters
    ----------
    problem : PlanarTopologyProblem
        ``links`` = n (ground included), ``offset`` and ``limit`` of the page.
    progress : callable, optional
        ``progress(fraction, stage)``.

    Returns
    -------
    PlanarTopologyResult
        ``minimum_springs``, ``total``, ``configurations`` ranked best (lowest R) first;
        infeasible with ``too_many`` past n = 9 (of the order of 1e9 matrices).

    References
    ----------
    .. [1] P.-Y. Lin, W.-B. Shieh, D.-Z. Chen, "Design of Statically Balanced Planar
       Articulated Manipulators With Spring Suspension", IEEE T-RO 28(1), 2012.
    """
    n = problem.links
    N = minimum_springs(n)  # eq. (19)
    if n > LISTED_UP_TO:
        return PlanarTopologyResult(
            feasible=False,
            code="too_many",
            reason=f"too_many: n = {n} has of the order of 1e9 admissible matrices; they are "
            f"listed up to n = {LISTED_UP_TO}. N* = {N}.",
            minimum_springs=N,
            total=None,
            count=0,
        )
    progress(0.0, "counting by R")
    levels = robustness_counts(n)
    total = sum(c for _, c in levels)
    progress(0.5, "paging")
    lo = min(problem.offset, total)
    hi = min(lo + problem.limit, total)
    masks, R = ranked_page(n, lo, hi - lo)
    page = [
        PlanarConfiguration(
            rank=lo + i, springs=[list(p) for p in decode(n, int(m))], robustness=int(r)
        )
        for i, (m, r) in enumerate(zip(masks.tolist(), R.tolist(), strict=True))
    ]
    # Independent recount of C1-C5 on every listed matrix, by direct counting.
    bad = np.array([len(conditions(n, decode(n, int(m)))) for m in masks.tolist()])
    ver = residual_verification(
        bad if bad.size else np.zeros(1),
        scale=1.0,
        relative_to="one violated condition",
        unit="conditions",
        method="direct recount of C1-C5 (eqs. 20, 30) on every matrix of the page",
        tolerance=0.0,
    ).model_copy(update={"samples": int(bad.size)})
    progress(1.0, "done")
    return PlanarTopologyResult(
        feasible=True,
        verification=ver,
        minimum_springs=N,
        total=total,
        offset=lo,
        count=len(page),
        next_offset=hi if hi < total else None,
        robustness_counts=dict(levels),
        configurations=page,
        remark=_remark(n, N),
    )


def _remark(n: int, N: int) -> str | None:
    """Where eq. (19) overcounts: n - 1 springs balanced every arm the verified search tried."""
    if n - 1 >= N:
        return None
    fewest = ", ".join([f"1S1{v}" for v in range(3, n + 1)] + [f"2S2{n}"])
    return (
        f"N* = {N} counts {n * (n - 1)} equations as independent; many are not (blocks K_uv "
        f"of links u that no spring starts from repeat, scaled by r_u). The verified search "
        f"(planar_arm with one rate and no springs) finds {n - 1} springs ({fewest}) balancing "
        f"every arm tried, and some matrices listed here fail for every arm."
    )
