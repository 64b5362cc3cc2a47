"""From the solver's tours to the :class:`MissionPlan` a crew flies: routes, ETAs, lines, the crew's tasks,
and the spacing in time that keeps the UAVs apart (issue 16).

Each *flight* is one sortie of one UAV slot, keyed (slot, sortie); a plan of the paper flies sortie 1 of each
launched slot. Its take-off comes from the crew's timeline (:func:`.sorties.schedule.timeline`: the setups,
swaps and charges served in the task list's order; with one sortie per UAV and the slots in order this is
d_k of eq. 26 exactly). UAVs are numbered 1 … m by their first take-off.

The optimiser prices the take-off spacing exactly (eq. 26, and eq. 32 for sorties). Landings and the
space-time conflicts are a post-step on the built routes, whose cost the plan shows:

1. **Landing slots**: in the order they land, each UAV lands at least ``landing_interval_s`` after the one
   before; one that arrives sooner waits for the difference: at its hold point (the start of its approach,
   at its own altitude), a multirotor hovering and a fixed wing flying whole turns of its turn circle, the
   rest of a turn on the ground before take-off where that holds back no other take-off (else one more
   turn). The hold counts in its flight time and its battery; where it would not fit the battery (a sortie
   planned to its limit) the take-off waits on the ground for all of it, or, when the UAV landing ahead took
   off after it (a later take-off would only push that one's along), that one waits instead. A hold or a
   wait delays the swap after it when a sortie follows: the timeline is recomputed after each change, until
   none is needed. The routing plans for these slots (eq. 53 of :mod:`.routing.landing`): a UAV then lands
   by the mission time it planned, unless a hold had to be rounded up to a whole turn.
2. **Conflicts** (:mod:`.mission.separation`) left after that: in time order, for each conflict whose two
   flights no earlier conflict of the round touched, the flight that takes off later takes off later by the
   conflict's length, or by twice the delay it had when the same two flights met in an earlier round (and
   every later take-off keeps the launch interval after it); then the slots and the check are done again, up
   to :data:`MAX_ROUNDS` times (or :data:`ROUNDS_PER_FLIGHT` per flight).
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from math import ceil, floor, pi

import numpy as np

from .errors import PlanningError
from .flight.legs import LegModel
from .flight.path import flown_path
from .geometry.rows import Point, Row
from .i18n import tr
from .iterate import pairwise
from .mission.fleet import Fleet
from .mission.plan import (
    BASE,
    ROW_END,
    ROW_START,
    SETUP,
    SWAP,
    TASK_KINDS,
    MissionPlan,
    RowVisit,
    Task,
    UavRoute,
    Waypoint,
)
from .mission.separation import SeparationReport, SeparationRules, separation_report
from .routing.graph import end_node, path_time, position_of
from .sorties.schedule import FlightKey, Timeline, timeline

MAX_ROUNDS = 50
ROUNDS_PER_FLIGHT = 10
"""Re-timings allowed: :data:`MAX_ROUNDS`, or this many per flight when there are more (sorties)."""
SLOT_MARGIN_S = 1e-6


@dataclass(frozen=True)
class Spacing:
    """What the post-step did: the mission time before it, and the conflicts left (none when resolved)."""

    unspaced_mission_s: float
    report: SeparationReport | None


class PlanBuilder:
    """Builds routes for fixed tours ((slot, sortie) → nodes) served in the crew's task list ``order``, with
    a hold per flight and take-offs held back where a conflict asks."""

    def __init__(self, rows: tuple[Row, ...], base: Point, fleet: Fleet, times: np.ndarray,
                 tours: dict[FlightKey, tuple[int, ...]], order: list[FlightKey]):
        self.rows, self.base, self.fleet, self.times = rows, base, fleet, times
        self.tours, self.order = tours, order
        self.legs: dict[tuple, LegModel] = {}
        first = self.timeline(dict.fromkeys(order, 0.0), {})
        starts = sorted({slot for slot, _ in order},
                        key=lambda slot: (first.takeoffs[(slot, 1)], order.index((slot, 1))))
        self.numbers = {slot: number for number, slot in enumerate(starts, start=1)}
        """UAV numbers (launch order) by first take-off."""

    def leg_model(self, slot: int) -> LegModel:
        uav = self.fleet.uavs[slot]
        key = (uav.speed_ms, uav.flight)
        if key not in self.legs:
            self.legs[key] = LegModel(self.base, self.rows, uav)
        return self.legs[key]

    def flight_s(self, key: FlightKey) -> float:
        return path_time(self.times[key[0]], self.tours[key])

    def timeline(self, holds: dict[FlightKey, float], not_before: dict[FlightKey, float]) -> Timeline:
        flights: dict[int, list[float]] = {}
        for slot, sortie in sorted(self.tours):
            flights.setdefault(slot, []).append(self.flight_s((slot, sortie)) + holds[(slot, sortie)])
        return timeline(self.fleet, flights, self.order, not_before)

    def route(self, key: FlightKey, line: Timeline, hold_s: float) -> UavRoute:
        slot, sortie = key
        tour, uav = self.tours[key], self.fleet.uavs[slot]
        legs = [float(self.times[slot, a, b]) for a, b in pairwise(tour)]
        legs[-1] += hold_s
        launch_s = line.takeoffs[key]
        etas = launch_s + np.concatenate(([0.0], np.cumsum(legs)))
        waypoints = [Waypoint(BASE, self.base, None, float(etas[0]))]
        visits = []
        for index in range(1, len(tour) - 1, 2):
            position = position_of(tour[index])
            row = self.rows[position - 1]
            reversed_ = tour[index] == end_node(position)
            first, second = (row.end, row.start) if reversed_ else (row.start, row.end)
            waypoints.append(Waypoint(ROW_START, first, row.row_id, float(etas[index])))
            waypoints.append(Waypoint(ROW_END, second, row.row_id, float(etas[index + 1])))
            visits.append(RowVisit(row.row_id, reversed_))
        waypoints.append(Waypoint(BASE, self.base, None, float(etas[-1])))
        flown, length = flown_path(self.leg_model(slot), tour, etas, hold_s)
        task = next(task for task in line.tasks
                    if (task.uav, task.sortie) == key and task.kind in (SETUP, SWAP))
        return UavRoute(
            launch_order=self.numbers[slot], uav=uav, operator=task.operator or 0, setup_start_s=task.start_s,
            setup_delay_s=launch_s, flight_time_s=self.flight_s(key) + hold_s, length_m=length,
            rows=tuple(visits), waypoints=tuple(waypoints), flown=flown, hold_s=hold_s, sortie=sortie)

    def routes(self, line: Timeline, holds: dict[FlightKey, float]) -> tuple[UavRoute, ...]:
        keys = sorted(self.tours, key=lambda key: (self.numbers[key[0]], key[1]))
        return tuple(self.route(key, line, holds[key]) for key in keys)

    def tasks(self, line: Timeline) -> tuple[Task, ...]:
        """The crew's schedule with the UAVs by number, in time order."""
        tasks = [replace(task, uav=self.numbers[task.uav]) for task in line.tasks]
        return tuple(sorted(tasks, key=lambda task: (task.start_s, TASK_KINDS.index(task.kind), task.uav,
                                                     task.sortie)))

    def turn_s(self, key: FlightKey) -> float | None:
        """Seconds of one turn of a fixed wing's hold circle; None for a multirotor (it hovers any time)."""
        uav = self.fleet.uavs[key[0]]
        return 2 * pi * uav.flight.turn_radius_m / uav.speed_ms if uav.flight.turns_on_arcs else None

    def hold_for(self, key: FlightKey, wait_s: float) -> float:
        """The shortest hold that covers ``wait_s``: whole turns of a fixed wing's circle, else the wait."""
        turn = self.turn_s(key)
        return wait_s if turn is None else ceil(wait_s / turn - 1e-9) * turn

    def hold_within(self, key: FlightKey, wait_s: float) -> float:
        """The longest hold within ``wait_s``: whole turns of a fixed wing's circle, else the wait."""
        turn = self.turn_s(key)
        return wait_s if turn is None else floor(wait_s / turn + 1e-9) * turn

    def key_of(self, number: int, sortie: int) -> FlightKey:
        slot = next(slot for slot, n in self.numbers.items() if n == number)
        return slot, sortie


