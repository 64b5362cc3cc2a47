"""Several sorties per UAV (issue 17): the crew's schedule, the bound, the exact search against brute force,
the search's plans checked by the independent validator, the paper's problem unchanged, and a mixed fleet
whose table order does not matter."""
from __future__ import annotations

import itertools
import time
from dataclasses import replace

import numpy as np
import pytest
from helpers import brute_force_sorties, geometric, least_work_by_count, ragged, rectangle
from hypothesis import given, settings
from hypothesis import strategies as st
from uavcoverage.plugin.core import planner
from uavcoverage.plugin.core.errors import InfeasibleMission, PlanningError
from uavcoverage.plugin.core.mission.crew_check import check_crew
from uavcoverage.plugin.core.mission.fleet import Fleet, Uav
from uavcoverage.plugin.core.mission.plan import CHARGE, SETUP, SWAP, Task
from uavcoverage.plugin.core.mission.separation import SeparationRules
from uavcoverage.plugin.core.mission.validate import validate_plan
from uavcoverage.plugin.core.plan_builder import build_sortie_plan
from uavcoverage.plugin.core.planner import SolveOptions, plan_mission
from uavcoverage.plugin.core.progress import NullProgress
from uavcoverage.plugin.core.routing.route_bound import Passes
from uavcoverage.plugin.core.sorties import solve as sorties_solve
from uavcoverage.plugin.core.sorties.bound import (
    LEVEL_PRECISION_S,
    SortiesBound,
    most_flown,
    sorties_lower_bound,
)
from uavcoverage.plugin.core.sorties.exact import exact_plan
from uavcoverage.plugin.core.sorties.schedule import timeline
from uavcoverage.plugin.core.sorties.search import (
    SortieCosts,
    canonical_slots,
    construct,
    construct_by_deadline,
    far_first,
)
from uavcoverage.plugin.core.sorties.solve import solve_sorties
from uavcoverage.plugin.core.sorties.work_bound import aligned_grid, sortie_work_bound

MINUTE = 60.0


# --- the crew's schedule ---------------------------------------------------------------------------------

@settings(max_examples=60, deadline=None)
@given(st.integers(1, 8), st.integers(1, 4), st.floats(0, 900), st.floats(0, 120))
def test_one_sortie_each_in_slot_order_takes_off_at_eq_26(uavs, operators, setup_s, interval_s):
    fleet = Fleet.uniform(uavs, 10.0, 3600.0, operators, setup_s, launch_interval_s=interval_s)
    line = timeline(fleet, {k: [600.0] for k in range(uavs)}, [(k, 1) for k in range(uavs)])
    assert [line.takeoffs[(k, 1)] for k in range(uavs)] == pytest.approx(
        [fleet.setup_delay(k) for k in range(1, uavs + 1)])
    setups = sorted((t for t in line.tasks if t.kind == SETUP), key=lambda t: t.uav)
    assert [t.operator for t in setups] == [k % operators + 1 for k in range(uavs)]      # eq. 7's operators


def test_a_swap_waits_for_the_landing_and_for_a_free_operator():
    fleet = Fleet.uniform(2, 10.0, 3600.0, 1, 300.0, batteries=2, swap_time_s=120.0)
    line = timeline(fleet, {0: [400.0, 100.0], 1: [400.0]}, [(0, 1), (1, 1), (0, 2)])
    # UAV 0 up at 300 s, lands 700 s; the one operator set UAV 1 up from 300 to 600 s, then swaps UAV 0
    assert line.takeoffs[(0, 1)] == 300.0 and line.landings[(0, 1)] == 700.0
    swap = next(t for t in line.tasks if t.kind == SWAP)
    assert (swap.start_s, swap.end_s) == (700.0, 820.0)
    assert line.mission_s == max(1000.0, 920.0)


def test_a_battery_flies_again_only_once_charged():
    """One UAV, one battery, one charger: the battery comes out at each landing, charges for 1000 s, and the
    swap that puts it back waits for it (eqs. 33–34)."""
    fleet = Fleet.uniform(1, 10.0, 3600.0, 1, 0.0, batteries=1, swap_time_s=60.0, chargers=1,
                          charge_time_s=1000.0)
    line = timeline(fleet, {0: [500.0, 500.0, 500.0]}, [(0, 1), (0, 2), (0, 3)])
    charges = sorted((t for t in line.tasks if t.kind == CHARGE), key=lambda t: t.sortie)
    swaps = sorted((t for t in line.tasks if t.kind == SWAP), key=lambda t: t.sortie)
    assert [(c.sortie, c.start_s, c.end_s) for c in charges] == [(1, 500.0, 1500.0), (2, 2060.0, 3060.0)]
    assert [(w.sortie, w.start_s, w.end_s) for w in swaps] == [(2, 1500.0, 1560.0), (3, 3060.0, 3120.0)]
    assert line.mission_s == 3620.0
    with pytest.raises(ValueError, match="no charged battery"):
        timeline(replace(fleet, chargers=0), {0: [500.0, 500.0]}, [(0, 1), (0, 2)])


