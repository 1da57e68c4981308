from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.display import Display
  from ..models.solver_info_problem_schema import SolverInfoProblemSchema
  from ..models.solver_info_result_schema import SolverInfoResultSchema





T = TypeVar("T", bound="SolverInfo")



@_attrs_define
class SolverInfo:
    """ 
        Attributes:
            display (Display): The key numbers and tables of a problem type's results.

                After ``tables``, every other top-level list of objects in the result is shown as a
                table of its own (``warnings`` aside: they have their box).
            files (list[str]): Files a succeeded design of this type may offer.
            problem_schema (SolverInfoProblemSchema):
            result_schema (SolverInfoResultSchema):
            summary (str):
            type_ (str):
            version (str):
     """

    display: Display
    files: list[str]
    problem_schema: SolverInfoProblemSchema
    result_schema: SolverInfoResultSchema
    summary: str
    type_: str
    version: str





    def to_dict(self) -> dict[str, Any]:
        from ..models.display import Display # noqa: PLC0415
        from ..models.solver_info_problem_schema import SolverInfoProblemSchema # noqa: PLC0415
        from ..models.solver_info_result_schema import SolverInfoResultSchema # noqa: PLC0415
        display = self.display.to_dict()

        files = self.files



        problem_schema = self.problem_schema.to_dict()

        result_schema = self.result_schema.to_dict()

        summary = self.summary

        type_ = self.type_

        version = self.version


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "display": display,
            "files": files,
            "problem_schema": problem_schema,
            "result_schema": result_schema,
            "summary": summary,
            "type": type_,
            "version": version,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.display import Display # noqa: PLC0415
        from ..models.solver_info_problem_schema import SolverInfoProblemSchema # noqa: PLC0415
        from ..models.solver_info_result_schema import SolverInfoResultSchema # noqa: PLC0415
        d = dict(src_dict)
        display = Display.from_dict(d.pop("display"))




        files = cast(list[str], d.pop("files"))


        problem_schema = SolverInfoProblemSchema.from_dict(d.pop("problem_schema"))




        result_schema = SolverInfoResultSchema.from_dict(d.pop("result_schema"))




        summary = d.pop("summary")

        type_ = d.pop("type")

        version = d.pop("version")

        solver_info = cls(
            display=display,
            files=files,
            problem_schema=problem_schema,
            result_schema=result_schema,
            summary=summary,
            type_=type_,
            version=version,
        )

        return solver_info

