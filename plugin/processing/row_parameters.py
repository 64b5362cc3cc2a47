"""The area, camera and row parameters shared by ``coveragerows`` and ``planmission`` (same names).

Defaults are the paper's field test (§5): 120 m with 30 % side overlap; its camera, the Canon PowerShot
ELPH 130 (6.17 mm sensor width, 5.0 mm focal length), is the preset ``CAMERA=elph130``. The camera is a
preset of :mod:`..core.geometry.camera_presets` (the bundled table and the user's
``<profile>/uavcoverage/cameras.csv``) with any sensor value given put over it, or, with ``CAMERA=custom``
(the default), the sensor values alone. The altitude is ALTITUDE, or follows from TARGET_GSD (eq. 25).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from qgis.core import (
    QgsApplication,
    QgsProcessingOutputNumber,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterNumber,
)

from ..core.choices import AREA_MODES
from ..core.errors import PlanningError
from ..core.geometry.camera import (
    Camera,
    check_overlap,
    check_trigger_interval,
    footprint_width,
    ground_sample_distance_cm,
    photo_spacing_note,
    resolve_altitude,
    trigger_spacing,
)
from ..core.geometry.camera_presets import (
    CUSTOM,
    PARAMETER_FIELDS,
    PresetTable,
    load_presets,
    merge_camera,
    user_presets_path,
)
from ..core.i18n import tr, tr_noop
from ..core.terrain.layout import lay_out_over_terrain
from . import engine
from .compat import NUMBER_DOUBLE, NUMBER_INTEGER, SOURCE_POLYGON
from .coverage_outputs import report_coverage
from .named_enum import NamedEnumParameter, enum_name
from .qgis_io import crs_text, source_geometries
from .terrain_parameters import optional_base, read_terrain, report_terrain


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
    min_trigger_interval_s: float | None = None
    """The CAMERA preset's shortest time between photos, seconds; None for a custom camera or unknown."""
    notes: tuple[str, ...] = ()
    """For the log: where the camera's values and the altitude came from."""
    warnings: tuple[str, ...] = ()
    """Camera table lines left out (bad user CSV), each naming the file and line."""


def user_cameras_path() -> str:
    """The user's own camera table: ``<profile>/uavcoverage/cameras.csv``."""
    return user_presets_path(QgsApplication.qgisSettingsDirPath())


def camera_table() -> PresetTable:
    """The bundled camera presets, then the user's (read anew at every call: a run sees the file's state)."""
    return load_presets(user_cameras_path())


def add_camera_parameters(alg) -> None:
    """CAMERA, SENSOR_WIDTH and FOCAL_LENGTH."""
    table = camera_table()
    alg.add(NamedEnumParameter("CAMERA", tr("Camera"),
                               [tr("Custom: the sensor values below")] + [p.label for p in table.presets],
                               (CUSTOM, *table.ids()), defaultValue=0),
            tr("The camera on the UAVs, from a table of common survey cameras: its sensor size, focal "
               "length, image size and shortest time between photos, each number with its source in the "
               "plugin's "
               "resources/cameras.csv. Custom (the default) uses the sensor values below instead. Any sensor "
               "value you type (width, focal length, height, image size) replaces the camera's own, and the "
               "log says which values came from where. Your own cameras: a CSV file with the same columns "
               "at {path}; they are offered after the plugin is reloaded, and a line with a mistake is "
               "left out with a warning naming the line.").format(path=user_cameras_path()))
    alg.add(QgsProcessingParameterNumber("SENSOR_WIDTH", tr("Sensor width (mm)"), NUMBER_DOUBLE, None,
                                         optional=True, minValue=0.0),
            tr("Width of the camera's image sensor, in millimetres, on the side that lies across the flight "
               "direction (see the camera's data sheet). With the focal length and the altitude it sets how "
               "wide a strip each row photographs. Needed with a Custom camera; with a CAMERA preset leave "
               "it empty (the default) to use the preset's, or type a value to replace it. Typical: 6.17 mm "
               "for a 1/2.3\" compact camera, 13.2 mm for a 1\" drone camera, about 23.5 mm for APS-C."))
    alg.add(QgsProcessingParameterNumber("FOCAL_LENGTH", tr("Focal length (mm)"), NUMBER_DOUBLE, None,
                                         optional=True, minValue=0.0),
            tr("Real focal length of the lens, in millimetres, not the 35 mm equivalent many drone data "
               "sheets print. A longer lens photographs a narrower strip in more detail, so it needs more "
               "rows. Needed with a Custom camera; with a CAMERA preset leave it empty (the default) to use "
               "the preset's. Typical: 5.0 mm on a compact camera, 8.8 mm on a 1\" drone camera, 16–35 mm "
               "on a mirrorless camera."))


