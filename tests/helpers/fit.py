"""spring_fit requests and paper tables the fit tests share (plain dicts; each test validates)."""

from __future__ import annotations

from typing import Any

LIN_LINKS = [  # Lin 2012, Table II: links 2..4 (m_i, s_i, r_i)
    {"length": 0.127, "mass": 4.55, "com": 0.127},
    {"length": 0.757, "mass": 11.42, "com": 0.378},
    {"length": 0.28, "mass": 42.60, "com": 0.140},
]
LIN_TABLE3 = [  # Lin 2012, Table III: between, k, a, alpha, b, beta
    ([1, 4], 1000.0, 0.491, 180.0, 0.119, 0.0),
    ([2, 4], 600.0, 0.127, 180.0, 0.198, 180.0),
    ([1, 3], 8000.0, 0.010, 180.0, 0.151, 180.0),
]
WANG_KONG_LINKS = [  # the contract's spherical-chain-3 example
    {"twist_deg": -90.0, "mass": 1.2, "com": [0.12, 0.04, 0.18]},
    {"twist_deg": 60.0, "mass": 0.7, "com": [0.1, -0.06, 0.14]},
    {"twist_deg": 45.0, "mass": 0.4, "com": [0.05, 0.12, 0.25]},
]


def zero_free_length() -> dict[str, Any]:
    """Bounds forcing an ideal spring: L0 = 0 and F0 = 0."""
    return {"free_length": {"min": 0, "max": 0}, "initial_tension": {"min": 0, "max": 0}}


def lin_request(
    *,
    rate_factor: float = 2.0,
    ideal: bool = False,
    ratio: float = 0.2,
    tension: float = 300.0,
    joint_deg: float = 60.0,
    search: bool = True,
    **extra: Any,
) -> dict[str, Any]:
    """Lin 2012's arm with Table III's springs, real (L0 >= ``ratio`` |d|, F0 <= ``tension``)
    or ideal, rates within ``rate_factor`` of the table's, joints over +-``joint_deg``."""
    springs = []
    for between, k, a, alpha, b, beta in LIN_TABLE3:
        spring: dict[str, Any] = {
            "attachment": {
                "between": between,
                "a": a,
                "alpha_deg": alpha,
                "b": b,
                "beta_deg": beta,
            },
            "rate": {"min": k / rate_factor, "max": k * rate_factor},
        }
        if ideal:
            spring |= zero_free_length()
        else:
            spring |= {
                "free_length": {"min": 0, "max": 1},
                "min_free_length_ratio": ratio,
                "initial_tension": {"min": 0, "max": tension},
            }
        springs.append(spring)
    req = {
        "type": "spring_fit",
        "mechanism": {"kind": "planar_arm", "ground_angle_deg": 270.0, "links": LIN_LINKS},
        "springs": springs,
        "workspace": {
            "joints": [{"min_deg": -joint_deg, "max_deg": joint_deg}] * 3,
            "samples": 200,
            "check_samples": 1000,
        },
        "search": {
            "enabled": search,
            "start": "zero_free_length",
            "radius": 0.1,
            "max_evaluations": 600,
            "samples": 150,
        },
    }
    return req | extra


def link_request(**spring: Any) -> dict[str, Any]:
    """The 1-DOF link (0.5 m, 2 kg, com 0.3 m) over +-120 deg with one spring (``spring``)."""
    return {
        "type": "spring_fit",
        "mechanism": {"kind": "link", "length": 0.5, "mass": 2.0, "com": 0.3},
        "springs": [{"rate": {"min": 10, "max": 5000}} | spring],
        "workspace": {
            "joints": [{"min_deg": -120, "max_deg": 120}],
            "samples": 60,
            "check_samples": 400,
        },
        "search": {"enabled": False},
    }


def spherical_request(**spring: Any) -> dict[str, Any]:
    """The contract's 3-link spherical chain, one spring (``spring``) of 250 N/m per link."""
    return {
        "type": "spring_fit",
        "mechanism": {"kind": "spherical_chain", "links": WANG_KONG_LINKS},
        "springs": [{"link": i + 1, "rate": {"min": 250, "max": 250}} | spring for i in range(3)],
        "workspace": {
            "joints": [{"min_deg": -90, "max_deg": 90}] * 3,
            "samples": 120,
            "check_samples": 600,
        },
        "search": {"enabled": False},
    }


LIN_REAL_ATTACHMENTS = [  # where examples/spring-fit-lin2012.json's search puts real springs
    ([1, 4], 0.449652763525328, -179.96885984882783, 0.1184230434271903, 0.11537088356293516),
    ([2, 4], 0.1225567325880192, -179.4595907000766, 0.12729097758763117, -179.5320873431548),
    ([1, 3], 0.007121606099405933, -179.63794090128908, 0.1655848310035334, 179.74581233502067),
]


def lin_real_request(**extra: Any) -> dict[str, Any]:
    """Lin 2012's arm with real springs at fixed attachments that suit them (no search):
    a fast request for the catalogue tests."""
    req = lin_request(search=False)
    for spring, (between, a, alpha, b, beta) in zip(
        req["springs"], LIN_REAL_ATTACHMENTS, strict=True
    ):
        spring["attachment"] = {
            "between": between,
            "a": a,
            "alpha_deg": alpha,
            "b": b,
            "beta_deg": beta,
        }
    req["search"]["start"] = "request"  # keep these attachments as they are
    return req | extra
