from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.planar_arm_result import PlanarArmResult
  from ..models.planar_count_tried import PlanarCountTried
  from ..models.planar_failure import PlanarFailure





T = TypeVar("T", bound="PlanarSearch")



@_attrs_define
class PlanarSearch:
    """ The verified search: which arrangements actually balance this arm.

        Attributes:
            minimum_springs_found (int | None): Fewest springs of a verified design; null when none was found.
            paper_admissible (int): Matrices with N* springs satisfying C1-C5.
            paper_minimum (int): N* (eq. 19).
            counts (list[PlanarCountTried] | Unset):
            designs (list[PlanarArmResult] | Unset): Verified designs with the fewest springs found, then the verified
                paper-admissible ones, each ranked by R and pretensile energy.
            paper_admissible_failing (list[PlanarFailure] | Unset):
     """

    minimum_springs_found: int | None
    paper_admissible: int
    paper_minimum: int
    counts: list[PlanarCountTried] | Unset = UNSET
    designs: list[PlanarArmResult] | Unset = UNSET
    paper_admissible_failing: list[PlanarFailure] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.planar_arm_result import PlanarArmResult # noqa: PLC0415
        from ..models.planar_count_tried import PlanarCountTried # noqa: PLC0415
        from ..models.planar_failure import PlanarFailure # noqa: PLC0415
        minimum_springs_found: int | None
        minimum_springs_found = self.minimum_springs_found

        paper_admissible = self.paper_admissible

        paper_minimum = self.paper_minimum

        counts: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.counts, Unset):
            counts = []
            for counts_item_data in self.counts:
                counts_item = counts_item_data.to_dict()
                counts.append(counts_item)



        designs: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.designs, Unset):
            designs = []
            for designs_item_data in self.designs:
                designs_item = designs_item_data.to_dict()
                designs.append(designs_item)



        paper_admissible_failing: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.paper_admissible_failing, Unset):
            paper_admissible_failing = []
            for paper_admissible_failing_item_data in self.paper_admissible_failing:
                paper_admissible_failing_item = paper_admissible_failing_item_data.to_dict()
                paper_admissible_failing.append(paper_admissible_failing_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "minimum_springs_found": minimum_springs_found,
            "paper_admissible": paper_admissible,
            "paper_minimum": paper_minimum,
        })
        if counts is not UNSET:
            field_dict["counts"] = counts
        if designs is not UNSET:
            field_dict["designs"] = designs
        if paper_admissible_failing is not UNSET:
            field_dict["paper_admissible_failing"] = paper_admissible_failing

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.planar_arm_result import PlanarArmResult # noqa: PLC0415
        from ..models.planar_count_tried import PlanarCountTried # noqa: PLC0415
        from ..models.planar_failure import PlanarFailure # noqa: PLC0415
        d = dict(src_dict)
        def _parse_minimum_springs_found(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        minimum_springs_found = _parse_minimum_springs_found(d.pop("minimum_springs_found"))


        paper_admissible = d.pop("paper_admissible")

        paper_minimum = d.pop("paper_minimum")

        _counts = d.pop("counts", UNSET)
        counts: list[PlanarCountTried] | Unset = UNSET
        if _counts is not UNSET:
            counts = []
            for counts_item_data in _counts:
                counts_item = PlanarCountTried.from_dict(counts_item_data)



                counts.append(counts_item)


        _designs = d.pop("designs", UNSET)
        designs: list[PlanarArmResult] | Unset = UNSET
        if _designs is not UNSET:
            designs = []
            for designs_item_data in _designs:
                designs_item = PlanarArmResult.from_dict(designs_item_data)



                designs.append(designs_item)


        _paper_admissible_failing = d.pop("paper_admissible_failing", UNSET)
        paper_admissible_failing: list[PlanarFailure] | Unset = UNSET
        if _paper_admissible_failing is not UNSET:
            paper_admissible_failing = []
            for paper_admissible_failing_item_data in _paper_admissible_failing:
                paper_admissible_failing_item = PlanarFailure.from_dict(paper_admissible_failing_item_data)



                paper_admissible_failing.append(paper_admissible_failing_item)


        planar_search = cls(
            minimum_springs_found=minimum_springs_found,
            paper_admissible=paper_admissible,
            paper_minimum=paper_minimum,
            counts=counts,
            designs=designs,
            paper_admissible_failing=paper_admissible_failing,
        )

        return planar_search

