from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="SphericalPointMass")



@_attrs_define
class SphericalPointMass:
    """ 
        Attributes:
            mass (float): [kg].
            position (list[float]): [x, y, z] in the link (body) frame [m].
     """

    mass: float
    position: list[float]





    def to_dict(self) -> dict[str, Any]:
        mass = self.mass

        position = self.position




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "mass": mass,
            "position": position,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        mass = d.pop("mass")

        position = cast(list[float], d.pop("position"))


        spherical_point_mass = cls(
            mass=mass,
            position=position,
        )

        return spherical_point_mass

