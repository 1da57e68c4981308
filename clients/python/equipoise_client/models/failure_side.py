from enum import StrEnum

class FailureSide(StrEnum):
    END = "end"
    START = "start"

    def __str__(self) -> str:
        return str(self.value)
