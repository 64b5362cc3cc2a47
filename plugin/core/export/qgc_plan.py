"""QGroundControl ``.plan`` files: one UAV's flown tour of §3.2 as plain MAVLink mission items.

The mission items (shared with the ``.waypoints`` writer, :mod:`.mavlink`) are, in order:

1. ``MAV_CMD_NAV_TAKEOFF`` (22) from the base up to the route's flight altitude (see :func:`_takeoff`);
2. ``MAV_CMD_DO_CHANGE_SPEED`` (178) to the route's planned speed: airspeed for a fixed-wing (no wind is
   modelled, so airspeed is ground speed), ground speed for a multirotor; throttle -1 (unchanged);
3. ``MAV_CMD_NAV_WAYPOINT`` (16) at the climb mark (fixed-wing, ArduPilot: see :func:`_takeoff`);
4. for each row, in flight order: a waypoint at its lead-in (when planned), a waypoint at its start,
   ``MAV_CMD_DO_SET_CAM_TRIGG_DIST`` (206) with the trigger distance (camera on), a waypoint at its end,
   206 with distance 0 (camera off), a waypoint at its lead-out (when planned) — the camera never runs
   on the lead-ins and lead-outs;
5. the landing. Fixed-wing: ``MAV_CMD_DO_LAND_START`` (189), a waypoint at the approach mark (the start of
   the descent, when planned), ``MAV_CMD_NAV_LAND`` (21) at the base, 0 m. Multirotor: ``NAV_LAND`` at the
   base. No return-to-launch: the mission ends on the ground.

This is the shape QGroundControl's own fixed-wing landing pattern writes when its final approach is a plain
waypoint (``LandingComplexItem::appendMissionItems``: DO_LAND_START, the final-approach waypoint, NAV_LAND),
so QGroundControl shows it as its landing pattern. Rows are written as single waypoints, never as a survey
``ComplexItem``, so QGroundControl does not regenerate its own grid over the planned rows. Altitudes are
relative to the launch point (frame 3), or, when the mission carries the launch point's elevation from a
DEM (issue 18, :attr:`.records.ExportMission.home_amsl_m`), above mean sea level (MAV_FRAME_GLOBAL, 0, and
QGroundControl's altitude mode AMSL), which ArduPilot and PX4 both fly. A terrain-following row's
``terrain`` marks are plain waypoints between its start and its end, camera on. The plan's one rally point
is the UAV's own waiting place and altitude above the launch point (:func:`rally_point`).
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass
from math import asin, atan2, cos, degrees, radians, sin, sqrt

from ..errors import PlanningError
from ..flight.vehicle import FIXED_WING
from ..i18n import tr
from ..mission.plan import APPROACH, BASE, CLIMB, HOLD, ROW_END, ROW_START
from .records import ExportMission, ExportRoute, ExportWaypoint, write_atomically

NAV_WAYPOINT = 16
NAV_LOITER_TIME = 19
NAV_LAND = 21
NAV_TAKEOFF = 22
DO_CHANGE_SPEED = 178
DO_LAND_START = 189
DO_SET_CAM_TRIGG_DIST = 206
NAV_RETURN_TO_LAUNCH = 20
"""No longer written (the mission lands), kept for readers of old files."""

SPEED_TYPE_AIRSPEED = 0.0
SPEED_TYPE_GROUND_SPEED = 1.0
"""Param 1 of DO_CHANGE_SPEED (MAVLink SPEED_TYPE)."""
THROTTLE_UNCHANGED = -1.0
"""Param 3 of DO_CHANGE_SPEED: -1 leaves the throttle as it is (QGroundControl writes -1 too)."""

FRAME_MISSION = 2
"""MAV_FRAME_MISSION: the frame QGroundControl gives commands without a position (DO commands)."""
FRAME_GLOBAL_RELATIVE_ALT = 3
"""MAV_FRAME_GLOBAL_RELATIVE_ALT: latitude, longitude, altitude above the home position."""
FRAME_GLOBAL = 0
"""MAV_FRAME_GLOBAL: latitude, longitude, altitude above mean sea level (with a DEM)."""

ARDUPILOT = "ardupilot"
PX4 = "px4"
AUTOPILOTS = (ARDUPILOT, PX4)
"""The ``AUTOPILOT`` options by name, in their Processing order (0 ArduPilot, 1 PX4)."""
FIRMWARE_TYPE = {ARDUPILOT: 3, PX4: 12}
"""The ``.plan``'s firmwareType: MAV_AUTOPILOT_ARDUPILOTMEGA (3) or MAV_AUTOPILOT_PX4 (12)."""
VEHICLE_TYPE = {FIXED_WING: 1, "multirotor": 2}
"""The ``.plan``'s vehicleType: MAV_TYPE_FIXED_WING (1), MAV_TYPE_QUADROTOR (2) for any multirotor (the
type QGroundControl gives a generic multirotor; the mission items are the same for 4, 6 or 8 rotors)."""
QGC_ALTITUDE_RELATIVE = 1
"""QGroundControl's altitude mode "relative to launch" for the whole plan and for each positioned item."""
QGC_ALTITUDE_AMSL = 2
"""QGroundControl's altitude mode "AMSL" (its AltitudeModeAbsolute, MAV_FRAME_GLOBAL): with a DEM."""
TAKEOFF_PITCH_DEG = 15.0
"""Param 1 of a fixed-wing take-off: minimum climb pitch (ArduPlane) ; QGroundControl's own default."""
GROUND_STATION = "UAV Coverage Planner"


