"""Warnings: numbers of a solved design that an engineer would question.

Computed after solving, by a pure inspection of the request and its result: nothing here
changes a design or its verdict. One function per problem type (registered on its
:class:`solvers.registry.Solver` entry as ``warnings=``) returns a list of
:class:`schemas.common.DesignWarning`; :meth:`Solver.run` appends them to the result.
Every threshold is a field of :class:`WarningLimits` (the service reads each from
``EQUIPOISE_WARN_<NAME>``).

Codes (docs/conventions.md, "Warning codes"):

- ``attachment_off_link``: a spring end outside its link's region: the request's stated
  limits exactly, else the default region (from a tail of ``DEFAULT_BEHIND_JOINT`` of the
  link behind its proximal joint to its distal joint) with a bracket's reach beyond either
  end and across the link;
- ``attachment_off_region``: a fixed (ground) end further from the base than the arm reaches;
- ``force_over_weight``: a peak spring force above a multiple of the mechanism's weight
  (springs on links: planar, spherical, fit; a pulley's cable force is the weight times a
  lever ratio by design, so pulleys are judged by their size instead);
- ``spring_too_short``: a spring shorter than a few millimetres somewhere in the workspace;
- ``rate_outside_catalogue``: a rate catalogue extension springs do not cover;
- ``pulley_larger_than_arm`` / ``pulley_larger_than_anchor``: a pitch radius above the arm
  length of the torque, or above the anchor's distance |OP0|;
- ``curvature_below_cable``: a pitch radius of curvature below the cable thickness or a few
  millimetres;
- ``cable_near_pivot``: the cable passing within a few millimetres of the pivot;
- ``spring_not_needed``: springs on a mechanism whose gravity exerts no joint torque;
- ``angles_look_like_radians``: degree fields whose values all look like radians;
- ``mass_looks_like_grams``: a mass above 100 kg on a sub-metre link (grams as kilograms?).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from schemas.common import DesignWarning
from schemas.fit import (
    FitLink,
    FitPlanarArm,
    LinkAttachment,
    PlanarAttachment,
    SpringFitProblem,
    SpringFitResult,
)
from schemas.planar import DEFAULT_BEHIND_JOINT, PlanarArmProblem, PlanarArmResult
from schemas.pulley import FiveBarProblem, FiveBarResult, PulleyProblem, PulleyResult
from schemas.pulley_design import PulleyDesignProblem, PulleyDesignResult
from schemas.spherical import (
    SphericalChainProblem,
    SphericalChainResult,
    SphericalCompositionProblem,
    SphericalCompositionResult,
)

Warnings = list[DesignWarning]


@dataclass(frozen=True)
class WarningLimits:
    """Every threshold a warning compares against (SI units; defaults in brackets).

    Attributes
    ----------
    bracket_width : float
        Largest distance of an attachment across its link's line [0.05 m]; also how far
        beyond its default region (tail included) along the link an end may sit.
    ground_reach : float
        A ground end may be this multiple of the arm's reach from the base [1.0].
    force_weight_ratio : float
        Largest peak spring force as a multiple of the mechanism's weight m g [10].
    min_spring_length : float
        Shortest spring length anywhere in the workspace [0.005 m].
    rate_min, rate_max : float
        The rates catalogue extension springs cover [10 N/m, 2e5 N/m].
    min_curvature_radius : float
        Smallest pitch radius of curvature, whatever the cable [0.003 m].
    min_moment_arm : float
        Closest the cable may pass to the pivot [0.003 m].
    radian_span_deg : float
        Degree ranges all within +-2 pi and narrower than this look like radians [7 deg].
    gram_mass : float
        A mass above this on a link shorter than 1 m looks like grams [100 kg].
    """

    bracket_width: float = 0.05
    ground_reach: float = 1.0
    force_weight_ratio: float = 10.0
    min_spring_length: float = 0.005
    rate_min: float = 10.0
    rate_max: float = 2e5
    min_curvature_radius: float = 0.003
    min_moment_arm: float = 0.003
    radian_span_deg: float = 7.0
    gram_mass: float = 100.0


SUB_METRE = 1.0
"""Links shorter than this [m] carry masses judged by ``gram_mass``."""

UNFORCED = 1e-9
"""Gravity joint torque below this fraction of m g L counts as none."""


def _warn(code: str, message: str, value: float | None = None,
          limit: float | None = None) -> DesignWarning:
    return DesignWarning(code=code, message=message, value=value, limit=limit)


# --------------------------------------------------------------------------- shared checks


def on_segment(where: str, x: float, y: float, length: float,
               limits: WarningLimits) -> Warnings:
    """``attachment_off_link`` when (x, y) in a link frame (x along the link from its proximal
    joint) lies beyond a joint or across the link by more than a bracket's reach."""
    reach = limits.bracket_width
    beyond = max(-x, x - length, 0.0)
    if beyond > reach:
        return [_warn("attachment_off_link", f"{where} is {beyond:.4g} m beyond the joints of "
                      f"its {length:.4g} m link", beyond, reach)]
    if abs(y) > reach:
        return [_warn("attachment_off_link", f"{where} is {abs(y):.4g} m across its link",
                      abs(y), reach)]
    return []


