"""The pulley as a part to build: bore, plate thickness and the cable's fixing hole.

These numbers shape only the files (``profile.dxf``, ``profile.step``); the synthesis and
every result field are the same whatever they are. Lengths in metres, as everywhere in
the API; the files are written in millimetres.
"""

from __future__ import annotations

from pydantic import Field

from schemas.common import Model

STANDARD_BORES_MM = (8.0, 6.0, 5.0, 4.0, 3.0, 2.0)
"""Shaft sizes tried, largest first, when ``bore_diameter`` is not given [mm]."""


class PulleyPart(Model):
    """How the pulley plate is cut: the shaft bore, the hub kept around it, the fixing hole.

    The plate's outline is the surface curve over the wrapped arc, closed around the
    pivot by the tangents to a hub of diameter ``bore_diameter + 2 hub_wall`` and an arc
    of it. The hub must clear every cable line of the range (the cable passes the
    pivot at the smallest moment arm); without ``bore_diameter`` the largest of 8, 6, 5, 4,
    3, 2 mm whose hub clears it is chosen, and the files say which.
    """

    bore_diameter: float | None = Field(
        default=None,
        gt=0,
        le=1.0,
        description="Shaft bore [m], > 0; default the largest of 8, 6, 5, 4, 3, 2 mm whose hub "
        "clears the cable.",
    )
    hub_wall: float = Field(
        default=0.002,
        gt=0,
        le=1.0,
        description="Material kept around the bore by the plate's closing contour [m], > 0.",
    )
    thickness: float = Field(
        default=0.006, gt=0, le=1.0, description="Plate thickness for the STEP solid [m], > 0."
    )
    fix_hole_diameter: float = Field(
        default=0.002,
        gt=0,
        le=0.1,
        description="Diameter of the hole (or width of the slot) that fixes the cable's end [m].",
    )
    fix_slot_length: float = Field(
        default=0.0,
        ge=0,
        le=0.5,
        description="0 for a round fixing hole; > 0: a slot this long (centre to centre) along "
        "the curve, to adjust the cable [m].",
    )
