"""MAVLink plain-text missions (``QGC WPL 110``, ``.waypoints``), read by Mission Planner and QGroundControl.

The same item sequence as the ``.plan`` (:func:`.qgc_plan.mission_items`), after the home item 0. Each
line is ``INDEX CURRENT FRAME COMMAND P1 P2 P3 P4 LAT LON ALT AUTOCONTINUE`` separated by tabs.
"""
from __future__ import annotations

import os

from .qgc_plan import ARDUPILOT, NAV_WAYPOINT, MissionItem, above_sea_level, mission_items, navigation_frame
from .records import ExportMission, ExportRoute, write_atomically

HEADER = "QGC WPL 110"
FRAME_GLOBAL = 0
"""Frame of the home item (absolute) and of DO commands, which carry no position, so no frame applies; of
the positioned items too with a DEM (altitudes above sea level)."""


def _line(index: int, current: bool, frame: int, command: int, params: tuple[float | None, ...]) -> str:
    """One tab-separated item; a NaN param (``None``) is written 0, as the text format has no "unchanged"."""
    values = "\t".join(f"{0.0 if value is None else value:.8f}" for value in params)
    return f"{index}\t{int(current)}\t{frame}\t{command}\t{values}\t1"


def _item_line(index: int, item: MissionItem, home_amsl_m: float | None = None) -> str:
    frame = navigation_frame(home_amsl_m) if item.navigation else FRAME_GLOBAL
    return _line(index, False, frame, item.command, above_sea_level(item, home_amsl_m).params)


def build_waypoints(mission: ExportMission, route: ExportRoute, autopilot: str = ARDUPILOT) -> str:
    """The ``.waypoints`` text: header, home (item 0: the base at 0 m, or at its elevation above sea level
    with a DEM, current), then the mission items."""
    base_lon, base_lat = mission.base
    lift = mission.home_amsl_m
    home = _line(0, True, FRAME_GLOBAL, NAV_WAYPOINT, (0.0, 0.0, 0.0, 0.0, base_lat, base_lon, lift or 0.0))
    items = [_item_line(index, item, lift)
             for index, item in enumerate(mission_items(mission, route, autopilot), start=1)]
    return "\n".join([HEADER, home, *items]) + "\n"


def write_mavlink_waypoints(mission: ExportMission, route: ExportRoute, path: str | os.PathLike,
                            autopilot: str = ARDUPILOT) -> None:
    """Write ``route`` as a ``QGC WPL 110`` file with 8 decimals on every number, for ``autopilot``.

    Positioned items use frame 3 (altitude relative to home), or frame 0 (above sea level) when the mission
    carries the launch point's elevation (a DEM), DO commands (speed, camera trigger, and
    ArduPilot's DO_LAND_START) frame 0,
    the home item frame 0 at 0 m. As in the ``.plan``, the camera items are left out when the trigger
    distance is unknown. The file appears only once complete.
    """
    text = build_waypoints(mission, route, autopilot)
    write_atomically(path, lambda stream: stream.write(text.encode("utf-8")))
