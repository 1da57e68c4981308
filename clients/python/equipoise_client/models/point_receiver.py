from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="PointReceiver")



@_attrs_define
class PointReceiver:
    """ The link that takes one point mass of a body, and where the point sits there.

        Attributes:
            position (list[float]): The point in the receiving link's frame [m].
            unit (int | None): Unit number (1-based); null for the ground.
            link (int | Unset): Link number in that unit. Default: 1.
     """

    position: list[float]
    unit: int | None
    link: int | Unset = 1





    def to_dict(self) -> dict[str, Any]:
        position = self.position



        unit: int | None
        unit = self.unit

        link = self.link


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "position": position,
            "unit": unit,
        })
        if link is not UNSET:
            field_dict["link"] = link

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        position = cast(list[float], d.pop("position"))


        def _parse_unit(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        unit = _parse_unit(d.pop("unit"))


        link = d.pop("link", UNSET)

        point_receiver = cls(
            position=position,
            unit=unit,
            link=link,
        )

        return point_receiver

