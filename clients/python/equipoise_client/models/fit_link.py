from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import Literal, cast






T = TypeVar("T", bound="FitLink")



@_attrs_define
class FitLink:
    """ The 1-DOF link: pivot at the origin, theta from upright, positive clockwise.

        Attributes:
            com (float): Centre of mass along the link from the pivot [m], >= 0: at l (sin, cos) theta.
            kind (Literal['link']):
            length (float): Link length [m], > 0 (attachments lie within it).
            mass (float): Link mass [kg], > 0.
     """

    com: float
    kind: Literal['link']
    length: float
    mass: float





    def to_dict(self) -> dict[str, Any]:
        com = self.com

        kind = self.kind

        length = self.length

        mass = self.mass


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "com": com,
            "kind": kind,
            "length": length,
            "mass": mass,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        com = d.pop("com")

        kind = cast(Literal['link'] , d.pop("kind"))
        if kind != 'link':
            raise ValueError(f"kind must match const 'link', got '{kind}'")

        length = d.pop("length")

        mass = d.pop("mass")

        fit_link = cls(
            com=com,
            kind=kind,
            length=length,
            mass=mass,
        )

        return fit_link

