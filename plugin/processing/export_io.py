"""Read the route and waypoint layers of a plan (as ``planmission`` writes them) into export records.

The route fields of the flight model (``vehicle``, ``speed_ms``: :data:`.fields.FLIGHT_MODEL_ROUTE_FIELDS`)
are optional: a layer written before them exports as a fixed-wing at length / flight time, straight between
its waypoints. Every value is checked as it is read: a layer that is not what ``planmission`` wrote (a field
of the wrong type, a NULL where a number belongs, a waypoint without a point, an area that is no polygon) is
refused in words naming the parameter, the field and the feature, before any file is written.
"""
from __future__ import annotations

import math
import re

from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsCoordinateTransform,
    QgsGeometry,
    QgsWkbTypes,
)
from qgis.PyQt.QtCore import QVariant

from ..core.errors import PlanningError
from ..core.export import ExportMission, ExportRoute, ExportWaypoint
from ..core.export.palette import uav_color
from ..core.flight.vehicle import FIXED_WING, VEHICLE_TYPES
from ..core.i18n import tr
from ..core.mission.plan import BASE
from .compat import GEOMETRY_LINE, GEOMETRY_POINT, GEOMETRY_POLYGON
from .fields import FLIGHT_MODEL_ROUTE_FIELDS, ROUTE_FIELDS, WAYPOINT_FIELDS

INTEGER_TEXT = re.compile(r"^\s*[+-]?\d{1,18}\s*$")
"""Text a field of integers may hold instead of a number ("2"): converted; anything else is refused."""
OPTIONAL_ROUTE_FIELDS = ("trigger_m", "sortie", *FLIGHT_MODEL_ROUTE_FIELDS)
"""Route fields a layer may lack: written by older versions (the photo spacing, the flight model)."""
HOME_AT_ZERO_M = 1e-6
"""A base waypoint whose Z is its height above the base within this: the layers carry no sea-level heights."""
GEOMETRY_KINDS = {"ROUTES": GEOMETRY_LINE, "WAYPOINTS": GEOMETRY_POINT, "AREA": GEOMETRY_POLYGON}


def _require_fields(source, spec, parameter: str) -> None:
    if source is None:
        raise PlanningError(tr("{parameter}: the layer could not be opened.").format(parameter=parameter),
                            parameter)
    present = set(source.fields().names())
    absent = [name for name, _ in spec if name not in present]
    if absent:
        raise PlanningError(tr("{parameter} lacks the field(s) {fields}: give the layer that "
                               "'Plan multi-UAV coverage mission' wrote.").format(parameter=parameter,
                                                                                  fields=", ".join(absent)),
                            parameter)


def _require_geometry_kind(source, parameter: str) -> None:
    """The layer holds the kind of geometry ``parameter`` takes (lines, points or polygons)."""
    kind = QgsWkbTypes.geometryType(source.wkbType())
    if kind == GEOMETRY_KINDS[parameter]:
        return
    expected = {"ROUTES": tr("a line layer (the UAV routes output of 'Plan multi-UAV coverage mission')"),
                "WAYPOINTS": tr("a point layer (the Waypoints output of 'Plan multi-UAV coverage mission')"),
                "AREA": tr("a polygon layer (the area that was planned), or nothing")}[parameter]
    raise PlanningError(tr("{parameter} is a {kind} layer ({layer}): give {expected}.").format(
        parameter=parameter, kind=QgsWkbTypes.geometryDisplayString(kind), layer=source.sourceName(),
        expected=expected), parameter)


def _is_null(value) -> bool:
    """NULL as the providers give it: None, an invalid/null QVariant, '' or NaN."""
    return (value is None or value == "" or (isinstance(value, QVariant) and value.isNull())
            or (isinstance(value, float) and math.isnan(value)))


def _value_refusal(feature, field: str, parameter: str, what: str) -> PlanningError:
    value = feature[field]
    shown = "NULL" if _is_null(value) else f'"{value}"'
    return PlanningError(tr("{parameter} feature {fid}: field '{field}' is {value}, not {what}. "
                            "Give the layer 'Plan multi-UAV coverage mission' wrote, with its fields as "
                            "written.").format(parameter=parameter, fid=feature.id(), field=field,
                                               value=shown, what=what), parameter)


def _integer(feature, field: str, parameter: str) -> int:
    """An integer attribute: an integer, a whole float, or text of digits ("2"); never NULL."""
    value = feature[field]
    whole = (isinstance(value, int)
             or (isinstance(value, float) and math.isfinite(value) and value.is_integer())
             or (isinstance(value, str) and INTEGER_TEXT.match(value) is not None))
    if whole and not isinstance(value, bool):
        return int(value)
    raise _value_refusal(feature, field, parameter, tr("a whole number"))