@dataclass(frozen=True)
class MissionItem:
    """One MAVLink mission item; ``None`` in ``params`` is NaN, "leave unchanged" (the yaw of a waypoint)."""

    command: int
    params: tuple[float | None, ...]
    """The 7 params; for positioned items 5–7 are latitude, longitude, relative altitude."""
    navigation: bool
    """Carries a position, in the relative-altitude frame (NAV commands, and PX4's DO_LAND_START), rather
    than being a bare command (MAV_FRAME_MISSION)."""

    @property
    def positioned(self) -> bool:
        return self.navigation


def check_autopilot(autopilot: str) -> str:
    if autopilot not in AUTOPILOTS:
        raise PlanningError(tr('Unknown AUTOPILOT "{name}": choose ardupilot or px4.').format(name=autopilot),
                            "AUTOPILOT")
    return autopilot


def _waypoint(lat: float, lon: float, alt_m: float) -> MissionItem:
    """Fly through (lat, lon, alt): no hold, autopilot's default acceptance radius, pass through, yaw free."""
    return MissionItem(NAV_WAYPOINT, (0.0, 0.0, 0.0, None, lat, lon, alt_m), navigation=True)


def _at(waypoint: ExportWaypoint) -> MissionItem:
    return _waypoint(waypoint.lat, waypoint.lon, waypoint.alt_m)


def _camera_trigger(distance_m: float) -> MissionItem:
    """Photo every ``distance_m`` along track (0 stops); param 3 = 1 takes the first photo at once."""
    trigger_now = 1.0 if distance_m > 0 else 0.0
    return MissionItem(DO_SET_CAM_TRIGG_DIST, (distance_m, 0.0, trigger_now, 0.0, 0.0, 0.0, 0.0),
                       navigation=False)


def _change_speed(route: ExportRoute, speed_ms: float) -> MissionItem:
    """DO_CHANGE_SPEED to the planned speed. A fixed-wing is given airspeed (ArduPlane and PX4 fly a
    commanded airspeed; with no wind modelled it equals the planned ground speed), a multirotor ground speed
    (ArduCopter's WPNAV speed, PX4's MPC cruise speed). Throttle -1: unchanged."""
    kind = SPEED_TYPE_AIRSPEED if route.vehicle_type == FIXED_WING else SPEED_TYPE_GROUND_SPEED
    return MissionItem(DO_CHANGE_SPEED, (kind, speed_ms, THROTTLE_UNCHANGED, 0.0, 0.0, 0.0, 0.0),
                       navigation=False)


