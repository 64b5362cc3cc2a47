"""Export records straight from a :class:`~..plan.MissionPlan` (used when ``planmission`` writes KML itself).

The plan is in the local metric frame; ``to_wgs84`` maps a local (x, y) to (lon, lat). Minutes and
percent are the user's units; the numbers are the plan's own (already checked by the validator).
"""
from __future__ import annotations

from collections.abc import Callable

from shapely.geometry.base import BaseGeometry

from ..geometry.rows import Point
from ..mission.plan import BASE, MissionPlan
from .palette import uav_color
from .records import ExportMission, ExportRoute, ExportWaypoint, LonLat

MINUTE = 60.0


def area_rings(area: BaseGeometry, to_wgs84: Callable[[Point], LonLat]) -> tuple:
    """Outer ring and holes of the area's largest polygon, in lon/lat (the KML outline)."""
    polygons = getattr(area, "geoms", [area])
    largest = max(polygons, key=lambda polygon: polygon.area)
    rings = [largest.exterior, *largest.interiors]
    return tuple(tuple(to_wgs84(xy) for xy in ring.coords) for ring in rings)


def _mark_altitude(kind: str, alt_m: float, altitude_m: float) -> float:
    """A mark's height above the base: the base on the ground (0), the others their own height, or the
    flight altitude where the plan gives none (0: a plan from before the flight model)."""
    if kind == BASE:
        return 0.0
    return alt_m if alt_m > 0 else altitude_m


def mission_from_plan(plan: MissionPlan, to_wgs84: Callable[[Point], LonLat], altitude_m: float, title: str,
                      area: BaseGeometry | None = None,
                      trigger_distance_m: float | None = None) -> ExportMission:
    """The export records of ``plan``: per route its flown marks (``route.flown.marks``) as waypoints and
    its flown line (``route.flown.points``, turns densified) as the path, in lon/lat and metres above the
    base; the vehicle type and speed of its UAV."""
    routes = []
    for route in plan.routes:
        waypoints = tuple(
            ExportWaypoint(seq, *to_wgs84(wp.xy), _mark_altitude(wp.kind, wp.alt_m, altitude_m), wp.kind,
                           wp.row_id, wp.eta_s / MINUTE)
            for seq, wp in enumerate(route.flown.marks or route.waypoints, start=1))
        path = tuple((*to_wgs84((x, y)), height) for x, y, height in route.flown.points)
        routes.append(ExportRoute(route.launch_order, route.uav.name, uav_color(route.launch_order),
                                  waypoints, route.launch_s / MINUTE, route.land_s / MINUTE,
                                  route.flight_time_s / MINUTE, 100.0 * route.battery_fraction,
                                  route.length_m, vehicle_type=route.uav.flight.vehicle_type,
                                  speed_ms=route.uav.speed_ms, path=path, sortie=route.sortie))
    speeds = {route.uav.speed_ms for route in plan.routes}
    return ExportMission(title=title, base=to_wgs84(plan.base), routes=tuple(routes),
                         area_rings=area_rings(area, to_wgs84) if area is not None else (),
                         trigger_distance_m=trigger_distance_m,
                         cruise_speed_ms=speeds.pop() if len(speeds) == 1 else None)
