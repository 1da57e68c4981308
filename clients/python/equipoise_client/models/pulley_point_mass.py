from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="PulleyPointMass")



@_attrs_define
class PulleyPointMass:
    """ A point mass at sum_j c_j e_j; e_j = (sin theta_j, cos theta_j) the joint unit vectors.

        Attributes:
            combination (list[float]): c_j [m], one per joint.
            mass (float): Mass [kg], > 0.
     """

    combination: list[float]
    mass: float





    def to_dict(self) -> dict[str, Any]:
        combination = self.combination



        mass = self.mass


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "combination": combination,
            "mass": mass,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        combination = cast(list[float], d.pop("combination"))


        mass = d.pop("mass")

        pulley_point_mass = cls(
            combination=combination,
            mass=mass,
        )

        return pulley_point_mass

