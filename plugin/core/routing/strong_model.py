"""A stronger MILP for the routing problem of §3.2: the same optimum as eqs. 5–16, proven faster.

The paper's graph doubles every row (two nodes joined by eq. 12). Here a row is one cluster
with a direction choice: a *pass* (r, o) is row r flown forward (o = 0, start → end) or
reversed (o = 1), and the binaries are the legs between passes, per UAV slot k:

- ``go[k, r, o]``: UAV k leaves the base for pass (r, o); ``home[k, r, o]``: it flies home
  after it; ``x[k, r, o, q, p]``: after pass (r, o) it flies pass (q, p), q ≠ r. With eqs.
  13–14 only p ≠ o exists (a row flown forward ends on the ``end`` side, so the next row is
  entered there and flown reversed): the diagonal legs are simply not in the model.
- ``z[k]``: UAV k launches (Σ go = z ≤ 1, eq. 15 with m = Σ z); ``V`` the mission time (eq. 5);
  ``u[r]`` the MTZ order of the rows (eq. 11, in its Desrochers–Laporte lifted form).

Constraints: every row flown once (eqs. 9 and 12 together); a UAV leaves every pass it
enters (eq. 10); T_k = d_k·z_k + Σ leg times ≤ V (eqs. 6–7); flight ≤ L_k·z_k (eq. 8); a row
only on a launched UAV; z_{k+1} ≤ z_k and z_1 = 1 (UAV k is the k-th launched, as in
:mod:`.milp`). Then, cutting off no optimum:

- the bound of :mod:`.bounds`: V ≥ Σ_m B(m)·(z_m − z_{m+1}), and exactly-m launches that
  B(m) proves impossible are forbidden;
- symmetry breaking among identical UAVs (same times, same battery): within a batch of equal
  setup delay the routes are ordered by their first row (UAV k + 1 flies row r only if UAV k
  flies a row before r); across batches a UAV flies no less than any UAV of a later batch
  (putting the longer flights on the earlier launches never raises max_k T_k: d ≤ d' and
  f ≥ f' give max(d + f, d' + f') ≤ max(d + f', d' + f)); :func:`canonical_tours` puts any
  plan in that order without making it slower;
- the plan of :mod:`.heuristic` as MIP start (HiGHS ``setSolution``, CBC ``-mips``), which is
  also the solver's first incumbent and so its cutoff.

:func:`solve_strong_model` never returns a plan slower than the heuristic one, and when the
heuristic plan already meets the bound it is returned as proven optimal without a solve. With
the min-max objective it first tries the exact set partitioning of :mod:`.tour_partition`
over every tour that could beat the heuristic plan; only when those tours are too many to
list within :data:`PARTITION_SHARE` of the time limit does it go on: on instances small
enough for the MILP below, the latest UAV's regions are re-solved exactly
(:mod:`.region_search`), the heuristic's local search goes on from the best plan while it
gains, and the MILP takes the time left. Instances whose leg count exceeds :data:`MAX_LEGS`
are not handed to the MILP (building and solving them would not finish in a useful time): the
local search goes on from the best plan for all the time left, and that plan comes back with
its gap.
"""
from __future__ import annotations

import time
from collections.abc import Callable
from itertools import pairwise
from math import isfinite

import numpy as np
import pulp

from .backends import ProgressHook, make_solver, solve
from .bounds import count_bounds, least_flights
from .graph import BASE_NODE, end_node, path_time, row_count, start_node
from .heuristic import heuristic_tours
from .instance import (
    DEFAULT_RHO,
    INFEASIBLE,
    NO_SOLUTION,
    OBJECTIVES,
    OPTIMAL,
    TIME_LIMIT,
    RoutingInstance,
    RoutingResult,
)
from .paper_model import bound_on_mission_time
from .region_search import improve_regions
from .set_partition import solve_by_partition