def add_altitude_parameters(alg) -> None:
    """ALTITUDE and TARGET_GSD."""
    alg.add(QgsProcessingParameterNumber("ALTITUDE", tr("Flight altitude above ground (m)"), NUMBER_DOUBLE,
                                         None, optional=True, minValue=0.0),
            tr("Height above the take-off point at which the UAVs fly and photograph, in metres. Leave it "
               "empty to fly the altitude that gives the target GSD, or, without a target GSD, 120 m (the "
               "default). If you give both, they must agree within 1 %. 60–120 m is typical for mapping; "
               "higher covers more ground per row but gives coarser pixels. Mind the legal ceiling where "
               "you fly (often 120 m)."))
    alg.add(QgsProcessingParameterNumber("TARGET_GSD", tr("Target ground sample distance (cm/px)"),
                                         NUMBER_DOUBLE, None, optional=True, minValue=0.0),
            tr("The ground size of one pixel you want in the photos, in centimetres per pixel: the plan "
               "flies the altitude that gives it with this camera (it needs the image width, which every "
               "CAMERA preset has). Leave ALTITUDE empty when you give it. Typical: 1–3 cm per pixel for "
               "photogrammetry, about 8 cm per pixel for a multispectral crop survey; empty by default (the "
               "altitude is then ALTITUDE)."))


def add_sensor_details(alg) -> None:
    """SENSOR_HEIGHT, IMAGE_WIDTH and IMAGE_HEIGHT (advanced)."""
    alg.add(QgsProcessingParameterNumber("SENSOR_HEIGHT", tr("Sensor height (mm)"), NUMBER_DOUBLE, None,
                                         optional=True, minValue=0.0),
            tr("Height of the image sensor, in millimetres, on the side that lies along the flight direction "
               "(see the data sheet). It sets how long a stretch of ground each photo covers along the row, "
               "so how far apart the photos are taken for the front overlap: the plan writes that camera "
               "trigger distance into the mission files and counts the photos. Leave it empty to work it "
               "out from the image width and height in pixels, or, without those, from the 4:3 shape of "
               "most survey cameras' sensors (three quarters of the sensor width); the log says which was "
               "used. Typical: 4.55 mm for a 1/2.3\" sensor, 8.8 mm for a 1\" sensor."), advanced=True)
    alg.add(QgsProcessingParameterNumber("IMAGE_WIDTH", tr("Image width (px)"), NUMBER_INTEGER, None,
                                         optional=True, minValue=1),
            tr("Width of one photo in pixels, across the flight direction. With it the plan reports the "
               "ground sample distance (GSD: the ground size of one pixel) at this altitude. Typical: 4608 "
               "px for a 16 MP compact camera, 5472 px for a 20 MP 1\" camera."), advanced=True)
    alg.add(QgsProcessingParameterNumber("IMAGE_HEIGHT", tr("Image height (px)"), NUMBER_INTEGER, None,
                                         optional=True, minValue=1),
            tr("Height of one photo in pixels, along the flight direction. With the image width it gives "
               "the photo's shape, and so the sensor height when that is left empty: the plan then spaces "
               "the photos along the rows by it. Without both, a 4:3 shape is assumed, the shape of most "
               "survey cameras' sensors. If the sensor height is given too, the two must agree within 2 %; "
               "set the camera to its sensor's own shape (a 16:9 photo uses only part of a 4:3 sensor). "
               "Typical: 3456 px for a 16 MP compact camera, 3648 px for a 20 MP 1\" camera."), advanced=True)


