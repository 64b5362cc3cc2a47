"""Units at the user's edge, converted in one place: the core works in seconds, users read minutes."""
from __future__ import annotations

SECONDS_PER_MINUTE = 60.0


def minutes(seconds: float) -> float:
    """Seconds → minutes (what every output and message shows)."""
    return seconds / SECONDS_PER_MINUTE


def seconds(minutes_: float) -> float:
    """Minutes (what every parameter takes) → seconds."""
    return float(minutes_) * SECONDS_PER_MINUTE


def relative_gap(value: float | None, lower_bound: float | None) -> float | None:
    """(value − lower bound) / value: how far a plan may be from the optimum; 0 for a zero value.

    None when there is no plan or no bound. The one definition of the gap that every solver,
    plan and report uses.
    """
    if value is None or lower_bound is None:
        return None
    return (value - lower_bound) / value if value > 0 else 0.0