Region = tuple[float, float, float, float]
"""(along_lo, along_hi, across_lo, across_hi) in a link's frame [m], as
:func:`solvers.planar.limits.region`."""


def default_region(length: float, limits: WarningLimits) -> Region:
    """The default region of a ``length`` link as the warning judges it.

    The solver's default (``schemas.planar.PlanarLimits``): from ``DEFAULT_BEHIND_JOINT``
    of the link behind its proximal joint (the tail: strictly between the joints no
    design balances three or more moving links, docs/conventions.md) to its distal
    joint; widened by ``bracket_width`` beyond either end, and ``bracket_width`` across.
    """
    reach = limits.bracket_width
    return -DEFAULT_BEHIND_JOINT * length - reach, length + reach, -reach, reach


def in_link_region(where: str, x: float, y: float, length: float, region: Region,
                   slack: float = 0.0, code: str = "attachment_off_link") -> Warnings:
    """``attachment_off_link`` when (x, y) in a link frame (x along the link from its proximal
    joint) lies outside ``region`` by more than ``slack`` (round-off of a stated region);
    ``code`` ``attachment_off_region`` for the ground's stated region (frame at J12).

    ``value`` and ``limit`` are signed so that value > limit: behind the proximal joint
    (-x against the region's -along_lo), along (x against along_hi), across to the left
    (y against across_hi) or right (-y against -across_lo).
    """
    lo, hi, clo, chi = region
    found = [(lo - x, -x, -lo, f"{-x:.4g} m behind the proximal joint"),
             (x - hi, x, hi, f"{x:.4g} m along"),
             (y - chi, y, chi, f"{y:.4g} m to the left"),
             (clo - y, -y, -clo, f"{-y:.4g} m to the right")]
    gap, value, bound, text = max(found, key=lambda f: f[0])
    if gap <= slack:
        return []
    return [_warn(code, f"{where} is {text} of its {length:.4g} m link, "
                  f"{gap:.4g} m outside its region", value, bound + slack)]


def in_region(where: str, distance: float, reach: float, limits: WarningLimits) -> Warnings:
    """``attachment_off_region`` when a fixed end is further from the base than allowed."""
    limit = limits.ground_reach * reach
    if distance > limit:
        return [_warn("attachment_off_region", f"{where} is {distance:.4g} m from the base, "
                      f"beyond {limit:.4g} m", distance, limit)]
    return []


def peak_force(where: str, force: float, weight: float, limits: WarningLimits) -> Warnings:
    """``force_over_weight`` when a spring's peak force exceeds the ratio times the weight."""
    limit = limits.force_weight_ratio * weight
    if weight > 0 and force > limit:
        return [_warn("force_over_weight", f"{where} pulls {force:.4g} N, more than "
                      f"{limits.force_weight_ratio:g} times the weight ({weight:.4g} N)",
                      force, limit)]
    return []


def shortest(where: str, length: float, limits: WarningLimits) -> Warnings:
    """``spring_too_short`` when a spring gets shorter than brackets allow."""
    if length < limits.min_spring_length:
        return [_warn("spring_too_short", f"{where} shortens to {length:.4g} m: its brackets "
                      "collide unless it runs on a cable", length, limits.min_spring_length)]
    return []


def catalogue_rate(where: str, rate: float, limits: WarningLimits) -> Warnings:
    """``rate_outside_catalogue`` for a rate outside [rate_min, rate_max]."""
    if rate < limits.rate_min:
        return [_warn("rate_outside_catalogue", f"{where}: rate {rate:.4g} N/m is below "
                      "catalogue extension springs", rate, limits.rate_min)]
    if rate > limits.rate_max:
        return [_warn("rate_outside_catalogue", f"{where}: rate {rate:.4g} N/m is above "
                      "catalogue extension springs", rate, limits.rate_max)]
    return []


