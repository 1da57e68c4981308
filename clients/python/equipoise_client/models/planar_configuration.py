from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="PlanarConfiguration")



@_attrs_define
class PlanarConfiguration:
    """ One admissible configuration matrix, as its springs.

        Attributes:
            rank (int): 0-based rank, best (lowest R) first.
            robustness (int): R (eq. 33): sum of v - u + 1; lower is more robust.
            springs (list[list[int]]): [[u, v], ...] with lambda_uv = 1.
     """

    rank: int
    robustness: int
    springs: list[list[int]]





    def to_dict(self) -> dict[str, Any]:
        rank = self.rank

        robustness = self.robustness

        springs = []
        for springs_item_data in self.springs:
            springs_item = springs_item_data


            springs.append(springs_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "rank": rank,
            "robustness": robustness,
            "springs": springs,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        rank = d.pop("rank")

        robustness = d.pop("robustness")

        springs = []
        _springs = d.pop("springs")
        for springs_item_data in (_springs):
            springs_item = cast(list[int], springs_item_data)

            springs.append(springs_item)


        planar_configuration = cls(
            rank=rank,
            robustness=robustness,
            springs=springs,
        )

        return planar_configuration

