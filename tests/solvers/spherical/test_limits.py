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
    bounded = solve_spherical_chain(SphericalChainProblem.model_validate(
        _request(rate=1e9, limits={})))
    assert not bounded.feasible
    assert bounded.code in {"limit_rate", "limit_attachment"}
    assert bounded.reason and "Link" in bounded.reason


def test_force_limit_binds() -> None:
    result = solve_spherical_chain(SphericalChainProblem.model_validate(
        _request(limits={"force_max": 1.0})))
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