def degree_ranges(where: str, ranges: Sequence[tuple[float, float]],
                  limits: WarningLimits) -> Warnings:
    """``angles_look_like_radians`` when every degree range lies within +-2 pi and is narrower
    than ``radian_span_deg`` while not empty: (0, 1.57) was meant as 0-90 deg."""
    spans = [abs(b - a) for a, b in ranges]
    if not ranges or max(spans) == 0:
        return []
    small = all(abs(v) <= 2 * math.pi for r in ranges for v in r)
    if small and max(spans) < limits.radian_span_deg:
        return [_warn("angles_look_like_radians", f"{where} span at most {max(spans):.4g} deg, "
                      "all within +-2 pi: were radians given where degrees are expected?",
                      max(spans), limits.radian_span_deg)]
    return []


def degree_values(where: str, values: Sequence[float], limits: WarningLimits) -> Warnings:
    """``angles_look_like_radians`` for fixed angles (twists): all nonzero ones within +-2 pi
    and none a whole degree, as 1.5708 for 90 deg is."""
    nonzero = [v for v in values if v != 0]
    if nonzero and all(abs(v) <= 2 * math.pi and v != round(v) for v in nonzero):
        return [_warn("angles_look_like_radians", f"{where} are all within +-2 pi and not whole "
                      "degrees: were radians given where degrees are expected?",
                      max(abs(v) for v in nonzero), 2 * math.pi)]
    return []


def masses(where: str, pairs: Iterable[tuple[float, float]], limits: WarningLimits) -> Warnings:
    """``mass_looks_like_grams`` for a (mass, size) with mass > gram_mass and size < 1 m."""
    for i, (m, size) in enumerate(pairs):
        if m > limits.gram_mass and size < SUB_METRE:
            return [_warn("mass_looks_like_grams", f"{where} {i + 1}: {m:.4g} kg on a "
                          f"{size:.4g} m link: were grams given as kilograms?", m,
                          limits.gram_mass)]
    return []


def unforced(springs: int, torque: float, scale: float) -> Warnings:
    """``spring_not_needed`` when springs act on a mechanism gravity does not turn."""
    if springs and torque <= UNFORCED * scale:
        return [_warn("spring_not_needed", f"gravity exerts {torque:.3g} N m on every joint: "
                      f"the {springs} spring(s) are not needed", torque, UNFORCED * scale)]
    return []


# --------------------------------------------------------------------------- planar kinematics


def planar_gravity_torque(links: Sequence[Any], ground_deg: float, g: float,
                          postures: int = 32, seed: int = 0) -> float:
    """Largest |gravity joint torque| of a planar arm over random postures [N m].

    Independent of the solvers: the centres of mass by forward kinematics, the torque at
    joint u as the sum over links w >= u of m_w g times the horizontal lever about J(u-1,u).
    """
    rng = np.random.default_rng(seed)
    worst = 0.0
    for _ in range(postures):
        psi = math.radians(ground_deg) + np.cumsum(rng.uniform(-math.pi, math.pi, len(links)))
        joints, coms = [0.0], []
        for link, p in zip(links, psi, strict=True):
            x0 = joints[-1]
            off = getattr(link, "com_offset", 0.0)
            coms.append(x0 + link.com * math.cos(p) - off * math.sin(p))
            joints.append(x0 + link.length * math.cos(p))
        for u in range(len(links)):
            lever = sum(links[w].mass * (coms[w] - joints[u]) for w in range(u, len(links)))
            worst = max(worst, abs(g * lever))
    return worst


def _planar_scale(links: Sequence[Any], g: float) -> float:
    return g * sum(link.mass for link in links) * sum(link.length for link in links)


# --------------------------------------------------------------------------- families


