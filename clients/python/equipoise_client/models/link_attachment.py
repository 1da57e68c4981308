from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="LinkAttachment")



@_attrs_define
class LinkAttachment:
    """ A spring of the 1-DOF link: from a base point to a point of the link.

        Attributes:
            base (list[float]): Fixed end, in the base frame [m].
            point (list[float]): Moving end, in the link frame [m].
     """

    base: list[float]
    point: list[float]





    def to_dict(self) -> dict[str, Any]:
        base = self.base



        point = self.point




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "base": base,
            "point": point,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        base = cast(list[float], d.pop("base"))


        point = cast(list[float], d.pop("point"))


        link_attachment = cls(
            base=base,
            point=point,
        )

        return link_attachment

