"""A DEM as the core sees it: a regular grid sampled bilinearly, and the terrain settings of a plan."""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .modes import FLAT

Elevation = Callable[[np.ndarray, np.ndarray], np.ndarray]
"""Ground elevation, metres above sea level, at local-frame points (x, y arrays); NaN where unknown."""


@dataclass(frozen=True)
class GridDem:
    """Elevations on a north-up grid: ``values[r, c]`` at the centre of pixel (r, c), whose top-left corner
    is (``x0`` + c·``dx``, ``y0`` − r·``dy``) in the DEM's own CRS; NaN for no data."""

    values: np.ndarray
    x0: float
    y0: float
    dx: float
    dy: float

    def __call__(self, x, y) -> np.ndarray:
        """Bilinear between the four pixel centres around each point; NaN outside the grid or next to a
        no-data pixel (a point within half a pixel of the grid's edge takes the edge's value)."""
        values = self.values
        rows, cols = values.shape
        col = (np.asarray(x, dtype=float) - self.x0) / self.dx - 0.5
        row = (self.y0 - np.asarray(y, dtype=float)) / self.dy - 0.5
        inside = (col >= -0.5) & (col <= cols - 0.5) & (row >= -0.5) & (row <= rows - 0.5)
        col = np.clip(np.nan_to_num(col), 0.0, cols - 1.0)
        row = np.clip(np.nan_to_num(row), 0.0, rows - 1.0)
        c0 = np.minimum(np.floor(col).astype(int), max(cols - 2, 0))
        r0 = np.minimum(np.floor(row).astype(int), max(rows - 2, 0))
        c1, r1 = np.minimum(c0 + 1, cols - 1), np.minimum(r0 + 1, rows - 1)
        fc, fr = col - c0, row - r0
        top = values[r0, c0] * (1 - fc) + values[r0, c1] * fc
        bottom = values[r1, c0] * (1 - fc) + values[r1, c1] * fc
        return np.where(inside, top * (1 - fr) + bottom * fr, np.nan)


@dataclass(frozen=True)
class Terrain:
    """The terrain settings of one plan, with the ground under it."""

    elevation: Elevation
    """Local-frame (x, y) → metres above sea level (NaN off the DEM or on no data)."""
    base_elevation_m: float
    """g_b: the ground at the base, metres above sea level (the take-off point)."""
    mode: str = FLAT
    """:data:`FLAT`, :data:`ROW` or :data:`FOLLOW`."""
    spacing_m: float = 20.0
    """``TERRAIN_SPACING``: the longest step between two samples of the ground (and between two waypoints
    of a terrain-following row), metres."""
    min_clearance_m: float = 30.0
    """``MIN_CLEARANCE``: the least height above the ground anywhere in flight, metres (eq. 44)."""

    def relative(self, x, y) -> np.ndarray:
        """Ground height above the base's ground, metres (g − g_b)."""
        return np.asarray(self.elevation(np.asarray(x, dtype=float), np.asarray(y, dtype=float))) \
            - self.base_elevation_m
