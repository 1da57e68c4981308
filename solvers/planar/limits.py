r"""A request's buildable limits as bounds on the solver's unknowns; how far a design leaves them.

The attachment regions (:class:`schemas.planar.AttachmentRegion`) are rectangles in each
link's frame (origin at its proximal joint, x along :math:`q_u`); the solver's unknowns are
:math:`A_j` from the distal joint of link :math:`u^*` (the ground: from J12) and
:math:`B_j` from the proximal joint of link :math:`v^*` (Lin 2012, Fig. 5), so a region is
a box on (Re A, Im A) shifted by :math:`r_{u^*}`, and a box on (Re B, Im B) as it stands.

Over the workspace (every joint turns fully) a zero-free-length spring spanning the
chain of lengths :math:`\ell = (a, r_{u^*+1}, \dots, r_{v^*-1}, b)` is at most
:math:`\sum \ell` long and at least :math:`\max(0, 2\max\ell - \sum\ell)`: exact extremes,
not sampled ones (:func:`length_range`).

Why the default region reaches behind the proximal joint: with both ends strictly
between the joints, Re A <= 0 (A is measured from the distal joint) and Re B >= 0, so in
block (u, v), u >= 2, each term -k r_v conj(A), k r_u B, k r_u r_v and -k conj(A) B has a
nonnegative real part but for the lateral -k Im(A) Im(B) of a spring between u and v
themselves. The ground spring to link n puts k r_u r_v > 0 in every block
2 <= u < v <= n - 1, so each needs a spring of its own with k |Im A| |Im B| >= k_1n r_u r_v:
impossible without lateral offsets, and within a bracket only with stiff short springs
(n = 4: 5 springs at 5.8 times the weight; n = 5, 6: none found even with every pair
sprung; docs/conventions.md, "Buildable limits").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from schemas.planar import PlanarLimitExceeded, PlanarLimits
from solvers.planar.arm import Arm, Pairs
from solvers.planar.stiffness import Complex, Real

SLACK = 1e-9
"""Relative slack [of the link length or bound] a design may pass a limit by (round-off)."""


@dataclass(frozen=True)
class Box:
    """Lower and upper bounds of x = [Re A, Im A, Re B, Im B] and of the rates."""

    lo: Real
    hi: Real
    k_lo: Real
    k_hi: Real
    force_max: float | None
    length_min: float | None


def region(arm: Arm, limits: PlanarLimits, link: int) -> tuple[float, float, float, float]:
    """(along_lo, along_hi, across_lo, across_hi) of ``link``'s region [m]."""
    for reg in limits.regions:
        if reg.link == link:
            return reg.along[0], reg.along[1], reg.across[0], reg.across[1]
    if link == 1:
        reach = limits.ground_reach or float(np.max(arm.r[2:]))
        return -reach, reach, -reach, reach
    w = limits.bracket
    length = float(arm.r[link])
    return -limits.behind_joint * length, length, -w, w


def box(
    arm: Arm,
    pairs: Pairs,
    limits: PlanarLimits,
    fixed: Real | None,
    ranges: list[list[float] | None] | None = None,
) -> Box:
    """The bounds of every unknown; ``fixed`` holds the stated rates (NaN where chosen),
    ``ranges`` each spring's own [min, max] rate (None: the limits')."""
    N = len(pairs)
    lo, hi = np.zeros(4 * N), np.zeros(4 * N)
    for j, (u, v) in enumerate(pairs):
        ul, uh, cl, ch = region(arm, limits, u)
        shift = arm.r[u] if u > 1 else 0.0  # A is measured from the distal joint
        lo[j], hi[j] = ul - shift, uh - shift
        lo[N + j], hi[N + j] = cl, ch
        vl, vh, dl, dh = region(arm, limits, v)
        lo[2 * N + j], hi[2 * N + j] = vl, vh
        lo[3 * N + j], hi[3 * N + j] = dl, dh
    k_lo = np.full(N, limits.rate_min)
    k_hi = np.full(N, limits.rate_max)
    for j, rg in enumerate(ranges or []):
        if rg is not None:
            k_lo[j], k_hi[j] = rg
    if fixed is not None:
        given = ~np.isnan(fixed)
        k_lo[given] = fixed[given]
        k_hi[given] = fixed[given]
    return Box(lo, hi, k_lo, k_hi, limits.force_max, limits.length_min)


