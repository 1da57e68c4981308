"""Buildable planar arms (issue 13): limits stated and enforced, rates chosen, round trips.

Every design here is checked by the independent point-position energy of
solvers/planar/check.py (``assert_verified``), its attachments against the regions by
their reported link-frame points, and its length extremes against a dense posture grid.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from schemas.planar import DEFAULT_RATE_MAX, DEFAULT_RATE_MIN, PlanarArmProblem, PlanarArmResult
from solvers.planar import solve_planar_arm
from solvers.planar.arm import Arm
from solvers.planar.check import Springs, attachment_points, link_angles
from solvers.planar.warnings import planar_arm_warnings
from solvers.warnings import WarningThresholds
from tests import contract
from tests.benchmarks.bench_planar import _arm
from tests.helpers import assert_verified

FORCE_MULTIPLE = WarningThresholds().force_weight_ratio
"""The issue's "default multiple": ``force_over_weight``'s default threshold (10)."""


def _inside(problem: PlanarArmProblem, result: PlanarArmResult) -> None:
    """Every attachment in its link's default region, every rate in the default range."""
    lim = problem.limits_or_default
    r = [0.0, 0.0] + [lk.length for lk in problem.links]
    reach = max(r)
    eps = 1e-9
    for s in result.springs:
        assert DEFAULT_RATE_MIN * (1 - eps) <= s.rate <= DEFAULT_RATE_MAX * (1 + eps)
        for link, (x, y) in ((s.between[0], s.point_on_u), (s.between[1], s.point_on_v)):
            if link == 1:
                assert abs(x) <= reach + eps and abs(y) <= reach + eps, (s.between, x, y)
            else:
                assert -lim.behind_joint * r[link] - eps <= x <= r[link] + eps, (s.between, x)
                assert abs(y) <= lim.bracket + eps, (s.between, y)


def _weight(problem: PlanarArmProblem) -> float:
    return problem.gravity * sum(lk.mass for lk in problem.links)


def _peak_force(problem: PlanarArmProblem, s: Any) -> float:
    """A spring's largest force over the workspace, from its returned rate and ends alone:
    a zero-free-length spring is longest with every link between its ends in line,
    k (|end on u from J(u,u+1)| + the links between + |end on v from J(v-1,v)|)."""
    r = [0.0, 0.0] + [lk.length for lk in problem.links]
    u, v = s.between
    from_distal = np.hypot(s.point_on_u[0] - (r[u] if u > 1 else 0.0), s.point_on_u[1])
    return float(s.rate * (from_distal + sum(r[u + 1 : v]) + np.hypot(*s.point_on_v)))


@pytest.mark.parametrize(
    "n", [4, pytest.param(5, marks=pytest.mark.slow), pytest.param(6, marks=pytest.mark.slow)]
)
def test_default_search_with_payload_is_buildable(n: int) -> None:
    # Table II's arm with a 20 kg payload link (the benchmark's arms), no rate given: the
    # answer balances, sits in the default regions and pulls at most the default multiple
    # of the weight, so it carries neither warning (issue 13's check).
    problem = PlanarArmProblem(type="planar_arm", links=_arm(n))
    result = solve_planar_arm(problem)
    assert_verified(result, min_samples=1000)
    assert result.search is not None and result.search.designs
    peaks = []
    for design in result.search.designs:
        assert design.feasible
        _inside(problem, design)
        peak = max(_peak_force(problem, s) for s in design.springs)
        assert peak == pytest.approx(max(s.force_max for s in design.springs), rel=1e-6)
        peaks.append(peak)
    assert peaks == sorted(peaks)  # ranked by the objective, the largest force
    assert peaks[0] <= FORCE_MULTIPLE * _weight(problem)
    codes = {w.code for w in planar_arm_warnings(problem, result, WarningThresholds())}
    assert not codes & {"force_over_weight", "attachment_off_link", "attachment_off_region"}


@pytest.mark.slow
def test_ten_newton_per_metre_spring_is_never_a_121_m_attachment() -> None:
    req = contract.example("planar-arm-lin2012.json")["problem"]
    req["springs"][2]["rate"] = 10.0
    fixed = solve_planar_arm(PlanarArmProblem.model_validate(req))
    reach = sum(lk["length"] for lk in req["links"])
    if fixed.feasible:
        assert max(max(s.a, s.b) for s in fixed.springs) <= 50 * reach
    else:
        assert fixed.code in {"out_of_bounds", "no_solution", "inconsistent"}
        assert fixed.reason and fixed.code in fixed.reason
    # Leaving that rate to the solver: a bounded design, or infeasible naming the limit.
    del req["springs"][2]["rate"]
    problem = PlanarArmProblem.model_validate(req)
    chosen = solve_planar_arm(problem)
    if chosen.feasible:
        assert_verified(chosen, min_samples=1000)
        _inside(problem, chosen)
        assert chosen.springs[0].rate == 1000.0 and chosen.springs[1].rate == 600.0
    else:
        assert chosen.code is not None and chosen.code.startswith("limit_")
        assert chosen.exceeded and all(e.excess > 0 for e in chosen.exceeded)