def _planar_ends(problem: PlanarArmProblem, result: PlanarArmResult,
                 limits: WarningLimits) -> Warnings:
    """Attachment warnings of a ``planar_arm`` result against the region in effect.

    Stated ``limits``: their regions exactly (the solver's own boxes, to round-off). Else
    the default regions with the warning's thresholds (:func:`default_region`) and, for
    the ground, ``ground_reach`` arm reaches from the base.
    """
    # Imported here: solvers.planar registers its solvers, and the registry imports this.
    from solvers.planar.arm import Arm
    from solvers.planar.limits import SLACK, region

    links = problem.links
    reach = sum(link.length for link in links)
    stated = problem.limits
    arm = Arm.from_problem(problem) if stated is not None else None
    slack = SLACK * max(1.0, max(link.length for link in links))
    out: Warnings = []
    for j, s in enumerate(result.springs):
        name = f"spring {j + 1} ({s.between[0]}S{s.between[1]})"
        for link, (x, y) in zip(s.between, (s.point_on_u, s.point_on_v), strict=True):
            where = f"{name}'s {'ground end' if link == 1 else f'end on link {link}'}"
            if arm is not None and stated is not None:
                code = "attachment_off_region" if link == 1 else "attachment_off_link"
                length = reach if link == 1 else links[link - 2].length
                out += in_link_region(where, x, y, length, region(arm, stated, link), slack,
                                      code)
            elif link == 1:
                out += in_region(where, math.hypot(x, y), reach, limits)
            else:
                length = links[link - 2].length
                out += in_link_region(where, x, y, length, default_region(length, limits))
    return out


def planar_arm_warnings(problem: PlanarArmProblem, result: PlanarArmResult,
                        limits: WarningLimits) -> Warnings:
    """Warnings of a ``planar_arm`` result (its springs; inputs when there are none)."""
    links = problem.links
    weight = problem.gravity * sum(link.mass for link in links)
    out: Warnings = _planar_ends(problem, result, limits)
    for j, s in enumerate(result.springs):
        name = f"spring {j + 1} ({s.between[0]}S{s.between[1]})"
        out += peak_force(name, s.force_max, weight, limits)
        out += shortest(name, s.length_min, limits)
        out += catalogue_rate(name, s.rate, limits)
    # A spring's rate may be left to the solver (None: chosen within the limits, issue 13).
    rates = [s.rate for s in problem.springs or [] if s.rate is not None] + (
        [problem.rate] if problem.rate else [])
    if not result.springs:
        for r in rates:
            out += catalogue_rate("requested spring", r, limits)
    torque = planar_gravity_torque(links, problem.ground_angle_deg, problem.gravity)
    out += unforced(len(result.springs) or len(rates), torque,
                    _planar_scale(links, problem.gravity))
    out += masses("link", ((link.mass, link.length) for link in links), limits)
    return out


def planar_topology_warnings(problem: Any, result: Any, limits: WarningLimits) -> Warnings:
    """``planar_topology`` has no numbers to question (only counts): never a warning."""
    return []


def _spherical_springs(result: SphericalChainResult, weight: float, reach: float,
                       limits: WarningLimits, prefix: str = "") -> Warnings:
    out: Warnings = []
    for s in result.springs:
        name = f"{prefix}spring of link {s.link}"
        out += in_region(f"{name}'s base point", float(np.linalg.norm(s.base_point)), reach,
                         limits)
        out += peak_force(name, s.force_max, weight, limits)
        out += shortest(name, s.length_min, limits)
        out += catalogue_rate(name, s.rate, limits)
    return out


def _chain_inputs(links: Sequence[Any], limits: WarningLimits, prefix: str = "") -> Warnings:
    size = max(float(np.linalg.norm(link.com)) for link in links)
    return (degree_values(f"{prefix}twist_deg values", [link.twist_deg for link in links], limits)
            + masses(f"{prefix}link", ((link.mass, size) for link in links), limits))


def _chain_reach(links: Sequence[Any]) -> float:
    """Twice the furthest centre of mass from O: where a base point still looks reasonable."""
    return 2.0 * max(float(np.linalg.norm(link.com)) for link in links) or 1.0


def spherical_chain_warnings(problem: SphericalChainProblem, result: SphericalChainResult,
                             limits: WarningLimits) -> Warnings:
    """Warnings of a ``spherical_chain`` result."""
    weight = problem.gravity * sum(link.mass for link in problem.links)
    return (_spherical_springs(result, weight, _chain_reach(problem.links), limits)
            + _chain_inputs(problem.links, limits))


