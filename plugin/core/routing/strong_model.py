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
- ``flies[k, r]`` (continuous, 0–1): the legs into row r on UAV k, summed once; every constraint on
  "UAV k flies row r" reads it. Written out in each of them (as it was), that sum of 2R legs made the
  nonzeros grow as R³ per UAV: rect-40 of the bench had 1.18 M, 248 k with the column. HiGHS 1.16
  computes an analytic centre at the root node with an IPM that neither its time limit nor its
  callbacks stop; on the dense model it took 33 s (presolve 7.4 s), and a MILP started with 28 s left
  ran 43 s. With the column it takes 4.9 s (presolve 2.3 s).

Constraints: every row flown once (eqs. 9 and 12 together); a UAV leaves every pass it
enters (eq. 10); T_k = d_k·z_k + Σ leg times ≤ V (eqs. 6–7); flight ≤ L_k·z_k (eq. 8); a row
only on a launched UAV; z_{k+1} ≤ z_k and z_1 = 1 (UAV k is the k-th launched, as in
:mod:`.paper_model`). Then, cutting off no optimum:

- no 2-cycle r ⇄ q on one UAV (a UAV flying both rows flies at most one leg between them);
- the bound of :mod:`.bounds`: V ≥ Σ_m B(m)·(z_m − z_{m+1}), and exactly-m launches that
  B(m) proves impossible are forbidden;
