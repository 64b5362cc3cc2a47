"""QGroundControl ``.plan`` files: one UAV's tour of §3.2 as plain MAVLink mission items.

The mission items (shared with the ``.waypoints`` writer, :mod:`.mavlink`) are, in order:

1. ``MAV_CMD_NAV_TAKEOFF`` (22) from the base up to the route's flight altitude;
2. for each row, in flight order: ``MAV_CMD_NAV_WAYPOINT`` (16) at its start,
   ``MAV_CMD_DO_SET_CAM_TRIGG_DIST`` (206) with the trigger distance (camera on), a waypoint at its end,
   206 with distance 0 (camera off);
3. ``MAV_CMD_NAV_RETURN_TO_LAUNCH`` (20).

Rows are written as single waypoints, never as a survey ``ComplexItem``, so QGroundControl does not
regenerate its own grid over the planned rows. Altitudes are relative to the launch point (frame 3).
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass

from ..errors import PlanningError
from ..i18n import tr
from ..mission.plan import ROW_START
from .records import ExportMission, ExportRoute, write_atomically

NAV_WAYPOINT = 16
NAV_RETURN_TO_LAUNCH = 20
NAV_TAKEOFF = 22
DO_SET_CAM_TRIGG_DIST = 206

FRAME_MISSION = 2
"""MAV_FRAME_MISSION: the frame QGroundControl gives commands without a position (DO commands)."""
FRAME_GLOBAL_RELATIVE_ALT = 3
"""MAV_FRAME_GLOBAL_RELATIVE_ALT: latitude, longitude, altitude above the home position."""

FIRMWARE_ARDUPILOT = 3
"""MAV_AUTOPILOT_ARDUPILOTMEGA. ArduPlane flies DO_SET_CAM_TRIGG_DIST in missions; PX4 would be 12."""
VEHICLE_FIXED_WING = 1
"""MAV_TYPE_FIXED_WING: the paper's platform (§2), which flies the rows level and turns outside the area."""
QGC_ALTITUDE_RELATIVE = 1
"""QGroundControl's altitude mode "relative to launch" for the whole plan and for each positioned item."""
TAKEOFF_PITCH_DEG = 15.0
"""Param 1 of a fixed-wing take-off: minimum climb pitch; QGroundControl's own default."""
GROUND_STATION = "UAV Coverage Planner"


@dataclass(frozen=True)
class MissionItem:
    """One MAVLink mission item; ``None`` in ``params`` is NaN, "leave unchanged" (the yaw of a waypoint)."""

    command: int
    params: tuple[float | None, ...]
    """The 7 params; for positioned items 5–7 are latitude, longitude, relative altitude."""
    navigation: bool
    """A NAV command (flown in the relative-altitude frame) rather than a DO command."""

    @property
    def positioned(self) -> bool:
        return self.command in (NAV_WAYPOINT, NAV_TAKEOFF)


def _waypoint(lat: float, lon: float, alt_m: float) -> MissionItem:
    """Fly through (lat, lon, alt): no hold, autopilot's default acceptance radius, pass through, yaw free."""
    return MissionItem(NAV_WAYPOINT, (0.0, 0.0, 0.0, None, lat, lon, alt_m), navigation=True)


def _camera_trigger(distance_m: float) -> MissionItem:
    """Photo every ``distance_m`` along track (0 stops); param 3 = 1 takes the first photo at once."""
    trigger_now = 1.0 if distance_m > 0 else 0.0
    return MissionItem(DO_SET_CAM_TRIGG_DIST, (distance_m, 0.0, trigger_now, 0.0, 0.0, 0.0, 0.0),
                       navigation=False)


