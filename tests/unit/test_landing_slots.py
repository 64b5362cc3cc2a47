"""Landing slots (``LANDING_INTERVAL``, eqs. 53–55 of :mod:`.routing.landing`): the bounds count them and stay
below the best spaced plan found by brute force, an optimum of the offset delays is never called the optimum
of the spaced mission, and the plan built lands every UAV in its slot by the mission time the routing planned,
all re-checked here from the tours and routes themselves."""
from __future__ import annotations

from itertools import pairwise
from math import inf, pi

import numpy as np
import pytest
from helpers import rectangle
from hypothesis import given, settings
from hypothesis import strategies as st
from test_flight_model import FW_BASE, FW_MODEL, FW_ROWS, FW_SPEED
from test_route_bound import partition_optimum
from test_separation import MULTI
from uavcoverage.plugin.core.flight.legs import flight_times
from uavcoverage.plugin.core.mission.fleet import Fleet, Uav
from uavcoverage.plugin.core.mission.separation import SeparationRules
from uavcoverage.plugin.core.plan_builder import PlanBuilder, spaced_routes
from uavcoverage.plugin.core.planner import SolveOptions, plan_mission
from uavcoverage.plugin.core.routing import pipeline
from uavcoverage.plugin.core.routing.bounds import mission_lower_bound
from uavcoverage.plugin.core.routing.budget import Deadline
from uavcoverage.plugin.core.routing.graph import path_time
from uavcoverage.plugin.core.routing.instance import OPTIMAL, RoutingInstance
from uavcoverage.plugin.core.routing.landing import landing_offsets, offsets_against
from uavcoverage.plugin.core.routing.pipeline import PipelineSettings, solve_by_pipeline
from uavcoverage.plugin.core.routing.route_bound import route_bound_details, route_lower_bound

SLACK = 1e-9


def spaced_mission(arrivals: list[float], interval_s: float) -> float:
    """The last landing when the UAVs, arriving at ``arrivals``, land in that order each ``interval_s`` after
    the one before (a UAV waits as long as it must): max_i (a_(i) + (m − i)·Δ) over the sorted arrivals."""
    ordered = sorted(arrivals)
    return max(a + (len(ordered) - 1 - i) * interval_s for i, a in enumerate(ordered))


def spaced_optimum(times: np.ndarray, delays: np.ndarray, batteries: np.ndarray, interval_s: float,
                   avoid_diagonals: bool) -> float:
    """Brute force: the least :func:`spaced_mission` over every split of the rows among slots launched in
    order, each slot flying its rows in their quickest order within its battery; inf if none fits."""
    instance = RoutingInstance(np.asarray(times, dtype=float), np.asarray(delays, dtype=float),
                               np.asarray(batteries, dtype=float), avoid_diagonals)
    return partition_optimum(instance, lambda landings: spaced_mission(landings, interval_s))


def offset_instance(times, delays, batteries, interval_s, avoid_diagonals=True) -> RoutingInstance:
    """The routing's instance as the planner makes it: the delays with the offsets k·Δ of eq. 53 in them."""
    offsets = landing_offsets(len(delays), interval_s)
    return RoutingInstance(np.asarray(times, dtype=float), np.asarray(delays, dtype=float) + offsets,
                           np.asarray(batteries, dtype=float), avoid_diagonals, landing_offsets=offsets,
                           landing_interval_s=interval_s)


@st.composite
def spaced_jobs(draw):
    rows = draw(st.integers(1, 6))
    slots = draw(st.integers(2, 3))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    size = 2 * rows + 1
    base = rng.uniform(1.0, 60.0, (size, size))
    times = np.stack([base * rng.uniform(0.8, 1.3, (size, size)) for _ in range(slots)]) \
        if draw(st.booleans()) else np.repeat(base[None], slots, axis=0)
    delays = np.sort(rng.uniform(0.0, 80.0, slots)) if draw(st.booleans()) else np.zeros(slots)
    batteries = np.full(slots, draw(st.sampled_from([1e5, 400.0, 250.0])))
    return times, delays, batteries, draw(st.sampled_from([10.0, 45.0, 120.0])), draw(st.booleans())


