"""Attribute tables of the output layers, declared once (name, type) and built into QgsFields."""

from qgis.core import QgsField, QgsFields

from .compat import FIELD_DATETIME, FIELD_DOUBLE, FIELD_INT, FIELD_STRING

INT, DOUBLE, STRING, DATETIME = FIELD_INT, FIELD_DOUBLE, FIELD_STRING, FIELD_DATETIME

ROW_FIELDS = (("row_id", INT), ("node_a", INT), ("node_b", INT), ("line", INT), ("length_m", DOUBLE),
              ("spacing_m", DOUBLE), ("photos", INT))


def make_fields(spec) -> QgsFields:
    fields = QgsFields()
    for name, kind in spec:
        fields.append(QgsField(name, kind))
    return fields

ROUTE_FIELDS = (("uav", INT), ("sortie", INT), ("name", STRING), ("setup_min", DOUBLE),
                ("launch_min", DOUBLE), ("flight_min", DOUBLE), ("land_min", DOUBLE), ("length_m", DOUBLE),
                ("rows", INT), ("battery_pct", DOUBLE), ("trigger_m", DOUBLE), ("vehicle", STRING),
                ("speed_ms", DOUBLE), ("turn_radius_m", DOUBLE), ("reserve_pct", DOUBLE))
FLIGHT_MODEL_ROUTE_FIELDS = ("vehicle", "speed_ms", "turn_radius_m", "reserve_pct")
"""Route fields added with the flight model (0.2): layers written before them lack these, and still export."""
WAYPOINT_FIELDS = (("uav", INT), ("sortie", INT), ("seq", INT), ("kind", STRING), ("row_id", INT),
                   ("alt_m", DOUBLE), ("eta_min", DOUBLE))
PLANNED_ROW_FIELDS = (*ROW_FIELDS, ("uav", INT), ("sortie", INT), ("visit", INT),
                      ("direction", STRING))
UNCOVERED_FIELDS = (("area_m2", DOUBLE),)
CONFLICT_FIELDS = (("uav_a", INT), ("uav_b", INT), ("start_min", DOUBLE), ("end_min", DOUBLE),
                   ("closest_min", DOUBLE), ("distance_m", DOUBLE), ("alt_a_m", DOUBLE), ("alt_b_m", DOUBLE),
                   ("sortie_a", INT), ("sortie_b", INT))
SCHEDULE_FIELDS = (("start_min", DOUBLE), ("end_min", DOUBLE), ("task", STRING), ("operator", INT),
                   ("uav", INT), ("name", STRING), ("sortie", INT), ("battery", INT), ("charger", INT))
"""The crew's schedule (issue 17), one row per task in time order: setup, swap (by an operator), charge
(on a charger), takeoff, landing (``operator`` empty)."""
POSITION_FIELDS = (("uav", INT), ("name", STRING), ("minute", DOUBLE), ("time", DATETIME), ("alt_m", DOUBLE),
                   ("kind", STRING))
"""Each UAV's place every POSITION_STEP seconds (issue 16, point 6); ``time`` drives the time slider."""
