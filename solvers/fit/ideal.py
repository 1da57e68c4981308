r"""Zero-free-length starting designs: closed forms, and a least-squares balance for planar arms.

- 1-DOF link and spherical chain (Wang-Kong 2019, sec. 3): a zero-free-length spring from
  a base point at height :math:`h = m g / k` above the pivot O to the centre of mass
  balances the link exactly, since :math:`\tfrac12 k |\mathbf B - \mathbf P|^2 = \text{const}
  - k h\, z_P` and :math:`U_g = m g\, z_P`. Springs sharing a link share its mass. For a
  chain, the ``spherical_chain`` solver is asked first (same design); this closed form is
  the fallback when that family is absent.
- planar arm without attachments: the ``planar_arm`` solver (Lin 2012) for the springs'
  ``between`` pairs, rates chosen within their bounds and attachments inside the links'
  default regions (the bounded design of :mod:`solvers.planar.bounded`).
- planar arm (Lin 2012): :func:`balance_zero_free_length` moves given attachments (e.g. the
  rounded Table III) to an exact balance, solving eqs. (15), (17) in their torque form: the
  zero-free-length residual joint torque vanishes at every sampled posture.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from scipy.optimize import least_squares

from schemas.fit import (
    Attachment,
    FitLink,
    FitPlanarArm,
    FitSphericalChain,
    FitSpring,
    LinkAttachment,
    PlanarAttachment,
    SphericalAttachment,
)
from solvers.errors import SolverInputError
from solvers.fit.kinematics import Array, Chain
from solvers.fit.mechanism import MechanismModel
from solvers.fit.torques import Ends, torque_maps
from solvers.registry import Solver, get_solver

WANG_KONG = "zero-free-length closed form (Wang-Kong 2019: base point m g / k above O, at the com)"
SPHERICAL_SOLVER = "the spherical_chain solver's zero-free-length design (Wang-Kong 2019)"
PLANAR_SOLVER = "the planar_arm solver's zero-free-length design (Lin 2012, eqs. 15 and 17)"


class NoIdealError(Exception):
    """The zero-free-length solver found no design to start from (its reason attached)."""


def nominal_rate(low: float, high: float) -> float:
    """The rate a zero-free-length start is designed for: the geometric mean of the bounds."""
    return float(np.sqrt(low * high)) if low > 0 else float(high)


def _foreign(problem_type: str, family: str) -> Solver | None:
    """Another family's solver, asked for through the registry (no family imports another),
    or None when none of that type is registered.

    ``family`` is the package that solves ``problem_type``: named here so that its code is
    part of spring_fit's version (:mod:`solvers.versions` follows modules named to a call),
    and checked, so the name cannot go stale.
    """
    try:
        solver = get_solver(problem_type)
    except KeyError:
        return None
    if not solver.solve.__module__.startswith(f"{family}."):
        raise RuntimeError(
            f"{problem_type} is solved by {solver.solve.__module__}, not "
            f"{family}: name its family here"
        )
    return solver


def closed_form(
    mech: MechanismModel, springs: list[FitSpring], gravity: float
) -> tuple[dict[int, Attachment], str]:
    """Attachments for the springs that have none, and where they come from.

    Raises :class:`NoIdealError` when the planar or spherical solver finds none.
    """
    missing = [i for i, s in enumerate(springs) if s.attachment is None and s.candidates is None]
    out: dict[int, Attachment] = {}
    if not missing:
        return out, "request attachments"
    if isinstance(mech, FitLink):
        share = mech.mass / len(missing)
        for i in missing:
            k = nominal_rate(springs[i].rate.min, springs[i].rate.max)
            # Wang-Kong 2019, eq. (12): h = m g / k above the pivot, at the centre of mass.
            out[i] = LinkAttachment(base=[0.0, share * gravity / k], point=[0.0, mech.com])
        return out, WANG_KONG
    if isinstance(mech, FitPlanarArm):
        return _planar(mech, springs, gravity), PLANAR_SOLVER
    n = len(mech.links)
    links = {i: springs[i].link or i + 1 for i in missing}
    for i, link in links.items():
        if link > n:
            raise SolverInputError(f"spring {i} has no link to pull on", field=f"springs.{i}.link")
    foreign = _spherical(mech, springs, links, gravity)
    if foreign is not None:
        return foreign, SPHERICAL_SOLVER
    for i, link in links.items():
        lk = mech.links[link - 1]
        share = lk.mass / sum(1 for v in links.values() if v == link)
        k = nominal_rate(springs[i].rate.min, springs[i].rate.max)
        # Wang-Kong 2019, eq. (12): H_i = (0, 0, m_i g / k), at the centre of mass.
        out[i] = SphericalAttachment(
            link=link,
            base_point=[0.0, 0.0, share * gravity / k],
            attachment=[float(x) for x in lk.com],
        )
    return out, WANG_KONG


def _planar(mech: FitPlanarArm, springs: list[FitSpring], gravity: float) -> dict[int, Attachment]:
    """Ask the planar_arm solver for the zero-free-length attachments of ``between`` pairs."""
    solver = _foreign("planar_arm", "solvers.planar")
    if solver is None:
        raise SolverInputError(
            "planar springs need attachments (no planar_arm solver here)", field="springs"
        )
    request = solver.problem.model_validate(
        {
            "type": "planar_arm",
            "gravity": gravity,
            "ground_angle_deg": mech.ground_angle_deg,
            "links": [
                {"length": lk.length, "mass": lk.mass, "com": lk.com, "com_offset": lk.com_offset}
                for lk in mech.links
            ],
            # Rates left to the solver, within the springs' common rate range: the bounded
            # design keeps every attachment in its link's region (issue 13), so the fit starts
            # from, and its search moves around, attachments a builder can make.
            **_planar_springs(mech, springs),
        }
    )
    result: Any = solver.solve(request)  # its family's result model, read by field
    if not result.feasible or len(result.springs) != len(springs):
        raise NoIdealError(result.reason or "the planar_arm solver found no design")
    out: dict[int, Attachment] = {}
    for i, (want, got) in enumerate(zip(springs, result.springs, strict=True)):
        assert list(got.between) == list(want.between or [])
        out[i] = PlanarAttachment(
            between=list(got.between),
            a=got.a,
            alpha_deg=got.alpha_deg,
            b=got.b,
            beta_deg=got.beta_deg,
        )
    return out


def _planar_springs(mech: FitPlanarArm, springs: list[FitSpring]) -> dict[str, Any]:
    """The planar_arm request's springs (and limits) for the start ``mech`` asks."""
    if mech.start_limits == "none":
        return {
            "springs": [
                {"between": s.between, "rate": nominal_rate(s.rate.min, s.rate.max)}
                for s in springs
            ]
        }
    # Each spring's rate chosen within its own bounds (a zero lower bound: 1e-3 N/m).
    return {
        "springs": [
            {"between": s.between, "rate_range": [max(s.rate.min, 1e-3), max(s.rate.max, 1e-3)]}
            for s in springs
        ]
    }


