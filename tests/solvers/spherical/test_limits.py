"""Buildable spherical chains (issue 13): rates chosen within limits, limits enforced, round trip.

Every design is checked by the chain's independent point-position energy
(solvers/spherical/energy.py) through ``assert_verified``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from schemas.spherical import SphericalChainProblem, SphericalLimits
from solvers.spherical import solve_spherical_chain
from tests import contract
from tests.helpers import assert_verified


def _request(**extra: Any) -> dict[str, Any]:
    req = contract.example("spherical-chain-3.json")["problem"]
    req.pop("rate", None)
    return req | extra


def test_rates_chosen_put_base_points_within_reach() -> None:
    problem = SphericalChainProblem.model_validate(_request())
    result = solve_spherical_chain(problem)
    assert_verified(result)
    lim = SphericalLimits()
    reach = 2 * max(float(np.linalg.norm(lk.com)) for lk in problem.links) + 0.05
    for sp in result.springs:
        assert lim.rate_min <= sp.rate <= lim.rate_max
        assert np.linalg.norm(sp.base_point) <= reach + 1e-12
        assert sp.base_height >= lim.base_height_min
        # the least peak force within reach: m g + k |P|, k = max(rate_min, m g / reach)
        lk = problem.links[sp.link - 1]
        w = lk.mass * problem.gravity
        assert sp.rate == pytest.approx(max(lim.rate_min, w / reach))


def test_stiff_spring_leaves_the_limits_and_says_which() -> None:
    # k = 1e9: base points nanometres above O (issue 13), reported feasible without limits.
    old = solve_spherical_chain(SphericalChainProblem.model_validate(_request(rate=1e9)))
    assert old.springs and min(sp.base_height for sp in old.springs) < 1e-7
    bounded = solve_spherical_chain(
        SphericalChainProblem.model_validate(_request(rate=1e9, limits={}))
    )
    assert not bounded.feasible
    assert bounded.code in {"limit_rate", "limit_attachment"}
    assert bounded.reason and "Link" in bounded.reason


def test_force_limit_binds() -> None:
    result = solve_spherical_chain(
        SphericalChainProblem.model_validate(_request(limits={"force_max": 1.0}))
    )
    assert not result.feasible and result.code == "limit_force"


@pytest.mark.parametrize("chosen", [True, False])
def test_returned_springs_round_trip(chosen: bool) -> None:
    req = _request() if chosen else _request(rate=250.0)
    first = solve_spherical_chain(SphericalChainProblem.model_validate(req))
    # Post the returned rates back (the attachment is the paper's default, the centre of
    # mass, and the base point follows from the rate): the same verdict and springs.
    rates = [1.0] * len(req["links"])
    for sp in first.springs:
        rates[sp.link - 1] = sp.rate
    back = {k: v for k, v in req.items() if k != "rate"} | {"rates": rates}
    again = solve_spherical_chain(SphericalChainProblem.model_validate(back))
    assert again.feasible == first.feasible
    for a, b in zip(first.springs, again.springs, strict=True):
        assert b.base_point == pytest.approx(a.base_point, abs=1e-15)
        assert b.attachment == pytest.approx(a.attachment, abs=1e-15)


def test_attachment_placed_for_the_least_peak_force() -> None:
    # Rates chosen with attachment_reach: B_i = lambda P_i on the line through O and the
    # centre of mass, at most that far from O, base point h = m g / (k lambda) above O,
    # placed for the least peak force; the centre of mass (lambda = 1) is one candidate,
    # so no spring pulls harder than there, and here some pull less.
    base = SphericalChainProblem.model_validate(_request())
    far = 2 * max(float(np.linalg.norm(lk.com)) for lk in base.links)
    placed = SphericalChainProblem.model_validate(_request(limits={"attachment_reach": far}))
    a, b = solve_spherical_chain(base), solve_spherical_chain(placed)
    assert_verified(a)
    assert_verified(b)
    lim = SphericalLimits()
    reach = far + 0.05
    for sa, sb in zip(a.springs, b.springs, strict=True):
        lk = base.links[sb.link - 1]
        c, B = np.asarray(lk.com), np.asarray(sb.attachment)
        assert np.linalg.norm(B) <= far * (1 + 1e-12)
        assert np.cross(B, c) == pytest.approx(np.zeros(3), abs=1e-12)  # on the line O-P
        lam = float(B @ c / (c @ c))
        w = lk.mass * base.gravity
        assert sb.base_height == pytest.approx(w / (sb.rate * lam), rel=1e-9)
        assert np.linalg.norm(sb.base_point) <= reach * (1 + 1e-12)
        assert sb.rate >= lim.rate_min * (1 - 1e-12)
        # The peak-force bound k (lambda |P| + h) scanned over lambda (0.05 .. far / |P|):
        # none lower than the chosen one.
        size = float(np.linalg.norm(c))
        lams = np.linspace(0.05, far / size, 4001)
        ks = np.maximum(lim.rate_min, w / (lams * reach))
        bound = ks * lams * size + w / lams
        assert sb.rate * (lam * size + sb.base_height) <= bound.min() * (1 + 1e-6)
        assert sb.force_max <= sa.force_max * (1 + 1e-9)
    assert any(
        sb.force_max < 0.99 * sa.force_max for sa, sb in zip(a.springs, b.springs, strict=True)
    )
    # The placed design posted back with its rates and attachments: the same springs.
    req = _request()
    req["rates"] = [sp.rate for sp in b.springs]
    for lk, sp in zip(req["links"], b.springs, strict=True):
        lk["spring"] = {"attachment": sp.attachment}
    again = solve_spherical_chain(SphericalChainProblem.model_validate(req))
    assert again.feasible
    for x, y in zip(b.springs, again.springs, strict=True):
        assert y.base_point == pytest.approx(x.base_point, abs=1e-12)
