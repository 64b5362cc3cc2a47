"""The §3.1 graph: node numbering, cost matrix C, travel times C_ij / V^k and two bounds."""

import itertools

import numpy as np
import pytest
from uavcoverage.plugin.core.geometry.rows import Row
from uavcoverage.plugin.core.mission.fleet import Fleet, Uav
from uavcoverage.plugin.core.routing.graph import (
    BASE_NODE,
    EuclideanTransit,
    end_node,
    least_total_flight,
    node_points,
    path_time,
    row_count,
    shortest_times_from,
    start_node,
    travel_times,
)

ROWS = (Row(7, (0.0, 50.0), (300.0, 50.0), 1), Row(8, (0.0, 150.0), (300.0, 150.0), 2))


def test_numbering_is_the_papers_minus_one():
    # paper: base 1, row i → 2i (start), 2i + 1 (end); here every index is one less
    assert BASE_NODE == 1 - 1
    for position in range(1, 6):
        assert start_node(position) == 2 * position - 1
        assert end_node(position) == 2 * position + 1 - 1
    assert row_count(11) == 5


@pytest.mark.parametrize("nodes", [0, 1, 2, 4])
def test_a_graph_needs_an_odd_node_count_with_a_row(nodes):
    with pytest.raises(ValueError):
        row_count(nodes)


def test_node_points_follow_list_positions_not_row_ids():
    points = node_points((-40.0, 0.0), ROWS)
    assert points.shape == (5, 2)
    assert points.tolist() == [[-40.0, 0.0], [0.0, 50.0], [300.0, 50.0], [0.0, 150.0], [300.0, 150.0]]


def test_euclidean_costs_are_distances():
    points = np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 0.0]])
    costs = EuclideanTransit().distances(points)
    assert costs.tolist() == [[0.0, 5.0, 3.0], [5.0, 0.0, 4.0], [3.0, 4.0, 0.0]]


def test_travel_times_divide_by_each_uavs_speed():
    fleet = Fleet((Uav("slow", 10.0, 900.0), Uav("fast", 20.0, 900.0)), 1, 0.0)
    times = travel_times(node_points((-40.0, 0.0), ROWS), fleet, EuclideanTransit())
    assert times.shape == (2, 5, 5)
    # row 1 is 300 m long; base → row 1 start is hypot(40, 50)
    assert times[0, 1, 2] == pytest.approx(30.0) and times[1, 1, 2] == pytest.approx(15.0)
    assert times[0, 0, 1] == pytest.approx(np.hypot(40.0, 50.0) / 10.0)


def test_travel_times_keep_an_asymmetric_transit_model():
    class Headwind:
        def distances(self, points):
            matrix = EuclideanTransit().distances(points)
            return matrix + np.triu(np.ones_like(matrix), 1) * 10.0   # flying "up" costs 10 m more

    fleet = Fleet.uniform(1, 5.0, 900.0, 1, 0.0)
    times = travel_times(node_points((-40.0, 0.0), ROWS), fleet, Headwind())
    assert times[0, 1, 2] == pytest.approx(310.0 / 5.0)
    assert times[0, 2, 1] == pytest.approx(300.0 / 5.0)


def test_path_time_sums_the_legs():
    times = np.arange(16, dtype=float).reshape(4, 4)
    assert path_time(times, (0, 2, 3, 0)) == times[0, 2] + times[2, 3] + times[3, 0]
    assert path_time(times, ()) == 0.0


def test_shortest_times_take_a_shortcut_the_direct_leg_misses():
    times = np.array([[0.0, 10.0, 1.0],
                      [10.0, 0.0, 1.0],
                      [1.0, 7.0, 0.0]])
    assert shortest_times_from(times, 0).tolist() == [0.0, 8.0, 1.0]      # 0 → 2 → 1
    assert shortest_times_from(times.T, 0).tolist() == [0.0, 2.0, 1.0]    # to 0: 1 → 2 → 0


def _best_total_flight(times: np.ndarray, tours: int) -> float:
    """Brute force: every split of the rows into ``tours`` ordered, directed sequences."""
    rows = row_count(times.shape[1])
    best = np.inf
    for order in itertools.permutations(range(1, rows + 1)):
        for flips in itertools.product((False, True), repeat=rows):
            for cuts in itertools.combinations(range(1, rows), tours - 1):
                total = 0.0
                for part in np.split(np.array(order), cuts):
                    nodes = [BASE_NODE]
                    for p in part:
                        pair = (end_node(p), start_node(p)) if flips[p - 1] else (start_node(p), end_node(p))
                        nodes.extend(pair)
                    total += path_time(times[0], [*nodes, BASE_NODE])
                best = min(best, total)
    return best


@pytest.mark.parametrize("tours", [1, 2])
def test_flight_lower_bound_never_exceeds_the_best_total_flight(tours):
    rows = (Row(1, (0.0, 0.0), (200.0, 0.0), 1), Row(2, (0.0, 80.0), (200.0, 80.0), 2),
            Row(3, (30.0, 160.0), (170.0, 160.0), 3))
    fleet = Fleet.uniform(1, 10.0, 900.0, 1, 0.0)
    times = travel_times(node_points((100.0, -120.0), rows), fleet, EuclideanTransit())
    bound = least_total_flight(times, tours)
    rows_alone = (200.0 + 200.0 + 140.0) / 10.0
    assert rows_alone < bound <= _best_total_flight(times, tours) + 1e-9


def test_flight_lower_bound_with_free_transit_is_the_row_time():
    times = np.zeros((2, 5, 5))
    times[:, 1, 2] = times[:, 2, 1] = 150.0
    times[:, 3, 4] = times[:, 4, 3] = 90.0
    times[1] *= 2.0                                    # the second UAV is twice as slow
    assert least_total_flight(times, 2) == pytest.approx(240.0)
