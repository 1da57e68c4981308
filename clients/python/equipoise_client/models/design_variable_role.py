from enum import StrEnum

class DesignVariableRole(StrEnum):
    FREE = "free"
    GIVEN = "given"
    MATTERS = "matters"

    def __str__(self) -> str:
        return str(self.value)
