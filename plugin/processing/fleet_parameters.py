"""The fleet and solver parameters of ``planmission`` and how they become a core Fleet/SolveOptions."""

import math
from dataclasses import replace

from qgis.core import (
    QgsProcessingParameterBoolean,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterNumber,
)

from ..core.choices import BALANCING, FORMULATIONS, MILP_SOLVERS
from ..core.errors import PlanningError
from ..core.flight.vehicle import PAPER_MODEL
from ..core.i18n import tr
from ..core.mission.fleet import Fleet, Uav
from ..core.units import seconds
from .compat import NUMBER_DOUBLE, NUMBER_INTEGER, SOURCE_TABLE
from .flight_parameters import flight_model, reserve_fraction, vehicle_type_of
from .named_enum import NamedEnumParameter, enum_name

FLEET_COLUMNS = ("name", "speed_ms", "max_flight_min")
MAX_FLEET = 100
"""The most UAVs one plan takes (MAX_UAVS, FLEET rows): far beyond any crew, and a plan stays quick."""
VEHICLE_COLUMN = "vehicle_type"
"""Optional FLEET column: fixed_wing or multirotor per UAV (VEHICLE_TYPE where absent or empty)."""
BATTERIES_COLUMN = "batteries"
"""Optional FLEET column: charged batteries per UAV (BATTERIES where absent or empty)."""
MAX_BATTERIES = 50
MAX_CHARGERS = 100


def _empty(cell) -> bool:
    return cell in (None, "") or str(cell) == "NULL"


def _battery_count(cell, row: int) -> int:
    """A FLEET row's batteries: a whole number from 1 to :data:`MAX_BATTERIES`, else a clear refusal."""
    try:
        count = float(cell)
    except (TypeError, ValueError):
        count = math.nan
    if not (count.is_integer() and 1 <= count <= MAX_BATTERIES):
        raise PlanningError(tr("FLEET row {row}: batteries must be a whole number from 1 to {limit}, got "
                               "{value}.").format(row=row, limit=MAX_BATTERIES, value=cell), "FLEET")
    return int(count)


