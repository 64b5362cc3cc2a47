"""``uavcoverage:planmission``: rows (eqs. 1–4), then the routing MILP (eqs. 5–16), then layers.

The main job of the plugin. Work happens in the core; this file reads parameters, hands the core
plain values in a local metric frame, and writes the plan back in the layer's CRS. Nothing is
written until the plan exists and has passed the independent check, so a failure never leaves a
half-written output.
"""

import math
from typing import ClassVar

from qgis.core import (
    QgsProcessingException,
    QgsProcessingOutputNumber,
    QgsProcessingOutputString,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterPoint,
)

from ...core.export import write_kml
from ...core.i18n import tr, tr_noop
from ...core.units import minutes
from ...dependencies import GEOMETRY, SOLVERS
from .. import engine
from ..base import FeedbackProgress, UavAlgorithm
from ..compat import (
    SOURCE_LINE,
    SOURCE_POINT,
    SOURCE_TABLE,
)
from ..coverage_outputs import add_coverage_outputs, write_uncovered
from ..fleet_parameters import add_fleet_parameters, read_fleet
from ..flight_parameters import add_flight_parameters, ignored_by_paper, paper_flight
from ..named_enum import enum_name
from ..plan_outputs import (
    add_position_parameters,
    report_plan,
    report_spacing,
    write_conflicts,
    write_plan_layers,
    write_positions,
    write_schedule,
)
from ..qgis_io import point_refusal
from ..row_parameters import add_photo_outputs, add_row_parameters, compute_rows, photo_outputs
from ..separation_parameters import (
    add_separation_parameters,
    launch_interval,
    layers,
    report_layers,
    separation_rules,
)
from ..terrain_parameters import add_terrain_parameters, check_terrain, with_altitude_reference


