from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast
from typing import Literal, cast






T = TypeVar("T", bound="TableSpring")



@_attrs_define
class TableSpring:
    """ A spring given by a force-extension table (cubic spline; force must stay positive).

        Attributes:
            extension (list[float]): Extensions [m], >= 0, strictly increasing; the last is the largest allowed.
            force (list[float]): Force at each extension [N], > 0.
            type_ (Literal['table']):
     """

    extension: list[float]
    force: list[float]
    type_: Literal['table']





    def to_dict(self) -> dict[str, Any]:
        extension = self.extension



        force = self.force



        type_ = self.type_


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "extension": extension,
            "force": force,
            "type": type_,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        extension = cast(list[float], d.pop("extension"))


        force = cast(list[float], d.pop("force"))


        type_ = cast(Literal['table'] , d.pop("type"))
        if type_ != 'table':
            raise ValueError(f"type must match const 'table', got '{type_}'")

        table_spring = cls(
            extension=extension,
            force=force,
            type_=type_,
        )

        return table_spring

