"""Files of a pulley design: profile.svg, profile.dxf (mm), profile.csv, torque.svg.

A five-bar design offers the same files per joint that has a pulley, named
``joint1-profile.svg`` and so on. The torque plot recomputes the spring torque by
the independent statics simulation, so what it shows is what was verified.
"""

from __future__ import annotations

import io
from typing import Any

import ezdxf
import numpy as np
from ezdxf import units
from pydantic import BaseModel

from schemas.pulley import FiveBarProblem, FiveBarResult, PulleyProblem, PulleyResult
from service.files import Available, File, FileUnavailable, Renderer
from service.files.plot import figure, svg
from solvers.pulley import statics
from solvers.pulley.synthesis import setup_of


def _pulley(result: BaseModel) -> PulleyResult:
    if not isinstance(result, PulleyResult) or not result.pitch_curve:
        raise FileUnavailable("this design has no pulley profile (infeasible at its boundary)")
    return result


def _cable_lines(result: PulleyResult, k: int = 5) -> list[tuple[np.ndarray, np.ndarray]]:
    """A few cable segments (tangent point -> anchor) in the pulley frame."""
    pts = np.array(result.pitch_curve)
    th = np.deg2rad(np.array(result.samples.theta_deg))
    if len(th) != len(pts):  # endo2010: one more design angle than vertices
        th = 0.5 * (th[1:] + th[:-1])
    out = []
    for i in np.linspace(0, len(pts) - 1, k).astype(int):
        c, s = np.cos(th[i]), np.sin(th[i])
        a = np.array([result.anchor.x, result.anchor.y])
        p = np.array([c * a[0] - s * a[1], s * a[0] + c * a[1]])
        out.append((pts[i], p))
    return out


def profile_svg(problem: BaseModel, result: BaseModel) -> File:
    """Pitch and surface curves, pivot, anchor positions and a few cable lines (pulley frame)."""
    res = _pulley(result)
    pitch = np.array(res.pitch_curve) * 1e3
    surf = np.array(res.surface_curve) * 1e3
    fig = figure(6.0, 6.0)
    ax = fig.add_subplot()
    ax.plot(pitch[:, 0], pitch[:, 1], lw=1.5, label="pitch curve (cable centre)")
    ax.plot(surf[:, 0], surf[:, 1], lw=1.0, ls="--", label="surface curve")
    for t, p in _cable_lines(res):
        ax.plot([t[0] * 1e3, p[0] * 1e3], [t[1] * 1e3, p[1] * 1e3], color="0.6", lw=0.7)
        ax.plot(p[0] * 1e3, p[1] * 1e3, "v", color="0.4", ms=4)
    ax.plot([0], [0], "k+", ms=10, label="pivot O")
    ax.plot([res.anchor.x * 1e3], [res.anchor.y * 1e3], "rv", label="anchor P0 (theta = 0)")
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm] (pulley frame)")
    ax.set_ylabel("y [mm]")
    rng = res.designed_range_deg or res.range_deg or res.requested_range_deg
    ax.set_title(f"{res.method}: {rng[0]:.4g} to {rng[1]:.4g} deg, cable on the {res.side}")
    ax.legend(fontsize=7, loc="best")
    return svg(fig)


def profile_dxf(problem: BaseModel, result: BaseModel) -> File:
    """Pitch and surface curves as fine polylines in millimetres, layers PITCH, SURFACE, PIVOT."""
    res = _pulley(result)
    doc = ezdxf.new("R2010", setup=True)
    doc.units = units.MM
    doc.header["$INSUNITS"] = units.MM
    doc.header["$MEASUREMENT"] = 1
    for name, color in (("PITCH", 5), ("SURFACE", 1), ("PIVOT", 7)):
        doc.layers.add(name, color=color)
    msp = doc.modelspace()
    msp.add_lwpolyline((np.array(res.pitch_curve) * 1e3).tolist(), dxfattribs={"layer": "PITCH"})
    msp.add_lwpolyline((np.array(res.surface_curve) * 1e3).tolist(),
                       dxfattribs={"layer": "SURFACE"})
    msp.add_circle((0.0, 0.0), radius=1.0, dxfattribs={"layer": "PIVOT"})
    msp.add_point((0.0, 0.0), dxfattribs={"layer": "PIVOT"})
    buf = io.StringIO()
    doc.write(buf)
    return File(buf.getvalue().encode(), "image/vnd.dxf")