@settings(max_examples=60, deadline=None)
@given(spaced_jobs())
def test_the_bounds_with_landing_slots_stay_below_the_best_spaced_plan_and_above_the_unspaced_bounds(job):
    times, delays, batteries, interval, diagonals = job
    optimum = spaced_optimum(times, delays, batteries, interval, diagonals)
    spaced = offset_instance(times, delays, batteries, interval, diagonals)
    unspaced = RoutingInstance(times, delays, batteries, diagonals)
    combinatorial = mission_lower_bound(spaced)
    assert mission_lower_bound(unspaced) <= combinatorial * (1 + SLACK)
    assert combinatorial <= optimum * (1 + SLACK)
    upper = 2 * optimum + 100.0 if optimum < inf else 10_000.0
    bound = route_lower_bound(spaced, upper)
    assert combinatorial <= bound <= optimum * (1 + SLACK)
    assert route_lower_bound(unspaced, upper) <= bound * (1 + 1e-4)     # both bisect to 1e-4 of T


def test_with_landing_slots_the_refined_search_ends_on_the_finer_grids():
    # the landing positions (eq. 57) are priced on grids only: the refined search ends with its finer grids of
    # eq. 58 there, each no weaker than the one before and none above the best spaced plan
    rng = np.random.default_rng(1)
    times, delays, batteries = rng.uniform(5.0, 50.0, (2, 13, 13)), np.array([0.0, 10.0]), np.full(2, 1e4)
    spaced = offset_instance(times, delays, batteries, 20.0)
    first, refined = route_bound_details(spaced, 1000.0), route_bound_details(spaced, 1000.0, refine=True)
    assert refined.refined >= 2 and not refined.in_seconds
    assert first.bound <= refined.bound <= spaced_optimum(times, delays, batteries, 20.0, True) * (1 + SLACK)


def two_rows(length_s: float) -> np.ndarray:
    """Two rows, every leg 10 s, each row ``length_s`` in either direction, for two identical UAVs."""
    times = np.full((5, 5), 10.0)
    np.fill_diagonal(times, 0.0)
    for start, end in ((1, 2), (3, 4)):
        times[start, end] = times[end, start] = length_s
    return np.repeat(times[None], 2, axis=0)


def test_two_uavs_launched_together_pay_one_landing_interval_and_the_bound_proves_it():
    # one row each (10 + 100 + 10 s) lands both at 120 s; with 60 s between landings the second lands at 180 s
    spaced = offset_instance(two_rows(100.0), [0.0, 0.0], [1e5, 1e5], 60.0, avoid_diagonals=False)
    assert spaced_optimum(two_rows(100.0), np.zeros(2), np.full(2, 1e5), 60.0, False) == pytest.approx(180.0)
    assert mission_lower_bound(spaced) == pytest.approx(180.0, abs=1e-4)
    assert mission_lower_bound(RoutingInstance(two_rows(100.0), np.zeros(2), np.full(2, 1e5), False)) == \
        pytest.approx(120.0)


def test_the_route_lp_assigns_landing_positions_and_proves_the_optimum_the_summed_slots_miss():
    # UAV 1 (no delay) alone can fly the long row in time (10 + 300 + 10 s, arriving at 320 s); UAV 2 (250 s
    # later) flies the short one (10 + 80 + 10 s, arriving at 350 s), 30 s after UAV 1 where 60 s are needed:
    # the best spaced plan lands at 320 and 380 s (one UAV for both rows: 410 s). Summed over both UAVs the
    # landings allow 0 + 320 + 250 + 100 ≤ 2T − 60, T ≥ 365 s only; the landing positions of eq. 57 see that
    # whichever lands first must be down by T − 60 s.
    times = two_rows(80.0)
    times[:, 1, 2] = times[:, 2, 1] = 300.0
    delays, batteries = np.array([0.0, 250.0]), np.full(2, 1e5)
    optimum = spaced_optimum(times, delays, batteries, 60.0, False)
    assert optimum == pytest.approx(380.0)
    instance = offset_instance(times, delays, batteries, 60.0, avoid_diagonals=False)
    assert mission_lower_bound(instance) < 370.0
    assert route_lower_bound(instance, 500.0) == pytest.approx(optimum, rel=2e-4)


def test_three_uavs_landing_in_three_positions_are_bounded_at_their_optimum():
    # rows of 150, 150 and 250 s (every leg 10 s), UAVs launched at 0, 100 and 150 s, 60 s between landings:
    # the best spaced plan (brute force) lands at 380 s; summing the landings proved 346.7 s only. Hall's rows
    # for both later positions (t = 1, 2) are needed to see it.
    times = np.full((7, 7), 10.0)
    np.fill_diagonal(times, 0.0)
    for row, length in enumerate((150.0, 150.0, 250.0)):
        times[2 * row + 1, 2 * row + 2] = times[2 * row + 2, 2 * row + 1] = length
    times = np.repeat(times[None], 3, axis=0)
    delays, batteries = np.array([0.0, 100.0, 150.0]), np.full(3, 1e5)
    optimum = spaced_optimum(times, delays, batteries, 60.0, False)
    assert optimum == pytest.approx(380.0)
    instance = offset_instance(times, delays, batteries, 60.0, avoid_diagonals=False)
    assert route_lower_bound(instance, 500.0) == pytest.approx(optimum, rel=2e-4)