def _optional_integer(feature, field: str, parameter: str) -> int | None:
    return None if _is_null(feature[field]) else _integer(feature, field, parameter)


def _number(feature, field: str, parameter: str) -> float:
    """A finite numeric attribute (a number, or text of one); never NULL."""
    value = feature[field]
    if not isinstance(value, bool) and isinstance(value, (int, float, str)) and not _is_null(value):
        try:
            number = float(value)
        except ValueError:
            number = math.nan
        if math.isfinite(number):
            return number
    raise _value_refusal(feature, field, parameter, tr("a finite number"))


def _optional_number(feature, field: str, parameter: str) -> float | None:
    return None if _is_null(feature[field]) else _number(feature, field, parameter)


def _text(feature, field: str, parameter: str) -> str:
    value = feature[field]
    if _is_null(value):
        raise _value_refusal(feature, field, parameter, tr("text"))
    return str(value)


def _waypoint_point(feature):
    """The waypoint's point (a MultiPoint of exactly one point is taken as that point)."""
    geometry = feature.geometry()
    if geometry is None or geometry.isNull() or geometry.isEmpty():
        raise PlanningError(tr("WAYPOINTS feature {fid} has no geometry: give the waypoints layer "
                               "'Plan multi-UAV coverage mission' wrote, one point per waypoint.").format(
            fid=feature.id()), "WAYPOINTS")
    if geometry.isMultipart():
        parts = geometry.asMultiPoint()
        if len(parts) != 1:
            raise PlanningError(tr("WAYPOINTS feature {fid} holds {count} points: each waypoint is one "
                                   "point. Give the waypoints layer 'Plan multi-UAV coverage mission' "
                                   "wrote.").format(fid=feature.id(), count=len(parts)), "WAYPOINTS")
        return parts[0]
    return geometry.asPoint()


def _to_wgs84(source, context) -> QgsCoordinateTransform:
    # A CRS made per call: a module-level QGIS object would outlive QgsApplication and crash at exit.
    return QgsCoordinateTransform(source.sourceCrs(), QgsCoordinateReferenceSystem("EPSG:4326"),
                                  context.transformContext())


def _sortie(feature, has_sortie: bool, parameter: str) -> int:
    """The feature's sortie (issue 17); a layer written before sorties: 1."""
    return _integer(feature, "sortie", parameter) if has_sortie else 1


def _waypoints_by_uav(source, context) -> dict[tuple[int, int], list[ExportWaypoint]]:
    """The waypoints of each (UAV, sortie), in sequence."""
    transform = _to_wgs84(source, context)
    by_uav: dict[tuple[int, int], list[ExportWaypoint]] = {}
    has_sortie = "sortie" in source.fields().names()
    for feature in source.getFeatures():
        point = transform.transform(_waypoint_point(feature))
        uav = (_integer(feature, "uav", "WAYPOINTS"), _sortie(feature, has_sortie, "WAYPOINTS"))
        by_uav.setdefault(uav, []).append(ExportWaypoint(
            _integer(feature, "seq", "WAYPOINTS"), point.x(), point.y(),
            _number(feature, "alt_m", "WAYPOINTS"), _text(feature, "kind", "WAYPOINTS"),
            _optional_integer(feature, "row_id", "WAYPOINTS"), _number(feature, "eta_min", "WAYPOINTS")))
    return {uav: sorted(points, key=lambda wp: wp.seq) for uav, points in by_uav.items()}


def area_rings(source, context) -> tuple:
    """Outer ring and holes of the largest polygon of ``source``, in lon/lat."""
    if source is None:
        return ()
    _require_geometry_kind(source, "AREA")
    transform = _to_wgs84(source, context)
    largest, largest_area = None, -1.0
    for feature in source.getFeatures():
        geometry = QgsGeometry(feature.geometry())
        if geometry.isNull() or geometry.isEmpty():
            continue
        geometry.transform(transform)
        for part in geometry.asGeometryCollection() if geometry.isMultipart() else [geometry]:
            if part.area() > largest_area:
                largest, largest_area = part, part.area()
    if largest is None:
        return ()
    return tuple(tuple((p.x(), p.y()) for p in ring) for ring in largest.asPolygon())


def _vehicle(feature, has_vehicle: bool) -> str:
    """The route's vehicle type; a layer without the field (written before the flight model): fixed-wing."""
    if not has_vehicle or _is_null(feature["vehicle"]):
        return FIXED_WING
    vehicle = str(feature["vehicle"]).strip()
    if vehicle not in VEHICLE_TYPES:
        raise _value_refusal(feature, "vehicle", "ROUTES", tr("fixed_wing or multirotor"))
    return vehicle