def _delay(builder: PlanBuilder, line: Timeline, holds: dict[FlightKey, float],
           not_before: dict[FlightKey, float], key: FlightKey, wait_s: float) -> None:
    """Land ``key`` ``wait_s`` after it arrives: in the air as far as :meth:`PlanBuilder.hold_within` and
    the battery allow, the rest on the ground before take-off where that holds back no other take-off; where
    it would, whole turns over the wait when the battery allows, else all of it on the ground."""
    battery = builder.fleet.uavs[key[0]].usable_flight_s * (1 + 1e-9)
    hold = builder.hold_within(key, wait_s)
    if hold < holds[key] or builder.flight_s(key) + hold > battery:
        hold = holds[key]                               # a hold never shrinks: the landings only move later
    ground = wait_s - hold
    if ground > SLOT_MARGIN_S and not _ground_is_free(builder, line, key, ground):
        turns = builder.hold_for(key, wait_s)
        if builder.flight_s(key) + turns <= battery:
            hold, ground = turns, 0.0
    if ground > SLOT_MARGIN_S:
        not_before[key] = line.takeoffs[key] + ground
    holds[key] = hold


def _ground_is_free(builder: PlanBuilder, line: Timeline, key: FlightKey, ground_s: float) -> bool:
    """``key`` may take off ``ground_s`` later and keep the launch interval before the next take-off."""
    takeoff = line.takeoffs[key]
    later = [t for other, t in line.takeoffs.items() if other != key and t >= takeoff]
    return not later or min(later) >= takeoff + ground_s + builder.fleet.launch_interval_s - SLOT_MARGIN_S


