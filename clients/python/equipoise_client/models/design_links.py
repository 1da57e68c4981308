from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.design_links_files import DesignLinksFiles





T = TypeVar("T", bound="DesignLinks")



@_attrs_define
class DesignLinks:
    """ 
        Attributes:
            files (DesignLinksFiles): File name -> URL, once the design succeeded.
            self_ (str):
     """

    files: DesignLinksFiles
    self_: str





    def to_dict(self) -> dict[str, Any]:
        from ..models.design_links_files import DesignLinksFiles # noqa: PLC0415
        files = self.files.to_dict()

        self_ = self.self_


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "files": files,
            "self": self_,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design_links_files import DesignLinksFiles # noqa: PLC0415
        d = dict(src_dict)
        files = DesignLinksFiles.from_dict(d.pop("files"))




        self_ = d.pop("self")

        design_links = cls(
            files=files,
            self_=self_,
        )

        return design_links

