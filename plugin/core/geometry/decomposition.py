"""Area decomposition into coverage rows (§3.1, eqs. 2–4).

1. The sweep direction: rows run parallel to the hull edge that attains the area's minimum
   width ``h_min`` (Figure 2), or along a heading the user gives (e.g. into the wind).
2. In a frame rotated so that the rows are parallel to x, ``N_l = ceil(h_min / (L·(1 − s)))``
   lines (eq. 2) are spaced ``d_l = h_min / N_l`` (eq. 3) at ``y_i = y_min + i·d_l − d_l/2``
   (eq. 4, measured from the bottom of the area).
3. Each line is clipped to the convex hull (mode ``"hull"``, the paper: one row per line) or to
   the area itself (mode ``"exact"``: every piece inside a concave area, around holes or on
   several parts is a row of its own, so no row leaves the area).

Clipping is a scanline pass over the polygon's edges (even–odd rule, half-open in y), all
lines at once in numpy, so the cost grows with vertices plus crossings, not their product.
"""
from __future__ import annotations

from dataclasses import dataclass
from math import atan2, cos, degrees, isfinite, radians, sin

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry

from ..choices import AREA_MODES
from ..errors import PlanningError
from ..i18n import tr
from .area import polygonal_part
from .camera import check_overlap
from .rows import Decomposition, Row

MIN_ROW_LENGTH = 1e-6
"""Metres; shorter pieces (a line grazing a vertex) are not rows."""
_INTEGER_TOLERANCE = 1e-9
"""Relative; a quotient of eq. 2 this close to an integer is that integer (float noise, not a row)."""


def minimum_width(area: BaseGeometry) -> tuple[float, float]:
    """(h_min, row_heading_deg): the exact minimum width of the area's convex hull (§3.1, Figure 2).

    The minimum width of a convex polygon is attained across one of its edges. The extent
    across edge ``j`` is the distance from that edge to the vertex farthest inward, which is
    the hull's support point in the inward normal direction; as the normals turn monotonically
    around a convex polygon, one sorted search finds it for all edges (O(h log h)).
    The rows run parallel to the edge that attains the minimum; the heading is in degrees
    clockwise from grid north (+y), in [0, 180).
    """
    return _minimum_width_of_hull(_hull_vertices(area))


def _minimum_width_of_hull(hull: np.ndarray) -> tuple[float, float]:
    """:func:`minimum_width` from the hull's vertices (counter-clockwise, no repeats)."""
    edges = np.roll(hull, -1, axis=0) - hull
    normal_angle = np.unwrap(np.arctan2(-edges[:, 0], edges[:, 1]))  # outward normal of a CCW edge
    turning = np.concatenate([normal_angle, normal_angle + 2 * np.pi])
    # Vertex k is the support point for the normal angles between those of edges k-1 and k.
    support = np.searchsorted(turning, normal_angle + np.pi) % len(hull)
    inward = np.column_stack([-edges[:, 1], edges[:, 0]]) / np.hypot(edges[:, 0], edges[:, 1])[:, None]
    widths = np.einsum("ij,ij->i", hull[support] - hull, inward)
    best = int(np.argmin(widths))
    dx, dy = edges[best]
    return float(widths[best]), _normalise_heading(degrees(atan2(dx, dy)))


