from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Column")



@_attrs_define
class Column:
    """ One column of a table.

        Attributes:
            path (list[str]): Where in a row.
            from_one (bool | Unset): A 0-based index, shown from 1. Default: False.
     """

    path: list[str]
    from_one: bool | Unset = False





    def to_dict(self) -> dict[str, Any]:
        path = self.path



        from_one = self.from_one


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "path": path,
        })
        if from_one is not UNSET:
            field_dict["from_one"] = from_one

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        path = cast(list[str], d.pop("path"))


        from_one = d.pop("from_one", UNSET)

        column = cls(
            path=path,
            from_one=from_one,
        )

        return column

