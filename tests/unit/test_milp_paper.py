"""The routing MILP (eqs. 5–16) against the worked example of §3.2 and the effects shown in §4.

Every coverage solution is turned into a plan here, by hand, and checked by the independent
validator; expected numbers come from the paper or are recomputed in the test.
"""

from itertools import pairwise
from math import ceil, hypot

import numpy as np
import pytest
from row_shapes import triangle
from uavcoverage.plugin.core.geometry.rows import Row
from uavcoverage.plugin.core.mission.fleet import Fleet
from uavcoverage.plugin.core.mission.plan import (
    BASE,
    ROW_END,
    ROW_START,
    MissionPlan,
    RowVisit,
    UavRoute,
    Waypoint,
)
from uavcoverage.plugin.core.mission.validate import validate_plan
from uavcoverage.plugin.core.routing.graph import EuclideanTransit, node_points, travel_times
from uavcoverage.plugin.core.routing.instance import RoutingInstance, RoutingResult
from uavcoverage.plugin.core.routing.paper_model import contiguous_tours, solve_paper_model

MINUTE = 60.0


def never() -> bool:
    return False


def solve(instance, solver="highs", time_limit_s=20.0, **kwargs):
    return solve_paper_model(instance, solver, time_limit_s, 0.0, never, **kwargs)


def rows_flown(tour) -> int:
    return (len(tour) - 2) // 2 if tour else 0


def check_as_plan(result, rows, base, fleet, times):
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
                               clock - delay, length, tuple(visits), tuple(waypoints)))
    plan = MissionPlan(base, tuple(routes), result.status, result.lower_bound_s)
    node_of = {tuple(p): i for i, p in enumerate(points)}

    def leg_time(route, a, b):
        return times[route.launch_order - 1, node_of[a.xy], node_of[b.xy]]

    return validate_plan(plan, rows, fleet, leg_time)


# §3.2, first example: M = 3, t_s = 10 min, O = 1, 8 rows of 2.5 min, transit negligible.
EXAMPLE_ROWS = tuple(Row(r, (0.0, 10.0 * r), (100.0, 10.0 * r), r) for r in range(1, 9))
EXAMPLE_BASE = (-50.0, 0.0)


def example_times(uavs: int) -> np.ndarray:
    times = np.zeros((uavs, 17, 17))
    for r in range(1, 9):
        times[:, 2 * r - 1, 2 * r] = times[:, 2 * r, 2 * r - 1] = 2.5 * MINUTE
    return times


def example(uav_count=None, battery_min=60.0):
    fleet = Fleet.uniform(3, 1.0, battery_min * MINUTE, 1, 10 * MINUTE)
    delays = np.array([fleet.setup_delay(k) for k in (1, 2, 3)])
    batteries = np.full(3, battery_min * MINUTE)
    return fleet, RoutingInstance(example_times(3), delays, batteries, uav_count=uav_count)


@pytest.mark.parametrize("solver", ["highs", "cbc"])
def test_setup_time_example_launches_two_uavs(solver):
    fleet, instance = example()
    result = solve(instance, solver)
    # d_3 = 30 min already equals one UAV doing everything (8 × 2.5 + 10): UAV 3 stays home,
    # UAV 1 flies six rows (10 + 15 = 25 min), UAV 2 two rows (20 + 5 = 25 min).
    assert result.status == "optimal"
    assert result.objective_s == pytest.approx(25 * MINUTE)
    assert [rows_flown(tour) for tour in result.tours] == [6, 2, 0]
    assert result.lower_bound_s == pytest.approx(25 * MINUTE) and result.gap == pytest.approx(0.0, abs=1e-9)
    report = check_as_plan(result, EXAMPLE_ROWS, EXAMPLE_BASE, fleet, example_times(3))
    assert report.ok, report.problems
    assert report.mission_time_s == pytest.approx(25 * MINUTE)


def test_forcing_three_uavs_gives_thirty_two_and_a_half_minutes():
    fleet, instance = example(uav_count=3)
    result = solve(instance)
    # UAV 3 takes off at 30 min and flies at least one row: 30 + 2.5 = 32.5 min
    assert result.status == "optimal"
    assert result.objective_s == pytest.approx(32.5 * MINUTE)
    assert all(result.tours)
    report = check_as_plan(result, EXAMPLE_ROWS, EXAMPLE_BASE, fleet, example_times(3))
    assert report.ok, report.problems


