"""Re-solving the latest UAV's region exactly (plugin/core/routing/region_search.py), against brute force."""

import time

import numpy as np
import pytest
from helpers import as_result, brute_force_optimum, check_as_plan, geometric, never, ragged
from uavcoverage.plugin.core.mission.fleet import Fleet
from uavcoverage.plugin.core.routing.graph import end_node, start_node
from uavcoverage.plugin.core.routing.region_search import improve_regions


def interleaved(rows: int, uavs: int) -> tuple[tuple[int, ...], ...]:
    """A poor plan: row r on UAV r mod uavs, every row flown forward (so no eqs. 13–14)."""
    tours = []
    for k in range(uavs):
        nodes = [0]
        for r in range(k, rows, uavs):
            nodes += [start_node(r + 1), end_node(r + 1)]
        tours.append((*nodes, 0))
    return tuple(tours)


def test_a_poor_plan_of_two_uavs_becomes_the_optimum():
    rows, base, fleet = ragged(6, 13), (300.0, -150.0), Fleet.uniform(2, 12.0, 3600.0, 1, 60.0)
    times, instance = geometric(rows, base, fleet, avoid_diagonals=False)
    poor = interleaved(6, 2)
    improved = improve_regions(instance, poor, "highs", time.monotonic() + 20, never)
    # two UAVs, six rows: the one region is the whole instance, so its optimum is the instance's
    assert as_result(instance, improved).objective_s == pytest.approx(brute_force_optimum(instance), rel=1e-7)
    assert as_result(instance, improved).objective_s < as_result(instance, poor).objective_s
    assert check_as_plan(as_result(instance, improved), rows, base, fleet, times).ok


def test_every_uav_stays_launched_and_the_plan_never_gets_slower():
    rows, base, fleet = ragged(9, 4), (500.0, -100.0), Fleet.uniform(3, 12.0, 3600.0, 3, 30.0)
    times, instance = geometric(rows, base, fleet, avoid_diagonals=False)
    poor = interleaved(9, 3)
    heard = []
    improved = improve_regions(instance, poor, "highs", time.monotonic() + 20, never, heard.append)
    assert all(improved)                                            # three launched before, three after
    assert as_result(instance, improved).objective_s <= as_result(instance, poor).objective_s + 1e-9
    assert heard == sorted(heard, reverse=True)                     # each report an improvement
    assert heard[-1] == pytest.approx(as_result(instance, improved).objective_s)
    assert check_as_plan(as_result(instance, improved), rows, base, fleet, times).ok


def test_past_its_deadline_it_changes_nothing():
    rows, base, fleet = ragged(6, 13), (300.0, -150.0), Fleet.uniform(2, 12.0, 3600.0, 1, 60.0)
    _, instance = geometric(rows, base, fleet, avoid_diagonals=False)
    poor = interleaved(6, 2)
    assert improve_regions(instance, poor, "highs", time.monotonic() - 1, never) == poor


def test_a_restricted_instance_keeps_the_chosen_slots_and_rows():
    rows, base, fleet = ragged(5, 2), (0.0, 0.0), Fleet.uniform(3, 12.0, 900.0, 1, 60.0)
    times, instance = geometric(rows, base, fleet)
    region, nodes = instance.restricted([0, 2], [2, 5], uav_count=2)
    assert nodes == [0, start_node(2), end_node(2), start_node(5), end_node(5)]
    assert np.array_equal(region.times, times[np.ix_([0, 2], nodes, nodes)])
    assert list(region.setup_delays) == [instance.setup_delays[0], instance.setup_delays[2]]
    assert region.uav_count == 2 and region.avoid_diagonals == instance.avoid_diagonals