@pytest.mark.parametrize(
    "extra", [{"springs": [{"between": [1, 2], "rate": 100.0}]}, {"rate": 100.0}, {}]
)
def test_com_on_the_joint_needs_no_spring(extra: dict[str, Any]) -> None:
    req = {"type": "planar_arm", "links": [{"length": 0.3, "mass": 1.0, "com": 0.0}], **extra}
    result = solve_planar_arm(PlanarArmProblem.model_validate(req))
    assert result.feasible and result.code == "no_spring_needed"
    assert result.springs == []
    assert result.verification is not None and result.verification.passed


@pytest.mark.parametrize(
    ("rate", "mass"), [(1e7, 1.0), (1e8, 1.0), (2e8, 2.0), (3e8, 1.0), (1e9, 1.0)]
)
def test_stiff_springs_answer_without_overflow(rate: float, mass: float) -> None:
    req = {
        "type": "planar_arm",
        "links": [{"length": 0.3, "mass": mass, "com": 0.2}],
        "springs": [{"between": [1, 2], "rate": rate}],
    }
    result = solve_planar_arm(PlanarArmProblem.model_validate(req))
    # Whether the finite-difference check resolves such stiff springs is issue 17's; here
    # the solve must answer and the attachments must satisfy k a b = m g s exactly.
    s = result.springs[0]
    assert s.rate * s.a * s.b == pytest.approx(mass * 9.81 * 0.2, rel=1e-8)


def _posted_back(problem: PlanarArmProblem, result: PlanarArmResult) -> PlanarArmProblem:
    req = problem.model_dump(exclude_none=True)
    for key in ("rate", "configuration"):
        req.pop(key, None)
    req["springs"] = [
        {
            "between": s.between,
            "rate": s.rate,
            "a": s.a,
            "alpha_deg": s.alpha_deg,
            "b": s.b,
            "beta_deg": s.beta_deg,
        }
        for s in result.springs
    ]
    return PlanarArmProblem.model_validate(req)


@pytest.mark.parametrize("case", ["table3", "chosen", "search"])
def test_returned_design_round_trips(case: str) -> None:
    req = contract.example("planar-arm-lin2012.json")["problem"]
    if case == "chosen":
        for s in req["springs"]:
            del s["rate"]
    if case == "search":
        req = {"type": "planar_arm", "links": _arm(4)}
    problem = PlanarArmProblem.model_validate(req)
    first = solve_planar_arm(problem)
    again = solve_planar_arm(_posted_back(problem, first))
    assert first.feasible and again.feasible
    assert again.verification is not None and first.verification is not None
    assert again.verification.passed == first.verification.passed
    for a, b in zip(first.springs, again.springs, strict=True):
        assert b.point_on_u == pytest.approx(a.point_on_u, abs=1e-12)
        assert b.point_on_v == pytest.approx(a.point_on_v, abs=1e-12)
        assert b.force_max == pytest.approx(a.force_max, rel=1e-12)


def test_length_extremes_hold_over_the_workspace() -> None:
    # A two-link arm with rates chosen: the reported shortest and longest lengths are the
    # workspace's, so a dense grid of postures never passes them and comes within 1e-4.
    problem = PlanarArmProblem(
        type="planar_arm",
        links=_arm(3)[:1] + _arm(3)[-1:],
        springs=[{"between": [1, 3]}, {"between": [2, 3]}],
    )
    result = solve_planar_arm(problem)
    assert_verified(result, min_samples=1000)
    arm = Arm.from_problem(problem)
    sp = result.springs
    springs = Springs(
        ((1, 3), (2, 3)),
        np.array([s.rate for s in sp]),
        np.array([s.a for s in sp]),
        np.deg2rad([s.alpha_deg for s in sp]),
        np.array([s.b for s in sp]),
        np.deg2rad([s.beta_deg for s in sp]),
    )
    g = np.linspace(-np.pi, np.pi, 721)
    phi = np.stack(np.meshgrid(g, g), axis=-1).reshape(-1, 2)
    on_u, on_v = attachment_points(arm, springs, link_angles(arm, phi))
    lengths = np.linalg.norm(on_v - on_u, axis=-1)
    for j, s in enumerate(sp):
        assert lengths[:, j].min() >= s.length_min - 1e-12
        assert lengths[:, j].max() <= s.length_max + 1e-12
        assert lengths[:, j].min() == pytest.approx(s.length_min, abs=1e-4)
        assert lengths[:, j].max() == pytest.approx(s.length_max, abs=1e-4)


