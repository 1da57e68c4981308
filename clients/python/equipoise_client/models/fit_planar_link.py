from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset






T = TypeVar("T", bound="FitPlanarLink")



@_attrs_define
class FitPlanarLink:
    """ Link u of a planar arm (as in ``planar_arm``).

        Attributes:
            com (float): s_u: centre of mass along q_u from J(u-1,u) [m].
            length (float): r_u: joint-to-joint length [m], > 0.
            mass (float): m_u [kg], > 0.
            com_offset (float | Unset): Centre of mass across the link, to the left of q_u [m] (as planar_arm). Default:
                0.0.
     """

    com: float
    length: float
    mass: float
    com_offset: float | Unset = 0.0





    def to_dict(self) -> dict[str, Any]:
        com = self.com

        length = self.length

        mass = self.mass

        com_offset = self.com_offset


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "com": com,
            "length": length,
            "mass": mass,
        })
        if com_offset is not UNSET:
            field_dict["com_offset"] = com_offset

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        com = d.pop("com")

        length = d.pop("length")

        mass = d.pop("mass")

        com_offset = d.pop("com_offset", UNSET)

        fit_planar_link = cls(
            com=com,
            length=length,
            mass=mass,
            com_offset=com_offset,
        )

        return fit_planar_link

