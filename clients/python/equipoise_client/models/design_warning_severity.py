from enum import StrEnum

class DesignWarningSeverity(StrEnum):
    ADVICE = "advice"
    BLOCKING = "blocking"

    def __str__(self) -> str:
        return str(self.value)
