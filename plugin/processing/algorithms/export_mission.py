"""``uavcoverage:exportmission``: one autopilot mission file per UAV (QGroundControl .plan, MAVLink
.waypoints)."""

import os
from typing import ClassVar

from qgis.core import (
    QgsProcessingOutputNumber,
    QgsProcessingParameterFolderDestination,
)

from ...core.export import mission_file_name, write_mavlink_waypoints, write_qgc_plan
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
    summary = tr_noop("Writes one mission per UAV for the ground station: QGroundControl .plan (take-off, a "
                      "waypoint at each row end, the camera triggering by distance along each row, return to "
                      "launch) and/or MAVLink .waypoints (QGC WPL 110, read by Mission Planner and "
                      "QGroundControl). Files are named <layer>_uav<k>.plan / .waypoints.")
    method = tr_noop("Each UAV's mission is, in order: MAV_CMD_NAV_TAKEOFF (22) from the base to the flight "
                     "altitude; for each row in flight order, MAV_CMD_NAV_WAYPOINT (16) at its start, "
                     "MAV_CMD_DO_SET_CAM_TRIGG_DIST (206) with the plan's photo spacing, a waypoint at its "
                     "end and 206 with 0 (camera off); MAV_CMD_NAV_RETURN_TO_LAUNCH (20). Altitudes are "
                     "relative to the launch point (MAV_FRAME_GLOBAL_RELATIVE_ALT). Rows are single "
                     "waypoints, never a survey item, so the ground station does not lay out a grid of its "
                     "own. The .plan is for a fixed-wing ArduPilot vehicle (the paper's platform) cruising "
                     "at the plan's speed. Without a photo spacing (no sensor height at planning) the "
                     "camera items are left out.")
    group_id = "export"
    keywords: ClassVar[tuple[str, ...]] = ("QGroundControl", "MAVLink", "ArduPilot", "Mission Planner",
                                           tr_noop("waypoints"), tr_noop("autopilot"), tr_noop("export"))
    requirements = ()

    def initAlgorithm(self, config=None):
        add_plan_layer_parameters(self)
        self.add(NamedEnumParameter("FORMAT", tr("File format"), [
            tr("QGroundControl plan (.plan)"), tr("MAVLink waypoints (.waypoints)"),
            tr("Both")], tuple(FORMATS), defaultValue=2),
            tr("Which files to write for each UAV: a QGroundControl .plan, a MAVLink .waypoints file "
               "(QGC WPL 110, read by Mission Planner and QGroundControl), or both (the default)."))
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
        count = 0
        for route in mission.routes:
            for ext in FORMATS[enum_name(self, parameters, "FORMAT")]:
                path = os.path.join(folder, mission_file_name(mission.title, route, ext))
                WRITERS[ext](mission, route, path)
                count += 1
                feedback.pushInfo(path)
        return {"OUTPUT_FOLDER": folder, "FILE_COUNT": count}
