"""The rows over terrain: the ground under each row's footprint, each row's profile, and the footprint the
rows are laid out for (eqs. 40, 45)."""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from math import ceil

import numpy as np

from ..errors import PlanningError
from ..geometry.rows import Decomposition, Row
from ..i18n import tr
from .dem import Terrain
from .modes import FLAT, FOLLOW, ROW

MAX_ROUNDS = 8
"""Lay-outs tried until the rows' own footprints show no less height above the ground than planned for."""
MARGIN_M = 0.1
"""Below the least height found, the next lay-out is planned for this much less (so it converges)."""
MAX_SAMPLES = 20_000_000
"""The most DEM samples under the rows' footprints one lay-out may take (about 0.5 GB of arrays)."""


def steps(length_m: float, spacing_m: float) -> np.ndarray:
    """0 … ``length_m`` in equal steps of at most ``spacing_m`` (both ends included)."""
    return np.linspace(0.0, length_m, max(ceil(length_m / spacing_m - 1e-9), 1) + 1)


@dataclass(frozen=True)
class Footprint:
    """The ground under one row's footprint, sampled every ``TERRAIN_SPACING`` at most along and across."""

    distances: np.ndarray
    """Metres along the row from its start."""
    below: np.ndarray
    """Ground right under the row, above the base's ground (metres)."""
    highest: np.ndarray
    """The highest ground across the footprint at each distance, above the base's ground."""


