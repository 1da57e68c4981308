from enum import StrEnum

class SearchOptionsStart(StrEnum):
    REQUEST = "request"
    ZERO_FREE_LENGTH = "zero_free_length"

    def __str__(self) -> str:
        return str(self.value)
