"""Exact min-max routing by set partitioning over every tour that could beat a known plan.

With the min-max objective (eq. 5), a plan is a choice of one set of rows S_k per launched
UAV k, the sets partitioning the rows, each flown by the quickest tour over it; its mission
time is V = max_k (d_k + flight_k(S_k)) (eqs. 6–7) with flight_k(S_k) ≤ L_k (eq. 8). A plan
better than a known one of mission time U uses only sets with d_k + flight_k(S) < U, and
:func:`.held_karp.tour_table` lists every such set with its exact least flight. So the
master problem below has the same optimum as eqs. 5–16 whenever that optimum is below U, and
its infeasibility proves the known plan optimal. Without a known plan the cap is the battery:
then infeasibility proves that no plan exists.

Master, with λ_kS = 1 when UAV slot k flies the set S:

    min V  subject to
        Σ_{k, S ∋ r} λ_kS = 1                  every row once (eqs. 9, 10, 12)
        z_k = Σ_S λ_kS,  z_1 = 1,  z_{k+1} ≤ z_k   one tour per launched UAV, UAV k the k-th launched
        V ≥ d_k·z_k + Σ_S flight_k(S)·λ_kS     (eqs. 5–7)
        Σ_k z_k = m                            when the number of UAVs is forced (eq. 15).

Identical UAVs launched in the same batch (same travel times, battery and setup delay) are
interchangeable: their sets are ordered by lowest row, which cuts off no plan up to relabelling.
"""
from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pulp

from ..errors import SolveCancelled
from ..iterate import pairwise
from .backends import ProgressHook, make_solver, new_variable, solve, weighted_sum
from .budget import MILP_MIN_S, TOLERANCE
from .graph import row_count
from .held_karp import TooManyTours, TourTable, quickest_tour, tour_table
from .instance import INFEASIBLE, NO_SOLUTION, OPTIMAL, TIME_LIMIT, RoutingInstance, RoutingResult

MAX_TABLE_STATES = 8_000_000
"""Largest layer of the tour enumeration, in (set, pass) values (8 bytes each)."""
BUILD_RATE = 250_000
"""Row memberships (non-zeros of the master) PuLP and HiGHS take in per second, about, on the
2-core machines of bench/: a master that would take longer to build than the time left is
not built (building it cannot be interrupted)."""
MAX_MEMBERSHIPS = 500_000
"""Largest master built at all, in row memberships: HiGHS does not stop at its time limit inside
the root LP of a master much larger than this (tri-25-o4 of bench/, 3.2 million memberships,
ran 96 s on a 50 s limit), while the largest masters that prove in bench/ hold about 150 000."""


@dataclass(frozen=True)
class _Column:
    slot: int
    mask: int
    """Bit r set: the column flies 0-based row r."""
    flight: float


def _caps(instance: RoutingInstance, ceiling: float | None) -> list[float]:
    """Per slot, the most it may fly in a plan better than ``ceiling`` (eqs. 6–8)."""
    return [float(instance.batteries[k]) if ceiling is None else
            min(float(instance.batteries[k]), ceiling * (1 - TOLERANCE) - float(instance.setup_delays[k]))
            for k in range(instance.slot_count)]


def _tables(instance: RoutingInstance, ceiling: float | None, deadline: float,
            is_canceled: Callable[[], bool]) -> list[list[_Column]]:
    """Per slot, every set of rows it may fly in a plan better than ``ceiling`` (listed once for
    slots with the same times), without sets so small that the other slots, flying their largest
    sets, could not cover the rest."""
    rows = row_count(instance.node_count)
    times = np.asarray(instance.times, dtype=float)
    caps = _caps(instance, ceiling)
    leader = instance.same_times_as()

    def stop() -> bool:
        return is_canceled() or time.monotonic() > deadline

    listed: dict[int, TourTable] = {}
    for k in range(instance.slot_count):                  # the leader's cap is the largest of its slots
        if leader[k] not in listed:
            cap = max(c for j, c in enumerate(caps) if leader[j] == leader[k])
            listed[leader[k]] = tour_table(times[k], rows, instance.avoid_diagonals, cap, MAX_TABLE_STATES,
                                           stop)
    tables = [listed[leader[k]].within(cap) for k, cap in enumerate(caps)]
    most = [int(t.sizes().max(initial=0)) for t in tables]
    tables = [t.at_least(rows - (sum(most) - most[k])) for k, t in enumerate(tables)]
    return [[_Column(k, mask, flight) for mask, flight in zip(t.masks.tolist(), t.flights.tolist())]
            for k, t in enumerate(tables)]


def _can_cover(columns: list[list[_Column]], rows: int) -> bool:
    """Whether the master could have a solution at all: the first slot has a set to fly and
    every row is in some set."""
    union = 0
    for own in columns:
        for column in own:
            union |= column.mask
    return bool(columns and columns[0]) and union == (1 << rows) - 1


def _no_better_plan(known: tuple[tuple[int, ...], ...] | None, ceiling: float | None) -> RoutingResult:
    """An infeasible master: the ``known`` plan is optimal, or with none, no plan exists."""
    if known is None:
        return RoutingResult((), None, None, INFEASIBLE)
    return RoutingResult(known, ceiling, ceiling, OPTIMAL)