def spherical_composition_warnings(problem: SphericalCompositionProblem,
                                   result: SphericalCompositionResult,
                                   limits: WarningLimits) -> Warnings:
    """Warnings of a ``spherical_composition`` result: each unit's springs and inputs."""
    weight = problem.gravity * (sum(link.mass for u in problem.units for link in u.links)
                                + sum(s.mass for s in problem.substitutions))
    out: Warnings = []
    for i, (unit, ur) in enumerate(zip(problem.units, result.units, strict=False)):
        prefix = f"unit {i + 1}: "
        out += _spherical_springs(ur, weight, _chain_reach(unit.links), limits, prefix)
        out += _chain_inputs(unit.links, limits, prefix)
    return out


def mass_substitution_warnings(problem: Any, result: Any, limits: WarningLimits) -> Warnings:
    """Warnings of a ``mass_substitution`` result: only its inputs (it has no springs)."""
    size = max(float(np.linalg.norm(problem.com)), problem.t0 or 0.0, abs(problem.t2 or 0.0))
    out = masses("link", [(problem.mass, size)], limits)
    if problem.angle_deg is not None:
        out += degree_values("angle_deg", [problem.angle_deg], limits)
    return out


def _gravity_terms(torque: Any) -> list[Any]:
    if torque.type == "gravity":
        return [torque]
    if torque.type == "sum":
        return [t for term in torque.terms for t in _gravity_terms(term)]
    return []


def pulley_checks(result: PulleyResult, *, anchor: float, arm: float | None,
                  cable: float, limits: WarningLimits, prefix: str = "") -> Warnings:
    """Warnings of one designed pulley: its size, curvature and moment arm.

    ``anchor`` is |OP0| [m], ``arm`` the longest arm of the torque's gravity terms (None
    for a table torque), ``cable`` the cable thickness [m].
    """
    out: Warnings = []
    big = result.max_radius
    if big is not None and arm is not None and big > arm:
        out.append(_warn("pulley_larger_than_arm", f"{prefix}the pulley's radius {big:.4g} m "
                         f"exceeds the arm's length {arm:.4g} m", big, arm))
    if big is not None and big > anchor:
        out.append(_warn("pulley_larger_than_anchor", f"{prefix}the pulley's radius {big:.4g} "
                         f"m exceeds the anchor's distance {anchor:.4g} m", big, anchor))
    rho = result.min_radius_of_curvature
    floor = max(cable, limits.min_curvature_radius)
    if rho is not None and result.pitch_curve and rho < floor:
        out.append(_warn("curvature_below_cable", f"{prefix}the pitch curve bends to a radius "
                         f"of {rho:.4g} m, below {floor:.4g} m", rho, floor))
    arms = result.samples.moment_arm
    if arms and min(arms) < limits.min_moment_arm:
        out.append(_warn("cable_near_pivot", f"{prefix}the cable passes {min(arms):.4g} m from "
                         "the pivot", min(arms), limits.min_moment_arm))
    # No force_over_weight here: a pulley's cable force is the weight times arm / moment
    # arm by design (Endo 2010's own example pulls 20 times its weight); the spring's
    # stroke and the pulley's size are what bound it.
    return out


def _pulley_spring(spring: Any, limits: WarningLimits, prefix: str = "") -> Warnings:
    return catalogue_rate(f"{prefix}spring", spring.rate, limits) if spring.type == "linear" \
        else []


def pulley_warnings(problem: PulleyProblem, result: PulleyResult,
                    limits: WarningLimits) -> Warnings:
    """Warnings of a ``pulley`` result."""
    terms = _gravity_terms(problem.torque)
    arm = max((t.length for t in terms), default=None)
    out = pulley_checks(result, anchor=math.hypot(problem.anchor.x, problem.anchor.y), arm=arm,
                        cable=problem.cable_thickness, limits=limits)
    out += _pulley_spring(problem.spring, limits)
    out += degree_ranges("range_deg", [(problem.range_deg[0], problem.range_deg[1])], limits)
    out += masses("mass of torque term", ((t.mass, t.length) for t in terms), limits)
    return out


def five_bar_warnings(problem: FiveBarProblem, result: FiveBarResult,
                      limits: WarningLimits) -> Warnings:
    """Warnings of a ``five_bar`` result: each joint's pulley, and the masses."""
    out: Warnings = []
    for j, joint in enumerate(result.joints):
        spec = problem.pulleys[j] if problem.pulleys and j < len(problem.pulleys) else None
        if joint.pulley is None or spec is None:
            continue
        prefix = f"joint {j + 1}: "
        out += pulley_checks(joint.pulley, anchor=math.hypot(spec.anchor.x, spec.anchor.y),
                             arm=joint.equivalent_length, cable=spec.cable_thickness,
                             limits=limits, prefix=prefix)
        out += _pulley_spring(spec.spring, limits, prefix)
        out += degree_ranges(f"{prefix}range_deg", [(spec.range_deg[0], spec.range_deg[1])],
                             limits)
    if problem.masses and problem.lengths:
        size = max(problem.lengths.la, problem.lengths.lb)
        out += masses("mass", ((m, size) for m in problem.masses), limits)
    return out


