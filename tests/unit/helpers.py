"""What the unit tests share: builders of rows, instances and fleets, a progress recorder, brute-force
optima and the hand-built plan check. Test files import from here, never from one another.

Nothing here uses the planner's own code for what it checks: the optima are found by enumeration
(every split of the rows among the UAVs, every order, every direction), and plans are built by hand
and judged by the independent validator.
"""
from __future__ import annotations

import importlib.util
from itertools import pairwise, permutations, product
from math import ceil, hypot, inf
from pathlib import Path
from types import ModuleType

import numpy as np
from uavcoverage.plugin.core.geometry.rows import Row
from uavcoverage.plugin.core.mission.fleet import Fleet, Uav
from uavcoverage.plugin.core.mission.plan import (
    BASE,
    ROW_END,
    ROW_START,
    FlownPath,
    MissionPlan,
    RowVisit,
    UavRoute,
    Waypoint,
)
from uavcoverage.plugin.core.mission.validate import ValidationReport, validate_plan
from uavcoverage.plugin.core.routing.graph import EuclideanTransit, node_points, travel_times
from uavcoverage.plugin.core.routing.instance import RoutingInstance, RoutingResult

MINUTE = 60.0
REPO = Path(__file__).resolve().parents[2]


def never() -> bool:
    """An ``is_canceled`` that never cancels."""
    return False


