"""profile.step: the plate solid opened again by OpenCASCADE and measured against the DXF.

Every expected number comes from the DXF's own outline (read back by ezdxf), not from the
STEP writer: the solid's volume must be the outline's area times the thickness, plus the
rim (the outline offset by the groove's depth, whose area is A + P d + pi d^2 for this
convex outline: Steiner's formula), minus the groove, the bore and the fixing hole.
"""

from __future__ import annotations

import io
import math
import os
import sys
from pathlib import Path
from typing import Any

import ezdxf
import numpy as np
import pytest
from ezdxf import path as dxfpath

from schemas.pulley import PulleyProblem
from service.files import FileUnavailable, listing, render, step
from service.files.plate import groove
from service.files.pulley import plate
from solvers.pulley import solve_pulley
from tests.helpers.pulley import example

pytestmark = pytest.mark.cad


@pytest.fixture(scope="module", autouse=True)
def bd() -> Any:
    """build123d, imported here rather than at collection (it takes seconds)."""
    if os.environ.get("CI") == "true":
        import build123d  # CI installs the cad extra: a missing one fails here

        return build123d
    return pytest.importorskip("build123d", reason="the cad extra is not installed")


VARIANTS: dict[str, dict[str, Any]] = {
    "inverted": {},
    "inverted-cable-1.5mm": {"cable_thickness": 0.0015},
    "inverted-slot-thin": {"part": {"fix_slot_length": 0.005, "thickness": 0.004}},
}


@pytest.fixture(scope="module", params=sorted(VARIANTS))
def opened(
    request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory, bd: Any
) -> dict[str, Any]:
    problem = PulleyProblem.model_validate(
        example("pulley-endo2010-inverted") | VARIANTS[request.param]
    )
    result = solve_pulley(problem)
    f = render("pulley", "profile.step", problem, result)
    assert f.media_type == "model/step" and f.content.startswith(b"ISO-10303-21;")
    path = tmp_path_factory.mktemp("step") / "profile.step"
    path.write_bytes(f.content)
    shape = bd.import_step(str(path))
    dxf = ezdxf.read(io.StringIO(render("pulley", "profile.dxf", problem, result).content.decode()))
    return {
        "problem": problem,
        "result": result,
        "shape": shape,
        "dxf": dxf,
        "plate": plate(problem, result),
    }


def _outline(dxf: Any) -> np.ndarray:
    """The DXF's OUTLINE pieces flattened to 0.1 micrometre, in order: a closed polygon."""
    pts = []
    for e in dxf.modelspace():
        if e.dxf.layer == "OUTLINE":
            pts += [(v.x, v.y) for v in dxfpath.make_path(e).flattening(1e-4)][:-1]
    return np.array(pts)


def _area_perimeter(p: np.ndarray) -> tuple[float, float]:
    q = np.roll(p, -1, axis=0)
    return (
        0.5 * abs(float(np.sum(p[:, 0] * q[:, 1] - p[:, 1] * q[:, 0]))),
        float(np.hypot(*(q - p).T).sum()),
    )


def _fix_area(dxf: Any) -> float:
    fix = [e for e in dxf.modelspace() if e.dxf.layer == "CABLE_FIX"]
    circles = [e for e in fix if e.dxftype() == "CIRCLE"]
    if circles:
        return math.pi * circles[0].dxf.radius ** 2
    lines = [e for e in fix if e.dxftype() == "LINE"]
    arcs = [e for e in fix if e.dxftype() == "ARC"]
    r = arcs[0].dxf.radius
    a, b = lines[0].dxf.start, lines[0].dxf.end
    return math.pi * r**2 + 2 * r * math.hypot(b.x - a.x, b.y - a.y)


def test_one_solid_in_millimetres(opened: dict[str, Any]) -> None:
    shape = opened["shape"]
    assert len(shape.solids()) == 1 and shape.is_valid


def test_bounding_box(opened: dict[str, Any]) -> None:
    outline = _outline(opened["dxf"])
    _, depth = groove(opened["plate"])
    box = opened["shape"].bounding_box()
    # a convex region offset by d reaches d further in every direction
    want = (outline.min(0) - depth, outline.max(0) + depth)
    got = (np.array([box.min.X, box.min.Y]), np.array([box.max.X, box.max.Y]))
    assert got[0] == pytest.approx(want[0], abs=2e-3) and got[1] == pytest.approx(want[1], abs=2e-3)
    assert pytest.approx((0.0, opened["problem"].part.thickness * 1e3), abs=1e-6) == (
        box.min.Z,
        box.max.Z,
    )


