from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="PlanarFailure")



@_attrs_define
class PlanarFailure:
    """ A configuration that does not balance this arm, and why.

        Attributes:
            reason (str):
            springs (list[list[int]]):
     """

    reason: str
    springs: list[list[int]]





    def to_dict(self) -> dict[str, Any]:
        reason = self.reason

        springs = []
        for springs_item_data in self.springs:
            springs_item = springs_item_data


            springs.append(springs_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "reason": reason,
            "springs": springs,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        reason = d.pop("reason")

        springs = []
        _springs = d.pop("springs")
        for springs_item_data in (_springs):
            springs_item = cast(list[int], springs_item_data)

            springs.append(springs_item)


        planar_failure = cls(
            reason=reason,
            springs=springs,
        )

        return planar_failure

