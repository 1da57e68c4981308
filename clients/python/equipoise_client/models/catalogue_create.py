from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.catalogue_spring import CatalogueSpring





T = TypeVar("T", bound="CatalogueCreate")



@_attrs_define
class CatalogueCreate:
    """ ``PUT /v1/catalogues/{name}``: the rows as CSV (units in the header) or as JSON.

        Attributes:
            csv (None | str | Unset):
            springs (list[CatalogueSpring] | None | Unset):
     """

    csv: None | str | Unset = UNSET
    springs: list[CatalogueSpring] | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.catalogue_spring import CatalogueSpring # noqa: PLC0415
        csv: None | str | Unset
        if isinstance(self.csv, Unset):
            csv = UNSET
        else:
            csv = self.csv

        springs: list[dict[str, Any]] | None | Unset
        if isinstance(self.springs, Unset):
            springs = UNSET
        elif isinstance(self.springs, list):
            springs = []
            for springs_type_0_item_data in self.springs:
                springs_type_0_item = springs_type_0_item_data.to_dict()
                springs.append(springs_type_0_item)


        else:
            springs = self.springs


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if csv is not UNSET:
            field_dict["csv"] = csv
        if springs is not UNSET:
            field_dict["springs"] = springs

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.catalogue_spring import CatalogueSpring # noqa: PLC0415
        d = dict(src_dict)
        def _parse_csv(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        csv = _parse_csv(d.pop("csv", UNSET))


        def _parse_springs(data: object) -> list[CatalogueSpring] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                springs_type_0 = []
                _springs_type_0 = data
                for springs_type_0_item_data in (_springs_type_0):
                    springs_type_0_item = CatalogueSpring.from_dict(springs_type_0_item_data)



                    springs_type_0.append(springs_type_0_item)

                return springs_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[CatalogueSpring] | None | Unset, data)

        springs = _parse_springs(d.pop("springs", UNSET))


        catalogue_create = cls(
            csv=csv,
            springs=springs,
        )

        return catalogue_create

