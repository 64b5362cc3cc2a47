"""The routing MILP of §3.2 (eqs. 5–16), written as the paper writes it, in PuLP.

Nodes use the 0-based numbering of :mod:`.graph` (0 = base, row r: start 2r − 1, end 2r);
UAV slots are 0-based too, slot k − 1 being the paper's UAV k. Variables:

- ``X[k, i, j]`` binary, i ≠ j: UAV k flies from node i to node j;
- ``V`` continuous: the longest UAV time (the min-max objective of eq. 5);
- ``d[k]`` continuous: the setup delay of UAV k when launched (eq. 7);
- ``u[i]`` integer, i ≥ 1: the MTZ order of eq. 11, bounded to 1 … N − 1 (every tour has at
  most N − 1 non-base nodes, so the bounds cut no tour and help the solver);
- ``m`` integer: the number of UAVs launched (eqs. 15–16).

Two constraints beyond eqs. 5–16: each UAV leaves the base at most once, and UAV k launches
only if UAV k − 1 does. Together they make "UAV k is the k-th launched" true, which eq. 7's
``ceil(k/O)`` assumes. For identical UAVs they change no optimum; for a mixed fleet they make
the order of the fleet table the launch order.

With ``valid_inequalities`` (the default of :func:`solve_paper_model`), inequalities that cut
off no set of tours give the LP relaxation a useful bound on V (without them a fractionally
launched UAV pays a fraction of its setup delay, and even the 8-row example of §3.2 is not
proven optimal in minutes): UAV 1 launches (some UAV must, and the launch order makes it
UAV 1); V ≥ B(m) for the number m of UAVs launched, written linearly with the launch
indicators y_k = Σ_j X_1j^k as V ≥ Σ_m B(m)·(y_m − y_{m+1}) (see
:func:`_launch_count_bounds`); and a UAV that is not launched neither flies (flight ≤ L_k·y_k)
nor enters any node (Σ_i X_ij^k ≤ y_k). Without them the model is eqs. 5–16 as the paper
writes them plus the two launch constraints above: the "paper" formulation of the planner
and of the benchmark (issue 6 compares against the paper's own model).
"""
from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np
import pulp

from ..errors import SolveCancelled
from ..iterate import pairwise
from .backends import ProgressHook, SolveOutcome, make_solver, new_variable, solve
from .budget import BINARY_ON
from .graph import BASE_NODE, end_node, least_total_flight, row_count, start_node
from .instance import (
    DEFAULT_RHO,
    INFEASIBLE,
    NO_SOLUTION,
    OBJECTIVES,
    TIME_LIMIT,
    RoutingInstance,
    RoutingResult,
)

_HANDOVER_SHARE = 1.5
"""Handing the built model to the solver (CBC: writing the MPS file; HiGHS: PuLP's copy into highspy) takes
about as long as building it (116 rows, 10 UAVs: 11 s to build, 13 s to write): a solve starts only if
this many times the build time, plus :data:`_LEAST_SOLVE_S`, is left of the time limit."""
_LEAST_SOLVE_S = 0.5


class _OutOfTime(Exception):
    """Building the model reached the deadline of the solve."""


def _watch(deadline: float | None, is_canceled: Callable[[], bool] | None) -> Callable[[], None]:
    """A check for the model's builder: raise SolveCancelled on cancel, _OutOfTime past ``deadline``."""
    def check() -> None:
        if is_canceled is not None and is_canceled():
            raise SolveCancelled()
        if deadline is not None and time.monotonic() > deadline:
            raise _OutOfTime()
    return check


