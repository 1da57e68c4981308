"""The spherical chain's build sheet and springs.csv, checked by the fit's energy route.

World points come from solvers/fit/energy.py's frames (scipy rotations, written apart
from solvers/spherical/kinematics.py); the preloaded realisation (F0 = k L0) must give
the zero-free-length design's joint torques over the sampled postures.
"""

from __future__ import annotations

import csv
import io

import numpy as np

from schemas.fit import FitSphericalChain, SphericalAttachment
from schemas.spherical import SphericalChainProblem
from service.files import file_names, render
from solvers.fit.energy import RealSpring, spring_lengths, torque_by_differences
from solvers.spherical import solve_spherical_chain
from solvers.spherical.energy import sample_postures
from tests import contract


def _chain() -> tuple[SphericalChainProblem, FitSphericalChain]:
    body = contract.example("spherical-chain-3.json")["problem"]
    problem = SphericalChainProblem.model_validate(body | {"posture_deg": [20.0, -35.0, 50.0]})
    mech = FitSphericalChain.model_validate(
        {
            "kind": "spherical_chain",
            "links": [
                {"twist_deg": lk.twist_deg, "mass": lk.mass, "com": lk.com} for lk in problem.links
            ],
        }
    )
    return problem, mech


def test_world_points_and_zero_free_length_realisation() -> None:
    problem, mech = _chain()
    result = solve_spherical_chain(problem)
    sheet = result.build
    assert result.feasible and sheet is not None and len(sheet.springs) == len(result.springs)
    springs = [
        RealSpring(
            SphericalAttachment(link=s.link, base_point=s.base_point, attachment=s.attachment),
            s.rate,
            0.0,
            0.0,
        )
        for s in result.springs
    ]
    q = np.radians([sheet.posture_deg])
    lengths = spring_lengths(mech, q, springs)[0]
    for sp, s in zip(sheet.springs, lengths, strict=True):
        d = np.array(sp.attachment_world_mm) - np.array(sp.base_world_mm)
        assert abs(np.linalg.norm(d) - 1e3 * s) < 0.01  # mm
    # preloaded realisation: F0 = k L0 with L0 = the shortest length
    thetas = sample_postures(len(problem.links), 300, 7)
    real = [
        RealSpring(
            sp.attachment,
            sp.rate,
            b.zero_free_length.free_length_mm / 1e3,
            b.zero_free_length.initial_tension,
        )
        for sp, b in zip(springs, sheet.springs, strict=True)
    ]
    s_all = spring_lengths(mech, thetas, springs)
    for j, b in enumerate(sheet.springs):
        # the result's range covers these postures too (it is sampled the same way)
        assert s_all[:, j].min() >= b.zero_free_length.free_length_mm / 1e3 - 1e-3
    want = torque_by_differences(mech, thetas, springs, problem.gravity)
    got = torque_by_differences(mech, thetas, real, problem.gravity)
    ok = (s_all >= np.array([r.free_length for r in real])).all(axis=1)
    assert ok.mean() > 0.9
    scale = float(np.abs(torque_by_differences(mech, thetas, [], problem.gravity)).max())
    assert np.abs(got - want)[ok].max() < 1e-6 * scale


def test_spherical_springs_csv() -> None:
    problem, _ = _chain()
    result = solve_spherical_chain(problem)
    assert "springs.csv" in file_names(
        "spherical_chain", problem.model_dump(mode="json"), result.model_dump(mode="json")
    )
    f = render("spherical_chain", "springs.csv", problem, result)
    rows = list(csv.DictReader(io.StringIO(f.content.decode())))
    assert result.build is not None
    for row, sp in zip(rows, result.build.springs, strict=True):
        assert int(row["link"]) == sp.link
        assert abs(float(row["world_z [mm]"]) - sp.attachment_world_mm[2]) < 1e-5
        assert abs(float(row["length_max [mm]"]) - sp.length_mm[1]) < 1e-5
