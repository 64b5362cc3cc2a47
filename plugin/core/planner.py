"""Plan a mission: explain impossible missions in words, solve the MILP of eqs. 5–16 with the
balancing of §3.2, and build the :class:`MissionPlan` (routes, waypoints, launch schedule).

Iterative balancing (§3.2, second strategy): solve; fix the route of the UAV that lands last;
remove that UAV and its rows; solve again for the other rows and UAVs, each keeping its own
setup delay; repeat until every row is assigned. Safeguards beyond the paper keep the result
as good as the first round even when the time budget cuts a later round short:

- a later round starts from the previous round's routes for its UAVs and rows; if it still
  finds nothing, or something slower, it is dropped and those previous routes are kept;
- each fixed route is re-solved alone with its own rows (a one-UAV model), so ties for the
  longest time or an unproven round cannot leave a route longer than it needs to be.

Formulations (issue 6): "strong" (the default) solves every round with
:func:`.routing.pipeline.solve_by_pipeline`, which starts from the plan of :mod:`.routing.heuristic`,
adds the bound of :mod:`.routing.bounds` and returns the best plan it knows, with its gap, whenever
nothing proves better; "paper" solves eqs. 5–16 exactly as the paper writes them
(:func:`.paper_model.solve_paper_model` without its valid inequalities). The progress bar moves as
the best plan and the bound of a round close in on each other.

The plan numbers launched UAVs 1 … m in launch order. When a balancing round leaves a UAV of
the fleet table unused while a later one flies, the later one simply launches earlier
(its setup delay is t_s·ceil(rank/O)), which only shortens the mission.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from math import ceil

import numpy as np

from .choices import BALANCING, FORMULATIONS
from .errors import InfeasibleMission, PlanningError, SolveCancelled
from .flight.legs import flight_times
from .geometry.rows import Point, Row
from .i18n import tr
from .mission.fleet import Fleet
from .mission.plan import BASE, MissionPlan, UavRoute, Waypoint
from .mission.separation import SeparationRules
from .mission.validate import validate_plan
from .plan_builder import build_sortie_plan
from .progress import NullProgress, Progress
from .routing.backends import make_solver
from .routing.budget import (
    FIRST_ROUND_SHARE,
    LATER_ROUND_SHARE,
    MIN_ROUND_S,
    POLISH_SHARE,
    ROUND_WORSE,
    SEED_SHARE,
    TOLERANCE,
    Deadline,
)
from .routing.graph import (
    BASE_NODE,
    end_node,
    least_total_flight,
    path_time,
    position_of,
    row_count,
    row_trips,
    start_node,
)
from .routing.instance import INFEASIBLE, NO_SOLUTION, OPTIMAL, TIME_LIMIT, RoutingInstance, RoutingResult
from .routing.landing import landing_offsets
from .routing.paper_model import solve_paper_model
from .routing.pipeline import PipelineSettings, solve_by_pipeline
from .sorties.search import SortieCosts, SortiePlan, canonical_slots, sweep_order
from .sorties.solve import Candidate, solve_sorties
from .units import minutes

_OBJECTIVE = {"iterative": "minmax", "none": "minmax",
              "weighted_count": "minmax+count", "weighted_mean": "minmax+mean"}
FEASIBLE = "feasible"
"""The status of a plan whose weighted objective (§3.2) is proven optimal while its mission time V is
not proven within ``mip_gap`` of its bound: a valid plan, not one proven to fly the shortest mission."""
HEARD_MISSION, HEARD_BALANCING, HEARD_NOTHING = "mission", "balancing", "nothing"
"""What a routing round's progress says (:meth:`_Problem.solve_round`): the mission's best plan and proven
bound (the first round, which fixes the mission time); the latest landing of the UAVs a later balancing
round re-plans (its plan and bound are of those UAVs only, not the mission's); nothing (one UAV's route
re-solved over its own rows)."""


@dataclass(frozen=True)
class SolveOptions:
    avoid_diagonals: bool = True
    """Eqs. 13–14: legs between rows never cross the area."""
    balancing: str = "iterative"
    """"iterative" (§3.2, second strategy), "none" (eq. 5 alone), "weighted_count" (V + ρ·m)
    or "weighted_mean" (V + ρ·mean(T_k)), the first strategy of §3.2.

    The plan's ``status`` and ``gap`` are always about the mission time V: its ``lower_bound_s`` is a
    proven bound on V (for the weighted objectives the higher of the bound of :mod:`.routing.bounds`
    and the solver's bound on V + ρ·m or V + ρ·mean(T_k) turned into one on V), never a bound on the
    weighted objective. "optimal" is said only when the objective solved is proven optimal *and* V
    is proven within ``mip_gap`` of that bound; a gap within rounding (1e-9) is then reported as 0,
    so with the default ``mip_gap`` of 0 "optimal" always comes with a gap of 0. A weighted solve
    proven optimal for its own objective whose V stays above its bound is "feasible" (:data:`FEASIBLE`):
    the best V + ρ·m is not a proof of the shortest mission. "time limit" is a plan not proven."""
    solver: str = "highs"
    """"highs" or "cbc"."""
    time_limit_s: float = 60.0
    """For the whole planning run, every balancing round included."""
    mip_gap: float = 0.0
    """Relative gap at which a solve may stop."""
    uav_count: int | None = None
    """Force the number of UAVs launched (eq. 15); None lets the planner choose."""
    formulation: str = "strong"
    """"strong" (heuristic start, bounds, the model of :mod:`.strong_model`) or "paper"
    (eqs. 5–16 as the paper writes them)."""
    seed: int = 0
    """Seed of the heuristic (:func:`.routing.heuristic.heuristic_tours`) of the "strong" formulation,
    passed on through :class:`.routing.pipeline.PipelineSettings`: the same input, options and seed give
    the same plan whenever no stage of the solve is cut short by the clock (a plan proven optimal
    early, say); another seed may give another plan, as valid. 0, the default, is the random stream
    of the releases before it was an option. No Processing parameter offers it: scripts reach it
    through the core (``plan_mission(..., SolveOptions(seed=...))``)."""


_NO_PROGRESS = NullProgress()


def plan_mission(rows: Sequence[Row], base: Point, fleet: Fleet, options: SolveOptions = SolveOptions(),
                 progress: Progress = _NO_PROGRESS, times: np.ndarray | None = None,
                 separation: SeparationRules | None = None) -> MissionPlan:
    """Plan the minimum-time coverage of ``rows`` by ``fleet`` launched from ``base`` (§3.2).

    The travel times come from each UAV's flight model (:func:`.flight.legs.flight_times`: the paper's
    straight lines for :data:`.flight.vehicle.PAPER_MODEL`); ``times`` (M, N, N) seconds replaces them
    (node numbering of :mod:`.graph`), while the line flown still comes from the geometry. ``separation``
    spaces the landings and delays take-offs until no two UAVs conflict (:mod:`.plan_builder`); the
    take-off spacing itself is the fleet's (eq. 26), priced by the optimiser. Raises
    :class:`InfeasibleMission` or :class:`PlanningError` with a message for the user, and
    :class:`SolveCancelled` when ``progress`` is cancelled.
    """
    rows = tuple(rows)
    _check_request(rows, fleet, options)
    progress.report(0.0, tr("Checking the mission"))
    modelled = times is None
    if times is None:
        times = flight_times(base, rows, fleet)
    times = np.asarray(times, dtype=float)
    if times.shape != (fleet.size, 2 * len(rows) + 1, 2 * len(rows) + 1):
        raise ValueError(f"times must be (M, N, N) with M = {fleet.size}, N = {2 * len(rows) + 1}; "
                         f"got {times.shape}")
    fleet, times = _launch_order_free(fleet, times)
    _explain_infeasible(rows, fleet, times)
    _raise_if_canceled(progress)
    budget = Deadline(options.time_limit_s)
    progress = _Monotone(progress)
    if fleet.single_sortie and fleet.one_kind:
        interval = _planned_landing_interval(options, separation)
        problem = _Problem(times, fleet, options, progress, budget, interval)
        tours, status, bound = problem.solve_paper_problem(len(rows))
        flights = {(slot, 1): tour for slot, tour in tours.items()}
        candidates = [(flights, [(slot, 1) for slot in sorted(tours)])]
    else:
        candidates, status, bound = _Problem(times, fleet, options, progress, budget).solve_sorties(rows)
    progress.report(0.95, tr("Building the plan"))
    plan, slots = _landed_soonest(rows, base, fleet, times, candidates, status, bound, separation, progress)
    plan = _honest(plan, options.mip_gap)
    _self_check(plan, slots, rows, fleet, times, modelled, separation)
    progress.report(1.0, "")
    return plan


def _landed_soonest(rows: tuple[Row, ...], base: Point, fleet: Fleet, times: np.ndarray,
                    candidates: list[Candidate], status: str, bound: float | None,
                    separation: SeparationRules | None,
                    progress: Progress) -> tuple[MissionPlan, dict[int, int]]:
    """The plan of the first candidate (flights, task list), or, with ``separation``, of the one whose last
    UAV lands first once spaced (:mod:`.plan_builder`: the spacing's cost differs from plan to plan by
    minutes, more than the routing's runners-up trail its best). A candidate that cannot be spaced is passed
    over; when none can, the first one's error is raised."""
    best: tuple[MissionPlan, dict[int, int]] | None = None
    refused: PlanningError | None = None
    for flights, order in candidates if separation is not None else candidates[:1]:
        _raise_if_canceled(progress)
        try:
            built = build_sortie_plan(rows, base, fleet, times, flights, order, status, bound, separation)
        except PlanningError as error:
            refused = refused or error
            continue
        if best is None or built[0].mission_time_s < best[0].mission_time_s:
            best = built
    if best is None:
        assert refused is not None  # nosec B101  # every candidate was refused: one error was kept
        raise refused
    return best


def _planned_landing_interval(options: SolveOptions, separation: SeparationRules | None) -> float:
    """Δ_A the routing plans for (:mod:`.routing.landing`): the landing interval of ``separation``, with the
    strong formulation (the paper's stays eqs. 5–16, its landings spaced after it as any plan's)."""
    if separation is None or options.formulation != "strong":
        return 0.0
    return separation.landing_interval_s


def _launch_order_free(fleet: Fleet, times: np.ndarray) -> tuple[Fleet, np.ndarray]:
    """A mixed fleet in the search's own order (:func:`.sorties.search.canonical_slots`), its times with it:
    the plan never depends on how the fleet table is sorted; the optimiser chooses the launch order."""
    if fleet.one_kind:
        return fleet, times
    slots = canonical_slots(fleet)
    return replace(fleet, uavs=tuple(fleet.uavs[k] for k in slots)), times[slots]


def _honest(plan: MissionPlan, mip_gap: float) -> MissionPlan:
    """``plan`` with a status that never overstates (:attr:`SolveOptions.balancing`): "optimal" kept
    only when its gap on V is within ``mip_gap`` (a gap within rounding then reads 0), else
    :data:`FEASIBLE` (a weighted objective proven optimal, V not)."""
    if plan.status != OPTIMAL or plan.gap is None:
        return plan
    if plan.gap <= TOLERANCE:
        return replace(plan, lower_bound_s=plan.mission_time_s)
    return plan if plan.gap <= mip_gap else replace(plan, status=FEASIBLE)


def _round_time(budget: Deadline, fraction: float) -> float:
    """Seconds for one balancing round: ``fraction`` of the time left, never less than
    :data:`.budget.MIN_ROUND_S`."""
    return max(budget.share_of_rest(fraction), MIN_ROUND_S)


def _check_request(rows: tuple[Row, ...], fleet: Fleet, options: SolveOptions) -> None:
    if not rows:
        raise PlanningError(tr("There are no rows to fly: check the area (INPUT) and the camera settings."),
                            "INPUT")
    if len({row.row_id for row in rows}) != len(rows):
        raise ValueError("row ids must be unique")
    make_solver(options.solver, options.time_limit_s, options.mip_gap, lambda: False)  # SOLVER, TIME_LIMIT…
    if options.formulation not in FORMULATIONS:
        raise PlanningError(tr('Unknown FORMULATION "{name}": choose strong or paper.').format(
            name=options.formulation), "FORMULATION")
    if options.balancing not in BALANCING:
        raise PlanningError(tr('Unknown BALANCING "{name}": choose iterative, none, weighted_count or '
                               'weighted_mean.').format(name=options.balancing), "BALANCING")
    count = options.uav_count  # a Python-only option (no algorithm offers it): a caller's error, not a user's
    if count is not None and not 1 <= count <= min(fleet.size, len(rows)):
        raise ValueError(f"uav_count must be from 1 to {min(fleet.size, len(rows))} (the UAVs, and the rows: "
                         f"each launched UAV flies one at least); got {count}")


def _minutes(seconds: float) -> str:
    return f"{minutes(seconds):.1f}"


def _explain_infeasible(rows: tuple[Row, ...], fleet: Fleet, times: np.ndarray) -> None:
    """Raise :class:`InfeasibleMission` when eq. 8 obviously cannot hold, before any solve."""
    batteries = np.array([uav.usable_flight_s for uav in fleet.uavs])
    longest = int(np.argmax(batteries))
    trips = np.array([row_trips(times[k]) for k in range(fleet.size)])
    for index, row in enumerate(rows):
        if np.all(trips[:, index] > batteries):
            raise InfeasibleMission(
                tr("Row {row} needs {need} min of flight (base → row → base), the longest battery allows "
                   "{battery} min. Raise MAX_FLIGHT_TIME, choose a BASE closer to the area, or a SWEEP_ANGLE "
                   "that gives shorter rows.").format(
                    row=row.row_id, need=_minutes(trips[longest, index]),
                    battery=_minutes(batteries[longest])),
                "MAX_FLIGHT_TIME")
    need = least_total_flight(times, 1)
    if fleet.chargers:
        return                                  # spent batteries are charged again: no total limit
    capacity = float(sum(uav.usable_flight_s * uav.batteries for uav in fleet.uavs))
    if need > capacity and not fleet.single_sortie:
        raise InfeasibleMission(
            tr("The rows need at least {need} min of flight in total, but the {batteries} charged batteries "
               "of the {fleet} UAVs allow {capacity} min together: raise BATTERIES (or the fleet table's "
               "batteries column), add CHARGERS, raise MAX_UAVS, or cover a smaller area.").format(
                need=_minutes(need), batteries=sum(uav.batteries for uav in fleet.uavs), fleet=fleet.size,
                capacity=_minutes(capacity)), "BATTERIES")
    if need > capacity:
        uavs = fleet.size + ceil((need - capacity) / batteries[longest])
        raise InfeasibleMission(
            tr("The rows need at least {need} min of flight in total, but the batteries of the {fleet} UAVs "
               "allow {capacity} min together: at least {uavs} UAVs would be needed, and MAX_UAVS is "
               "{fleet}. Raise MAX_UAVS or MAX_FLIGHT_TIME, give each UAV more BATTERIES to swap, or cover a "
               "smaller area.").format(
                need=_minutes(need), fleet=fleet.size, capacity=_minutes(capacity), uavs=uavs),
            "MAX_UAVS")


def _raise_if_canceled(progress: Progress) -> None:
    if progress.is_canceled():
        raise SolveCancelled()


class _Problem:
    """The mission's full travel times and setup delays, solved on subsets of UAVs and rows."""

    def __init__(self, times: np.ndarray, fleet: Fleet, options: SolveOptions, progress: _Monotone,
                 budget: Deadline, landing_interval_s: float = 0.0):
        self.times = times
        self.landing_interval_s = landing_interval_s
        self.offsets = landing_offsets(fleet.size, landing_interval_s) if landing_interval_s > 0 else None
        """o_k of eq. 53, in :attr:`delays` (None: no landing slots planned)."""
        self.delays = np.array([fleet.setup_delay(k) for k in range(1, fleet.size + 1)], dtype=float)
        if self.offsets is not None:
            self.delays = self.delays + self.offsets
        self.batteries = np.array([uav.usable_flight_s for uav in fleet.uavs], dtype=float)
        self.fleet = fleet
        self.options = options
        self.progress = progress
        self.budget = budget

    def land_time(self, slot: int, tour: tuple[int, ...]) -> float:
        """T_k of eq. 6 in full node indices."""
        return float(self.delays[slot]) + path_time(self.times[slot], tour)

    def mission_time(self, tours: dict[int, tuple[int, ...]]) -> float:
        return max(self.land_time(slot, tour) for slot, tour in tours.items())

    def solve_round(self, slots: list[int], positions: list[int], uav_count: int | None, time_limit_s: float,
                    objective: str | None = None, start: dict[int, tuple[int, ...]] | None = None,
                    heard: str = HEARD_MISSION) -> RoutingResult:
        """Solve eqs. 5–16 for these UAV slots and row positions, from ``start`` tours when given; its
        progress reported as ``heard`` says (:data:`HEARD_MISSION`).

        Tours (of ``start`` and of the result) are in the full numbering: slot k's tour at
        index k of the result, () for slots not launched or not in ``slots``.
        """
        whole = RoutingInstance(self.times, self.delays, self.batteries, self.options.avoid_diagonals,
                                landing_offsets=self.offsets, landing_interval_s=self.landing_interval_s)
        instance, nodes = whole.restricted(slots, positions, uav_count)
        initial = None
        if start is not None:
            local = {node: index for index, node in enumerate(nodes)}
            initial = tuple(tuple(local[node] for node in start.get(slot, ())) for slot in slots)
        objective = objective or _OBJECTIVE[self.options.balancing]
        share = len(positions) / row_count(self.times.shape[1])
        hook = None if heard == HEARD_NOTHING else self._progress_hook(share, heard == HEARD_BALANCING)
        if self.options.formulation == "strong":
            settings = PipelineSettings(self.options.solver, self.options.mip_gap, self.progress.is_canceled,
                                        objective, on_progress=hook, seed=self.options.seed)
            result = solve_by_pipeline(instance, settings, time_limit_s, initial_tours=initial)
        else:
            result = solve_paper_model(instance, self.options.solver, time_limit_s, self.options.mip_gap,
                                       self.progress.is_canceled, objective, initial_tours=initial,
                                       valid_inequalities=False, on_progress=hook)
        full: list[tuple[int, ...]] = [()] * self.times.shape[0]
        for slot, tour in zip(slots, result.tours):
            full[slot] = tuple(nodes[i] for i in tour)
        return RoutingResult(tuple(full), result.objective_s, result.lower_bound_s, result.status)

    def _progress_hook(self, share: float, balancing: bool = False):
        """Report a round's progress: its share of the bar filled as bound / best plan → 1; the message the
        mission's best plan and bound, or (``balancing``) the latest landing of the UAVs being balanced."""
        start = self.progress.fraction
        span = (0.95 - start) * min(max(share, 0.0), 1.0)

        def hear(best: float, bound: float) -> None:
            if not (np.isfinite(best) and np.isfinite(bound)) or best <= 0:
                return
            closed = min(max(bound / best, 0.0), 1.0)
            if balancing:
                message = tr("Balancing the other UAVs' routes: the latest of them lands at {best:.2f} min")
            else:
                message = tr("Best plan {best:.2f} min, proven bound {bound:.2f} min")
            self.progress.report(start + span * closed,
                                 message.format(best=minutes(best), bound=minutes(max(bound, 0.0))))
        return hear

    def raise_if_unsolved(self, result: RoutingResult) -> None:
        """Explain a first round that found no plan: a proven infeasibility or the time limit."""
        uav_count = self.options.uav_count
        if result.status == INFEASIBLE and uav_count is not None:
            raise InfeasibleMission(f"No plan with exactly {uav_count} UAVs (SolveOptions.uav_count) "
                                    "flies every row within the batteries.")
        if result.status == INFEASIBLE:
            raise InfeasibleMission(
                tr("No plan flies every row within the batteries ({battery} min of flight at most): raise "
                   "MAX_FLIGHT_TIME or MAX_UAVS, or choose a BASE closer to the area.").format(
                    battery=_minutes(float(self.batteries.max()))), "MAX_FLIGHT_TIME")
        if result.status == NO_SOLUTION:
            raise PlanningError(
                tr("No plan was found within the time limit of {seconds:g} s; raise TIME_LIMIT.").format(
                    seconds=self.options.time_limit_s), "TIME_LIMIT")

    def solve_paper_problem(self, row_total: int) -> tuple[dict[int, tuple[int, ...]], str, float | None]:
        """One sortie per UAV (eqs. 5–16): (tours by slot, status, proven bound on V)."""
        if self.options.balancing == "iterative":
            tours, status, first = self.balance(row_total)
            return tours, status, first.lower_bound_s
        self.progress.report(0.05, tr("Solving the routing problem"))
        first = self.solve_round(list(range(self.times.shape[0])), list(range(1, row_total + 1)),
                                 self.options.uav_count, _round_time(self.budget, 1.0))
        self.raise_if_unsolved(first)
        return self.launched(first), first.status, first.lower_bound_s

    def solve_sorties(self, rows: tuple[Row, ...]):
        """Several sorties per UAV, or a mixed fleet's launch order (:mod:`.sorties`): the paper's plan first
        (when its batteries can fly every row once) as a seed, then the search over sorties. Returns (the
        plans, best first, each as tours by (slot, sortie) and the crew's task list; status; proven bound on
        V)."""
        fleet = self.fleet
        instance = RoutingInstance(self.times, self.delays, self.batteries, self.options.avoid_diagonals)
        costs = SortieCosts(instance, fleet)
        seeds = []
        if least_total_flight(self.times, 1) <= float(self.batteries.sum()):
            self.progress.report(0.05, tr("Solving the routing problem with one sortie per UAV"))
            single = replace(fleet, uavs=tuple(replace(uav, batteries=1) for uav in fleet.uavs), chargers=0)
            first = _Problem(self.times, single, self.options, self.progress, self.budget).solve_round(
                list(range(fleet.size)), list(range(1, len(rows) + 1)), self.options.uav_count,
                _round_time(self.budget, SEED_SHARE))
            tours = self.launched(first)
            if tours:
                seeds.append(SortiePlan({slot: [costs.passes_of(slot, tour)] for slot, tour in tours.items()},
                                        [(slot, 1) for slot in sorted(tours)]))
        _raise_if_canceled(self.progress)
        self.progress.report(0.3, tr("Planning sorties and battery swaps"))
        lines = [row.line_index for row in rows]
        result = solve_sorties(instance, fleet, sweep_order(len(rows), lines),
                               max(self.budget.remaining(), MIN_ROUND_S), self.options.mip_gap,
                               self.progress.is_canceled, self._progress_hook(1.0), seeds,
                               self.options.seed)
        if result is None:
            raise InfeasibleMission(tr(
                "No plan of sorties flies every row within the batteries: raise BATTERIES, MAX_UAVS or "
                "MAX_FLIGHT_TIME, add CHARGERS, or choose a BASE closer to the area."), "BATTERIES")
        return [(result.tours, result.order), *result.runners_up], result.status, result.lower_bound_s

    @staticmethod
    def launched(result: RoutingResult) -> dict[int, tuple[int, ...]]:
        return {slot: tour for slot, tour in enumerate(result.tours) if tour}

    def balance(self, row_total: int) -> tuple[dict[int, tuple[int, ...]], str, RoutingResult]:
        """The iterative balancing of §3.2: (tours by slot, overall status, first round)."""
        slots = list(range(self.times.shape[0]))
        positions = list(range(1, row_total + 1))
        uav_count = self.options.uav_count
        fixed: dict[int, tuple[int, ...]] = {}
        statuses: list[str] = []
        previous: dict[int, tuple[int, ...]] = {}
        first: RoutingResult | None = None
        while True:
            _raise_if_canceled(self.progress)
            self.progress.report(0.05 + 0.9 * (row_total - len(positions)) / row_total,
                                 tr("Solving the routing problem, round {round}").format(
                                     round=len(statuses) + 1))
            if first is not None and self.budget.remaining() < MIN_ROUND_S:
                fixed.update(previous)
                statuses.append(TIME_LIMIT)
                break
            if len(slots) == 1:
                share = 1.0
            elif first is None:
                share = FIRST_ROUND_SHARE
            else:
                share = LATER_ROUND_SHARE
            result = self.solve_round(slots, positions, uav_count, _round_time(self.budget, share),
                                      start=previous if first is not None else None,
                                      heard=HEARD_MISSION if first is None else HEARD_BALANCING)
            tours = self.launched(result)
            if first is None:
                self.raise_if_unsolved(result)
                first = result
            elif not tours or self.mission_time(tours) > self.mission_time(previous) * (1 + ROUND_WORSE):
                fixed.update(previous)
                statuses.append(TIME_LIMIT)
                break
            statuses.append(result.status)
            if len(tours) == 1:
                fixed.update(tours)
                break
            critical = max(tours, key=lambda slot: (self.land_time(slot, tours[slot]), slot))
            fixed[critical] = self._polish(critical, tours[critical])
            previous = {slot: tour for slot, tour in tours.items() if slot != critical}
            slots.remove(critical)
            flown = {position_of(node) for node in tours[critical] if node != BASE_NODE}
            positions = [p for p in positions if p not in flown]
            uav_count = uav_count - 1 if uav_count is not None else None
        status = OPTIMAL if all(s == OPTIMAL for s in statuses) else TIME_LIMIT
        return fixed, status, first

    def _polish(self, slot: int, tour: tuple[int, ...]) -> tuple[int, ...]:
        """The quickest tour for ``slot`` over the rows of ``tour`` (never slower than ``tour``)."""
        positions = sorted({position_of(node) for node in tour if node != BASE_NODE})
        result = self.solve_round([slot], positions, None, _round_time(self.budget, POLISH_SHARE), "minmax",
                                  start={slot: tour}, heard=HEARD_NOTHING)
        better = result.tours[slot]
        if better and self.land_time(slot, better) < self.land_time(slot, tour):
            return better
        return tour


class _Monotone:
    """Passes progress on, never letting the bar go back."""

    def __init__(self, progress: Progress):
        self.inner = progress
        self.fraction = 0.0

    def is_canceled(self) -> bool:
        return self.inner.is_canceled()

    def report(self, fraction: float, message: str = "") -> None:
        self.fraction = max(self.fraction, fraction)
        self.inner.report(self.fraction, message)


def _self_check(plan: MissionPlan, slot_of: dict[int, int], rows: tuple[Row, ...], fleet: Fleet,
                times: np.ndarray, modelled: bool, separation: SeparationRules | None) -> None:
    """Run the independent validator on the plan, with the travel times the solver used (``slot_of``: each
    UAV number's slot in ``times``); the flown lines too when those times are the flight model's
    (``modelled``), not a caller's."""
    position_of = {row.row_id: position for position, row in enumerate(rows, start=1)}

    def node(waypoint: Waypoint) -> int:
        if waypoint.kind == BASE:
            return BASE_NODE
        # mypy narrowing, not a check: _build_plan names the row of every row waypoint
        assert waypoint.row_id is not None  # nosec B101
        position = position_of[waypoint.row_id]
        return start_node(position) if waypoint.xy == rows[position - 1].start else end_node(position)

    def leg_time(route: UavRoute, a: Waypoint, b: Waypoint) -> float:
        return float(times[slot_of[route.launch_order], node(a), node(b)])

    report = validate_plan(plan, rows, fleet, leg_time, check_flown=modelled, separation=separation)
    if not report.ok:
        raise PlanningError(tr("Internal error: the plan failed its own check ({problems}). Please report "
                               "this.").format(problems="; ".join(report.problems)))
