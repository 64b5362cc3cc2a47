"""DEM, TERRAIN_MODE, TERRAIN_SPACING and MIN_CLEARANCE (issue 18): the terrain a plan is flown over.

The DEM is read here, once per run, into a plain grid (:class:`..core.terrain.dem.GridDem`) over the area,
the base and a margin around them, and handed to the core as a callable on the area's local metric frame;
a DEM in another CRS is sampled through the transformation from that frame (no reprojection needed).
Elevations are taken as metres above sea level. Everything below works on that callable and never sees
QGIS.
"""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
from qgis.core import (
    Qgis,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterLayer,
    QgsRectangle,
)

from ..core.errors import PlanningError
from ..core.geometry.camera import ground_sample_distance_cm
from ..core.i18n import tr
from ..core.terrain.clearance import check_clearance
from ..core.terrain.dem import GridDem, Terrain
from ..core.terrain.modes import FLAT, TERRAIN_MODES
from .compat import NUMBER_DOUBLE
from .named_enum import NamedEnumParameter, enum_name
from .qgis_io import crs_text

MARGIN_M = 3000.0
"""How far around the area and the base the DEM is read (the turns, lead-ins, climb and approach)."""
MAX_CELLS = 4096
"""Cells per side read at most; a larger window is read coarser (the log says so)."""


def terrain_mode_labels() -> list[str]:
    return [tr("Flat: one altitude above the base"), tr("One altitude above sea level per row"),
            tr("Terrain following along each row")]


def add_terrain_parameters(alg) -> None:
    """Declare DEM, TERRAIN_MODE, TERRAIN_SPACING and MIN_CLEARANCE on ``alg``."""
    alg.add(QgsProcessingParameterRasterLayer("DEM", tr("Elevation model (DEM)"), optional=True),
            tr("Optional: a raster of the ground's elevation in metres above sea level (SRTM, Copernicus "
               "DEM, a drone survey's DSM) covering the area, the base and the way between them, in any "
               "CRS. With it the plan knows the ground: the rows are spaced for the footprint where the "
               "UAV is lowest above the ground, every flown line is checked against MIN_CLEARANCE, and the "
               "layers and the KML give heights above sea level. Empty: the ground is taken as flat at the "
               "base's level."))
    alg.add(NamedEnumParameter("TERRAIN_MODE", tr("Terrain mode"), terrain_mode_labels(), TERRAIN_MODES,
                               defaultValue=0),
            tr("How the altitude follows the ground (with a DEM). Flat (the default): ALTITUDE above the "
               "base everywhere; where the ground is higher than the base the photos shrink, so the rows are "
               "spaced for the highest ground. One altitude per row: each row flown level at ALTITUDE above "
               "the highest ground under its photos (the easiest for the autopilot, coarser pixels over "
               "valleys). Terrain following: waypoints along each row at most TERRAIN_SPACING apart, at "
               "ALTITUDE above the DEM (one pixel size everywhere; a fixed wing flies higher where the "
               "ground is steeper than it can climb)."))
    alg.add(QgsProcessingParameterNumber("TERRAIN_SPACING", tr("Terrain sampling distance (m)"),
                                         NUMBER_DOUBLE, 20.0, minValue=1.0),
            tr("Greatest distance between two points where the DEM is read, in metres: along and across "
               "the rows' photos, along every flown line for the clearance check, and between two waypoints "
               "of a terrain-following row. Shorter follows the ground more closely with more waypoints. "
               "Typical: the DEM's cell size to 30 m; the default is 20 m."), advanced=True)
    alg.add(QgsProcessingParameterNumber("MIN_CLEARANCE", tr("Minimum clearance above the ground (m)"),
                                         NUMBER_DOUBLE, 30.0, minValue=0.0),
            tr("The least height above the ground, in metres, anywhere in flight but the take-off and the "
               "landing at the base (with a DEM): a plan that would come lower (over a hill between the base "
               "and the area, say) stops with a message saying where. Mind trees, masts and the DEM's own "
               "error. Typical: 30–50 m; the default is 30 m."), advanced=True)