class _Model:
    """The PuLP problem of eqs. 5–16 for one instance, and its variables.

    The constructor adds the equations in the order of the LP file; with ``valid_inequalities``
    also those of the module docstring. ``check()`` (:func:`_watch`), called often while building
    (M·N² binaries take seconds from about 50 rows on), may stop the build by raising.
    """

    def __init__(self, instance: RoutingInstance, objective: str, rho: float, valid_inequalities: bool,
                 check: Callable[[], None] = lambda: None):
        self.instance, self.slots, self.nodes = instance, instance.slot_count, instance.node_count
        self.problem = pulp.LpProblem("coverage_routing", pulp.LpMinimize)
        self.check = check
        self._add_variables()
        self._build_flights()
        self._add_objective(objective, rho)
        for k in range(self.slots):
            self._add_times(k)
            self._add_battery(k)
            self._add_launch_order(k)
        self._add_entries()
        self._add_flow()
        self._add_subtour_elimination()
        check()
        for row in range(1, row_count(self.nodes) + 1):
            if instance.enforce_row_traversal:
                self._add_row_traversal(row)
            if instance.avoid_diagonals:
                self._add_diagonal_ban(row)
        self.count_bounds = _launch_count_bounds(instance) if valid_inequalities else [0.0] * self.slots
        if valid_inequalities:
            self._add_valid_inequalities()
        self._add_launch_count()

    def _add_variables(self) -> None:
        """X of every arc i ≠ j and UAV, V (eq. 5), d (eq. 7), u (eq. 11, 1 … N − 1) and m (eqs. 15–16)."""
        problem, slots, nodes = self.problem, self.slots, self.nodes
        self.arcs = [(i, j) for i in range(nodes) for j in range(nodes) if i != j]
        self.x = {}
        for k in range(slots):
            self.check()
            self.x.update({(k, i, j): new_variable(problem, f"X_{k}_{i}_{j}", 0, 1, pulp.LpBinary)
                           for i, j in self.arcs})
        self.longest = new_variable(problem, "V", 0, None, pulp.LpContinuous)
        self.delay = [new_variable(problem, f"d_{k}", 0, None, pulp.LpContinuous) for k in range(slots)]
        self.order = {i: new_variable(problem, f"u_{i}", 1, nodes - 1, pulp.LpInteger)
                      for i in range(1, nodes)}
        self.launched = new_variable(problem, "m", 0, slots, pulp.LpInteger)

    def _build_flights(self) -> None:
        """``flight[k]`` = Σ C_ij·X_ij^k, ``leaves_base[k]`` = Σ_j X_0j^k (UAV k launches) and
        ``land[k]`` = flight[k] + d_k, its T_k of eq. 6."""
        times, x, nodes = np.asarray(self.instance.times, dtype=float), self.x, self.nodes
        self.flight = []
        for k in range(self.slots):
            self.check()
            self.flight.append(pulp.lpSum(times[k, i, j] * x[k, i, j]
                                          for i, j in self.arcs if times[k, i, j] != 0))
        self.leaves_base = [pulp.lpSum(x[k, BASE_NODE, j] for j in range(1, nodes))
                            for k in range(self.slots)]
        self.land = [self.flight[k] + self.delay[k] for k in range(self.slots)]

    def _add_objective(self, objective: str, rho: float) -> None:
        """Eq. 5, min V; or the weighted variants of §3.2, V + ρ·m and V + ρ·mean(T_k) (over all M slots)."""
        if objective == "minmax":
            self.problem += self.longest
        elif objective == "minmax+count":
            self.problem += self.longest + rho * self.launched
        else:
            self.problem += self.longest + (rho / self.slots) * pulp.lpSum(self.land)

    def _add_times(self, k: int) -> None:
        """Eqs. 6–7 for UAV k: T_k = d_k + flight ≤ V, d_k its setup delay if it leaves the base, else 0."""
        self.problem += self.land[k] <= self.longest, f"eq6_time_{k}"
        self.problem += self.delay[k] == float(self.instance.setup_delays[k]) * self.leaves_base[k], \
            f"eq7_setup_{k}"

    def _add_battery(self, k: int) -> None:
        """Eq. 8 for UAV k: flight ≤ L_k."""
        self.problem += self.flight[k] <= float(self.instance.batteries[k]), f"eq8_battery_{k}"

    def _add_launch_order(self, k: int) -> None:
        """The two launch constraints beyond eqs. 5–16 (module docstring): UAV k leaves the base at
        most once, and only if UAV k − 1 does."""
        leaves_base = self.leaves_base
        self.problem += leaves_base[k] <= 1, f"one_launch_{k}"
        if k > 0:
            self.problem += leaves_base[k] <= leaves_base[k - 1], f"launch_order_{k}"

    def _add_entries(self) -> None:
        """Eq. 9: one UAV enters every node but the base, once."""
        x, slots, nodes = self.x, self.slots, self.nodes
        for j in range(1, nodes):
            self.check()
            entering = pulp.lpSum(x[k, i, j] for k in range(slots) for i in range(nodes) if i != j)
            self.problem += entering == 1, f"eq9_enter_{j}"

    def _add_flow(self) -> None:
        """Eq. 10: a UAV leaves every node it enters."""
        x, nodes = self.x, self.nodes
        for k in range(self.slots):
            self.check()
            for p in range(nodes):
                entering = pulp.lpSum(x[k, i, p] for i in range(nodes) if i != p)
                leaving = pulp.lpSum(x[k, p, j] for j in range(nodes) if j != p)
                self.problem += entering - leaving == 0, f"eq10_flow_{k}_{p}"

    def _add_subtour_elimination(self) -> None:
        """Eq. 11 (MTZ): u_i − u_j + N·Σ_k X_ij^k ≤ N − 1 for all nodes i ≠ j but the base."""
        nodes, order = self.nodes, self.order
        for i in range(1, nodes):
            self.check()
            for j in range(1, nodes):
                if i != j:
                    self.problem += (order[i] - order[j] + nodes * self._flown(i, j) <= nodes - 1), \
                        f"eq11_mtz_{i}_{j}"

    def _flown(self, a: int, b: int) -> pulp.LpAffineExpression:
        """Σ_k X_ab^k: some UAV flies from node a to node b."""
        return pulp.lpSum(self.x[k, a, b] for k in range(self.slots))

    def _add_row_traversal(self, row: int) -> None:
        """Eq. 12 for ``row``: it is flown end to end, in one direction."""
        s, e = start_node(row), end_node(row)
        self.problem += self._flown(s, e) + self._flown(e, s) == 1, f"eq12_row_{s}"

    def _add_diagonal_ban(self, row: int) -> None:
        """Eqs. 13–14 for ``row``: flown start → end, the UAV leaves the end for another end or the
        base (13); flown end → start, it leaves the start for another start or the base (14)."""
        x, slots, rows = self.x, self.slots, range(1, row_count(self.nodes) + 1)
        s, e = start_node(row), end_node(row)
        starts, ends = [start_node(r) for r in rows], [end_node(r) for r in rows]
        self.problem += self._flown(s, e) == pulp.lpSum(
            x[k, e, j] for k in range(slots) for j in [BASE_NODE, *ends] if j != e), f"eq13_{s}"
        self.problem += self._flown(e, s) == pulp.lpSum(
            x[k, s, j] for k in range(slots) for j in [BASE_NODE, *starts] if j != s), f"eq14_{s}"

    def _add_valid_inequalities(self) -> None:
        """Inequalities that cut off no set of tours (module docstring): UAV 1 launches;
        V ≥ Σ_m B(m)·(y_m − y_{m+1}); a UAV not launched neither flies nor enters any node."""
        x, slots, nodes, leaves_base = self.x, self.slots, self.nodes, self.leaves_base
        bounds = self.count_bounds
        self.problem += leaves_base[0] == 1, "first_uav_launches"
        self.problem += self.longest >= pulp.lpSum(
            bounds[k] * (leaves_base[k] - (leaves_base[k + 1] if k + 1 < slots else 0))
            for k in range(slots)), "bound_by_count"
        for k in range(slots):
            self.problem += self.flight[k] <= float(self.instance.batteries[k]) * leaves_base[k], \
                f"flies_if_launched_{k}"
            for j in range(1, nodes):
                self.problem += pulp.lpSum(x[k, i, j] for i in range(nodes) if i != j) <= leaves_base[k], \
                    f"visits_if_launched_{k}_{j}"

    def _add_launch_count(self) -> None:
        """Eqs. 15–16: m = Σ_k (UAV k launches) ≤ M, and m fixed when ``uav_count`` is given."""
        self.problem += self.launched == pulp.lpSum(self.leaves_base), "eq15_count"
        self.problem += self.launched <= self.slots, "eq16_count_max"
        if self.instance.uav_count is not None:
            self.problem += self.launched == self.instance.uav_count, "forced_count"

    def set_start(self, tours: tuple[tuple[int, ...], ...]) -> None:
        """Give every variable the value of these tours (a MIP start; the solver checks it)."""
        instance = self.instance
        for variable in self.x.values():
            variable.setInitialValue(0)
        for variable in self.order.values():
            variable.setInitialValue(1)
        for k, tour in enumerate(tours):
            self.delay[k].setInitialValue(float(instance.setup_delays[k]) if tour else 0.0)
            for position, (a, b) in enumerate(pairwise(tour), start=1):
                self.x[k, a, b].setInitialValue(1)
                if b != BASE_NODE:
                    self.order[b].setInitialValue(position)
        used = sum(1 for tour in tours if tour)
        self.launched.setInitialValue(used)
        mission = instance.mission_time(tours)
        self.longest.setInitialValue(max(mission, self.count_bounds[used - 1]))

    def tours(self) -> tuple[tuple[int, ...], ...] | None:
        """Follow X from the base for every slot; None if the values do not form tours."""
        instance = self.instance
        nodes = instance.node_count
        successor: list[dict[int, int]] = [{} for _ in range(instance.slot_count)]
        for (k, i, j), variable in self.x.items():
            if (variable.varValue or 0.0) > BINARY_ON:
                if i in successor[k]:
                    return None
                successor[k][i] = j
        tours: list[tuple[int, ...]] = []
        for nexts in successor:
            if BASE_NODE not in nexts:
                tours.append(())
                continue
            tour = [BASE_NODE]
            while len(tour) <= nodes:
                tour.append(nexts.get(tour[-1], -1))
                if tour[-1] in (BASE_NODE, -1):
                    break
            if tour[-1] != BASE_NODE:
                return None
            tours.append(tuple(tour))
        visited = sorted(node for tour in tours for node in tour[1:-1])
        return tuple(tours) if visited == list(range(1, nodes)) else None


