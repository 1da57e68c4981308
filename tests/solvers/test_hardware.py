"""Zero-free-length springs made real (solvers/hardware.py), checked by the energy route.

The Lin 2012 arm (planar_arm example): each spring, realised as a preloaded extension
spring (F0 = k L0) or behind a cable over a pulley, must give the design's joint torques
over the sheet's workspace. The torques come from central differences of the total
potential energy (solvers/fit/energy.py), not from the formulas of the realisation.
"""

from __future__ import annotations

import numpy as np
import pytest

from schemas.fit import FitPlanarArm, PlanarAttachment
from schemas.planar import PlanarArmProblem
from solvers.fit.energy import RealSpring, spring_lengths, torque_by_differences
from solvers.hardware import MIN_BODY, zero_free_length
from solvers.planar import solve_planar_arm
from solvers.planar.check import sample_joints
from tests.helpers.planar import example


def _arm() -> tuple[PlanarArmProblem, FitPlanarArm, list[PlanarAttachment], np.ndarray]:
    problem = PlanarArmProblem.model_validate(example("planar-arm-lin2012"))
    result = solve_planar_arm(problem)
    mech = FitPlanarArm.model_validate(
        {
            "kind": "planar_arm",
            "ground_angle_deg": problem.ground_angle_deg,
            "links": [lk.model_dump(include={"length", "mass", "com"}) for lk in problem.links],
        }
    )
    atts = [
        PlanarAttachment(
            between=s.between, a=s.a, alpha_deg=s.alpha_deg, b=s.b, beta_deg=s.beta_deg
        )
        for s in result.springs
    ]
    q = sample_joints(problem.n, 300, 5)
    assert result.build is not None
    return problem, mech, atts, q


def test_sheet_ranges_are_the_energy_checks_lengths() -> None:
    problem = PlanarArmProblem.model_validate(example("planar-arm-lin2012"))
    result = solve_planar_arm(problem)
    assert result.build is not None
    mech = FitPlanarArm.model_validate(
        {
            "kind": "planar_arm",
            "links": [lk.model_dump(include={"length", "mass", "com"}) for lk in problem.links],
        }
    )
    q = sample_joints(problem.n, problem.samples, problem.seed)
    springs = [
        RealSpring(
            PlanarAttachment(
                between=s.between, a=s.a, alpha_deg=s.alpha_deg, b=s.b, beta_deg=s.beta_deg
            ),
            s.rate,
            0.0,
            0.0,
        )
        for s in result.springs
    ]
    s = spring_lengths(mech, np.asarray(q), springs)
    for j, sp in enumerate(result.build.springs):
        # the sheet's range is the solver's exact one over the workspace, which holds every
        # length the independent route (solvers/fit/energy.py) measures at the samples
        exact = [1e3 * result.springs[j].length_min, 1e3 * result.springs[j].length_max]
        assert sp.length_mm == pytest.approx(exact, abs=1e-6)
        assert sp.length_mm[0] <= 1e3 * s[:, j].min() + 1e-6
        assert sp.length_mm[1] >= 1e3 * s[:, j].max() - 1e-6
        # and within a few mm of it: the samples are dense, only the extremes lie between
        assert sp.length_mm[1] - 1e3 * s[:, j].max() < 10.0
        assert sp.force == pytest.approx([sp.rate * x / 1e3 for x in sp.length_mm])


def test_preloaded_spring_reproduces_the_designs_torques() -> None:
    """F0 = k L0 with L0 = the shortest length: the same joint torques at every posture."""
    problem, mech, atts, q = _arm()
    rates = [s.rate for s in solve_planar_arm(problem).springs]
    ideal = [RealSpring(a, k, 0.0, 0.0) for a, k in zip(atts, rates, strict=True)]
    s = spring_lengths(mech, q, ideal)
    real = []
    for j, (a, k) in enumerate(zip(atts, rates, strict=True)):
        z = zero_free_length(k, float(s[:, j].min()), float(s[:, j].max()))
        L0 = z.free_length_mm / 1e3
        assert z.initial_tension == pytest.approx(k * L0)
        assert bool(z.preloaded_fits) == (L0 >= MIN_BODY)
        real.append(RealSpring(a, k, L0, z.initial_tension))
    want = torque_by_differences(mech, q, ideal, problem.gravity)
    got = torque_by_differences(mech, q, real, problem.gravity)
    scale = float(np.abs(torque_by_differences(mech, q, [], problem.gravity)).max())
    assert np.abs(got - want).max() < 1e-6 * scale
    assert np.abs(want).max() < 1e-6 * scale  # and the design balances the arm


def test_cable_realisation_reproduces_the_designs_forces() -> None:
    """Spring length l = s + D - L_c: force k (l - L0) + F0 = k s, never slack, fits on u."""
    problem, mech, atts, q = _arm()
    rates = [s.rate for s in solve_planar_arm(problem).springs]
    ideal = [RealSpring(a, k, 0.0, 0.0) for a, k in zip(atts, rates, strict=True)]
    s = spring_lengths(mech, q, ideal)
    for j, k in enumerate(rates):
        c = zero_free_length(k, float(s[:, j].min()), float(s[:, j].max())).cable
        D, Lc, L0 = c.anchor_distance_mm / 1e3, c.cable_length_mm / 1e3, c.free_length_mm / 1e3
        ell = s[:, j] + D - Lc
        force = k * (ell - L0) + c.initial_tension
        assert np.allclose(force, k * s[:, j], rtol=1e-12, atol=1e-9 * k)
        assert ell.min() >= L0 - 1e-12 and ell.max() < D
        assert [ell.min() * 1e3, ell.max() * 1e3] == pytest.approx(c.spring_length_mm)
    # the same springs through the energy check, with the cable's offset as a free length
    cabled = []
    for j, (a, k) in enumerate(zip(atts, rates, strict=True)):
        c = zero_free_length(k, float(s[:, j].min()), float(s[:, j].max())).cable
        offset = (c.free_length_mm - c.anchor_distance_mm + c.cable_length_mm) / 1e3
        cabled.append(RealSpring(a, k, offset, c.initial_tension))
    got = torque_by_differences(mech, q, cabled, problem.gravity)
    want = torque_by_differences(mech, q, ideal, problem.gravity)
    assert np.abs(got - want).max() < 1e-6 * float(np.abs(want).max() + 1.0)


def test_lamp_like_short_spring_needs_the_cable() -> None:
    """A length that falls to 0.06 mm: the preloaded spring cannot fit; the advice says so."""
    z = zero_free_length(500.0, 6e-5, 0.2)
    assert not z.preloaded_fits and "cable" in z.advice
    assert z.cable.cable_length_mm > 0 and z.cable.spring_length_mm[0] >= z.cable.free_length_mm