def takeoff_altitude(mission: ExportMission, route: ExportRoute) -> float:
    """The height above the launch point the take-off climbs to: the climb mark's (a fixed wing), else the
    top of the flown line's vertical climb over the base (a multirotor, which may climb on to its first
    row's height there, over terrain), never above the route's highest waypoint (a line whose heights are
    not above the launch point is not trusted further), else that highest waypoint."""
    climb = route.marks(CLIMB)
    if climb:
        return climb[0].alt_m
    top = 0.0
    for lon, lat, alt in route.path[1:]:
        if abs(lon - mission.base[0]) > 1e-9 or abs(lat - mission.base[1]) > 1e-9:
            break
        top = max(top, alt)
    return min(top, route.altitude_m) if top > 0 else route.altitude_m


def _takeoff(mission: ExportMission, route: ExportRoute, autopilot: str) -> list[MissionItem]:
    """The take-off, and for an ArduPilot fixed-wing the waypoint that ends the planned climb.

    - ArduPlane flies NAV_TAKEOFF on the heading it is launched on, at least param 1's pitch, until param
      7's altitude; it ignores the latitude and longitude (ArduPilot's mission command list). We give the
      base, then a waypoint at the climb mark, so the plane flies the planned climb line to its end.
    - PX4 fixed-wing: the take-off item is the take-off course and clearance altitude — the vehicle climbs
      along the line from where it starts to the item's position (PX4 user guide, fixed-wing mission
      takeoff). We give the climb mark (without one, the first point of the tour, so the course points at the
      first row).
    - Multirotor (both): a vertical climb at the base to the flight altitude; param 1 (pitch) applies to
      planes only and is 0, the yaw is left unchanged (NaN), as QGroundControl writes it.
    """
    base_lon, base_lat = mission.base
    altitude = takeoff_altitude(mission, route)
    if route.vehicle_type != FIXED_WING:
        return [MissionItem(NAV_TAKEOFF, (0.0, 0.0, 0.0, None, base_lat, base_lon, altitude),
                            navigation=True)]
    climb = route.marks(CLIMB)
    if autopilot == PX4:
        course = climb[0] if climb else route.waypoints[1]
        return [MissionItem(NAV_TAKEOFF, (TAKEOFF_PITCH_DEG, 0.0, 0.0, None, course.lat, course.lon,
                                          course.alt_m if climb else altitude), navigation=True)]
    items = [MissionItem(NAV_TAKEOFF, (TAKEOFF_PITCH_DEG, 0.0, 0.0, None, base_lat, base_lon, altitude),
                         navigation=True)]
    items.extend(_at(mark) for mark in climb)
    return items


def _hold(mark: ExportWaypoint, route: ExportRoute) -> MissionItem:
    """MAV_CMD_NAV_LOITER_TIME (19) at the hold point for the planned wait (until the next mark): a fixed
    wing circles on the autopilot's loiter radius (param 3 = 0), a multirotor hovers. Params 2 and 4 at 0:
    no heading required, loiter centred on the point."""
    following = route.waypoints[route.waypoints.index(mark) + 1]
    seconds = max(0.0, (following.eta_min - mark.eta_min) * 60.0)
    return MissionItem(NAV_LOITER_TIME, (seconds, 0.0, 0.0, 0.0, mark.lat, mark.lon, mark.alt_m),
                       navigation=True)


def _landing(route: ExportRoute, autopilot: str) -> list[MissionItem]:
    """[The hold for the landing slot], then fixed-wing: DO_LAND_START, [the approach waypoint], NAV_LAND
    at the base; multirotor: NAV_LAND. The hold comes first, so a "land now" command or a failsafe that
    jumps to DO_LAND_START goes straight in.

    DO_LAND_START marks where a "land" command (or a failsafe) joins the mission. ArduPilot (4.2 and later)
    needs no position on it: QGroundControl then writes it in MAV_FRAME_MISSION with all params 0. PX4 wants
    one, so QGroundControl gives it the final approach's position and altitude
    (``LandingComplexItem::_createDoLandStartItem``); we do the same — the approach mark, or without one the
    last point before the landing. NAV_LAND is QGroundControl's fixed-wing land item: params 1–4 at 0 (no
    abort altitude, normal landing), the base at 0 m; for a multirotor the yaw is left unchanged (NaN).
    """
    touchdown = route.waypoints[-1]
    inner = route.waypoints[1:-1]
    approach = [mark for mark in inner if mark.kind == APPROACH]
    items = [_hold(mark, route) for mark in inner if mark.kind == HOLD]
    if route.vehicle_type == FIXED_WING:
        if autopilot == PX4:
            start = approach[0] if approach else inner[-1]
            items.append(MissionItem(DO_LAND_START, (0.0, 0.0, 0.0, 0.0, start.lat, start.lon, start.alt_m),
                                     navigation=True))
        else:
            items.append(MissionItem(DO_LAND_START, (0.0,) * 7, navigation=False))
        yaw: float | None = 0.0
    else:
        yaw = None
    items.extend(_at(mark) for mark in approach)
    items.append(MissionItem(NAV_LAND, (0.0, 0.0, 0.0, yaw, touchdown.lat, touchdown.lon, 0.0),
                             navigation=True))
    return items


