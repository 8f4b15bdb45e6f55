"""The one exception type of the plans package."""
from __future__ import annotations


class PlanError(ValueError):
    """A trajectory plan, plan library or plan file is not valid.

    ``node`` (index) and ``field`` name the offending value when there is one, and ``path``
    the file; ``detail`` is the fault alone (without the node prefix); the message always says
    what is wrong in words a person can act on.
    """

    def __init__(self, message: str, *, node: int | None = None, field: str | None = None,
                 path: str | None = None, detail: str | None = None) -> None:
        super().__init__(message)
        self.detail = detail if detail is not None else message
        self.node = node
        self.field = field
        self.path = path
