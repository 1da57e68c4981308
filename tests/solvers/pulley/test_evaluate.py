"""The batch evaluator: many rows at once agree with the envelope row by row; longest runs."""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from schemas.pulley import LinearSpring
from solvers.pulley import envelope
from solvers.pulley.catalogue import candidates, single
from solvers.pulley.evaluate import (
    Hardware,
    Rows,
    Space,
    evaluate,
    place_boundary,
    run_bound,
    runs,
)
from solvers.pulley.spring import spring_law
from tests.helpers.pulley import SPRING, gravity_profile


def _setups(rows: Rows, space: Space, law_n: int) -> list[envelope.Setup]:
    law = spring_law(LinearSpring.model_validate(SPRING), law_n)
    return [
        envelope.Setup(
            space.profile,
            law,
            np.array([0.0, -rows.rho[i]]),
            float(rows.theta_b[i]),
            float(rows.x_b[i]),
            1.0,
        )
        for i in range(len(rows))
    ]


def test_batch_evaluation_matches_the_envelope() -> None:
    """The vectorized rows give the envelope's own valid interval, row by row."""
    prof = gravity_profile(0.25, 9.81)
    space = Space(prof, 1.0, (1e-4, np.pi - 1e-4), Hardware())
    cands = candidates([single(LinearSpring.model_validate(SPRING), None)], 1)
    c = np.array([2.34, 2.6, 3.0, 3.6, 4.2])
    rho = np.array([0.2, 0.15, 0.3, 0.2, 0.4])
    rows = place_boundary(space, cands, Rows(np.zeros(5, dtype=np.intp), rho, c))
    theta = np.linspace(*space.window, 3001)
    ev = evaluate(space, cands, rows, theta)
    for i, setup in enumerate(_setups(rows, space, 1)):
        ok_single = np.ones(len(theta), bool)
        for m in envelope.pitch(setup, theta).margins(setup).values():
            ok_single &= np.asarray(m > 0)
        ok_single &= ev.radius[i] < rho[i]  # the search also keeps the pulley off the anchor
        assert np.array_equal(ev.ok[i], ok_single)


@given(hnp.arrays(np.bool_, st.tuples(st.integers(1, 6), st.integers(1, 40))))
def test_runs_is_the_longest_run(ok: np.ndarray) -> None:
    start, end, length = runs(ok)
    for i, row in enumerate(ok):
        best = 0
        cur = 0
        for v in row:
            cur = cur + 1 if v else 0
            best = max(best, cur)
        assert length[i] == best
        if best:
            assert row[start[i] : end[i] + 1].all() and end[i] - start[i] + 1 == best


@given(hnp.arrays(np.bool_, st.tuples(st.integers(1, 6), st.integers(2, 40))), st.data())
def test_run_bound_bounds_every_run(ok: np.ndarray, data: st.DataObject) -> None:
    """The bound from some columns is at least the width of the longest run (any angles),
    and with every column it is the widest run itself (evenly spaced angles)."""
    K, N = ok.shape
    theta = np.cumsum(data.draw(hnp.arrays(np.float64, N, elements=st.floats(0.01, 1.0))))
    cols = np.array(sorted(data.draw(st.sets(st.integers(0, N - 1), min_size=1))))
    need = data.draw(st.none() | st.integers(0, N - 1))
    bound = run_bound(ok[:, cols], cols, theta, need)
    start, end, length = runs(ok, None if need is None else (need, need))
    for i in range(K):
        if length[i]:
            assert bound[i] >= theta[end[i]] - theta[start[i]]
    even = np.arange(N, dtype=float)
    exact = run_bound(ok, np.arange(N), even, need)
    for i in range(K):
        assert exact[i] == (even[end[i]] - even[start[i]] if length[i] else -np.inf)
