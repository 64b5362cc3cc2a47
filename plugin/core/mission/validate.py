"""An independent check of a :class:`MissionPlan`, from its waypoints and the fleet alone.

It shares no code with the planner (graph, MILP, orchestration): every number the plan
reports is recomputed here from the waypoint coordinates and the UAV speeds (``math.hypot /
speed``), or from ``leg_time`` when the caller works with given travel times instead of
geometry, and from the launch rule of eqs. 7 and 26 (UAV k takes off once its setup, t_s·ceil(k/O), is
done and the launch interval after UAV k − 1); each flown line by :mod:`.flown_check`, the separation by
:mod:`.separation`.
"""
from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from math import ceil, hypot

from ..geometry.rows import Point, Row
from ..i18n import tr
from ..iterate import pairwise
from .crew_check import check_crew
from .fleet import Fleet
from .flown_check import check_flown_route
from .plan import BASE, ROW_END, ROW_START, MissionPlan, RowVisit, UavRoute, Waypoint
from .separation import SeparationRules, separation_report

LegTime = Callable[[UavRoute, Waypoint, Waypoint], float]
"""Seconds the route's UAV needs from one waypoint to the next."""

RELATIVE_TOLERANCE = 1e-6


@dataclass(frozen=True)
class ValidationReport:
    problems: tuple[str, ...]
    """One sentence per thing that is wrong; empty when the plan holds."""
    flight_times_s: tuple[float, ...]
    """Recomputed flight time of each route, in the plan's route order."""
    land_times_s: tuple[float, ...]
    """Recomputed landing time (setup delay + flight) of each route."""
    mission_time_s: float
    """Recomputed latest landing."""

    @property
    def ok(self) -> bool:
        return not self.problems


def _close(a: float, b: float) -> bool:
    return abs(a - b) <= RELATIVE_TOLERANCE * max(abs(a), abs(b), 1.0)


SAME_POINT_M = 1e-6
"""Two places closer than a micrometre are one: absolute, as a relative tolerance on coordinates of a few
thousand km (a UTM northing) would merge the two ends of a row half a metre long."""


def _same_point(a: Point, b: Point) -> bool:
    return hypot(b[0] - a[0], b[1] - a[1]) <= SAME_POINT_M


def _distance(a: Waypoint, b: Waypoint) -> float:
    return hypot(b.xy[0] - a.xy[0], b.xy[1] - a.xy[1])


def _geometric_leg_time(route: UavRoute, a: Waypoint, b: Waypoint) -> float:
    return _distance(a, b) / route.uav.speed_ms


