from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.catalogue_option import CatalogueOption





T = TypeVar("T", bound="CataloguePick")



@_attrs_define
class CataloguePick:
    """ The part chosen for one spring, and the nearest parts that were not.

        Attributes:
            chosen (CatalogueOption | None): Null when no part fits.
            rejected (list[CatalogueOption]): The nearest rejected options (least worst residual first) and why.
            spring (int): Index of the spring in the request (0-based).
     """

    chosen: CatalogueOption | None
    rejected: list[CatalogueOption]
    spring: int





    def to_dict(self) -> dict[str, Any]:
        from ..models.catalogue_option import CatalogueOption # noqa: PLC0415
        chosen: dict[str, Any] | None
        if isinstance(self.chosen, CatalogueOption):
            chosen = self.chosen.to_dict()
        else:
            chosen = self.chosen

        rejected = []
        for rejected_item_data in self.rejected:
            rejected_item = rejected_item_data.to_dict()
            rejected.append(rejected_item)



        spring = self.spring


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "chosen": chosen,
            "rejected": rejected,
            "spring": spring,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.catalogue_option import CatalogueOption # noqa: PLC0415
        d = dict(src_dict)
        def _parse_chosen(data: object) -> CatalogueOption | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                chosen_type_0 = CatalogueOption.from_dict(data)



                return chosen_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CatalogueOption | None, data)

        chosen = _parse_chosen(d.pop("chosen"))


        rejected = []
        _rejected = d.pop("rejected")
        for rejected_item_data in (_rejected):
            rejected_item = CatalogueOption.from_dict(rejected_item_data)



            rejected.append(rejected_item)


        spring = d.pop("spring")

        catalogue_pick = cls(
            chosen=chosen,
            rejected=rejected,
            spring=spring,
        )

        return catalogue_pick