def add_row_parameters(alg) -> None:
    """Declare INPUT, CAMERA and the sensor, ALTITUDE, TARGET_GSD, overlaps, SWEEP_ANGLE, AREA_MODE and
    MAX_ROWS on ``alg``."""
    alg.add(QgsProcessingParameterFeatureSource("INPUT", tr("Area to cover"), [SOURCE_POLYGON]),
            tr("The field or search area to photograph: a polygon layer, typically a boundary drawn over "
               "imagery. Several polygons, multi-part polygons and holes are flown together in one plan. Any "
               "CRS: distances are worked in metres (in the layer's own CRS when it is a metric projection "
               "accurate there, else in the UTM zone of the area) and the results come back in the layer's "
               "CRS."))
    add_camera_parameters(alg)
    add_altitude_parameters(alg)
    alg.add(QgsProcessingParameterNumber("SIDE_OVERLAP", tr("Side overlap (%)"), NUMBER_DOUBLE, 30.0,
                                         minValue=0.0, maxValue=99.9),
            tr("How much the photos of neighbouring rows overlap, in percent (0 to under 100). More overlap "
               "means more rows, closer together, and a longer mission, but a sturdier mosaic. Typical: "
               "60–70 % for photogrammetry and 3-D models, 20–30 % for a visual search or a quick look (the "
               "default is 30 %)."))
    alg.add(QgsProcessingParameterNumber("SWEEP_ANGLE", tr("Row direction (degrees clockwise from north)"),
                                         NUMBER_DOUBLE, None, optional=True, minValue=-360.0, maxValue=360.0),
            tr("Heading the rows are flown along, in degrees clockwise from grid north: 0 gives north–south "
               "rows, 90 east–west rows. Leave it empty (the default) to let the plugin lay the rows across "
               "the area's smallest width, which gives the fewest rows and turns. Set it to fly into the "
               "wind, along crop rows or along a slope."))
    alg.add(NamedEnumParameter("AREA_MODE", tr("Area mode"), area_mode_labels(), AREA_MODES, defaultValue=0),
            tr("How the rows follow the outline. Exact (the default, right for most fields): rows stop at "
               "the boundary, so concave fields and holes (ponds, buildings) get split rows and nothing "
               "outside the area is flown. Convex hull: the area's outer envelope is flown, as in the paper: "
               "fewer, simpler rows, but the ground in the concavities is photographed too."))
    add_sensor_details(alg)
    alg.add(QgsProcessingParameterNumber("FRONT_OVERLAP", tr("Front overlap (%)"), NUMBER_DOUBLE, 70.0,
                                         minValue=0.0, maxValue=99.9),
            tr("How much consecutive photos along a row overlap, in percent (0 to under 100); it sets how "
               "often the camera triggers (the photo spacing along the rows, shown in the log). Typical: "
               "70–80 % for photogrammetry (the default is 70 %), 50–60 % for a visual search."),
            advanced=True)
    alg.add(QgsProcessingParameterNumber("MAX_ROWS", tr("Maximum number of rows"), NUMBER_INTEGER, 2000,
                                         minValue=1),
            tr("Safety limit on the number of rows: an area, altitude and overlap that would need more stop "
               "with a message instead of planning for hours. The default, 2000 rows, is plenty for any "
               "real survey; a lower limit catches a wrong unit (feet, inches) early."), advanced=True)


def photos_per_row(length_m: float, spacing_m: float | None) -> int | None:
    """Photos triggered along a row every ``spacing_m`` metres, both ends included."""
    return None if not spacing_m else math.floor(length_m / spacing_m + 1e-9) + 1


def row_attributes(row, area_rows: AreaRows) -> list:
    """The ROW_FIELDS values of ``row``: id, graph nodes (§3.1), sweep line, length, spacing, photos."""
    return [row.row_id, row.node_a, row.node_b, row.line_index, row.length,
            area_rows.decomposition.row_spacing, photos_per_row(row.length, area_rows.photo_spacing)]


