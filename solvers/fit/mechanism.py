"""From the request's mechanism and attachments to the internal :class:`Chain` and back.

Conversions are done once here, so every other module works in radians, link frames
with x along the link, and link 0 as the ground (points in the base frame).
"""

from __future__ import annotations

import numpy as np

from schemas.fit import (
    Attachment,
    FitLink,
    FitPlanarArm,
    FitSphericalChain,
    LinkAttachment,
    PlanarAttachment,
    SphericalAttachment,
    Workspace,
)
from solvers.fit.kinematics import Array, Chain
from solvers.fit.torques import Ends
from solvers.geometry import rotate, unit

MechanismModel = FitLink | FitPlanarArm | FitSphericalChain


def chain_of(mech: MechanismModel, gravity: float) -> Chain:
    """The internal chain of a request's mechanism."""
    if isinstance(mech, FitLink):
        # theta from upright, clockwise: the link's direction is psi = pi/2 - theta.
        return Chain(
            "planar",
            np.array([mech.mass]),
            np.array([[mech.com, 0.0]]),
            gravity,
            lengths=np.array([mech.length]),
            psi1=np.pi / 2,
            sign=-1.0,
        )
    if isinstance(mech, FitPlanarArm):
        return Chain(
            "planar",
            np.array([lk.mass for lk in mech.links]),
            np.array([[lk.com, lk.com_offset] for lk in mech.links]),
            gravity,
            lengths=np.array([lk.length for lk in mech.links]),
            psi1=float(np.radians(mech.ground_angle_deg)),
        )
    return Chain(
        "spherical",
        np.array([lk.mass for lk in mech.links]),
        np.array([lk.com for lk in mech.links], dtype=float),
        gravity,
        twists=np.radians([lk.twist_deg for lk in mech.links]),
    )


def _polar(r: float, angle_deg: float) -> Array:
    return r * unit(np.radians(angle_deg))  # Lin 2012: r R(angle) q, q along x (eq. 3)


def ends_of(mech: MechanismModel, att: Attachment) -> Ends:
    """Internal ends of one attachment (the schema has checked that it suits ``mech``)."""
    if isinstance(att, LinkAttachment):
        xl, yl = att.point
        return Ends(0, np.array(att.base, dtype=float), 1, np.array([yl, -xl]))
    if isinstance(att, PlanarAttachment):
        assert isinstance(mech, FitPlanarArm)
        u, v = att.between
        a = _polar(att.a, att.alpha_deg)
        if u == 1:
            p = rotate(a, np.radians(mech.ground_angle_deg))  # a R(alpha) q_1 from J12
        else:
            p = np.array([mech.links[u - 2].length, 0.0]) + a  # from the distal joint
        return Ends(u - 1, p, v - 1, _polar(att.b, att.beta_deg))
    return Ends(
        0, np.array(att.base_point, dtype=float), att.link, np.array(att.attachment, dtype=float)
    )


def attachment_of(mech: MechanismModel, like: Attachment, ends: Ends) -> Attachment:
    """The request-form attachment of internal ``ends`` (inverse of :func:`ends_of`)."""
    lp, lq = (np.asarray(x, dtype=float) for x in (ends.local_p, ends.local_q))
    if isinstance(like, LinkAttachment):
        return LinkAttachment(
            base=[float(lp[0]), float(lp[1])], point=[float(-lq[1]), float(lq[0])]
        )
    if isinstance(like, PlanarAttachment):
        assert isinstance(mech, FitPlanarArm)
        u, v = like.between
        if u == 1:
            a = rotate(lp, -np.radians(mech.ground_angle_deg))
        else:
            a = lp - np.array([mech.links[u - 2].length, 0.0])
        return PlanarAttachment(
            between=[u, v],
            a=float(np.hypot(*a)),
            alpha_deg=float(np.degrees(np.arctan2(a[1], a[0]))),
            b=float(np.hypot(*lq)),
            beta_deg=float(np.degrees(np.arctan2(lq[1], lq[0]))),
        )
    assert isinstance(like, SphericalAttachment)
    return SphericalAttachment(
        link=like.link, base_point=[float(x) for x in lp], attachment=[float(x) for x in lq]
    )


def joint_bounds(ws: Workspace) -> tuple[Array, Array]:
    """Lowest and highest joint values [rad]."""
    lo = np.radians([j.min_deg for j in ws.joints])
    hi = np.radians([j.max_deg for j in ws.joints])
    return lo, hi


def halton(ws: Workspace, count: int, seed: int) -> Array:
    """``count`` scrambled Halton postures (count, n) [rad] in the workspace box."""
    from scipy.stats import qmc  # here: scipy.stats costs a third of a second to import

    lo, hi = joint_bounds(ws)
    unit = qmc.Halton(d=lo.size, scramble=True, seed=seed).random(count)
    return lo + unit * (hi - lo)


def corners(ws: Workspace) -> Array:
    """Every corner of the workspace box (2^n, n) [rad], where gravity torques peak."""
    lo, hi = joint_bounds(ws)
    return np.array(np.meshgrid(*zip(lo, hi, strict=True), indexing="ij")).reshape(lo.size, -1).T


def fit_postures(ws: Workspace) -> Array:
    """The postures the fit minimizes over: the grid if given, else Halton samples + corners."""
    if ws.grid is None:
        return np.concatenate([halton(ws, ws.samples, seed=0), corners(ws)])
    lo, hi = joint_bounds(ws)
    axes = [np.linspace(a, b, g) for a, b, g in zip(lo, hi, ws.grid, strict=True)]
    return np.stack([x.ravel() for x in np.meshgrid(*axes, indexing="ij")], axis=1)


def check_postures(ws: Workspace) -> Array:
    """The denser, independent check set: other Halton points plus every corner of the box."""
    return np.concatenate([halton(ws, ws.check_samples, seed=1), corners(ws)])


def path_postures(ws: Workspace, count: int = 121) -> Array:
    """A straight path through joint space from the lowest corner to the highest."""
    lo, hi = joint_bounds(ws)
    return lo + np.linspace(0.0, 1.0, count)[:, None] * (hi - lo)