def spans(arm: Arm, pairs: Pairs) -> Real:
    """Sum of the link lengths strictly between each spring's links [m]."""
    return np.array([float(np.sum(arm.r[u + 1 : v])) for u, v in pairs])


def fold_and_span(
    arm: Arm, pairs: Pairs, A: Complex, B: Complex, smooth: float = 0.0
) -> tuple[Real, Real]:
    r"""(2 max(l) - sum(l), sum(l)) of each spring's chain l = (|A|, r_{u+1}, ..., |B|):
    the chain's shortest span over the workspace (where positive; it folds to zero where
    not) and its longest. ``smooth`` > 0 takes sqrt(|A|^2 + smooth^2) for |A|, |B|, so
    that an end at its joint still has a gradient."""
    fold, span = np.zeros(len(pairs)), np.zeros(len(pairs))
    for j, (u, v) in enumerate(pairs):
        a, b = abs(A[j]), abs(B[j])
        if smooth:
            a, b = np.sqrt(a**2 + smooth**2), np.sqrt(b**2 + smooth**2)
        chain = np.concatenate([[a], arm.r[u + 1 : v], [b]])
        span[j] = float(np.sum(chain))
        fold[j] = 2 * float(np.max(chain)) - span[j]
    return fold, span


def length_range(arm: Arm, pairs: Pairs, A: Complex, B: Complex) -> tuple[Real, Real]:
    """Exact shortest and longest length of each spring over the workspace [m]."""
    fold, span = fold_and_span(arm, pairs, A, B)
    return np.maximum(fold, 0.0), span


def exceeded(
    arm: Arm, pairs: Pairs, k: Real, A: Complex, B: Complex, bounds: Box
) -> list[PlanarLimitExceeded]:
    """Every limit the design (k, A, B) passes, with by how much (empty: inside all)."""
    N = len(pairs)
    x = np.concatenate([A.real, A.imag, B.real, B.imag])
    tol = SLACK * max(1.0, float(np.max(arm.r)))
    out: list[PlanarLimitExceeded] = []
    for j, (u, v) in enumerate(pairs):
        for end, link in ((0, u), (2, v)):
            idx = [end * N + j, (end + 1) * N + j]
            gap = np.maximum(bounds.lo[idx] - x[idx], x[idx] - bounds.hi[idx])
            far = float(np.hypot(*np.maximum(gap, 0.0)))
            if far > tol:
                shift = arm.r[u] if end == 0 and u > 1 else 0.0
                where = float(np.hypot(x[idx[0]] + shift, x[idx[1]]))
                out.append(
                    PlanarLimitExceeded(
                        limit="region",
                        spring=[u, v],
                        link=link,
                        value=where,
                        bound=where - far,
                        excess=far,
                    )
                )
        for name, val, bound, sign in (
            ("rate_min", k[j], bounds.k_lo[j], -1.0),
            ("rate_max", k[j], bounds.k_hi[j], 1.0),
        ):
            if sign * (val - bound) > SLACK * bound:
                out.append(
                    PlanarLimitExceeded(
                        limit=name,
                        spring=[u, v],
                        value=float(val),
                        bound=float(bound),
                        excess=float(abs(val - bound)),
                    )
                )
    lmin, lmax = length_range(arm, pairs, A, B)
    for j, (u, v) in enumerate(pairs):
        force = float(k[j] * lmax[j])
        if bounds.force_max is not None and force > bounds.force_max * (1 + SLACK):
            out.append(
                PlanarLimitExceeded(
                    limit="force_max",
                    spring=[u, v],
                    value=force,
                    bound=bounds.force_max,
                    excess=force - bounds.force_max,
                )
            )
        if bounds.length_min is not None and lmin[j] < bounds.length_min - tol:
            out.append(
                PlanarLimitExceeded(
                    limit="length_min",
                    spring=[u, v],
                    value=float(lmin[j]),
                    bound=bounds.length_min,
                    excess=bounds.length_min - float(lmin[j]),
                )
            )
    return out


def binding(found: list[PlanarLimitExceeded]) -> str:
    """The code naming the limit the nearest design leaves most (relative to the bound)."""
    worst = max(found, key=lambda e: e.excess / max(abs(e.bound), 1e-12))
    return {
        "region": "limit_attachment",
        "rate_min": "limit_rate",
        "rate_max": "limit_rate",
        "force_max": "limit_force",
        "length_min": "limit_length",
    }[worst.limit]