def test_a_task_list_out_of_turn_is_a_callers_error():
    fleet = Fleet.uniform(1, 10.0, 3600.0, 1, 0.0, batteries=2)
    with pytest.raises(ValueError, match="before sortie 1"):
        timeline(fleet, {0: [10.0, 10.0]}, [(0, 2), (0, 1)])


# --- the bound and the exact search against brute force ----------------------------------------------------

@st.composite
def small_jobs(draw):
    """3–5 rows of random lengths, 1–2 identical UAVs with 1–3 batteries, 1–2 operators, no launch
    interval."""
    count = draw(st.integers(3, 5))
    rows = ragged(count, draw(st.integers(0, 1000)))
    uavs, operators = draw(st.integers(1, 2)), draw(st.integers(1, 2))
    battery = draw(st.floats(300, 700))
    fleet = Fleet.uniform(uavs, 12.0, battery, operators, draw(st.floats(0, 300)),
                          batteries=draw(st.integers(1, 3)), swap_time_s=draw(st.floats(0, 200)))
    times, instance = geometric(rows, (draw(st.floats(0, 1500)), -100.0), fleet)
    return fleet, times, replace(instance, batteries=np.array([u.usable_flight_s for u in fleet.uavs]))


@settings(max_examples=25, deadline=None)
@given(small_jobs())
def test_the_bound_never_beats_brute_force_and_the_exact_search_meets_it(job):
    fleet, times, instance = job
    optimum = brute_force_sorties(times, fleet)
    bound = sorties_lower_bound(instance, fleet)
    assert bound <= optimum * (1 + 1e-9)
    work = _work_lines(instance, fleet)
    # both bisect to within LEVEL_PRECISION_S below their least V, from brackets of their own
    assert bound <= sorties_lower_bound(instance, fleet, work) + LEVEL_PRECISION_S
    assert sorties_lower_bound(instance, fleet, work) <= optimum * (1 + 1e-9)
    for count, least in least_work_by_count(times, fleet).items():
        assert work.at(np.array([count]))[0] <= least * (1 + 1e-9)
    costs = SortieCosts(instance, fleet)
    sweep = list(range(costs.rows))
    start = next((plan for fill in (1.0, 0.8) for m in range(fleet.size, 0, -1)
                  if (plan := construct(costs, canonical_slots(fleet)[:m], sweep, fill))), None)
    # the construction may miss a plan only other cuts fit: the exact search, then without an incumbent
    proven = exact_plan(costs, start, time.monotonic() + 60.0, lambda: False)
    if optimum == np.inf:
        assert start is None and proven is None
        return
    assert proven is not None
    assert costs.key(proven)[0] == pytest.approx(optimum, rel=1e-9)
    assert costs.feasible(proven)


def _work_lines(instance, fleet, seconds: float = 30.0):
    """The lines of eq. 50 steered by the mission bound, as the pipeline prices them."""
    bounds = SortiesBound(instance, fleet)
    return sortie_work_bound(instance, fleet, time.monotonic() + seconds, lambda: False,
                             lambda lines: bounds.least(lines)[1])


# --- plans of sorties, checked by the validator -----------------------------------------------------------

def _field(batteries: int, **fleet_options):
    rows = rectangle(24, 1500.0, 60.0)
    fleet = Fleet.uniform(3, 12.0, 10 * MINUTE, 2, 3 * MINUTE, batteries=batteries, swap_time_s=2 * MINUTE,
                          **fleet_options)
    return rows, (750.0, 700.0), fleet