def test_bore_diameter(opened: dict[str, Any], bd: Any) -> None:
    bore = next(e for e in opened["dxf"].modelspace() if e.dxf.layer == "BORE")
    cylinders = [
        f
        for f in opened["shape"].faces()
        if f.geom_type == bd.GeomType.CYLINDER and abs(f.radius - bore.dxf.radius) < 1e-9
    ]
    assert cylinders, "no cylindrical face of the bore's radius"
    axis = cylinders[0].axis_of_rotation
    assert abs(axis.position.X) < 1e-9 and abs(axis.position.Y) < 1e-9  # on the pivot
    assert abs(abs(axis.direction.Z) - 1.0) < 1e-12


def test_volume_is_the_outline_times_the_thickness_minus_groove_and_holes(
    opened: dict[str, Any],
) -> None:
    dxf, problem = opened["dxf"], opened["problem"]
    area, perimeter = _area_perimeter(_outline(dxf))
    width, depth = groove(opened["plate"])
    thick = problem.part.thickness * 1e3
    band = perimeter * depth + math.pi * depth**2  # rim area - outline area (Steiner)
    bore = next(e for e in dxf.modelspace() if e.dxf.layer == "BORE").dxf.radius
    want = (area + band) * thick - band * width - math.pi * bore**2 * thick - _fix_area(dxf) * thick
    assert opened["shape"].volume == pytest.approx(want, rel=2e-5)


def test_pitch_curve_lies_in_the_groove(opened: dict[str, Any], bd: Any) -> None:
    """In the mid-plane the cable's centre line is in empty space; above and below it, in
    the flanges, is material: the pitch curve runs inside the groove."""
    solid = opened["shape"].solids()[0]
    pitch = np.array(opened["result"].pitch_curve) * 1e3
    tangent = np.gradient(pitch, axis=0)
    tangent /= np.hypot(*tangent.T)[:, None]
    outward = np.stack([tangent[:, 1], -tangent[:, 0]], 1)
    if not opened["plate"].surface[0] @ outward[0] > 0:  # the curve runs clockwise
        outward = -outward
    thick = opened["problem"].part.thickness * 1e3
    width, _ = groove(opened["plate"])
    flange = thick / 2 - width / 2
    # a zero-thickness cable rests on the groove's bottom: look 0.05 mm out from it
    lift = 0.05 if opened["problem"].cable_thickness == 0 else 0.0
    for i in range(20, len(pitch) - 20, 40):  # off the ends, where the outline turns
        x, y = pitch[i] + lift * outward[i]
        assert not solid.is_inside(bd.Vector(x, y, thick / 2)), (i, x, y)
        for z in (flange / 2, thick - flange / 2):
            assert solid.is_inside(bd.Vector(x, y, z)), (i, x, y, z)
        inner = pitch[i] - (0.3 + opened["plate"].cable / 2) * outward[i]
        assert solid.is_inside(bd.Vector(*inner, thick / 2))  # below the groove's bottom


def test_without_the_cad_extra_the_files_say_why_and_nothing_else_breaks(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    problem = PulleyProblem.model_validate(example("pulley-endo2010-inverted"))
    result = solve_pulley(problem)
    with monkeypatch.context() as patch:
        patch.setitem(sys.modules, "build123d", None)  # import build123d now fails
        step.cad_missing.cache_clear()
        names, missing = listing(
            "pulley", problem.model_dump(mode="json"), result.model_dump(mode="json")
        )
        try:
            assert "profile.step" not in names
            assert "pip install 'equipoise[cad]'" in missing["profile.step"]
            assert {"profile.dxf", "profile.svg", "profile.csv", "torque.svg"} <= set(names)
            with pytest.raises(FileUnavailable, match="cad extra"):
                render("pulley", "profile.step", problem, result)
            for name in names:
                assert render("pulley", name, problem, result).content
        finally:
            step.cad_missing.cache_clear()
    assert step.cad_missing() is None  # the import works again


def test_a_plate_too_thin_for_the_groove_has_no_step() -> None:
    problem = PulleyProblem.model_validate(
        example("pulley-endo2010-inverted")
        | {"cable_thickness": 0.004, "part": {"thickness": 0.004}}
    )
    result = solve_pulley(problem)
    names, missing = listing(
        "pulley", problem.model_dump(mode="json"), result.model_dump(mode="json")
    )
    assert "profile.dxf" in names and "too thin" in missing["profile.step"]


def test_step_paths_are_not_left_behind(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    import tempfile

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    problem = PulleyProblem.model_validate(example("pulley-endo2010-ordinary"))
    render("pulley", "profile.step", problem, solve_pulley(problem))
    assert list(tmp_path.iterdir()) == []
