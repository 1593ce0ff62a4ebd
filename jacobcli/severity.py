"""How bad a finding is: the one severity type of structure problems, findings and ``--fail-on``."""

from __future__ import annotations

from enum import Enum


class Severity(str, Enum):
    """How bad a finding is; ``--fail-on`` picks the threshold."""

    INFO = "info"
    WARNING = "warning"
    ERROR = "error"

    @property
    def rank(self) -> int:
        """0 for info, 1 for warning, 2 for error."""
        return {"info": 0, "warning": 1, "error": 2}[self.value]
