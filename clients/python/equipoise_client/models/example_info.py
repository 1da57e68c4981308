from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="ExampleInfo")



@_attrs_define
class ExampleInfo:
    """ 
        Attributes:
            name (str):
            title (str):
            type_ (str):
     """

    name: str
    title: str
    type_: str





    def to_dict(self) -> dict[str, Any]:
        name = self.name

        title = self.title

        type_ = self.type_


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "name": name,
            "title": title,
            "type": type_,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        name = d.pop("name")

        title = d.pop("title")

        type_ = d.pop("type")

        example_info = cls(
            name=name,
            title=title,
            type_=type_,
        )

        return example_info

