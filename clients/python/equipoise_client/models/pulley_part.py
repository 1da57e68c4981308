from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="PulleyPart")



@_attrs_define
class PulleyPart:
    """ How the pulley plate is cut: the shaft bore, the hub kept around it, the fixing hole.

    The plate's outline is the surface curve over the wrapped arc, closed around the
    pivot by the tangents to a hub of diameter ``bore_diameter + 2 hub_wall`` and an arc
    of it. The hub must clear every cable line of the range (the cable passes the
    pivot at the smallest moment arm); without ``bore_diameter`` the largest of 8, 6, 5, 4,
    3, 2 mm whose hub clears it is chosen, and the files say which.

        Attributes:
            bore_diameter (float | None | Unset): Shaft bore [m], > 0; default the largest of 8, 6, 5, 4, 3, 2 mm whose hub
                clears the cable.
            fix_hole_diameter (float | Unset): Diameter of the hole (or width of the slot) that fixes the cable's end [m].
                Default: 0.002.
            fix_slot_length (float | Unset): 0 for a round fixing hole; > 0: a slot this long (centre to centre) along the
                curve, to adjust the cable [m]. Default: 0.0.
            hub_wall (float | Unset): Material kept around the bore by the plate's closing contour [m], > 0. Default: 0.002.
            thickness (float | Unset): Plate thickness for the STEP solid [m], > 0. Default: 0.006.
     """

    bore_diameter: float | None | Unset = UNSET
    fix_hole_diameter: float | Unset = 0.002
    fix_slot_length: float | Unset = 0.0
    hub_wall: float | Unset = 0.002
    thickness: float | Unset = 0.006





    def to_dict(self) -> dict[str, Any]:
        bore_diameter: float | None | Unset
        if isinstance(self.bore_diameter, Unset):
            bore_diameter = UNSET
        else:
            bore_diameter = self.bore_diameter

        fix_hole_diameter = self.fix_hole_diameter

        fix_slot_length = self.fix_slot_length

        hub_wall = self.hub_wall

        thickness = self.thickness


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if bore_diameter is not UNSET:
            field_dict["bore_diameter"] = bore_diameter
        if fix_hole_diameter is not UNSET:
            field_dict["fix_hole_diameter"] = fix_hole_diameter
        if fix_slot_length is not UNSET:
            field_dict["fix_slot_length"] = fix_slot_length
        if hub_wall is not UNSET:
            field_dict["hub_wall"] = hub_wall
        if thickness is not UNSET:
            field_dict["thickness"] = thickness

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_bore_diameter(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        bore_diameter = _parse_bore_diameter(d.pop("bore_diameter", UNSET))


        fix_hole_diameter = d.pop("fix_hole_diameter", UNSET)

        fix_slot_length = d.pop("fix_slot_length", UNSET)

        hub_wall = d.pop("hub_wall", UNSET)

        thickness = d.pop("thickness", UNSET)

        pulley_part = cls(
            bore_diameter=bore_diameter,
            fix_hole_diameter=fix_hole_diameter,
            fix_slot_length=fix_slot_length,
            hub_wall=hub_wall,
            thickness=thickness,
        )

        return pulley_part