def footprint_ground(row: Row, terrain: Terrain, width_m: float) -> Footprint:
    """Sample the DEM under ``row``'s footprint (``width_m`` across); a point off the DEM or on no data is
    refused in words naming DEM."""
    along = steps(row.length, terrain.spacing_m)
    half = width_m / 2.0
    across = np.linspace(-half, half, 2 * max(ceil(half / terrain.spacing_m - 1e-9), 1) + 1)
    start, end = np.asarray(row.start, dtype=float), np.asarray(row.end, dtype=float)
    direction = (end - start) / max(row.length, 1e-12)
    normal = np.array([-direction[1], direction[0]])
    xs = start[0] + along[:, None] * direction[0] + across[None, :] * normal[0]
    ys = start[1] + along[:, None] * direction[1] + across[None, :] * normal[1]
    ground = terrain.relative(xs, ys)
    if not np.all(np.isfinite(ground)):
        r, c = np.argwhere(~np.isfinite(ground))[0]
        raise PlanningError(tr("The DEM has no elevation under row {row} (at {x:.0f}, {y:.0f} in the area's "
                               "metric frame): give a DEM that covers the whole area and its surroundings, "
                               "with no holes (no-data cells) there.").format(
            row=row.row_id, x=xs[r, c], y=ys[r, c]), "DEM")
    return Footprint(along, ground[:, len(across) // 2], ground.max(axis=1))


def row_profile(row: Row, mode: str, footprint: Footprint) -> tuple[tuple[float, float], ...]:
    """The ground the row is flown ``ALTITUDE`` above (eq. 40): none (the base's level) in mode flat, the
    highest ground under its footprint in mode row, the ground under it in mode follow."""
    if mode == ROW:
        top = float(footprint.highest.max())
        return ((0.0, top), (float(row.length), top))
    if mode == FOLLOW:
        return tuple((float(s), float(g)) for s, g in zip(footprint.distances, footprint.below))
    return ()


@dataclass(frozen=True)
class TerrainRows:
    """The decomposition laid out for the terrain, and what it means for the photos."""

    decomposition: Decomposition
    """Its rows carry their profiles; its footprint width is the one the rows were spaced for."""
    layout_height_m: float
    """H_min of eq. 45: the height above the ground the footprint (row spacing, trigger distance) is for."""
    least_height_m: float
    """The least height above the highest ground under any footprint (≥ :attr:`layout_height_m`)."""
    height_range_m: tuple[float, float]
    """The least and the greatest height above the ground right under the UAV (the GSD range)."""


def _heights(mode: str, altitude_m: float, footprint: Footprint) -> np.ndarray:
    """z − g_b along the row (eq. 40) before any climb envelope."""
    if mode == ROW:
        return np.full(len(footprint.distances), altitude_m + float(footprint.highest.max()))
    if mode == FOLLOW:
        return altitude_m + footprint.below
    return np.full(len(footprint.distances), altitude_m)


def _too_low(terrain: Terrain, altitude_m: float, least_m: float) -> PlanningError:
    fixes = {FLAT: tr("raise ALTITUDE, choose TERRAIN_MODE row or follow, or a BASE on higher ground"),
             ROW: tr("raise ALTITUDE"), FOLLOW: tr("raise ALTITUDE or choose TERRAIN_MODE row")}[terrain.mode]
    return PlanningError(tr("Flying ALTITUDE {altitude:g} m in TERRAIN_MODE {mode}, the UAV would come as "
                            "low as {least:.1f} m above the ground under its footprint, less than "
                            "MIN_CLEARANCE {clearance:g} m: {fixes}.").format(
        altitude=altitude_m, mode=terrain.mode, least=least_m, clearance=terrain.min_clearance_m,
        fixes=fixes),
        "MIN_CLEARANCE")


def _check_sample_count(decomposition: Decomposition, terrain: Terrain, width_m: float) -> None:
    """Refuse, naming TERRAIN_SPACING, a sampling of the footprints finer than :data:`MAX_SAMPLES` allows."""
    area = sum(row.length for row in decomposition.rows) * width_m
    count = sum((row.length / terrain.spacing_m + 2) * (width_m / terrain.spacing_m + 3)
                for row in decomposition.rows)
    if count > MAX_SAMPLES:
        raise PlanningError(tr("Sampling the DEM every {spacing:g} m under the photos of these rows would "
                               "take {count:.0f} million points: raise TERRAIN_SPACING to {least:.0f} m or "
                               "more.").format(spacing=terrain.spacing_m, count=count / 1e6,
                                               least=ceil((area / MAX_SAMPLES) ** 0.5 * 1.5)),
                            "TERRAIN_SPACING")


def lay_out_over_terrain(decompose: Callable[[float], Decomposition], terrain: Terrain, altitude_m: float,
                         footprint_width: Callable[[float], float]) -> TerrainRows:
    """Rows whose footprint is that of the least height above the ground under any of them (eq. 45).

    ``decompose(height)`` lays the rows out for the footprint at ``height`` above the ground (eqs. 1–4);
    ``footprint_width(height)`` is eq. 1. Starting from ``altitude_m``, each lay-out's rows are sampled
    under their footprints; while the least height found is under the height planned for, the rows are
    laid out again for that least height (less :data:`MARGIN_M`). A least height under ``MIN_CLEARANCE``
    is refused in words.
    """
    height = altitude_m
    for _ in range(MAX_ROUNDS):
        decomposition = decompose(height)
        _check_sample_count(decomposition, terrain, footprint_width(height))
        footprints = [footprint_ground(row, terrain, footprint_width(height)) for row in decomposition.rows]
        heights = [_heights(terrain.mode, altitude_m, footprint) for footprint in footprints]
        least = min((float((z - f.highest).min()) for z, f in zip(heights, footprints)), default=height)
        if least < terrain.min_clearance_m:
            raise _too_low(terrain, altitude_m, least)
        if least >= height - 1e-9:
            above = [z - f.below for z, f in zip(heights, footprints)]
            rows = tuple(replace(row, profile=row_profile(row, terrain.mode, footprint))
                         for row, footprint in zip(decomposition.rows, footprints))
            span = (min((float(a.min()) for a in above), default=height),
                    max((float(a.max()) for a in above), default=height))
            return TerrainRows(replace(decomposition, rows=rows), height, least, span)
        height = least - MARGIN_M
    raise PlanningError(tr("The ground across the rows is too rough to lay them out for one footprint in "
                           "TERRAIN_MODE {mode}: raise ALTITUDE, or choose TERRAIN_MODE row.").format(
        mode=terrain.mode), "TERRAIN_MODE")