def test_a_job_beyond_the_batteries_flies_in_sorties_that_each_fit_one():
    rows, base, fleet = _field(4)
    with pytest.raises(InfeasibleMission):
        plan_mission(rows, base, replace(fleet, uavs=tuple(replace(u, batteries=1) for u in fleet.uavs)))
    plan = plan_mission(rows, base, fleet, SolveOptions(time_limit_s=5))
    assert validate_plan(plan, rows, fleet, check_flown=False).ok
    assert plan.sorties > plan.uavs_used
    assert all(route.flight_time_s <= fleet.uavs[0].usable_flight_s * (1 + 1e-9) for route in plan.routes)
    flown = sorted(visit.row_id for route in plan.routes for visit in route.rows)
    assert flown == [row.row_id for row in rows]
    per_uav = {}
    for route in plan.routes:
        per_uav.setdefault(route.launch_order, []).append(route)
    for sorties in per_uav.values():
        assert len(sorties) <= 4
        for before, after in zip(sorties, sorties[1:]):
            assert after.launch_s >= before.land_s + fleet.swap_time_s - 1e-6   # a swap between
    assert plan.lower_bound_s is not None and plan.lower_bound_s <= plan.mission_time_s


def test_field_chargers_let_a_uav_fly_more_sorties_than_it_has_batteries():
    rows, base, fleet = _field(1, chargers=2, charge_time_s=10 * MINUTE)
    plan = plan_mission(rows, base, replace(fleet, uavs=fleet.uavs[:2]), SolveOptions(time_limit_s=5))
    assert validate_plan(plan, rows, replace(fleet, uavs=fleet.uavs[:2]), check_flown=False).ok
    assert max(route.sortie for route in plan.routes) > 1
    charges = [task for task in plan.tasks if task.kind == CHARGE]
    assert charges and all(task.charger in (1, 2) for task in charges)


def test_the_crew_check_finds_an_operator_at_two_tasks_and_a_swap_before_the_landing():
    rows, base, fleet = _field(4)
    plan = plan_mission(rows, base, fleet, SolveOptions(time_limit_s=3))
    said: list[str] = []
    check_crew(plan, fleet, said.append)
    assert said == []
    swap = next(task for task in plan.tasks if task.kind == SWAP)
    other = next(task for task in plan.tasks if task.kind in (SETUP, SWAP) and task is not swap
                 and task.operator == swap.operator)
    moved = Task(swap.kind, swap.uav, swap.sortie, other.start_s, other.start_s + fleet.swap_time_s,
                 operator=swap.operator, battery=swap.battery)
    check_crew(replace(plan, tasks=tuple(moved if task is swap else task for task in plan.tasks)), fleet,
               said.append)
    assert any("before finishing the one before" in text for text in said)
    landed = next(r.land_s for r in plan.routes if (r.launch_order, r.sortie) == (swap.uav, swap.sortie - 1))
    early = replace(swap, start_s=landed - 60.0, end_s=landed - 60.0 + fleet.swap_time_s)
    said.clear()
    check_crew(replace(plan, tasks=tuple(early if task is swap else task for task in plan.tasks)), fleet,
               said.append)
    assert any("before it has landed" in text for text in said)


def test_far_rows_first_lanes_start_at_the_far_ends_and_hold_every_row_once():
    rows = rectangle(21, 300.0, 40.0)
    fleet = Fleet.uniform(2, 12.0, 20 * MINUTE, 1, 3 * MINUTE, batteries=2)
    for base, fronts in (((150.0, 430.0), {0, 20}), ((150.0, -30.0), {20}), ((150.0, 900.0), {0})):
        costs = SortieCosts(geometric(rows, base, fleet)[1], fleet)
        lanes = far_first(costs, list(range(21)))
        assert {lane[0] for lane in lanes} == fronts
        assert sorted(row for lane in lanes for row in lane) == list(range(21))
        for lane in lanes:                      # each lane from its far end in towards the base
            assert np.all(np.diff(costs.trips[lane]) <= 1e-9)


