from enum import StrEnum

class BuildHoleEnd(StrEnum):
    U = "u"
    V = "v"

    def __str__(self) -> str:
        return str(self.value)
