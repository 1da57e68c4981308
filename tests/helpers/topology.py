"""The naive baselines of the admissible-matrix listing (Lin 2012, Sec. IV): every
N*-subset of the pairs, filtered by C1-C5. Tests check the row-by-row search
(:mod:`solvers.planar.topology`) against them; the benchmarks time it against them."""

from __future__ import annotations

from itertools import chain, combinations, islice

import numpy as np
from numpy.typing import NDArray

from solvers.planar.admissible import conditions, minimum_springs, superdiagonal_required
from solvers.planar.arm import Pairs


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