def test_far_rows_first_lands_a_long_field_sooner_than_the_sweep():
    """The base 30 m off one end of a 2.4 km field, two batteries per UAV: along the sweep the first sorties
    fly the near rows on whole batteries and the far rows are left to the second sorties, cut short by the
    landing time; far rows first, the long transits fly on the whole batteries."""
    rows, base = rectangle(60, 300.0, 40.0), (150.0, -30.0)
    fleet = Fleet.uniform(4, 12.0, 10 * MINUTE, 2, 3 * MINUTE, batteries=2, swap_time_s=2 * MINUTE)
    instance = geometric(rows, base, fleet)[1]
    instance = replace(instance, batteries=np.array([u.usable_flight_s for u in fleet.uavs]))
    costs, sweep, slots = SortieCosts(instance, fleet), list(range(60)), canonical_slots(fleet)
    low = sorties_lower_bound(instance, fleet)
    landed = []
    for lanes in (None, far_first(costs, sweep)):
        high = min(costs.key(plan)[0] for plan in (construct(costs, slots, sweep, f, lanes=lanes)
                                                    for f in (1.0, 0.9, 0.8)) if plan)
        plan = construct_by_deadline(costs, slots, sweep, low, high, lambda: False, lanes)
        assert plan is not None and costs.feasible(plan)
        assert sorted(row for sorties in plan.sorties.values() for s in sorties for row, _ in s) == sweep
        landed.append(costs.key(plan)[0])
    takeoffs = timeline(fleet, costs.flights(plan), plan.order).takeoffs
    first = min(plan.order, key=takeoffs.__getitem__)
    assert 59 in {row for row, _ in plan.sorties[first[0]][first[1] - 1]}       # the farthest row flies first
    assert landed[1] < 0.9 * landed[0]


def test_the_best_plan_heard_never_gets_worse():
    """The progress hook says "Best plan …": the descents from the later, worse starts were heard too, so the
    log's best plan went up (1161 s, then 1355 s … on this job)."""
    rows, base = rectangle(60, 300.0, 40.0), (150.0, -30.0)
    fleet = Fleet.uniform(4, 12.0, 10 * MINUTE, 2, 3 * MINUTE, batteries=2, swap_time_s=2 * MINUTE)
    instance = geometric(rows, base, fleet)[1]
    instance = replace(instance, batteries=np.array([u.usable_flight_s for u in fleet.uavs]))
    heard: list[float] = []
    result = solve_sorties(instance, fleet, list(range(60)), 5.0, 0.0, lambda: False,
                           lambda best, bound: heard.append(best))
    assert result is not None and heard
    assert all(later <= earlier for earlier, later in zip(heard, heard[1:]))
    assert heard[-1] == pytest.approx(result.mission_s, rel=1e-12)


def _field_job():
    """:func:`_field`'s job with its geometric times, as the search sees it."""
    rows, base, fleet = _field(4)
    times, instance = geometric(rows, base, fleet)
    usable = np.array([u.usable_flight_s for u in fleet.uavs])
    return rows, base, fleet, times, replace(instance, batteries=usable)


def test_the_runners_up_are_other_whole_plans_close_behind_the_best():
    rows, base, fleet, times, instance = _field_job()
    result = solve_sorties(instance, fleet, list(range(24)), 5.0, 0.0, lambda: False)
    assert result is not None and result.status != "optimal" and result.runners_up
    missions = []
    for tours, order in [(result.tours, result.order), *result.runners_up]:
        plan, _ = build_sortie_plan(rows, base, fleet, times, tours, order, result.status,
                                    result.lower_bound_s)
        assert validate_plan(plan, rows, fleet, check_flown=False).ok
        missions.append(plan.mission_time_s)
    assert missions[0] == pytest.approx(result.mission_s, rel=1e-9)
    assert all(missions[0] <= other <= missions[0] * 1.01 for other in missions[1:])
    assert len({(tuple(sorted(t.items())), tuple(o)) for t, o in [(result.tours, result.order),
                                                                 *result.runners_up]}) == len(missions)


def test_with_separation_the_plan_that_lands_soonest_once_spaced_is_flown(monkeypatch):
    """The spacing after the routing costs each candidate differently: the planner builds them all and keeps
    the one whose last UAV lands first; one that cannot be spaced is passed over."""
    rows, base, fleet, times, instance = _field_job()
    result = solve_sorties(instance, fleet, list(range(24)), 5.0, 0.0, lambda: False)
    candidates = [(result.tours, result.order), *result.runners_up]
    rules = SeparationRules(50.0, 10.0, 30.0)
    spaced = [build_sortie_plan(rows, base, fleet, times, t, o, result.status, result.lower_bound_s, rules)[0]
              for t, o in candidates]
    chosen, _ = planner._landed_soonest(rows, base, fleet, times, candidates, result.status,
                                        result.lower_bound_s, rules, NullProgress())
    assert chosen.mission_time_s == min(plan.mission_time_s for plan in spaced)
    unspaced, _ = planner._landed_soonest(rows, base, fleet, times, candidates, result.status,
                                          result.lower_bound_s, None, NullProgress())
    assert unspaced.mission_time_s == pytest.approx(result.mission_s, rel=1e-9)      # the first, as routed
    refused = candidates[0][0]
    built = planner.build_sortie_plan

    def refuse_first(rows_, base_, fleet_, times_, tours, *rest):
        if tours is refused:
            raise PlanningError("cannot be spaced", "SEPARATION")
        return built(rows_, base_, fleet_, times_, tours, *rest)

    monkeypatch.setattr(planner, "build_sortie_plan", refuse_first)
    others, _ = planner._landed_soonest(rows, base, fleet, times, candidates, result.status,
                                        result.lower_bound_s, rules, NullProgress())
    assert others.mission_time_s == min(plan.mission_time_s for plan in spaced[1:])
    with pytest.raises(PlanningError, match="cannot be spaced"):
        planner._landed_soonest(rows, base, fleet, times, candidates[:1], result.status, result.lower_bound_s,
                                rules, NullProgress())


