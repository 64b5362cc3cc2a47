"""The lower bound of plugin/core/routing/bounds.py: hand-computed values, and never above a true optimum.

The optima come from brute force (helpers.brute_force_optimum: every split of the rows among the
UAVs, every order and every direction), which shares no code with the planner.
"""

from math import inf

import numpy as np
import pytest
from helpers import MINUTE, SMALL, brute_force_optimum, geometric, row_times
from uavcoverage.plugin.core.routing.bounds import count_bounds, mission_lower_bound
from uavcoverage.plugin.core.routing.instance import RoutingInstance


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


@pytest.mark.parametrize("avoid_diagonals", [True, False])
@pytest.mark.parametrize("case", list(SMALL), ids=list(SMALL))
def test_the_bound_never_exceeds_the_optimum(case, avoid_diagonals):
    rows, base, fleet = SMALL[case]
    _, instance = geometric(rows, base, fleet, avoid_diagonals)
    optimum = brute_force_optimum(instance)
    assert optimum < inf
    assert mission_lower_bound(instance) <= optimum * (1 + 1e-9)
    assert mission_lower_bound(instance) > 0.5 * optimum          # and it says something
