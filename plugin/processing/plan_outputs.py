"""What ``planmission`` writes: the plan's layers, the crew's schedule, the conflicts, and the log lines."""

import math
from bisect import bisect_right

from qgis.core import (
    QgsFeature,
    QgsGeometry,
    QgsPoint,
    QgsProcessingParameterDateTime,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterNumber,
)
from qgis.PyQt.QtCore import QDateTime, QTime

from ..core.i18n import tr
from ..core.mission.plan import APPROACH, BASE, CLIMB, HOLD, LEAD_IN, LEAD_OUT, ROW_END, ROW_START, TERRAIN
from ..core.units import minutes
from .compat import (
    DATETIME_PARAMETER,
    NUMBER_INTEGER,
    SOURCE_POINT,
    WKB_LINESTRING,
    WKB_LINESTRING_ZM,
    WKB_NO_GEOMETRY,
    WKB_POINT,
    WKB_POINT_Z,
)
from .fields import (
    CONFLICT_FIELDS,
    PLANNED_ROW_FIELDS,
    POSITION_FIELDS,
    ROUTE_FIELDS,
    SCHEDULE_FIELDS,
    WAYPOINT_FIELDS,
    make_fields,
)
from .qgis_io import add_feature, set_attributes, to_qgis_line, to_qgis_line_zm, to_qgis_point
from .row_parameters import row_attributes


def write_plan_layers(alg, parameters, context, area_rows, plan) -> dict:
    """The routes (the flown 3-D line, M = minutes from mission start), waypoints and planned rows."""
    crs, frame = area_rows.source_crs, area_rows.frame
    route_fields, waypoint_fields = make_fields(ROUTE_FIELDS), make_fields(WAYPOINT_FIELDS)
    row_fields = make_fields(PLANNED_ROW_FIELDS)
    routes, routes_id = alg.parameterAsSink(parameters, "OUTPUT_ROUTES", context, route_fields,
                                            WKB_LINESTRING_ZM, crs)
    waypoints, waypoints_id = alg.parameterAsSink(parameters, "OUTPUT_WAYPOINTS", context,
                                                  waypoint_fields, WKB_POINT_Z, crs)
    rows_sink, rows_id = alg.parameterAsSink(parameters, "OUTPUT_ROWS", context, row_fields,
                                             WKB_LINESTRING, crs)
    visits, lift = {}, area_rows.z_offset_m  # Z above sea level with a DEM (issue 18), else above the base
    for route in plan.routes:
        feature = QgsFeature(route_fields)
        feature.setGeometry(to_qgis_line_zm(frame, [(x, y, z + lift) for x, y, z in route.flown.points],
                                            [minutes(t) for t in route.flown.times]))
        flight = route.uav.flight
        set_attributes(feature, [route.launch_order, route.sortie, route.uav.name,
                                 minutes(route.setup_delay_s), minutes(route.launch_s),
                                 minutes(route.flight_time_s), minutes(route.land_s), route.length_m,
                                 len(route.rows), 100 * route.battery_fraction, area_rows.photo_spacing,
                                 flight.vehicle_type, route.uav.speed_ms, flight.turn_radius_m,
                                 100 * route.uav.reserve_fraction])
        add_feature(routes, feature)
        for seq, wp in enumerate(route.flown.marks, start=1):
            point = QgsFeature(waypoint_fields)
            point.setGeometry(to_qgis_point(frame, wp.xy, wp.alt_m + lift))
            set_attributes(point, [route.launch_order, route.sortie, seq, wp.kind, wp.row_id, wp.alt_m,
                                   minutes(wp.eta_s)])
            add_feature(waypoints, point)
        for order, visit in enumerate(route.rows, start=1):
            visits[visit.row_id] = (route.launch_order, route.sortie, order,
                                    "reversed" if visit.reversed else "forward")
    for row in area_rows.decomposition.rows:
        feature = QgsFeature(row_fields)
        feature.setGeometry(to_qgis_line(frame, (row.start, row.end)))
        set_attributes(feature, row_attributes(row, area_rows) + list(visits[row.row_id]))
        add_feature(rows_sink, feature)
    return {"OUTPUT_ROUTES": routes_id, "OUTPUT_WAYPOINTS": waypoints_id, "OUTPUT_ROWS": rows_id}


def write_schedule(alg, parameters, context, plan) -> dict:
    """The crew's table (issue 17): one row per task — setup, swap, charge, take-off, landing — in time
    order, with who does it (an operator, or a charger) for which UAV, sortie and battery."""
    fields = make_fields(SCHEDULE_FIELDS)
    sink, dest_id = alg.parameterAsSink(parameters, "OUTPUT_SCHEDULE", context, fields, WKB_NO_GEOMETRY)
    if sink is None:
        return {}
    names = {route.launch_order: route.uav.name for route in plan.routes}
    for task in plan.tasks:
        feature = QgsFeature(fields)
        set_attributes(feature, [minutes(task.start_s), minutes(task.end_s), task.kind, task.operator,
                                 task.uav, names[task.uav], task.sortie, task.battery, task.charger])
        add_feature(sink, feature)
    return {"OUTPUT_SCHEDULE": dest_id}


