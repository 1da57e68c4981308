from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Timings")



@_attrs_define
class Timings:
    """ 
        Attributes:
            queued_s (float | None | Unset): From creation to start [s].
            run_s (float | None | Unset): From start to finish [s].
     """

    queued_s: float | None | Unset = UNSET
    run_s: float | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        queued_s: float | None | Unset
        if isinstance(self.queued_s, Unset):
            queued_s = UNSET
        else:
            queued_s = self.queued_s

        run_s: float | None | Unset
        if isinstance(self.run_s, Unset):
            run_s = UNSET
        else:
            run_s = self.run_s


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if queued_s is not UNSET:
            field_dict["queued_s"] = queued_s
        if run_s is not UNSET:
            field_dict["run_s"] = run_s

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_queued_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        queued_s = _parse_queued_s(d.pop("queued_s", UNSET))


        def _parse_run_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        run_s = _parse_run_s(d.pop("run_s", UNSET))


        timings = cls(
            queued_s=queued_s,
            run_s=run_s,
        )

        return timings