@pytest.mark.parametrize("objective", ["minmax+count", "minmax+mean"])
def test_weighted_objectives_keep_the_mission_time(objective):
    fleet, instance = example()
    result = solve(instance, objective=objective)
    assert result.objective_s == pytest.approx(25 * MINUTE)
    assert sum(1 for tour in result.tours if tour) == 2
    assert result.lower_bound_s <= result.objective_s
    report = check_as_plan(result, EXAMPLE_ROWS, EXAMPLE_BASE, fleet, example_times(3))
    assert report.ok, report.problems


def test_a_shorter_battery_forces_a_third_uav():
    # Fig. 9b on the §3.2 example: with 8 min of battery a UAV flies at most 3 rows (7.5 min),
    # so 8 rows need 3 UAVs: 3 + 3 + 2 rows land at 17.5, 27.5 and 35 min.
    for battery_min, uavs, mission_min in ((30.0, 2, 25.0), (8.0, 3, 35.0)):
        fleet, instance = example(battery_min=battery_min)
        result = solve(instance)
        assert result.status == "optimal"
        assert sum(1 for tour in result.tours if tour) == uavs
        assert result.objective_s == pytest.approx(mission_min * MINUTE)
        report = check_as_plan(result, EXAMPLE_ROWS, EXAMPLE_BASE, fleet, example_times(3))
        assert report.ok, report.problems
        assert max(report.flight_times_s) <= battery_min * MINUTE


def test_a_battery_shorter_than_any_row_is_infeasible():
    _, instance = example(battery_min=2.0)
    result = solve(instance)
    assert (result.status, result.tours) == ("infeasible", ())
    assert (result.objective_s, result.lower_bound_s) == (None, None)


def geometric(rows, base, uavs, **options):
    fleet = Fleet.uniform(uavs, 10.0, 3600.0, uavs, 0.0)
    times = travel_times(node_points(base, rows), fleet, EuclideanTransit())
    return fleet, times, RoutingInstance(times, np.zeros(uavs), np.full(uavs, 3600.0), **options)


def traversed(tours, position: int) -> bool:
    row = {2 * position - 1, 2 * position}
    return any({a, b} == row for tour in tours for a, b in pairwise(tour))


# Fig. 6: two UAVs, a square area (4 rows of 400 m, 100 m apart), no setup time
SQUARE = tuple(Row(i + 1, (0.0, 50.0 + 100 * i), (400.0, 50.0 + 100 * i), i + 1) for i in range(4))
SQUARE_BASE = (200.0, -100.0)


def test_row_constraint_makes_the_solution_a_coverage():
    fleet, times, instance = geometric(SQUARE, SQUARE_BASE, 2, avoid_diagonals=False)
    covering = solve(instance)
    assert covering.status == "optimal"
    assert all(traversed(covering.tours, p) for p in range(1, 5))          # Fig. 6b
    report = check_as_plan(covering, SQUARE, SQUARE_BASE, fleet, times)
    assert report.ok, report.problems

    _, _, without = geometric(SQUARE, SQUARE_BASE, 2, avoid_diagonals=False, enforce_row_traversal=False)
    mtsp = solve(without)                                                   # Fig. 6a: an mTSP tour
    assert mtsp.status == "optimal"
    assert mtsp.objective_s < covering.objective_s - 1.0
    assert not all(traversed(mtsp.tours, p) for p in range(1, 5))
    assert not check_as_plan(mtsp, SQUARE, SQUARE_BASE, fleet, times).ok


def between_rows_legs(tour):
    """(exit, entry) node pairs of the legs from one row to the next."""
    inner = tour[1:-1]
    return list(zip(inner[1:-1:2], inner[2::2]))


