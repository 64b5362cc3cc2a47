"""The constructive plan + local search (plugin/core/routing/heuristic/): valid plans, the paper's numbers.

Every plan is turned into a MissionPlan by the hand-built check_as_plan of helpers and checked by
the independent validator; expected mission times come from the paper or are worked out here.
"""

import random
import time
from itertools import combinations, pairwise, permutations, product

import numpy as np
import pytest
from helpers import (
    EXAMPLE_BASE,
    EXAMPLE_ROWS,
    FIELD_BASE,
    FIELD_ROWS,
    MINUTE,
    as_result,
    check_as_plan,
    example,
    example_times,
    field_fleet,
    geometric,
    legs_between_rows,
    ragged,
    rectangle,
    row_times,
    rows_flown,
)
from uavcoverage.plugin.core.geometry.rows import Row
from uavcoverage.plugin.core.mission.fleet import Fleet, Uav
from uavcoverage.plugin.core.routing.graph import end_node, path_time, start_node
from uavcoverage.plugin.core.routing.heuristic import heuristic_tours
from uavcoverage.plugin.core.routing.heuristic.construction import _start
from uavcoverage.plugin.core.routing.heuristic.local_search import _LocalSearch
from uavcoverage.plugin.core.routing.heuristic.ruin_recreate import _RuinAndRecreate
from uavcoverage.plugin.core.routing.heuristic.times import _Routes, _Times
from uavcoverage.plugin.core.routing.instance import RoutingInstance
from uavcoverage.plugin.core.routing.paper_model import contiguous_tours


def test_the_setup_time_example_of_the_paper():
    # §3.2: 8 rows of 2.5 min, t_s = 10 min, O = 1: two UAVs, 6 + 2 rows, 25 min; forced to 3: 32.5 min
    fleet, instance = example()
    tours = heuristic_tours(instance)
    assert [rows_flown(tour) for tour in tours] == [6, 2, 0]
    report = check_as_plan(as_result(instance, tours), EXAMPLE_ROWS, EXAMPLE_BASE, fleet, example_times(3))
    assert report.ok, report.problems
    assert report.mission_time_s == pytest.approx(25 * MINUTE)
    fleet, forced = example(uav_count=3)
    tours = heuristic_tours(forced)
    assert all(tours)
    assert max(forced.land_time(k, tour) for k, tour in enumerate(tours)) == pytest.approx(32.5 * MINUTE)


CASES = {
    "field, 2 UAVs, 1 operator": (FIELD_ROWS, FIELD_BASE, field_fleet(2)),
    "20 rows, 4 UAVs, 2 operators": (rectangle(20, 1200.0), (-150.0, 0.0),
                                     Fleet.uniform(4, 15.0, 1800.0, 2, 120.0)),
    "ragged, base inside": (ragged(14, 3), (700.0, 500.0), Fleet.uniform(5, 12.0, 1200.0, 2, 60.0)),
    "mixed fleet": (ragged(10, 5), (-100.0, -100.0),
                    Fleet((Uav("fast", 20.0, 900.0), Uav("slow", 10.0, 1500.0), Uav("fast", 20.0, 900.0)),
                          1, 90.0)),
    "tight batteries": (rectangle(12, 1500.0), (-100.0, 600.0), Fleet.uniform(6, 15.0, 330.0, 3, 30.0)),
}


@pytest.mark.parametrize("avoid_diagonals", [True, False])
@pytest.mark.parametrize("case", list(CASES), ids=list(CASES))
def test_plans_validate_and_beat_the_plain_block_split(case, avoid_diagonals):
    rows, base, fleet = CASES[case]
    times, instance = geometric(rows, base, fleet, avoid_diagonals)
    tours = heuristic_tours(instance, time_budget_s=0.3)
    result = as_result(instance, tours)
    report = check_as_plan(result, rows, base, fleet, times)           # every row once, batteries, times
    assert report.ok, report.problems
    assert max(report.flight_times_s) <= max(uav.max_flight_s for uav in fleet.uavs) * (1 + 1e-9)
    if avoid_diagonals:                                                 # eqs. 13–14: same-side legs only
        assert all(a % 2 == b % 2 for tour in tours for a, b in legs_between_rows(tour))
    blocks = contiguous_tours(instance)                                 # the colleague's back-and-forth split
    if blocks is not None and avoid_diagonals:
        assert report.mission_time_s <= as_result(instance, blocks).objective_s + 1e-6


