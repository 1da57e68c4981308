from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="Limits")



@_attrs_define
class Limits:
    """ What this deployment accepts (settings ``EQUIPOISE_MAX_*``); larger requests get 422.

        Attributes:
            max_body_bytes (int): Largest request body [bytes]; larger is a 413.
            max_enumeration (int): Most configurations in one result page.
            max_links (int): Largest chain or arm [links].
            max_points (int): Largest profile [points or angle steps].
            max_samples (int): Most sampled postures per verification or fit.
            max_wait_s (float): Longest `?wait` honoured [s].
            page_size_max (int): Largest page of `GET /v1/designs`.
            time_limit_s (float): A design still running after this is failed [s].
     """

    max_body_bytes: int
    max_enumeration: int
    max_links: int
    max_points: int
    max_samples: int
    max_wait_s: float
    page_size_max: int
    time_limit_s: float





    def to_dict(self) -> dict[str, Any]:
        max_body_bytes = self.max_body_bytes

        max_enumeration = self.max_enumeration

        max_links = self.max_links

        max_points = self.max_points

        max_samples = self.max_samples

        max_wait_s = self.max_wait_s

        page_size_max = self.page_size_max

        time_limit_s = self.time_limit_s


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "max_body_bytes": max_body_bytes,
            "max_enumeration": max_enumeration,
            "max_links": max_links,
            "max_points": max_points,
            "max_samples": max_samples,
            "max_wait_s": max_wait_s,
            "page_size_max": page_size_max,
            "time_limit_s": time_limit_s,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        max_body_bytes = d.pop("max_body_bytes")

        max_enumeration = d.pop("max_enumeration")

        max_links = d.pop("max_links")

        max_points = d.pop("max_points")

        max_samples = d.pop("max_samples")

        max_wait_s = d.pop("max_wait_s")

        page_size_max = d.pop("page_size_max")

        time_limit_s = d.pop("time_limit_s")

        limits = cls(
            max_body_bytes=max_body_bytes,
            max_enumeration=max_enumeration,
            max_links=max_links,
            max_points=max_points,
            max_samples=max_samples,
            max_wait_s=max_wait_s,
            page_size_max=page_size_max,
            time_limit_s=time_limit_s,
        )

        return limits