# --- the paper's problem, and the launch order ------------------------------------------------------------

def test_one_battery_each_is_the_papers_problem_unchanged():
    """BATTERIES = 1 with no charger: the paper's plan (one route per UAV, eq. 7's take-offs)."""
    rows, base = rectangle(8, 800.0), (-100.0, 0.0)
    fleet = Fleet.uniform(3, 10.0, 30 * MINUTE, 1, 4 * MINUTE)
    plan = plan_mission(rows, base, fleet, SolveOptions(time_limit_s=10))
    assert {route.sortie for route in plan.routes} == {1}
    assert [route.launch_s for route in plan.routes] == pytest.approx(
        [fleet.setup_delay(k) for k in range(1, plan.uavs_used + 1)])
    spare = plan_mission(rows, base, replace(fleet, uavs=tuple(replace(u, batteries=3) for u in fleet.uavs),
                                            swap_time_s=60 * MINUTE), SolveOptions(time_limit_s=10))
    # spare batteries with an hour-long swap: flying again never pays, the paper's plan stands
    assert spare.mission_time_s == pytest.approx(plan.mission_time_s, rel=1e-9)


def test_a_mixed_fleet_plans_the_same_whatever_the_table_order():
    rows, base = rectangle(10, 1200.0), (600.0, -100.0)
    uavs = (Uav("quick", 16.0, 12 * MINUTE, batteries=2), Uav("slow", 9.0, 25 * MINUTE, batteries=2),
            Uav("mid", 12.0, 15 * MINUTE, batteries=2))
    plans = [plan_mission(rows, base, Fleet(order, 2, 3 * MINUTE, swap_time_s=2 * MINUTE),
                          SolveOptions(time_limit_s=4))
             for order in (uavs, uavs[::-1], (uavs[1], uavs[2], uavs[0]))]
    times = [plan.mission_time_s for plan in plans]
    assert times == pytest.approx([times[0]] * 3, rel=1e-9)
    names = [[(route.uav.name, route.sortie) for route in plan.routes] for plan in plans]
    assert names[0] == names[1] == names[2]


def test_the_setup_cascade_can_make_a_second_sortie_beat_a_second_uav():
    """One operator, a 10-min setup, a 1-min swap: flying the one UAV twice lands sooner than setting up a
    second one, and the plan of sorties finds it."""
    rows, base = rectangle(6, 900.0), (450.0, -50.0)
    fleet = Fleet.uniform(2, 10.0, 8 * MINUTE, 1, 10 * MINUTE, batteries=2, swap_time_s=1 * MINUTE)
    plan = plan_mission(rows, base, fleet, SolveOptions(time_limit_s=10))
    single = plan_mission(rows, base, replace(fleet, uavs=tuple(replace(u, batteries=1) for u in fleet.uavs)),
                          SolveOptions(time_limit_s=10))
    assert plan.mission_time_s < single.mission_time_s
    assert plan.uavs_used == 1 and plan.sorties == 2