def pulley_design_warnings(problem: PulleyDesignProblem, result: PulleyDesignResult,
                           limits: WarningLimits) -> Warnings:
    """Warnings of a ``pulley_design`` result: its chosen design's, as a ``pulley``'s."""
    out: Warnings = []
    if result.design is not None and result.design_problem is not None:
        out += pulley_warnings(result.design_problem, result.design, limits)
    elif problem.range_deg is not None:
        out += degree_ranges("range_deg", [(problem.range_deg[0], problem.range_deg[1])], limits)
    if problem.spring is not None:
        out += _pulley_spring(problem.spring, limits)
    return _unique(out)


def _unique(found: Warnings) -> Warnings:
    seen: set[str] = set()
    out: Warnings = []
    for w in found:
        if w.message not in seen:
            seen.add(w.message)
            out.append(w)
    return out


def _fit_attachment(att: Any, mech: Any, where: str, limits: WarningLimits) -> Warnings:
    """Attachment checks of one fitted spring, by mechanism kind."""
    if isinstance(att, LinkAttachment) and isinstance(mech, FitLink):
        return (on_segment(f"{where}'s moving end", att.point[0], att.point[1], mech.length,
                           limits)
                + in_region(f"{where}'s fixed end", math.hypot(*att.base), mech.length, limits))
    if isinstance(att, PlanarAttachment) and isinstance(mech, FitPlanarArm):
        u, v = att.between
        lengths = [link.length for link in mech.links]
        au = (att.a * math.cos(math.radians(att.alpha_deg)),
              att.a * math.sin(math.radians(att.alpha_deg)))
        bv = (att.b * math.cos(math.radians(att.beta_deg)),
              att.b * math.sin(math.radians(att.beta_deg)))
        # The fit starts from planar_arm's default regions (tails included): judged so.
        ru = lengths[u - 2] if u > 1 else 0.0
        out = (in_region(f"{where}'s ground end", math.hypot(*au), sum(lengths), limits)
               if u == 1 else
               in_link_region(f"{where}'s end on link {u}", ru + au[0], au[1], ru,
                              default_region(ru, limits)))
        rv = lengths[v - 2]
        return out + in_link_region(f"{where}'s end on link {v}", *bv, rv,
                                    default_region(rv, limits))
    return []


def _fit_links(mech: Any) -> list[tuple[float, float]]:
    """(mass, size) of each link of a fit's mechanism."""
    if isinstance(mech, FitLink):
        return [(mech.mass, mech.length)]
    if isinstance(mech, FitPlanarArm):
        return [(link.mass, link.length) for link in mech.links]
    size = max(float(np.linalg.norm(link.com)) for link in mech.links)
    return [(link.mass, link.reach or size) for link in mech.links]


def spring_fit_warnings(problem: SpringFitProblem, result: SpringFitResult,
                        limits: WarningLimits) -> Warnings:
    """Warnings of a ``spring_fit`` result: its used springs, the workspace and masses."""
    mech = problem.mechanism
    links = _fit_links(mech)
    weight = problem.gravity * sum(m for m, _ in links)
    out: Warnings = []
    used = [s for s in result.springs if s.used]
    for s in used:
        name = f"spring {s.index + 1}"
        out += _fit_attachment(s.attachment, mech, name, limits)
        out += peak_force(name, s.force[1], weight, limits)
        out += shortest(name, s.length[0], limits)
        out += catalogue_rate(name, s.rate, limits)
    if result.check is not None:
        scale = problem.gravity * sum(m * size for m, size in links)
        # no_spring_needed (issue 13) uses none of the requested springs: they are the ones
        # not needed, as planar_arm's requested rates are.
        asked = len(problem.springs) if result.code == "no_spring_needed" else 0
        out += unforced(len(used) or asked, result.check.gravity_max, scale)
    out += degree_ranges("workspace joint ranges",
                         [(j.min_deg, j.max_deg) for j in problem.workspace.joints], limits)
    out += masses("link", links, limits)
    return out