def mission_items(mission: ExportMission, route: ExportRoute,
                  autopilot: str = ARDUPILOT) -> tuple[MissionItem, ...]:
    """The item sequence of the module docstring for ``route``, for ``autopilot`` ("ardupilot" or "px4").

    When ``mission.trigger_distance_m`` is ``None`` (unknown), the camera items (206) are left out: the
    mission then flies the rows and the camera must be set up on the autopilot or the ground station.
    """
    check_autopilot(autopilot)
    if not route.row_ids:
        raise PlanningError(tr("{name} covers no row: there is no mission to write.").format(name=route.name))
    items = _takeoff(mission, route, autopilot)
    items.insert(1, _change_speed(route, cruise_speed(mission, route)))
    trigger = mission.trigger_distance_m
    for waypoint in route.waypoints[1:-1]:
        if waypoint.kind in (BASE, CLIMB, HOLD, APPROACH):
            continue  # the take-off and the landing command these
        items.append(_at(waypoint))
        if trigger is not None and waypoint.kind in (ROW_START, ROW_END):
            items.append(_camera_trigger(trigger if waypoint.kind == ROW_START else 0.0))
    items.extend(_landing(route, autopilot))
    return tuple(items)


def cruise_speed(mission: ExportMission, route: ExportRoute) -> float:
    """m/s: the route's planned speed when known, else the mission's cruise speed when given, else the
    route's own V^k = length / flight time (eq. 6)."""
    if route.speed_ms is not None:
        return route.speed_ms
    if mission.cruise_speed_ms is not None:
        return mission.cruise_speed_ms
    if route.flight_min <= 0 or route.length_m <= 0:
        raise PlanningError(
            tr("{name} has no flight time or length, so its cruise speed is unknown: give the speed.").format(
                name=route.name), "SPEED")
    return route.length_m / (route.flight_min * 60)


def above_sea_level(item: MissionItem, home_amsl_m: float | None) -> MissionItem:
    """``item`` with its altitude above mean sea level (the relative one plus the launch point's elevation)
    when ``home_amsl_m`` is given and it has a position; as it is otherwise."""
    if home_amsl_m is None or not item.positioned:
        return item
    params = item.params
    return MissionItem(item.command, (*params[:6], float(params[6] or 0.0) + home_amsl_m), item.navigation)


def navigation_frame(home_amsl_m: float | None) -> int:
    """The frame of positioned items: above sea level (0) with the launch point's elevation, else relative
    to home (3)."""
    return FRAME_GLOBAL_RELATIVE_ALT if home_amsl_m is None else FRAME_GLOBAL


def _plan_item(item: MissionItem, jump_id: int, home_amsl_m: float | None = None) -> dict:
    item = above_sea_level(item, home_amsl_m)
    entry = {
        "type": "SimpleItem",
        "autoContinue": True,
        "command": item.command,
        "doJumpId": jump_id,
        "frame": navigation_frame(home_amsl_m) if item.navigation else FRAME_MISSION,
        "params": list(item.params),
    }
    if item.positioned:
        entry["AMSLAltAboveTerrain"] = None
        entry["Altitude"] = item.params[6]
        entry["AltitudeMode"] = QGC_ALTITUDE_RELATIVE if home_amsl_m is None else QGC_ALTITUDE_AMSL
    return entry


