"""Tours over every set of rows (plugin/core/routing/held_karp.py) and the exact set partitioning over
them (plugin/core/routing/set_partition.py), checked against brute force: every order and direction of
every set, every split of the rows among the UAVs (helpers.best_tour, helpers.brute_force_optimum), none
of which shares code with the planner.
"""

from itertools import combinations
from math import inf

import numpy as np
import pytest
from helpers import (
    SMALL,
    as_result,
    best_tour,
    brute_force_optimum,
    check_as_plan,
    geometric,
    never,
    ragged,
    rectangle,
    row_times,
)
from uavcoverage.plugin.core.errors import SolveCancelled
from uavcoverage.plugin.core.mission.fleet import Fleet
from uavcoverage.plugin.core.routing import pipeline
from uavcoverage.plugin.core.routing import set_partition as tour_partition
from uavcoverage.plugin.core.routing.graph import path_time
from uavcoverage.plugin.core.routing.held_karp import TooManyTours, quickest_tour, tour_table
from uavcoverage.plugin.core.routing.heuristic import heuristic_tours
from uavcoverage.plugin.core.routing.instance import RoutingInstance
from uavcoverage.plugin.core.routing.pipeline import PipelineSettings, solve_by_pipeline


def partition(instance, known=None, time_limit_s=20.0):
    return tour_partition.solve_by_partition(instance, known, "highs", float("inf"), time_limit_s, 0.0, never)