def _slotted_holds(builder: PlanBuilder, line: Timeline, holds: dict[FlightKey, float],
                   not_before: dict[FlightKey, float], interval_s: float) -> bool:
    """Delay the landings, in the order they land, to ``interval_s`` apart (:func:`_delay`: each lands exactly
    in its slot). A UAV that cannot wait in the air and took off before the one landing ahead of it lands
    first instead, that one waiting for it: its take-off would only push that one's along. Every change moves
    one landing later. True if anything changed."""
    arrivals = {key: line.landings[key] - holds[key] for key in holds}
    order = sorted(arrivals, key=lambda key: (line.landings[key], builder.numbers[key[0]], key[1]))
    for ahead, key in pairwise(order):
        land, previous = line.landings[key], line.landings[ahead]
        if land < previous + interval_s - SLOT_MARGIN_S:
            wait = previous + interval_s - arrivals[key]
            battery = builder.fleet.uavs[key[0]].usable_flight_s * (1 + 1e-9)
            grounded = builder.flight_s(key) + builder.hold_within(key, wait) > battery
            if grounded and line.takeoffs[ahead] > line.takeoffs[key]:
                _delay(builder, line, holds, not_before, ahead, land + interval_s - arrivals[ahead])
            else:
                _delay(builder, line, holds, not_before, key, wait)
            return True
    return False


def _slotted(builder: PlanBuilder, holds: dict[FlightKey, float], not_before: dict[FlightKey, float],
             interval_s: float) -> Timeline:
    """The timeline once every landing has its slot (holds only grow, or a take-off is held back; either
    may delay a later sortie: each change is followed by a new timeline)."""
    rounds = max(MAX_ROUNDS, ROUNDS_PER_FLIGHT * len(holds))
    for _ in range(rounds):
        line = builder.timeline(holds, not_before)
        if not _slotted_holds(builder, line, holds, not_before, interval_s):
            return line
    raise PlanningError(tr("The landings could not be spaced {interval:g} s apart within {rounds} "
                           "re-timings: lower LANDING_INTERVAL.").format(
        interval=interval_s, rounds=rounds), "LANDING_INTERVAL")


