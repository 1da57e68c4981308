from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast
import datetime

if TYPE_CHECKING:
  from ..models.catalogue_spring import CatalogueSpring





T = TypeVar("T", bound="CataloguePublic")



@_attrs_define
class CataloguePublic:
    """ 
        Attributes:
            count (int): Springs in the catalogue.
            created_at (datetime.datetime):
            name (str):
            self_url (str): Where to read it.
            springs (list[CatalogueSpring]):
            updated_at (datetime.datetime):
     """

    count: int
    created_at: datetime.datetime
    name: str
    self_url: str
    springs: list[CatalogueSpring]
    updated_at: datetime.datetime





    def to_dict(self) -> dict[str, Any]:
        from ..models.catalogue_spring import CatalogueSpring # noqa: PLC0415
        count = self.count

        created_at = self.created_at.isoformat()

        name = self.name

        self_url = self.self_url

        springs = []
        for springs_item_data in self.springs:
            springs_item = springs_item_data.to_dict()
            springs.append(springs_item)



        updated_at = self.updated_at.isoformat()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "count": count,
            "created_at": created_at,
            "name": name,
            "self_url": self_url,
            "springs": springs,
            "updated_at": updated_at,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.catalogue_spring import CatalogueSpring # noqa: PLC0415
        d = dict(src_dict)
        count = d.pop("count")

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))




        name = d.pop("name")

        self_url = d.pop("self_url")

        springs = []
        _springs = d.pop("springs")
        for springs_item_data in (_springs):
            springs_item = CatalogueSpring.from_dict(springs_item_data)



            springs.append(springs_item)


        updated_at = datetime.datetime.fromisoformat(d.pop("updated_at"))




        catalogue_public = cls(
            count=count,
            created_at=created_at,
            name=name,
            self_url=self_url,
            springs=springs,
            updated_at=updated_at,
        )

        return catalogue_public