def test_local_search_pairs_rows_that_blocks_cannot():
    # rows of 300, 300, 100, 100 s, two UAVs, no setup: the best block split is {300} + {300, 100, 100}
    # = 500 s; moving rows between routes gives {300, 100} twice = 400 s, the optimum (total 800 / 2)
    instance = RoutingInstance(row_times((300.0, 300.0, 100.0, 100.0)), np.zeros(2), np.full(2, 3600.0))
    assert as_result(instance, contiguous_tours(instance)).objective_s == pytest.approx(500.0)
    tours = heuristic_tours(instance)
    assert as_result(instance, tours).objective_s == pytest.approx(400.0)


def test_rows_that_pack_only_out_of_order_get_a_plan():
    # rows of 500, 500, 400, 400 s, two 900 s batteries: no block split fits, {500, 400} twice does
    instance = RoutingInstance(row_times((500.0, 500.0, 400.0, 400.0)), np.zeros(2), np.full(2, 900.0))
    assert contiguous_tours(instance) is None
    tours = heuristic_tours(instance)
    assert max(instance.land_time(k, tour) for k, tour in enumerate(tours)) == pytest.approx(900.0)
    assert sorted(rows_flown(tour) for tour in tours) == [2, 2]


def test_no_plan_when_the_rows_cannot_be_packed():
    instance = RoutingInstance(row_times((500.0, 500.0, 500.0)), np.zeros(2), np.full(2, 900.0))
    assert heuristic_tours(instance) is None


def test_a_forced_uav_count_is_kept():
    rows, base, fleet = CASES["20 rows, 4 UAVs, 2 operators"]
    _, instance = geometric(rows, base, fleet, uav_count=3)
    tours = heuristic_tours(instance, time_budget_s=0.5)
    assert [bool(tour) for tour in tours] == [True, True, True, False]


def test_a_zero_budget_still_returns_the_construction():
    rows, base, fleet = CASES["field, 2 UAVs, 1 operator"]
    times, instance = geometric(rows, base, fleet)
    tours = heuristic_tours(instance, time_budget_s=0.0)
    assert check_as_plan(as_result(instance, tours), rows, base, fleet, times).ok
    assert all(a != b for tour in tours for a, b in pairwise(tour))


def ordered_block_flight(times_k, block, avoid_diagonals):
    """Least flight of ``block`` (1-based rows) in that order, over every choice of directions."""
    best = np.inf
    for forward in product((True, False), repeat=len(block)):
        if avoid_diagonals and any(a == b for a, b in pairwise(forward)):
            continue
        nodes = [0]
        for r, f in zip(block, forward):
            nodes += [start_node(r), end_node(r)] if f else [end_node(r), start_node(r)]
        best = min(best, path_time(times_k, (*nodes, 0)))
    return best


def best_contiguous_split(instance, any_batch_order, order=None):
    """Brute force: ``order`` (1-based rows, the sweep order by default) cut into m contiguous
    blocks for the first m slots, each block on its own slot (in launch order, or in any order),
    least latest landing over every m."""
    rows = (instance.node_count - 1) // 2
    order = list(range(1, rows + 1)) if order is None else order
    times = np.asarray(instance.times)
    best = np.inf
    for m in range(1, min(instance.slot_count, rows) + 1):
        for cuts in combinations(range(1, rows), m - 1):
            edges = (0, *cuts, rows)
            blocks = [order[a:b] for a, b in pairwise(edges)]
            for slots in (permutations(range(m)) if any_batch_order else [range(m)]):
                flights = [ordered_block_flight(times[k], block, instance.avoid_diagonals)
                           for k, block in zip(slots, blocks)]
                lands = [instance.setup_delays[k] + flight for k, flight in zip(slots, flights)]
                if all(flight <= instance.batteries[k] for k, flight in zip(slots, flights)):
                    best = min(best, max(lands))
    return best