def _spherical(
    mech: FitSphericalChain, springs: list[FitSpring], links: dict[int, int], gravity: float
) -> dict[int, Attachment] | None:
    """The spherical_chain solver's springs, when there and one spring per link is asked."""
    solver = _foreign("spherical_chain", "solvers.spherical")
    if solver is None or len(set(links.values())) != len(links):
        return None
    rates = [1.0] * len(mech.links)
    for i, link in links.items():
        rates[link - 1] = nominal_rate(springs[i].rate.min, springs[i].rate.max)
    request = solver.problem.model_validate(
        {
            "type": "spherical_chain",
            "gravity": gravity,
            "rates": rates,
            "links": [
                {"twist_deg": lk.twist_deg, "mass": lk.mass, "com": lk.com} for lk in mech.links
            ],
        }
    )
    result: Any = solver.solve(request)  # its family's result model, read by field
    by_link = {sp.link: sp for sp in result.springs}
    if not result.feasible or any(link not in by_link for link in links.values()):
        return None
    return {
        i: SphericalAttachment(
            link=link,
            base_point=list(by_link[link].base_point),
            attachment=list(by_link[link].attachment),
        )
        for i, link in links.items()
    }


def pack(ends: list[Ends]) -> Array:
    """The local coordinates of both ends of every spring, flat."""
    return np.concatenate([np.concatenate([e.local_p, e.local_q]) for e in ends])


def unpack(template: list[Ends], x: Array) -> list[Ends]:
    """Ends like ``template`` with local coordinates from :func:`pack`'s layout."""
    out, at = [], 0
    for e in template:
        dim = e.local_p.size
        out.append(
            Ends(e.link_p, x[at : at + dim].copy(), e.link_q, x[at + dim : at + 2 * dim].copy())
        )
        at += 2 * dim
    return out


def balance_zero_free_length(
    chain: Chain, ends: list[Ends], k: Array, q: Array
) -> tuple[list[Ends], float]:
    """Move ``ends`` so that zero-free-length springs of rates ``k`` balance ``chain``.

    Least squares (scipy, trust region) on the residual joint torques at postures ``q``,
    from the given ends. Returns the new ends and the largest residual left [N m].
    """
    zero = np.zeros(len(ends))

    def residual(x: Array) -> Array:  # Lin 2012, eqs. (15), (17) as joint torques
        return torque_maps(chain, q, unpack(ends, x)).residual(k, zero).ravel()

    sol = least_squares(residual, pack(ends), xtol=1e-15, ftol=1e-15, gtol=1e-15, max_nfev=200)
    return unpack(ends, sol.x), float(np.abs(residual(sol.x)).max())
