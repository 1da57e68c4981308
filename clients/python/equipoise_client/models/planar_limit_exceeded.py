from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="PlanarLimitExceeded")



@_attrs_define
class PlanarLimitExceeded:
    """ How far the nearest design leaves one limit.

        Attributes:
            bound (float): The limit it passes.
            excess (float): How far beyond, in the value's unit (> 0).
            limit (str): `region`, `rate_min`, `rate_max`, `force_max`, `length_min`.
            spring (list[int]): [u, v] of the spring.
            value (float): The design's value (m, N/m or N).
            link (int | None | Unset): The link whose region is left.
     """

    bound: float
    excess: float
    limit: str
    spring: list[int]
    value: float
    link: int | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        bound = self.bound

        excess = self.excess

        limit = self.limit

        spring = self.spring



        value = self.value

        link: int | None | Unset
        if isinstance(self.link, Unset):
            link = UNSET
        else:
            link = self.link


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "bound": bound,
            "excess": excess,
            "limit": limit,
            "spring": spring,
            "value": value,
        })
        if link is not UNSET:
            field_dict["link"] = link

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        bound = d.pop("bound")

        excess = d.pop("excess")

        limit = d.pop("limit")

        spring = cast(list[int], d.pop("spring"))


        value = d.pop("value")

        def _parse_link(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        link = _parse_link(d.pop("link", UNSET))


        planar_limit_exceeded = cls(
            bound=bound,
            excess=excess,
            limit=limit,
            spring=spring,
            value=value,
            link=link,
        )

        return planar_limit_exceeded