def add_fleet_parameters(alg) -> None:
    alg.add(QgsProcessingParameterNumber("MAX_UAVS", tr("UAVs available (M)"), NUMBER_INTEGER, 4, minValue=1,
                                         maxValue=MAX_FLEET),
            tr("How many UAVs you have ready for this mission. The plan decides how many of them to launch: "
               "with few operators, launching more can make the mission longer, because each extra UAV "
               "waits for its setup. Typical: 2–4 (the default is 4)."))
    alg.add(QgsProcessingParameterNumber("OPERATORS", tr("Operators (O)"), NUMBER_INTEGER, 1, minValue=1),
            tr("How many people prepare and launch UAVs at the same time, each one UAV at a time. With one "
               "operator the UAVs take off one setup time apart; with two, two at a time. Typical: 1–2 (the "
               "default is 1)."))
    alg.add(QgsProcessingParameterNumber("SETUP_TIME", tr("Setup time per UAV (min)"), NUMBER_DOUBLE, 4.0,
                                         minValue=0.0),
            tr("Minutes one operator needs to get one UAV into the air: battery, pre-flight checks, GPS fix, "
               "launch. Typical: 3–10 min (the default is 4 min)."))
    alg.add(QgsProcessingParameterNumber("MAX_FLIGHT_TIME", tr("Battery endurance (min)"), NUMBER_DOUBLE,
                                         30.0, minValue=0.0),
            tr("Minutes of flight one full battery gives, from take-off to landing; time on the ground is "
               "not counted. BATTERY_RESERVE is kept back from it: no route is planned longer than the rest. "
               "Typical: "
               "20–30 min for a multirotor (the default is 30 min), 45–90 min for a fixed wing."))
    add_battery_parameters(alg)
    alg.add(QgsProcessingParameterNumber("SPEED", tr("Flight speed (m/s)"), NUMBER_DOUBLE, 15.0,
                                         minValue=0.0),
            tr("Ground speed of every UAV along the rows and between them, in metres per second; keep it "
               "slow enough for sharp photos at your shutter speed. Typical: 5–12 m/s for a multirotor, "
               "15–20 m/s for a small fixed wing (the default is 15 m/s)."))
    alg.add(QgsProcessingParameterFeatureSource("FLEET", tr("Fleet table"), [SOURCE_TABLE], optional=True),
            tr("Optional table for a mixed fleet, one row per UAV, with columns name, speed_ms (m/s) and "
               "max_flight_min (minutes of battery) and, optionally, vehicle_type (fixed_wing or "
               "multirotor) and batteries (charged batteries for that UAV), e.g. a CSV file of your "
               "aircraft. When given it replaces UAVs available, flight speed and battery endurance (and "
               "VEHICLE_TYPE and BATTERIES where the column is filled); each UAV's turn radius and lead-in "
               "follow from its own speed. The plan chooses the launch order itself: sorting the table "
               "differently gives the same plan."))
    alg.add(QgsProcessingParameterBoolean("AVOID_DIAGONALS", tr("Avoid crossing the area between rows"),
                                          True),
            tr("After each row the UAV turns to a row end on the same side of the area (or flies home), "
               "never diagonally across it, so every photo is taken flying along a row and there are no "
               "sharp turns. Typical: on (the default); off can shorten the mission a little."))
    alg.add(NamedEnumParameter("BALANCING", tr("Route balancing"), [
        tr("Iterative: every UAV's route optimal (the paper's second strategy)"),
        tr("None: only the longest route is optimised"),
        tr("Weighted: mission time + ρ·(UAVs used)"),
        tr("Weighted: mission time + ρ·(mean UAV time)")], BALANCING, defaultValue=0),
            tr("How the routes that do not set the mission time are tidied. Iterative (the default, right "
               "for most missions): once the longest route is fixed the others are planned again, so no UAV "
               "flies needless detours. None: only the longest route is optimised, the quickest to compute. "
               "Weighted: the mission time plus a penalty on the UAVs used or on their mean time."))
    alg.add(NamedEnumParameter("FORMULATION", tr("MILP formulation"), [
        tr("Strong: fast plan, exact set partitioning, proven bounds (default)"),
        tr("Paper: eqs. 5–16 exactly as published")], FORMULATIONS, defaultValue=0),
            tr("How the optimiser models the mission. Strong (the default): a good plan within seconds, "
               "then proof of how close it is to the best possible; usually it proves the best plan outright "
               "up to about 20 rows, and it never returns a plan worse than its first one. Paper: the model "
               "exactly as Avellar et al. publish it, for comparison; within the time limit it proves only "
               "small missions."), advanced=True)
    alg.add(NamedEnumParameter("SOLVER", tr("MILP solver"), ["HiGHS", "CBC"], MILP_SOLVERS, defaultValue=0),
            tr("The optimisation engine. HiGHS (the default, from the highspy package) runs inside QGIS; CBC "
               "is the solver that comes with PuLP, for where highspy is not installed."), advanced=True)
    alg.add(QgsProcessingParameterNumber("TIME_LIMIT", tr("Solver time limit (s)"), NUMBER_DOUBLE, 60.0,
                                         minValue=1.0),
            tr("Seconds the optimiser may spend on the whole plan. A plan stopped by the limit is the best "
               "one found, reported with its status and gap, never called optimal. Typical: 30–120 s (the "
               "default is 60 s); more for large surveys."), advanced=True)
    alg.add(QgsProcessingParameterNumber("MIP_GAP", tr("Accepted optimality gap (%)"), NUMBER_DOUBLE, 0.0,
                                         minValue=0.0, maxValue=100.0),
            tr("Stop as soon as the plan is proven within this percentage of the best possible mission "
               "time. Typical: 0 % (the default: search until optimal or out of time); 1–5 % to finish "
               "large surveys sooner."), advanced=True)


def add_battery_parameters(alg) -> None:
    """BATTERIES, SWAP_TIME, CHARGERS and CHARGE_TIME (issue 17): several sorties per UAV."""
    alg.add(QgsProcessingParameterNumber("BATTERIES", tr("Charged batteries per UAV"), NUMBER_INTEGER, 1,
                                         minValue=1, maxValue=MAX_BATTERIES),
            tr("How many charged batteries each UAV has at the base. With more than one, a UAV may land, "
               "have its battery swapped by an operator and fly again (a new sortie), as crews fly large "
               "fields; the plan chooses how many sorties each UAV flies, which rows each sortie covers and "
               "who swaps when. Typical: 1 (the default: one flight per UAV, the paper's problem) to 6."))
    alg.add(QgsProcessingParameterNumber("SWAP_TIME", tr("Battery swap time (min)"), NUMBER_DOUBLE, 3.0,
                                         minValue=0.0),
            tr("Minutes one operator needs, after a UAV has landed, to check it, swap its battery and "
               "launch it again. Only used when UAVs fly more than one sortie. Typical: 2–5 min (the "
               "default is 3 min)."))
    alg.add(QgsProcessingParameterNumber("CHARGERS", tr("Field chargers"), NUMBER_INTEGER, 0, minValue=0,
                                         maxValue=MAX_CHARGERS),
            tr("Chargers at the base, each charging one battery at a time: a spent battery goes on a charger "
               "when it comes out of its UAV and can fly again once charged, so a UAV may fly more sorties "
               "than it has batteries. 0 (the default): no charging in the field."), advanced=True)
    alg.add(QgsProcessingParameterNumber("CHARGE_TIME", tr("Charge time (min)"), NUMBER_DOUBLE, 60.0,
                                         minValue=0.0),
            tr("Minutes a charger needs to charge one spent battery. Only used with CHARGERS. Typical: "
               "45–90 min (the default is 60 min)."), advanced=True)