def optional_number(alg, parameters, name, context, integer=False):
    value = parameters.get(name)
    if value is None or value == "" or (isinstance(value, float) and math.isnan(value)):
        return None
    read = alg.parameterAsInt if integer else alg.parameterAsDouble
    return read(parameters, name, context)


def read_camera(alg, parameters, context) -> tuple[Camera, float | None, tuple[str, ...], tuple[str, ...]]:
    """CAMERA and the sensor values: the camera, the preset's minimum trigger interval, notes and warnings."""
    table = camera_table()
    camera_id = enum_name(alg, parameters, "CAMERA")
    preset = None
    if camera_id != CUSTOM:
        preset = table.find(camera_id)
        if preset is None:
            raise PlanningError(
                tr("CAMERA \"{id}\" is no longer in the camera tables (the plugin's and {path}): choose "
                   "another camera, or reload the plugin after editing your table.").format(
                    id=camera_id, path=user_cameras_path()), "CAMERA")
    given = {name: optional_number(alg, parameters, name, context, integer=name.startswith("IMAGE_"))
             for name, _ in PARAMETER_FIELDS}
    camera, note = merge_camera(preset, given)
    interval = preset.min_trigger_interval_s if preset is not None else None
    return camera, interval, (*table.notes, note), table.warnings


def read_row_settings(alg, parameters, context) -> RowSettings:
    camera, interval, notes, warnings = read_camera(alg, parameters, context)
    altitude, altitude_note = resolve_altitude(camera, optional_number(alg, parameters, "ALTITUDE", context),
                                               optional_number(alg, parameters, "TARGET_GSD", context))
    heading = optional_number(alg, parameters, "SWEEP_ANGLE", context)
    return RowSettings(
        camera=camera,
        altitude_m=altitude,
        side_overlap=check_overlap(alg.parameterAsDouble(parameters, "SIDE_OVERLAP", context) / 100.0,
                                   "SIDE_OVERLAP"),
        front_overlap=check_overlap(alg.parameterAsDouble(parameters, "FRONT_OVERLAP", context) / 100.0,
                                    "FRONT_OVERLAP"),
        row_heading_deg=heading,
        area_mode=enum_name(alg, parameters, "AREA_MODE"),
        max_rows=alg.parameterAsInt(parameters, "MAX_ROWS", context),
        min_trigger_interval_s=interval,
        notes=(*notes, altitude_note),
        warnings=warnings,
    )


PHOTO_OUTPUTS = (("ALTITUDE_M", tr_noop("Flight altitude above ground (m)")),
                 ("GSD_CM", tr_noop("Ground sample distance (cm/px)")),
                 ("FOOTPRINT_WIDTH", tr_noop("Footprint width across track (m)")),
                 ("TRIGGER_DISTANCE", tr_noop("Camera trigger distance along the rows (m)")),
                 ("PHOTO_COUNT", tr_noop("Photos over all rows")))
INTERVAL_OUTPUT = ("PHOTO_INTERVAL_S", tr_noop("Time between photos (s)"))


def add_photo_outputs(alg, speed_known: bool) -> None:
    """Declare the outputs :func:`photo_outputs` returns; PHOTO_INTERVAL_S only when a speed is known."""
    for name, label in PHOTO_OUTPUTS + ((INTERVAL_OUTPUT,) if speed_known else ()):
        alg.addOutput(QgsProcessingOutputNumber(name, tr(label)))


