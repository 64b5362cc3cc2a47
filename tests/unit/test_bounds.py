"""The lower bound of plugin/core/bounds.py: hand-computed values, and never above a true optimum.

The optima come from brute force here (every split of the rows among the UAVs, every order and
every direction), which shares no code with the planner.
"""

from itertools import permutations, product
from math import inf

import numpy as np
import pytest
from test_heuristic import geometric, ragged, rectangle, row_times
from uavcoverage.plugin.core.mission.fleet import Fleet, Uav
from uavcoverage.plugin.core.routing.bounds import count_bounds, mission_lower_bound
from uavcoverage.plugin.core.routing.instance import RoutingInstance

MINUTE = 60.0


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


def best_tour(times_k, mine, avoid_diagonals, battery) -> float:
    best = inf
    for order in permutations(mine):
        for directions in product((0, 1), repeat=len(order)):
            if avoid_diagonals and any(a == b for a, b in zip(directions, directions[1:])):
                continue
            nodes = [0]
            for r, d in zip(order, directions):
                s, e = 2 * r + 1, 2 * r + 2
                nodes += [s, e] if d == 0 else [e, s]
            nodes.append(0)
            flight = sum(times_k[a, b] for a, b in zip(nodes, nodes[1:]))
            if flight <= battery * (1 + 1e-9):
                best = min(best, flight)
    return best


def test_the_setup_time_example_gives_the_papers_25_minutes():
    # §3.2: 8 rows of 2.5 min, d = 10, 20, 30 min. Two UAVs: (V − 10) + (V − 20) ≥ 20 → V ≥ 25 min
    instance = RoutingInstance(row_times([2.5 * MINUTE] * 8, 3), np.array([10.0, 20.0, 30.0]) * MINUTE,
                               np.full(3, 60 * MINUTE))
    bounds = count_bounds(instance)
    assert bounds[0] == pytest.approx(30 * MINUTE)       # one UAV: 10 + 8 × 2.5
    assert bounds[1] == pytest.approx(25 * MINUTE)
    assert bounds[2] == pytest.approx(32.5 * MINUTE)     # the third launches at 30 and flies a row
    assert mission_lower_bound(instance) == pytest.approx(25 * MINUTE)


def test_rows_are_indivisible():
    # 4 rows of 100 s, delays 0 and 100 s: sharing the work evenly would give 250 s, but UAV 2 can
    # fly one row by 200 s and UAV 1 three by 300 s: 300 s (3 + 1 or 2 + 2 rows both take 300 s)
    instance = RoutingInstance(row_times([100.0] * 4), np.array([0.0, 100.0]), np.full(2, 3600.0))
    assert mission_lower_bound(instance) == pytest.approx(300.0)
    assert brute_force_optimum(instance) == pytest.approx(300.0)


def test_rows_that_cannot_be_packed_are_proven_impossible():
    # three rows of 500 s, two 900 s batteries: each UAV flies at most one row
    instance = RoutingInstance(row_times([500.0] * 3), np.zeros(2), np.full(2, 900.0))
    assert mission_lower_bound(instance) == inf


def test_a_forced_count_uses_its_own_bound():
    instance = RoutingInstance(row_times([2.5 * MINUTE] * 8, 3), np.array([10.0, 20.0, 30.0]) * MINUTE,
                               np.full(3, 60 * MINUTE), uav_count=3)
    assert mission_lower_bound(instance) == pytest.approx(32.5 * MINUTE)


SMALL = {
    "square, 2 UAVs": (rectangle(4, 400.0), (200.0, -100.0), Fleet.uniform(2, 10.0, 3600.0, 2, 0.0)),
    "field strip, setup": (rectangle(4, 1600.0), (-200.0, 200.0), Fleet.uniform(2, 15.0, 1800.0, 1, 480.0)),
    "ragged, 3 UAVs": (ragged(4, 7), (500.0, -150.0), Fleet.uniform(3, 12.0, 1200.0, 2, 60.0)),
    "ragged, base inside": (ragged(5, 11), (700.0, 200.0), Fleet.uniform(2, 12.0, 3600.0, 1, 30.0)),
    "mixed fleet": (ragged(4, 2), (-100.0, 0.0),
                    Fleet((Uav("a", 20.0, 900.0), Uav("b", 10.0, 1500.0)), 1, 60.0)),
    "tight battery": (rectangle(4, 900.0), (-50.0, 100.0), Fleet.uniform(3, 10.0, 250.0, 3, 20.0)),
}


@pytest.mark.parametrize("avoid_diagonals", [True, False])
@pytest.mark.parametrize("case", list(SMALL), ids=list(SMALL))
def test_the_bound_never_exceeds_the_optimum(case, avoid_diagonals):
    rows, base, fleet = SMALL[case]
    _, instance = geometric(rows, base, fleet, avoid_diagonals)
    optimum = brute_force_optimum(instance)
    assert optimum < inf
    assert mission_lower_bound(instance) <= optimum * (1 + 1e-9)
    assert mission_lower_bound(instance) > 0.5 * optimum          # and it says something