def load_script(name: str) -> ModuleType:
    """``scripts/<name>.py`` imported as a module (the scripts are not a package)."""
    spec = importlib.util.spec_from_file_location(name, REPO / "scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


class RecordingProgress:
    """A progress object: never cancelled, keeps every (fraction, message) it hears."""

    def __init__(self):
        self.seen: list[tuple[float, str]] = []

    def is_canceled(self) -> bool:
        return False

    def report(self, fraction: float, message: str = "") -> None:
        self.seen.append((fraction, message))

    @property
    def fractions(self) -> list[float]:
        return [fraction for fraction, _ in self.seen]


# --- rows, built by hand (the decomposition has its own tests) ----------------------------------------------

def rectangle(count: int, length: float = 1600.0, spacing: float = 100.0) -> tuple[Row, ...]:
    """``count`` rows along x, ``length`` long and ``spacing`` apart, the first half a spacing above
    y = 0 (eq. 4)."""
    return tuple(Row(i + 1, (0.0, spacing * (i + 0.5)), (length, spacing * (i + 0.5)), i + 1)
                 for i in range(count))


def ragged(count: int, seed: int) -> tuple[Row, ...]:
    """Rows of a random convex-ish area: both ends jittered, so lengths and sides differ."""
    rng = np.random.default_rng(seed)
    rows = []
    for i in range(count):
        left, right = rng.uniform(0, 300), rng.uniform(900, 1600)
        rows.append(Row(i + 1, (left, 80.0 * (i + 0.5)), (right, 80.0 * (i + 0.5)), i + 1))
    return tuple(rows)


def triangle(rows: int, width: float = 600.0, spacing: float = 100.0) -> tuple[Row, ...]:
    """Rows across a triangle of base ``width`` on y = 0 and apex at y = rows·spacing, one per line."""
    height = rows * spacing
    out = []
    for i in range(rows):
        y = spacing * (i + 0.5)
        half = width / 2 * (1 - y / height)
        out.append(Row(i + 1, (width / 2 - half, y), (width / 2 + half, y), i + 1))
    return tuple(out)


# --- routing instances --------------------------------------------------------------------------------------

def row_times(seconds, uavs: int = 2) -> np.ndarray:
    """(M, N, N) travel times: rows of the given durations, every other leg free (§3.2's assumption)."""
    times = np.zeros((uavs, 2 * len(seconds) + 1, 2 * len(seconds) + 1))
    for r, value in enumerate(seconds, start=1):
        times[:, 2 * r - 1, 2 * r] = times[:, 2 * r, 2 * r - 1] = value
    return times


def geometric(rows, base, fleet: Fleet, avoid_diagonals: bool = True, uav_count: int | None = None,
              **options) -> tuple[np.ndarray, RoutingInstance]:
    """Straight-line travel times of ``fleet`` over ``rows`` from ``base``, and the instance of eqs. 5–16
    with the fleet's setup delays (eq. 7) and batteries (eq. 8)."""
    times = travel_times(node_points(base, rows), fleet, EuclideanTransit())
    delays = np.array([fleet.setup_delay(k) for k in range(1, fleet.size + 1)])
    batteries = np.array([uav.max_flight_s for uav in fleet.uavs])
    return times, RoutingInstance(times, delays, batteries, avoid_diagonals, uav_count, **options)


# §3.2, first example: M = 3, t_s = 10 min, O = 1, 8 rows of 2.5 min, transit negligible.
EXAMPLE_ROWS = rectangle(8, 100.0, 10.0)
EXAMPLE_BASE = (-50.0, 0.0)


def example_fleet(battery_min: float = 60.0) -> Fleet:
    return Fleet.uniform(3, 1.0, battery_min * MINUTE, 1, 10 * MINUTE)


EXAMPLE_FLEET = example_fleet()


def example_times(uavs: int = 3) -> np.ndarray:
    return row_times([2.5 * MINUTE] * 8, uavs)


def example(uav_count: int | None = None, battery_min: float = 60.0) -> tuple[Fleet, RoutingInstance]:
    fleet = example_fleet(battery_min)
    delays = np.array([fleet.setup_delay(k) for k in (1, 2, 3)])
    batteries = np.full(3, battery_min * MINUTE)
    return fleet, RoutingInstance(example_times(3), delays, batteries, uav_count=uav_count)


# §5, the field test: 9 rows of 1600 m, 100 m apart, base 200 m beside the area, 15 m/s, t_s = 8 min, O = 1,
# 30 min of battery.
FIELD_ROWS = rectangle(9)
FIELD_BASE = (-200.0, 450.0)


def field_fleet(uavs: int) -> Fleet:
    return Fleet.uniform(uavs, 15.0, 30 * MINUTE, 1, 8 * MINUTE)


# Fig. 6: a square area (4 rows of 400 m, 100 m apart), two UAVs at 10 m/s with an hour of battery, one
# operator each, no setup time.
SQUARE = rectangle(4, 400.0)
SQUARE_BASE = (200.0, -100.0)
TWO_FREE_UAVS = Fleet.uniform(2, 10.0, 3600.0, 2, 0.0)

# Instances small enough for brute_force_optimum: (rows, base, fleet).
SMALL = {
    "square, 2 UAVs": (SQUARE, SQUARE_BASE, TWO_FREE_UAVS),
    "field strip, setup": (rectangle(4, 1600.0), (-200.0, 200.0), Fleet.uniform(2, 15.0, 1800.0, 1, 480.0)),
    "ragged, 3 UAVs": (ragged(4, 7), (500.0, -150.0), Fleet.uniform(3, 12.0, 1200.0, 2, 60.0)),
    "ragged, base inside": (ragged(5, 11), (700.0, 200.0), Fleet.uniform(2, 12.0, 3600.0, 1, 30.0)),
    "mixed fleet": (ragged(4, 2), (-100.0, 0.0),
                    Fleet((Uav("a", 20.0, 900.0), Uav("b", 10.0, 1500.0)), 1, 60.0)),
    "tight battery": (rectangle(4, 900.0), (-50.0, 100.0), Fleet.uniform(3, 10.0, 250.0, 3, 20.0)),
}


# --- tours and results --------------------------------------------------------------------------------------

def as_result(instance: RoutingInstance, tours) -> RoutingResult:
    """``tours`` as an unproven result, their mission time recomputed by the instance."""
    mission = max(instance.land_time(k, tour) for k, tour in enumerate(tours))
    return RoutingResult(tours, mission, None, "time limit")


def rows_flown(tour) -> int:
    return (len(tour) - 2) // 2 if tour else 0


def legs_between_rows(tour) -> list[tuple[int, int]]:
    """(exit, entry) node pairs of the legs from one row to the next."""
    inner = tour[1:-1]
    return list(zip(inner[1:-1:2], inner[2::2]))


# --- brute force --------------------------------------------------------------------------------------------

def best_tour(times_k, mine, avoid_diagonals: bool, battery: float) -> float:
    """Least flight over the 0-based rows ``mine``, every order and direction tried; inf when none fits."""
    best = inf
    for order in permutations(mine):
        for directions in product((0, 1), repeat=len(order)):
            if avoid_diagonals and any(a == b for a, b in pairwise(directions)):
                continue
            nodes = [0]
            for r, d in zip(order, directions):
                s, e = 2 * r + 1, 2 * r + 2
                nodes += [s, e] if d == 0 else [e, s]
            nodes.append(0)
            flight = sum(times_k[a, b] for a, b in pairwise(nodes))
            if flight <= battery * (1 + 1e-9):
                best = min(best, flight)
    return best


def brute_force_optimum(instance: RoutingInstance) -> float:
    """min over all plans of max_k T_k (eqs. 5–16), by enumeration; inf when none fits."""
    times = np.asarray(instance.times)
    rows = (instance.node_count - 1) // 2
    slots = instance.slot_count
    best = inf
    for owner in product(range(slots), repeat=rows):
        used = sorted(set(owner))
        if used != list(range(len(used))):                     # UAV k launches only if UAV k − 1 does
            continue
        if instance.uav_count is not None and len(used) != instance.uav_count:
            continue
        worst = 0.0
        for k in used:
            mine = [r for r in range(rows) if owner[r] == k]
            worst = max(worst, instance.setup_delays[k] + best_tour(times[k], mine, instance.avoid_diagonals,
                                                                    instance.batteries[k]))
            if worst >= best:
                break
        best = min(best, worst)
    return best


def set_partitions(items: list[int]):
    """Every partition of ``items`` into non-empty blocks."""
    if not items:
        yield []
        return
    first, rest = items[0], items[1:]
    for partition in set_partitions(rest):
        yield [[first], *partition]
        for index in range(len(partition)):
            yield [*partition[:index], [first, *partition[index]], *partition[index + 1:]]


def brute_force_sorties(times: np.ndarray, fleet: Fleet, avoid_diagonals: bool = True) -> float:
    """The least mission time over every plan of sorties (issue 17) of identical UAVs, by enumeration: every
    partition of the rows into sorties (each its best tour by :func:`best_tour`), every assignment of the
    sorties to UAVs in every order, every task list; timed by the crew's serial schedule
    (:func:`..sorties.schedule.timeline`, whose completeness its docstring proves). inf when none fits."""
    from uavcoverage.plugin.core.sorties.schedule import timeline

    rows = (times.shape[1] - 1) // 2
    battery = fleet.uavs[0].usable_flight_s
    best = inf
    for partition in set_partitions(list(range(rows))):
        flights = [best_tour(times[0], block, avoid_diagonals, battery) for block in partition]
        if inf in flights or len(partition) > fleet.size * fleet.uavs[0].batteries:
            continue
        for owners in product(range(min(fleet.size, len(partition))), repeat=len(partition)):
            used = sorted(set(owners))
            if used != list(range(len(used))) or \
                    max(owners.count(k) for k in used) > fleet.uavs[0].batteries:
                continue
            for sequence in permutations(range(len(partition))):
                per_uav: dict[int, list[float]] = {}
                order = []
                for block in sequence:
                    per_uav.setdefault(owners[block], []).append(flights[block])
                    order.append((owners[block], len(per_uav[owners[block]])))
                best = min(best, timeline(fleet, per_uav, order, record=False).mission_s)
    return best


def least_work_by_count(times: np.ndarray, fleet: Fleet, avoid_diagonals: bool = True) -> dict[int, float]:
    """By count of sorties S, the least Σ (flight + swap) over every cut of the rows into S sorties (each its
    best tour by :func:`best_tour` within the battery), by enumeration: what eq. 50 bounds at S."""
    rows = (times.shape[1] - 1) // 2
    battery = fleet.uavs[0].usable_flight_s
    least: dict[int, float] = {}
    for partition in set_partitions(list(range(rows))):
        work = sum(best_tour(times[0], block, avoid_diagonals, battery) for block in partition)
        count = len(partition)
        least[count] = min(least.get(count, inf), work + count * fleet.swap_time_s)
    return {count: work for count, work in least.items() if work < inf}


# --- the plan check -----------------------------------------------------------------------------------------

def check_as_plan(result: RoutingResult, rows, base, fleet: Fleet, times) -> ValidationReport:
    """Build the plan of ``result`` by hand (UAV k = slot k, node numbering of §3.1 minus one) and
    return the validator's report on it, travel times taken from ``times``."""
    launched = [k for k, tour in enumerate(result.tours) if tour]
    assert launched == list(range(len(launched))), "UAV k launches only if UAV k − 1 does"
    points = node_points(base, rows)
    routes = []
    for k in launched:
        tour = result.tours[k]
        delay = fleet.setup_time_s * ceil((k + 1) / fleet.operators)
        clock, waypoints, visits = delay, [Waypoint(BASE, base, None, delay)], []
        for index, (a, b) in enumerate(pairwise(tour)):
            clock += times[k, a, b]
            if b == 0:
                waypoints.append(Waypoint(BASE, base, None, clock))
                continue
            row = rows[(b + 1) // 2 - 1]
            first_of_row = index % 2 == 0
            kind = ROW_START if first_of_row else ROW_END
            waypoints.append(Waypoint(kind, tuple(points[b]), row.row_id, clock))
            if first_of_row:
                visits.append(RowVisit(row.row_id, b % 2 == 0))
        length = sum(hypot(q.xy[0] - p.xy[0], q.xy[1] - p.xy[1]) for p, q in pairwise(waypoints))
        routes.append(UavRoute(k + 1, fleet.uavs[k], k % fleet.operators + 1,
                               fleet.setup_time_s * (ceil((k + 1) / fleet.operators) - 1), delay,
                               clock - delay, length, tuple(visits), tuple(waypoints),
                               FlownPath.straight_through(tuple(waypoints))))
    plan = MissionPlan(base, tuple(routes), result.status, result.lower_bound_s)
    node_of = {tuple(p): i for i, p in enumerate(points)}

    def leg_time(route, a, b):
        return times[route.launch_order - 1, node_of[a.xy], node_of[b.xy]]

    return validate_plan(plan, rows, fleet, leg_time, check_flown=False)
