"""How long work reports progress and hears a cancel, without knowing about QGIS.

The Processing layer passes an adapter around ``QgsProcessingFeedback``; scripts and tests
pass :class:`NullProgress` or their own object with the same two methods.
"""

from typing import Protocol


class Progress(Protocol):
    def is_canceled(self) -> bool:
        """True once the user asked to stop."""

    def report(self, fraction: float, message: str = "") -> None:
        """``fraction`` in [0, 1] of the whole job; ``message`` a short phase label ('' = unchanged)."""


class NullProgress:
    """Never cancelled, reports nowhere."""

    def is_canceled(self) -> bool:
        return False

    def report(self, fraction: float, message: str = "") -> None:
        pass