def write_conflicts(alg, parameters, context, area_rows, plan) -> dict:
    """Where and when two UAVs come too close (issue 16): one point per conflict, empty when safe."""
    fields = make_fields(CONFLICT_FIELDS)
    sink, dest_id = alg.parameterAsSink(parameters, "OUTPUT_CONFLICTS", context, fields, WKB_POINT,
                                        area_rows.source_crs)
    if sink is None:
        return {}
    report = plan.separation
    for conflict in report.conflicts if report is not None else ():
        feature = QgsFeature(fields)
        feature.setGeometry(to_qgis_point(area_rows.frame, conflict.xy))
        set_attributes(feature, [conflict.uav_a, conflict.uav_b, minutes(conflict.start_s),
                                 minutes(conflict.end_s), minutes(conflict.closest_s), conflict.distance_m,
                                 conflict.alt_a_m, conflict.alt_b_m, conflict.sortie_a, conflict.sortie_b])
        add_feature(sink, feature)
    return {"OUTPUT_CONFLICTS": dest_id}


DEFAULT_START = QTime(9, 0)
"""MISSION_START left empty: today at 09:00, local time."""
SEGMENT_AFTER = {BASE: "departure", CLIMB: "transit", LEAD_IN: "lead_in", ROW_START: "row", TERRAIN: "row",
                 ROW_END: "turn", LEAD_OUT: "turn", HOLD: "hold", APPROACH: "landing"}
"""The kind of flight from a mark to the next: from the base (take-off, climb, way to the first row), a row
(camera on), a turn between rows, a hold for the landing slot, a fixed wing's landing descent; after the last
row, the way home is ``return``."""


def add_position_parameters(alg) -> None:
    """POSITION_STEP, MISSION_START and the optional OUTPUT_POSITIONS (issue 16, point 6)."""
    alg.add(QgsProcessingParameterNumber("POSITION_STEP", tr("Time step of the positions (s)"),
                                         NUMBER_INTEGER, 5, optional=True, minValue=1, maxValue=3600),
            tr("Whole seconds between two positions of a UAV in the positions layer, from take-off to "
               "landing (on the mission clock's whole seconds). The default, 5 s, plays a mission "
               "smoothly in QGIS's temporal controller (set its step to the same); 1 s for a close look "
               "at turns and holds, 30 s or more for a long mission."), advanced=True)
    alg.add(QgsProcessingParameterDateTime("MISSION_START", tr("Mission start (date and time)"),
                                           DATETIME_PARAMETER, optional=True),
            tr("When the operators start preparing the first UAV (minute 0 of the plan), local time: the "
               "positions' times are this plus their minutes. Empty: today at 09:00 local time."),
            advanced=True)
    alg.add(QgsProcessingParameterFeatureSink("OUTPUT_POSITIONS", tr("UAV positions over time"), SOURCE_POINT,
                                              optional=True),
            tr("Optional: where each launched UAV is every POSITION_STEP seconds from take-off to landing, "
               "as 3-D points along its route, with its launch order, name, minutes from mission start, date "
               "and time, height above the base and what it is doing (departure, row, turn, return, hold, "
               "landing). Loaded in QGIS it is time-enabled on its time field: open the temporal controller "
               "(View ▸ Panels ▸ Temporal Controller), press play and watch the mission fly."))


def segment_kinds(marks) -> list[tuple[float, str]]:
    """(from when, in seconds, what the UAV does) for each mark of a flown route, in flight order."""
    last_row = max((i for i, mark in enumerate(marks) if mark.kind == ROW_END), default=-1)
    kinds = []
    for index, mark in enumerate(marks):
        kind = SEGMENT_AFTER.get(mark.kind, "transit")
        if index >= last_row >= 0 and mark.kind in (ROW_END, LEAD_OUT):
            kind = "return"
        kinds.append((mark.eta_s, kind))
    return kinds


def sample_times(start_s: float, end_s: float, step_s: int) -> list[int]:
    """Whole seconds from mission start: the second of the take-off (``start_s`` rounded down, the UAV still
    on the base), every ``step_s`` after it, and the first whole second after the landing (``end_s``, back
    on the base). Whole seconds, because a GeoPackage keeps no milliseconds of a date and time."""
    first, last = math.floor(start_s + 1e-9), math.ceil(end_s - 1e-9)
    times = list(range(first, last + 1, step_s))
    if times[-1] < last:
        times.append(last)
    return times


def interpolate(vertices, times, t: float) -> tuple[float, float, float]:
    """The (x, y, z) at ``t`` along ``vertices`` timed by ``times`` (ascending), linear in time between two
    vertices; a vertex where the UAV stays (two equal times) is taken at its later end."""
    after = bisect_right(times, t)
    if after <= 0:
        return vertices[0]
    if after >= len(times):
        return vertices[-1]
    t0, t1 = times[after - 1], times[after]
    (x0, y0, z0), (x1, y1, z1) = vertices[after - 1], vertices[after]
    f = (t - t0) / (t1 - t0) if t1 > t0 else 1.0
    return x0 + f * (x1 - x0), y0 + f * (y1 - y0), z0 + f * (z1 - z0)