MAX_LEGS = 60_000
"""Largest number of leg binaries handed to the MILP (M·R·(R − 1)·2 with eqs. 13–14)."""
HEURISTIC_SHARE = 0.15
QUICK_SHARE = 0.02
QUICK_MAX_S = 0.3
"""Time for a first set-partitioning attempt against the heuristic's first plan (the small
instances it proves take milliseconds; the others would spend it all listing in vain)."""
PARTITION_SHARE = 0.4
PARTITION_MAX_S = 5.0
"""Time (share of the limit, at most seconds) for listing the tours that could beat the
heuristic plan (:mod:`.tour_partition`); a listing that needs more grows beyond memory anyway."""
REGION_SHARE = 0.5
"""Share of the time left for re-solving the latest UAV's region (:mod:`.region_search`) when
the listing gave up and the instance is small enough for the MILP."""
SEARCH_SHARE = 0.5
"""Most of the time left after that for the heuristic's local search, going on from the best
plan until it stops gaining, before the MILP; on instances too large for the MILP it gets all
of the time left."""
HEURISTIC_MAX_S = 4.0
"""The heuristic's local search ends by then, so that its best plan is known within 5 s at any limit."""
_TOLERANCE = 1e-9


def _passes(rows: int) -> tuple[list[tuple[int, int]], list[tuple[int, int]]]:
    """Entry and exit node of each pass, indexed [r][o] (r 0-based)."""
    entry = [(start_node(r + 1), end_node(r + 1)) for r in range(rows)]
    exit_ = [(end_node(r + 1), start_node(r + 1)) for r in range(rows)]
    return entry, exit_


def leg_count(instance: RoutingInstance) -> int:
    """Binaries of the strong model for ``instance``."""
    rows = row_count(instance.node_count)
    per_pair = 2 if instance.avoid_diagonals else 4
    return instance.slot_count * (rows * (rows - 1) * per_pair + 4 * rows)


def identical_runs(instance: RoutingInstance) -> list[list[int]]:
    """Maximal runs of consecutive slots with the same travel times and battery and
    non-decreasing setup delays (as eq. 7 gives them): the UAVs symmetry breaking may reorder."""
    times = np.asarray(instance.times, dtype=float)
    delays = instance.setup_delays
    runs = [[0]]
    for k in range(1, instance.slot_count):
        same = (np.array_equal(times[k], times[k - 1]) and instance.batteries[k] == instance.batteries[k - 1]
                and delays[k] >= delays[k - 1])
        if same:
            runs[-1].append(k)
        else:
            runs.append([k])
    return runs


def _batches(instance: RoutingInstance, run: list[int]) -> list[list[int]]:
    """The slots of ``run`` grouped by equal setup delay, in launch order."""
    return [batch for batch in instance.interchangeable_batches() if batch[0] in run]


