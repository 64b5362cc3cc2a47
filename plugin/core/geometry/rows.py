"""The result of the area decomposition (§3.1): coverage rows and how they were laid out.

Coordinates are metres in a local metric CRS (see :mod:`.crs`). Rows are numbered from 1;
row ``i`` owns graph nodes ``2i`` (``start``) and ``2i + 1`` (``end``) in the paper's
numbering, where the base is node 1. Every ``start`` lies on the same side of the area
(the low-x side in the rotated frame of eq. 4), which constraints 12–14 rely on.
"""

from dataclasses import dataclass, field
from math import hypot

Point = tuple[float, float]


@dataclass(frozen=True)
class Row:
    """One straight coverage row, flown end to end with the camera on."""

    row_id: int
    start: Point
    end: Point
    line_index: int
    """Which sweep line (1..N_l, eq. 4) the row lies on; several rows share a line in exact mode."""
    profile: tuple[tuple[float, float], ...] = ()
    """The ground the row is flown ``ALTITUDE`` above (:mod:`..terrain`, eq. 40): (metres along the row from
    ``start``, ground height above the base's ground, metres), from 0 to :attr:`length`, ascending. Empty:
    the base's level all along (no DEM, or ``TERRAIN_MODE`` flat)."""

    @property
    def node_a(self) -> int:
        """Paper node number of ``start`` (even: 2i)."""
        return 2 * self.row_id

    @property
    def node_b(self) -> int:
        """Paper node number of ``end`` (odd: 2i + 1)."""
        return 2 * self.row_id + 1

    @property
    def length(self) -> float:
        return hypot(self.end[0] - self.start[0], self.end[1] - self.start[1])


@dataclass(frozen=True)
class Decomposition:
    """Rows for an area, with the figures of eqs. 1–4 that produced them."""

    rows: tuple[Row, ...]
    footprint_width: float
    """L = H·l/f (eq. 1), metres."""
    line_count: int
    """N_l (eq. 2): number of sweep lines."""
    row_spacing: float
    """d_l = h_min / N_l (eq. 3), metres."""
    min_width: float
    """h_min: the area's width across the rows, metres."""
    row_heading_deg: float
    """Direction of the rows, degrees clockwise from grid north, in [0, 180)."""
    area_mode: str
    """``"exact"`` or ``"hull"``."""
    notes: tuple[str, ...] = field(default=())
    """Plain-words remarks for the user (geometry repaired, area smaller than one footprint …)."""