def read_fleet_table(source, flight, batteries: int = 1) -> tuple[Uav, ...]:
    """The FLEET rows as UAVs; ``flight(vehicle_type or None, speed)`` gives each its flight model."""
    names = [field.name() for field in source.fields()]
    absent = [column for column in FLEET_COLUMNS if column not in names]
    if absent:
        raise PlanningError(tr("FLEET lacks the column(s) {columns}; it needs name, speed_ms and "
                               "max_flight_min.").format(columns=", ".join(absent)), "FLEET")
    typed, counted = VEHICLE_COLUMN in names, BATTERIES_COLUMN in names
    uavs = []
    for number, feature in enumerate(source.getFeatures(), start=1):
        name, speed, battery_min = (feature[column] for column in FLEET_COLUMNS)
        cell = feature[VEHICLE_COLUMN] if typed else None
        vehicle = None if _empty(cell) else vehicle_type_of(cell, number)
        count = batteries if not counted or _empty(feature[BATTERIES_COLUMN]) else \
            _battery_count(feature[BATTERIES_COLUMN], number)
        try:
            speed_ms, battery_s = float(speed), seconds(battery_min)
        except (TypeError, ValueError):
            raise PlanningError(tr("FLEET row {row}: speed_ms and max_flight_min must be numbers.").format(
                row=number), "FLEET") from None
        uavs.append(Uav(str(name) if name not in (None, "") else f"UAV {number}", speed_ms, battery_s,
                        *flight(vehicle, speed_ms), batteries=count))
    if not uavs:
        raise PlanningError(tr("FLEET is empty: give one row per UAV, or leave it out to use UAVs available, "
                               "speed and battery endurance."), "FLEET")
    if len(uavs) > MAX_FLEET:
        raise PlanningError(tr("FLEET has {count} rows; one plan takes at most {limit} UAVs.").format(
            count=len(uavs), limit=MAX_FLEET), "FLEET")
    return tuple(uavs)


def read_fleet(alg, parameters, context, altitude_m: float, layer_step_m: float = 0.0,
               launch_interval_s: float = 0.0, transit_layers: bool = False) -> Fleet:
    """The fleet, each UAV with its flight model and the battery reserve. Each has its own layer (issue 16):
    UAV k (in table order) flies at ``altitude_m + (k − 1)·layer_step_m``, or, with ``transit_layers``, its
    rows at ``altitude_m`` and its transits at ``altitude_m + k·layer_step_m``."""
    operators = alg.parameterAsInt(parameters, "OPERATORS", context)
    setup_s = seconds(alg.parameterAsDouble(parameters, "SETUP_TIME", context))
    reserve = reserve_fraction(alg, parameters, context)
    default_type = enum_name(alg, parameters, "VEHICLE_TYPE")

    def flight(vehicle_type, speed_ms):
        if not (speed_ms > 0):
            return PAPER_MODEL, reserve  # the fleet's own check names the speed
        return flight_model(alg, parameters, context, vehicle_type or default_type, speed_ms,
                            altitude_m), reserve

    batteries = alg.parameterAsInt(parameters, "BATTERIES", context)
    table = alg.parameterAsSource(parameters, "FLEET", context) if parameters.get("FLEET") else None
    if table is not None:
        uavs = read_fleet_table(table, flight, batteries)
    else:
        speed = alg.parameterAsDouble(parameters, "SPEED", context)
        uavs = Fleet.uniform(alg.parameterAsInt(parameters, "MAX_UAVS", context), speed,
                             seconds(alg.parameterAsDouble(parameters, "MAX_FLIGHT_TIME", context)),
                             operators, setup_s, *flight(None, speed), batteries=batteries).uavs
    if transit_layers:
        layered = tuple(replace(uav, flight=replace(uav.flight, altitude_m=altitude_m,
                                                    transit_altitude_m=altitude_m + (k + 1) * layer_step_m))
                        for k, uav in enumerate(uavs))
    else:
        layered = tuple(replace(uav, flight=replace(uav.flight, altitude_m=altitude_m + k * layer_step_m))
                        for k, uav in enumerate(uavs))
    chargers = alg.parameterAsInt(parameters, "CHARGERS", context)
    return Fleet(layered, operators, setup_s, launch_interval_s,
                 seconds(alg.parameterAsDouble(parameters, "SWAP_TIME", context)), chargers,
                 seconds(alg.parameterAsDouble(parameters, "CHARGE_TIME", context)) if chargers else 0.0)
