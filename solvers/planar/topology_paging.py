r"""Pages of the ranked admissible matrices without listing them (Lin 2012, eqs. 19-33).

:mod:`solvers.planar.admissible` fills the matrices row by row and checks each condition
as soon as the rows it reads are complete. What a later row's checks read of the rows
above it is small: the springs used so far, those on the superdiagonal (C5), and for
each link w still to come in(w) and span(w) (C3, C4). Partial matrices that agree on
that **state** have the same completions, so the admissible matrices are the paths of a
layered graph: one layer of states after each row, one edge per admissible choice of a
row's springs. At n = 9 the 4.3 million matrices are paths through a few thousand states.

Counting by R (eq. 33) is then a sum over the graph: R adds up along a path (each row's
springs add :math:`\sum_j (v_j - u + 1)`), so the number of paths into each state is a
count per R, pushed forward layer by layer. A page is found without the list: its R
level from the counts, then its matrices in mask order by walking the rows from the
last (the mask is row-major, so the last row holds the highest bits) and skipping every
choice whose count of completions lies wholly before the page.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import NDArray
from scipy import sparse

from solvers.planar.admissible import (
    COUNTER,
    Batch,
    Row,
    extend,
    minimum_springs,
    room,
    row_choices,
    superdiagonal_required,
)

IntArray = NDArray[np.int64]


@dataclass(frozen=True)
class _Layer:
    """The edges into the states after row u: parent state (after row u - 1), the row's
    choice, child state; the choices' masks and R; paths into each child by R."""

    parent: NDArray[np.intp]
    choice: NDArray[np.intp]
    child: NDArray[np.intp]
    mask: IntArray  # per choice of the row
    R: IntArray  # per choice of the row
    into: IntArray  # (states after row u, R_max + 1): paths from the root, by R


@dataclass(frozen=True)
class Graph:
    """The layered graph of row states of one n; ``layers[u - 1]`` holds row u's edges."""

    n: int
    layers: tuple[_Layer, ...]
    accept: NDArray[np.bool_]  # states after the last row that are complete (N*, C5)
    counts: IntArray  # admissible matrices by R (index R)


def _state(b: Batch, u: int) -> NDArray[np.int16]:
    """What rows after u read of a partial matrix: springs used, superdiagonal springs,
    span(u + 1) (C3 of row u + 1), and in(w), span(w) for w > u + 1 (C4 and later C3)."""
    return np.column_stack([b.used, b.sup, b.span[:, u + 1 :], b.inn[:, u + 2 :]])


def _batch_of(states: NDArray[np.int16], u: int, n: int) -> Batch:
    """Partial matrices standing for ``states`` after row u (what rows after u read)."""
    S = len(states)
    span = np.zeros((S, n + 1), dtype=COUNTER)
    inn = np.zeros((S, n + 1), dtype=COUNTER)
    k = n - u  # columns u + 1 .. n
    span[:, u + 1 :] = states[:, 2 : 2 + k]
    inn[:, u + 2 :] = states[:, 2 + k :]
    z = np.zeros(S, dtype=np.int64)
    return Batch(states[:, 0].copy(), states[:, 1].copy(), inn, span, z, z.astype(COUNTER))


@lru_cache(maxsize=8)
def graph(n: int) -> Graph:
    """The layered graph of row states of the admissible matrices of n links (n >= 3).

    Each layer is :func:`solvers.planar.admissible.extend` applied once to every distinct
    state (C1-C5 checked by the same code as the listing), then the children merged.
    """
    N = minimum_springs(n)
    need_sup = superdiagonal_required(n)
    rows = row_choices(n)
    rest = room(n)
    width = N * n + 1  # R <= N* n: each spring adds at most n (eq. 33)
    states = np.zeros((1, 2 + n + (n - 1)), dtype=COUNTER)
    into = np.zeros((1, width), dtype=np.int64)
    into[0, 0] = 1
    layers: list[_Layer] = []
    for u in range(1, n):
        row = rows[u]
        parents = _batch_of(states, u - 1, n)
        # the mask field carries (parent index | choice index << 32): the extension's masks
        # name its edges
        parents.mask = np.arange(len(states), dtype=np.int64)
        tagged = Row(
            row.count,
            row.sup,
            row.inn,
            row.span,
            np.arange(len(row.mask), dtype=np.int64) << 32,
            row.R,
        )
        ext = extend(parents, tagged, u, n, N, rest[u + 1], need_sup)
        parent = (ext.mask & ((1 << 32) - 1)).astype(np.intp)
        choice = (ext.mask >> 32).astype(np.intp)
        states, child = np.unique(_state(ext, u), axis=0, return_inverse=True)
        child = child.ravel().astype(np.intp)
        r_row = row.R.astype(np.int64)
        into = _push(into, parent, child, r_row[choice], len(states))
        layers.append(_Layer(parent, choice, child, row.mask.astype(np.int64), r_row, into))
    accept = (states[:, 0] == N) & (states[:, 1] == need_sup)  # eq. (19); C5 (eq. 30)
    return Graph(n, tuple(layers), accept, into[accept].sum(0))


