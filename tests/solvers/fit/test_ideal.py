"""Zero-free-length starts: the planar_arm and spherical_chain solvers, and the closed form."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

from schemas.fit import PlanarAttachment, SpringFitProblem
from solvers.fit import ideal, solve_spring_fit
from tests.helpers.fit import LIN_TABLE3, zero_free_length

Factory = Callable[..., dict[str, Any]]


def _by_between(request: dict[str, Any]) -> dict[str, Any]:
    for spring in request["springs"]:
        spring["between"] = spring.pop("attachment")["between"]
    request["search"]["start"] = "request"
    return request


def test_lin2012_table3_from_the_planar_solver(lin: Factory) -> None:
    """The paper's planar_arm start reproduces Table III to its printed digits, exactly balanced."""
    req = _by_between(lin(ideal=True, search=False))
    req["mechanism"]["start_limits"] = "none"  # Table III leaves the default regions
    problem = SpringFitProblem.model_validate(req)
    res = solve_spring_fit(problem)
    assert res.ideal_source == ideal.PLANAR_SOLVER
    assert res.check is not None and res.check.max_fraction < 1e-8
    for sp, (between, k, a, alpha, b, beta) in zip(res.springs, LIN_TABLE3, strict=True):
        att = sp.attachment
        assert isinstance(att, PlanarAttachment) and att.between == between
        assert sp.rate == pytest.approx(k, rel=1e-6)  # the LP keeps the rates of the design
        # b_2 = k_1 b_1 / k_2 = 0.19875 prints as .198 in the paper (truncated, not rounded).
        assert att.a == pytest.approx(a, abs=1e-3) and att.b == pytest.approx(b, abs=1e-3)
        for got, want in ((att.alpha_deg, alpha), (att.beta_deg, beta)):
            assert np.cos(np.radians(got - want)) == pytest.approx(1.0, abs=1e-9)


def test_lin2012_real_springs_from_between_pairs(lin: Factory) -> None:
    """Without attachments the real-spring fit starts from the planar_arm design."""
    req = _by_between(lin(search=False))
    res = solve_spring_fit(SpringFitProblem.model_validate(req))
    assert res.ideal is not None and res.ideal.max_fraction < 1e-8
    # At Lin's attachments spring 3 spans 0.02 to 0.28 m (no 20 % free length); the
    # buildable start (rates chosen, attachments on the links, issue 13) admits one.
    assert res.start_status == "optimal"


def test_spherical_closed_form_equals_the_spherical_solver(
    spherical: Factory,
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    problem = SpringFitProblem.model_validate(spherical(**zero_free_length()))
    theirs, source = ideal.closed_form(problem.mechanism, problem.springs, problem.gravity)
    assert source == ideal.SPHERICAL_SOLVER
    monkeypatch.setattr(ideal, "_foreign", lambda module, problem_type: None)
    mine, source = ideal.closed_form(problem.mechanism, problem.springs, problem.gravity)
    assert source == ideal.WANG_KONG
    assert mine.keys() == theirs.keys()
    for i in mine:
        a, b = mine[i], theirs[i]
        np.testing.assert_allclose(a.base_point, b.base_point, atol=1e-12)  # type: ignore[union-attr]
        np.testing.assert_allclose(a.attachment, b.attachment, atol=1e-12)  # type: ignore[union-attr]


def test_planar_without_a_planar_solver_names_the_field(
    lin: Factory,
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from solvers.errors import SolverInputError

    monkeypatch.setattr(ideal, "_foreign", lambda module, problem_type: None)
    problem = SpringFitProblem.model_validate(_by_between(lin(ideal=True, search=False)))
    with pytest.raises(SolverInputError) as info:
        solve_spring_fit(problem)
    assert info.value.field == "springs"


def test_nominal_rate() -> None:
    assert ideal.nominal_rate(500.0, 2000.0) == pytest.approx(1000.0)
    assert ideal.nominal_rate(0.0, 300.0) == 300.0