def test_force_limit_binds_and_is_named() -> None:
    problem = PlanarArmProblem(
        type="planar_arm",
        links=_arm(4),
        springs=[{"between": [1, 3]}, {"between": [1, 4]}, {"between": [2, 4]}],
        limits={"force_max": 50.0},
    )
    result = solve_planar_arm(problem)
    assert not result.feasible
    assert result.code is not None and result.code.startswith("limit_")
    assert result.exceeded


def test_wide_limits_keep_the_fixed_rate_solution() -> None:
    # Stated limits wide enough for Table III: the bounded route finds a design as good.
    req = contract.example("planar-arm-lin2012.json")["problem"]
    req["limits"] = {
        "regions": [{"link": u, "along": [-2.0, 2.0], "across": [-2.0, 2.0]} for u in (1, 2, 3, 4)]
    }
    result = solve_planar_arm(PlanarArmProblem.model_validate(req))
    assert_verified(result, min_samples=1000)
    assert [s.rate for s in result.springs] == [1000.0, 600.0, 8000.0]


def _spring_energy_mean(
    problem: PlanarArmProblem, result: PlanarArmResult, per_joint: int = 6
) -> float:
    """Mean stored spring energy over the workspace, from the returned link-frame ends alone.

    Forward kinematics written here (not solvers/planar/check.py): link u turns by the sum
    of the joint angles before it, each end sits at its joint plus x q_u + y q_u^perp. On a
    grid of ``per_joint`` equally spaced angles per joint every cross term cos(theta_v -
    theta_u) of |spring|^2 averages to exactly zero, so this mean is exact.
    """
    r = [lk.length for lk in problem.links]
    g = np.linspace(0.0, 2 * np.pi, per_joint, endpoint=False)
    grid = np.stack(np.meshgrid(*[g] * len(r), indexing="ij"), -1).reshape(-1, len(r))
    theta0 = np.deg2rad(problem.ground_angle_deg)
    total = 0.0
    for phi in grid:
        ang = np.concatenate([[theta0], theta0 + np.cumsum(phi)])  # links 1..n
        q = np.exp(1j * ang)
        joints = np.concatenate([[0.0], np.cumsum(np.array(r) * q[1:])])  # J12, J23, ...
        for s in result.springs:
            ends = []
            for link, (x, y) in zip(s.between, (s.point_on_u, s.point_on_v), strict=True):
                ends.append(joints[max(link - 2, 0)] + (x + 1j * y) * q[link - 1])
            total += 0.5 * s.rate * abs(ends[1] - ends[0]) ** 2
    return total / len(grid)


def _chosen(objective: str) -> PlanarArmProblem:
    req = contract.example("planar-arm-lin2012.json")["problem"]
    for s in req["springs"]:
        del s["rate"]
    req["limits"] = {"objective": objective}
    return PlanarArmProblem.model_validate(req)


def test_energy_objective_stores_less_energy() -> None:
    # Table III's arrangement, rates chosen: least stored energy against the default's
    # least peak force, each better at its own measure, by the sampled springs themselves.
    by_force, by_energy = _chosen("max_force"), _chosen("energy")
    force_design, energy_design = solve_planar_arm(by_force), solve_planar_arm(by_energy)
    for problem, design in ((by_force, force_design), (by_energy, energy_design)):
        assert_verified(design, min_samples=1000)
        _inside(problem, design)
    e_force = _spring_energy_mean(by_force, force_design)
    e_energy = _spring_energy_mean(by_energy, energy_design)
    assert e_energy == pytest.approx(energy_design.objective, rel=1e-9)  # eq. (31)'s energy
    assert e_energy < 0.95 * e_force
    peak = {
        name: max(_peak_force(p, s) for s in d.springs)
        for name, p, d in (("force", by_force, force_design), ("energy", by_energy, energy_design))
    }
    assert peak["force"] < peak["energy"]


