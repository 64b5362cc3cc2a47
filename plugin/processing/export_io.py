"""Read the route and waypoint layers of a plan (as ``planmission`` writes them) into export records."""
from __future__ import annotations

import math

from qgis.core import QgsCoordinateReferenceSystem, QgsCoordinateTransform, QgsGeometry

from ..core.errors import PlanningError
from ..core.export import ExportMission, ExportRoute, ExportWaypoint
from ..core.export.palette import uav_color
from ..core.i18n import tr
from .fields import ROUTE_FIELDS, WAYPOINT_FIELDS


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


def _to_wgs84(source, context) -> QgsCoordinateTransform:
    # A CRS made per call: a module-level QGIS object would outlive QgsApplication and crash at exit.
    return QgsCoordinateTransform(source.sourceCrs(), QgsCoordinateReferenceSystem("EPSG:4326"),
                                  context.transformContext())


def _optional_int(value) -> int | None:
    """An integer attribute that may be NULL (None, '' or NaN, depending on the provider)."""
    if value in (None, "") or (isinstance(value, float) and math.isnan(value)):
        return None
    return int(value)


def _waypoints_by_uav(source, context) -> dict[int, list[ExportWaypoint]]:
    transform = _to_wgs84(source, context)
    by_uav: dict[int, list[ExportWaypoint]] = {}
    for feature in source.getFeatures():
        point = transform.transform(feature.geometry().asPoint())
        row_id = feature["row_id"]
        by_uav.setdefault(int(feature["uav"]), []).append(ExportWaypoint(
            int(feature["seq"]), point.x(), point.y(), float(feature["alt_m"]), str(feature["kind"]),
            _optional_int(row_id), float(feature["eta_min"])))
    return {uav: sorted(points, key=lambda wp: wp.seq) for uav, points in by_uav.items()}


def area_rings(source, context) -> tuple:
    """Outer ring and holes of the largest polygon of ``source``, in lon/lat."""
    if source is None:
        return ()
    transform = _to_wgs84(source, context)
    largest, largest_area = None, -1.0
    for feature in source.getFeatures():
        geometry = QgsGeometry(feature.geometry())
        if geometry.isNull():
            continue
        geometry.transform(transform)
        for part in geometry.asGeometryCollection() if geometry.isMultipart() else [geometry]:
            if part.area() > largest_area:
                largest, largest_area = part, part.area()
    if largest is None:
        return ()
    return tuple(tuple((p.x(), p.y()) for p in ring) for ring in largest.asPolygon())


def mission_from_layers(routes, waypoints, context, title: str, area=None) -> ExportMission:
    _require_fields(routes, ROUTE_FIELDS, "ROUTES")
    _require_fields(waypoints, WAYPOINT_FIELDS, "WAYPOINTS")
    points = _waypoints_by_uav(waypoints, context)
    records, triggers, speeds = [], set(), set()
    has_trigger = "trigger_m" in routes.fields().names()
    for feature in sorted(routes.getFeatures(), key=lambda f: int(f["uav"])):
        uav = int(feature["uav"])
        if uav not in points:
            raise PlanningError(tr("WAYPOINTS has no waypoint of UAV {k}: give the waypoints of the same "
                                   "plan as ROUTES.").format(k=uav), "WAYPOINTS")
        records.append(ExportRoute(uav, str(feature["name"]), uav_color(uav), tuple(points[uav]),
                                   float(feature["launch_min"]), float(feature["land_min"]),
                                   float(feature["flight_min"]), float(feature["battery_pct"]),
                                   float(feature["length_m"])))
        if (has_trigger and feature["trigger_m"] not in (None, "")
                and feature["trigger_m"] == feature["trigger_m"]):
            triggers.add(float(feature["trigger_m"]))
        if float(feature["flight_min"]) > 0:
            speeds.add(round(float(feature["length_m"]) / (60.0 * float(feature["flight_min"])), 6))
    if not records:
        raise PlanningError(tr("ROUTES has no route: plan a mission first."), "ROUTES")
    first = records[0].waypoints[0]
    return ExportMission(title=title, base=(first.lon, first.lat), routes=tuple(records),
                         area_rings=area_rings(area, context),
                         trigger_distance_m=triggers.pop() if len(triggers) == 1 else None,
                         cruise_speed_ms=speeds.pop() if len(speeds) == 1 else None)