def test_the_lp_work_bound_sees_the_transit_to_far_rows():
    """Rows far from the base (each sortie flies most of its battery getting there and back): the LP over
    sorties (eqs. 50–51) proves more than the combinatorial bound, and never more than a plan flies. Priced
    at the count of sorties the bound rests on, with each UAV's batteries (eq. 56), it proves the plan within
    10 % (with the count free and eq. 37 alone it proved 1355 s against a plan of 1616 s: 16 %)."""
    rows = rectangle(40, 400.0, 40.0)
    fleet = Fleet.uniform(3, 12.0, 12 * MINUTE, 2, 3 * MINUTE, batteries=4, swap_time_s=2 * MINUTE)
    times, instance = geometric(rows, (200.0, -1500.0), fleet)
    instance = replace(instance, batteries=np.array([u.usable_flight_s for u in fleet.uavs]))
    work = _work_lines(instance, fleet)
    plan = plan_mission(rows, (200.0, -1500.0), fleet, SolveOptions(time_limit_s=5), times=times)
    flown = sum(route.flight_time_s + fleet.swap_time_s for route in plan.routes)
    assert 0 < work.at(np.array([plan.sorties]))[0] <= flown * (1 + 1e-9)
    proven = sorties_lower_bound(instance, fleet, work)
    assert sorties_lower_bound(instance, fleet) < proven <= plan.mission_time_s * (1 + 1e-9)
    assert plan.mission_time_s <= 1.10 * proven


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(0, 3000), min_size=1, max_size=4), st.floats(0, 6000), st.floats(100, 1500),
       st.floats(0, 300), st.integers(1, 4))
def test_the_most_the_uavs_can_fly_is_the_best_share_of_sorties(takeoffs, v, battery, swap, most):
    """Eq. 56's left side for every S against every way of giving the m UAVs 1 … B sorties each."""
    takeoffs = np.sort(np.asarray(takeoffs))
    m = len(takeoffs)
    counts = m * most + 2
    expected = np.full(counts, -np.inf)
    for shares in itertools.product(range(1, most + 1), repeat=m):
        flown = sum(min(n * battery, v - d - (n - 1) * swap) for n, d in zip(shares, takeoffs))
        expected[sum(shares) - m] = max(expected[sum(shares) - m], flown)
    assert most_flown(takeoffs, v, battery, swap, most, counts) == pytest.approx(expected, rel=1e-9, abs=1e-6)


def test_the_exact_search_says_no_plan_when_a_row_is_out_of_reach():
    """A row no battery can fly there and back: no plan, said as None (it was a ValueError)."""
    rows = rectangle(3, 400.0, 600.0)                     # rows at y = 300, 900, 1500
    fleet = Fleet.uniform(1, 12.0, 200.0, 1, 0.0, batteries=2)
    times, instance = geometric(rows, (200.0, 0.0), fleet)
    instance = replace(instance, batteries=np.array([u.usable_flight_s for u in fleet.uavs]))
    costs = SortieCosts(instance, fleet)
    trips = [times[0, 0, 2 * r + 1] + times[0, 2 * r + 1, 2 * r + 2] + times[0, 2 * r + 2, 0]
             for r in range(3)]
    assert min(trips) < 200.0 < max(trips)                # the near rows fit, the far one does not
    assert exact_plan(costs, None, time.monotonic() + 10.0, lambda: False) is None


def test_the_pricing_grid_fits_the_typical_step_whole():
    """On parallel rows of one length the step to the next row is a whole number of grid units, so rounding
    each step down loses nothing there; the grid is never coarser than asked."""
    rows = rectangle(12, 700.0, 15.0)
    fleet = Fleet.uniform(2, 12.0, 20 * MINUTE, 1, 3 * MINUTE, batteries=2, swap_time_s=2 * MINUTE)
    times, _ = geometric(rows, (350.0, -400.0), fleet)
    passes = Passes.of(times[0], len(rows), True)
    coarsest = 7.3
    delta = aligned_grid(passes, coarsest)
    adjacent = passes.step[1, 2]                    # row 1 flown from its start, then row 2 from its end
    units = np.floor(adjacent / delta * (1 - 1e-9))
    assert delta <= coarsest
    assert adjacent - units * delta < 1e-4 * adjacent
    assert np.median(np.min(passes.step, axis=0)) == pytest.approx(adjacent)


def test_the_lp_work_bound_stops_once_it_proves_the_plan_and_is_heard_as_it_rises(monkeypatch):
    """The steering of the LP: the count the bound rests on while the plan is not proven within the gap,
    None (stop) once it is; each rise of the bound reaches the progress (here without the wait between)."""
    monkeypatch.setattr(sorties_solve, "PROGRESS_EVERY_S", 0.0)

    class Levels:                                  # the mission bound as the lines rise
        def __init__(self):
            self.levels = iter([(90.0, 7), (95.0, 8), (99.5, 8)])

        def least(self, lines):
            return next(self.levels)

    heard = []
    steering = sorties_solve._Steering(Levels(), 100.0, 0.01, 80.0, lambda best, bound: heard.append(bound))
    assert [steering(None) for _ in range(3)] == [7, 8, None]      # 100 ≤ 99.5 × 1.01: proven
    assert heard == [90.0, 95.0, 99.5]
