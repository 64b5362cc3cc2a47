"""``uavcoverage:exportmission``: one autopilot mission file per UAV (QGroundControl .plan, MAVLink
.waypoints)."""

import os
from typing import ClassVar

from qgis.core import (
    QgsProcessingOutputNumber,
    QgsProcessingParameterFolderDestination,
)

from ...core.export import mission_file_name, write_mavlink_waypoints, write_qgc_plan
from ...core.export.qgc_plan import AUTOPILOTS, PX4_LANDING_SLOPE_DEG, landing_slope_deg
from ...core.i18n import tr, tr_noop
from ..base import UavAlgorithm
from ..export_io import mission_from_layers
from ..named_enum import NamedEnumParameter, enum_name
from .export_kml import add_plan_layer_parameters

FORMATS = {"plan": ("plan",), "waypoints": ("waypoints",), "both": ("plan", "waypoints")}
"""The FORMAT options by name, and the files each writes per UAV."""
WRITERS = {"plan": write_qgc_plan, "waypoints": write_mavlink_waypoints}


class ExportMissionAlgorithm(UavAlgorithm):
    algorithm_id = "exportmission"
    title = tr_noop("Export plan to autopilot mission files")
    summary = tr_noop("Writes one mission per UAV for the ground station, flying the plan as planned: "
                      "QGroundControl .plan and/or MAVLink .waypoints (QGC WPL 110, read by Mission Planner "
                      "and QGroundControl), for ArduPilot or PX4: take-off, the planned speed, a waypoint at "
                      "each lead-in, row end and lead-out, the camera triggering by distance along each row "
                      "only, and a landing at the base (fixed-wing: along the planned approach). Files are "
                      "named <layer>_uav<k>.plan / .waypoints, or <layer>_uav<k>_s<n>.plan per sortie n when "
                      "UAVs fly several (one file per sortie, each from take-off to landing).")
    method = tr_noop("Each UAV's mission is, in order: MAV_CMD_NAV_TAKEOFF (22) from the base to the flight "
                     "altitude (ArduPilot fixed-wing: then a waypoint at the end of the planned climb; PX4 "
                     "fixed-wing: the take-off item is at the end of the climb, which sets its course); "
                     "MAV_CMD_DO_CHANGE_SPEED (178) to the plan's speed (fixed-wing airspeed, multirotor "
                     "ground speed; no wind is modelled); for each row in flight order, MAV_CMD_NAV_WAYPOINT "
                     "(16) at its lead-in when planned, a waypoint at its start, "
                     "MAV_CMD_DO_SET_CAM_TRIGG_DIST (206) with the plan's photo spacing, a waypoint at its "
                     "end, 206 with 0 (camera off), a waypoint at its lead-out when planned; then the "
                     "landing: fixed-wing MAV_CMD_DO_LAND_START (189), a waypoint at the start of the planned"
                     " approach, MAV_CMD_NAV_LAND (21) at the base; multirotor MAV_CMD_NAV_LAND at the base. "
                     "This is the landing pattern QGroundControl itself writes; DO_LAND_START carries the "
                     "approach position for PX4 and none for ArduPilot (4.2 and later), as QGroundControl "
                     "does. Altitudes are relative to the launch point (MAV_FRAME_GLOBAL_RELATIVE_ALT). Rows "
                     "are single waypoints, never a survey item, so the ground station does not lay out a "
                     "grid of its own. The .plan names the autopilot (firmwareType 3 ArduPilot, 12 PX4) and "
                     "the vehicle (vehicleType 1 fixed-wing, 2 multirotor) from the routes layer. Without a "
                     "photo spacing the camera items are left out.")
    group_id = "export"
    keywords: ClassVar[tuple[str, ...]] = ("QGroundControl", "MAVLink", "ArduPilot", "PX4", "Mission Planner",
                                           tr_noop("waypoints"), tr_noop("autopilot"), tr_noop("export"))
    requirements = ()

    def initAlgorithm(self, config=None):
        add_plan_layer_parameters(self)
        self.add(NamedEnumParameter("FORMAT", tr("File format"), [
            tr("QGroundControl plan (.plan)"), tr("MAVLink waypoints (.waypoints)"),
            tr("Both")], tuple(FORMATS), defaultValue=2),
            tr("Which files to write for each UAV: a QGroundControl .plan, a MAVLink .waypoints file "
               "(QGC WPL 110, read by Mission Planner and QGroundControl), or both (the default)."))
        self.add(NamedEnumParameter("AUTOPILOT", tr("Autopilot"), [
            tr("ArduPilot (ArduPlane, ArduCopter)"), tr("PX4")], AUTOPILOTS, defaultValue=0),
            tr("The flight controller that will fly the missions. It decides how the take-off and the "
               "landing are written: ArduPilot takes off on the heading it is launched on, so launch a "
               "fixed-wing towards the end of the planned climb (the first waypoint); PX4 climbs along the "
               "line from the launch to its take-off item, placed at the end of the planned climb. Both "
               "land a fixed-wing along the planned approach, into the landing heading of the plan. "
               "Default: ArduPilot."))
        self.add(QgsProcessingParameterFolderDestination("OUTPUT_FOLDER", tr("Output folder")),
                 tr("Folder for the mission files, one per UAV and format, named after the routes layer "
                    "(created when missing); files of the same name there are replaced."))
        self.addOutput(QgsProcessingOutputNumber("FILE_COUNT", tr("Files written")))

    def execute(self, parameters, context, feedback):
        routes = self.parameterAsSource(parameters, "ROUTES", context)
        mission = mission_from_layers(routes, self.parameterAsSource(parameters, "WAYPOINTS", context),
                                      context, routes.sourceName() if routes is not None else "")
        folder = self.parameterAsString(parameters, "OUTPUT_FOLDER", context)
        os.makedirs(folder, exist_ok=True)
        if mission.trigger_distance_m is None:
            feedback.pushWarning(tr("The routes carry no photo trigger distance (plan with the sensor height "
                                    "to get one): the files have no camera commands."))
        autopilot = enum_name(self, parameters, "AUTOPILOT")
        count = 0
        for route in mission.routes:
            slope = landing_slope_deg(route)
            if autopilot == "px4" and slope is not None and slope > PX4_LANDING_SLOPE_DEG:
                feedback.pushWarning(tr("UAV {k} glides down to land at {slope:.1f}°, steeper than PX4's "
                                        "default FW_LND_ANG of {limit:g}°: PX4 refuses such a mission on "
                                        "upload. Plan with a lower DESCENT_RATE or raise FW_LND_ANG.").format(
                    k=route.uav, slope=slope, limit=PX4_LANDING_SLOPE_DEG))
            for ext in FORMATS[enum_name(self, parameters, "FORMAT")]:
                path = os.path.join(folder, mission_file_name(mission.title, route, ext, mission.has_sorties))
                WRITERS[ext](mission, route, path, autopilot)
                count += 1
                feedback.pushInfo(path)
        return {"OUTPUT_FOLDER": folder, "FILE_COUNT": count}