class _Check:
    def __init__(self, plan: MissionPlan, rows: Sequence[Row], fleet: Fleet, leg_time: LegTime,
                 flown: bool, separation: SeparationRules | None):
        self.plan = plan
        self.check_lines = flown
        self.separation = separation
        self.rows = {row.row_id: row for row in rows}
        self.fleet = fleet
        self.leg_time = leg_time
        self.problems: list[str] = []
        self.flown: Counter[int] = Counter()

    def say(self, text: str) -> None:
        self.problems.append(text)

    def compare(self, what: str, k: int, reported: float, expected: float) -> None:
        if not _close(reported, expected):
            self.say(tr("UAV {k}: {what} is {reported:.6f}, recomputed {expected:.6f}.").format(
                k=k, what=what, reported=reported, expected=expected))

    def fleet_use(self) -> None:
        numbers = list(dict.fromkeys(route.launch_order for route in self.plan.routes))   # in route order
        if numbers != list(range(1, len(numbers) + 1)):
            self.say(tr("Launch orders are {orders}, not 1 … {count}.").format(
                orders=numbers, count=len(numbers)))
        by_uav: dict[int, list[int]] = {}
        for route in self.plan.routes:
            by_uav.setdefault(route.launch_order, []).append(route.sortie)
        for k, sorties in by_uav.items():
            if sorted(sorties) != list(range(1, len(sorties) + 1)):
                self.say(tr("UAV {k} flies sorties {sorties}, not 1 … {count}.").format(
                    k=k, sorties=sorted(sorties), count=len(sorties)))
        available = Counter(self.fleet.uavs)
        uav_of = {route.launch_order: route.uav for route in self.plan.routes}
        for uav, times in Counter(uav_of.values()).items():
            if times > available[uav]:
                self.say(tr("{name} flies {times} routes; the fleet has it {count} time(s).").format(
                    name=uav.name, times=times, count=available[uav]))

    @property
    def single_sorties(self) -> bool:
        """Every UAV flies once: the take-offs are eq. 26's, the operators eq. 7's."""
        return all(route.sortie == 1 for route in self.plan.routes)

    def launch_time(self, k: int) -> float:
        """UAV k's take-off: its operator's setup done (eq. 7) and Δ_L after the one before (eq. 26)."""
        fleet = self.fleet
        operators, setup, interval = fleet.operators, fleet.setup_time_s, fleet.launch_interval_s
        launches = [setup * ceil(rank / operators) for rank in range(1, k + 1)]
        for rank in range(1, k):
            launches[rank] = max(launches[rank], launches[rank - 1] + interval)
        return launches[-1]

    def route(self, route: UavRoute) -> tuple[float, float]:
        """Check one route; return its recomputed (flight time, landing time)."""
        k = route.launch_order
        delay = route.setup_delay_s
        if self.single_sorties:
            self.eq26_launch(route)
        self.waypoints(route)
        legs = [self.leg_time(route, a, b) for a, b in pairwise(route.waypoints)]
        if route.hold_s < 0 or (route.hold_s > 0 and self.separation is None):
            self.say(tr("UAV {k} holds {hold:.1f} s for a landing slot nobody asked for.").format(
                k=k, hold=route.hold_s))
        if legs:
            legs[-1] += route.hold_s
        flight = sum(legs)
        self.compare(tr("flight time"), k, route.flight_time_s, flight)
        if self.check_lines:
            check_flown_route(route, self.say)
        self.compare(tr("landing time"), k, route.land_s, delay + flight)
        clock = delay
        for index, (waypoint, leg) in enumerate(zip(route.waypoints, [0.0, *legs])):
            clock += leg
            if not _close(waypoint.eta_s, clock):
                self.say(tr("UAV {k}: waypoint {index} has ETA {eta:.3f} s, recomputed {expected:.3f} s.")
                         .format(k=k, index=index + 1, eta=waypoint.eta_s, expected=clock))
        battery = route.uav.usable_flight_s
        if flight > battery * (1 + RELATIVE_TOLERANCE):
            self.say(tr("UAV {k} flies {flight:.2f} min, its battery allows {battery:.2f} min (the reserve "
                        "kept).").format(k=k, flight=flight / 60, battery=battery / 60))
        return flight, delay + flight

    def eq26_launch(self, route: UavRoute) -> None:
        """UAV k set up by operator (k − 1) mod O + 1 from t_s·(ceil(k/O) − 1), off at d_k (eqs. 7, 26)."""
        k = route.launch_order
        operators, setup = self.fleet.operators, self.fleet.setup_time_s
        ready = self.launch_time(k)
        delay = route.setup_delay_s
        if self.separation is None:
            self.compare(tr("setup delay"), k, delay, ready)
        elif delay < ready - RELATIVE_TOLERANCE * max(ready, 1.0):
            self.say(tr("UAV {k} takes off at {launch:.1f} s, before it can (at {ready:.1f} s, eq. 26).")
                     .format(k=k, launch=delay, ready=ready))
        self.compare(tr("setup start"), k, route.setup_start_s, setup * (ceil(k / operators) - 1))
        if route.operator != (k - 1) % operators + 1:
            self.say(tr("UAV {k}: operator is {operator}, expected {expected}.").format(
                k=k, operator=route.operator, expected=(k - 1) % operators + 1))

    def waypoints(self, route: UavRoute) -> None:
        k, waypoints = route.launch_order, route.waypoints
        if len(waypoints) < 4 or len(waypoints) % 2:
            self.say(tr("UAV {k}: {count} waypoints cannot be base, row ends in pairs, base.").format(
                k=k, count=len(waypoints)))
            if not waypoints:
                return
        for end in (waypoints[0], waypoints[-1]):
            if end.kind != BASE or not _same_point(end.xy, self.plan.base):
                self.say(tr("UAV {k}: the route does not start and end at the base.").format(k=k))
                break
        visits = []
        inner = waypoints[1:-1]
        for index in range(0, len(inner) - 1, 2):
            visit = self.row_pass(k, index + 2, inner[index], inner[index + 1])
            if visit is not None:
                visits.append(visit)
        if tuple(visits) != route.rows:
            self.say(tr("UAV {k}: its row list does not match its waypoints.").format(k=k))

    def row_pass(self, k: int, number: int, first: Waypoint, second: Waypoint) -> RowVisit | None:
        """The row flown end to end from waypoint ``number`` (1-based) to the next; None (and a
        problem) when the two waypoints are not a row's two ends."""
        row = None if first.row_id is None else self.rows.get(first.row_id)
        pair = (first.kind, second.kind) == (ROW_START, ROW_END) and first.row_id == second.row_id
        if not pair or row is None:
            self.say(tr("UAV {k}: waypoints {a} ({kind_a}, row {row_a}) and {b} ({kind_b}, row {row_b}) are "
                        "not the two ends of one row.").format(
                k=k, a=number, kind_a=first.kind, row_a=first.row_id,
                b=number + 1, kind_b=second.kind, row_b=second.row_id))
            return None
        if _same_point(first.xy, row.start) and _same_point(second.xy, row.end):
            reversed_ = False
        elif _same_point(first.xy, row.end) and _same_point(second.xy, row.start):
            reversed_ = True
        else:
            self.say(tr("UAV {k}: the waypoints of row {row} are not at that row's two ends.").format(
                k=k, row=row.row_id))
            return None
        self.flown[row.row_id] += 1
        return RowVisit(row.row_id, reversed_)

    def spacing(self) -> None:
        """Take-offs Δ_L apart (eq. 26), landings the landing interval apart, no conflict (eq. 27)."""
        rules, routes = self.separation, sorted(self.plan.routes, key=lambda route: route.launch_order)
        if rules is None or not rules.resolve:
            return
        for name, times, interval in (
                (tr("take-offs"), sorted(route.launch_s for route in routes), self.fleet.launch_interval_s),
                (tr("landings"), sorted(route.land_s for route in routes), rules.landing_interval_s)):
            if any(b - a < interval * (1 - RELATIVE_TOLERANCE) for a, b in pairwise(times)):
                self.say(tr("Two {what} are less than {interval:g} s apart.").format(what=name,
                                                                                    interval=interval))
        for conflict in separation_report(routes, rules.separation_m, rules.altitude_step_m).conflicts:
            self.say(tr("UAVs {a} and {b} come {distance:.1f} m close at {minute:.2f} min, less than "
                        "{separation:g} m within {step:g} m of height.").format(
                a=conflict.uav_a, b=conflict.uav_b, distance=conflict.distance_m,
                minute=conflict.closest_s / 60, separation=rules.separation_m, step=rules.altitude_step_m))

    def coverage(self) -> None:
        for row_id in self.rows:
            if self.flown[row_id] != 1:
                self.say(tr("Row {row} is flown {times} times instead of once.").format(
                    row=row_id, times=self.flown[row_id]))

    def summary(self, mission: float) -> None:
        if not _close(self.plan.mission_time_s, mission):
            self.say(tr("The mission time is {reported:.3f} s, recomputed {expected:.3f} s.").format(
                reported=self.plan.mission_time_s, expected=mission))
        lower = self.plan.lower_bound_s
        if lower is not None and lower > mission * (1 + RELATIVE_TOLERANCE):
            self.say(tr("The lower bound {lower:.3f} s is above the mission time {mission:.3f} s.").format(
                lower=lower, mission=mission))