def _push(
    into: IntArray, parent: NDArray[np.intp], child: NDArray[np.intp], shift: IntArray, size: int
) -> IntArray:
    """Paths into the children by R: each edge carries its parent's counts, R moved up by
    the choice's R (one sparse product per distinct R of a choice)."""
    out = np.zeros((size, into.shape[1]), dtype=np.int64)
    width = into.shape[1]
    for b in np.unique(shift).tolist():
        sel = shift == b
        m = sparse.csr_matrix(
            (np.ones(int(sel.sum()), dtype=np.int64), (child[sel], parent[sel])),
            shape=(size, len(into)),
        )
        out[:, b:] += m @ into[:, : width - b]
    return out


def counts(n: int) -> tuple[tuple[int, int], ...]:
    """(R, admissible matrices with it), R ascending (eq. 33), counted on the graph."""
    c = graph(n).counts
    return tuple((int(r), int(c[r])) for r in np.flatnonzero(c))


def page(n: int, offset: int, limit: int) -> tuple[IntArray, IntArray]:
    """Masks and R of ranks ``offset`` .. ``offset + limit - 1`` of the admissible matrices
    sorted by R, then by mask (as :func:`solvers.planar.topology.ranked` lists them).

    The R level of ``offset`` comes from the counts; within a level the matrices are
    walked in mask order from the last row, every choice whose completions all lie
    before the page skipped by its count.
    """
    g = graph(n)
    masks: list[int] = []
    Rs: list[int] = []
    before = np.cumsum(g.counts) - g.counts  # ranks before each R level
    for r in np.flatnonzero(g.counts).tolist():
        if len(masks) >= limit:
            break
        if before[r] + g.counts[r] <= offset:
            continue
        skip = max(0, offset - int(before[r]))
        for m in _walk(g, n - 1, g.accept, r, skip, 0):
            masks.append(m)
            Rs.append(r)
            if len(masks) >= limit:
                break
    return np.array(masks, dtype=np.int64), np.array(Rs, dtype=np.int64)


def _into(g: Graph, u: int) -> IntArray:
    """Paths from the root into each state after row u, by R (u = 0: the root)."""
    if u == 0:
        root = np.zeros((1, len(g.counts)), dtype=np.int64)
        root[0, 0] = 1
        return root
    return g.layers[u - 1].into


def _walk(
    g: Graph, u: int, allowed: NDArray[np.bool_], budget: int, skip: int, suffix: int
) -> Iterator[int]:
    """Masks, ascending, of the paths from the root to a state ``allowed`` after row u whose
    rows 1..u add R = ``budget``, each OR-ed with ``suffix`` (rows after u); the first
    ``skip`` of them left out."""
    if u == 0:
        yield suffix  # the root is the only state before row 1, and budget is 0 there
        return
    layer = g.layers[u - 1]
    prev = _into(g, u - 1)
    e = np.flatnonzero(allowed[layer.child])
    left = budget - layer.R[layer.choice[e]]
    ok = left >= 0
    e, left = e[ok], left[ok]
    ways = prev[layer.parent[e], left]  # prefixes through each edge, with the R left
    per_choice = np.zeros(len(layer.mask), dtype=np.int64)
    np.add.at(per_choice, layer.choice[e], ways)
    order = np.argsort(layer.mask, kind="stable")  # the row's bits, ascending
    if u == 1:  # the last choice: one path each from the root (R 0), no recursion
        last = layer.mask[order[per_choice[order] > 0]][skip:]
        yield from (suffix | last).tolist()
        return
    for c in order[per_choice[order] > 0].tolist():
        if skip >= per_choice[c]:
            skip -= int(per_choice[c])
            continue
        up = np.zeros(len(prev), dtype=bool)
        up[layer.parent[e[layer.choice[e] == c]]] = True
        yield from _walk(g, u - 1, up, budget - int(layer.R[c]), skip, suffix | int(layer.mask[c]))
        skip = 0