def contiguous_tours(instance: RoutingInstance) -> tuple[tuple[int, ...], ...] | None:
    """A simple feasible solution: UAVs 1 … m fly consecutive blocks of rows (list order) back
    and forth, each row in the other direction from the one before, so every leg between
    rows joins ends on the same side (eqs. 13–14 hold). Blocks and m minimise the longest T_k
    by dynamic programming over (UAV, rows covered); None when no such split fits the batteries.
    """
    times = np.asarray(instance.times, dtype=float)
    rows, slots = row_count(instance.node_count), instance.slot_count
    best = np.full((slots + 1, rows + 1), np.inf)
    best[0, 0] = 0.0
    choice: dict[tuple[int, int], tuple[int, bool]] = {}
    for k in range(1, slots + 1):
        own = times[k - 1]
        delay, battery = float(instance.setup_delays[k - 1]), float(instance.batteries[k - 1])
        for first in range(1, rows + 1):
            if not np.isfinite(best[k - 1, first - 1]):
                continue
            for reverse_first in (False, True):
                flight, exit_node = 0.0, BASE_NODE
                for last in range(first, rows + 1):
                    a, b = _row_pass(last, reverse_first != ((last - first) % 2 == 1))
                    flight += own[exit_node, a] + own[a, b]
                    exit_node = b
                    total = flight + own[b, BASE_NODE]
                    land = max(best[k - 1, first - 1], delay + total)
                    if total <= battery and land < best[k, last]:
                        best[k, last] = land
                        choice[k, last] = (first, reverse_first)
    counts = [instance.uav_count] if instance.uav_count is not None else range(1, slots + 1)
    used = min(counts, key=lambda m: best[m, rows])
    if not np.isfinite(best[used, rows]):
        return None
    tours: list[tuple[int, ...]] = [()] * slots
    last = rows
    for k in range(used, 0, -1):
        first, reverse_first = choice[k, last]
        nodes = [BASE_NODE]
        for position in range(first, last + 1):
            nodes.extend(_row_pass(position, reverse_first != ((position - first) % 2 == 1)))
        tours[k - 1] = (*nodes, BASE_NODE)
        last = first - 1
    return tuple(tours)