def rows_of(tour) -> list[int]:
    return sorted({(node - 1) // 2 for node in tour[1:-1]})


@pytest.mark.parametrize("avoid_diagonals", [True, False])
@pytest.mark.parametrize("seed", [3, 8])
def test_the_table_holds_every_set_within_the_cap_with_its_least_flight(seed, avoid_diagonals):
    rows, base = ragged(5, seed), (400.0, -120.0)
    times, _ = geometric(rows, base, Fleet.uniform(1, 12.0, 3600.0, 1, 0.0), avoid_diagonals)
    exact = {sum(1 << r for r in subset): best_tour(times[0], list(subset), avoid_diagonals, inf)
             for size in range(1, 6) for subset in combinations(range(5), size)}
    cap = float(np.median(list(exact.values())))                  # half the sets fit
    table = tour_table(times[0], 5, avoid_diagonals, cap)
    listed = dict(zip(table.masks.tolist(), table.flights.tolist()))
    assert set(listed) == {mask for mask, flight in exact.items() if flight <= cap}
    for mask, flight in listed.items():
        assert flight == pytest.approx(exact[mask], rel=1e-12)


@pytest.mark.parametrize("avoid_diagonals", [True, False])
def test_the_quickest_tour_flies_the_rows_it_was_given_in_the_least_time(avoid_diagonals):
    rows, base = ragged(6, 5), (-80.0, 300.0)
    times, _ = geometric(rows, base, Fleet.uniform(1, 12.0, 3600.0, 1, 0.0), avoid_diagonals)
    for chosen in ([4], [0, 2, 5], [1, 2, 3, 4], list(range(6))):
        tour = quickest_tour(times[0], chosen, avoid_diagonals)
        assert tour[0] == tour[-1] == 0 and rows_of(tour) == chosen and len(tour) == 2 * len(chosen) + 2
        pairs = list(zip(tour[1:-1:2], tour[2:-1:2]))
        assert all((a + 1) // 2 == (b + 1) // 2 for a, b in pairs)             # whole rows, end to end
        if avoid_diagonals:                                                      # eqs. 13–14
            assert all(a % 2 == b % 2 for (_, a), (b, _) in zip(pairs, pairs[1:]))
        assert path_time(times[0], tour) == pytest.approx(best_tour(times[0], chosen, avoid_diagonals, inf))


def test_a_layer_past_the_state_budget_is_refused():
    times, _ = geometric(rectangle(8), (-100.0, 0.0), Fleet.uniform(1, 10.0, 36000.0, 1, 0.0))
    with pytest.raises(TooManyTours):
        tour_table(times[0], 8, True, inf, max_states=200)
    with pytest.raises(TooManyTours):
        tour_table(times[0], 8, True, inf, should_stop=lambda: True)


@pytest.mark.parametrize("with_known_plan", [False, True])
@pytest.mark.parametrize("avoid_diagonals", [True, False])
@pytest.mark.parametrize("case", list(SMALL), ids=list(SMALL))
def test_the_partition_optimum_is_the_brute_force_one(case, avoid_diagonals, with_known_plan):
    rows, base, fleet = SMALL[case]
    times, instance = geometric(rows, base, fleet, avoid_diagonals)
    known = heuristic_tours(instance) if with_known_plan else None
    result = partition(instance, known)
    assert result.status == "optimal"
    assert result.objective_s == pytest.approx(brute_force_optimum(instance), rel=1e-7)
    assert result.lower_bound_s == pytest.approx(result.objective_s, rel=1e-9)
    assert check_as_plan(result, rows, base, fleet, times).ok


@pytest.mark.parametrize("count", [1, 2, 3])
def test_a_forced_number_of_uavs_is_flown(count):
    rows, base, fleet = rectangle(5, 900.0), (-50.0, 100.0), Fleet.uniform(3, 10.0, 3600.0, 1, 60.0)
    times, instance = geometric(rows, base, fleet, uav_count=count)
    result = partition(instance)
    assert result.status == "optimal" and sum(1 for tour in result.tours if tour) == count
    assert result.objective_s == pytest.approx(brute_force_optimum(instance), rel=1e-7)
    assert check_as_plan(result, rows, base, fleet, times).ok


def test_a_known_optimal_plan_is_proven_optimal_and_kept():
    rows, base, fleet = SMALL["ragged, 3 UAVs"]
    _, instance = geometric(rows, base, fleet)
    best = partition(instance)
    again = partition(instance, best.tours)                 # nothing beats it: the master is infeasible
    assert again.status == "optimal" and again.tours == best.tours and again.gap == 0.0


def test_without_a_plan_an_impossible_mission_is_proven_infeasible():
    # three rows of 500 s, two UAVs with 900 s of battery: each can fly one row at most
    instance = RoutingInstance(row_times([500.0] * 3), np.zeros(2), np.full(2, 900.0))
    assert brute_force_optimum(instance) == inf
    assert partition(instance).status == "infeasible"


def test_too_many_sets_leave_the_instance_to_the_milp(monkeypatch):
    rows, base, fleet = SMALL["ragged, base inside"]
    times, instance = geometric(rows, base, fleet)
    monkeypatch.setattr(tour_partition, "MAX_TABLE_STATES", 10)
    assert partition(instance) is None
    built = []
    real = pipeline.solve_strong_milp

    def recording(*args, **kwargs):
        built.append(True)
        return real(*args, **kwargs)

    monkeypatch.setattr(pipeline, "solve_strong_milp", recording)
    # so the bound cannot end it
    monkeypatch.setattr(pipeline, "heuristic_tours", lambda *args, **kwargs: None)
    result = solve_by_pipeline(instance, PipelineSettings("highs", 0.0, never), 20.0)
    assert built and result.status == "optimal"
    assert result.objective_s == pytest.approx(brute_force_optimum(instance), rel=1e-7)
    assert check_as_plan(result, rows, base, fleet, times).ok


def refuse_to_build(monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("the master was built")

    monkeypatch.setattr(tour_partition, "_Master", refuse)


@pytest.mark.parametrize("limit", ["BUILD_RATE", "MAX_MEMBERSHIPS"])
def test_a_master_too_large_to_build_in_the_time_left_or_at_all_is_not_built(monkeypatch, limit):
    rows, base, fleet = SMALL["ragged, base inside"]
    _, instance = geometric(rows, base, fleet)
    assert partition(instance, time_limit_s=20.0) is not None
    refuse_to_build(monkeypatch)
    monkeypatch.setattr(tour_partition, limit, 1)        # one row membership (per second)
    assert partition(instance, time_limit_s=20.0) is None


def test_sets_that_cannot_cover_every_row_prove_the_known_plan_without_a_master(monkeypatch):
    # one UAV: the only set that could beat a plan is all the rows, flown quicker than the best tour over them
    rows, base, _ = SMALL["ragged, 3 UAVs"]
    fleet = Fleet.uniform(1, 12.0, 5000.0, 1, 60.0)
    times, instance = geometric(rows, base, fleet)
    best = partition(instance)
    assert best.status == "optimal"
    refuse_to_build(monkeypatch)
    again = partition(instance, best.tours)
    assert again.status == "optimal" and again.tours == best.tours
    assert again.lower_bound_s == again.objective_s
    route = best.tours[0]
    assert again.objective_s == pytest.approx(
        60.0 + sum(times[0, a, b] for a, b in zip(route, route[1:])), rel=1e-9)


def test_a_row_no_uav_can_fly_proves_infeasibility_without_a_master(monkeypatch):
    # row 2 alone takes 1000 s, the batteries allow 900
    instance = RoutingInstance(row_times([100.0, 1000.0]), np.zeros(2), np.full(2, 900.0))
    refuse_to_build(monkeypatch)
    assert partition(instance).status == "infeasible"


def test_the_strong_model_proves_twelve_rows_and_four_uavs_by_partition():
    # 12 rows, 4 UAVs, 2 operators: beyond brute force; the MILP must not be needed (max_legs=0: no
    # model is small enough to be handed to it, so only the stages before it can prove optimality)
    rows, base, fleet = ragged(12, 21), (500.0, -200.0), Fleet.uniform(4, 12.0, 1500.0, 2, 90.0)
    times, instance = geometric(rows, base, fleet)
    result = solve_by_pipeline(instance, PipelineSettings("highs", 0.0, never, max_legs=0), 30.0)
    assert result.status == "optimal" and result.gap == pytest.approx(0.0, abs=1e-9)
    assert result.objective_s <= as_result(instance, heuristic_tours(instance)).objective_s + 1e-9
    report = check_as_plan(result, rows, base, fleet, times)
    assert report.ok and report.mission_time_s == pytest.approx(result.objective_s, rel=1e-9)


def test_cbc_reaches_the_same_optimum():
    rows, base, fleet = SMALL["mixed fleet"]
    _, instance = geometric(rows, base, fleet)
    result = tour_partition.solve_by_partition(instance, None, "cbc", float("inf"), 30.0, 0.0, never)
    assert result.status == "optimal"
    assert result.objective_s == pytest.approx(brute_force_optimum(instance), rel=1e-7)


def test_a_cancel_while_listing_tours_stops_the_solve():
    rows, base, fleet = SMALL["ragged, base inside"]
    _, instance = geometric(rows, base, fleet)
    asked = []

    def canceled_on_second_question() -> bool:
        asked.append(True)
        return len(asked) > 1

    with pytest.raises(SolveCancelled):
        tour_partition.solve_by_partition(instance, None, "highs", float("inf"), 20.0, 0.0,
                                          canceled_on_second_question)


def test_an_accepted_gap_gives_a_bound_that_still_holds():
    rows, base, fleet = SMALL["ragged, 3 UAVs"]
    _, instance = geometric(rows, base, fleet)
    result = tour_partition.solve_by_partition(instance, None, "highs", float("inf"), 20.0, 0.05, never)
    optimum = brute_force_optimum(instance)
    assert result.status == "optimal" and result.gap <= 0.05 + 1e-12
    assert result.lower_bound_s <= optimum * (1 + 1e-9) <= result.objective_s * (1 + 1e-9)
