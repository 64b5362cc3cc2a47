"""The graph of §3.1: the base and the row ends as nodes, travel costs between them.

Node numbering. The paper numbers the base 1 and gives the i-th row nodes 2i (start) and
2i + 1 (end). Arrays here are 0-based, so every index is the paper's number minus one:

- index 0 is the base (paper node 1);
- the r-th row of the list given (1-based position r) has its ``start`` at index ``2r − 1``
  (paper node 2r) and its ``end`` at index ``2r`` (paper node 2r + 1).

With N = 2R + 1 nodes for R rows, odd indices are row starts and even indices above 0 are
row ends. Positions, not ``Row.row_id``, decide the indices, so any list of rows (a subset
for a balancing round, rows numbered from any value) gives a well-formed graph.

The planner's costs come from the flight model (:func:`..flight.legs.flight_times`: turns, lead-ins,
climb, landing), and are asymmetric; the solver never assumes C_ij = C_ji. :func:`travel_times` over a
:class:`TransitModel` is the paper's straight-line C_ij / V^k, which the flight model's ``PAPER_MODEL``
reproduces bit for bit (tested) and the benchmarks of the paper's model use.
"""

from collections.abc import Sequence
from typing import Protocol

import numpy as np

from ..geometry.rows import Point, Row
from ..iterate import pairwise
from ..mission.fleet import Fleet

BASE_NODE = 0


def start_node(position: int) -> int:
    """Index of the ``start`` of the row at 1-based ``position`` (paper node 2r)."""
    return 2 * position - 1


def end_node(position: int) -> int:
    """Index of the ``end`` of the row at 1-based ``position`` (paper node 2r + 1)."""
    return 2 * position


def position_of(node: int) -> int:
    """The 1-based position of the row whose start or end is ``node`` (not the base)."""
    return (node + 1) // 2


def enters_at_start(node: int) -> bool:
    """Whether ``node`` is a row's ``start``: a pass entered there flies the row forward."""
    return node % 2 == 1


def row_count(node_count: int) -> int:
    """R for a graph of N = 2R + 1 nodes."""
    if node_count < 3 or node_count % 2 == 0:
        raise ValueError(f"a coverage graph has 2R + 1 nodes (R ≥ 1), got {node_count}")
    return (node_count - 1) // 2


def pass_nodes(rows: int) -> tuple[np.ndarray, np.ndarray]:
    """(R, 2) entry and exit nodes of each row flown forward (o = 0) or reversed (o = 1)."""
    starts = np.array([start_node(r) for r in range(1, rows + 1)])
    ends = np.array([end_node(r) for r in range(1, rows + 1)])
    return np.stack([starts, ends], axis=1), np.stack([ends, starts], axis=1)


def node_points(base: Point, rows: Sequence[Row]) -> np.ndarray:
    """Coordinates of the N = 2R + 1 nodes, (N, 2) metres, in the numbering above."""
    points = np.empty((2 * len(rows) + 1, 2), dtype=float)
    points[BASE_NODE] = base
    for position, row in enumerate(rows, start=1):
        points[start_node(position)] = row.start
        points[end_node(position)] = row.end
    return points


class TransitModel(Protocol):
    """How far it is to fly between two nodes: the cost matrix C of §3.1."""

    def distances(self, points: np.ndarray) -> np.ndarray:
        """(N, N) metres, ``[i, j]`` from node i to node j; need not be symmetric."""


class EuclideanTransit:
    """C_ij = straight-line distance between the nodes, as in the paper (§3.1)."""

    def distances(self, points: np.ndarray) -> np.ndarray:
        delta = points[:, None, :] - points[None, :, :]
        return np.hypot(delta[..., 0], delta[..., 1])


def travel_times(points: np.ndarray, fleet: Fleet, transit: TransitModel) -> np.ndarray:
    """(M, N, N) seconds: ``[k, i, j] = C_ij / V^k``, the coefficients of eqs. 6 and 8."""
    distances = np.asarray(transit.distances(points), dtype=float)
    speeds = np.array([uav.speed_ms for uav in fleet.uavs], dtype=float)
    return distances[None, :, :] / speeds[:, None, None]


def path_time(times_k: np.ndarray, nodes: Sequence[int]) -> float:
    """Σ times_k[a, b] over consecutive nodes: the flight part of eq. 6 along one tour."""
    return float(sum(times_k[a, b] for a, b in pairwise(nodes)))


def least_total_flight(times: np.ndarray, tours: int) -> float:
    """Seconds that any ``tours`` tours flying every row must fly in total, at least (from the travel
    times alone; :func:`.bounds.flight_lower_bound` is the stronger bound of an instance).

    Each row is flown end to end (its cheapest direction at the fastest UAV), each row is
    left once from its second end towards some node other than its partner, and each tour
    leaves the base once; these legs are all distinct, so their cheapest times add up.
    """
    fastest = np.min(np.asarray(times, dtype=float), axis=0)
    rows = row_count(fastest.shape[0])
    total = tours * float(np.min(fastest[BASE_NODE, 1:]))
    for position in range(1, rows + 1):
        s, e = start_node(position), end_node(position)
        others = [j for j in range(fastest.shape[0]) if j not in (s, e)]
        total += min(fastest[s, e], fastest[e, s]) + float(np.min(fastest[[s, e]][:, others]))
    return total


def row_trips(times_k: np.ndarray) -> np.ndarray:
    """(R,) the least flight of a tour that flies the row at each position alone: base → row (either way)
    → base, by the quickest paths (a sortie with that row flies at least this long)."""
    times_k = np.asarray(times_k, dtype=float)
    outbound = shortest_times_from(times_k, BASE_NODE)
    inbound = shortest_times_from(times_k.T, BASE_NODE)
    starts, ends = pass_nodes(row_count(times_k.shape[0]))[0].T
    return np.minimum(outbound[starts] + times_k[starts, ends] + inbound[ends],
                      outbound[ends] + times_k[ends, starts] + inbound[starts])


def shortest_times_from(times_k: np.ndarray, source: int) -> np.ndarray:
    """(N,) least time from ``source`` to every node over the complete graph (dense Dijkstra).

    Travel times need not obey the triangle inequality (a ``times`` override, a turn model),
    so a direct leg is not always the quickest way. Pass ``times_k.T`` for times *to* ``source``.
    """
    count = times_k.shape[0]
    best = np.full(count, np.inf)
    best[source] = 0.0
    settled = np.zeros(count, dtype=bool)
    for _ in range(count):
        node = int(np.argmin(np.where(settled, np.inf, best)))
        settled[node] = True
        best = np.minimum(best, best[node] + times_k[node])
    return best
