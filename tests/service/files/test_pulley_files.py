"""profile.svg, profile.dxf (mm, audited), profile.csv and torque.svg of pulley designs."""

from __future__ import annotations

import io

import ezdxf
import numpy as np
import pytest
from ezdxf import units

from schemas.pulley import FiveBarProblem, PulleyProblem
from service.files import FileUnavailable, file_names, render
from solvers.pulley import solve_five_bar, solve_pulley
from tests.helpers.pulley import SPRING, example, pulley_request


@pytest.fixture(scope="module", params=["pulley-endo2010-inverted", "pulley-endo2010-ordinary"])
def design(request: pytest.FixtureRequest) -> tuple[PulleyProblem, object]:
    problem = PulleyProblem.model_validate(example(request.param))
    return problem, solve_pulley(problem)


def test_pulley_file_names() -> None:
    assert {"profile.svg", "profile.dxf", "profile.csv", "torque.svg"} <= set(file_names("pulley"))


def test_profile_dxf_mm_layers_audit(design: tuple[PulleyProblem, object]) -> None:
    problem, result = design
    f = render("pulley", "profile.dxf", problem, result)  # type: ignore[arg-type]
    doc = ezdxf.read(io.StringIO(f.content.decode()))
    assert doc.header["$INSUNITS"] == units.MM
    auditor = doc.audit()
    assert not auditor.has_errors
    layers = {e.dxf.layer for e in doc.modelspace()}
    assert {"PITCH", "SURFACE", "PIVOT"} <= layers
    pitch = next(e for e in doc.modelspace() if e.dxf.layer == "PITCH")
    pts = np.array([p[:2] for p in pitch.get_points()])  # type: ignore[attr-defined]  # LWPOLYLINE
    # millimetres: the pitch curve's largest radius, from the result in metres
    assert np.max(np.hypot(*pts.T)) == pytest.approx(result.max_radius * 1e3, rel=1e-9)  # type: ignore[attr-defined]


def test_profile_csv_units_and_rows(design: tuple[PulleyProblem, object]) -> None:
    problem, result = design
    text = render("pulley", "profile.csv", problem, result).content.decode()  # type: ignore[arg-type]
    header, *rows = text.strip().splitlines()
    assert header == "theta_deg,x_m,y_m,r_m,force_N,extension_m,torque_Nm"
    assert len(rows) == len(result.pitch_curve)  # type: ignore[attr-defined]
    data = np.array([[float(v) for v in r.split(",")] for r in rows])
    # torque = F r on every row (eq. 2)
    assert data[:, 6] == pytest.approx(data[:, 4] * data[:, 3], rel=1e-6)


@pytest.mark.parametrize("name", ["profile.svg", "torque.svg"])
def test_svgs(design: tuple[PulleyProblem, object], name: str) -> None:
    problem, result = design
    f = render("pulley", name, problem, result)  # type: ignore[arg-type]
    assert f.media_type == "image/svg+xml" and f.content.lstrip().startswith(b"<?xml")
    assert b"<svg" in f.content


def test_infeasible_at_boundary_has_no_profile() -> None:
    problem = PulleyProblem.model_validate(pulley_request(
        range_deg=[25.0, 90.0], boundary={"theta_deg": 25.0, "extension": 0.0}))
    result = solve_pulley(problem)
    assert not result.feasible and not result.pitch_curve
    with pytest.raises(FileUnavailable):
        render("pulley", "profile.dxf", problem, result)
    assert file_names("pulley", problem.model_dump(mode="json"),
                      result.model_dump(mode="json")) == []


def test_five_bar_joint_files() -> None:
    problem = FiveBarProblem.model_validate({
        **example("five-bar-endo2010"),
        "pulleys": [{"range_deg": [15.0, 90.0], "spring": SPRING, "anchor": {"x": 0.0, "y": -0.2},
                     "boundary": {"theta_deg": 15.0, "extension": 0.0},
                     "springs_in_parallel": 2, "points": 500}, None]})
    result = solve_five_bar(problem)
    assert result.joints[0].pulley is not None and result.joints[1].pulley is None
    f = render("five_bar", "joint1-torque.svg", problem, result)
    assert b"<svg" in f.content
    with pytest.raises(FileUnavailable):
        render("five_bar", "joint2-profile.dxf", problem, result)
    offered = file_names("five_bar", problem.model_dump(mode="json"),
                         result.model_dump(mode="json"))
    assert "joint1-profile.dxf" in offered and "joint2-profile.dxf" not in offered
