"""Buildable spring_fit results (issue 13): attachments on the links, round trips, defaults.

Checked by the fit's independent energy route (solvers/fit/energy.py, ``assert_verified``)
and, for the lengths, by a dense posture grid.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from schemas.fit import DEFAULT_FREE_LENGTH_RATIO, FitPlanarArm, PlanarAttachment, SpringFitProblem
from solvers.fit import solve_spring_fit
from solvers.fit.energy import RealSpring, spring_lengths
from tests.helpers import assert_verified
from tests.helpers.fit import lin_request, link_request


def _between(request: dict[str, Any]) -> dict[str, Any]:
    for spring in request["springs"]:
        spring["between"] = spring.pop("attachment")["between"]
    request["search"]["start"] = "request"
    return request


def _on_link(problem: SpringFitProblem, att: PlanarAttachment) -> None:
    """Each end within the planar default region (a half-link tail, a 5 cm bracket) plus
    the outer search's radius."""
    mech = problem.mechanism
    assert isinstance(mech, FitPlanarArm)
    links = mech.links
    radius = problem.search.radius if problem.search.enabled else 0.0
    u, v = att.between
    for link, dist, ang, distal in (
        (u, att.a, att.alpha_deg, True),
        (v, att.b, att.beta_deg, False),
    ):
        if link == 1:
            continue
        r = links[link - 2].length
        x = dist * np.cos(np.radians(ang)) + (r if distal else 0.0)
        y = dist * np.sin(np.radians(ang))
        assert -0.5 * r - radius - 1e-9 <= x <= r + radius + 1e-9, (att, x)
        assert abs(y) <= 0.05 + radius + 1e-9, (att, y)


@pytest.mark.parametrize("search", [False, pytest.param(True, marks=pytest.mark.slow)])
def test_planar_start_is_on_the_links_and_round_trips(search: bool) -> None:
    req = _between(lin_request(search=search))
    problem = SpringFitProblem.model_validate(req)
    first = solve_spring_fit(problem)
    assert_verified(first)
    for sp in first.springs:
        assert isinstance(sp.attachment, PlanarAttachment)
        _on_link(problem, sp.attachment)
    # Post the returned springs back: same verdict, same springs.
    back = lin_request(search=False)
    for spec, sp in zip(back["springs"], first.springs, strict=True):
        spec["attachment"] = sp.attachment.model_dump()
    back["search"]["start"] = "request"
    again = solve_spring_fit(SpringFitProblem.model_validate(back))
    assert again.feasible == first.feasible
    assert again.check is not None and first.check is not None
    assert again.check.max_fraction <= first.check.max_fraction * (1 + 1e-6) + 1e-9


def test_fixed_attachment_round_trips() -> None:
    req = link_request(
        attachment={"base": [0.0, 0.1], "point": [0.0, 0.3]}, free_length={"min": 0.0, "max": 0.5}
    )
    problem = SpringFitProblem.model_validate(req)
    first = solve_spring_fit(problem)
    back = link_request(
        attachment=first.springs[0].attachment.model_dump(), free_length={"min": 0.0, "max": 0.5}
    )
    again = solve_spring_fit(SpringFitProblem.model_validate(back))
    assert again.feasible == first.feasible
    assert again.springs[0].rate == pytest.approx(first.springs[0].rate, rel=1e-6)


@pytest.mark.parametrize("attachment", [None, {"base": [0.0, 0.1], "point": [0.0, 0.3]}])
def test_com_on_the_pivot_needs_no_spring(attachment: dict[str, Any] | None) -> None:
    req = link_request(**({"attachment": attachment} if attachment else {}))
    req["mechanism"]["com"] = 0.0
    res = solve_spring_fit(SpringFitProblem.model_validate(req))
    assert res.feasible and res.code == "no_spring_needed"
    assert all(not sp.used and sp.force == [0.0, 0.0] for sp in res.springs)
    assert res.verification is not None and res.verification.passed


def test_default_free_length_ratio_rules_out_a_10_mm_spring_stretched_by_a_metre() -> None:
    spring = {
        "attachment": {"base": [0.0, 0.5], "point": [0.0, 0.45]},
        "free_length": {"min": 0.0, "max": 1.0},
    }
    res = solve_spring_fit(SpringFitProblem.model_validate(link_request(**spring)))
    for sp in res.springs:
        if sp.used:
            assert sp.free_length >= DEFAULT_FREE_LENGTH_RATIO * sp.length[1] - 1e-9
    old = solve_spring_fit(
        SpringFitProblem.model_validate(link_request(**spring, min_free_length_ratio=0.0))
    )
    assert old.springs[0].free_length < DEFAULT_FREE_LENGTH_RATIO * old.springs[0].length[1]


def test_com_offset_is_balanced_by_the_planar_start() -> None:
    req = _between(lin_request(search=False, ideal=True))
    # copies: the factory's links are shared by every test
    req["mechanism"]["links"] = [lk | {"com_offset": 0.03} for lk in req["mechanism"]["links"]]
    res = solve_spring_fit(SpringFitProblem.model_validate(req))
    assert_verified(res)
    assert res.check is not None and res.check.max_fraction < 1e-6


def test_reported_lengths_are_the_workspace_extremes() -> None:
    req = link_request(
        attachment={"base": [0.05, 0.2], "point": [0.02, 0.35]},
        free_length={"min": 0.0, "max": 0.5},
    )
    req["workspace"]["check_samples"] = 100
    problem = SpringFitProblem.model_validate(req)
    res = solve_spring_fit(problem)
    sp = res.springs[0]
    grid = np.radians(np.linspace(-120, 120, 24001))[:, None]
    real = [RealSpring(sp.attachment, sp.rate, sp.free_length, sp.initial_tension)]
    s = spring_lengths(problem.mechanism, grid, real)[:, 0]
    assert sp.length[0] <= s.min() + 1e-9 and sp.length[0] == pytest.approx(s.min(), abs=1e-7)
    assert sp.length[1] >= s.max() - 1e-9 and sp.length[1] == pytest.approx(s.max(), abs=1e-7)
    # tension only holds at the true shortest length, not only at the samples
    assert sp.length[0] >= sp.free_length - 1e-6 or res.code == "length_between_samples"
