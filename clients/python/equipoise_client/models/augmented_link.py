from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="AugmentedLink")



@_attrs_define
class AugmentedLink:
    """ 
        Attributes:
            added_mass (float): Point mass taken from substituted bodies [kg].
            com (list[float]): Its centre of mass in its frame (eqs. 22-23) [m].
            link (int):
            mass (float): Mass of the link with the point masses it takes [kg].
            unit (int):
     """

    added_mass: float
    com: list[float]
    link: int
    mass: float
    unit: int





    def to_dict(self) -> dict[str, Any]:
        added_mass = self.added_mass

        com = self.com



        link = self.link

        mass = self.mass

        unit = self.unit


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "added_mass": added_mass,
            "com": com,
            "link": link,
            "mass": mass,
            "unit": unit,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        added_mass = d.pop("added_mass")

        com = cast(list[float], d.pop("com"))


        link = d.pop("link")

        mass = d.pop("mass")

        unit = d.pop("unit")

        augmented_link = cls(
            added_mass=added_mass,
            com=com,
            link=link,
            mass=mass,
            unit=unit,
        )

        return augmented_link

