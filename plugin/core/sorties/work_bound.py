"""A lower bound on the work of a plan of sorties that sees the sorties themselves: the LP of covering the
rows by sorties, priced by the walk DP of :mod:`..routing.route_bound` (eq. 50), and what it proves on the
mission time (eq. 51).

**The LP** (eq. 50). Every sortie c flies at most one battery L and costs its flight plus a swap, F_c + t_w.
A plan of exactly S sorties covers every row once, so their total cost is at least the optimum of

    W*(S) = min Σ_c (F_c + t_w) λ_c   s.t.   Σ_c a_rc λ_c = 1 (every row r),   Σ_c λ_c = S,   λ ≥ 0,

c over any set Ω of walks containing every sortie (a_rc: how often walk c flies row r). For *any* prizes π,
each sortie's reduced cost is F_c + t_w − Σ_r a_rc π_r ≥ ρ(π), the least over Ω, so for every plan of
exactly S sorties

    Σ_sorties (F + t_w) = Σ_r π_r + Σ_sorties (F + t_w − Σ_r a_r π_r)  ≥  Σ_r π_r + S·ρ(π).        (eq. 50)

Each π priced gives a line in S, and the bound on W(S) is the highest of them at S (:class:`WorkLines`).
Only this inequality is trusted: the π come from a restricted master (column generation with HiGHS,
Wentges-smoothed), but ρ(π) is our own pricing. The master's row Σ λ = S steers the duals towards the lines
that are high at the S the mission bound rests on (:meth:`..bound.SortiesBound.least`), each round at the
count it names then: the walks may fly a row twice, and with the count free the LP covers far rows with
fewer, longer walks than any plan flies. Every sortie costs at most L + t_w, so a count S whose line exceeds
S·(L + t_w) is ruled out (no plan has S sorties), and the bound moves on to more sorties.

Ω and ρ: times are the fastest UAV's legs in units of δ rounded *down*
(:class:`..routing.route_bound.Pricer`; δ from :func:`aligned_grid`), so a walk's units·δ never exceed
its flight, and walks have at most ⌊L/δ⌋ units: every sortie is such a walk. ρ(π) = min over (units τ,
last pass p) of δ·(τ + home units of p) + t_w − best prize(τ, p).

**The mission time** (eq. 51). UAV r (in order of first take-off) is busy from its first take-off at
d_r ≥ max(t_s·ceil(r/O), t_s + (r − 1)·Δ_L) (eq. 37) with Σ_s F_s + (n_r − 1)·t_w; over the m UAVs that fly
S sorties in all

    m·V ≥ Σ_{r=1}^{m} d_r + W*(S) − m·t_w.                                                           (eq. 51)
"""
from __future__ import annotations

import time
from collections.abc import Callable
from math import ceil, floor

import numpy as np

from ..mission.fleet import Fleet
from ..routing.backends import silence_highs_banner
from ..routing.budget import TOLERANCE
from ..routing.graph import row_count, row_trips
from ..routing.instance import RoutingInstance
from ..routing.route_bound import Passes, Pricer, PricingStopped, highspy

MAX_CELLS_PER_PRICING = 50_000_000
"""Grid units × passes × predecessors one pricing may read: the grid is made coarser for large jobs."""
GRID_STEPS = 1000
MIN_GRID_STEPS = 100
MAX_ROUNDS = 500
"""Column-generation rounds in all, over every count steered to."""
COLUMNS_PER_ROUND = 60
SMOOTHING = 0.5
"""Weight of the best prizes so far in the prizes priced (Wentges: fewer rounds; any π is valid)."""
SETTLED = 1e-6
"""Relative: a reduced cost this close to 0 ends the column generation at a count."""
PROHIBITIVE = 100.0
"""The master's two feasibility columns cost this many times every row flown alone."""


class WorkLines:
    """The lines of eq. 50, one per π priced: a plan of exactly S sorties has Σ (F + t_w) ≥ Σπ + S·ρ(π)."""

    def __init__(self) -> None:
        self.intercepts: list[float] = []
        self.slopes: list[float] = []

    def add(self, prize_sum: float, least: float) -> None:
        self.intercepts.append(prize_sum)
        self.slopes.append(least)

    def at(self, counts: np.ndarray) -> np.ndarray:
        """(len(counts),) the bound on Σ (F + t_w) of plans of each count of sorties (0 without lines:
        costs are not negative)."""
        counts = np.asarray(counts, dtype=float)
        if not self.slopes:
            return np.zeros(len(counts))
        lines = np.asarray(self.intercepts)[None, :] + counts[:, None] * np.asarray(self.slopes)[None, :]
        return np.maximum(lines.max(axis=1), 0.0)


