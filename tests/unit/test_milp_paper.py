"""The routing MILP (eqs. 5–16) against the worked example of §3.2 and the effects shown in §4.

Every coverage solution is turned into a plan here, by hand, and checked by the independent
validator; expected numbers come from the paper or are recomputed in the test.
"""

from itertools import pairwise

import numpy as np
import pytest
from helpers import (
    EXAMPLE_BASE,
    EXAMPLE_ROWS,
    FIELD_BASE,
    FIELD_ROWS,
    MINUTE,
    SQUARE,
    SQUARE_BASE,
    TWO_FREE_UAVS,
    check_as_plan,
    example,
    example_times,
    field_fleet,
    geometric,
    legs_between_rows,
    never,
    row_times,
    rows_flown,
    triangle,
)
from uavcoverage.plugin.core.routing.instance import RoutingInstance, RoutingResult
from uavcoverage.plugin.core.routing.paper_model import contiguous_tours, solve_paper_model


def solve(instance, solver="highs", time_limit_s=20.0, **kwargs):
    return solve_paper_model(instance, solver, time_limit_s, 0.0, never, **kwargs)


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


def traversed(tours, position: int) -> bool:
    row = {2 * position - 1, 2 * position}
    return any({a, b} == row for tour in tours for a, b in pairwise(tour))


def test_row_constraint_makes_the_solution_a_coverage():
    # Fig. 6: two UAVs, a square area (4 rows of 400 m, 100 m apart), no setup time
    fleet = TWO_FREE_UAVS
    times, instance = geometric(SQUARE, SQUARE_BASE, fleet, avoid_diagonals=False)
    covering = solve(instance)
    assert covering.status == "optimal"
    assert all(traversed(covering.tours, p) for p in range(1, 5))          # Fig. 6b
    report = check_as_plan(covering, SQUARE, SQUARE_BASE, fleet, times)
    assert report.ok, report.problems

    _, without = geometric(SQUARE, SQUARE_BASE, fleet, avoid_diagonals=False, enforce_row_traversal=False)
    mtsp = solve(without)                                                   # Fig. 6a: an mTSP tour
    assert mtsp.status == "optimal"
    assert mtsp.objective_s < covering.objective_s - 1.0
    assert not all(traversed(mtsp.tours, p) for p in range(1, 5))
    assert not check_as_plan(mtsp, SQUARE, SQUARE_BASE, fleet, times).ok


def test_diagonal_constraints_keep_transits_on_one_side():
    # Fig. 7: two UAVs over a triangle, base beside its right corner, no setup time
    rows, base, fleet = triangle(5), (650.0, 150.0), TWO_FREE_UAVS
    times, with_13_14 = geometric(rows, base, fleet, avoid_diagonals=True)
    constrained = solve(with_13_14)
    assert constrained.status == "optimal"
    legs = [leg for tour in constrained.tours for leg in legs_between_rows(tour)]
    assert legs and all(a % 2 == b % 2 for a, b in legs)                   # start→start or end→end
    report = check_as_plan(constrained, rows, base, fleet, times)
    assert report.ok, report.problems

    _, free = geometric(rows, base, fleet, avoid_diagonals=False)
    unconstrained = solve(free)
    assert unconstrained.status == "optimal"
    assert constrained.objective_s >= unconstrained.objective_s - 1e-6    # never shorter (7.26 vs 7.11 min)
    legs = [leg for tour in unconstrained.tours for leg in legs_between_rows(tour)]
    crossing = [(a, b) for a, b in legs if a % 2 != b % 2]
    assert crossing and unconstrained.objective_s < constrained.objective_s  # here the diagonal pays off
    assert check_as_plan(unconstrained, rows, base, fleet, times).ok


@pytest.mark.parametrize("solver", ["highs", "cbc"])
def test_a_cut_search_is_reported_as_time_limit(solver):
    # the field test of §5 with three UAVs: proving optimality takes far more than half a second
    rows, base, fleet = FIELD_ROWS, FIELD_BASE, field_fleet(3)
    times, instance = geometric(rows, base, fleet)
    result = solve(instance, solver, time_limit_s=0.5)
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
        legs = legs_between_rows(tour)
        assert all(a % 2 == b % 2 for a, b in legs)                       # eqs. 13–14 hold
        assert [(a + 1) // 2 for a in tour[1:-1:2]] == sorted((a + 1) // 2 for a in tour[1:-1:2])
    start = RoutingResult(tours, 25 * MINUTE, None, "time limit")
    report = check_as_plan(start, EXAMPLE_ROWS, EXAMPLE_BASE, fleet, example_times(3))
    assert report.ok, report.problems
    assert report.mission_time_s == pytest.approx(25 * MINUTE)


def test_no_start_solution_when_no_block_split_fits_the_batteries():
    # rows of 500, 500, 400, 400 s and two 900 s batteries: only {500, 400} + {500, 400} fits
    instance = RoutingInstance(row_times((500.0, 500.0, 400.0, 400.0)), np.zeros(2), np.full(2, 900.0))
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