def _read_grid(layer, window: QgsRectangle, feedback) -> GridDem:
    """The DEM's first band over ``window`` (in its CRS) as a :class:`GridDem`, no data as NaN."""
    provider = layer.dataProvider()
    extent = window.intersect(layer.extent())
    if extent.isEmpty():
        raise PlanningError(tr("The DEM ({name}) does not cover the area: give a DEM of the area and its "
                               "surroundings.").format(name=layer.name()), "DEM")
    full, px, py = layer.extent(), layer.rasterUnitsPerPixelX(), layer.rasterUnitsPerPixelY()
    left = full.xMinimum() + math.floor((extent.xMinimum() - full.xMinimum()) / px) * px
    top = full.yMaximum() - math.floor((full.yMaximum() - extent.yMaximum()) / py) * py
    cols = max(1, math.ceil((extent.xMaximum() - left) / px - 1e-9))
    rows = max(1, math.ceil((top - extent.yMinimum()) / py - 1e-9))
    extent = QgsRectangle(left, top - rows * py, left + cols * px, top)  # on the DEM's own cells
    if max(cols, rows) > MAX_CELLS:
        scale = MAX_CELLS / max(cols, rows)
        cols, rows = max(1, int(cols * scale)), max(1, int(rows * scale))
        px, py = extent.width() / cols, extent.height() / rows
        feedback.pushWarning(tr("The DEM is read with cells of {x:g} × {y:g} (its own units) around the "
                                "area, coarser than its own: clip it to the area for its full "
                                "detail.").format(x=px, y=py))
    block = provider.block(1, extent, cols, rows)
    if block is None or not block.isValid() or not block.convert(Qgis.DataType.Float64):
        raise PlanningError(tr("The DEM ({name}) could not be read.").format(name=layer.name()), "DEM")
    values = np.frombuffer(bytes(block.data()), dtype=np.float64).reshape(rows, cols).copy()
    if block.hasNoDataValue():
        values[values == block.noDataValue()] = np.nan
    if provider.sourceHasNoDataValue(1):
        values[values == provider.sourceNoDataValue(1)] = np.nan
    return GridDem(values, extent.xMinimum(), extent.yMaximum(), px, py)


def _window(transformer, frame_points: np.ndarray) -> QgsRectangle:
    """The DEM-CRS box around the local-frame box of ``frame_points`` (edges sampled, so curved ones fit)."""
    (x0, y0), (x1, y1) = frame_points.min(axis=0) - MARGIN_M, frame_points.max(axis=0) + MARGIN_M
    edge = np.linspace(0.0, 1.0, 33)
    xs = np.concatenate([x0 + edge * (x1 - x0), np.full(33, x1), x1 - edge * (x1 - x0), np.full(33, x0)])
    ys = np.concatenate([np.full(33, y0), y0 + edge * (y1 - y0), np.full(33, y1), y1 - edge * (y1 - y0)])
    tx, ty = transformer.transform(xs, ys)
    finite = np.isfinite(tx) & np.isfinite(ty)
    return QgsRectangle(float(np.min(tx[finite])), float(np.min(ty[finite])), float(np.max(tx[finite])),
                        float(np.max(ty[finite])))


