"""The area, camera and row parameters shared by ``coveragerows`` and ``planmission`` (same names).

Defaults are the paper's field test (§5): a Canon PowerShot ELPH 130 (6.17 mm sensor width,
5.0 mm focal length) at 120 m with 30 % side overlap.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from qgis.core import (
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterNumber,
)

from ..core.choices import AREA_MODES
from ..core.geometry.camera import Camera, check_overlap, footprint_width, trigger_spacing
from ..core.i18n import tr
from . import engine
from .compat import NUMBER_DOUBLE, NUMBER_INTEGER, SOURCE_POLYGON
from .named_enum import NamedEnumParameter, enum_name
from .qgis_io import crs_text, source_geometries


def area_mode_labels() -> list[str]:
    return [tr("Exact area (split rows at concavities and holes)"), tr("Convex hull (the paper)")]


@dataclass(frozen=True)
class RowSettings:
    camera: Camera
    altitude_m: float
    side_overlap: float
    front_overlap: float
    row_heading_deg: float | None
    area_mode: str
    max_rows: int


def add_row_parameters(alg) -> None:
    """Declare INPUT, the camera, ALTITUDE, overlaps, SWEEP_ANGLE, AREA_MODE and MAX_ROWS on ``alg``."""
    alg.add(QgsProcessingParameterFeatureSource("INPUT", tr("Area to cover"), [SOURCE_POLYGON]),
            tr("Polygon layer of the area. Several polygons, multi-part polygons and holes are covered "
               "together in one plan. Any CRS: the geometry is worked in a local metric CRS (the layer's own "
               "when it is projected in metres with under 1 % scale error there, else the UTM zone of the "
               "area's centre) and written back in the layer's CRS."))
    alg.add(QgsProcessingParameterNumber("SENSOR_WIDTH", tr("Sensor width (mm)"), NUMBER_DOUBLE, 6.17,
                                         minValue=0.0),
            tr("Width l of the camera's image sensor across the flight direction, in millimetres (eq. 1)."))
    alg.add(QgsProcessingParameterNumber("FOCAL_LENGTH", tr("Focal length (mm)"), NUMBER_DOUBLE, 5.0,
                                         minValue=0.0),
            tr("Focal length f of the lens, in millimetres (the real one, not the 35 mm equivalent)."))
    alg.add(QgsProcessingParameterNumber("ALTITUDE", tr("Flight altitude above ground (m)"), NUMBER_DOUBLE,
                                         120.0, minValue=0.0),
            tr("Flying height H above the ground, in metres. The footprint across track is "
               "L = H·l/f (eq. 1)."))
    alg.add(QgsProcessingParameterNumber("SIDE_OVERLAP", tr("Side overlap (%)"), NUMBER_DOUBLE, 30.0,
                                         minValue=0.0, maxValue=99.9),
            tr("Overlap s between the images of neighbouring rows, in percent, from 0 to less than 100 "
               "(eq. 2: rows are at most L·(1 − s) apart)."))
    alg.add(QgsProcessingParameterNumber("SWEEP_ANGLE", tr("Row direction (degrees clockwise from north)"),
                                         NUMBER_DOUBLE, None, optional=True, minValue=-360.0, maxValue=360.0),
            tr("Direction the rows are flown, in degrees clockwise from grid north. Leave empty for the "
               "automatic choice: rows perpendicular to the area's smallest width, the fewest rows and turns "
               "(§3.1). Set it to fly into the wind or along crop rows."))
    alg.add(NamedEnumParameter("AREA_MODE", tr("Area mode"), area_mode_labels(), AREA_MODES, defaultValue=0),
            tr("Exact: each sweep line is clipped to the real area, so concave areas and holes give split "
               "rows that never leave the area. Convex hull: the paper's method, a non-convex area is flown "
               "as its hull."))
    alg.add(QgsProcessingParameterNumber("SENSOR_HEIGHT", tr("Sensor height (mm)"), NUMBER_DOUBLE, None,
                                         optional=True, minValue=0.0),
            tr("Height of the image sensor along the flight direction, in millimetres. With it the plan "
               "knows the along-track footprint, the photo spacing and the photo count."), advanced=True)
    alg.add(QgsProcessingParameterNumber("IMAGE_WIDTH", tr("Image width (px)"), NUMBER_INTEGER, None,
                                         optional=True, minValue=1),
            tr("Image width in pixels across track; with it the ground sample distance (GSD) is reported."),
            advanced=True)
    alg.add(QgsProcessingParameterNumber("FRONT_OVERLAP", tr("Front overlap (%)"), NUMBER_DOUBLE, 70.0,
                                         minValue=0.0, maxValue=99.9),
            tr("Overlap between consecutive photos along a row, in percent; sets the camera trigger distance "
               "(along-track footprint × (1 − front overlap)) when the sensor height is known."),
            advanced=True)
    alg.add(QgsProcessingParameterNumber("MAX_ROWS", tr("Maximum number of rows"), NUMBER_INTEGER, 2000,
                                         minValue=1),
            tr("Safety limit: an area, altitude and overlap that would make more rows than this stop with a "
               "message instead of planning for hours."), advanced=True)


def photos_per_row(length_m: float, spacing_m: float | None) -> int | None:
    """Photos triggered along a row every ``spacing_m`` metres, both ends included."""
    return None if not spacing_m else math.floor(length_m / spacing_m + 1e-9) + 1


def row_attributes(row, area_rows: AreaRows) -> list:
    """The ROW_FIELDS values of ``row``: id, graph nodes (§3.1), sweep line, length, spacing, photos."""
    return [row.row_id, row.node_a, row.node_b, row.line_index, row.length,
            area_rows.decomposition.row_spacing, photos_per_row(row.length, area_rows.photo_spacing)]


def _optional_number(alg, parameters, name, context, integer=False):
    value = parameters.get(name)
    if value is None or value == "" or (isinstance(value, float) and math.isnan(value)):
        return None
    read = alg.parameterAsInt if integer else alg.parameterAsDouble
    return read(parameters, name, context)


def read_row_settings(alg, parameters, context) -> RowSettings:
    camera = Camera(
        sensor_width_mm=alg.parameterAsDouble(parameters, "SENSOR_WIDTH", context),
        focal_length_mm=alg.parameterAsDouble(parameters, "FOCAL_LENGTH", context),
        sensor_height_mm=_optional_number(alg, parameters, "SENSOR_HEIGHT", context),
        image_width_px=_optional_number(alg, parameters, "IMAGE_WIDTH", context, integer=True),
    )
    heading = _optional_number(alg, parameters, "SWEEP_ANGLE", context)
    return RowSettings(
        camera=camera,
        altitude_m=alg.parameterAsDouble(parameters, "ALTITUDE", context),
        side_overlap=check_overlap(alg.parameterAsDouble(parameters, "SIDE_OVERLAP", context) / 100.0,
                                   "SIDE_OVERLAP"),
        front_overlap=check_overlap(alg.parameterAsDouble(parameters, "FRONT_OVERLAP", context) / 100.0,
                                    "FRONT_OVERLAP"),
        row_heading_deg=heading,
        area_mode=enum_name(alg, parameters, "AREA_MODE"),
        max_rows=alg.parameterAsInt(parameters, "MAX_ROWS", context),
    )


@dataclass(frozen=True)
class AreaRows:
    """The rows of the input area, in the local metric frame, with the frame to go back."""

    source_name: str
    """The input layer's name (the KML document is named after it)."""
    source_crs: object
    frame: object
    area_local: object
    decomposition: object
    notes: tuple[str, ...]
    photo_spacing: float | None
    """Along-track distance between photos (front overlap), metres, when the sensor height is known."""


def compute_rows(alg, parameters, context, feedback) -> tuple[RowSettings, AreaRows]:
    """Read INPUT and the row parameters, and decompose the area (eqs. 1–4)."""
    settings = read_row_settings(alg, parameters, context)
    source = alg.parameterAsSource(parameters, "INPUT", context)
    area, notes = engine.area.combine_areas(source_geometries(source, "INPUT", feedback))
    frame = engine.crs.local_frame_for(area, crs_text(source.sourceCrs()))
    area_local = frame.to_local(area)
    decomposition = engine.decomposition.decompose(
        area_local, footprint_width(settings.camera, settings.altitude_m), settings.side_overlap,
        settings.row_heading_deg, settings.area_mode, settings.max_rows)
    notes = notes + tuple(decomposition.notes)
    for note in notes:
        feedback.pushWarning(note)
    spacing = trigger_spacing(settings.camera, settings.altitude_m, settings.front_overlap)
    return settings, AreaRows(source.sourceName(), source.sourceCrs(), frame, area_local, decomposition,
                              notes, spacing)
