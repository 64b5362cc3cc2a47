"""The route LP bound of plugin/core/routing/route_bound.py: never above a true optimum, never above a
plan the heuristic finds, never below the combinatorial bound of bounds.py, and it stops when told.

The optima come from an exhaustive partition of the rows among the UAV slots, each slot's part flown by
its quickest tour from held_karp.tour_table (every set of rows with its exact least flight), with the
launch order and forced count of eqs. 5–16: no code shared with route_bound's pricing.
"""
from __future__ import annotations

from collections.abc import Callable
from itertools import product
from math import inf

import numpy as np
import pytest
from helpers import field_fleet, geometric, never, ragged, rectangle, row_times, triangle
from hypothesis import given, settings
from hypothesis import strategies as st
from uavcoverage.plugin.core.errors import SolveCancelled
from uavcoverage.plugin.core.routing import pipeline
from uavcoverage.plugin.core.routing.backends import SolveOutcome
from uavcoverage.plugin.core.routing.bounds import mission_lower_bound
from uavcoverage.plugin.core.routing.budget import TOLERANCE
from uavcoverage.plugin.core.routing.held_karp import tour_table
from uavcoverage.plugin.core.routing.heuristic import heuristic_tours
from uavcoverage.plugin.core.routing.instance import NO_SOLUTION, RoutingInstance
from uavcoverage.plugin.core.routing.pipeline import PipelineSettings, solve_by_pipeline
from uavcoverage.plugin.core.routing.route_bound import route_bound_details, route_lower_bound

SLACK = 1e-9


def partition_optimum(instance: RoutingInstance, mission: Callable[[list[float]], float] = max) -> float:
    """min over every split of the rows among the slots (launched in order), each slot flying its rows in
    their quickest order, of ``mission`` of the landings T_k (max_k T_k: eq. 5); inf if none fits."""
    rows, slots = (instance.node_count - 1) // 2, instance.slot_count
    flights = []
    for k in range(slots):
        table = tour_table(np.asarray(instance.times[k]), rows, instance.avoid_diagonals,
                           float(instance.batteries[k]))
        flights.append(dict(zip(table.masks.tolist(), table.flights.tolist())))
    best = inf
    for owner in product(range(slots), repeat=rows):
        used = sorted(set(owner))
        if used != list(range(len(used))):
            continue
        if instance.uav_count is not None and len(used) != instance.uav_count:
            continue
        masks = [sum(1 << r for r in range(rows) if owner[r] == k) for k in used]
        best = min(best, mission([instance.setup_delays[k] + flights[k].get(mask, inf)
                                  for k, mask in zip(used, masks)]))
    return best


@st.composite
def asymmetric_instances(draw):
    rows = draw(st.integers(1, 7))
    slots = draw(st.integers(1, 3 if rows <= 6 else 2))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    size = 2 * rows + 1
    base = rng.uniform(1.0, 60.0, (size, size))
    times = np.stack([base * rng.uniform(0.7, 1.4, (size, size)) for _ in range(slots)]) \
        if draw(st.booleans()) else np.repeat(base[None], slots, axis=0)
    delays = np.sort(rng.uniform(0.0, 80.0, slots)) if draw(st.booleans()) else np.zeros(slots)
    batteries = np.full(slots, draw(st.sampled_from([1e5, 400.0, 250.0, 150.0])))
    forced = draw(st.sampled_from([None, *range(1, slots + 1)]))
    return RoutingInstance(times, delays, batteries, draw(st.booleans()), forced)


@settings(max_examples=60, deadline=None)
@given(asymmetric_instances())
def test_the_route_bound_never_exceeds_the_optimum_and_never_falls_below_the_combinatorial_one(instance):
    optimum = partition_optimum(instance)
    combinatorial = mission_lower_bound(instance)
    upper = 2 * optimum + 100.0 if optimum < inf else 10_000.0     # room above the optimum to overshoot
    bound = route_lower_bound(instance, upper)
    refined = route_lower_bound(instance, upper, refine=True)
    assert refined >= bound >= combinatorial
    assert refined <= optimum * (1 + SLACK)
    if optimum < inf:          # searched from the optimum itself: its first trial in seconds is just below it
        assert route_lower_bound(instance, optimum, refine=True) <= optimum * (1 + SLACK)


@pytest.mark.parametrize("rows", [rectangle(9), ragged(12, 3), triangle(10)])
@pytest.mark.parametrize("uavs", [2, 4])
def test_the_route_bound_is_below_every_plan_the_heuristic_finds(rows, uavs):
    _, instance = geometric(rows, (-200.0, -100.0), field_fleet(uavs))
    plans = [heuristic_tours(instance, 0.2, seed=seed) for seed in range(3)]
    missions = [instance.mission_time(tours) for tours in plans if tours is not None]
    details = route_bound_details(instance, 2 * max(missions))
    assert details.bound >= details.combinatorial == mission_lower_bound(instance)
    assert details.bound <= min(missions) * (1 + SLACK)


def test_the_route_bound_is_stronger_where_the_rows_do_not_pack():
    # five rows of 100 s, legs free, 3 UAVs with 250 s batteries: each UAV flies at most two rows, so three
    # fly; by work alone 5 × 100 / 3 would do, by row counts 200 s (2 + 2 + 1); the route LP agrees on 200 s
    instance = RoutingInstance(row_times([100.0] * 5, 3), np.zeros(3), np.full(3, 250.0))
    assert route_lower_bound(instance, 400.0) == pytest.approx(200.0, rel=1e-3)
    assert route_lower_bound(instance, 400.0) <= partition_optimum(instance) * (1 + SLACK)


