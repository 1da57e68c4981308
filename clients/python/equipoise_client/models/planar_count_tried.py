from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="PlanarCountTried")



@_attrs_define
class PlanarCountTried:
    """ How one spring count fared in the verified search.

        Attributes:
            candidates (int): Configurations with C1 and C2 at this count.
            springs (int): Number of springs.
            verified (int): Of them, how many balance this arm and verify.
     """

    candidates: int
    springs: int
    verified: int





    def to_dict(self) -> dict[str, Any]:
        candidates = self.candidates

        springs = self.springs

        verified = self.verified


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "candidates": candidates,
            "springs": springs,
            "verified": verified,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        candidates = d.pop("candidates")

        springs = d.pop("springs")

        verified = d.pop("verified")

        planar_count_tried = cls(
            candidates=candidates,
            springs=springs,
            verified=verified,
        )

        return planar_count_tried