def spaced_routes(builder: PlanBuilder,
                  rules: SeparationRules | None) -> tuple[tuple[UavRoute, ...], Spacing, Timeline]:
    """The routes with their landing slots and take-off delays (module docstring), what it cost, and the
    crew's timeline."""
    holds = dict.fromkeys(builder.order, 0.0)
    not_before: dict[FlightKey, float] = {}
    line = builder.timeline(holds, not_before)
    unspaced = builder.routes(line, holds)
    start = max(route.land_s for route in unspaced)
    if rules is None:
        return unspaced, Spacing(start, None), line
    rounds = max(MAX_ROUNDS, ROUNDS_PER_FLIGHT * len(builder.order))
    delays: dict[tuple, float] = {}          # by pair of flights, the last delay a conflict of theirs gave
    for _ in range(rounds):
        line = _slotted(builder, holds, not_before, rules.landing_interval_s)
        routes = builder.routes(line, holds)
        report = separation_report(routes, rules.separation_m, rules.altitude_step_m)
        if report.safe or not rules.resolve:
            break
        touched: set[FlightKey] = set()
        for conflict in report.conflicts:         # in time order: the first of each pair of flights
            pair = tuple(sorted((builder.key_of(conflict.uav_a, conflict.sortie_a),
                                 builder.key_of(conflict.uav_b, conflict.sortie_b))))
            if touched.intersection(pair):
                continue
            later = max(pair, key=lambda key: (line.takeoffs[key], builder.numbers[key[0]]))
            delays[pair] = max(conflict.end_s - conflict.start_s, 1.0, 2 * delays.get(pair, 0.0))
            not_before[later] = line.takeoffs[later] + delays[pair]
            touched.update(pair)
        holds = dict.fromkeys(builder.order, 0.0)
    else:
        raise PlanningError(tr("The UAVs could not be kept {distance:g} m apart within {rounds} re-timings: "
                               "raise ALTITUDE_STEP, lower SEPARATION or fly fewer UAVs (MAX_UAVS).").format(
            distance=rules.separation_m, rounds=rounds), "SEPARATION")
    for route in routes:
        if route.flight_time_s > route.uav.usable_flight_s * (1 + 1e-9):
            raise PlanningError(tr("UAV {k} would hold {hold:.0f} s for its landing slot and then fly "
                                   "{flight:.1f} min, past its battery less the reserve ({battery:.1f} min): "
                                   "lower LANDING_INTERVAL or BATTERY_RESERVE, raise MAX_FLIGHT_TIME, or fly "
                                   "more UAVs.").format(
                k=route.launch_order, hold=route.hold_s, flight=route.flight_time_s / 60,
                battery=route.uav.usable_flight_s / 60), "LANDING_INTERVAL")
    return routes, Spacing(start, report), line


def build_sortie_plan(rows: tuple[Row, ...], base: Point, fleet: Fleet, times: np.ndarray,
                      tours: dict[FlightKey, tuple[int, ...]], order: list[FlightKey], status: str,
                      lower_bound_s: float | None,
                      rules: SeparationRules | None = None) -> tuple[MissionPlan, dict[int, int]]:
    """The plan of the flights ``tours`` served in ``order`` (one route per sortie, UAVs numbered by first
    take-off, spaced by ``rules``) and each UAV number's slot in the fleet."""
    builder = PlanBuilder(rows, base, fleet, times, tours, order)
    routes, spacing, line = spaced_routes(builder, rules)
    mission = max(route.land_s for route in routes)
    plan = MissionPlan(base, routes, status, None if lower_bound_s is None else min(lower_bound_s, mission),
                       spacing.report, spacing.unspaced_mission_s, builder.tasks(line))
    return plan, {number: slot for slot, number in builder.numbers.items()}


def build_plan(rows: tuple[Row, ...], base: Point, fleet: Fleet, times: np.ndarray,
               tours: dict[int, tuple[int, ...]], status: str, lower_bound_s: float | None,
               rules: SeparationRules | None = None) -> MissionPlan:
    """The paper's plan: one sortie per launched slot (ascending), set up in slot order (eqs. 7, 26)."""
    flights = {(slot, 1): tour for slot, tour in tours.items()}
    return build_sortie_plan(rows, base, fleet, times, flights, [(slot, 1) for slot in sorted(tours)], status,
                             lower_bound_s, rules)[0]