def mission_items(mission: ExportMission, route: ExportRoute) -> tuple[MissionItem, ...]:
    """The item sequence of the module docstring for ``route``.

    When ``mission.trigger_distance_m`` is ``None`` (unknown), the camera items (206) are left out: the
    mission then flies the rows and the camera must be set up on the autopilot or the ground station.
    """
    if not route.row_ids:
        raise PlanningError(tr("{name} covers no row: there is no mission to write.").format(name=route.name))
    base_lon, base_lat = mission.base
    takeoff = (TAKEOFF_PITCH_DEG, 0.0, 0.0, None, base_lat, base_lon, route.altitude_m)
    items = [MissionItem(NAV_TAKEOFF, takeoff, navigation=True)]
    trigger = mission.trigger_distance_m
    for waypoint in route.waypoints[1:-1]:
        items.append(_waypoint(waypoint.lat, waypoint.lon, waypoint.alt_m))
        if trigger is not None:
            items.append(_camera_trigger(trigger if waypoint.kind == ROW_START else 0.0))
    items.append(MissionItem(NAV_RETURN_TO_LAUNCH, (0.0,) * 7, navigation=True))
    return tuple(items)


def cruise_speed(mission: ExportMission, route: ExportRoute) -> float:
    """m/s: the mission's cruise speed when given, else the route's own V^k = length / flight time (eq. 6)."""
    if mission.cruise_speed_ms is not None:
        return mission.cruise_speed_ms
    if route.flight_min <= 0 or route.length_m <= 0:
        raise PlanningError(
            tr("{name} has no flight time or length, so its cruise speed is unknown: give the speed.").format(
                name=route.name), "SPEED")
    return route.length_m / (route.flight_min * 60)


def _plan_item(item: MissionItem, jump_id: int) -> dict:
    entry = {
        "type": "SimpleItem",
        "autoContinue": True,
        "command": item.command,
        "doJumpId": jump_id,
        "frame": FRAME_GLOBAL_RELATIVE_ALT if item.navigation else FRAME_MISSION,
        "params": list(item.params),
    }
    if item.positioned:
        entry["AMSLAltAboveTerrain"] = None
        entry["Altitude"] = item.params[6]
        entry["AltitudeMode"] = QGC_ALTITUDE_RELATIVE
    return entry


def build_plan(mission: ExportMission, route: ExportRoute) -> dict:
    """The ``.plan`` document (QGroundControl plan file version 1, mission version 2) for one UAV."""
    speed = cruise_speed(mission, route)
    base_lon, base_lat = mission.base
    items = mission_items(mission, route)
    return {
        "fileType": "Plan",
        "version": 1,
        "groundStation": GROUND_STATION,
        "geoFence": {"polygons": [], "circles": [], "version": 2},
        "rallyPoints": {"points": [], "version": 2},
        "mission": {
            "version": 2,
            "firmwareType": FIRMWARE_ARDUPILOT,
            "vehicleType": VEHICLE_FIXED_WING,
            "cruiseSpeed": speed,
            "hoverSpeed": speed,
            "globalPlanAltitudeMode": QGC_ALTITUDE_RELATIVE,
            "plannedHomePosition": [base_lat, base_lon, 0.0],
            "items": [_plan_item(item, jump_id) for jump_id, item in enumerate(items, start=1)],
        },
    }


def write_qgc_plan(mission: ExportMission, route: ExportRoute, path: str | os.PathLike) -> None:
    """Write ``route`` as a QGroundControl ``.plan``: ArduPilot (firmwareType 3), fixed wing (vehicleType 1).

    The items are those of :func:`mission_items`: take-off, then per row a waypoint at its start, camera
    trigger on (DO_SET_CAM_TRIGG_DIST at ``mission.trigger_distance_m``), a waypoint at its end, trigger off;
    then return to launch. **When the trigger distance is unknown (``None``) the camera items are left
    out.** The home position is the base at 0 m; a waypoint's yaw is ``null`` (NaN, "unchanged").
    ``hoverSpeed`` repeats the cruise speed, as a fixed wing does not hover. The file appears only once
    complete.
    """
    plan = build_plan(mission, route)
    write_atomically(path, lambda stream: stream.write(
        json.dumps(plan, indent=4, ensure_ascii=False, allow_nan=False).encode("utf-8")))
