from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.limits import Limits
  from ..models.solver_info import SolverInfo





T = TypeVar("T", bound="SolversPage")



@_attrs_define
class SolversPage:
    """ 
        Attributes:
            data (list[SolverInfo]):
            limits (Limits): What this deployment accepts (settings ``EQUIPOISE_MAX_*``); larger requests get 422.
     """

    data: list[SolverInfo]
    limits: Limits





    def to_dict(self) -> dict[str, Any]:
        from ..models.limits import Limits # noqa: PLC0415
        from ..models.solver_info import SolverInfo # noqa: PLC0415
        data = []
        for data_item_data in self.data:
            data_item = data_item_data.to_dict()
            data.append(data_item)



        limits = self.limits.to_dict()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "data": data,
            "limits": limits,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.limits import Limits # noqa: PLC0415
        from ..models.solver_info import SolverInfo # noqa: PLC0415
        d = dict(src_dict)
        data = []
        _data = d.pop("data")
        for data_item_data in (_data):
            data_item = SolverInfo.from_dict(data_item_data)



            data.append(data_item)


        limits = Limits.from_dict(d.pop("limits"))




        solvers_page = cls(
            data=data,
            limits=limits,
        )

        return solvers_page

