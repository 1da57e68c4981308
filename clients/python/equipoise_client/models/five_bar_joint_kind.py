from enum import StrEnum

class FiveBarJointKind(StrEnum):
    INVERTED = "inverted"
    ORDINARY = "ordinary"

    def __str__(self) -> str:
        return str(self.value)
