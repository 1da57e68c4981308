from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.joint_range import JointRange





T = TypeVar("T", bound="Workspace")



@_attrs_define
class Workspace:
    """ The postures the springs must balance: a grid or quasi-random samples of joint ranges.

        Attributes:
            joints (list[JointRange]): One range per joint, in order.
            check_samples (int | Unset): Independent, denser quasi-random postures the fit is checked on. Default: 2000.
            grid (list[int] | None | Unset): Points per joint of a full grid, instead of `samples` (each 1..2000).
            samples (int | Unset): Quasi-random (Halton) postures to fit. Default: 300.
     """

    joints: list[JointRange]
    check_samples: int | Unset = 2000
    grid: list[int] | None | Unset = UNSET
    samples: int | Unset = 300





    def to_dict(self) -> dict[str, Any]:
        from ..models.joint_range import JointRange # noqa: PLC0415
        joints = []
        for joints_item_data in self.joints:
            joints_item = joints_item_data.to_dict()
            joints.append(joints_item)



        check_samples = self.check_samples

        grid: list[int] | None | Unset
        if isinstance(self.grid, Unset):
            grid = UNSET
        elif isinstance(self.grid, list):
            grid = self.grid


        else:
            grid = self.grid

        samples = self.samples


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "joints": joints,
        })
        if check_samples is not UNSET:
            field_dict["check_samples"] = check_samples
        if grid is not UNSET:
            field_dict["grid"] = grid
        if samples is not UNSET:
            field_dict["samples"] = samples

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.joint_range import JointRange # noqa: PLC0415
        d = dict(src_dict)
        joints = []
        _joints = d.pop("joints")
        for joints_item_data in (_joints):
            joints_item = JointRange.from_dict(joints_item_data)



            joints.append(joints_item)


        check_samples = d.pop("check_samples", UNSET)

        def _parse_grid(data: object) -> list[int] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                grid_type_0 = cast(list[int], data)

                return grid_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[int] | None | Unset, data)

        grid = _parse_grid(d.pop("grid", UNSET))


        samples = d.pop("samples", UNSET)

        workspace = cls(
            joints=joints,
            check_samples=check_samples,
            grid=grid,
            samples=samples,
        )

        return workspace