def photo_outputs(settings: RowSettings, area_rows: AreaRows, speed_ms: float | None = None) -> dict:
    """ALTITUDE_M, GSD_CM (None without the image width), FOOTPRINT_WIDTH, TRIGGER_DISTANCE (m), PHOTO_COUNT
    (over all rows) and, with ``speed_ms``, PHOTO_INTERVAL_S: the trigger distance / speed. A photo interval
    shorter than the CAMERA preset's minimum trigger interval raises a PlanningError naming SPEED and the
    speed and FRONT_OVERLAP that would work (:func:`check_trigger_interval`)."""
    spacing = area_rows.photo_spacing
    rows = area_rows.decomposition.rows
    outputs = {
        "ALTITUDE_M": settings.altitude_m,
        "GSD_CM": ground_sample_distance_cm(settings.camera, settings.altitude_m),
        "FOOTPRINT_WIDTH": area_rows.decomposition.footprint_width,
        "TRIGGER_DISTANCE": spacing,
        "PHOTO_COUNT": sum(photos_per_row(row.length, spacing) or 0 for row in rows),
    }
    if speed_ms is not None:
        outputs["PHOTO_INTERVAL_S"] = check_trigger_interval(
            settings.camera, area_rows.layout_height_m or settings.altitude_m, settings.front_overlap,
            speed_ms, settings.min_trigger_interval_s)
    return outputs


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
    photo_spacing: float
    """Along-track distance between photos (front overlap), metres: from SENSOR_HEIGHT, else the image's
    shape IMAGE_WIDTH × IMAGE_HEIGHT (eq. 24), else a 4:3 sensor; always known."""
    coverage: object = None
    """:class:`..core.geometry.coverage.Coverage` of the rows' photo strips over the area."""
    terrain: object = None
    """:class:`..core.terrain.dem.Terrain` with a DEM (issue 18), else None (the ground flat at the base)."""
    layout_height_m: float | None = None
    """With a DEM, the height above the ground the rows and the photo spacing are laid out for (eq. 45)."""

    @property
    def z_offset_m(self) -> float:
        """What turns a height above the base into the layers' Z: the base's elevation above sea level with a
        DEM, else 0 (heights stay relative to the base)."""
        return self.terrain.base_elevation_m if self.terrain is not None else 0.0


def compute_rows(alg, parameters, context, feedback) -> tuple[RowSettings, AreaRows]:
    """Read INPUT and the row parameters, and decompose the area (eqs. 1–4)."""
    settings = read_row_settings(alg, parameters, context)
    for warning in settings.warnings:
        feedback.pushWarning(warning)
    for note in settings.notes:
        feedback.pushInfo(note)
    source = alg.parameterAsSource(parameters, "INPUT", context)
    area, notes = engine.area.combine_areas(source_geometries(source, "INPUT", feedback))
    frame = engine.crs.local_frame_for(area, crs_text(source.sourceCrs()))
    area_local = frame.to_local(area)
    engine.area.check_extent(area_local)
    terrain = read_terrain(alg, parameters, context, frame, area_local, optional_base(
        alg, parameters, context, source.sourceCrs(), frame), feedback)

    def decompose(height_m: float):
        return engine.decomposition.decompose(
            area_local, footprint_width(settings.camera, height_m), settings.side_overlap,
            settings.row_heading_deg, settings.area_mode, settings.max_rows)

    layout_height = settings.altitude_m
    if terrain is None:
        decomposition = decompose(settings.altitude_m)
    else:
        laid_out = lay_out_over_terrain(decompose, terrain, settings.altitude_m,
                                        lambda height: footprint_width(settings.camera, height))
        decomposition, layout_height = laid_out.decomposition, laid_out.layout_height_m
        report_terrain(feedback, settings, terrain, laid_out)
    notes = notes + tuple(frame.notes) + tuple(decomposition.notes)
    for note in notes:
        feedback.pushWarning(note)
    spacing = trigger_spacing(settings.camera, layout_height, settings.front_overlap)
    feedback.pushInfo(photo_spacing_note(settings.camera, spacing, settings.front_overlap))
    if settings.min_trigger_interval_s:
        feedback.pushInfo(tr("The camera needs at least {interval:g} s between photos: with photos "
                             "{spacing:.1f} m apart, fly at {speed:.1f} m/s or slower.").format(
            interval=settings.min_trigger_interval_s, spacing=spacing,
            speed=spacing / settings.min_trigger_interval_s))
    coverage = engine.coverage.coverage_of(area_local, decomposition)
    report_coverage(feedback, coverage)
    return settings, AreaRows(source.sourceName(), source.sourceCrs(), frame, area_local, decomposition,
                              notes, spacing, coverage, terrain, layout_height if terrain else None)
