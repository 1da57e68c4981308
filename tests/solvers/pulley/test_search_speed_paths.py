"""The catalogue search's shortcuts give what the long way gives (issue 17, item 4)."""

from __future__ import annotations

import numpy as np
import pytest

import solvers.pulley.design_search as ds
from schemas.pulley import PulleyProblem
from schemas.pulley_design import PulleyDesignProblem
from solvers.pulley import envelope
from solvers.pulley.catalogue import synthetic_catalogue
from solvers.pulley.synthesis import setup_of
from tests.helpers.pulley import pulley_request


def test_radius_without_trigonometry_is_the_points_distance() -> None:
    setup = setup_of(PulleyProblem.model_validate(pulley_request()))
    theta = np.deg2rad(np.linspace(18.0, 90.0, 200))
    p = envelope.pitch(setup, theta)
    lean = envelope.pitch(setup, theta, geometry=False)
    assert np.allclose(lean.radius, np.hypot(p.points[:, 0], p.points[:, 1]), rtol=1e-12)
    assert lean.points.shape == (0, 2)
    for name, m in p.margins(setup).items():
        assert np.array_equal(m, lean.margins(setup)[name], equal_nan=True), name


def test_prescreen_of_a_required_range_changes_no_outcome(monkeypatch: pytest.MonkeyPatch
                                                          ) -> None:
    """120 springs (the coarse ranking grid): the same winner and the same feasible set."""
    springs = [s.model_dump() for s in synthetic_catalogue(120, seed=7)]
    problem = PulleyDesignProblem.model_validate({
        "type": "pulley_design", "torque": {"type": "gravity", "mass": 0.5, "length": 0.5},
        "catalogue": {"springs": springs}, "range_deg": [20.0, 90.0],
        "objective": "smallest_radius", "anchor": {"distance": [0.05, 0.4]}, "points": 400})
    fast = ds.solve_pulley_design(problem)
    monkeypatch.setattr(ds, "COARSE_ANGLES", 10**6)  # no pre-screen
    slow = ds.solve_pulley_design(problem)
    assert fast.feasible == slow.feasible
    assert (fast.part_number, fast.springs_in_parallel) == (slow.part_number,
                                                           slow.springs_in_parallel)
    assert fast.objective_value == pytest.approx(slow.objective_value, rel=1e-9)
    assert ({(c.part_number, c.springs_in_parallel) for c in fast.candidates if c.feasible}
            == {(c.part_number, c.springs_in_parallel) for c in slow.candidates if c.feasible})
