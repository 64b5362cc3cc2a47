"""Crossing between QGIS and the core: features → shapely geometries, shapely → QgsGeometry, CRS text."""
from __future__ import annotations

import math

from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsCoordinateTransform,
    QgsCsException,
    QgsFeatureRequest,
    QgsGeometry,
    QgsLineString,
    QgsPoint,
    QgsPointXY,
    QgsProcessingException,
    QgsProject,
)

from ..core.errors import PlanningError
from ..core.i18n import tr
from . import engine
from .compat import FAST_INSERT, SKIP_GEOMETRY_CHECKS


def to_shapely(geometry: QgsGeometry, parameter: str = "INPUT"):
    """A QgsGeometry as a 2-D shapely geometry (curves segmentised), or None when null/empty; a geometry
    shapely cannot read (a ring that does not close, say) is refused in words naming ``parameter``."""
    if geometry is None or geometry.isNull() or geometry.isEmpty():
        return None
    abstract = geometry.constGet()
    if abstract.hasCurvedSegments():
        geometry = QgsGeometry(abstract.segmentize())
    try:
        return engine.area.from_wkb(bytes(geometry.asWkb()))
    except Exception as error:  # shapely's GEOSException, ValueError …: any unreadable geometry
        raise PlanningError(tr("{parameter}: a feature's geometry cannot be read ({reason}); fix it, e.g. "
                               "with 'Fix geometries' or by closing its rings.").format(
            parameter=parameter, reason=str(error).split("\n", 1)[0][:160]), parameter) from None


def source_geometries(source, parameter: str, feedback=None) -> list:
    """Shapely geometries of every feature of ``source`` (a QgsProcessingFeatureSource)."""
    if source is None:
        raise PlanningError(tr("{parameter}: the layer could not be opened.").format(parameter=parameter),
                            parameter)
    request = QgsFeatureRequest().setNoAttributes()
    geometries = []
    # without QGIS's own validity check, which raises from inside the loop (and has crashed it); the core
    # repairs what it can and refuses the rest in words
    for feature in source.getFeatures(request, SKIP_GEOMETRY_CHECKS):
        if feedback is not None and feedback.isCanceled():
            break
        geometries.append(to_shapely(feature.geometry(), parameter))
    if not geometries:
        raise PlanningError(
            tr("{parameter} has no features (or none selected while 'Selected features only' is on). "
               "Give a layer with at least one polygon.").format(parameter=parameter), parameter)
    return geometries


def crs_text(crs) -> str:
    """What the core's pyproj frame understands: the EPSG code when there is one, else WKT."""
    authid = crs.authid()
    return authid if authid.upper().startswith("EPSG:") else crs.toWkt()


def to_qgis_line(frame, local_points, z: float | None = None) -> QgsGeometry:
    """A line through ``local_points`` (metres, local frame) in the layer's CRS, at height ``z`` if given."""
    points = [frame.point_to_source(p) for p in local_points]
    if z is None:
        return QgsGeometry(QgsLineString([QgsPoint(x, y) for x, y in points]))
    return QgsGeometry(QgsLineString([QgsPoint(x, y, z) for x, y in points]))


def to_qgis_line_zm(frame, local_points_z, measures) -> QgsGeometry:
    """A 3-D line through ``(x, y, z)`` points (metres, local frame; z kept as given) in the layer's CRS,
    each vertex carrying its measure (M: minutes from mission start)."""
    vertices = []
    for (x, y, z), m in zip(local_points_z, measures):
        sx, sy = frame.point_to_source((x, y))
        vertices.append(QgsPoint(sx, sy, z, m))
    return QgsGeometry(QgsLineString(vertices))


def to_qgis_point(frame, local_xy, z: float | None = None) -> QgsGeometry:
    x, y = frame.point_to_source(local_xy)
    return QgsGeometry(QgsPoint(x, y) if z is None else QgsPoint(x, y, z))


def point_refusal(point, crs, parameter: str, label: str) -> str | None:
    """Why ``point`` (a QgsPointXY in ``crs``, which may be invalid: then only finiteness is checked) is
    no place on Earth, in words naming ``parameter``; None when it is one."""
    x, y = point.x(), point.y()
    fix = tr("Click the point on the map or type it as 'x,y [EPSG:code]' with real coordinates.")
    if not (math.isfinite(x) and math.isfinite(y)):
        return tr("{label} ({name}) has no finite coordinates ({x}, {y}). {fix}").format(
            label=label, name=parameter, x=x, y=y, fix=fix)
    if crs is None or not crs.isValid():
        return None
    if crs.isGeographic():
        lon, lat = x, y
    else:
        try:
            wgs84 = QgsCoordinateTransform(crs, QgsCoordinateReferenceSystem("EPSG:4326"),
                                           QgsProject.instance()).transform(QgsPointXY(x, y))
            lon, lat = wgs84.x(), wgs84.y()
        except QgsCsException:
            lon = lat = math.nan
    if not (math.isfinite(lon) and math.isfinite(lat) and abs(lat) <= 90.0 and abs(lon) <= 180.0):
        return tr("{label} ({name}) at ({x:g}, {y:g}) is outside the valid range of {crs} (latitude "
                  "-90 to 90°, longitude -180 to 180°). Check the coordinates, their order (x,y: "
                  "longitude first) and the CRS. {fix}").format(
            label=label, name=parameter, x=x, y=y, crs=crs.authid() or crs.description(), fix=fix)
    return None


def add_feature(sink, feature) -> None:
    """Add ``feature`` to ``sink``, or stop: a sink that drops a feature must not leave a layer that looks
    whole (an attribute it cannot store is dropped with its feature, in silence)."""
    if not sink.addFeature(feature, FAST_INSERT):
        raise QgsProcessingException(tr("Could not write a feature: {error}").format(error=sink.lastError()))


def set_attributes(feature, values) -> None:
    """``feature``'s attributes, numpy scalars as the Python numbers they hold (:func:`python_value`)."""
    feature.setAttributes(python_values(values))


def python_value(value):
    """``value`` as QGIS converts it: a numpy scalar (anything with ``item()`` and the shape ``()``) as the
    Python number it holds (QGIS takes it for an object: a feature attribute "Could not convert value", a
    number output printed empty). No numpy import: the provider loads, and names what is missing, without
    it."""
    return value.item() if getattr(value, "shape", None) == () and hasattr(value, "item") else value


def python_values(values) -> list:
    """Each of ``values`` through :func:`python_value`: the attributes of one feature."""
    return [python_value(value) for value in values]
