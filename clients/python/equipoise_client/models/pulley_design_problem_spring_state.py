from enum import StrEnum

class PulleyDesignProblemSpringState(StrEnum):
    FREE_LENGTH = "free_length"
    FULL_STROKE = "full_stroke"
    SEARCH = "search"

    def __str__(self) -> str:
        return str(self.value)