def _row_pass(position: int, reverse: bool) -> tuple[int, int]:
    """The two nodes of the row at ``position`` in flight order."""
    s, e = start_node(position), end_node(position)
    return (e, s) if reverse else (s, e)


def _launch_count_bounds(instance: RoutingInstance) -> list[float]:
    """B(m) for m = 1 … M: a lower bound on V when exactly UAVs 1 … m are launched.

    V ≥ T_m ≥ d_m + the shortest flight that covers one row, and V ≥ the mean of T_1 … T_m,
    which is at least (the total flight lower bound of :func:`.graph.least_total_flight`
    + d_1 + … + d_m) / m.
    """
    times = np.asarray(instance.times, dtype=float)
    delays = np.asarray(instance.setup_delays, dtype=float)
    rows = range(1, row_count(instance.node_count) + 1)
    bounds = []
    for m in range(1, instance.slot_count + 1):
        own = times[m - 1]
        shortest_row = min(min(own[start_node(r), end_node(r)], own[end_node(r), start_node(r)])
                           for r in rows)
        alone = delays[m - 1] + shortest_row + own[BASE_NODE, 1:].min() + own[1:, BASE_NODE].min()
        mean = (least_total_flight(times, m) + delays[:m].sum()) / m
        bounds.append(float(max(alone, mean)))
    return bounds