def test_diagonal_constraints_keep_transits_on_one_side():
    # Fig. 7: two UAVs over a triangle, base beside its right corner, no setup time
    rows, base = triangle(5), (650.0, 150.0)
    fleet, times, with_13_14 = geometric(rows, base, 2, avoid_diagonals=True)
    constrained = solve(with_13_14)
    assert constrained.status == "optimal"
    legs = [leg for tour in constrained.tours for leg in between_rows_legs(tour)]
    assert legs and all(a % 2 == b % 2 for a, b in legs)                   # start→start or end→end
    report = check_as_plan(constrained, rows, base, fleet, times)
    assert report.ok, report.problems

    _, _, free = geometric(rows, base, 2, avoid_diagonals=False)
    unconstrained = solve(free)
    assert unconstrained.status == "optimal"
    assert constrained.objective_s >= unconstrained.objective_s - 1e-6    # never shorter (7.26 vs 7.11 min)
    legs = [leg for tour in unconstrained.tours for leg in between_rows_legs(tour)]
    crossing = [(a, b) for a, b in legs if a % 2 != b % 2]
    assert crossing and unconstrained.objective_s < constrained.objective_s  # here the diagonal pays off
    assert check_as_plan(unconstrained, rows, base, fleet, times).ok


@pytest.mark.parametrize("solver", ["highs", "cbc"])
def test_a_cut_search_is_reported_as_time_limit(solver):
    # the field test of §5 with three UAVs: proving optimality takes far more than half a second
    rows = tuple(Row(i + 1, (0.0, 50.0 + 100 * i), (1600.0, 50.0 + 100 * i), i + 1) for i in range(9))
    base = (-200.0, 450.0)
    fleet = Fleet.uniform(3, 15.0, 30 * MINUTE, 1, 8 * MINUTE)
    times = travel_times(node_points(base, rows), fleet, EuclideanTransit())
    delays = np.array([fleet.setup_delay(k) for k in (1, 2, 3)])
    result = solve(RoutingInstance(times, delays, np.full(3, 30 * MINUTE)), solver, time_limit_s=0.5)
    assert result.status == "time limit"            # the start solution is always there, never "optimal"
    if result.lower_bound_s is not None:
        assert result.gap > 0 and result.lower_bound_s < result.objective_s
    report = check_as_plan(result, rows, base, fleet, times)
    assert report.ok, report.problems


def test_the_start_solution_flies_blocks_of_rows_back_and_forth():
    fleet, instance = example()
    tours = contiguous_tours(instance)
    # blocks of consecutive rows: 6 then 2 is the best split (25 min), UAV 3 stays home
    assert [rows_flown(tour) for tour in tours] == [6, 2, 0]
    for tour in tours[:2]:
        legs = between_rows_legs(tour)
        assert all(a % 2 == b % 2 for a, b in legs)                       # eqs. 13–14 hold
        assert [(a + 1) // 2 for a in tour[1:-1:2]] == sorted((a + 1) // 2 for a in tour[1:-1:2])
    start = RoutingResult(tours, 25 * MINUTE, None, "time limit")
    report = check_as_plan(start, EXAMPLE_ROWS, EXAMPLE_BASE, fleet, example_times(3))
    assert report.ok, report.problems
    assert report.mission_time_s == pytest.approx(25 * MINUTE)


def test_no_start_solution_when_no_block_split_fits_the_batteries():
    # rows of 500, 500, 400, 400 s and two 900 s batteries: only {500, 400} + {500, 400} fits
    times = np.zeros((2, 9, 9))
    for r, seconds in enumerate((500.0, 500.0, 400.0, 400.0), start=1):
        times[:, 2 * r - 1, 2 * r] = times[:, 2 * r, 2 * r - 1] = seconds
    instance = RoutingInstance(times, np.zeros(2), np.full(2, 900.0))
    assert contiguous_tours(instance) is None
    result = solve(instance)
    assert result.status == "optimal" and result.objective_s == pytest.approx(900.0)


@pytest.mark.parametrize("make", [
    lambda: RoutingInstance(np.zeros((2, 4, 4)), np.zeros(2), np.ones(2)),           # N must be 2R + 1
    lambda: RoutingInstance(np.zeros((2, 5, 4)), np.zeros(2), np.ones(2)),
    lambda: RoutingInstance(np.zeros((2, 5, 5)), np.zeros(3), np.ones(2)),
    lambda: RoutingInstance(np.zeros((2, 5, 5)), np.zeros(2), np.ones(2), uav_count=3),
])
def test_malformed_instances_are_refused(make):
    with pytest.raises(ValueError):
        make()


def test_unknown_objective_is_refused():
    _, instance = example()
    with pytest.raises(ValueError):
        solve(instance, objective="minsum")
