"""N* (eq. 19), Table I, R (eq. 33) and the row-by-row enumeration against a naive filter."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from schemas.planar import PlanarTopologyProblem
from solvers.planar import solve_planar_topology
from solvers.planar.admissible import conditions, decode, encode, minimum_springs
from solvers.planar.arm import robustness
from solvers.planar.topology import ranked, ranked_page, robustness_counts
from tests.helpers.topology import naive_admissible, naive_admissible_vectorized

TABLE1 = {
    2: [[(1, 2)]],
    3: [[(1, 3), (2, 3)]],
    4: [[(1, 3), (1, 4), (2, 4)]],
    5: [
        [(1, 3), (1, 4), (1, 5), (2, 4), (2, 5)],
        [(1, 3), (1, 4), (1, 5), (2, 5), (3, 5)],
        [(1, 4), (1, 5), (2, 4), (2, 5), (3, 5)],
        [(1, 3), (1, 5), (2, 4), (2, 5), (3, 5)],
    ],
}
"""Table I, read off the paper's matrices (lambda_uv = 1 entries), in the paper's order."""


def test_lin2012_eq19_minimum_springs() -> None:
    # ceil(n(n-1)/4), and N* = n - 1 for n <= 4 as Sec. III says.
    assert [minimum_springs(n) for n in range(2, 11)] == [1, 2, 3, 5, 8, 11, 14, 18, 23]
    assert all(minimum_springs(n) == n - 1 for n in (2, 3, 4))


@pytest.mark.parametrize("n", [2, 3, 4, 5])
def test_lin2012_table1(n: int) -> None:
    masks, _ = ranked(n)
    found = {decode(n, int(m)) for m in masks}
    assert found == {tuple(sorted(c)) for c in TABLE1[n]}
    assert len(masks) == len(TABLE1[n])


def test_lin2012_table1_robustness_19_19_19_18() -> None:
    # Sec. V: "the robustness indexes ... respectively, are 19, 19, 19, and 18".
    assert [robustness(tuple(c)) for c in TABLE1[5]] == [19, 19, 19, 18]
    masks, R = ranked(5)
    assert R.tolist() == [18, 19, 19, 19]
    assert decode(5, int(masks[0])) == tuple(sorted(TABLE1[5][3]))  # Fig. 3(g) first


@pytest.mark.parametrize("n", [6, pytest.param(7, marks=pytest.mark.slow)])
def test_enumeration_matches_naive_filter(n: int) -> None:
    masks, R = ranked(n)
    naive = {encode(n, c) for c in naive_admissible(n)}
    assert set(masks.tolist()) == naive
    assert len(set(masks.tolist())) == masks.size
    assert all(R[i] <= R[i + 1] for i in range(R.size - 1))


def test_counts_n6_to_n8() -> None:
    # Regression of the enumeration (checked against the naive filter up to n = 7).
    assert [ranked(n)[0].size for n in (6, 7, 8)] == [191, 6708, 32936]


@given(st.integers(6, 8), st.integers(0, 10**6))
def test_every_enumerated_matrix_satisfies_c1_c5(n: int, pick: int) -> None:
    masks, R = ranked(n)
    i = pick % masks.size
    pairs = decode(n, int(masks[i]))
    assert conditions(n, pairs) == []
    assert robustness(pairs) == R[i]


@given(st.integers(5, 7), st.integers(0, 2**31))
def test_a_random_matrix_is_listed_iff_it_satisfies_c1_c5(n: int, seed: int) -> None:
    import random

    rnd = random.Random(seed)
    pairs = [(u, v) for u in range(1, n + 1) for v in range(u + 1, n + 1)]
    forced = [(1, n), (2, n)]
    rest = [p for p in pairs if p not in forced]
    pick = tuple(sorted(forced + rnd.sample(rest, minimum_springs(n) - 2)))
    listed = set(ranked(n)[0].tolist())
    assert (encode(n, pick) in listed) == (conditions(n, pick) == [])


def test_topology_contract_example_pages_and_verifies() -> None:
    p = PlanarTopologyProblem(type="planar_topology", links=6, limit=50)
    r = solve_planar_topology(p)
    assert r.minimum_springs == 8 and r.total == 191 and r.count == 50 and r.next_offset == 50
    assert r.verification is not None and r.verification.passed
    rest = solve_planar_topology(p.model_copy(update={"offset": 50, "limit": 1000}))
    assert rest.count == 141 and rest.next_offset is None
    seen = [tuple(map(tuple, c.springs)) for c in r.configurations + rest.configurations]
    assert len(set(seen)) == 191
    Rs = [c.robustness for c in r.configurations + rest.configurations]
    assert Rs == sorted(Rs)
    assert sum(r.robustness_counts.values()) == 191


def test_topology_n10_is_refused_with_n_star() -> None:
    r = solve_planar_topology(PlanarTopologyProblem(type="planar_topology", links=10))
    assert not r.feasible and r.minimum_springs == 23 and r.total is None
    assert "too_many" in (r.reason or "")


def test_conditions_name_what_fails() -> None:
    assert "C1" in conditions(4, ((1, 3), (2, 4), (2, 3)))
    assert "C5" in conditions(4, ((1, 4), (2, 4), (3, 4)))
    assert "C5" in conditions(3, ((1, 3), (2, 3), (1, 2)), count=3)
    assert any(c.startswith("C3") for c in conditions(5, ((1, 5), (2, 5), (3, 5), (2, 4), (3, 4))))


def test_topology_remarks_where_eq19_overcounts() -> None:
    four = solve_planar_topology(PlanarTopologyProblem(type="planar_topology", links=4))
    assert four.remark is None
    r = solve_planar_topology(PlanarTopologyProblem(type="planar_topology", links=5))
    assert r.remark is not None and "4 springs (1S13, 1S14, 1S15, 2S25)" in r.remark


@pytest.mark.parametrize("n", [3, 4, 5, 6, 7])
def test_vectorized_naive_filter_matches_the_pure_python_one(n: int) -> None:
    """The benchmark's baseline lists exactly what the direct recount of C1-C5 admits.

    At n = 7 against the row-by-row list, which the pure-Python filter matches above.
    """
    vec = naive_admissible_vectorized(n)
    assert len(set(vec.tolist())) == vec.size
    expected = set(ranked(n)[0].tolist()) if n == 7 else {encode(n, c) for c in naive_admissible(n)}
    assert set(vec.tolist()) == expected


@pytest.mark.parametrize("n", [2, 3, 4, 5, 6, 7, 8])
def test_pages_by_robustness_level_equal_slices_of_the_ranked_list(n: int) -> None:
    """Paging without the list (counts per R on the graph of row states, each page walked
    from the last row) gives the same ranks as slicing the whole sorted list."""
    masks, R = ranked(n)
    assert sum(c for _, c in robustness_counts(n)) == masks.size
    values, counts = np.unique(R, return_counts=True)
    assert dict(robustness_counts(n)) == dict(zip(values.tolist(), counts.tolist(), strict=True))
    for offset, limit in [
        (0, 1),
        (0, 100),
        (37, 250),
        (masks.size - 3, 100),
        (masks.size, 5),
        (0, masks.size + 1),
    ]:
        offset = max(0, offset)
        pm, pR = ranked_page(n, offset, limit)
        assert pm.tolist() == masks[offset : offset + limit].tolist()
        assert pR.tolist() == R[offset : offset + limit].tolist()


@given(st.integers(5, 8), st.integers(0, 40_000), st.integers(1, 3000))
def test_any_page_is_the_slice_of_the_ranked_list(n: int, offset: int, limit: int) -> None:
    masks, R = ranked(n)
    offset %= masks.size + 1
    pm, pR = ranked_page(n, offset, limit)
    assert pm.tolist() == masks[offset : offset + limit].tolist()
    assert pR.tolist() == R[offset : offset + limit].tolist()


def test_a_page_at_n9_lists_nothing_else(monkeypatch: pytest.MonkeyPatch) -> None:
    """Issue 17, item 5: a page of n = 9 (4.3 million matrices) comes from the graph of row
    states, without the list; its matrices recount as admissible, in R order."""
    import tracemalloc

    from solvers.planar import topology, topology_paging

    def listing(n: int) -> None:
        raise AssertionError("the whole list was built for a page")

    monkeypatch.setattr(topology, "_ranked_keys", listing)
    topology_paging.graph.cache_clear()
    tracemalloc.start()
    try:
        r = solve_planar_topology(
            PlanarTopologyProblem(type="planar_topology", links=9, offset=2_000_000, limit=100)
        )
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert r.total == 4_337_533  # the listing's count (it took 10-16 s and 100 MB to build)
    assert sum(r.robustness_counts.values()) == r.total
    assert r.verification is not None and r.verification.passed and r.count == 100
    Rs = [c.robustness for c in r.configurations]
    assert Rs == sorted(Rs)
    assert [robustness(tuple(map(tuple, c.springs))) for c in r.configurations] == Rs
    assert peak < 50 * 2**20