def test_the_offsets_of_the_capacity_bound_go_largest_to_the_smallest_key():
    assert offsets_against(np.array([300.0, 100.0, 200.0]), 10.0).tolist() == [0.0, 20.0, 10.0]
    assert offsets_against(np.array([5.0, 5.0]), 30.0).tolist() == [30.0, 0.0]      # a tie: the first first


def test_an_optimum_of_the_offset_delays_is_not_called_the_optimum_of_the_spaced_mission():
    # UAV 1 (no delay) has battery for the short row only (10 + 100 + 10 s), UAV 2 (100 s later) flies the
    # long one (10 + 300 + 10 s): the best spaced plan lands UAV 1 at 120 s and UAV 2 at 420 s; the offsets
    # k·Δ of eq. 53 land UAV 1 last, so the offset delays' optimum is 420 + 60 = 480 s, which proves nothing
    times = two_rows(100.0)
    times[:, 3, 4] = times[:, 4, 3] = 300.0
    delays, batteries = np.array([0.0, 100.0]), np.array([150.0, 1e5])
    optimum = spaced_optimum(times, delays, batteries, 60.0, False)
    assert optimum == pytest.approx(420.0)
    instance = offset_instance(times, delays, batteries, 60.0, avoid_diagonals=False)
    result = solve_by_pipeline(instance, PipelineSettings("highs", 0.0, lambda: False), 5.0)
    assert result.objective_s == pytest.approx(480.0)
    assert result.status != OPTIMAL
    assert optimum * (1 - 1e-3) <= result.lower_bound_s <= optimum * (1 + SLACK)   # the route LP: 420 s
    arrivals = [instance.takeoff_delays[k] + path_time(times[k], tour) for k, tour in enumerate(result.tours)
                if tour]
    assert spaced_mission(arrivals, 60.0) == pytest.approx(optimum)


@pytest.fixture(scope="module")
def slotted_fixed_wings():
    fleet = Fleet.uniform(3, FW_SPEED, 900.0, 1, 60.0, FW_MODEL, reserve_fraction=0.2)
    rules = SeparationRules(landing_interval_s=75.0, resolve=False)
    return fleet, plan_mission(FW_ROWS, FW_BASE, fleet, SolveOptions(time_limit_s=10.0), separation=rules)


def test_every_fixed_wing_lands_in_its_slot_by_the_mission_time_the_routing_planned(slotted_fixed_wings):
    fleet, plan = slotted_fixed_wings
    routes = sorted(plan.routes, key=lambda route: route.launch_order)
    lands = sorted(route.flown.times[-1] for route in routes)
    assert all(b - a >= 75.0 - 1e-6 for a, b in pairwise(lands))
    # eq. 53 recomputed from the routes: UAV k (from 0) took off by d_k and flew its tour less its hold
    planned = max(fleet.setup_delay(k + 1) + k * 75.0 + route.flight_time_s - route.hold_s
                  for k, route in enumerate(routes))
    assert plan.mission_time_s <= planned + 1e-6
    turn_s = 2 * pi * FW_MODEL.turn_radius_m / FW_SPEED
    for k, route in enumerate(routes):
        assert route.hold_s / turn_s == pytest.approx(round(route.hold_s / turn_s), abs=1e-9)   # whole turns
        assert route.flown.times[0] >= fleet.setup_delay(k + 1) - 1e-9
        assert route.flight_time_s == pytest.approx(route.flown.times[-1] - route.flown.times[0])
        assert route.flight_time_s <= route.uav.usable_flight_s * (1 + 1e-9)