def sortie_work_bound(instance: RoutingInstance, fleet: Fleet, deadline: float,
                      should_stop: Callable[[], bool],
                      binding: Callable[[WorkLines], int | None]) -> WorkLines:
    """The lines of eq. 50 priced until ``deadline``, steered to the count of sorties ``binding`` names
    (the one the mission bound rests on with the lines so far; None: nothing to prove). Valid at every stage;
    no lines without highspy or when the time is too short for one pricing."""
    lines = WorkLines()
    if highspy is None:
        return lines
    fastest = np.min(np.asarray(instance.times, dtype=float), axis=0)
    rows = row_count(fastest.shape[0])
    cap = max(uav.usable_flight_s for uav in fleet.uavs) * (1 + TOLERANCE)
    passes = Passes.of(fastest, rows, instance.avoid_diagonals)
    steps = max(MIN_GRID_STEPS, min(GRID_STEPS, MAX_CELLS_PER_PRICING // max(1, (2 * rows) ** 2)))
    delta = aligned_grid(passes, min(cap / steps, passes.shortest()))
    stop = lambda: should_stop() or time.monotonic() > deadline  # noqa: E731
    try:
        pricer = Pricer(passes, delta, floor(cap / delta))
    except PricingStopped:
        return lines
    silence_highs_banner()
    _ColumnGeneration(pricer, delta, fastest, fleet.swap_time_s, rows, lines).steer(binding, stop)
    return lines


def aligned_grid(passes: Passes, coarsest: float) -> float:
    """δ at most ``coarsest``, a whole fraction of the typical step (each pass's cheapest way in, the median
    over passes): on parallel rows of one length most steps of a sortie are such steps, and rounding them down
    to whole units then loses nothing (on r250-m10-o2-b2 of bench/sorties.py the bound rose 49.5 → 50.2 min).
    Any δ > 0 no longer than the shortest step keeps the bound valid."""
    typical = float(np.median(np.min(passes.step, axis=0)))
    if not np.isfinite(typical) or typical <= 0:
        return coarsest * (1 - 1e-6)
    return typical / ceil(typical / coarsest) * (1 - 1e-6)


class _ColumnGeneration:
    def __init__(self, pricer: Pricer, delta: float, fastest: np.ndarray, swap_s: float, rows: int,
                 lines: WorkLines):
        self.pricer, self.delta, self.swap_s, self.rows, self.lines = pricer, delta, swap_s, rows, lines
        trips = row_trips(fastest)
        self.master = _Master(rows, PROHIBITIVE * rows * (float(trips.max()) + swap_s))
        for r, trip in enumerate(trips):                # each row alone: a real sortie
            visits = np.zeros(rows)
            visits[r] = 1.0
            self.master.add(visits, float(trip) + swap_s)
        taus = np.arange(pricer.limit + 1)[:, None]
        self.units = taus + pricer.home[None, :]
        self.fits = self.units <= pricer.limit

    def reduced(self, prize: np.ndarray, stop: Callable[[], bool]):
        """(least reduced cost ρ, tables, the (τ, p) grid of reduced costs) at per-row ``prize``."""
        per_pass = np.repeat(prize, 2)
        tables = self.pricer.table(per_pass, stop)
        best = tables[0][self.pricer.pad:self.pricer.pad + self.pricer.limit + 1]
        grid = np.where(self.fits & np.isfinite(best), self.delta * self.units + self.swap_s - best, np.inf)
        return float(grid.min()), tables, grid

    def steer(self, binding: Callable[[WorkLines], int | None], stop: Callable[[], bool]) -> None:
        """Rounds of column generation, each at the count the mission bound rests on with the lines so far,
        until a round at that count finds no walk of negative reduced cost and the count stays, or the time
        or the rounds run out."""
        count, center, best = binding(self.lines), None, -np.inf
        try:
            for _ in range(MAX_ROUNDS):
                if count is None:
                    return
                if stop():
                    raise PricingStopped()
                self.master.count_exactly(count)
                duals, beyond = self.master.solve()
                points = [duals] if center is None else [SMOOTHING * center + (1 - SMOOTHING) * duals, duals]
                added = False
                for point in points:
                    least, tables, grid = self.reduced(point, stop)
                    self.lines.add(float(point.sum()), least)                                  # eq. 50
                    value = float(point.sum()) + count * least
                    if value > best:
                        best, center = value, point
                    added = self._add_columns(point, tables, grid - beyond)
                    if added:
                        break
                following = binding(self.lines)
                if following != count:
                    center, best = None, -np.inf
                elif not added:
                    return
                count = following
        except PricingStopped:
            return

    def _add_columns(self, prize: np.ndarray, tables, grid: np.ndarray) -> bool:
        """The walks of most negative reduced cost in ``grid`` into the master; False when none is."""
        scale = max(1.0, float(prize.sum()) / self.rows)
        added = False
        for flat in np.argsort(grid, axis=None)[:COLUMNS_PER_ROUND]:
            tau, p = np.unravel_index(flat, grid.shape)
            if grid[tau, p] >= -SETTLED * scale:
                break
            visits = self.pricer.trace(tables, int(tau), int(p), np.repeat(prize, 2), self.rows)
            self.master.add(visits, self.delta * float(self.units[tau, p]) + self.swap_s)
            added = True
        return added


class _Master:
    """min Σ cost·λ s.t. every row covered once, Σ λ = a count, λ ≥ 0, over the walks found and two columns
    of prohibitive cost that keep it feasible at any count (one covering every row, one covering none); its
    row duals are the prizes, the count row's what one walk more is worth."""

    def __init__(self, rows: int, prohibitive: float):
        # mypy narrowing, not a check: sortie_work_bound returns before a master is made without highspy
        assert highspy is not None  # nosec B101
        self.highs, self.rows, self.infinity = highspy.Highs(), rows, highspy.kHighsInf
        self.highs.setOptionValue("output_flag", False)
        none_i, none_v = np.empty(0, dtype=np.int32), np.empty(0)
        for _ in range(rows + 1):
            self.highs.addRow(1.0, 1.0, 0, none_i, none_v)
        self.add(np.ones(rows), prohibitive)
        self.add(np.zeros(rows), prohibitive)

    def count_exactly(self, count: int) -> None:
        self.highs.changeRowBounds(self.rows, float(count), float(count))

    def add(self, visits: np.ndarray, cost: float) -> None:
        where = np.append(np.nonzero(visits)[0], self.rows)
        values = np.append(visits[where[:-1]], 1.0)
        self.highs.addCol(cost, 0.0, self.infinity, len(where), where.astype(np.int32), values)

    def solve(self) -> tuple[np.ndarray, float]:
        """(the row duals, the count row's dual)."""
        self.highs.run()
        duals = np.array(self.highs.getSolution().row_dual)
        return duals[:self.rows], float(duals[self.rows])