class PlanMissionAlgorithm(UavAlgorithm):
    algorithm_id = "planmission"
    title = tr_noop("Plan multi-UAV coverage mission")
    summary = tr_noop(
        "Plans a minimum-time coverage mission for a team of camera UAVs: lays out the rows the camera "
        "needs, then decides how many UAVs to launch and which rows each flies, in which order and "
        "direction, so that the last UAV lands as early as possible, counting that each operator prepares "
        "one UAV at a time and that no flight outlasts its battery (less its reserve). Every time counts "
        "how the aircraft flies: a fixed wing's turns and lead-ins, a multirotor's stops, the take-off "
        "climb and the landing (FLIGHT_MODEL Paper times straight lines, as the paper). Writes the routes, "
        "the waypoints with their times from mission start, the rows with the UAV that flies them and, "
        "optionally, the crew's schedule and a KML for Google Earth; 'Export plan to autopilot mission "
        "files' turns the routes into missions for the ground station. With BATTERIES above 1 (or field "
        "CHARGERS) a UAV may land, have its battery swapped and fly again: the plan then chooses the "
        "sorties, who swaps when and the launch order too.")
    method = tr_noop(
        "Avellar et al. 2015. The rows are those of 'Compute coverage rows' (eqs. 1–4); the routing MILP "
        "of eqs. 5–16 runs on a graph whose node 1 is the base and whose row i joins nodes 2i and 2i + 1. "
        "It minimises the mission time, the latest landing max_k T_k (eqs. 5–6), over the M UAVs "
        "available; UAV k takes off after the cumulative setup d_k = t_s·ceil(k/O) (eq. 7), t_s the setup "
        "time and O the operators; its flight stays within its battery L_k (eq. 8); each row is flown "
        "whole, by one UAV (eqs. 9–12); AVOID_DIAGONALS adds constraints 13–14, and the optimiser chooses "
        "how many UAVs fly (eqs. 15–16). Balancing Iterative is the paper's second strategy (§3.2): fix "
        "the longest route, remove its UAV and rows, solve again for the rest; Weighted, its first, adds "
        "ρ·m or ρ·mean(T_k) to the objective. FORMULATION Strong starts from a constructive plan improved "
        "by local search and a lower bound from the setup and work structure, lists every set of rows a "
        "UAV could fly in a better plan, each with its quickest (Held–Karp) tour, and picks one set per UAV "
        "by set partitioning, which proves the optimum; when the sets are too many it raises the bound with "
        "a linear relaxation over tours (column generation, each tour priced by a dynamic programme over "
        "rows and directions), branches on that relaxation up to 40 rows (eq. 52), re-solves the latest "
        "UAV's rows with its neighbours' and solves a model in which each row is one cluster with a "
        "direction choice, or searches on. It plans for the landing slots (the k-th UAV launched lands "
        "by the mission time less (k − 1)·LANDING_INTERVAL, eq. 53) and its bound counts them for any "
        "landing order (eqs. 55, 57); conflict delays, and the landings of several sorties, come after the "
        "routing, so the gap then includes what they cost. Paper solves "
        "eqs. 5–16 as published. Several sorties per UAV "
        "(issue 17, eqs. 29–39, 50–51 in the README): each sortie a tour within the battery (eq. 29), a "
        "setup "
        "before a UAV's first and a swap of SWAP_TIME before each later one, one task at a time per "
        "operator (eqs. 30–32), batteries and chargers (eqs. 33–34), the last landing minimised (eq. 35); "
        "solved by cutting the rows into sorties strip after strip, local search and ruin-and-recreate "
        "over sorties and the crew's task list, with a lower bound from the work, the operators and the "
        "rows' indivisibility (eqs. 36–39) and from an LP covering the rows by sorties (eqs. 50–51), and "
        "an exact search for jobs of up to 12 rows. Every plan is checked by an independent validator "
        "before anything is written.")
    keywords: ClassVar[tuple[str, ...]] = (tr_noop("coverage"), tr_noop("rows"), tr_noop("routing"),
                                           tr_noop("multi-UAV"), tr_noop("fleet"), tr_noop("schedule"),
                                           tr_noop("optimisation"), "MILP", tr_noop("search and rescue"),
                                           tr_noop("agriculture"))
    requirements = GEOMETRY + SOLVERS
    styles: ClassVar[dict[str, str]] = {"OUTPUT_ROUTES": "routes", "OUTPUT_WAYPOINTS": "waypoints",
                                        "OUTPUT_ROWS": "planned_rows", "OUTPUT_POSITIONS": "positions"}

    def initAlgorithm(self, config=None):
        add_row_parameters(self)
        self.add(QgsProcessingParameterPoint("BASE", tr("Launch point (base)")),
                 tr("Where the UAVs take off and land: click it on the map or type 'x,y [EPSG:code]'. Put it "
                    "where the crew really stands: every flight starts and ends there, so the way to the "
                    "area and back counts in the mission time and the battery."))
        add_fleet_parameters(self)
        add_flight_parameters(self)
        add_separation_parameters(self)
        add_terrain_parameters(self)  # issue 18: DEM, TERRAIN_MODE, TERRAIN_SPACING, MIN_CLEARANCE
        self.add(QgsProcessingParameterFeatureSink("OUTPUT_ROUTES", tr("UAV routes"), SOURCE_LINE),
                 tr("Where to save the routes: one 3-D line per sortie (per launched UAV when each flies "
                    "once), the path it flies from take-off to landing (climb, turns, lead-ins, rows, "
                    "approach; heights above the base, or above sea level with a DEM), with its UAV's "
                    "launch order, the sortie, name, setup, take-off, flight and landing minutes from "
                    "mission start, length in metres, rows, battery use (percent of the full endurance), "
                    "vehicle type, speed, turn radius and reserve."))
        self.add(QgsProcessingParameterFeatureSink("OUTPUT_WAYPOINTS", tr("Waypoints"), SOURCE_POINT),
                 tr("Where to save the waypoints of each sortie's mission, in flight order: UAV, sortie, "
                    "sequence (from 1 in each sortie), kind "
                    "(base; climb, end of a fixed wing's take-off climb; lead_in, start of the straight run "
                    "before a row; row_start, camera on; terrain, along a terrain-following row; row_end, "
                    "camera off; lead_out, end of the run after it; approach, start of a fixed wing's "
                    "landing descent), row, height above the base in metres (the points' Z: above sea "
                    "level with a DEM) and minutes from mission start."))
        self.add(QgsProcessingParameterFeatureSink("OUTPUT_ROWS", tr("Planned rows"), SOURCE_LINE),
                 tr("Where to save the rows with the UAV and the sortie that fly each, its place in that "
                    "sortie and the direction flown (forward: from node_a to node_b)."))
        self.add(QgsProcessingParameterFeatureSink("OUTPUT_SCHEDULE", tr("Crew schedule"), SOURCE_TABLE,
                                                   optional=True),
                 tr("Optional table for the crew, one row per task in time order: start and end (minutes "
                    "from mission start), the task (setup, swap, charge, takeoff, landing), the operator "
                    "who does it (setups and swaps; empty otherwise), the UAV by launch order and name, the "
                    "sortie, the battery it flies and, for a charge, the charger."))
        self.add(QgsProcessingParameterFeatureSink("OUTPUT_CONFLICTS", tr("Conflicts"), SOURCE_POINT,
                                                   optional=True),
                 tr("Optional: where two UAVs of the plan come closer than SEPARATION while less than "
                    "ALTITUDE_STEP apart in height, one point per conflict (midway between them at their "
                    "closest), with the two UAVs, from when to when (minutes from mission start), their "
                    "distance and heights. Empty when the plan is safe."))
        self.add(QgsProcessingParameterFileDestination("OUTPUT_KML", tr("KML for Google Earth"),
                                                       tr("KML files (*.kml);;KMZ files (*.kmz)"),
                                                       optional=True, createByDefault=False),
                 tr("Optional: also write the plan for Google Earth, as KML, or KMZ when the name ends in "
                    ".kmz, as 'Export plan to KML (Google Earth)' does."))
        # Issue 16, point 6: POSITION_STEP, MISSION_START and OUTPUT_POSITIONS (plan_outputs.py).
        add_position_parameters(self)
        self.addOutput(QgsProcessingOutputNumber("MISSION_TIME", tr("Mission time (min)")))
        self.addOutput(QgsProcessingOutputNumber("UAVS_USED", tr("UAVs launched")))
        self.addOutput(QgsProcessingOutputString("SOLVER_STATUS", tr("Solver status")))
        self.addOutput(QgsProcessingOutputNumber("GAP", tr("Optimality gap (%)")))
        self.addOutput(QgsProcessingOutputNumber("LOWER_BOUND",
                                                 tr("Proven lower bound on the mission time (min)")))
        add_photo_outputs(self, speed_known=True)
        add_coverage_outputs(self)
        self.addOutput(QgsProcessingOutputNumber("MIN_SEPARATION", tr(
            "Least distance between two UAVs in one altitude band (m)")))

    def checkParameterValues(self, parameters, context):
        """Besides the shared checks: BASE must be a place on Earth, before anything is written."""
        ok, message = super().checkParameterValues(parameters, context)
        if not ok:
            return ok, message
        refusal = self.base_refusal(parameters, context)
        return (False, refusal) if refusal else (True, message)

    def base_refusal(self, parameters, context) -> "str | None":
        """BASE with finite coordinates inside the valid range of its CRS (INPUT's when it names none)."""
        if parameters.get("BASE") in (None, ""):
            return None
        crs = self.parameterAsPointCrs(parameters, "BASE", context)
        if not crs.isValid():
            source = self.parameterAsSource(parameters, "INPUT", context)
            crs = source.sourceCrs() if source is not None else crs
        point = self.parameterAsPoint(parameters, "BASE", context, crs)
        return point_refusal(point, crs, "BASE", self.parameterDefinition("BASE").description())

    def solve_options(self, parameters, context):
        solver = enum_name(self, parameters, "SOLVER")
        if solver not in engine.backends.available_solvers():
            raise QgsProcessingException(tr("SOLVER: {solver} is not available here; choose CBC, or install "
                                            "highspy for HiGHS.").format(solver=solver))
        return engine.planner.SolveOptions(
            avoid_diagonals=self.parameterAsBool(parameters, "AVOID_DIAGONALS", context),
            balancing=enum_name(self, parameters, "BALANCING"),
            solver=solver,
            time_limit_s=self.parameterAsDouble(parameters, "TIME_LIMIT", context),
            mip_gap=self.parameterAsDouble(parameters, "MIP_GAP", context) / 100.0,
            formulation=enum_name(self, parameters, "FORMULATION"),
        )

    def execute(self, parameters, context, feedback):
        feedback.pushInfo(tr("Laying out the coverage rows (eqs. 1–4)…"))
        settings, area_rows = compute_rows(self, parameters, context, feedback)
        frame, rows = area_rows.frame, area_rows.decomposition.rows
        base_point = self.parameterAsPoint(parameters, "BASE", context, area_rows.source_crs)
        base = frame.point_to_local((base_point.x(), base_point.y()))
        if not all(math.isfinite(value) for value in base):
            raise QgsProcessingException(
                tr("{label} (BASE) cannot be placed in the area's metric frame (it lands at {xy}): give a "
                   "launch point near the area, in the right CRS.").format(
                    label=self.parameterDefinition("BASE").description(), xy=base))
        paper = paper_flight(self, parameters, context)
        step, transit_only = layers(self, parameters, context, paper)
        fleet = read_fleet(self, parameters, context, settings.altitude_m, step,
                           launch_interval(self, parameters, context, paper), transit_only)
        rules = separation_rules(self, parameters, context, paper)
        photos = photo_outputs(settings, area_rows, max(uav.speed_ms for uav in fleet.uavs))
        self.report_flight_model(parameters, context, feedback, fleet)
        report_layers(feedback, settings, fleet)
        options = self.solve_options(parameters, context)
        feedback.pushInfo(tr("{rows} rows; solving the routing problem for up to {uavs} UAVs…").format(
            rows=len(rows), uavs=fleet.size))
        plan = engine.planner.plan_mission(rows, base, fleet, options, FeedbackProgress(feedback, 5.0, 95.0),
                                           separation=rules)
        check_terrain(feedback, area_rows, plan)  # issue 18: every flown line against MIN_CLEARANCE (eq. 44)
        # The KML first: write_kml leaves no file when it fails, so a failure there leaves nothing written.
        kml_path = self.parameterAsFileOutput(parameters, "OUTPUT_KML", context)
        if kml_path:
            write_kml(with_altitude_reference(engine.export_plan.mission_from_plan(
                plan, frame.point_to_wgs84, settings.altitude_m, area_rows.source_name,
                area_rows.area_local, area_rows.photo_spacing), area_rows), kml_path)
        outputs = write_plan_layers(self, parameters, context, area_rows, plan)
        outputs.update(write_schedule(self, parameters, context, plan))
        outputs.update(write_conflicts(self, parameters, context, area_rows, plan))
        outputs.update(write_positions(self, parameters, context, area_rows, plan))  # issue 16, point 6
        if kml_path:
            outputs["OUTPUT_KML"] = kml_path
        report_plan(feedback, plan)
        report_spacing(feedback, plan, rules.separation_m)
        outputs.update({
            "MISSION_TIME": minutes(plan.mission_time_s),
            "UAVS_USED": plan.uavs_used,
            "SOLVER_STATUS": plan.status,
            "GAP": None if plan.gap is None else 100.0 * plan.gap,
            "LOWER_BOUND": None if plan.lower_bound_s is None else minutes(plan.lower_bound_s),
            "MIN_SEPARATION": None if plan.separation is None else plan.separation.min_separation_m,
        })
        outputs.update(photos)
        outputs.update(write_uncovered(self, parameters, context, area_rows, area_rows.coverage))
        return outputs

    def report_flight_model(self, parameters, context, feedback, fleet) -> None:
        """Say in the log how the flights are timed, and which given parameters the paper's model ignores."""
        if paper_flight(self, parameters, context):
            feedback.pushInfo(tr("Flight model: the paper's (straight lines between row ends at one speed; "
                                 "no turns, lead-ins, climb, landing or battery reserve)."))
            ignored = ignored_by_paper(parameters)
            if ignored:
                feedback.pushWarning(tr("FLIGHT_MODEL is Paper, so {names} have no effect.").format(
                    names=", ".join(ignored)))
            return
        for uav in dict.fromkeys((uav.speed_ms, uav.flight, uav.reserve_fraction) for uav in fleet.uavs):
            speed, model, reserve = uav
            feedback.pushInfo(tr("Flight model: {vehicle} at {speed:g} m/s, turn radius {radius:.0f} m, "
                                 "lead-in {lead:.0f} m, climb {climb:g} m/s, descent {descent:g} m/s, "
                                 "battery reserve {reserve:.0f} %.").format(
                vehicle=model.vehicle_type, speed=speed, radius=model.turn_radius_m, lead=model.lead_in_m,
                climb=model.climb_rate_ms or 0, descent=model.descent_rate_ms or 0, reserve=100 * reserve))