def test_a_wait_shorter_than_a_turn_is_spent_on_the_ground_and_lands_exactly_in_the_slot():
    # two fixed wings, one operator setting each up in 10 s, one row each: they arrive 10 s apart, so the
    # second, the last to take off (its later take-off holds back no other), waits 10 s on the ground
    fleet = Fleet.uniform(2, FW_SPEED, 900.0, 1, 10.0, FW_MODEL, reserve_fraction=0.2)
    rules = SeparationRules(landing_interval_s=20.0, resolve=False)
    plan = plan_mission(rectangle(2, 1200.0, 105.0), FW_BASE, fleet,
                        SolveOptions(time_limit_s=5.0, uav_count=2), separation=rules)
    first, second = sorted(plan.routes, key=lambda route: route.flown.times[-1])
    assert second.flown.times[-1] - first.flown.times[-1] >= 20.0 - 1e-6
    turn_s = 2 * pi * FW_MODEL.turn_radius_m / FW_SPEED
    assert turn_s > 20.0                                  # so no whole turn fits: the wait is on the ground
    assert second.hold_s == 0.0 and second.launch_s > fleet.setup_delay(2) + 1.0   # on the ground, not aloft
    unspaced = [route.flown.times[-1] - route.flown.times[0] + fleet.setup_delay(k + 1)
                for k, route in enumerate(sorted(plan.routes, key=lambda route: route.launch_order))]
    assert plan.mission_time_s == pytest.approx(spaced_mission(unspaced, 20.0), abs=1e-6)


def test_a_uav_that_cannot_wait_aloft_lands_before_the_one_ahead_that_took_off_after_it():
    # A takes off first and flies four rows to its battery's end; B, a launch interval (60 s) later, flies one
    # row and arrives 54 s before A. A cannot hold, and a later take-off of A would push B's along (the launch
    # interval): A lands as it arrives, B waits in the air to land 60 s after it
    rows = tuple(rectangle(4, 600.0, 100.0))
    base = (-100.0, -100.0)
    times = flight_times(base, rows, Fleet.uniform(2, 10.0, 3600.0, 2, 0.0, MULTI))
    tours = {(0, 1): (0, 1, 2, 4, 3, 5, 6, 0), (1, 1): (0, 8, 7, 0)}
    flight_a, flight_b = path_time(times[0], tours[(0, 1)]), path_time(times[1], tours[(1, 1)])
    assert 0.0 < flight_a - (60.0 + flight_b) < 60.0
    uavs = (Uav("A", 10.0, flight_a / 0.8, MULTI, 0.2), Uav("B", 10.0, 3600.0, MULTI, 0.2))
    fleet = Fleet(uavs, 2, 0.0, 60.0)
    builder = PlanBuilder(rows, base, fleet, times, tours, [(0, 1), (1, 1)])
    routes, _, _ = spaced_routes(builder, SeparationRules(landing_interval_s=60.0, resolve=False))
    a, b = sorted(routes, key=lambda route: route.launch_order)
    assert (a.launch_s, a.hold_s) == (0.0, 0.0) and a.land_s == pytest.approx(flight_a)
    assert b.launch_s == pytest.approx(60.0) and b.land_s == pytest.approx(flight_a + 60.0)
    assert b.hold_s == pytest.approx(flight_a + 60.0 - (60.0 + flight_b))


def test_a_solver_s_own_bound_on_the_offset_delays_is_never_shown_above_the_bound_of_the_solve():
    heard: list[tuple[float, float]] = []
    settings = PipelineSettings("highs", 0.0, lambda: False, on_progress=lambda *pair: heard.append(pair))
    offsets = offset_instance(two_rows(100.0), [0.0, 0.0], [1e5, 1e5], 60.0, avoid_diagonals=False)
    for instance, shown in ((offsets, 150.0), (RoutingInstance(two_rows(100.0), np.zeros(2), np.full(2, 1e5)),
                                                170.0)):
        run = pipeline._Solve(instance, settings, Deadline(1.0), None, [], lower=150.0)
        hook = run.solver_progress
        assert hook is not None
        hook(200.0, 170.0)                       # a MILP's (best, bound) report
        assert heard[-1] == (200.0, shown)


def test_a_solver_s_worse_plan_or_bound_never_takes_the_solve_s_back_in_the_log():
    heard: list[tuple[float, float]] = []
    settings = PipelineSettings("highs", 0.0, lambda: False, on_progress=lambda *pair: heard.append(pair))
    instance = RoutingInstance(two_rows(100.0), np.zeros(2), np.full(2, 1e5))
    best = ((0, 1, 2, 3, 4, 0), ())
    run = pipeline._Solve(instance, settings, Deadline(1.0), None, [], lower=150.0, start=best)
    hook = run.solver_progress
    assert hook is not None
    flown = instance.mission_time(best)
    hook(flown + 50.0, 120.0)                    # the MILP's root: a worse incumbent, a weaker bound
    assert heard[-1] == (flown, 150.0)
    hook(flown - 1.0, 160.0)                     # then better than the solve's own
    assert heard[-1] == (flown - 1.0, 160.0)
