from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.build_hole import BuildHole





T = TypeVar("T", bound="BuildLink")



@_attrs_define
class BuildLink:
    """ One link's drawing: its joints and the holes to drill (link-N.dxf).

        Attributes:
            angle_deg (float): Absolute angle of q_u at the posture [deg].
            holes (list[BuildHole]):
            length_mm (float): r_u, joint to joint [mm] (0 for the ground).
            link (int): Link number (1 = ground).
            origin_world_mm (list[float]): Proximal joint at the posture [mm].
     """

    angle_deg: float
    holes: list[BuildHole]
    length_mm: float
    link: int
    origin_world_mm: list[float]





    def to_dict(self) -> dict[str, Any]:
        from ..models.build_hole import BuildHole # noqa: PLC0415
        angle_deg = self.angle_deg

        holes = []
        for holes_item_data in self.holes:
            holes_item = holes_item_data.to_dict()
            holes.append(holes_item)



        length_mm = self.length_mm

        link = self.link

        origin_world_mm = self.origin_world_mm




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "angle_deg": angle_deg,
            "holes": holes,
            "length_mm": length_mm,
            "link": link,
            "origin_world_mm": origin_world_mm,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.build_hole import BuildHole # noqa: PLC0415
        d = dict(src_dict)
        angle_deg = d.pop("angle_deg")

        holes = []
        _holes = d.pop("holes")
        for holes_item_data in (_holes):
            holes_item = BuildHole.from_dict(holes_item_data)



            holes.append(holes_item)


        length_mm = d.pop("length_mm")

        link = d.pop("link")

        origin_world_mm = cast(list[float], d.pop("origin_world_mm"))


        build_link = cls(
            angle_deg=angle_deg,
            holes=holes,
            length_mm=length_mm,
            link=link,
            origin_world_mm=origin_world_mm,
        )

        return build_link