def bound_on_mission_time(bound: float | None, objective: str, rho: float,
                           instance: RoutingInstance) -> float | None:
    """Turn a bound on the objective into one on V: ``V + ρ·m`` with m ≤ M (or the forced m),
    ``V + ρ·mean(T_k)`` with mean(T_k) ≤ V."""
    if bound is None:
        return None
    if objective == "minmax+count":
        bound -= rho * (instance.uav_count or instance.slot_count)
    elif objective == "minmax+mean":
        bound /= 1.0 + rho
    return max(bound, 0.0)


def solve_model(model, start: tuple[tuple[int, ...], ...] | None,
                solver) -> tuple[tuple[tuple[int, ...], ...] | None, SolveOutcome]:
    """Run ``solver`` (of :func:`.backends.make_solver`) on ``model`` (a :class:`_Model` or a
    :class:`.strong_model._StrongModel`: its ``problem``, ``set_start`` and ``tours``), from the MIP
    start ``start`` when given: the tours it found (None when it found none) and its outcome."""
    if start is not None:
        model.set_start(start)
    outcome = solve(model.problem, solver)
    tours = model.tours() if outcome.status not in (INFEASIBLE, NO_SOLUTION) else None
    return tours, outcome


def solve_paper_model(instance: RoutingInstance, solver_name: str, time_limit_s: float, mip_gap: float,
                      is_canceled: Callable[[], bool], objective: str = "minmax",
                      rho: float = DEFAULT_RHO,
                      initial_tours: tuple[tuple[int, ...], ...] | None = None,
                      valid_inequalities: bool = True,
                      on_progress: ProgressHook | None = None) -> RoutingResult:
    """Solve eqs. 5–16 for ``instance`` and return one tour per UAV slot.

    ``valid_inequalities=False`` leaves out the strengthening of the module docstring (the
    paper's own model); ``on_progress(best, bound)`` hears the solver's progress (HiGHS).

    ``objective``: "minmax" (eq. 5), "minmax+count" (V + ρ·m) or "minmax+mean"
    (V + ρ·mean(T_k), the mean over all M slots so it stays linear), the first strategy of
    §3.2. A solve stopped by the time limit returns its best tours with status "time limit";
    "infeasible" and "no solution" return no tours. Raises SolveCancelled on cancel.

    The solver starts from ``initial_tours`` (one per slot, instance numbering) when given,
    else from :func:`contiguous_tours`, so a short time limit still returns a plan whenever
    that simple one fits the batteries.

    ``time_limit_s`` bounds the whole call, building the model included: the solver gets what
    building left, and when building runs out of time (or leaves too little for handing the model
    over, see :data:`_HANDOVER_SHARE`) no solver runs and the start tours come back, status "time
    limit" ("no solution" without them). So does a solver stopped at the deadline with nothing.
    """
    if objective not in OBJECTIVES:
        raise ValueError(f"objective must be one of {OBJECTIVES}, got {objective!r}")
    deadline = time.monotonic() + time_limit_s
    solver = make_solver(solver_name, time_limit_s, mip_gap, is_canceled, on_progress, deadline=deadline)
    start = initial_tours if initial_tours is not None else contiguous_tours(instance)
    building = time.monotonic()
    try:
        model = _Model(instance, objective, rho, valid_inequalities, _watch(deadline, is_canceled))
    except _OutOfTime:
        return _start_only(instance, start)
    now = time.monotonic()
    if now + _HANDOVER_SHARE * (now - building) + _LEAST_SOLVE_S > deadline:
        return _start_only(instance, start)
    tours, outcome = solve_model(model, start, solver)
    if tours is None:
        if outcome.status == NO_SOLUTION and time.monotonic() >= deadline:
            return _start_only(instance, start)
        status = outcome.status if outcome.status == INFEASIBLE else NO_SOLUTION
        return RoutingResult((), None, None, status)
    mission = instance.mission_time(tours)
    bound = bound_on_mission_time(outcome.bound, objective, rho, instance)
    if bound is None:
        return RoutingResult(tours, mission, None, outcome.status)
    return RoutingResult(tours, mission, min(bound, mission), outcome.status)


def _start_only(instance: RoutingInstance, start: tuple[tuple[int, ...], ...] | None) -> RoutingResult:
    """The result of a solve that ran out of time with nothing better than its start tours: those,
    status "time limit", when they are a plan (every node once, within the batteries), else none."""
    if start is None or not _is_plan(instance, start):
        return RoutingResult((), None, None, NO_SOLUTION)
    return RoutingResult(start, instance.mission_time(start), None, TIME_LIMIT)


def _is_plan(instance: RoutingInstance, tours: tuple[tuple[int, ...], ...]) -> bool:
    """``tours`` visit every node but the base once, from and back to the base, within the
    batteries, with the forced number of UAVs when there is one."""
    times = np.asarray(instance.times, dtype=float)
    if len(tours) != instance.slot_count:
        return False
    for k, tour in enumerate(tours):
        if tour and (tour[0] != BASE_NODE or tour[-1] != BASE_NODE
                     or sum(times[k, a, b] for a, b in pairwise(tour)) > float(instance.batteries[k])):
            return False
    launched = sum(1 for tour in tours if tour)
    if instance.uav_count is not None and launched != instance.uav_count:
        return False
    visited = sorted(node for tour in tours for node in tour[1:-1])
    return visited == list(range(1, instance.node_count))
