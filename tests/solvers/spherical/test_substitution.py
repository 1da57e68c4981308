"""Wang and Kong 2019, section 4.1: two-point-mass substitution of RR links (eqs. 19-27)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from pydantic import ValidationError

from schemas.spherical import MassSubstitutionProblem, MassSubstitutionResult
from solvers.spherical import solve_mass_substitution
from solvers.spherical.substitution import split_points
from tests import contract
from tests.helpers import assert_verified


def substitute(**kw: Any) -> MassSubstitutionResult:
    return solve_mass_substitution(
        MassSubstitutionProblem.model_validate({"type": "mass_substitution", **kw})
    )


def _reproduces(res: MassSubstitutionResult, m: float, com: list[float]) -> None:
    """Eq. (20), summed here independently of the solver."""
    assert_verified(res)
    masses = np.array([p.mass for p in res.points])
    pts = np.array([p.position for p in res.points])
    assert masses.sum() == pytest.approx(m, rel=1e-12)
    tol = 1e-10 * m * max(1.0, np.abs(pts).max())
    assert pytest.approx(m * np.array(com), abs=tol) == masses @ pts
    assert np.all(masses > 0)


def test_contract_example_mass_substitution_intersecting() -> None:
    body = contract.example("mass-substitution-intersecting.json")
    prob = MassSubstitutionProblem.model_validate(body["problem"])
    res = solve_mass_substitution(prob)
    _reproduces(res, 1.5, [0.0, 0.12, 0.25])
    al = math.radians(50.0)
    # Eq. (24): P_i1 = (0, 0, t1), P_i2 = (0, t2 S, t2 C).
    assert res.points[0].position == pytest.approx([0, 0, res.t1])
    assert res.points[1].position == pytest.approx([0, 0.4 * math.sin(al), 0.4 * math.cos(al)])
    # Eq. (25) as printed (slash over the whole product).
    assert res.points[1].mass == pytest.approx(1.5 * 0.12 / (0.4 * math.sin(al)))
    assert res.t1 == pytest.approx(
        0.4 * math.cos(al) * (0.25 * math.tan(al) - 0.12) / (0.4 * math.sin(al) - 0.12)
    )
    assert MassSubstitutionResult.model_validate_json(res.model_dump_json()) == res


@given(
    m=st.floats(0.1, 50),
    t0=st.floats(0.05, 2),
    frac=st.floats(0.05, 0.95),
    c=st.floats(-1, 1),
    t2=st.floats(-1, 1),
)
def test_wang_kong2019_eq21_parallel(m: float, t0: float, frac: float, c: float, t2: float) -> None:
    b = frac * t0
    res = substitute(axes="parallel", mass=m, com=[0.0, b, c], t0=t0, t2=t2)
    _reproduces(res, m, [0.0, b, c])
    t1 = (c * t0 - b * t2) / (t0 - b)  # eq. (21)
    m2 = m * b / t0
    assert res.t1 == pytest.approx(t1, rel=1e-12, abs=1e-15)
    assert res.points[1].mass == pytest.approx(m2, rel=1e-12)
    assert res.points[1].position == pytest.approx([0, t0, t2])
    if abs(t1) > 1e-6:
        assert res.points[0].mass == pytest.approx((m * c - m2 * t2) / t1, rel=1e-8)


@given(
    m=st.floats(0.1, 50),
    alpha=st.floats(5, 175),
    t2=st.floats(0.05, 2),
    frac=st.floats(0.05, 0.95),
    c=st.floats(-1, 1),
)
def test_wang_kong2019_eq25_intersecting(
    m: float, alpha: float, t2: float, frac: float, c: float
) -> None:
    assume(abs(alpha - 90) > 1)
    al = math.radians(alpha)
    b = frac * t2 * math.sin(al)
    res = substitute(axes="intersecting", mass=m, com=[0.0, b, c], angle_deg=alpha, t2=t2)
    _reproduces(res, m, [0.0, b, c])
    t1 = t2 * math.cos(al) * (c * math.tan(al) - b) / (t2 * math.sin(al) - b)  # eq. (25)
    assert res.t1 == pytest.approx(t1, rel=1e-9, abs=1e-12)
    assert res.points[1].mass == pytest.approx(m * b / (t2 * math.sin(al)), rel=1e-12)


@given(
    m=st.floats(0.1, 50),
    alpha=st.floats(5, 175),
    t0=st.floats(0.05, 2),
    frac=st.floats(0.05, 0.95),
    b=st.floats(-1, 1),
    c=st.floats(-1, 1),
)
def test_wang_kong2019_eq27_skew(
    m: float, alpha: float, t0: float, frac: float, b: float, c: float
) -> None:
    assume(abs(alpha - 90) > 1)
    al = math.radians(alpha)
    a = frac * t0
    res = substitute(axes="skew", mass=m, com=[a, b, c], angle_deg=alpha, t0=t0)
    _reproduces(res, m, [a, b, c])
    assert res.t2 == pytest.approx(b * t0 / (a * math.sin(al)), rel=1e-12, abs=1e-15)
    t1 = t0 * (c * math.tan(al) - b) / (math.tan(al) * (t0 - a))  # eq. (27), whole product
    assert res.t1 == pytest.approx(t1, rel=1e-9, abs=1e-12)
    t2 = res.t2
    assert res.points[1].position == pytest.approx([t0, t2 * math.sin(al), t2 * math.cos(al)])


def test_wang_kong2019_eq27_slash_divides_the_whole_product() -> None:
    """Read left to right, t0 (c tan a - b) / tan a * (t0 - a) breaks the first moment."""
    m, a, b, c, t0, al = 2.0, 0.1, 0.15, 0.3, 0.4, math.radians(40.0)
    res = substitute(axes="skew", mass=m, com=[a, b, c], angle_deg=40.0, t0=t0)
    m2 = m * a / t0
    t2 = b * t0 / (a * math.sin(al))
    left_to_right = t0 * (c * math.tan(al) - b) / math.tan(al) * (t0 - a)
    moment_z = (m - m2) * left_to_right + m2 * t2 * math.cos(al)
    assert abs(moment_z - m * c) > 0.1 * m * c
    assert res.t1 is not None
    assert (m - m2) * res.t1 + m2 * t2 * math.cos(al) == pytest.approx(m * c, rel=1e-12)


def test_skew_at_right_angle() -> None:
    """alpha = 90 deg: tan is infinite, the cot form still holds: t1 = t0 c / (t0 - a)."""
    res = substitute(axes="skew", mass=1.0, com=[0.1, 0.2, 0.3], angle_deg=90.0, t0=0.4)
    _reproduces(res, 1.0, [0.1, 0.2, 0.3])
    assert res.t1 == pytest.approx(0.4 * 0.3 / 0.3)


@pytest.mark.parametrize(
    ("kw", "code"),
    [
        ({"axes": "parallel", "com": [0.01, 0.1, 0.2], "t0": 0.3, "t2": 0.0}, "com_off_plane"),
        (
            {"axes": "intersecting", "com": [0.01, 0.1, 0.2], "angle_deg": 60.0, "t2": 0.5},
            "com_off_plane",
        ),
        ({"axes": "skew", "com": [0.0, 0.1, 0.2], "angle_deg": 60.0, "t0": 0.3}, "skew_a_zero"),
        ({"axes": "parallel", "com": [0.0, 0.3, 0.2], "t0": 0.3, "t2": 0.0}, "mass_not_positive"),
        ({"axes": "parallel", "com": [0.0, 0.5, 0.2], "t0": 0.3, "t2": 0.0}, "mass_not_positive"),
        ({"axes": "parallel", "com": [0.0, 0.0, 0.2], "t0": 0.3, "t2": 0.0}, "mass_not_positive"),
        ({"axes": "parallel", "com": [0.0, -0.1, 0.2], "t0": 0.3, "t2": 0.0}, "mass_not_positive"),
        (
            {"axes": "intersecting", "com": [0.0, 0.1, 0.2], "angle_deg": 30.0, "t2": 0.1},
            "mass_not_positive",
        ),
        (
            {"axes": "skew", "com": [0.5, 0.1, 0.2], "angle_deg": 60.0, "t0": 0.3},
            "mass_not_positive",
        ),
        (
            {"axes": "skew", "com": [-0.1, 0.1, 0.2], "angle_deg": 60.0, "t0": 0.3},
            "mass_not_positive",
        ),
        (
            {"axes": "intersecting", "com": [0.0, 0.1, 0.2], "angle_deg": 180.0, "t2": 0.5},
            "axes_coincide",
        ),
        ({"axes": "skew", "com": [0.1, 0.1, 0.2], "angle_deg": 0.0, "t0": 0.3}, "axes_coincide"),
        (
            {"axes": "intersecting", "com": [0.0, 0.1, 0.2], "angle_deg": 60.0, "t2": 0.0},
            "point_at_O",
        ),
    ],
)
def test_infeasible_substitutions_say_why(kw: dict[str, Any], code: str) -> None:
    res = substitute(mass=1.0, **kw)
    assert not res.feasible and res.status == code
    assert res.reason and res.points == []


@pytest.mark.parametrize(
    ("kw", "loc"),
    [
        ({"axes": "parallel", "com": [0, 0.1, 0.2], "t0": 0.3}, ("t2",)),
        ({"axes": "parallel", "com": [0, 0.1, 0.2], "t2": 0.3}, ("t0",)),
        (
            {"axes": "parallel", "com": [0, 0.1, 0.2], "t0": 0.3, "t2": 0.1, "angle_deg": 3.0},
            ("angle_deg",),
        ),
        ({"axes": "intersecting", "com": [0, 0.1, 0.2], "t2": 0.3}, ("angle_deg",)),
        (
            {"axes": "intersecting", "com": [0, 0.1, 0.2], "t2": 0.3, "angle_deg": 30, "t0": 1},
            ("t0",),
        ),
        ({"axes": "skew", "com": [0.1, 0.1, 0.2], "t0": 0.3, "angle_deg": 30, "t2": 0.1}, ("t2",)),
        ({"axes": "skew", "com": [0.1, 0.1, 0.2], "t0": -0.3, "angle_deg": 30}, ("t0",)),
        ({"axes": "parallel", "com": [0, 0.1, math.nan], "t0": 0.3, "t2": 0.1}, ("com", 2)),
        ({"axes": "parallel", "com": [0, 0.1, 0.2], "t0": 0.3, "t2": 0.1, "mass": 0.0}, ("mass",)),
        ({"axes": "conical", "com": [0, 0.1, 0.2], "t0": 0.3, "t2": 0.1}, ("axes",)),
    ],
)
def test_bad_input_names_the_field(kw: dict[str, Any], loc: tuple[Any, ...]) -> None:
    body = {"type": "mass_substitution", "mass": 1.0, **kw}
    with pytest.raises(ValidationError) as e:
        MassSubstitutionProblem.model_validate(body)
    assert e.value.errors()[0]["loc"] == loc


@given(phi1=st.floats(1, 89), m=st.floats(0.1, 10), r=st.floats(0.05, 1))
def test_wang_kong2019_eqs28_30_platform(phi1: float, m: float, r: float) -> None:
    """Eqs. (28)-(30): symmetric S joints give m1 = m2 and m3 = 2 m1 sin(phi1).

    The paper's m_u/3 each holds only for phi1 = 30 deg (S joints 120 deg apart).
    """
    p1 = math.radians(phi1)
    pts = np.array(
        [
            [0, r * math.cos(p1), r * math.sin(p1)],
            [0, r * math.cos(math.pi - p1), r * math.sin(math.pi - p1)],
            [0, 0, -r],
        ]
    )
    masses, residual = split_points(m, np.zeros(3), pts)
    assert residual <= 1e-12 * m
    m1 = m / (2 + 2 * math.sin(p1))
    assert masses == pytest.approx([m1, m1, 2 * m1 * math.sin(p1)], rel=1e-9)


def test_wang_kong2019_eq30_equal_thirds_at_120_degrees() -> None:
    r = 0.2
    pts = np.array(
        [
            [0, r * math.cos(a), r * math.sin(a)]
            for a in (math.radians(30), math.radians(150), math.radians(270))
        ]
    )
    masses, _ = split_points(3.0, np.zeros(3), pts)
    assert masses == pytest.approx([1.0, 1.0, 1.0], rel=1e-12)
