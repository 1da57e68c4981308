from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="AttachmentRegion")



@_attrs_define
class AttachmentRegion:
    """ Where springs may attach on one link, a rectangle in the link's frame [m].

    The frame: origin at the link's proximal joint J(u-1,u) (the ground: J12), x along
    q_u, y to its left, as ``point_on_u`` and ``point_on_v`` of the result.

        Attributes:
            across (list[float]): [min, max] across q_u, to its left [m].
            along (list[float]): [min, max] along q_u [m].
            link (int): Link number, 1 = ground.
     """

    across: list[float]
    along: list[float]
    link: int





    def to_dict(self) -> dict[str, Any]:
        across = self.across



        along = self.along



        link = self.link


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "across": across,
            "along": along,
            "link": link,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        across = cast(list[float], d.pop("across"))


        along = cast(list[float], d.pop("along"))


        link = d.pop("link")

        attachment_region = cls(
            across=across,
            along=along,
            link=link,
        )

        return attachment_region