def test_the_route_bound_sees_far_rows_the_work_totals_miss():
    # two slots, asymmetric random legs: on this seed the route LP lifts the bound well above bounds.py's
    rng = np.random.default_rng(1)
    times = rng.uniform(5.0, 50.0, (2, 13, 13))
    instance = RoutingInstance(times, np.array([0.0, 10.0]), np.full(2, 1e4))
    bound, optimum = route_lower_bound(instance, 1000.0), partition_optimum(instance)
    assert mission_lower_bound(instance) * 1.2 < bound <= optimum * (1 + SLACK)


def test_the_search_in_seconds_lifts_the_bound_the_floors_of_the_first_grid_hold_down():
    # the instance above: on the first grid (δ = 0.5 s) the LP stops 1.4 s below the optimum; after the finer
    # grids, priced in seconds (eq. 59), it closes all but a thousandth of a second of it (its bisection's
    # width), and never passes it
    rng = np.random.default_rng(1)
    instance = RoutingInstance(rng.uniform(5.0, 50.0, (2, 13, 13)), np.array([0.0, 10.0]), np.full(2, 1e4))
    first, optimum = route_bound_details(instance, 1000.0), partition_optimum(instance)
    refined = route_bound_details(instance, 1000.0, refine=True)
    assert not first.in_seconds and refined.in_seconds and refined.refined >= 2
    assert first.bound < optimum - 1.0
    assert optimum - 0.002 < refined.bound <= optimum * (1 + SLACK)


def test_the_search_in_seconds_proves_an_optimal_plan_optimal_where_the_grid_cannot():
    # five rows, two slots, random asymmetric legs: searched from the optimum itself, the grid's LP stops a
    # tenth of a second short of it; the first trial in seconds, just below it, is proven at once
    rng = np.random.default_rng(0)
    instance = RoutingInstance(rng.uniform(5.0, 50.0, (2, 11, 11)), np.array([0.0, 10.0]), np.full(2, 1e4))
    optimum = partition_optimum(instance)
    grid = route_bound_details(instance, optimum)
    seconds = route_bound_details(instance, optimum, refine=True)
    assert grid.bound < optimum - 0.05
    assert seconds.bound == pytest.approx(optimum / (1 + TOLERANCE), rel=1e-12)


def test_the_route_bound_stops_when_told_with_the_combinatorial_bound():
    _, instance = geometric(ragged(12, 5), (-200.0, -100.0), field_fleet(3))
    calls = []

    def stop() -> bool:
        calls.append(1)
        return True

    details = route_bound_details(instance, 10 * mission_lower_bound(instance), should_stop=stop)
    assert calls and not details.complete
    assert details.bound == details.combinatorial


def test_an_upper_end_at_or_below_the_known_bound_returns_it_untouched():
    instance = RoutingInstance(row_times([100.0] * 4), np.zeros(2), np.full(2, 3600.0))
    assert route_lower_bound(instance, 150.0, lower_s=200.0) == 200.0


def _milp_finds_nothing(*args, **kwargs):
    return None, SolveOutcome(NO_SOLUTION, None)


def _large_path(monkeypatch):
    """The pipeline as on instances too large for the set partitioning, the MILP finding nothing."""
    monkeypatch.setattr(pipeline, "solve_by_partition", lambda *args, **kwargs: None)
    monkeypatch.setattr(pipeline, "solve_strong_milp", _milp_finds_nothing)


def test_the_pipeline_reports_the_route_bound_after_its_first_plan(monkeypatch):
    _large_path(monkeypatch)
    _, instance = geometric(ragged(12, 5), (-200.0, -100.0), field_fleet(3))
    heard = []
    result = solve_by_pipeline(instance, PipelineSettings("highs", 0.0, never, on_progress=lambda best, bound:
                                                          heard.append((best, bound))), 20.0)
    combinatorial = mission_lower_bound(instance)
    assert heard[0][1] == pytest.approx(combinatorial)          # the first plan comes with today's bound
    assert result.lower_bound_s > combinatorial * (1 + 1e-6)
    assert result.lower_bound_s <= result.objective_s
    assert max(bound for _, bound in heard) == pytest.approx(result.lower_bound_s)


def test_a_cancel_during_the_route_bound_stops_the_solve(monkeypatch):
    _large_path(monkeypatch)
    _, instance = geometric(ragged(12, 5), (-200.0, -100.0), field_fleet(3))
    asked = []
    real = pipeline.route_lower_bound

    def cancel_inside(*args, **kwargs):
        asked.append(1)
        return real(*args, **kwargs)

    monkeypatch.setattr(pipeline, "route_lower_bound", cancel_inside)
    with pytest.raises(SolveCancelled):
        solve_by_pipeline(instance, PipelineSettings("highs", 0.0, lambda: bool(asked)), 20.0)
    assert asked


def test_each_higher_bound_is_heard_as_it_is_proven():
    _, instance = geometric(ragged(10, 2), (-200.0, -100.0), field_fleet(3))
    heard: list[float] = []
    details = route_bound_details(instance, 2 * mission_lower_bound(instance), on_bound=heard.append)
    assert heard and heard == sorted(heard) and len(heard) == details.certified
    assert heard[-1] == pytest.approx(details.bound) and details.two_cycle_free