def validate_plan(plan: MissionPlan, rows: Sequence[Row], fleet: Fleet,
                  leg_time: LegTime | None = None, check_flown: bool = True,
                  separation: SeparationRules | None = None) -> ValidationReport:
    """Recompute and check ``plan`` against ``rows`` and ``fleet``.

    Checks that launch orders are 1 … m, each route starts and ends at the base and flies rows
    end to end (two consecutive waypoints at a row's two ends), every row is flown exactly once,
    each battery holds (eq. 8), and every reported number (setup delay and start, operator,
    flight time, length, ETAs, landing, mission time, gap) matches the recomputation to 1e-6
    relative. ``leg_time`` replaces straight-line distance / speed for the flight legs. With
    ``check_flown`` each route's flown line is checked too (:func:`.flown_check.check_flown_route`: its
    length and time recomputed from the geometry, its turns, its straight rows, its marks). With
    ``separation`` (issue 16) a take-off may be later than eq. 26 allows, a route may hold for its landing
    slot, and the spacing of take-offs and landings and the separation between the routes are checked. A
    plan of sorties (issue 17) has its crew's schedule checked by :func:`.crew_check.check_crew`: one route
    per sortie, each within its battery, every row flown once over all sorties.
    """
    check = _Check(plan, rows, fleet, leg_time or _geometric_leg_time, check_flown, separation)
    check.fleet_use()
    times = [check.route(route) for route in plan.routes]
    check.coverage()
    check.spacing()
    if plan.tasks:
        check_crew(plan, fleet, check.say)
    flights = tuple(flight for flight, _ in times)
    lands = tuple(land for _, land in times)
    mission = max(lands, default=0.0)
    check.summary(mission)
    return ValidationReport(tuple(check.problems), flights, lands, mission)