def _positive_speed(feature, has_speed: bool) -> float | None:
    speed = _optional_number(feature, "speed_ms", "ROUTES") if has_speed else None
    if speed is not None and speed <= 0:
        raise _value_refusal(feature, "speed_ms", "ROUTES", tr("a speed of more than 0 m/s"))
    return speed


def _home_elevation(source) -> float | None:
    """The base's ground above sea level when the waypoints' Z is above sea level (a plan with a DEM, issue
    18): a base waypoint's Z less its ``alt_m`` (0, on the ground); None when the Z is the height above the
    base (no DEM) or there is no Z."""
    for feature in source.getFeatures():
        if _is_null(feature["kind"]) or str(feature["kind"]) != BASE:
            continue
        geometry = feature.geometry()
        if geometry.isNull() or not QgsWkbTypes.hasZ(geometry.wkbType()):
            return None
        elevation = geometry.vertexAt(0).z() - _number(feature, "alt_m", "WAYPOINTS")
        return elevation if math.isfinite(elevation) and abs(elevation) > HOME_AT_ZERO_M else None
    return None


def _flown_path(feature, transform, home_m: float = 0.0) -> tuple:
    """The route line as (lon, lat, height above the base) when it carries heights (LineStringZ, as
    ``planmission`` writes it: above sea level with a DEM, hence less ``home_m``), else () and the writers
    draw straight lines between the waypoints."""
    geometry = QgsGeometry(feature.geometry())
    if geometry.isNull() or geometry.isEmpty() or not QgsWkbTypes.hasZ(geometry.wkbType()):
        return ()
    geometry.transform(transform)
    points = []
    for vertex in geometry.vertices():
        if not all(math.isfinite(value) for value in (vertex.x(), vertex.y(), vertex.z())):
            raise PlanningError(tr("ROUTES feature {fid}: the route line has a point without a valid "
                                   "position or height.").format(fid=feature.id()), "ROUTES")
        points.append((vertex.x(), vertex.y(), vertex.z() - home_m))
    return tuple(points)


def _route_record(feature, points, names, transform, home_m: float) -> ExportRoute:
    uav = _integer(feature, "uav", "ROUTES")
    sortie = _sortie(feature, "sortie" in names, "ROUTES")
    if (uav, sortie) not in points:
        raise PlanningError(tr("WAYPOINTS has no waypoint of UAV {k}, sortie {s}: give the waypoints of the "
                               "same plan as ROUTES.").format(k=uav, s=sortie), "WAYPOINTS")
    return ExportRoute(uav, _text(feature, "name", "ROUTES"), uav_color(uav), tuple(points[(uav, sortie)]),
                       _number(feature, "launch_min", "ROUTES"), _number(feature, "land_min", "ROUTES"),
                       _number(feature, "flight_min", "ROUTES"), _number(feature, "battery_pct", "ROUTES"),
                       _number(feature, "length_m", "ROUTES"),
                       vehicle_type=_vehicle(feature, "vehicle" in names),
                       speed_ms=_positive_speed(feature, "speed_ms" in names),
                       path=_flown_path(feature, transform, home_m), sortie=sortie)


def mission_from_layers(routes, waypoints, context, title: str, area=None) -> ExportMission:
    _require_fields(routes, [spec for spec in ROUTE_FIELDS if spec[0] not in OPTIONAL_ROUTE_FIELDS], "ROUTES")
    _require_fields(waypoints, [spec for spec in WAYPOINT_FIELDS if spec[0] != "sortie"], "WAYPOINTS")
    _require_geometry_kind(routes, "ROUTES")
    _require_geometry_kind(waypoints, "WAYPOINTS")
    rings = area_rings(area, context)
    points = _waypoints_by_uav(waypoints, context)
    records, triggers, speeds = [], set(), set()
    names = set(routes.fields().names())
    has_trigger = "trigger_m" in names
    transform = _to_wgs84(routes, context)
    home = _home_elevation(waypoints)
    for feature in routes.getFeatures():
        record = _route_record(feature, points, names, transform, home or 0.0)
        records.append(record)
        trigger = _optional_number(feature, "trigger_m", "ROUTES") if has_trigger else None
        if trigger is not None:
            triggers.add(trigger)
        if record.flight_min > 0:
            speeds.add(round(record.length_m / (60.0 * record.flight_min), 6))
    if not records:
        raise PlanningError(tr("ROUTES has no route: plan a mission first."), "ROUTES")
    records.sort(key=lambda record: (record.uav, record.sortie))
    first = records[0].waypoints[0]
    return ExportMission(title=title, base=(first.lon, first.lat), routes=tuple(records), area_rings=rings,
                         trigger_distance_m=triggers.pop() if len(triggers) == 1 else None,
                         cruise_speed_ms=speeds.pop() if len(speeds) == 1 else None, home_amsl_m=home)
