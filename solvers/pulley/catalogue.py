r"""Extension-spring catalogues: the shipped example, candidates (spring x count) as arrays.

A catalogue row is a linear extension spring, :math:`F = k x + F_0` on
:math:`0 \le x \le x_{max}`; ``n`` identical springs in parallel act as one with
:math:`n k` and :math:`n F_0` and the same stroke. Catalogues arrive as
:class:`schemas.catalogues.CatalogueSpring` rows (the schema parses CSV with
units in its header); this module never reads files: the shipped catalogue is
the text below, parsed by the same parser as a request's CSV.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from schemas.catalogues import CatalogueSpring
from schemas.pulley import LinearSpring

Array = NDArray[np.float64]

EXAMPLE_CSV = """\
part_number,rate [N/mm],initial_tension [N],max_extension [mm],free_length [mm],\
outer_diameter [mm],mass [g],example,note
ACM12-100,1.15,14.71,75.21,100,12,38,false,Endo 2010 Sec. II.C (k F0 x_max); L0 OD from the \
part number; mass estimated
AUFM12-100,1.15,14.71,75.21,100,12,38,false,Endo 2010 Sec. IV.B (x0 k F0); x_max assumed \
as ACM12-100; mass estimated
AUFM12-80,1.57,14.71,55.0,80,12,31,false,Endo 2010 Sec. IV.B (x0 k F0); x_max assumed \
(scaled to the shorter body); mass estimated
EX-8-60,0.62,4.9,48.0,60,8,9,true,invented example
EX-10-80,0.85,9.8,64.0,80,10,18,true,invented example
EX-12-120,0.95,14.71,96.0,120,12,45,true,invented example
EX-12-150,0.78,12.0,125.0,150,12,55,true,invented example
EX-16-100,2.40,24.5,70.0,100,16,80,true,invented example
EX-16-160,1.60,19.6,130.0,160,16,120,true,invented example
EX-20-200,2.10,29.4,160.0,200,20,210,true,invented example
EX-6-40,0.40,2.0,30.0,40,6,3,true,invented example
"""
"""The example catalogue: the paper's three MISUMI springs, and invented ones (``example``)."""

NAMED: dict[str, str] = {"example": EXAMPLE_CSV}
"""Shipped catalogues by name (CSV text)."""


def single(spring: LinearSpring, free_length: float | None) -> CatalogueSpring:
    """A request's single spring as a one-row catalogue."""
    return CatalogueSpring(
        part_number="spring",
        rate=spring.rate,
        initial_tension=spring.initial_tension,
        max_extension=spring.max_extension,
        free_length=free_length if free_length is not None else 1e-9,
        outer_diameter=1e-3,
        mass=0.0,
    )


@dataclass(frozen=True)
class Candidates:
    """Every (spring, parallel count) as flat arrays of one length M (SI units)."""

    index: NDArray[np.intp]  # row of the catalogue
    n: Array  # springs in parallel
    rate: Array  # k of one spring [N/m]
    tension: Array  # F0 of one spring [N]
    x_max: Array  # stroke [m]
    free_length: Array  # body length L0 [m]

    def __len__(self) -> int:
        return len(self.n)

    @property
    def energy_max(self) -> Array:
        r""":math:`E_{max} = n (k x_{max}^2 / 2 + F_0 x_{max})` [J]."""
        return self.n * (0.5 * self.rate * self.x_max**2 + self.tension * self.x_max)

    def take(self, sel: NDArray[np.intp]) -> Candidates:
        """The candidates at ``sel``."""
        return Candidates(
            self.index[sel],
            self.n[sel],
            self.rate[sel],
            self.tension[sel],
            self.x_max[sel],
            self.free_length[sel],
        )


def candidates(springs: list[CatalogueSpring], max_parallel: int) -> Candidates:
    """Each spring with 1..``max_parallel`` copies in parallel."""
    m = len(springs)
    k = np.array([s.rate for s in springs])
    f0 = np.array([s.initial_tension for s in springs])
    xm = np.array([s.max_extension for s in springs])
    l0 = np.array([s.free_length for s in springs])
    counts = np.arange(1, max_parallel + 1)
    idx = np.tile(np.arange(m), max_parallel)
    n = np.repeat(counts, m).astype(float)
    return Candidates(idx, n, k[idx], f0[idx], xm[idx], l0[idx])