def test_the_construction_lets_any_batch_fly_any_block():
    # the base beside the middle rows: the last batch (launched 5 min later) should fly the middle
    # block, which a split that gives UAV k the k-th block in the sweep cannot do
    rows = rectangle(8, 900.0)
    fleet = Fleet.uniform(4, 12.0, 3600.0, 2, 60.0)
    _, instance = geometric(rows, (-100.0, 400.0), fleet)
    construction = as_result(instance, heuristic_tours(instance, time_budget_s=0.0)).objective_s
    assert construction == pytest.approx(best_contiguous_split(instance, any_batch_order=True), rel=1e-9)
    assert construction < best_contiguous_split(instance, any_batch_order=False) - 1.0


def test_the_construction_follows_each_piece_where_sweep_lines_cross_the_area_twice():
    # two strips side by side (a U without its bottom): every sweep line crosses both, so the sweep
    # order alternates left, right, left, ...; blocks of it make every UAV fly between the strips
    lines = 4
    left = [Row(2 * i + 1, (0.0, 100.0 * i + 50), (600.0, 100.0 * i + 50), i + 1) for i in range(lines)]
    right = [Row(2 * i + 2, (1000.0, 100.0 * i + 50), (1700.0, 100.0 * i + 50), i + 1) for i in range(lines)]
    rows = tuple(sorted(left + right, key=lambda row: row.row_id))
    fleet = Fleet.uniform(4, 12.0, 3600.0, 2, 60.0)
    _, instance = geometric(rows, (700.0, -100.0), fleet)
    by_strip = [row.row_id for row in reversed(right)] + [row.row_id for row in left]
    construction = as_result(instance, heuristic_tours(instance, time_budget_s=0.0)).objective_s
    sweep = best_contiguous_split(instance, any_batch_order=True)
    strips = best_contiguous_split(instance, any_batch_order=True, order=by_strip)
    assert construction == pytest.approx(min(sweep, strips), rel=1e-9)
    assert construction < sweep - 1.0


def test_better_plans_are_heard_as_the_search_finds_them():
    rows, base, fleet = ragged(24, 5), (700.0, 500.0), Fleet.uniform(5, 12.0, 1200.0, 2, 60.0)
    times, instance = geometric(rows, base, fleet)
    heard = []
    tours = heuristic_tours(instance, time_budget_s=1.0, on_plan=heard.append)
    assert len(heard) >= 2                                           # the search improved on its first plan
    assert all(later < earlier for earlier, later in pairwise(heard))
    report = check_as_plan(as_result(instance, tours), rows, base, fleet, times)
    assert report.ok and heard[-1] == pytest.approx(report.mission_time_s, rel=1e-9)


def test_the_search_goes_on_from_given_tours():
    rows, base, fleet = ragged(24, 5), (700.0, 500.0), Fleet.uniform(5, 12.0, 1200.0, 2, 60.0)
    times, instance = geometric(rows, base, fleet)
    given = contiguous_tours(instance)                               # the back-and-forth block split
    tours = heuristic_tours(instance, time_budget_s=0.5, initial_tours=given)
    report = check_as_plan(as_result(instance, tours), rows, base, fleet, times)
    assert report.ok, report.problems
    assert report.mission_time_s < as_result(instance, given).objective_s - 1.0


def test_interchangeable_batches_are_same_type_same_launch_runs():
    fleet = Fleet((Uav("fast", 20.0, 900.0), Uav("fast", 20.0, 900.0), Uav("slow", 10.0, 1500.0),
                   Uav("fast", 20.0, 900.0), Uav("fast", 20.0, 900.0), Uav("fast", 20.0, 600.0)), 2, 90.0)
    _, instance = geometric(ragged(4, 1), (0.0, 0.0), fleet)
    # launches (O = 2): 0 and 1 at 90 s, 2 and 3 at 180 s, 4 and 5 at 270 s; 5 has its own battery
    assert instance.interchangeable_batches() == [[0, 1], [2], [3], [4], [5]]
    _, uniform = geometric(ragged(4, 1), (0.0, 0.0), Fleet.uniform(5, 12.0, 1200.0, 2, 60.0))
    assert uniform.interchangeable_batches() == [[0, 1], [2, 3], [4]]


