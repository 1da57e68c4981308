from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="AnchorLimits")



@_attrs_define
class AnchorLimits:
    """ Where the spring's fixed point may go: a distance band and a band of directions.

        Attributes:
            direction_deg (list[float] | Unset): [from, to] allowed polar angles of the anchor from +x, counter-clockwise
                [deg], in [-360, 360]; from <= to. Only moves the profile (used for clearance from the arm).
            distance (list[float] | Unset): [min, max] anchor distance |OP0| [m], 0 < min <= max.
     """

    direction_deg: list[float] | Unset = UNSET
    distance: list[float] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        direction_deg: list[float] | Unset = UNSET
        if not isinstance(self.direction_deg, Unset):
            direction_deg = self.direction_deg



        distance: list[float] | Unset = UNSET
        if not isinstance(self.distance, Unset):
            distance = self.distance




        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if direction_deg is not UNSET:
            field_dict["direction_deg"] = direction_deg
        if distance is not UNSET:
            field_dict["distance"] = distance

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        direction_deg = cast(list[float], d.pop("direction_deg", UNSET))


        distance = cast(list[float], d.pop("distance", UNSET))


        anchor_limits = cls(
            direction_deg=direction_deg,
            distance=distance,
        )

        return anchor_limits

