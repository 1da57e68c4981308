r"""Zero-free-length starting designs: closed forms, and a least-squares balance for planar arms.

- 1-DOF link and spherical chain (Wang-Kong 2019, sec. 3): a zero-free-length spring from
  a base point at height :math:`h = m g / k` above the pivot O to the centre of mass
  balances the link exactly, since :math:`\tfrac12 k |\mathbf B - \mathbf P|^2 = \text{const}
  - k h\, z_P` and :math:`U_g = m g\, z_P`. Springs sharing a link share its mass.
- planar arm (Lin 2012): :func:`balance_zero_free_length` moves given attachments (e.g. the
  rounded Table III) to an exact balance, solving eqs. (15), (17) in their torque form: the
  zero-free-length residual joint torque vanishes at every sampled posture.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import least_squares

from schemas.fit import (
    Attachment,
    FitLink,
    FitSphericalChain,
    FitSpring,
    LinkAttachment,
    SphericalAttachment,
)
from solvers.errors import SolverInputError
from solvers.fit.kinematics import Array, Chain
from solvers.fit.mechanism import MechanismModel
from solvers.fit.torques import Ends, torque_maps

WANG_KONG = "zero-free-length closed form (Wang-Kong 2019: base point m g / k above O, at the com)"


def _rate(bounds_min: float, bounds_max: float, want: float) -> float:
    return float(min(max(want, bounds_min), bounds_max)) if bounds_max > 0 else 0.0


def closed_form(mech: MechanismModel, springs: list[FitSpring], gravity: float
                ) -> dict[int, Attachment]:
    """Attachments for the springs that have none (link and spherical chain only)."""
    missing = [i for i, s in enumerate(springs) if s.attachment is None and s.candidates is None]
    out: dict[int, Attachment] = {}
    if not missing:
        return out
    if isinstance(mech, FitLink):
        share = mech.mass / len(missing)
        c = mech.com
        for i in missing:
            # h = c makes a symmetric triangle; the rate bound may move h.
            k = _rate(springs[i].rate.min, springs[i].rate.max, share * gravity / max(c, 1e-9))
            h = share * gravity / k if k > 0 else c
            out[i] = LinkAttachment(base=[0.0, h], point=[0.0, c])
        return out
    if not isinstance(mech, FitSphericalChain):
        raise SolverInputError("a planar arm needs attachments", field="springs")
    n = len(mech.links)
    links = {i: springs[i].link or i + 1 for i in missing}
    for i, link in links.items():
        if link > n:
            raise SolverInputError(f"spring {i} has no link to pull on", field=f"springs.{i}.link")
    for i, link in links.items():
        lk = mech.links[link - 1]
        share = lk.mass / sum(1 for v in links.values() if v == link)
        r = float(np.linalg.norm(lk.com))
        k = _rate(springs[i].rate.min, springs[i].rate.max, share * gravity / max(r, 1e-9))
        h = share * gravity / k if k > 0 else r
        out[i] = SphericalAttachment(link=link, base_point=[0.0, 0.0, h],
                                     attachment=[float(x) for x in lk.com])
    return out


def pack(ends: list[Ends]) -> Array:
    """The local coordinates of both ends of every spring, flat."""
    return np.concatenate([np.concatenate([e.local_p, e.local_q]) for e in ends])


def unpack(template: list[Ends], x: Array) -> list[Ends]:
    """Ends like ``template`` with local coordinates from :func:`pack`'s layout."""
    out, at = [], 0
    for e in template:
        dim = e.local_p.size
        out.append(Ends(e.link_p, x[at:at + dim].copy(), e.link_q, x[at + dim:at + 2 * dim].copy()))
        at += 2 * dim
    return out


def balance_zero_free_length(chain: Chain, ends: list[Ends], k: Array, q: Array
                             ) -> tuple[list[Ends], float]:
    """Move ``ends`` so that zero-free-length springs of rates ``k`` balance ``chain``.

    Least squares (scipy, trust region) on the residual joint torques at postures ``q``,
    from the given ends. Returns the new ends and the largest residual left [N m].
    """
    zero = np.zeros(len(ends))

    def residual(x: Array) -> Array:
        return torque_maps(chain, q, unpack(ends, x)).residual(k, zero).ravel()

    sol = least_squares(residual, pack(ends), xtol=1e-15, ftol=1e-15, gtol=1e-15, max_nfev=200)
    return unpack(ends, sol.x), float(np.abs(residual(sol.x)).max())
