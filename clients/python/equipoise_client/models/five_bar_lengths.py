from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="FiveBarLengths")



@_attrs_define
class FiveBarLengths:
    """ Lengths of the paper's six-point-mass model (Fig. 7) [m].

        Attributes:
            l1 (float): m1 along link 1 from O [m].
            l2 (float): m2 along link 2 from O [m].
            l3 (float): m3 along link 3 from the end of link 2 [m].
            l4 (float): m4 along link 2' from the elbow, toward link 3 [m].
            l5 (float): m5 along link 2' from the elbow, to the tip [m].
            la (float): Link 1 and link 2' length l_a [m].
            lb (float): Short link 2 length l_b [m].
     """

    l1: float
    l2: float
    l3: float
    l4: float
    l5: float
    la: float
    lb: float





    def to_dict(self) -> dict[str, Any]:
        l1 = self.l1

        l2 = self.l2

        l3 = self.l3

        l4 = self.l4

        l5 = self.l5

        la = self.la

        lb = self.lb


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "l1": l1,
            "l2": l2,
            "l3": l3,
            "l4": l4,
            "l5": l5,
            "la": la,
            "lb": lb,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        l1 = d.pop("l1")

        l2 = d.pop("l2")

        l3 = d.pop("l3")

        l4 = d.pop("l4")

        l5 = d.pop("l5")

        la = d.pop("la")

        lb = d.pop("lb")

        five_bar_lengths = cls(
            l1=l1,
            l2=l2,
            l3=l3,
            l4=l4,
            l5=l5,
            la=la,
            lb=lb,
        )

        return five_bar_lengths

