r"""The admissible spring configuration matrices of n links, listed and paged by R (Lin 2012,
Sec. III-V).

What makes a matrix admissible (N* springs, eq. 19; C1-C5) and how one row of partial
matrices is filled under those conditions are in :mod:`solvers.planar.admissible`. Here
the matrices are ranked by the robustness index R (eq. 33), lowest first. The search is
depth first over rows, vectorized over the partial matrices of a batch, so that n = 9
(4.3 million matrices) is listed in seconds.

A page is found without listing the matrices (:mod:`solvers.planar.topology_paging`:
the counts by R and the page's matrices from the graph of row states; n = 9 in 0.3 s
and 15 MB from a cold start). The whole list, :func:`ranked`, is one sorted key per
matrix (R << 40 | mask), built once per process in small batches (issue 17: it was
the only way to a page, 8.5-16 s and 480 MB at n = 9; now the independent route the
pages are tested against).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import NDArray

from schemas.planar import PlanarConfiguration, PlanarTopologyProblem, PlanarTopologyResult
from solvers.planar import topology_paging
from solvers.planar.admissible import (
    COUNTER,
    Batch,
    conditions,
    decode,
    encode,
    extend,
    minimum_springs,
    room,
    row_choices,
    superdiagonal_required,
)
from solvers.progress import ProgressCallback, no_progress
from solvers.verify import residual_verification

BATCH = 200_000
"""Partial matrices expanded together; bounds the memory of one level of the search."""

REASONS = {
    "too_many": "n is beyond the arm sizes whose admissible matrices are listed.",
}
"""Outcome code -> sentence (a ``planar_topology`` result's ``code``; null when listed)."""

LISTED_UP_TO = 9
"""Largest n whose admissible matrices are listed (n = 10 has of the order of 1e9)."""


def complete(
    n: int, *, batch: int = BATCH, progress: ProgressCallback = no_progress
) -> Iterator[Batch]:
    """The admissible matrices (C1-C5, N* springs), batch by batch in search order.

    Depth first over rows, so that at most ``batch`` partial matrices per row are held.
    """
    N = minimum_springs(n)
    need_sup = superdiagonal_required(n)
    rows = row_choices(n)
    rest = room(n)
    z = np.zeros(1, dtype=COUNTER)
    root = Batch(
        z,
        z,
        np.zeros((1, n + 1), dtype=COUNTER),
        np.zeros((1, n + 1), dtype=COUNTER),
        np.zeros(1, dtype=np.int64),
        z,
    )
    first = extend(root, rows[1], 1, n, N, rest[2], need_sup)

    def walk(b: Batch, u: int) -> Iterator[Batch]:
        if u == n:
            keep = (b.used == N) & (b.sup == need_sup)  # eq. (19); Lin 2012, C5 (eq. 30)
            yield b.take(np.flatnonzero(keep))
            return
        nxt = extend(b, rows[u], u, n, N, rest[u + 1], need_sup)
        for i in range(0, len(nxt), batch):
            yield from walk(nxt.take(np.arange(i, min(i + batch, len(nxt)))), u + 1)

    step = max(1, len(first) // 50)
    for i in range(0, len(first), step):
        yield from walk(first.take(np.arange(i, min(i + step, len(first)))), 2)
        progress(min(1.0, (i + step) / max(1, len(first))), "enumerating")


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
    for d in complete(n, batch=PAGING_BATCH):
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
    return topology_paging.counts(n)


def ranked_page(n: int, offset: int, limit: int) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """Masks and R of ranks ``offset`` .. ``offset + limit - 1`` of :func:`ranked`, found
    without listing the others (:func:`solvers.planar.topology_paging.page`)."""
    if n == 2:
        return _split(_ranked_keys(2).keys[offset : offset + limit])
    return topology_paging.page(n, offset, limit)


def solve_planar_topology(
    problem: PlanarTopologyProblem, *, progress: ProgressCallback = no_progress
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
