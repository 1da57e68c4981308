from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="AxisReceiver")



@_attrs_define
class AxisReceiver:
    """ The link that takes one point mass of an RR substitution, and where it sits there.

        Attributes:
            axis_direction (list[float]): In the receiving link's frame: the axis' direction (z_i for point 1, R_{i+1} for
                point 2), any length > 0; the point sits at axis_point + t * unit direction.
            axis_point (list[float]): In the receiving link's frame [m]: the axis' reference point, i.e. the substituted
                frame's origin O (point 1) or the foot of R_{i+1}: (0, t0, 0) parallel, O intersecting, (t0, 0, 0) skew (point
                2).
            unit (int | None): Unit number (1-based) of the receiving link; null for the ground (no spring).
            link (int | Unset): Link number in that unit. Default: 1.
     """

    axis_direction: list[float]
    axis_point: list[float]
    unit: int | None
    link: int | Unset = 1





    def to_dict(self) -> dict[str, Any]:
        axis_direction = self.axis_direction



        axis_point = self.axis_point



        unit: int | None
        unit = self.unit

        link = self.link


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "axis_direction": axis_direction,
            "axis_point": axis_point,
            "unit": unit,
        })
        if link is not UNSET:
            field_dict["link"] = link

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        axis_direction = cast(list[float], d.pop("axis_direction"))


        axis_point = cast(list[float], d.pop("axis_point"))


        def _parse_unit(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        unit = _parse_unit(d.pop("unit"))


        link = d.pop("link", UNSET)

        axis_receiver = cls(
            axis_direction=axis_direction,
            axis_point=axis_point,
            unit=unit,
            link=link,
        )

        return axis_receiver