@pytest.mark.slow
def test_springs_objective_uses_fewest_springs() -> None:
    # The 4-DOF payload arm: the default (least peak force) takes a fifth spring to lower
    # the peak; `springs` keeps the fewest that balance, both verified independently.
    links = _arm(5)
    fewest = PlanarArmProblem(type="planar_arm", links=links, limits={"objective": "springs"})
    default = PlanarArmProblem(type="planar_arm", links=links)
    a, b = solve_planar_arm(fewest), solve_planar_arm(default)
    assert_verified(a, min_samples=1000)
    assert_verified(b, min_samples=1000)
    assert a.search is not None and b.search is not None
    assert len(a.springs) == a.search.minimum_springs_found
    assert all(len(d.springs) == len(a.springs) for d in a.search.designs)
    assert len(a.springs) < len(b.springs)
    peak_a = max(_peak_force(fewest, s) for s in a.springs)
    peak_b = max(_peak_force(default, s) for s in b.springs)
    assert peak_b < peak_a


def _sampled_lengths(
    problem: PlanarArmProblem, result: PlanarArmResult, per_joint: int = 90
) -> np.ndarray:
    """Each spring's length at every posture of a full grid (own kinematics, as
    :func:`_spring_energy_mean`), shape (postures, springs)."""
    r = np.array([lk.length for lk in problem.links])
    g = np.linspace(-np.pi, np.pi, per_joint, endpoint=False)
    phi = np.stack(np.meshgrid(*[g] * len(r), indexing="ij"), -1).reshape(-1, len(r))
    theta0 = np.deg2rad(problem.ground_angle_deg)
    ang = np.hstack([np.full((len(phi), 1), theta0), theta0 + np.cumsum(phi, axis=1)])
    q = np.exp(1j * ang)  # q_1 .. q_n
    joints = np.hstack([np.zeros((len(phi), 1)), np.cumsum(r * q[:, 1:], axis=1)])
    out = []
    for s in result.springs:
        ends = [
            joints[:, max(link - 2, 0)] + complex(x, y) * q[:, link - 1]
            for link, (x, y) in zip(s.between, (s.point_on_u, s.point_on_v), strict=True)
        ]
        out.append(np.abs(ends[1] - ends[0]))
    return np.stack(out, axis=1)


@pytest.mark.slow
def test_length_min_holds_over_the_workspace() -> None:
    # The 3-DOF payload arm: its default design lets the ground spring to link 4 fold to
    # nothing; with length_min 0.1 m every spring stays longer everywhere, as sampled.
    links = _arm(4)
    free = PlanarArmProblem(type="planar_arm", links=links)
    bound = PlanarArmProblem(type="planar_arm", links=links, limits={"length_min": 0.1})
    a, b = solve_planar_arm(free), solve_planar_arm(bound)
    assert_verified(a, min_samples=1000)
    assert_verified(b, min_samples=1000)
    assert _sampled_lengths(free, a).min() < 0.05
    lengths = _sampled_lengths(bound, b)
    assert lengths.min() >= 0.1 - 1e-9
    for j, s in enumerate(b.springs):
        assert s.length_min >= 0.1 - 1e-9
        assert lengths[:, j].min() == pytest.approx(s.length_min, abs=2e-3)


def test_length_min_constraint_points_out_of_a_fold() -> None:
    # Where a spring folds to zero length its constraint must still say which way is out:
    # clipped at zero (as the exact shortest length is), SLSQP saw a flat constraint.
    from solvers.planar.bounded import BoundedProgram, RatedBalance
    from solvers.planar.limits import box, length_range

    links = _arm(4)
    problem = PlanarArmProblem(type="planar_arm", links=links)
    design = solve_planar_arm(problem)
    pairs = [(s.between[0], s.between[1]) for s in design.springs]
    arm = Arm.from_problem(problem)
    k = np.array([s.rate for s in design.springs])
    A = np.array([s.a * np.exp(1j * np.deg2rad(s.alpha_deg)) for s in design.springs])
    B = np.array([s.b * np.exp(1j * np.deg2rad(s.beta_deg)) for s in design.springs])
    folded = int(np.argmin(length_range(arm, pairs, A, B)[0]))
    assert length_range(arm, pairs, A, B)[0][folded] == 0.0
    lim = problem.limits_or_default.model_copy(update={"length_min": 0.1})
    p = BoundedProgram(
        RatedBalance.build(arm, pairs),
        box(arm, pairs, lim, None),
        "max_force",
        arm.gravity_scale(),
        arm.g * float(np.sum(arm.m[2:])),
    )
    z = p.v.join(k, np.concatenate([A.real, A.imag, B.real, B.imag]))
    g0 = p.inequalities(z)[folded]
    grad = [(p.inequalities(z + dz)[folded] - g0) / 1e-6 for dz in np.eye(z.size) * 1e-6]
    assert np.max(np.abs(grad)) > 0.1
