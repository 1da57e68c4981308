from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast
from typing import Literal, cast

if TYPE_CHECKING:
  from ..models.fit_spherical_link import FitSphericalLink





T = TypeVar("T", bound="FitSphericalChain")



@_attrs_define
class FitSphericalChain:
    """ A chain whose revolute axes meet at O (base z up).

        Attributes:
            kind (Literal['spherical_chain']):
            links (list[FitSphericalLink]): Links 1..n (1 to 8).
     """

    kind: Literal['spherical_chain']
    links: list[FitSphericalLink]





    def to_dict(self) -> dict[str, Any]:
        from ..models.fit_spherical_link import FitSphericalLink # noqa: PLC0415
        kind = self.kind

        links = []
        for links_item_data in self.links:
            links_item = links_item_data.to_dict()
            links.append(links_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "kind": kind,
            "links": links,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.fit_spherical_link import FitSphericalLink # noqa: PLC0415
        d = dict(src_dict)
        kind = cast(Literal['spherical_chain'] , d.pop("kind"))
        if kind != 'spherical_chain':
            raise ValueError(f"kind must match const 'spherical_chain', got '{kind}'")

        links = []
        _links = d.pop("links")
        for links_item_data in (_links):
            links_item = FitSphericalLink.from_dict(links_item_data)



            links.append(links_item)


        fit_spherical_chain = cls(
            kind=kind,
            links=links,
        )

        return fit_spherical_chain

