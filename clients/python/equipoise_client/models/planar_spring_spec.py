from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="PlanarSpringSpec")



@_attrs_define
class PlanarSpringSpec:
    """ A spring between two links, its rate given (fixed) or chosen; attachments solved or given.

        Attributes:
            between (list[int]): [u, v], 1-based link numbers, u < v.
            a (float | None | Unset): a_j [m]: give all four of a, alpha_deg, b, beta_deg to check.
            alpha_deg (float | None | Unset): alpha_j [deg], CCW from q_u.
            b (float | None | Unset): b_j [m].
            beta_deg (float | None | Unset): beta_j [deg], CCW from q_v.
            rate (float | None | Unset): k_j [N/m], fixed when given; omitted: chosen within `limits` (rate_min..rate_max)
                together with the attachments.
            rate_range (list[float] | None | Unset): [min, max] of this spring's chosen rate [N/m]; default the limits'.
     """

    between: list[int]
    a: float | None | Unset = UNSET
    alpha_deg: float | None | Unset = UNSET
    b: float | None | Unset = UNSET
    beta_deg: float | None | Unset = UNSET
    rate: float | None | Unset = UNSET
    rate_range: list[float] | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        between = self.between



        a: float | None | Unset
        if isinstance(self.a, Unset):
            a = UNSET
        else:
            a = self.a

        alpha_deg: float | None | Unset
        if isinstance(self.alpha_deg, Unset):
            alpha_deg = UNSET
        else:
            alpha_deg = self.alpha_deg

        b: float | None | Unset
        if isinstance(self.b, Unset):
            b = UNSET
        else:
            b = self.b

        beta_deg: float | None | Unset
        if isinstance(self.beta_deg, Unset):
            beta_deg = UNSET
        else:
            beta_deg = self.beta_deg

        rate: float | None | Unset
        if isinstance(self.rate, Unset):
            rate = UNSET
        else:
            rate = self.rate

        rate_range: list[float] | None | Unset
        if isinstance(self.rate_range, Unset):
            rate_range = UNSET
        elif isinstance(self.rate_range, list):
            rate_range = self.rate_range


        else:
            rate_range = self.rate_range


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "between": between,
        })
        if a is not UNSET:
            field_dict["a"] = a
        if alpha_deg is not UNSET:
            field_dict["alpha_deg"] = alpha_deg
        if b is not UNSET:
            field_dict["b"] = b
        if beta_deg is not UNSET:
            field_dict["beta_deg"] = beta_deg
        if rate is not UNSET:
            field_dict["rate"] = rate
        if rate_range is not UNSET:
            field_dict["rate_range"] = rate_range

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        between = cast(list[int], d.pop("between"))


        def _parse_a(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        a = _parse_a(d.pop("a", UNSET))


        def _parse_alpha_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        alpha_deg = _parse_alpha_deg(d.pop("alpha_deg", UNSET))


        def _parse_b(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        b = _parse_b(d.pop("b", UNSET))


        def _parse_beta_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        beta_deg = _parse_beta_deg(d.pop("beta_deg", UNSET))


        def _parse_rate(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        rate = _parse_rate(d.pop("rate", UNSET))


        def _parse_rate_range(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                rate_range_type_0 = cast(list[float], data)

                return rate_range_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        rate_range = _parse_rate_range(d.pop("rate_range", UNSET))


        planar_spring_spec = cls(
            between=between,
            a=a,
            alpha_deg=alpha_deg,
            b=b,
            beta_deg=beta_deg,
            rate=rate,
            rate_range=rate_range,
        )

        return planar_spring_spec

