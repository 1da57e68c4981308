"""A relative residual means the same in every type (issue 13): the residual joint torque
divided by the largest gravity joint torque over the postures checked. For a spherical
chain that torque is computed here in closed form, dV/dtheta_j = g sum_{i >= j} m_i
(z_j x P_i) . e_z, at the solver's own postures; before, the chain divided by the bound
sum m_i g |P_i|, so a 22 % residual read as 7.5 %."""

from __future__ import annotations

import numpy as np
import pytest

from schemas.spherical import SphericalChainProblem, SphericalCompositionProblem
from solvers.spherical import solve_spherical_chain, solve_spherical_composition
from solvers.spherical.energy import sample_postures
from solvers.spherical.kinematics import frames
from tests.helpers.fit import WANG_KONG_LINKS


def gravity_torque_max(links: list[dict[str, object]], thetas: np.ndarray, g: float) -> float:
    twists = np.radians([float(link["twist_deg"]) for link in links])  # type: ignore[arg-type]
    masses = np.array([float(link["mass"]) for link in links])  # type: ignore[arg-type]
    coms = np.array([link["com"] for link in links], dtype=float)
    R = frames(twists, thetas)  # (s, n, 3, 3)
    P = np.einsum("snab,nb->sna", R, coms)  # centres of mass in the base frame
    z = R[..., 2]  # joint axes z_j in the base frame
    n = len(links)
    tau = np.zeros((len(thetas), n))
    for j in range(n):
        lever = np.cross(z[:, j, None, :], P[:, j:, :])[..., 2]  # (s, n - j)
        tau[:, j] = g * (lever * masses[j:]).sum(-1)
    return float(np.abs(tau).max())


def test_chain_divides_by_the_largest_gravity_torque() -> None:
    problem = SphericalChainProblem.model_validate(
        {"type": "spherical_chain", "links": WANG_KONG_LINKS, "rate": 250.0}
    )
    ver = solve_spherical_chain(problem).verification
    assert ver is not None and ver.passed
    thetas = sample_postures(3, problem.samples, problem.seed)
    expected = gravity_torque_max(WANG_KONG_LINKS, thetas, problem.gravity)
    assert ver.scale == pytest.approx(expected, rel=1e-6)
    coms = np.array([link["com"] for link in WANG_KONG_LINKS], dtype=float)
    masses = np.array([float(link["mass"]) for link in WANG_KONG_LINKS])  # type: ignore[arg-type]
    bound = problem.gravity * float(masses @ np.linalg.norm(coms, axis=1))
    assert ver.scale < bound
    assert ver.max_residual == pytest.approx(ver.max_residual_abs / ver.scale)
    assert "largest gravity joint torque" in ver.relative_to


def test_composition_divides_by_the_largest_unit_gravity_torque() -> None:
    unit = {"links": WANG_KONG_LINKS, "rate": 250.0}
    problem = SphericalCompositionProblem.model_validate(
        {"type": "spherical_composition", "units": [unit, unit]}
    )
    result = solve_spherical_composition(problem)
    assert result.feasible and result.verification is not None
    scales = [u.verification.scale for u in result.units if u.verification is not None]
    assert result.verification.scale == pytest.approx(max(scales))
    first = gravity_torque_max(
        WANG_KONG_LINKS, sample_postures(3, problem.samples, problem.seed), problem.gravity
    )
    assert scales[0] == pytest.approx(first, rel=1e-6)