- symmetry breaking among identical UAVs (same times, same battery): within a batch of equal
  setup delay the routes are ordered by their first row (UAV k + 1 flies row r only if UAV k
  flies a row before r); across batches a UAV flies no less than any UAV of a later batch
  (putting the longer flights on the earlier launches never raises max_k T_k: d ≤ d' and
  f ≥ f' give max(d + f, d' + f') ≤ max(d + f', d' + f)); :func:`canonical_tours` puts any
  plan in that order without making it slower;
- given a ceiling (the start plan's time), only plans no slower: UAV k flies at most
  ceiling − d_k, hence at most n_k(ceiling) rows (:mod:`.bounds`).

:func:`solve_strong_milp` builds the model, gives it a plan as MIP start (HiGHS ``setSolution``,
CBC ``-mips``; also the solver's first incumbent and so its cutoff) and solves it. When to solve
it, from which plan and for how long is the last stage of :mod:`.pipeline`.
"""
from __future__ import annotations

from math import isfinite

import numpy as np
import pulp

from ..iterate import pairwise
from .backends import SolveOutcome, new_variable, weighted_sum
from .bounds import least_flights
from .budget import BINARY_ON, TOLERANCE
from .graph import BASE_NODE, enters_at_start, pass_nodes, path_time, position_of, row_count
from .instance import RoutingInstance
from .paper_model import solve_model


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
    return min(position_of(node) for node in tour[1:-1]) if tour else 1 << 30


def canonical_tours(instance: RoutingInstance,
                    tours: tuple[tuple[int, ...], ...]) -> tuple[tuple[int, ...], ...]:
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
    """The PuLP problem of the strong formulation (module docstring) for one instance, and its variables.

    The constructor adds the families of constraints in the order of the LP file; ``bounds`` are
    B(1) … B(M) of :mod:`.bounds`, ``ceiling`` (or None) the time of the plan the solve starts from.
    """

    def __init__(self, instance: RoutingInstance, objective: str, rho: float, bounds: list[float],
                 ceiling: float | None):
        self.instance, self.rows, self.bounds = instance, row_count(instance.node_count), bounds
        self.entry, self.exit = (nodes.tolist() for nodes in pass_nodes(self.rows))  # [r][o], r 0-based
        self.problem = pulp.LpProblem("coverage_routing_strong", pulp.LpMinimize)
        self._add_variables()
        self._index_legs()
        self._build_flights()
        self._add_objective(objective, rho)
        for k in range(instance.slot_count):
            self._add_times(k)
            self._add_battery(k)
            self._add_launch(k)
            self._add_flies(k)
            self._add_flow(k)
        self._add_row_coverage()
        self._add_two_cycle_cuts()
        if ceiling is not None:
            self._add_ceiling(ceiling)
        self._add_subtour_elimination()
        self._add_count_bounds()
        if instance.uav_count is not None:
            self._add_forced_count()
        self._add_symmetry_breaking()

    def _add_variables(self) -> None:
        """The binaries go, home and x of every leg (with eqs. 13–14 only the legs to the other
        direction, p ≠ o: the diagonals do not exist), z of every launch, V (eq. 5) and the MTZ
        order u of every row (eq. 11), 1 … R."""
        slots, rows, binary = self.instance.slot_count, self.rows, pulp.LpBinary
        self.after = ((1,), (0,)) if self.instance.avoid_diagonals else ((0, 1), (0, 1))
        self.go = {(k, r, o): new_variable(self.problem, f"go_{k}_{r}_{o}", category=binary)
                   for k in range(slots) for r in range(rows) for o in (0, 1)}
        self.home = {(k, r, o): new_variable(self.problem, f"home_{k}_{r}_{o}", category=binary)
                     for k in range(slots) for r in range(rows) for o in (0, 1)}
        self.x = {(k, r, o, q, p): new_variable(self.problem, f"x_{k}_{r}_{o}_{q}_{p}", category=binary)
                  for k in range(slots) for r in range(rows) for o in (0, 1)
                  for q in range(rows) if q != r for p in self.after[o]}
        self.z = [new_variable(self.problem, f"z_{k}", category=binary) for k in range(slots)]
        self.longest = new_variable(self.problem, "V", 0)
        self.order = [new_variable(self.problem, f"u_{r}", 1, rows) for r in range(rows)]

    def _index_legs(self) -> None:
        """The legs into and out of every pass of a UAV, between every ordered pair of rows (all
        UAVs), between every unordered pair of one UAV, and ``flown[k, r]``: UAV k flies row r."""
        self.into: dict[tuple[int, int, int], list] = {key: [self.go[key]] for key in self.go}
        self.out_of: dict[tuple[int, int, int], list] = {key: [self.home[key]] for key in self.home}
        self.pair: dict[tuple[int, int], list] = {}
        self.both_ways: dict[tuple[int, int, int], list] = {}
        for (k, r, o, q, p), var in self.x.items():
            self.into[k, q, p].append(var)
            self.out_of[k, r, o].append(var)
            self.pair.setdefault((r, q), []).append(var)
            self.both_ways.setdefault((k, min(r, q), max(r, q)), []).append(var)
        self.flown = {(k, r): new_variable(self.problem, f"flies_{k}_{r}", 0, 1)
                      for k in range(self.instance.slot_count) for r in range(self.rows)}

    def _build_flights(self) -> None:
        """``flight[k]``: UAV k's flight, the time of the legs it flies, each with the row it enters;
        ``land[k]`` = d_k·z_k + flight[k], its T_k of eqs. 6–7."""
        times, rows, after = np.asarray(self.instance.times, dtype=float), self.rows, self.after
        entry, exit_ = self.entry, self.exit
        self.flight = []
        for k in range(self.instance.slot_count):
            own = times[k]
            terms = {}
            for r in range(rows):
                for o in (0, 1):
                    a, b = entry[r][o], exit_[r][o]
                    terms[self.go[k, r, o]] = own[BASE_NODE, a] + own[a, b]
                    terms[self.home[k, r, o]] = own[b, BASE_NODE]
                    for q in range(rows):
                        if q != r:
                            for p in after[o]:
                                c = entry[q][p]
                                terms[self.x[k, r, o, q, p]] = own[b, c] + own[c, exit_[q][p]]
            self.flight.append(weighted_sum({var: float(c) for var, c in terms.items() if c != 0}))
        self.land = [self.flight[k] + float(self.instance.setup_delays[k]) * self.z[k]
                     for k in range(self.instance.slot_count)]

    def _add_objective(self, objective: str, rho: float) -> None:
        """Eq. 5, min V; or the weighted variants of §3.2, V + ρ·m and V + ρ·mean(T_k) (over all M slots)."""
        if objective == "minmax":
            self.problem += self.longest
        elif objective == "minmax+count":
            self.problem += self.longest + rho * pulp.lpSum(self.z)
        else:
            self.problem += self.longest + (rho / self.instance.slot_count) * pulp.lpSum(self.land)

    def _add_times(self, k: int) -> None:
        """Eqs. 6–7 for UAV k: T_k = d_k·z_k + flight ≤ V (its setup delay counts if it launches)."""
        self.problem += self.land[k] <= self.longest, f"time_{k}"

    def _add_battery(self, k: int) -> None:
        """Eq. 8 for UAV k: flight ≤ L_k·z_k (none at all unless it launches)."""
        self.problem += self.flight[k] <= float(self.instance.batteries[k]) * self.z[k], f"battery_{k}"

    def _add_launch(self, k: int) -> None:
        """Eq. 15 for UAV k: it leaves the base once if launched (Σ go = z_k, so m = Σ z), and only
        if UAV k − 1 launches (z_k ≤ z_{k−1}: UAV k is the k-th launched, as eq. 7 assumes)."""
        go, z = self.go, self.z
        leaves = pulp.lpSum(go[k, r, o] for r in range(self.rows) for o in (0, 1))
        self.problem += leaves == z[k], f"launch_{k}"
        if k > 0:
            self.problem += z[k] <= z[k - 1], f"launch_order_{k}"

    def _add_flies(self, k: int) -> None:
        """``flown[k, r]`` = the legs into row r on UAV k: one column for the sum that the row, launch,
        2-cycle, ceiling and symmetry rows share (each of them would otherwise hold all 2R legs)."""
        for r in range(self.rows):
            self.problem += (self.flown[k, r] == pulp.lpSum(self.into[k, r, 0] + self.into[k, r, 1]),
                             f"flies_{k}_{r}")

    def _add_flow(self, k: int) -> None:
        """Eq. 10 for UAV k: it leaves every pass it enters; and it flies a row only if launched."""
        for r in range(self.rows):
            for o in (0, 1):
                self.problem += (pulp.lpSum(self.into[k, r, o]) == pulp.lpSum(self.out_of[k, r, o]),
                                 f"flow_{k}_{r}_{o}")
            self.problem += self.flown[k, r] <= self.z[k], f"on_launched_{k}_{r}"

    def _add_row_coverage(self) -> None:
        """Eqs. 9 and 12 together: one UAV enters every row, once, in one of its two directions."""
        slots = range(self.instance.slot_count)
        for r in range(self.rows):
            self.problem += pulp.lpSum(self.flown[k, r] for k in slots) == 1, f"row_{r}"

    def _add_two_cycle_cuts(self) -> None:
        """Valid inequalities: no 2-cycle r ⇄ q on one UAV, x(S) ≤ y(S) − y_q with S = {r, q}."""
        for (k, r, q), legs in self.both_ways.items():
            self.problem += pulp.lpSum(legs) <= self.flown[k, r], f"two_cycle_{k}_{r}_{q}"
            self.problem += pulp.lpSum(legs) <= self.flown[k, q], f"two_cycle_{k}_{q}_{r}"

    def _add_ceiling(self, ceiling: float) -> None:
        """Keep only plans with V ≤ ``ceiling`` (the start plan's time, so the start stays):
        UAV k then flies at most ceiling − d_k, hence at most n_k(ceiling) rows (:mod:`.bounds`)."""
        instance, rows, z = self.instance, self.rows, self.z
        for k in range(instance.slot_count):
            spare = ceiling - float(instance.setup_delays[k])
            fits = np.nonzero(least_flights(instance, k) <= spare * (1 + TOLERANCE))[0]
            most = int(fits[-1]) + 1 if len(fits) else 0          # φ_k need not grow with n
            if spare < float(instance.batteries[k]):
                self.problem += self.flight[k] <= max(spare, 0.0) * z[k], f"ceiling_{k}"
            if most < rows:
                flies = pulp.lpSum(self.flown[k, r] for r in range(rows))
                self.problem += flies <= most * z[k], f"ceiling_rows_{k}"

    def _add_subtour_elimination(self) -> None:
        """Eq. 11 (MTZ) over rows, lifted (Desrochers–Laporte) by the legs q → r back."""
        rows, order = self.rows, self.order
        for (r, q), legs in self.pair.items():
            back = self.pair.get((q, r), [])
            self.problem += (order[r] - order[q] + rows * pulp.lpSum(legs) + (rows - 2) * pulp.lpSum(back)
                             <= rows - 1), f"mtz_{r}_{q}"

    def _add_count_bounds(self) -> None:
        """Valid inequalities of :mod:`.bounds` on m (eqs. 15–16): UAV 1 launches, no count m that
        B(m) = ∞ proves impossible, and V ≥ Σ_m B(m)·(z_m − z_{m+1})."""
        z, slots = self.z, self.instance.slot_count
        self.problem += z[0] == 1, "first_uav_launches"
        exactly = [z[m - 1] - (z[m] if m < slots else 0) for m in range(1, slots + 1)]
        for m, bound in enumerate(self.bounds, start=1):
            if not isfinite(bound):
                self.problem += exactly[m - 1] == 0, f"impossible_count_{m}"
        by_count = pulp.lpSum(b * e for b, e in zip(self.bounds, exactly) if isfinite(b))
        self.problem += self.longest >= by_count, "bound_by_count"

    def _add_forced_count(self) -> None:
        """Eq. 15 with m fixed: exactly ``uav_count`` UAVs launch."""
        self.problem += pulp.lpSum(self.z) == self.instance.uav_count, "forced_count"

    def _add_symmetry_breaking(self) -> None:
        """Among identical UAVs (module docstring): within a batch the routes in the order of their
        first rows; across batches longer flights on the earlier launches."""
        flown, rows = self.flown, self.rows
        for run in identical_runs(self.instance):
            batches = _batches(self.instance, run)
            for batch in batches:
                for k, nxt in pairwise(batch):
                    for r in range(rows):
                        before = pulp.lpSum(flown[k, q] for q in range(r))
                        self.problem += flown[nxt, r] <= before, f"sym_{nxt}_{r}"
            for earlier, later in pairwise(batches):
                for k in earlier:
                    for j in later:
                        self.problem += self.flight[k] >= self.flight[j], f"longer_first_{k}_{j}"

    def set_start(self, tours: tuple[tuple[int, ...], ...]) -> None:
        """Give every variable the value of these tours (a MIP start; the solver checks it)."""
        for group in (self.go, self.home, self.x, self.flown):
            for var in group.values():
                var.setInitialValue(0)
        for k, tour in enumerate(tours):
            self.z[k].setInitialValue(1 if tour else 0)
            passes = [self._pass(tour[i]) for i in range(1, len(tour) - 1, 2)]
            for position, (r, _) in enumerate(passes, start=1):
                self.order[r].setInitialValue(position)
                self.flown[k, r].setInitialValue(1)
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
        return position_of(node) - 1, 0 if enters_at_start(node) else 1

    def tours(self) -> tuple[tuple[int, ...], ...] | None:
        """Follow the legs of every slot; None if they do not form tours covering every row."""
        def on(var) -> bool:
            return (var.varValue or 0.0) > BINARY_ON

        following: dict[tuple[int, int, int], tuple[int, int]] = {}
        for (k, r, o, q, p), var in self.x.items():
            if on(var):
                following[k, r, o] = (q, p)
        tours: list[tuple[int, ...]] = []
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
                if (k, r, o) not in following:
                    return None
                current = following[k, r, o]
            else:
                return None
            tours.append((*nodes, BASE_NODE))
        visited = sorted(node for tour in tours for node in tour[1:-1])
        return tuple(tours) if visited == list(range(1, self.instance.node_count)) else None


def solve_strong_milp(instance: RoutingInstance, objective: str, rho: float, bounds: list[float], solver, *,
                      ceiling: float | None = None, start: tuple[tuple[int, ...], ...] | None = None
                      ) -> tuple[tuple[tuple[int, ...], ...] | None, SolveOutcome]:
    """The strong model of ``instance`` (``bounds``: B(1) … B(M) of :mod:`.bounds`; with ``ceiling``
    only plans no slower), started from ``start`` when given and solved by ``solver`` (of
    :func:`.backends.make_solver`): its tours, None when it found none, and the solver's outcome."""
    return solve_model(_StrongModel(instance, objective, rho, bounds, ceiling), start, solver)