def profile_csv(problem: BaseModel, result: BaseModel) -> File:
    """One row per pitch point: theta, x, y, r, F, extension, torque (units in the header)."""
    res = _pulley(result)
    s = res.samples
    pts = np.array(res.pitch_curve)
    n = len(pts)
    theta = np.array(s.theta_deg)
    cols = [np.array(s.moment_arm), np.array(s.force), np.array(s.extension), np.array(s.torque)]
    if len(theta) != n:  # endo2010: vertex C_i is used between theta_{i-1} and theta_i
        theta = theta[1:]
        cols = [c[1:] for c in cols]
    lines = ["theta_deg,x_m,y_m,r_m,force_N,extension_m,torque_Nm"]
    for i in range(n):
        lines.append(",".join(f"{v:.10g}" for v in (theta[i], pts[i, 0], pts[i, 1], cols[0][i],
                                                     cols[1][i], cols[2][i], cols[3][i])))
    return File(("\n".join(lines) + "\n").encode(), "text/csv")


def torque_svg(problem: BaseModel, result: BaseModel) -> File:
    """Desired torque against the spring torque of the statics simulation, and the residual."""
    res = _pulley(result)
    assert isinstance(problem, PulleyProblem)
    setup = setup_of(problem)
    th = np.deg2rad(np.array(res.samples.theta_deg))
    fine = np.linspace(th[0], th[-1], 4 * len(th))
    mid = 0.5 * (fine[1:] + fine[:-1])
    spring_t, _ = statics.spring_torque(np.array(res.pitch_curve), setup.anchor, mid, setup.sigma,
                                        (setup.theta_b, setup.x_b), setup.spring.force)
    tau = setup.profile(mid)
    deg = np.rad2deg(mid)
    fig = figure(7.0, 5.0)
    top, bottom = fig.subplots(2, 1, sharex=True, height_ratios=[3, 2])
    top.plot(deg, tau, label="desired torque tau")
    top.plot(deg, spring_t, ls="--", label="spring torque (statics simulation)")
    top.set_ylabel("torque [N m]")
    top.legend(fontsize=8)
    bottom.plot(deg, (spring_t - tau) * 1e3, color="C3")
    bottom.set_ylabel("residual [mN m]")
    bottom.set_xlabel("theta [deg]")
    v = res.verification
    if v is not None:
        top.set_title(f"max residual {v.max_residual:.2e} of max |tau| "
                      f"({'passed' if v.passed else 'failed'})")
    return svg(fig)


PULLEY_FILES: dict[str, Renderer] = {
    "profile.svg": profile_svg,
    "profile.dxf": profile_dxf,
    "profile.csv": profile_csv,
    "torque.svg": torque_svg,
}


def _joint_renderer(j: int, name: str) -> Renderer:
    def render(problem: BaseModel, result: BaseModel) -> File:
        if not isinstance(result, FiveBarResult) or not isinstance(problem, FiveBarProblem):
            raise FileUnavailable("not a five-bar design")
        if j >= len(result.joints) or result.joints[j].pulley is None or not problem.pulleys:
            raise FileUnavailable(f"joint {j + 1} has no pulley")
        spec = problem.pulleys[j]
        joint = result.joints[j]
        pulley = joint.pulley
        assert spec is not None and pulley is not None
        sub: dict[str, Any] = spec.model_dump()
        sub.update(type="pulley", gravity=problem.gravity,
                   torque={"type": "gravity", "mass": joint.equivalent_mass,
                           "length": joint.equivalent_length,
                           "phase_deg": 0.0 if joint.coefficient > 0 else 180.0})
        return PULLEY_FILES[name](PulleyProblem.model_validate(sub), pulley)
    return render


FILES: dict[str, dict[str, Renderer]] = {
    "pulley": PULLEY_FILES,
    "five_bar": {f"joint{j + 1}-{name}": _joint_renderer(j, name)
                 for j in range(2) for name in PULLEY_FILES},
}


def _pulley_available(problem: dict[str, Any], result: dict[str, Any]) -> list[str]:
    return list(PULLEY_FILES) if result.get("pitch_curve") else []


def _five_bar_available(problem: dict[str, Any], result: dict[str, Any]) -> list[str]:
    names = []
    for j, joint in enumerate(result.get("joints") or []):
        pulley = joint.get("pulley") or {}
        if pulley.get("pitch_curve") and j < 2:
            names += [f"joint{j + 1}-{name}" for name in PULLEY_FILES]
    return names


AVAILABLE: dict[str, Available] = {"pulley": _pulley_available, "five_bar": _five_bar_available}
"""Which files a stored design offers, judged from its JSON (no profile, no files)."""
