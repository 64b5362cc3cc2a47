"""Errors the core raises for the user to read.

Every message names what the user set (the parameter) and what would fix it, so the
Processing layer can show it as it is, without a traceback.
"""
from __future__ import annotations


class PlanningError(ValueError):
    """Bad input or an impossible mission, explained in words.

    ``parameter`` is the Processing parameter name (``ALTITUDE``, ``MAX_FLIGHT_TIME`` …) the
    message is about, or ``None`` when no single parameter is to blame.
    """

    def __init__(self, message: str, parameter: str | None = None):
        super().__init__(message)
        self.parameter = parameter


class InfeasibleMission(PlanningError):
    """The mission cannot be flown with the given fleet; the message names the limit."""


class SolveCancelled(Exception):
    """The user cancelled while the solver was running."""
