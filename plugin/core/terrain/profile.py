"""The heights flown over one row (eqs. 40, 42) and what climbing them costs a multirotor (eq. 43).

Heights are metres above the base; a row's :attr:`..geometry.rows.Row.profile` gives the ground it is flown
``ALTITUDE`` above, relative to the base's ground (empty: the base's level, the flat-ground plan).
"""
from __future__ import annotations

import numpy as np


def climb_envelope(distances: np.ndarray, heights: np.ndarray, slope: float) -> np.ndarray:
    """The lowest heights at or above ``heights`` whose slope between two samples is at most ``slope``
    (eq. 42: z(s) = max_t (z_0(t) − m·|s − t|), two passes along the row)."""
    out = np.array(heights, dtype=float)
    steps = np.diff(distances) * slope
    for index in range(1, len(out)):
        out[index] = max(out[index], out[index - 1] - steps[index - 1])
    for index in range(len(out) - 2, -1, -1):
        out[index] = max(out[index], out[index + 1] - steps[index])
    return out


def row_heights(row, altitude_m: float, slope: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(s, z): metres along ``row`` from its start and the height above the base flown there, z = H + g(s)
    (eq. 40), raised to the climb envelope of ``slope`` when given (a fixed wing, eq. 42)."""
    if not row.profile:
        return np.array([0.0, row.length]), np.full(2, float(altitude_m))
    distances, ground = (np.asarray(column, dtype=float) for column in zip(*row.profile))
    heights = altitude_m + ground
    if slope is not None:
        heights = climb_envelope(distances, heights, slope)
    return distances, heights


def climb_delays(distances: np.ndarray, heights: np.ndarray, speed_ms: float, climb_ms: float | None,
                 descent_ms: float | None) -> np.ndarray:
    """Seconds each piece of the profile, flown from its first sample to its last, takes beyond Δs / v
    because the height changes faster than the climb or descent rate allows (eq. 43): max(0, |Δz| / w −
    Δs / v); 0 for a rate not given."""
    rise, run = np.diff(heights), np.diff(distances)
    rate = np.where(rise > 0, climb_ms or np.inf, descent_ms or np.inf)
    return np.maximum(np.abs(rise) / rate - run / speed_ms, 0.0)