def _first_row(tour: tuple[int, ...]) -> int:
    return min((node + 1) // 2 for node in tour[1:-1]) if tour else 1 << 30


def canonical_tours(instance: RoutingInstance, tours: tuple[tuple[int, ...], ...]) -> tuple[tuple[int, ...], ...]:
    """The same routes reassigned among identical UAVs in the order the symmetry breaking
    demands: longer flights on earlier batches, within a batch by first row; never slower."""
    out = list(tours)
    for run in identical_runs(instance):
        times_k = np.asarray(instance.times[run[0]], dtype=float)
        routes = sorted((tours[k] for k in run), key=lambda tour: -path_time(times_k, tour) if tour else 1.0)
        taken = 0
        for batch in _batches(instance, run):
            for slot, tour in zip(batch, sorted(routes[taken:taken + len(batch)], key=_first_row)):
                out[slot] = tour
            taken += len(batch)
    return tuple(out)


class _StrongModel:
    def __init__(self, instance: RoutingInstance, objective: str, rho: float, bounds: list[float],
                 ceiling: float | None):
        times = np.asarray(instance.times, dtype=float)
        slots, rows = instance.slot_count, row_count(instance.node_count)
        entry, exit_ = _passes(rows)
        after = ((1,), (0,)) if instance.avoid_diagonals else ((0, 1), (0, 1))
        self.instance, self.rows, self.entry, self.exit = instance, rows, entry, exit_
        problem = pulp.LpProblem("coverage_routing_strong", pulp.LpMinimize)
        binary = pulp.LpBinary
        go = {(k, r, o): pulp.LpVariable(f"go_{k}_{r}_{o}", cat=binary)
              for k in range(slots) for r in range(rows) for o in (0, 1)}
        home = {(k, r, o): pulp.LpVariable(f"home_{k}_{r}_{o}", cat=binary)
                for k in range(slots) for r in range(rows) for o in (0, 1)}
        x = {(k, r, o, q, p): pulp.LpVariable(f"x_{k}_{r}_{o}_{q}_{p}", cat=binary)
             for k in range(slots) for r in range(rows) for o in (0, 1)
             for q in range(rows) if q != r for p in after[o]}
        z = [pulp.LpVariable(f"z_{k}", cat=binary) for k in range(slots)]
        longest = pulp.LpVariable("V", lowBound=0)
        order = [pulp.LpVariable(f"u_{r}", lowBound=1, upBound=rows) for r in range(rows)]
        into: dict[tuple[int, int, int], list] = {key: [go[key]] for key in go}
        out_of: dict[tuple[int, int, int], list] = {key: [home[key]] for key in home}
        pair: dict[tuple[int, int], list] = {}
        both_ways: dict[tuple[int, int, int], list] = {}
        for (k, r, o, q, p), var in x.items():
            into[k, q, p].append(var)
            out_of[k, r, o].append(var)
            pair.setdefault((r, q), []).append(var)
            both_ways.setdefault((k, min(r, q), max(r, q)), []).append(var)
        flight = []
        for k in range(slots):
            own = times[k]
            terms = {}
            for r in range(rows):
                for o in (0, 1):
                    a, b = entry[r][o], exit_[r][o]
                    terms[go[k, r, o]] = own[BASE_NODE, a] + own[a, b]
                    terms[home[k, r, o]] = own[b, BASE_NODE]
                    for q in range(rows):
                        if q != r:
                            for p in after[o]:
                                c = entry[q][p]
                                terms[x[k, r, o, q, p]] = own[b, c] + own[c, exit_[q][p]]
            flight.append(pulp.LpAffineExpression({var: float(c) for var, c in terms.items() if c != 0}))
        land = [flight[k] + float(instance.setup_delays[k]) * z[k] for k in range(slots)]
        if objective == "minmax":
            problem += longest
        elif objective == "minmax+count":
            problem += longest + rho * pulp.lpSum(z)
        else:
            problem += longest + (rho / slots) * pulp.lpSum(land)
        flown = {}
        for k in range(slots):
            problem += land[k] <= longest, f"time_{k}"
            problem += flight[k] <= float(instance.batteries[k]) * z[k], f"battery_{k}"
            problem += pulp.lpSum(go[k, r, o] for r in range(rows) for o in (0, 1)) == z[k], f"launch_{k}"
            if k > 0:
                problem += z[k] <= z[k - 1], f"launch_order_{k}"
            for r in range(rows):
                for o in (0, 1):
                    problem += pulp.lpSum(into[k, r, o]) == pulp.lpSum(out_of[k, r, o]), f"flow_{k}_{r}_{o}"
                flown[k, r] = pulp.lpSum(into[k, r, 0] + into[k, r, 1])
                problem += flown[k, r] <= z[k], f"on_launched_{k}_{r}"
        for r in range(rows):
            problem += pulp.lpSum(flown[k, r] for k in range(slots)) == 1, f"row_{r}"
        for (k, r, q), legs in both_ways.items():  # no 2-cycle r ⇄ q: x(S) ≤ y(S) − y_q, S = {r, q}
            problem += pulp.lpSum(legs) <= flown[k, r], f"two_cycle_{k}_{r}_{q}"
            problem += pulp.lpSum(legs) <= flown[k, q], f"two_cycle_{k}_{q}_{r}"
        if ceiling is not None:
            self._below(problem, ceiling, flight, flown, z, rows)
        for (r, q), legs in pair.items():
            back = pair.get((q, r), [])
            problem += (order[r] - order[q] + rows * pulp.lpSum(legs) + (rows - 2) * pulp.lpSum(back)
                        <= rows - 1), f"mtz_{r}_{q}"
        problem += z[0] == 1, "first_uav_launches"
        exactly = [z[m - 1] - (z[m] if m < slots else 0) for m in range(1, slots + 1)]
        for m, bound in enumerate(bounds, start=1):
            if not isfinite(bound):
                problem += exactly[m - 1] == 0, f"impossible_count_{m}"
        problem += longest >= pulp.lpSum(b * e for b, e in zip(bounds, exactly) if isfinite(b)), "bound_by_count"
        if instance.uav_count is not None:
            problem += pulp.lpSum(z) == instance.uav_count, "forced_count"
        self._break_symmetry(problem, flown, flight, rows)
        self.problem, self.go, self.home, self.x, self.z = problem, go, home, x, z
        self.longest, self.order, self.bounds = longest, order, bounds

    def _below(self, problem, ceiling: float, flight, flown, z, rows: int) -> None:
        """Keep only plans with V ≤ ``ceiling`` (the start plan's time, so the start stays):
        UAV k then flies at most ceiling − d_k, hence at most n_k(ceiling) rows (:mod:`.bounds`)."""
        instance = self.instance
        for k in range(instance.slot_count):
            spare = ceiling - float(instance.setup_delays[k])
            fits = np.nonzero(least_flights(instance, k) <= spare * (1 + _TOLERANCE))[0]
            most = int(fits[-1]) + 1 if len(fits) else 0          # φ_k need not grow with n
            if spare < float(instance.batteries[k]):
                problem += flight[k] <= max(spare, 0.0) * z[k], f"ceiling_{k}"
            if most < rows:
                problem += pulp.lpSum(flown[k, r] for r in range(rows)) <= most * z[k], f"ceiling_rows_{k}"

    def _break_symmetry(self, problem, flown, flight, rows: int) -> None:
        for run in identical_runs(self.instance):
            batches = _batches(self.instance, run)
            for batch in batches:
                for k, nxt in pairwise(batch):
                    for r in range(rows):
                        problem += flown[nxt, r] <= pulp.lpSum(flown[k, q] for q in range(r)), f"sym_{nxt}_{r}"
            for earlier, later in pairwise(batches):
                for k in earlier:
                    for j in later:
                        problem += flight[k] >= flight[j], f"longer_first_{k}_{j}"

    def set_start(self, tours: tuple[tuple[int, ...], ...]) -> None:
        for group in (self.go, self.home, self.x):
            for var in group.values():
                var.setInitialValue(0)
        for k, tour in enumerate(tours):
            self.z[k].setInitialValue(1 if tour else 0)
            passes = [self._pass(tour[i]) for i in range(1, len(tour) - 1, 2)]
            for position, (r, o) in enumerate(passes, start=1):
                self.order[r].setInitialValue(position)
            if passes:
                self.go[(k, *passes[0])].setInitialValue(1)
                self.home[(k, *passes[-1])].setInitialValue(1)
            for (r, o), (q, p) in pairwise(passes):
                self.x[k, r, o, q, p].setInitialValue(1)
        used = sum(1 for tour in tours if tour)
        mission = self.instance.mission_time(tours)
        self.longest.setInitialValue(max(mission, self.bounds[used - 1]))

    @staticmethod
    def _pass(node: int) -> tuple[int, int]:
        """(row, direction) of the pass entered at ``node``."""
        return (node + 1) // 2 - 1, 0 if node % 2 == 1 else 1

    def tours(self) -> tuple[tuple[int, ...], ...] | None:
        """Follow the legs of every slot; None if they do not form tours covering every row."""
        def on(var) -> bool:
            return (var.varValue or 0.0) > 0.5

        following: dict[tuple[int, int, int], tuple[int, int]] = {}
        for (k, r, o, q, p), var in self.x.items():
            if on(var):
                following[k, r, o] = (q, p)
        tours = []
        for k in range(self.instance.slot_count):
            first = [(r, o) for (kk, r, o), var in self.go.items() if kk == k and on(var)]
            if not first:
                tours.append(())
                continue
            nodes, current = [BASE_NODE], first[0]
            for _ in range(self.rows):
                r, o = current
                nodes.extend((self.entry[r][o], self.exit[r][o]))
                if on(self.home[k, r, o]):
                    break
                current = following.get((k, r, o))
                if current is None:
                    return None
            else:
                return None
            tours.append((*nodes, BASE_NODE))
        visited = sorted(node for tour in tours for node in tour[1:-1])
        return tuple(tours) if visited == list(range(1, self.instance.node_count)) else None


def _result(instance: RoutingInstance, tours, status: str, bound: float | None) -> RoutingResult:
    mission = instance.mission_time(tours)
    if bound is None or not isfinite(bound):
        return RoutingResult(tours, mission, None, status)
    result = RoutingResult(tours, mission, min(bound, mission), status)
    if status == TIME_LIMIT and result.gap <= _TOLERANCE:
        return RoutingResult(tours, mission, result.lower_bound_s, OPTIMAL)
    return result


def solve_strong_model(instance: RoutingInstance, solver_name: str, time_limit_s: float, mip_gap: float,
                       is_canceled: Callable[[], bool], objective: str = "minmax", rho: float = DEFAULT_RHO,
                       initial_tours: tuple[tuple[int, ...], ...] | None = None,
                       on_progress: ProgressHook | None = None) -> RoutingResult:
    """Solve ``instance`` with the strong model; same contract as :func:`.paper_model.solve_paper_model`.

    The heuristic plan (or ``initial_tours`` when faster) starts the solve; its value and the
    bound of :mod:`.bounds` reach ``on_progress`` first. When the MILP finds nothing better
    within the limit, the heuristic plan is returned with status "time limit" and its gap;
    "infeasible" only when the solver proves it and no plan is known.
    """
    if objective not in OBJECTIVES:
        raise ValueError(f"objective must be one of {OBJECTIVES}, got {objective!r}")
    started = time.monotonic()
    solver = make_solver(solver_name, time_limit_s, mip_gap, is_canceled, on_progress)  # checks the inputs
    bounds = count_bounds(instance)
    allowed = [bounds[instance.uav_count - 1]] if instance.uav_count is not None else bounds
    lower = min(allowed)
    if not isfinite(lower):
        return RoutingResult((), None, None, INFEASIBLE)
    candidates = [initial_tours] if initial_tours is not None and _feasible(instance, initial_tours) else []
    if objective == "minmax":
        quick = _quick_partition(instance, solver_name, min(QUICK_SHARE * time_limit_s, QUICK_MAX_S), mip_gap,
                                 lower, is_canceled, on_progress)
        if quick is not None and quick.status == OPTIMAL:
            return _with_bound(instance, quick, lower)
        if quick is not None and quick.tours:
            candidates.append(quick.tours)
            lower = max(lower, quick.lower_bound_s or 0.0)
    budget = min(HEURISTIC_MAX_S, HEURISTIC_SHARE * time_limit_s)
    candidates.append(heuristic_tours(instance, budget, is_canceled, target_s=lower,
                                      on_plan=_news(instance, candidates, lower, on_progress)))
    start = min((tours for tours in candidates if tours is not None and any(tours)),
                key=instance.mission_time, default=None)
    if start is not None:
        start = canonical_tours(instance, start)
        if on_progress is not None:
            on_progress(instance.mission_time(start), lower)
        if objective == "minmax" and instance.mission_time(start) <= lower * (1 + max(mip_gap, _TOLERANCE)):
            return _result(instance, start, OPTIMAL, lower)
    milp = leg_count(instance) <= MAX_LEGS
    if objective == "minmax":
        listing = min(PARTITION_SHARE * time_limit_s, PARTITION_MAX_S)
        exact = solve_by_partition(instance, start, solver_name, time.monotonic() + listing,
                                   time_limit_s - (time.monotonic() - started), mip_gap, is_canceled, on_progress)
        if exact is not None:
            return _with_bound(instance, exact, lower)
        if start is not None:
            if milp:
                hear = None if on_progress is None else (lambda best: on_progress(best, lower))
                remaining = time_limit_s - (time.monotonic() - started)
                start = canonical_tours(instance, improve_regions(
                    instance, start, solver_name, time.monotonic() + REGION_SHARE * remaining, is_canceled, hear))
            remaining = time_limit_s - (time.monotonic() - started)
            start = _searched_on(instance, start, (SEARCH_SHARE if milp else 1.0) * remaining - 0.05,
                                 is_canceled, lower, on_progress, persist=not milp)
    remaining = time_limit_s - (time.monotonic() - started)
    if not milp or remaining <= 0.05:
        if start is None:
            return RoutingResult((), None, None, NO_SOLUTION)
        return _result(instance, start, TIME_LIMIT, lower)
    solver.timeLimit = remaining
    ceiling = instance.mission_time(start) if start is not None and objective == "minmax" else None
    model = _StrongModel(instance, objective, rho, bounds, ceiling)
    if start is not None:
        model.set_start(start)
    outcome = solve(model.problem, solver)
    tours = model.tours() if outcome.status not in (INFEASIBLE, NO_SOLUTION) else None
    if tours is None:
        if start is not None:
            return _result(instance, start, TIME_LIMIT, lower)
        return RoutingResult((), None, None, outcome.status if outcome.status == INFEASIBLE else NO_SOLUTION)
    solved = bound_on_mission_time(outcome.bound, objective, rho, instance)
    bound = lower if solved is None else max(lower, solved)
    if start is not None and objective == "minmax" and instance.mission_time(start) < instance.mission_time(tours):
        tours = start
    return _result(instance, tours, outcome.status, bound)


def _quick_partition(instance: RoutingInstance, solver_name: str, seconds: float, mip_gap: float, lower: float,
                     is_canceled: Callable[[], bool], on_progress: ProgressHook | None) -> RoutingResult | None:
    """The set partitioning of :mod:`.tour_partition` against the heuristic's first plan (its
    construction and one descent, a few milliseconds), all within ``seconds``: small instances
    are proven here before the heuristic's longer search would even end."""
    first = heuristic_tours(instance, 0.0, is_canceled)
    if first is None:
        return None
    first = canonical_tours(instance, first)
    if on_progress is not None:
        on_progress(instance.mission_time(first), lower)
    return solve_by_partition(instance, first, solver_name,
                              time.monotonic() + seconds, seconds, mip_gap, is_canceled, on_progress)


def _searched_on(instance: RoutingInstance, start: tuple[tuple[int, ...], ...], seconds: float,
                 is_canceled: Callable[[], bool], lower: float, on_progress: ProgressHook | None,
                 persist: bool) -> tuple[tuple[int, ...], ...]:
    """``start``, or the plan the heuristic's local search reaches from it within ``seconds``
    (all of them with ``persist``, else until it stops gaining) when that is quicker."""
    if seconds <= 0:
        return start
    searched = heuristic_tours(instance, seconds, is_canceled, target_s=lower,
                               on_plan=_news(instance, [start], lower, on_progress), initial_tours=start,
                               persist=persist)
    return canonical_tours(instance, searched) if instance.mission_time(searched) < instance.mission_time(start) \
        else start


def _news(instance: RoutingInstance, known: list, lower: float,
          on_progress: ProgressHook | None) -> Callable[[float], None] | None:
    """Pass the heuristic's plans on to ``on_progress`` as it finds them, those better than
    the ``known`` plans only."""
    if on_progress is None:
        return None
    best = min((instance.mission_time(tours) for tours in known if tours), default=float("inf"))

    def hear(mission: float) -> None:
        if mission < best:
            on_progress(mission, lower)

    return hear


def _with_bound(instance: RoutingInstance, result: RoutingResult, lower: float) -> RoutingResult:
    """``result`` with the bound of :mod:`.bounds` when that one is higher."""
    if not result.tours or (result.lower_bound_s is not None and result.lower_bound_s >= lower):
        return result
    return _result(instance, result.tours, result.status, lower)


def _feasible(instance: RoutingInstance, tours: tuple[tuple[int, ...], ...]) -> bool:
    """``tours`` fly every row once, end to end, launch in order and fit the batteries."""
    launched = [bool(tour) for tour in tours]
    if len(tours) != instance.slot_count or launched != sorted(launched, reverse=True):
        return False
    passes = [pair for tour in tours for pair in zip(tour[1:-1:2], tour[2:-1:2])]
    if sorted(node for pair in passes for node in pair) != list(range(1, instance.node_count)):
        return False
    if any((a + 1) // 2 != (b + 1) // 2 for a, b in passes):
        return False
    if instance.avoid_diagonals and any(
            a % 2 != b % 2 for tour in tours for a, b in zip(tour[2:-2:2], tour[3:-1:2])):
        return False
    return all(path_time(np.asarray(instance.times[k]), tour) <= instance.batteries[k] * (1 + _TOLERANCE)
               for k, tour in enumerate(tours) if tour)
