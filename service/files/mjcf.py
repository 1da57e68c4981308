"""A small tree of bodies, hinges, sites and spring tendons, and its MJCF (MuJoCo XML) text.

The builders of :mod:`service.files.mechanism` describe each mechanism with these
dataclasses; :func:`to_mjcf` only writes them out, every number at full precision (a
balanced design is a balance of large torques, and rounding would break it). Angles in
the file are radians (``<compiler angle="radian"/>``), lengths metres, masses kilograms.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

POINT_INERTIA_RADIUS = 1e-3
"""Point masses get the diagonal inertia m r^2 (r = 1 mm) about each axis: a tiny stated
value that keeps MuJoCo's mass matrix positive definite; it changes no static torque."""


@dataclass
class Site:
    """A named point of a body (or of the world) [m], in that body's frame."""

    name: str
    pos: tuple[float, float, float]


@dataclass
class Body:
    """A rigid body: its frame relative to its parent, its hinge, its point mass, its sites."""

    name: str
    pos: tuple[float, float, float]
    quat: tuple[float, float, float, float]  # (w, x, y, z), parent frame -> this frame
    joint: str
    axis: tuple[float, float, float]
    mass: float
    com: tuple[float, float, float]
    comment: str = ""
    sites: list[Site] = field(default_factory=list)
    children: list[Body] = field(default_factory=list)


@dataclass
class Fixed:
    """A frame fixed to the world (no joint, no mass) that carries bodies and sites."""

    name: str
    pos: tuple[float, float, float]
    quat: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)
    comment: str = ""
    sites: list[Site] = field(default_factory=list)
    children: list[Body] = field(default_factory=list)


@dataclass
class Spring:
    """A spring as a spatial tendon between two sites: MuJoCo pulls with
    ``stiffness * (length - springlength)``; two ``springlength`` values make a dead band."""

    name: str
    site1: str
    site2: str
    stiffness: float
    springlength: tuple[float] | tuple[float, float]
    comment: str = ""


@dataclass
class Mechanism:
    """Everything one ``mechanism.xml`` holds."""

    name: str
    gravity: tuple[float, float, float]
    notes: list[str]
    world_sites: list[Site] = field(default_factory=list)
    bodies: list[Body | Fixed] = field(default_factory=list)
    springs: list[Spring] = field(default_factory=list)
    timestep: float = 1e-3


def quat_z(angle: float) -> tuple[float, float, float, float]:
    """The rotation by ``angle`` [rad] about z, as (w, x, y, z)."""
    return (math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2))


def quat_x(angle: float) -> tuple[float, float, float, float]:
    """The rotation by ``angle`` [rad] about x, as (w, x, y, z)."""
    return (math.cos(angle / 2), math.sin(angle / 2), 0.0, 0.0)


def vec3(v: ArrayLike) -> tuple[float, float, float]:
    """A 2-D or 3-D point as a 3-tuple of floats (z = 0 for planar points)."""
    a = np.asarray(v, dtype=float).ravel()
    return (float(a[0]), float(a[1]), float(a[2]) if a.size > 2 else 0.0)


def _num(values: tuple[float, ...] | list[float]) -> str:
    return " ".join(repr(float(v)) for v in values)


def _body_xml(parent: ET.Element, body: Body | Fixed) -> None:
    if body.comment:
        parent.append(ET.Comment(f" {body.comment} "))
    el = ET.SubElement(parent, "body", name=body.name, pos=_num(body.pos), quat=_num(body.quat))
    if isinstance(body, Body):
        ET.SubElement(
            el,
            "joint",
            name=body.joint,
            type="hinge",
            axis=_num(body.axis),
            pos="0 0 0",
            damping="0",
        )
        inertia = body.mass * POINT_INERTIA_RADIUS**2
        ET.SubElement(
            el,
            "inertial",
            pos=_num(body.com),
            mass=repr(float(body.mass)),
            diaginertia=_num((inertia,) * 3),
        )
        ET.SubElement(
            el,
            "geom",
            type="sphere",
            size="0.01",
            pos=_num(body.com),
            contype="0",
            conaffinity="0",
            mass="0",
            rgba="0.2 0.4 0.8 1",
        )
    for site in body.sites:
        ET.SubElement(el, "site", name=site.name, pos=_num(site.pos), size="0.004")
    for child in body.children:
        _body_xml(el, child)


def to_mjcf(mech: Mechanism) -> bytes:
    """The mechanism as MJCF text (UTF-8), with its notes as XML comments."""
    root = ET.Element("mujoco", model=mech.name)
    for note in mech.notes:
        root.append(ET.Comment(f" {note} "))
    ET.SubElement(root, "compiler", angle="radian", inertiafromgeom="false", autolimits="true")
    ET.SubElement(
        root, "option", gravity=_num(mech.gravity), timestep=repr(mech.timestep), integrator="RK4"
    )
    world = ET.SubElement(root, "worldbody")
    ET.SubElement(world, "light", pos="0 0 3", dir="0 0 -1")
    for site in mech.world_sites:
        ET.SubElement(world, "site", name=site.name, pos=_num(site.pos), size="0.006")
    for body in mech.bodies:
        _body_xml(world, body)
    if mech.springs:
        tendons = ET.SubElement(root, "tendon")
        for s in mech.springs:
            if s.comment:
                tendons.append(ET.Comment(f" {s.comment} "))
            sp = ET.SubElement(
                tendons,
                "spatial",
                name=s.name,
                stiffness=repr(float(s.stiffness)),
                springlength=_num(s.springlength),
                damping="0",
                width="0.002",
            )
            ET.SubElement(sp, "site", site=s.site1)
            ET.SubElement(sp, "site", site=s.site2)
    ET.indent(root)
    return b'<?xml version="1.0" encoding="utf-8"?>\n' + ET.tostring(root, encoding="utf-8")