def decompose(area: BaseGeometry, footprint_width: float, side_overlap: float,
              row_heading_deg: float | None = None, mode: str = "exact",
              max_rows: int = 5000) -> Decomposition:
    """Coverage rows for ``area`` (metres, local frame) by eqs. 2–4; see the module docstring.

    ``footprint_width`` is L of eq. 1, ``side_overlap`` the s of eq. 2. ``row_heading_deg``
    overrides the sweep direction found by :func:`minimum_width`; ``h_min`` is then the
    width across the rows in that direction. Rows are numbered from 1 by line, then along
    the line; each row's ``start`` is its low end along the row direction.
    """
    area, notes = _clean_area(area)
    if not (isfinite(footprint_width) and footprint_width > 0):
        raise PlanningError(
            tr("The image footprint must be more than 0 m wide: check ALTITUDE and the camera."), "ALTITUDE")
    overlap = check_overlap(side_overlap, "SIDE_OVERLAP")
    if mode not in AREA_MODES:
        raise PlanningError(
            tr('AREA_MODE must be "exact" or "hull", not "{mode}".').format(mode=mode), "AREA_MODE")
    hull_xy = _hull_vertices(area)
    if row_heading_deg is None:
        heading = _minimum_width_of_hull(hull_xy)[1]
    elif isfinite(row_heading_deg):
        heading = _normalise_heading(row_heading_deg)
    else:
        raise PlanningError(tr("SWEEP_ANGLE must be a number of degrees clockwise from north."),
                            "SWEEP_ANGLE")

    frame = _RowFrame.for_heading(heading, area)
    hull = frame.forward(hull_xy)
    y_min, y_max = hull[:, 1].min(), hull[:, 1].max()
    width = float(y_max - y_min)
    line_count = _line_count(width, footprint_width, overlap, max_rows)
    spacing = width / line_count
    line_y = y_min + (np.arange(1, line_count + 1) - 0.5) * spacing
    clip_edges = _closed_ring_edges(hull) if mode == "hull" else _ring_edges(area, frame)
    line_index, x_start, x_end = _clip_lines(clip_edges, line_y, footprint_width, max_rows)
    if len(line_index) == 0:
        raise PlanningError(
            tr("No sweep line crosses the area: its parts lie between the lines. Lower ALTITUDE or "
               "SIDE_OVERLAP, or choose another SWEEP_ANGLE."), "ALTITUDE")
    starts = frame.back(np.column_stack([x_start, line_y[line_index]]))
    ends = frame.back(np.column_stack([x_end, line_y[line_index]]))
    rows = tuple(
        Row(row_id, (float(a[0]), float(a[1])), (float(b[0]), float(b[1])), int(i) + 1)
        for row_id, (a, b, i) in enumerate(zip(starts, ends, line_index), start=1))
    if line_count == 1:
        notes.append(tr("The area is only {width:.1f} m wide across the rows, no more than one image strip "
                        "({strip:.1f} m with the side overlap): one row covers it.").format(
            width=width, strip=footprint_width * (1.0 - overlap)))
    return Decomposition(rows, footprint_width, line_count=line_count, row_spacing=spacing, min_width=width,
                         row_heading_deg=heading, area_mode=mode, notes=tuple(notes))


def uncovered_area(area: BaseGeometry, decomposition: Decomposition) -> float:
    """Square metres of ``area`` outside every row's strip (width L, flat ends, centred on the row).

    Eq. 2 guarantees that the strips of the full sweep lines cover the area; rows clipped
    to the area cover their line's band only where the line meets the area, so corners
    under a slanted border between two lines can stay unphotographed. This measures them.
    """
    area, _ = _clean_area(area)
    lines = shapely.linestrings([[row.start, row.end] for row in decomposition.rows])
    strips = shapely.buffer(lines, decomposition.footprint_width / 2, cap_style="flat")
    return float(area.difference(shapely.union_all(strips)).area)


@dataclass(frozen=True)
class _RowFrame:
    """Rotation about ``origin`` taking the row direction u = (sin θ, cos θ) onto +x (the frame of eq. 4)."""

    ux: float
    uy: float
    origin: np.ndarray

    @classmethod
    def for_heading(cls, heading_deg: float, area: BaseGeometry) -> _RowFrame:
        x0, y0, x1, y1 = area.bounds  # rotating about the area keeps the coordinates small and precise
        # sin/cos of a quarter turn come out as 6e-17, not 0: snap them so axis-aligned rows stay exact.
        angle = radians(heading_deg)
        ux, uy = (0.0 if abs(v) < 1e-15 else v for v in (sin(angle), cos(angle)))
        return cls(ux, uy, np.array([(x0 + x1) / 2, (y0 + y1) / 2]))

    def forward(self, xy: np.ndarray) -> np.ndarray:
        """x' along the rows, y' across them (positive to the left of u)."""
        dx, dy = (xy - self.origin).T
        return np.column_stack([self.ux * dx + self.uy * dy, -self.uy * dx + self.ux * dy])

    def back(self, xy: np.ndarray) -> np.ndarray:
        along, across = xy[:, 0], xy[:, 1]
        return self.origin + np.column_stack([self.ux * along - self.uy * across,
                                              self.uy * along + self.ux * across])


def _normalise_heading(heading_deg: float) -> float:
    """A row direction and its reverse are the same rows: fold into [0, 180)."""
    folded = heading_deg % 180.0
    return 0.0 if folded >= 180.0 else float(folded)  # -1e-17 % 180 == 180.0