def mission_start(alg, parameters, context) -> QDateTime:
    start = alg.parameterAsDateTime(parameters, "MISSION_START", context)
    if start is None or not start.isValid():
        start = QDateTime(QDateTime.currentDateTime().date(), DEFAULT_START)
    return start


def write_positions(alg, parameters, context, area_rows, plan) -> dict:
    """Each launched UAV's place every POSITION_STEP seconds from take-off to landing (issue 16, point 6):
    linear in time along its route as written (the routes' vertices in the layer's CRS, M the minutes), so
    the layer agrees with the routes layer to the last digit."""
    fields = make_fields(POSITION_FIELDS)
    sink, dest_id = alg.parameterAsSink(parameters, "OUTPUT_POSITIONS", context, fields, WKB_POINT_Z,
                                        area_rows.source_crs)
    if sink is None:
        return {}
    step_s = alg.parameterAsInt(parameters, "POSITION_STEP", context) or 5
    start = mission_start(alg, parameters, context)
    frame = area_rows.frame
    for route in plan.routes:
        flown = route.flown
        if flown.times:
            local, times = flown.points, list(flown.times)
        else:
            local = tuple((*mark.xy, mark.alt_m) for mark in flown.marks)
            times = [mark.eta_s for mark in flown.marks]
        vertices = [(*frame.point_to_source((x, y)), z + area_rows.z_offset_m) for x, y, z in local]
        kinds = segment_kinds(flown.marks)
        kind_times = [when for when, _ in kinds]
        for t in sample_times(times[0], times[-1], step_s):
            x, y, z = interpolate(vertices, times, t)
            feature = QgsFeature(fields)
            feature.setGeometry(QgsGeometry(QgsPoint(x, y, z)))
            kind = kinds[max(0, bisect_right(kind_times, t) - 1)][1] if kinds else ""
            set_attributes(feature, [route.launch_order, route.uav.name, minutes(t),
                                     start.addSecs(t), z - area_rows.z_offset_m, kind])
            add_feature(sink, feature)
    return {"OUTPUT_POSITIONS": dest_id}


def report_plan(feedback, plan) -> None:
    """The plan in the log: mission time, bound, each UAV's times, the spacing's cost."""
    feedback.pushInfo(
        tr("Mission time {minutes:.2f} min with {count} UAV(s); solver status: {status}.").format(
            minutes=minutes(plan.mission_time_s), count=plan.uavs_used, status=plan.status))
    if plan.lower_bound_s is not None and plan.gap is not None:
        feedback.pushInfo(tr("Proven lower bound {bound:.2f} min: the plan is at most {gap:.2f} % above "
                             "the best possible mission time.").format(
            bound=minutes(plan.lower_bound_s), gap=100.0 * plan.gap))
    if plan.sorties > plan.uavs_used:
        feedback.pushInfo(tr("{sorties} sorties in all, {swaps} battery swaps between them.").format(
            sorties=plan.sorties, swaps=plan.sorties - plan.uavs_used))
    for route in plan.routes:
        feedback.pushInfo(tr("UAV {k} ({name}), sortie {s}: {rows} rows, take-off {launch:.1f} min, flight "
                             "{flight:.1f} min, lands {land:.1f} min, battery {battery:.0f} %.").format(
            k=route.launch_order, name=route.uav.name, s=route.sortie, rows=len(route.rows),
            launch=minutes(route.launch_s), flight=minutes(route.flight_time_s),
            land=minutes(route.land_s), battery=100 * route.battery_fraction))


def report_spacing(feedback, plan, separation_m: float) -> None:
    """The separation in the log: what the spacing cost, the least distance, any conflict left."""
    report = plan.separation
    if report is None:
        return
    if plan.unspaced_mission_s is not None and plan.mission_time_s > plan.unspaced_mission_s + 1e-6:
        feedback.pushInfo(tr("Spacing the take-offs and landings and keeping the UAVs apart: mission time "
                             "{before:.2f} → {after:.2f} min.").format(
            before=minutes(plan.unspaced_mission_s), after=minutes(plan.mission_time_s)))
    if report.min_separation_m is None:
        feedback.pushInfo(tr("No two UAVs are ever in one altitude band in the air."))
    else:
        feedback.pushInfo(tr("Least separation between two UAVs in one altitude band: {distance:.1f} m.")
                          .format(distance=report.min_separation_m))
    for conflict in report.conflicts:
        feedback.pushWarning(tr("UAVs {a} and {b} come within {distance:.1f} m of each other ({limit:g} m "
                                "asked) from {start:.2f} to {end:.2f} min.").format(
            a=conflict.uav_a, b=conflict.uav_b, distance=conflict.distance_m, limit=separation_m,
            start=minutes(conflict.start_s), end=minutes(conflict.end_s)))