def rally_point(mission: ExportMission, route: ExportRoute) -> list[float]:
    """``[lat, lon, alt]`` of the place this UAV goes to wait when it returns early (QGroundControl's rally
    point, the ``rallyPoints`` of its ``.plan``), kept per UAV so that files flown together keep each UAV
    apart (issue 16): its hold point, the route's ``hold`` mark, at the hold's altitude; without one, its
    ``approach`` mark at its altitude (a fixed wing's landing descent starts there); without either (a
    multirotor, the paper's model), above the base at the route's highest altitude (its transit layer)."""
    for kind in (HOLD, APPROACH):
        marks = route.marks(kind)
        if marks:
            return [marks[0].lat, marks[0].lon, marks[0].alt_m]
    base_lon, base_lat = mission.base
    return [base_lat, base_lon, route.altitude_m]


def build_plan(mission: ExportMission, route: ExportRoute, autopilot: str = ARDUPILOT) -> dict:
    """The ``.plan`` document (QGroundControl plan file version 1, mission version 2) for one UAV."""
    speed = cruise_speed(mission, route)
    base_lon, base_lat = mission.base
    items = mission_items(mission, route, autopilot)
    home = mission.home_amsl_m
    return {
        "fileType": "Plan",
        "version": 1,
        "groundStation": GROUND_STATION,
        "geoFence": {"polygons": [], "circles": [], "version": 2},
        "rallyPoints": {"points": [rally_point(mission, route)], "version": 2},
        "mission": {
            "version": 2,
            "firmwareType": FIRMWARE_TYPE[autopilot],
            "vehicleType": VEHICLE_TYPE[route.vehicle_type],
            "cruiseSpeed": speed,
            "hoverSpeed": speed,
            "globalPlanAltitudeMode": QGC_ALTITUDE_RELATIVE if home is None else QGC_ALTITUDE_AMSL,
            "plannedHomePosition": [base_lat, base_lon, home or 0.0],
            "items": [_plan_item(item, jump_id, home) for jump_id, item in enumerate(items, start=1)],
        },
    }


def write_qgc_plan(mission: ExportMission, route: ExportRoute, path: str | os.PathLike,
                   autopilot: str = ARDUPILOT) -> None:
    """Write ``route`` as a QGroundControl ``.plan`` for ``autopilot``: firmwareType 3 (ArduPilot) or 12
    (PX4), vehicleType 1 (fixed wing) or 2 (multirotor, as a quadrotor).

    The items are those of :func:`mission_items`. **When the trigger distance is unknown (``None``) the
    camera items are left out.** The home position is the base at 0 m; a waypoint's yaw is ``null`` (NaN,
    "unchanged"). ``cruiseSpeed`` and ``hoverSpeed`` are both the planned speed: QGroundControl times a
    fixed-wing's legs with the first and a multirotor's with the second. The file appears only once
    complete.
    """
    plan = build_plan(mission, route, autopilot)
    write_atomically(path, lambda stream: stream.write(
        json.dumps(plan, indent=4, ensure_ascii=False, allow_nan=False).encode("utf-8")))


PX4_LANDING_SLOPE_DEG = 5.0
"""PX4's ``FW_LND_ANG`` default: it refuses a fixed-wing mission whose landing glide is steeper."""
EARTH_RADIUS_M = 6_371_008.8
"""The mean Earth radius (IUGG): ground distances of a landing approach, well within a metre."""


def landing_slope_deg(route: ExportRoute) -> float | None:
    """The glide angle from the approach mark down to the base, degrees; None without an approach."""
    approach = route.marks(APPROACH)
    if not approach:
        return None
    start, base = approach[0], route.waypoints[-1]
    lat_a, lat_b = radians(start.lat), radians(base.lat)
    across = sin(radians(base.lon - start.lon) / 2) ** 2
    half = sin((lat_b - lat_a) / 2) ** 2 + cos(lat_a) * cos(lat_b) * across
    ground = 2 * EARTH_RADIUS_M * asin(sqrt(half))
    return degrees(atan2(start.alt_m - base.alt_m, ground))
