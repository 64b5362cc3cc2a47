"""The fleet and solver parameters of ``planmission`` and how they become a core Fleet/SolveOptions."""

from qgis.core import (
    QgsProcessingParameterBoolean,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterNumber,
)

from ..core.choices import BALANCING, FORMULATIONS, MILP_SOLVERS
from ..core.errors import PlanningError
from ..core.i18n import tr
from ..core.mission.fleet import Fleet, Uav
from ..core.units import seconds
from .compat import NUMBER_DOUBLE, NUMBER_INTEGER, SOURCE_TABLE
from .named_enum import NamedEnumParameter

FLEET_COLUMNS = ("name", "speed_ms", "max_flight_min")


def add_fleet_parameters(alg) -> None:
    alg.add(QgsProcessingParameterNumber("MAX_UAVS", tr("UAVs available (M)"), NUMBER_INTEGER, 4, minValue=1),
            tr("How many UAVs can be launched at most. The optimiser chooses how many to use (eqs. 15–16): "
               "with few operators, launching more can make the mission longer."))
    alg.add(QgsProcessingParameterNumber("OPERATORS", tr("Operators (O)"), NUMBER_INTEGER, 1, minValue=1),
            tr("People preparing and launching UAVs at the same time. UAV k takes off after "
               "t_s·ceil(k/O) (eq. 7)."))
    alg.add(QgsProcessingParameterNumber("SETUP_TIME", tr("Setup time per UAV (min)"), NUMBER_DOUBLE, 4.0,
                                         minValue=0.0),
            tr("Minutes one operator needs to prepare and launch one UAV (batteries, GPS fix, launch): t_s."))
    alg.add(QgsProcessingParameterNumber("MAX_FLIGHT_TIME", tr("Battery endurance (min)"), NUMBER_DOUBLE,
                                         30.0, minValue=0.0),
            tr("Flight minutes one battery allows (L_k, eq. 8); setup time is not counted."))
    alg.add(QgsProcessingParameterNumber("SPEED", tr("Flight speed (m/s)"), NUMBER_DOUBLE, 15.0,
                                         minValue=0.0),
            tr("Ground speed of every UAV along rows and transits, metres per second."))
    alg.add(QgsProcessingParameterFeatureSource("FLEET", tr("Fleet table"), [SOURCE_TABLE], optional=True),
            tr("Optional table, one row per UAV in launch order, with columns name, speed_ms and "
               "max_flight_min. When given it replaces UAVs available, speed and battery endurance."))
    alg.add(QgsProcessingParameterBoolean("AVOID_DIAGONALS", tr("Avoid crossing the area between rows"),
                                          True),
            tr("Constraints 13–14: after a row, a UAV goes on to a row end on the same side (or home), never "
               "diagonally across the area, so photos are all taken flying along rows."))
    alg.add(NamedEnumParameter("BALANCING", tr("Route balancing"), [
        tr("Iterative: every UAV's route optimal (the paper's second strategy)"),
        tr("None: only the longest route is optimised"),
        tr("Weighted: mission time + ρ·(UAVs used)"),
        tr("Weighted: mission time + ρ·(mean UAV time)")], BALANCING, defaultValue=0),
            tr("Iterative fixes the longest route, removes its UAV and rows and solves again for the rest, "
               "so no UAV flies useless detours (§3.2). The weighted objectives are the paper's first "
               "strategy."))
    alg.add(NamedEnumParameter("FORMULATION", tr("MILP formulation"), [
        tr("Strong: fast plan, exact set partitioning, proven bounds (default)"),
        tr("Paper: eqs. 5–16 exactly as published")], FORMULATIONS, defaultValue=0),
            tr("Strong starts from a fast constructive plan improved by local search and a lower bound from "
               "the setup and work structure, then lists every set of rows a UAV could fly in a better plan, "
               "each with its quickest tour, and picks one set per UAV: that proves the optimum. When the "
               "sets are too many it re-solves the latest UAV's rows with its neighbours', searches on, and "
               "solves a model where each row is one cluster with a direction choice; on the largest surveys "
               "the local search takes all the time left. It never returns a plan worse than its fast one. "
               "Paper solves the routing model exactly as Avellar et al. write it, which proves only small "
               "missions."), advanced=True)
    alg.add(NamedEnumParameter("SOLVER", tr("MILP solver"), ["HiGHS", "CBC"], MILP_SOLVERS, defaultValue=0),
            tr("HiGHS (highspy) runs inside QGIS; CBC is the solver bundled with PuLP."), advanced=True)
    alg.add(QgsProcessingParameterNumber("TIME_LIMIT", tr("Solver time limit (s)"), NUMBER_DOUBLE, 60.0,
                                         minValue=1.0),
            tr("Seconds for the whole optimisation. A plan stopped by the limit is the best one found, "
               "reported with its status and gap, never called optimal."), advanced=True)
    alg.add(QgsProcessingParameterNumber("MIP_GAP", tr("Accepted optimality gap (%)"), NUMBER_DOUBLE, 0.0,
                                         minValue=0.0, maxValue=100.0),
            tr("Stop when the plan is proven within this percentage of the best possible mission time."),
            advanced=True)



def read_fleet_table(source) -> tuple[Uav, ...]:
    names = [field.name() for field in source.fields()]
    absent = [column for column in FLEET_COLUMNS if column not in names]
    if absent:
        raise PlanningError(tr("FLEET lacks the column(s) {columns}; it needs name, speed_ms and "
                               "max_flight_min.").format(columns=", ".join(absent)), "FLEET")
    uavs = []
    for number, feature in enumerate(source.getFeatures(), start=1):
        name, speed, battery_min = (feature[column] for column in FLEET_COLUMNS)
        try:
            uavs.append(Uav(str(name) if name not in (None, "") else f"UAV {number}", float(speed),
                            seconds(battery_min)))
        except (TypeError, ValueError):
            raise PlanningError(tr("FLEET row {row}: speed_ms and max_flight_min must be numbers.").format(
                row=number), "FLEET") from None
    if not uavs:
        raise PlanningError(tr("FLEET is empty: give one row per UAV, or leave it out to use UAVs available, "
                               "speed and battery endurance."), "FLEET")
    return tuple(uavs)


def read_fleet(alg, parameters, context) -> Fleet:
    operators = alg.parameterAsInt(parameters, "OPERATORS", context)
    setup_s = seconds(alg.parameterAsDouble(parameters, "SETUP_TIME", context))
    table = alg.parameterAsSource(parameters, "FLEET", context) if parameters.get("FLEET") else None
    if table is not None:
        return Fleet(read_fleet_table(table), operators, setup_s)
    return Fleet.uniform(alg.parameterAsInt(parameters, "MAX_UAVS", context),
                         alg.parameterAsDouble(parameters, "SPEED", context),
                         seconds(alg.parameterAsDouble(parameters, "MAX_FLIGHT_TIME", context)),
                         operators, setup_s)
