r"""Mass moment substitution: a link replaced by point masses on its joints (section 4.1).

An RR link i (mass m_i, centre of mass {a_i, b_i, c_i} in frame i: origin O on R_i,
z_i along R_i, x_i along the common normal) becomes point masses m_i1 at
P_i1 = (0, 0, t1) on R_i and m_i2 at P_i2 on R_{i+1} such that (eq. 20)

.. math:: m_i = m_{i1} + m_{i2}, \qquad m_i\,{}^i\mathbf{P}_i =
          m_{i1}\,{}^i\mathbf{P}_{i1} + m_{i2}\,{}^i\mathbf{P}_{i2}.

=============  =========================  ==============================================
axes           P_i2                       solution
=============  =========================  ==============================================
parallel       (0, t0, t2)  (eq. 19)      a = 0, m2 = m b / t0, t1 = (c t0 - b t2) / (t0 - b)
intersecting   (0, t2 Sa, t2 Ca) (eq. 24) a = 0, m2 = m b / (t2 Sa),
                                          t1 = t2 Ca (c tan a - b) / (t2 Sa - b)
skew           (t0, t2 Sa, t2 Ca) (26)    a != 0, m2 = m a / t0, t2 = b t0 / (a Sa),
                                          t1 = t0 (c tan a - b) / (tan a (t0 - a))
=============  =========================  ==============================================

and m1 = m - m2 (eqs. 21, 25, 27; each printed slash divides by the whole product
after it). The tan forms are evaluated as t1 = t2 (c Sa - b Ca) / (t2 Sa - b) and
t1 = t0 (c - b cot a) / (t0 - a), equal where tan a is finite and also valid at 90 deg.

A body with k points (the 3-RRS platform, eqs. 28-30) is solved the same way: the
masses are the (unique) solution of sum m_j = m, sum m_j p_j = m P, when it exists.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from schemas.spherical import (
    MassSubstitutionProblem,
    MassSubstitutionResult,
    PointMass,
    PointsSubstitution,
    RRSubstitution,
)
from solvers.progress import ProgressCallback, no_progress
from solvers.verify import residual_verification

Array = NDArray[np.float64]

REASONS = {
    "ok": "The point masses reproduce the link's mass and first moment.",
    "com_off_plane": (
        "The centre of mass is not in the plane of the two joint axes (a_i = {a:.6g} m, "
        "must be 0 for {axes} axes), so two point masses on the axes cannot replace it."
    ),
    "skew_a_zero": (
        "For skew axes a_i must not be 0 (the second point mass m_i2 = m_i a_i / t0 would "
        "vanish and t2 = b_i t0 / (a_i sin alpha) is undefined)."
    ),
    "axes_coincide": (
        "sin(alpha) = 0: the joint axes are {what}; use the parallel case or another link."
    ),
    "point_at_O": (
        "t2 = 0 puts point 2 at O, on both axes: it carries no moment about R_i, so "
        "m_i2 = m_i b_i / (t2 sin alpha) has no value; choose t2 != 0."
    ),
    "mass_not_positive": (
        "A point mass comes out zero or negative (m_i1 = {m1:.6g} kg, m_i2 = {m2:.6g} kg): "
        "the centre of mass does not lie between the two axes as the substitution needs."
    ),
    "points_mass_not_positive": (
        "A point mass comes out zero or negative (least {least:.6g} kg): the centre of mass "
        "is not inside the polygon (or polyhedron) of the points."
    ),
    "no_solution": (
        "No point masses at the given points reproduce the body's mass and first moment "
        "(residual {res:.3g} kg m): the centre of mass is outside their affine hull."
    ),
    "not_verified": "The point masses failed the independent mass and moment check.",
}
"""Outcome code -> sentence."""

TOLERANCE = 1e-9
"""Largest first-moment residual accepted, relative to m * (largest length involved)."""
_ZERO = 1e-12
"""Relative size below which a coordinate or a sine counts as zero."""


@dataclass(frozen=True)
class Split:
    """Two point masses, or why there are none."""

    code: str
    masses: tuple[float, float] | None = None
    points: tuple[Array, Array] | None = None
    t1: float | None = None
    t2: float | None = None
    info: dict[str, float | str] | None = None


def split_rr(
    axes: str, m: float, com: Array, *, alpha: float = 0.0, t0: float = 0.0, t2: float = 0.0
) -> Split:
    """Eqs. (19)-(27): the two point masses of an RR link (alpha [rad])."""
    a, b, c = (float(x) for x in com)
    L = max(float(np.linalg.norm(com)), t0, abs(t2), 1e-300)
    Sa, Ca = math.sin(alpha), math.cos(alpha)
    if axes in ("parallel", "intersecting") and abs(a) > _ZERO * L:  # a_i = 0 (eqs. 21, 25)
        return Split("com_off_plane", info={"a": a, "axes": axes})
    if axes == "skew" and abs(a) <= _ZERO * L:
        return Split("skew_a_zero")
    if axes in ("intersecting", "skew") and abs(Sa) <= _ZERO:
        what = "the same line" if axes == "intersecting" else "parallel"
        return Split("axes_coincide", info={"what": what})
    if axes == "parallel":
        m2 = m * b / t0  # eq. (21)
        den = t0 - b
        p2 = np.array([0.0, t0, t2])  # eq. (19)
    elif axes == "intersecting":
        if abs(t2) <= _ZERO * L:
            return Split("point_at_O")
        m2 = m * b / (t2 * Sa)  # eq. (25)
        den = t2 * Sa - b
        p2 = np.array([0.0, t2 * Sa, t2 * Ca])  # eq. (24)
    else:
        m2 = m * a / t0  # eq. (27)
        t2 = b * t0 / (a * Sa)  # eq. (27)
        den = t0 - a
        p2 = np.array([t0, t2 * Sa, t2 * Ca])  # eq. (26)
    m1 = m - m2  # eq. (20); the m_i1 of eqs. (21), (25), (27) once t1 is known
    if not (m1 > 0 and m2 > 0) or abs(den) <= _ZERO * L:
        return Split("mass_not_positive", info={"m1": m1, "m2": m2})
    if axes == "parallel":
        t1 = (c * t0 - b * t2) / den  # eq. (21)
    elif axes == "intersecting":
        t1 = t2 * (c * Sa - b * Ca) / den  # eq. (25), tan form multiplied through by Ca
    else:
        t1 = t0 * (c - b * Ca / Sa) / den  # eq. (27), tan form divided through by tan
    p1 = np.array([0.0, 0.0, t1])  # eqs. (19), (24), (26)
    return Split("ok", (m1, m2), (p1, p2), t1, t2)


def split_points(m: float, com: Array, points: Array) -> tuple[Array, float]:
    """Point masses m_j at ``points`` (k, 3) with sum m_j = m and sum m_j p_j = m com.

    Least squares on the 4 x k system; the residual says whether an exact solution
    exists (eqs. 28-29 for the 3-RRS platform).
    """
    A = np.vstack([np.ones(len(points)), points.T])  # eq. (28): sum m_j, sum m_j p_j
    rhs = np.concatenate([[m], m * com])
    masses, *_ = np.linalg.lstsq(A, rhs, rcond=None)
    return masses, float(np.linalg.norm(A @ masses - rhs))


def check(
    m: float, com: Array, masses: Array, points: Array, length: float
) -> MassSubstitutionResult:
    """Result with the verification: mass and first moment summed back from the points."""
    moment = masses @ points - m * com  # eq. (20), summed back: (3,)
    mass_err = float(abs(masses.sum() - m))
    scale = m * max(length, 1e-300)
    ver = residual_verification(
        np.concatenate([moment, [mass_err * length]]),
        scale=scale,
        relative_to="m * L, L the largest length of the link (|com|, t0, |t2|, |points|)",
        method="mass and first moment about O summed back from the point masses",
        tolerance=TOLERANCE,
        unit="kg m",
    )
    ok = ver.passed and bool(np.all(masses > 0))
    return MassSubstitutionResult(
        feasible=ok,
        reason=None if ok else REASONS["not_verified"],
        verification=ver,
        status="ok" if ok else "not_verified",
        code=None if ok else "not_verified",
        points=[
            PointMass(mass=float(mj), position=[float(x) for x in p])
            for mj, p in zip(masses, points, strict=True)
        ],
        mass_error=mass_err,
        moment_error=float(np.linalg.norm(moment)),
    )


def solve_rr(problem: MassSubstitutionProblem | RRSubstitution) -> MassSubstitutionResult:
    """The two point masses of one RR link, verified."""
    com = np.asarray(problem.com, dtype=float)
    alpha = math.radians(problem.angle_deg) if problem.angle_deg is not None else 0.0
    t0 = problem.t0 or 0.0
    t2 = problem.t2 or 0.0
    s = split_rr(problem.axes, problem.mass, com, alpha=alpha, t0=t0, t2=t2)
    if s.code != "ok" or s.masses is None or s.points is None:
        return MassSubstitutionResult(
            feasible=False,
            reason=REASONS[s.code].format(**(s.info or {})),
            status=s.code,
            code=s.code,
        )
    pts = np.array(s.points)
    length = max(float(np.linalg.norm(com)), t0, abs(s.t2 or 0.0), float(np.abs(pts).max()))
    res = check(problem.mass, com, np.array(s.masses), pts, length)
    return res.model_copy(update={"t1": s.t1, "t2": s.t2})


def solve_points(body: PointsSubstitution) -> MassSubstitutionResult:
    """The point masses of a body at given points (eqs. 28-30), verified."""
    com = np.asarray(body.com, dtype=float)
    pts = np.array([p.position for p in body.points], dtype=float)
    masses, res = split_points(body.mass, com, pts)
    length = max(float(np.linalg.norm(com)), float(np.abs(pts).max()), 1e-300)
    if res > TOLERANCE * body.mass * length:
        return MassSubstitutionResult(
            feasible=False,
            reason=REASONS["no_solution"].format(res=res),
            status="no_solution",
            code="no_solution",
        )
    out = check(body.mass, com, masses, pts, length)
    if np.any(masses <= 0):
        reason = REASONS["points_mass_not_positive"].format(least=float(masses.min()))
        out = out.model_copy(
            update={
                "feasible": False,
                "status": "points_mass_not_positive",
                "code": "points_mass_not_positive",
                "reason": reason,
            }
        )
    return out


def solve_mass_substitution(
    problem: MassSubstitutionProblem, *, progress: ProgressCallback = no_progress
) -> MassSubstitutionResult:
    r"""Two point masses that replace an RR link (eqs. 19-27 of [1]_).

    The masses m_i1 at P_i1 on the axis of R_i and m_i2 at P_i2 on the axis of R_{i+1}
    keep the link's mass and first moment about O (eq. 20):

    .. math:: m_i = m_{i1} + m_{i2}, \qquad m_i\,{}^i\mathbf{P}_i =
              m_{i1}\,{}^i\mathbf{P}_{i1} + m_{i2}\,{}^i\mathbf{P}_{i2},

    solved in closed form for parallel (eq. 21), intersecting (eq. 25) and skew (eq. 27)
    axes (tests/solvers/spherical/test_substitution.py).

    Parameters
    ----------
    problem : MassSubstitutionProblem
        ``axes`` (parallel, intersecting, skew), ``mass`` [kg], ``com`` [m] in the link
        frame, ``angle_deg`` (alpha), ``t0`` and ``t2`` [m] as the case needs.
    progress : ProgressCallback, optional
        Unused (the work is instant); kept for the common signature.

    Returns
    -------
    MassSubstitutionResult
        ``points`` [{mass, position in the link frame}], ``t1``, ``t2``, and a
        verification that sums mass and first moment back from the points.
        ``feasible`` is false, with the reason, when a required coordinate is not zero
        (a_i for parallel and intersecting axes), is zero (a_i for skew axes), or a
        point mass comes out zero or negative.

    References
    ----------
    .. [1] J. Wang, X. Kong, "A geometric approach to the static balancing of mechanisms
       constructed using spherical kinematic chain units", Mech. Mach. Theory 140 (2019)
       305-320.
    """
    return solve_rr(problem)
