from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.search_options_start import SearchOptionsStart
from ..types import UNSET, Unset






T = TypeVar("T", bound="SearchOptions")



@_attrs_define
class SearchOptions:
    """ The outer search over attachment points (scipy Powell) around the linear program.

        Attributes:
            enabled (bool | Unset): Move fixed attachments to lower the residual. Default: True.
            max_evaluations (int | Unset): Largest number of linear programs solved. Default: 400.
            radius (float | Unset): Largest move of each attachment coordinate [m]. Default: 0.05.
            samples (int | Unset): Postures used inside the search. Default: 200.
            start (SearchOptionsStart | Unset): Start from the request's attachments, or first move them (least squares) to
                the exact zero-free-length balance nearest to them. Default: SearchOptionsStart.REQUEST.
     """

    enabled: bool | Unset = True
    max_evaluations: int | Unset = 400
    radius: float | Unset = 0.05
    samples: int | Unset = 200
    start: SearchOptionsStart | Unset = SearchOptionsStart.REQUEST





    def to_dict(self) -> dict[str, Any]:
        enabled = self.enabled

        max_evaluations = self.max_evaluations

        radius = self.radius

        samples = self.samples

        start: str | Unset = UNSET
        if not isinstance(self.start, Unset):
            start = self.start.value



        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if enabled is not UNSET:
            field_dict["enabled"] = enabled
        if max_evaluations is not UNSET:
            field_dict["max_evaluations"] = max_evaluations
        if radius is not UNSET:
            field_dict["radius"] = radius
        if samples is not UNSET:
            field_dict["samples"] = samples
        if start is not UNSET:
            field_dict["start"] = start

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        enabled = d.pop("enabled", UNSET)

        max_evaluations = d.pop("max_evaluations", UNSET)

        radius = d.pop("radius", UNSET)

        samples = d.pop("samples", UNSET)

        _start = d.pop("start", UNSET)
        start: SearchOptionsStart | Unset
        if isinstance(_start,  Unset):
            start = UNSET
        else:
            start = SearchOptionsStart(_start)




        search_options = cls(
            enabled=enabled,
            max_evaluations=max_evaluations,
            radius=radius,
            samples=samples,
            start=start,
        )

        return search_options

