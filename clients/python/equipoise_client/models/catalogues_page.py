from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.catalogue_summary import CatalogueSummary





T = TypeVar("T", bound="CataloguesPage")



@_attrs_define
class CataloguesPage:
    """ 
        Attributes:
            count (int):
            data (list[CatalogueSummary]):
     """

    count: int
    data: list[CatalogueSummary]





    def to_dict(self) -> dict[str, Any]:
        from ..models.catalogue_summary import CatalogueSummary # noqa: PLC0415
        count = self.count

        data = []
        for data_item_data in self.data:
            data_item = data_item_data.to_dict()
            data.append(data_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "count": count,
            "data": data,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.catalogue_summary import CatalogueSummary # noqa: PLC0415
        d = dict(src_dict)
        count = d.pop("count")

        data = []
        _data = d.pop("data")
        for data_item_data in (_data):
            data_item = CatalogueSummary.from_dict(data_item_data)



            data.append(data_item)


        catalogues_page = cls(
            count=count,
            data=data,
        )

        return catalogues_page

