from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="PlanarAttachment")



@_attrs_define
class PlanarAttachment:
    """ A spring between links u < v of the planar arm, in the contract's (a, alpha, b, beta).

        Attributes:
            a (float): |a|: from J(u,u+1) (ground: J12) on link u [m].
            b (float): |b|: from J(v-1,v) on link v [m].
            between (list[int]): [u, v], 1 <= u < v <= n; 1 is the ground.
            alpha_deg (float | Unset): alpha: a = a R(alpha) q_u [deg]. Default: 0.0.
            beta_deg (float | Unset): beta: b = b R(beta) q_v [deg]. Default: 0.0.
     """

    a: float
    b: float
    between: list[int]
    alpha_deg: float | Unset = 0.0
    beta_deg: float | Unset = 0.0





    def to_dict(self) -> dict[str, Any]:
        a = self.a

        b = self.b

        between = self.between



        alpha_deg = self.alpha_deg

        beta_deg = self.beta_deg


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "a": a,
            "b": b,
            "between": between,
        })
        if alpha_deg is not UNSET:
            field_dict["alpha_deg"] = alpha_deg
        if beta_deg is not UNSET:
            field_dict["beta_deg"] = beta_deg

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        a = d.pop("a")

        b = d.pop("b")

        between = cast(list[int], d.pop("between"))


        alpha_deg = d.pop("alpha_deg", UNSET)

        beta_deg = d.pop("beta_deg", UNSET)

        planar_attachment = cls(
            a=a,
            b=b,
            between=between,
            alpha_deg=alpha_deg,
            beta_deg=beta_deg,
        )

        return planar_attachment

