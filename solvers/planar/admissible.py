r"""Admissible spring configuration matrices (Lin 2012, Sec. III-V): the conditions, the
mask encoding, and one row's extension.

The minimum number of springs is :math:`N^* = \lceil n(n-1)/4 \rceil` (eq. 19). A matrix
:math:`\Lambda` with :math:`N^*` springs, one at most per pair, is admissible when

- C1: :math:`\lambda_{1n} = 1`; C2: :math:`\lambda_{2n} = 1` (n > 2);
- C3 (row :math:`u^*`, eq. 20): :math:`4\,\mathrm{out}(u^*) + 2\,\mathrm{span}(u^*) \ge 2(n - u^*)`;
- C4 (column :math:`v^*`): :math:`4\,\mathrm{in}(v^*) + 2\,\mathrm{span}(v^*) \ge 2(v^* - 1)`;
- C5 (eq. 30): the superdiagonal holds 0 springs when :math:`n(n-1)/4` is an integer, else 1;

where out(w) and in(w) count springs leaving and entering link w and span(w) the springs
passing over it (u* < w < v*). :func:`conditions` recounts them on one matrix.

Matrices are built row by row, and every condition is applied as soon as the rows
it depends on are complete: out(w) and span(w) are final with row w, in(w+1) and
span(w+1) with row w too. :func:`extend` fills one row of a batch of partial matrices;
the listing (:mod:`solvers.planar.topology`) and the pages on the graph of row states
(:mod:`solvers.planar.topology_paging`) are both built on it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import combinations

import numpy as np
from numpy.typing import NDArray

from solvers.planar.arm import Pairs

COUNTER = np.int16
"""Dtype of the spring counts, spans and R of partial matrices (all < 200 up to n = 9):
a quarter of int64's memory in the row expansions."""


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
class Row:
    """Every choice of springs leaving link u that C1 and C2 allow, as arrays."""

    count: NDArray[np.int16]
    sup: NDArray[np.int16]
    inn: NDArray[np.int16]  # (O, n+1): in(v) added
    span: NDArray[np.int16]  # (O, n+1): span(w) added
    mask: NDArray[np.int64]
    R: NDArray[np.int16]


def row_choices(n: int) -> dict[int, Row]:
    """Row u's choices for u = 1..n - 1, with the spring counts, in(v), span(w) and R each adds."""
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
        row = Row(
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
class Batch:
    """Partial matrices filled up to some row: springs used, superdiagonal springs, in(w) and
    span(w) so far, the mask and R (eq. 33) so far, one entry per matrix."""

    used: NDArray[np.int16]
    sup: NDArray[np.int16]
    inn: NDArray[np.int16]
    span: NDArray[np.int16]
    mask: NDArray[np.int64]
    R: NDArray[np.int16]

    def take(self, i: NDArray[np.intp]) -> Batch:
        """The partial matrices at indices ``i``."""
        return Batch(self.used[i], self.sup[i], self.inn[i], self.span[i], self.mask[i], self.R[i])

    def __len__(self) -> int:
        return int(self.used.size)


def extend(b: Batch, row: Row, u: int, n: int, N: int, rest: int, need_sup: int) -> Batch:
    """Every admissible way to fill row u of each partial matrix in ``b``."""
    used = b.used[:, None] + row.count[None, :]
    ok = (used <= N) & (used + rest >= N)  # N* springs (eq. 19) still reachable
    # Lin 2012, C5 (eq. 30): never more superdiagonal springs than it allows; the exact
    # count is required when the matrix is complete (enumerate_admissible).
    ok &= b.sup[:, None] + row.sup[None, :] <= need_sup
    # C3 and C4 are halved: 2 out + span >= n - u is eq. (20)'s 4 out + 2 span >= 2(n - u).
    ok &= 2 * row.count[None, :] + b.span[:, u, None] >= n - u  # Lin 2012, C3, row u final
    w = u + 1  # Lin 2012, C4, column u + 1 final
    ok &= (
        2 * (b.inn[:, w, None] + row.inn[None, :, w]) + b.span[:, w, None] + row.span[None, :, w]
        >= w - 1
    )
    si, oi = np.nonzero(ok)
    return Batch(
        used=used[si, oi],
        sup=b.sup[si] + row.sup[oi],
        inn=b.inn[si] + row.inn[oi],
        span=b.span[si] + row.span[oi],
        mask=b.mask[si] | row.mask[oi],
        R=b.R[si] + row.R[oi],
    )


def room(n: int) -> list[int]:
    """``room[u]``: the most springs rows u .. n - 1 can hold (row u has n - u places), so
    that N* (eq. 19) is still reachable after row u - 1 only if used + room[u] >= N*."""
    room = [0] * (n + 1)
    for u in range(n - 1, 0, -1):
        room[u] = room[u + 1] + (n - u)
    return room
