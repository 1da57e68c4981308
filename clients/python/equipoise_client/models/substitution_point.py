from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.point_receiver import PointReceiver





T = TypeVar("T", bound="SubstitutionPoint")



@_attrs_define
class SubstitutionPoint:
    """ One point of a body (e.g. the centre of an S joint) and who takes its mass.

        Attributes:
            position (list[float]): The point in the body's frame [m].
            to (PointReceiver): The link that takes one point mass of a body, and where the point sits there.
     """

    position: list[float]
    to: PointReceiver





    def to_dict(self) -> dict[str, Any]:
        from ..models.point_receiver import PointReceiver # noqa: PLC0415
        position = self.position



        to = self.to.to_dict()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "position": position,
            "to": to,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.point_receiver import PointReceiver # noqa: PLC0415
        d = dict(src_dict)
        position = cast(list[float], d.pop("position"))


        to = PointReceiver.from_dict(d.pop("to"))




        substitution_point = cls(
            position=position,
            to=to,
        )

        return substitution_point