def descended_search(battery_s):
    """A local search on 30 ragged rows and 6 UAVs, descended once from its block split."""
    rows, base = ragged(30, 7), (700.0, 500.0)
    fleet = Fleet.uniform(6, 12.0, battery_s, 2, 120.0)
    times, instance = geometric(rows, base, fleet)
    routes = _Routes(instance, _Times(instance))
    search = _LocalSearch(routes, instance.slot_count, None, time.monotonic() + 60.0, lambda: False)
    search.load(_start(routes, instance.slot_count, None, 1.0, lambda: False, random.Random(0)))
    search._descend_once()
    return times, instance, routes, search


def flown(times, instance, routes, search):
    """(tours, flight per launched UAV, landing per launched UAV) recomputed from the travel times."""
    tours = [routes.tour(k, route.seq) for k, route in enumerate(search.plan)]
    flights = {k: path_time(times[k], tour) for k, tour in enumerate(tours) if tour}
    return tours, flights, {k: instance.setup_delays[k] + f for k, f in flights.items()}


def rows_flown_of(tours):
    return [(node + 1) // 2 for tour in tours for node in tour[1:-1:2]]


def test_compaction_shortens_battery_bound_plans_without_delaying_the_mission():
    times, instance, routes, search = descended_search(800.0)
    _, flights, lands = flown(times, instance, routes, search)
    assert max(f / 800.0 for f in flights.values()) >= 0.98          # a route is battery-bound
    assert search.compact()
    after_tours, after_flights, after_lands = flown(times, instance, routes, search)
    assert sum(after_flights.values()) < sum(flights.values()) - 1.0
    assert max(after_lands.values()) <= max(lands.values()) + 1e-6
    assert all(f <= 800.0 + 1e-6 for f in after_flights.values())
    assert sorted(after_flights) == sorted(flights)                    # the same UAVs fly
    assert sorted(rows_flown_of(after_tours)) == list(range(1, 31))


def test_compaction_leaves_plans_without_a_battery_bound_route_alone():
    times, instance, routes, search = descended_search(900.0)
    _, flights, _ = flown(times, instance, routes, search)
    assert max(f / 900.0 for f in flights.values()) < 0.98
    before = [list(route.seq) for route in search.plan]
    assert not search.compact()
    assert [route.seq for route in search.plan] == before


def test_a_stale_search_widens_its_ruins_after_two_rounds_per_row():
    # 30 rows over 6 UAVs: ruins of 2-8 rows until 60 rounds have gone without a new best, then of up to
    # 2 * 30 / 6 = 10 rows, the 90-round stale limit ending the run
    _, _, _, search = descended_search(3600.0)
    rounds = _RuinAndRecreate(search)
    rows, launched = 30, search.launched()
    assert launched == 6
    heard, ruined, ruin = [], [], rounds._ruined

    def recorded(rng, wide):
        taken = ruin(rng, wide)
        ruined.append((wide, len(taken), heard[-1] if heard else None))
        return taken

    rounds._ruined = recorded
    rounds.run(random.Random(3), on_best=heard.append)
    fresh = [index for index, (_, _, best) in enumerate(ruined) if index and best != ruined[index - 1][2]]
    last_gain = fresh[-1] if fresh else 0
    stale = ruined[last_gain:]
    assert len(stale) == 3 * rows                                     # the run ended on its stale limit
    assert not any(wide for wide, _, _ in stale[:2 * rows])
    assert all(wide for wide, _, _ in stale[2 * rows:])
    assert max(size for wide, size, _ in ruined if not wide) <= 8
    wide_sizes = [size for wide, size, _ in ruined if wide]
    assert max(wide_sizes) > 8 and max(wide_sizes) <= 2 * rows // launched