def _clean_area(area) -> tuple[BaseGeometry, list[str]]:
    """The area as a valid (Multi)Polygon without Z, repaired if it must be, and the notes that go with it."""
    if area is None:
        raise PlanningError(tr("No INPUT area was given: select a polygon layer."), "INPUT")
    kind = area.geom_type if isinstance(area, BaseGeometry) else type(area).__name__
    if kind not in ("Polygon", "MultiPolygon"):
        raise PlanningError(tr("The INPUT area must be a polygon, not a {kind}.").format(kind=kind), "INPUT")
    if area.is_empty:
        raise PlanningError(tr("The INPUT area is empty: select or draw at least one polygon."), "INPUT")
    area = shapely.force_2d(area)
    if not np.isfinite(shapely.get_coordinates(area)).all():
        raise PlanningError(tr("The INPUT area has coordinates that are not numbers."), "INPUT")
    notes = []
    if not area.is_valid:
        reason = shapely.is_valid_reason(area)
        area = polygonal_part(shapely.make_valid(area))
        notes.append(tr("The area's geometry was invalid ({reason}); it was repaired.").format(reason=reason))
    if area.is_empty or area.area <= 0:
        raise _no_surface()
    return area, notes


def _no_surface() -> PlanningError:
    return PlanningError(
        tr("The INPUT area has no surface (zero area): give a polygon that encloses ground."), "INPUT")


def _hull_vertices(area: BaseGeometry) -> np.ndarray:
    """Vertices of the convex hull, counter-clockwise, without the closing repeat."""
    hull = area.convex_hull
    if hull.geom_type != "Polygon" or hull.area <= 0:
        raise _no_surface()
    ring = hull.exterior if hull.exterior.is_ccw else hull.exterior.reverse()
    return shapely.get_coordinates(ring)[:-1]


def _closed_ring_edges(vertices: np.ndarray) -> np.ndarray:
    """Edges (x_a, y_a, x_b, y_b) of the closed ring through ``vertices``."""
    return np.hstack([vertices, np.roll(vertices, -1, axis=0)])


def _ring_edges(area: BaseGeometry, frame: _RowFrame) -> np.ndarray:
    """Edges of every ring (shells and holes of every part) of ``area``, in the row frame."""
    rings = shapely.get_rings(shapely.get_parts(area))
    coords, ring_of = shapely.get_coordinates(rings, return_index=True)
    coords = frame.forward(coords)
    same_ring = ring_of[:-1] == ring_of[1:]  # rings are closed, so consecutive points make every edge
    return np.hstack([coords[:-1][same_ring], coords[1:][same_ring]])


def _line_count(width: float, footprint_width: float, overlap: float, max_rows: int) -> int:
    """N_l = ceil(h_min / (L·(1 − s))) (eq. 2), in floats: an absurd count fails before anything is built."""
    quotient = width / (footprint_width * (1.0 - overlap))
    nearest = np.rint(quotient)
    count = nearest if abs(quotient - nearest) <= _INTEGER_TOLERANCE * quotient else np.ceil(quotient)
    if count > max_rows:
        raise _too_many_rows(count, footprint_width, max_rows)
    return int(count)


def _too_many_rows(count: float, footprint_width: float, max_rows: int) -> PlanningError:
    return PlanningError(
        tr("The area needs {count:.0f} rows with a {footprint:.1f} m wide image footprint, more than the "
           "limit of {limit}. A higher ALTITUDE, less SIDE_OVERLAP or a smaller area fixes it.").format(
            count=count, footprint=footprint_width, limit=max_rows),
        "ALTITUDE")


def _clip_lines(edges: np.ndarray, line_y: np.ndarray, footprint_width: float,
                max_rows: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Pieces of the horizontal lines ``line_y`` (ascending) inside the polygon whose ring edges are given.

    An edge crosses line y when y lies in [min(y_a, y_b), max(y_a, y_b)) (half-open, so a line
    through a vertex counts it once, or twice when the vertex is a local minimum, and never a
    horizontal edge). Sorted along each line, the crossings pair up inside/outside (even–odd
    rule). Returns (0-based line index, x of the low end, x of the high end) per row, ordered
    by line, then by x.
    """
    x_a, y_a, x_b, y_b = edges.T
    first = np.searchsorted(line_y, np.minimum(y_a, y_b), side="left")
    count = np.searchsorted(line_y, np.maximum(y_a, y_b), side="left") - first
    crossings = int(count.sum())
    if crossings // 2 > max_rows:
        raise _too_many_rows(crossings // 2, footprint_width, max_rows)
    edge = np.repeat(np.arange(len(edges)), count)
    line = first[edge] + np.arange(crossings) - np.repeat(np.cumsum(count) - count, count)
    t = (line_y[line] - y_a[edge]) / (y_b[edge] - y_a[edge])
    x = x_a[edge] + t * (x_b[edge] - x_a[edge])
    order = np.lexsort((x, line))
    line, x = line[order], x[order]
    low, high, line = x[0::2], x[1::2], line[0::2]
    keep = high - low >= MIN_ROW_LENGTH
    return line[keep], low[keep], high[keep]
