from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="SphericalAttachment")



@_attrs_define
class SphericalAttachment:
    """ A spring from a base point to a point of link ``link`` of the spherical chain.

        Attributes:
            attachment (list[float]): Moving end, in frame `link` [m].
            base_point (list[float]): Fixed end, in the base frame [m].
            link (int): The link (1-based) it pulls on.
     """

    attachment: list[float]
    base_point: list[float]
    link: int





    def to_dict(self) -> dict[str, Any]:
        attachment = self.attachment



        base_point = self.base_point



        link = self.link


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "attachment": attachment,
            "base_point": base_point,
            "link": link,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        attachment = cast(list[float], d.pop("attachment"))


        base_point = cast(list[float], d.pop("base_point"))


        link = d.pop("link")

        spherical_attachment = cls(
            attachment=attachment,
            base_point=base_point,
            link=link,
        )

        return spherical_attachment