def _lowest_row(mask: int) -> int:
    return (mask & -mask).bit_length() - 1


class _Master:
    def __init__(self, instance: RoutingInstance, columns: list[list[_Column]]):
        rows, slots = row_count(instance.node_count), instance.slot_count
        problem = pulp.LpProblem("coverage_partition", pulp.LpMinimize)
        longest = new_variable(problem, "V", 0)
        problem += longest
        chosen: list[dict[pulp.LpVariable, _Column]] = []
        covering: list[list[pulp.LpVariable]] = [[] for _ in range(rows)]
        for k, own_columns in enumerate(columns):
            own = {}
            for index, column in enumerate(own_columns):
                var = new_variable(problem, f"t_{k}_{index}", category=pulp.LpBinary)
                own[var] = column
                for r in range(rows):
                    if column.mask >> r & 1:
                        covering[r].append(var)
            chosen.append(own)
        launched = [pulp.lpSum(list(own)) for own in chosen]
        for r, vars_r in enumerate(covering):
            problem += pulp.lpSum(vars_r) == 1, f"row_{r}"
        for k in range(slots):
            problem += launched[k] <= (1 if k == 0 else launched[k - 1]), f"launch_order_{k}"
            flight = weighted_sum({var: column.flight for var, column in chosen[k].items()})
            problem += longest >= float(instance.setup_delays[k]) * launched[k] + flight, f"time_{k}"
        problem += launched[0] == 1, "first_uav_launches"
        if instance.uav_count is not None:
            problem += pulp.lpSum(launched) == instance.uav_count, "forced_count"
        for batch in instance.interchangeable_batches():
            for a, b in pairwise(batch):
                low_a = weighted_sum({v: _lowest_row(c.mask) for v, c in chosen[a].items()})
                low_b = weighted_sum({v: _lowest_row(c.mask) for v, c in chosen[b].items()})
                problem += low_b >= low_a + 1 - rows * (1 - launched[b]), f"batch_order_{a}"
        self.problem, self.chosen = problem, chosen

    def tours(self, instance: RoutingInstance) -> tuple[tuple[int, ...], ...]:
        """One tour per slot from the chosen columns, () for slots not launched."""
        rows = row_count(instance.node_count)
        by_slot = {c.slot: c for own in self.chosen for var, c in own.items() if (var.varValue or 0) > 0.5}
        return tuple(
            () if k not in by_slot else quickest_tour(
                instance.times[k], [r for r in range(rows) if by_slot[k].mask >> r & 1],
                instance.avoid_diagonals)
            for k in range(instance.slot_count))


def solve_by_partition(instance: RoutingInstance, known: tuple[tuple[int, ...], ...] | None, solver_name: str,
                       enumeration_deadline: float, time_limit_s: float, mip_gap: float,
                       is_canceled: Callable[[], bool],
                       on_progress: ProgressHook | None = None) -> RoutingResult | None:
    """The min-max optimum of ``instance`` (or the ``known`` plan, proven optimal), or a plan
    and bound when the master stops at its time limit; None when the sets of rows that could
    beat ``known`` are too many to list by ``enumeration_deadline`` (:data:`MAX_TABLE_STATES`)
    or to build into a master within ``time_limit_s`` (:data:`BUILD_RATE`) or at all
    (:data:`MAX_MEMBERSHIPS`).
    Raises :class:`.SolveCancelled` once ``is_canceled()`` turns true."""
    started = time.monotonic()
    ceiling = None if known is None else instance.mission_time(known)
    try:
        columns = _tables(instance, ceiling, enumeration_deadline, is_canceled)
    except TooManyTours:
        if is_canceled():
            raise SolveCancelled() from None
        return None
    if not _can_cover(columns, row_count(instance.node_count)):
        return _no_better_plan(known, ceiling)
    memberships = sum(bin(column.mask).count("1") for own in columns for column in own)
    if memberships > min(MAX_MEMBERSHIPS, BUILD_RATE * (time_limit_s - (time.monotonic() - started))):
        return None
    master = _Master(instance, columns)
    remaining = max(time_limit_s - (time.monotonic() - started), MILP_MIN_S)
    outcome = solve(master.problem, make_solver(solver_name, remaining, mip_gap, is_canceled, on_progress,
                                                presolve=False))
    if outcome.status == INFEASIBLE:
        return _no_better_plan(known, ceiling)
    if outcome.status == NO_SOLUTION and known is None:
        return RoutingResult((), None, None, NO_SOLUTION)
    if outcome.status == NO_SOLUTION:
        # mypy narrowing, not a check: None returned above; ceiling is known's time
        assert known is not None and ceiling is not None  # nosec B101
        bound = None if outcome.bound is None else min(outcome.bound, ceiling)
        return RoutingResult(known, ceiling, bound, TIME_LIMIT)
    tours = master.tours(instance)
    mission = instance.mission_time(tours)
    if outcome.status == OPTIMAL:                         # proven within mip_gap (and HiGHS's own tolerances)
        bound = max(outcome.bound if outcome.bound is not None else mission, mission * (1 - mip_gap))
    else:
        bound = outcome.bound if outcome.bound is not None else 0.0
    bound = min(bound, mission)
    return RoutingResult(tours, mission, bound, outcome.status)