def read_terrain(alg, parameters, context, frame, area_local, base_local, feedback) -> Terrain | None:
    """The plan's :class:`Terrain` from DEM and the terrain parameters, None without a DEM. ``base_local``
    (the base in the local frame) may be None (``coveragerows`` without BASE): the base's ground is then
    unknown, which only TERRAIN_MODE flat needs."""
    import pyproj  # a dependency of the core (engine.crs has it loaded once the area is read)

    mode = enum_name(alg, parameters, "TERRAIN_MODE")
    layer = alg.parameterAsRasterLayer(parameters, "DEM", context)
    if layer is None:
        if mode != FLAT:
            raise PlanningError(tr("TERRAIN_MODE {mode} needs the ground's elevation: give a DEM, or choose "
                                   "TERRAIN_MODE flat.").format(mode=mode), "DEM")
        return None
    if not layer.isValid() or not layer.crs().isValid():
        raise PlanningError(tr("The DEM ({name}) has no valid CRS: assign it its CRS (Layer Properties ▸ "
                               "Source) or reproject it.").format(name=layer.name()), "DEM")
    to_dem = pyproj.Transformer.from_crs(frame.local_crs, crs_text(layer.crs()), always_xy=True)
    corners = np.asarray(area_local.bounds, dtype=float).reshape(2, 2)
    if base_local is not None:
        corners = np.vstack([corners, np.asarray(base_local, dtype=float)])
    grid = _read_grid(layer, _window(to_dem, corners), feedback)

    def elevation(x, y):
        dx, dy = to_dem.transform(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        return grid(dx, dy)

    if base_local is None:
        if mode == FLAT:
            raise PlanningError(tr("TERRAIN_MODE flat measures ALTITUDE from the base: give BASE, or choose "
                                   "TERRAIN_MODE row or follow."), "BASE")
        base_elevation = 0.0
    else:
        base_elevation = float(elevation(np.array([base_local[0]]), np.array([base_local[1]]))[0])
        if not math.isfinite(base_elevation):
            raise PlanningError(tr("The DEM ({name}) has no elevation at the base: give a DEM that covers "
                                   "BASE too.").format(name=layer.name()), "BASE")
    return Terrain(elevation, base_elevation, mode,
                   alg.parameterAsDouble(parameters, "TERRAIN_SPACING", context),
                   alg.parameterAsDouble(parameters, "MIN_CLEARANCE", context))


def optional_base(alg, parameters, context, source_crs, frame) -> tuple[float, float] | None:
    """BASE in the area's local frame when the algorithm has it and it is given, else None."""
    if alg.parameterDefinition("BASE") is None or parameters.get("BASE") in (None, ""):
        return None
    point = alg.parameterAsPoint(parameters, "BASE", context, source_crs)
    base = frame.point_to_local((point.x(), point.y()))
    return base if all(math.isfinite(value) for value in base) else None


def report_terrain(feedback, settings, terrain: Terrain, laid_out) -> None:
    """The terrain in the log: the base's elevation, the height the rows are laid out for, the GSD range."""
    low, high = laid_out.height_range_m
    feedback.pushInfo(tr("Terrain ({mode}): the base's ground at {base:.1f} m above sea level; the rows and "
                         "the photo spacing are laid out for the least height above the ground under the "
                         "photos, {layout:.1f} m (ALTITUDE {altitude:g} m); the UAV flies {low:.1f} to "
                         "{high:.1f} m above the ground right under it.").format(
        mode=terrain.mode, base=terrain.base_elevation_m, layout=laid_out.layout_height_m,
        altitude=settings.altitude_m, low=low, high=high))
    finest, coarsest = (ground_sample_distance_cm(settings.camera, height) for height in (low, high))
    if finest is not None and coarsest is not None:
        feedback.pushInfo(tr("Ground sample distance from {finest:.2f} to {coarsest:.2f} cm/px over the "
                             "terrain.").format(finest=finest, coarsest=coarsest))


def check_terrain(feedback, area_rows, plan) -> None:
    """With a DEM, every flown line of ``plan`` against MIN_CLEARANCE (eq. 44), and the least clearance in
    the log; nothing without one."""
    terrain = area_rows.terrain
    if terrain is None:
        return
    least = check_clearance(plan.routes, terrain)
    rows = {row.row_id: row for row in area_rows.decomposition.rows}
    for route in plan.routes:
        excess = above_profile(route, rows)
        if excess > 0.5:
            feedback.pushInfo(tr("UAV {k} flies up to {excess:.1f} m higher than its altitude above the "
                                 "ground over rows steeper than it can climb or descend at its speed (eq. "
                                 "42).").format(k=route.launch_order, excess=excess))
    if math.isfinite(least):
        feedback.pushInfo(tr("Least height above the ground in flight (off the take-off and landing): "
                             "{least:.1f} m (MIN_CLEARANCE {clearance:g} m).").format(
            least=least, clearance=terrain.min_clearance_m))


def above_profile(route, rows) -> float:
    """The most a route's row waypoints are above its flight altitude over their rows' ground (eq. 40): what
    a fixed wing's climb envelope (eq. 42) adds, metres (0 when it follows the ground exactly)."""
    excess = 0.0
    for mark in route.flown.marks:
        row = rows.get(mark.row_id)
        if row is None or not row.profile:
            continue
        along = math.hypot(mark.xy[0] - row.start[0], mark.xy[1] - row.start[1])
        ground = float(np.interp(along, *zip(*row.profile)))
        excess = max(excess, mark.alt_m - route.uav.flight.altitude_m - ground)
    return excess


def with_altitude_reference(mission, area_rows):
    """The export records with the base's elevation above sea level when there is a DEM (the KML is then
    written in metres above sea level, ``absolute``), else as they are (heights above the launch point)."""
    if area_rows.terrain is None:
        return mission
    return replace(mission, home_amsl_m=area_rows.terrain.base_elevation_m)
