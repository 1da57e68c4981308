from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="TradeoffRow")



@_attrs_define
class TradeoffRow:
    """ The widest range reachable with the pulley no larger than ``max_radius``.

        Attributes:
            max_radius (float): Cap on the largest pitch radius [m].
            range_deg (list[float] | None): Widest range found under the cap [deg].
            width_deg (float): Its width [deg]; 0 when none.
            anchor_distance (float | None | Unset): [m]
            largest_radius (float | None | Unset): Largest radius used [m].
     """

    max_radius: float
    range_deg: list[float] | None
    width_deg: float
    anchor_distance: float | None | Unset = UNSET
    largest_radius: float | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        max_radius = self.max_radius

        range_deg: list[float] | None
        if isinstance(self.range_deg, list):
            range_deg = self.range_deg


        else:
            range_deg = self.range_deg

        width_deg = self.width_deg

        anchor_distance: float | None | Unset
        if isinstance(self.anchor_distance, Unset):
            anchor_distance = UNSET
        else:
            anchor_distance = self.anchor_distance

        largest_radius: float | None | Unset
        if isinstance(self.largest_radius, Unset):
            largest_radius = UNSET
        else:
            largest_radius = self.largest_radius


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "max_radius": max_radius,
            "range_deg": range_deg,
            "width_deg": width_deg,
        })
        if anchor_distance is not UNSET:
            field_dict["anchor_distance"] = anchor_distance
        if largest_radius is not UNSET:
            field_dict["largest_radius"] = largest_radius

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        max_radius = d.pop("max_radius")

        def _parse_range_deg(data: object) -> list[float] | None:
            if data is None:
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                range_deg_type_0 = cast(list[float], data)

                return range_deg_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None, data)

        range_deg = _parse_range_deg(d.pop("range_deg"))


        width_deg = d.pop("width_deg")

        def _parse_anchor_distance(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        anchor_distance = _parse_anchor_distance(d.pop("anchor_distance", UNSET))


        def _parse_largest_radius(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        largest_radius = _parse_largest_radius(d.pop("largest_radius", UNSET))


        tradeoff_row = cls(
            max_radius=max_radius,
            range_deg=range_deg,
            width_deg=width_deg,
            anchor_distance=anchor_distance,
            largest_radius=largest_radius,
        )

        return tradeoff_row

