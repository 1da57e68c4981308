from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.spherical_build_spring import SphericalBuildSpring





T = TypeVar("T", bound="SphericalBuildSheet")



@_attrs_define
class SphericalBuildSheet:
    """ The spherical chain's springs for the builder (no DXF: the links are not plates).

        Attributes:
            posture_deg (list[float]): Joint angles theta_i of the posture [deg].
            source (str): Where the posture came from.
            springs (list[SphericalBuildSpring]):
     """

    posture_deg: list[float]
    source: str
    springs: list[SphericalBuildSpring]





    def to_dict(self) -> dict[str, Any]:
        from ..models.spherical_build_spring import SphericalBuildSpring # noqa: PLC0415
        posture_deg = self.posture_deg



        source = self.source

        springs = []
        for springs_item_data in self.springs:
            springs_item = springs_item_data.to_dict()
            springs.append(springs_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "posture_deg": posture_deg,
            "source": source,
            "springs": springs,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.spherical_build_spring import SphericalBuildSpring # noqa: PLC0415
        d = dict(src_dict)
        posture_deg = cast(list[float], d.pop("posture_deg"))


        source = d.pop("source")

        springs = []
        _springs = d.pop("springs")
        for springs_item_data in (_springs):
            springs_item = SphericalBuildSpring.from_dict(springs_item_data)



            springs.append(springs_item)


        spherical_build_sheet = cls(
            posture_deg=posture_deg,
            source=source,
            springs=springs,
        )

        return spherical_build_sheet

