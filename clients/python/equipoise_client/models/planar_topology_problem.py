from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import Literal, cast






T = TypeVar("T", bound="PlanarTopologyProblem")



@_attrs_define
class PlanarTopologyProblem:
    """ Every configuration matrix with N* springs satisfying C1-C5 (Lin 2012, Sec. IV).

        Attributes:
            links (int): n, the number of links, ground included.
            type_ (Literal['planar_topology']):
            limit (int | Unset): Most configurations returned (a page). Default: 1000.
            offset (int | Unset): Rank of the first configuration returned. Default: 0.
     """

    links: int
    type_: Literal['planar_topology']
    limit: int | Unset = 1000
    offset: int | Unset = 0





    def to_dict(self) -> dict[str, Any]:
        links = self.links

        type_ = self.type_

        limit = self.limit

        offset = self.offset


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "links": links,
            "type": type_,
        })
        if limit is not UNSET:
            field_dict["limit"] = limit
        if offset is not UNSET:
            field_dict["offset"] = offset

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        links = d.pop("links")

        type_ = cast(Literal['planar_topology'] , d.pop("type"))
        if type_ != 'planar_topology':
            raise ValueError(f"type must match const 'planar_topology', got '{type_}'")

        limit = d.pop("limit", UNSET)

        offset = d.pop("offset", UNSET)

        planar_topology_problem = cls(
            links=links,
            type_=type_,
            limit=limit,
            offset=offset,
        )

        return planar_topology_problem

