"""The verified search; where the paper's count (eq. 19) and Table I disagree with what solves."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from schemas.planar import PlanarArmProblem
from solvers.planar import solve_planar_arm
from solvers.planar.admissible import minimum_springs
from solvers.planar.arm import Arm
from solvers.planar.arrangement import solve_arrangement
from solvers.planar.stiffness import gravity_blocks
from tests.helpers.planar import example

FIVE_LINKS = [
    {"length": 0.127, "mass": 4.55, "com": 0.127},
    {"length": 0.757, "mass": 11.42, "com": 0.378},
    {"length": 0.5, "mass": 6.0, "com": 0.25},
    {"length": 0.28, "mass": 20.0, "com": 0.14},
]
TABLE1_FAILING = [[1, 4], [1, 5], [2, 4], [2, 5], [3, 5]]
"""Table I's third 4-DOF matrix: K12 and K13 are reached only by k14 A14 + k15 A15."""


def _random_arm(rng: np.random.Generator, n: int) -> list[dict[str, float]]:
    links = []
    for _ in range(n - 1):
        length = float(rng.uniform(0.1, 1.0))
        links.append(
            {
                "length": length,
                "mass": float(rng.uniform(0.5, 30)),
                "com": float(length * rng.uniform(0.05, 0.95)),
                "com_offset": float(rng.uniform(-0.05, 0.05)),
            }
        )
    return links


def test_contract_search_example_finds_the_paper_arrangement() -> None:
    p = PlanarArmProblem.model_validate(example("planar-arm-search"))
    seen: list[float] = []
    r = solve_planar_arm(p, progress=lambda f, _s: seen.append(f))
    assert r.search is not None
    s = r.search
    assert s.minimum_springs_found == 3 == s.paper_minimum
    assert s.paper_admissible == 1 and s.paper_admissible_failing == []
    assert [c.springs for c in s.counts] == [2, 3]
    assert s.counts[0].verified == 0 and s.counts[1].candidates == 4
    best = s.designs[0]
    assert [sp.between for sp in best.springs] == [[1, 3], [1, 4], [2, 4]]
    assert best.feasible and best.verification is not None and best.verification.passed
    assert r.feasible and r.springs == best.springs  # the top level is the best design
    assert seen[-1] == 1.0 and seen == sorted(seen)


def test_search_n5_finds_fewer_springs_than_eq19() -> None:
    p = PlanarArmProblem(type="planar_arm", links=FIVE_LINKS, rate=1000.0)
    r = solve_planar_arm(p)
    s = r.search
    assert s is not None
    assert s.paper_minimum == minimum_springs(5) == 5
    assert s.minimum_springs_found == 4  # below N*
    four = [d for d in s.designs if len(d.springs) == 4]
    assert [[sp.between for sp in d.springs] for d in four] == [[[1, 3], [1, 4], [1, 5], [2, 5]]]
    assert all(d.verification is not None and d.verification.passed for d in s.designs)
    # Designs: the fewest springs first, then by R and pretensile energy.
    keys = [(len(d.springs), d.robustness, d.pretensile_energy) for d in s.designs]
    assert keys == sorted(keys)
    failing = {tuple(map(tuple, f.springs)): f.reason for f in s.paper_admissible_failing}
    assert list(failing) == [tuple(map(tuple, TABLE1_FAILING))]
    assert failing[tuple(map(tuple, TABLE1_FAILING))].startswith("inconsistent")
    assert s.counts[0].springs == 2 and all(c.verified == 0 for c in s.counts[:2])


@settings(max_examples=25)
@given(st.integers(0, 2**31))
def test_table1_matrix_fails_for_any_arm_unless_gk12_r2_equals_gk13_r3(seed: int) -> None:
    rng = np.random.default_rng(seed)
    links = _random_arm(rng, 5)
    p = PlanarArmProblem(
        type="planar_arm",
        links=links,
        ground_angle_deg=float(rng.uniform(0, 360)),
        springs=[{"between": b, "rate": float(rng.uniform(200, 5000))} for b in TABLE1_FAILING],
    )
    arm = Arm.from_problem(p)
    G = gravity_blocks(arm)
    # The proof: k14 conj(A14) + k15 conj(A15) = gK12 / r2 = gK13 / r3 is impossible.
    assert abs(G[2] / arm.r[2] - G[3] / arm.r[3]) > 1e-6 * abs(G[2] / arm.r[2])
    r = solve_planar_arm(p)
    assert not r.feasible and (r.reason or "").startswith("inconsistent")


@settings(max_examples=12)
@given(st.integers(4, 8), st.integers(0, 2**31))
def test_n_minus_1_springs_balance_any_arm(n: int, seed: int) -> None:
    # 1S1v for v = 3..n and 2S2n: n - 1 springs, against N* = ceil(n(n-1)/4) (eq. 19).
    rng = np.random.default_rng(seed)
    pairs = tuple(sorted([(1, v) for v in range(3, n + 1)] + [(2, n)]))
    p = PlanarArmProblem(
        type="planar_arm",
        links=_random_arm(rng, n),
        ground_angle_deg=float(rng.uniform(0, 360)),
        springs=[{"between": list(b), "rate": float(rng.uniform(200, 5000))} for b in pairs],
    )
    r = solve_planar_arm(p)
    assert r.feasible, r.reason
    assert r.verification is not None and r.verification.passed
    assert len(r.springs) == n - 1 <= minimum_springs(n)


def test_search_reports_no_design_honestly() -> None:
    # Only two springs allowed on the 3-DOF arm: C1 and C2 force 1S14, 2S24, which fail.
    p = PlanarArmProblem.model_validate({**example("planar-arm-search"), "max_springs": 2})
    r = solve_planar_arm(p)
    assert not r.feasible and r.search is not None
    assert r.search.minimum_springs_found is None and r.search.designs == []
    assert (r.reason or "").startswith("no_design")


def test_quick_mode_still_solves_what_is_solvable() -> None:
    p = PlanarArmProblem(type="planar_arm", links=FIVE_LINKS, rate=1000.0)
    arm = Arm.from_problem(p)
    res, att = solve_arrangement(
        arm, p, ((1, 3), (1, 4), (1, 5), (2, 5)), np.full(4, 1000.0), quick=True
    )
    assert att.code == "solved" and res.feasible
