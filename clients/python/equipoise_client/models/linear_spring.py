from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import Literal, cast






T = TypeVar("T", bound="LinearSpring")



@_attrs_define
class LinearSpring:
    """ A catalogue extension spring: F = rate * x + initial_tension for 0 <= x <= max_extension.

        Attributes:
            max_extension (float): Largest extension x_max [m], > 0.
            rate (float): Spring rate [N/m], > 0.
            type_ (Literal['linear']):
            initial_tension (float | Unset): Initial tension F0 [N], >= 0. Default: 0.0.
     """

    max_extension: float
    rate: float
    type_: Literal['linear']
    initial_tension: float | Unset = 0.0





    def to_dict(self) -> dict[str, Any]:
        max_extension = self.max_extension

        rate = self.rate

        type_ = self.type_

        initial_tension = self.initial_tension


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "max_extension": max_extension,
            "rate": rate,
            "type": type_,
        })
        if initial_tension is not UNSET:
            field_dict["initial_tension"] = initial_tension

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        max_extension = d.pop("max_extension")

        rate = d.pop("rate")

        type_ = cast(Literal['linear'] , d.pop("type"))
        if type_ != 'linear':
            raise ValueError(f"type must match const 'linear', got '{type_}'")

        initial_tension = d.pop("initial_tension", UNSET)

        linear_spring = cls(
            max_extension=max_extension,
            rate=rate,
            type_=type_,
            initial_tension=initial_tension,
        )

        return linear_spring

