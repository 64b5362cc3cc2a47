"""A lower bound on the work of a plan of sorties that sees the sorties themselves: the LP of covering the
rows by sorties, priced by the walk DP of :mod:`..routing.route_bound` (eq. 50), and what it proves on the
mission time (eq. 51).

**The LP** (eq. 50). Every sortie c flies at most one battery L and costs its flight plus a swap, F_c + t_w.
A plan's sorties cover every row once, so their total cost is at least the optimum of

    W* = min Σ_c (F_c + t_w) λ_c   s.t.   Σ_c a_rc λ_c = 1 (every row r),   λ ≥ 0,

c over any set Ω of walks containing every sortie (a_rc: how often walk c flies row r). For *any* prizes π,
each sortie's reduced cost is F_c + t_w − Σ_r a_rc π_r ≥ ρ(π), the least over Ω, and a plan flies at most
S_max sorties (each flies a row, so at most N; without chargers at most Σ_k B_k), so for every plan

    Σ_sorties (F + t_w) = Σ_r π_r + Σ_c λ_c (F_c + t_w − Σ_r a_rc π_r)
                        ≥ Σ_r π_r + S_max·min(0, ρ(π)).                                              (eq. 50)

Only this inequality is trusted: the π come from a restricted master (column generation with HiGHS,
Wentges-smoothed), but ρ(π) is our own pricing. Ω and ρ: times are the fastest UAV's legs in units of δ
rounded *down* (:class:`..routing.route_bound.Pricer`), so a walk's units·δ never exceed its flight, and
walks have at most ⌊L/δ⌋ units: every sortie is such a walk. ρ(π) = min over (units τ, last pass p) of
δ·(τ + home units of p) + t_w − best prize(τ, p).

**The mission time** (eq. 51). UAV r (in order of first take-off) is busy from its first take-off at
d_r ≥ max(t_s·ceil(r/O), t_s + (r − 1)·Δ_L) (eq. 37) with Σ_s F_s + (n_r − 1)·t_w; over the m UAVs

    m·V ≥ Σ_{r=1}^{m} d_r + W* − m·t_w.                                                              (eq. 51)
"""
from __future__ import annotations

import time
from collections.abc import Callable
from math import floor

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
COLUMNS_PER_ROUND = 60
SMOOTHING = 0.5
"""Weight of the best prizes so far in the prizes priced (Wentges: fewer rounds; any π is valid)."""
SETTLED = 1e-6
"""Relative: a reduced cost this close to 0 ends the column generation."""


def sortie_work_bound(instance: RoutingInstance, fleet: Fleet, deadline: float,
                      should_stop: Callable[[], bool]) -> float:
    """W* of eq. 50, or as much of it as the time allows (a valid bound at every stage); 0 without highspy
    or when the time is too short for one pricing."""
    if highspy is None:
        return 0.0
    fastest = np.min(np.asarray(instance.times, dtype=float), axis=0)
    rows = row_count(fastest.shape[0])
    cap = max(uav.usable_flight_s for uav in fleet.uavs) * (1 + TOLERANCE)
    passes = Passes.of(fastest, rows, instance.avoid_diagonals)
    steps = max(MIN_GRID_STEPS, min(GRID_STEPS, MAX_CELLS_PER_PRICING // max(1, (2 * rows) ** 2)))
    delta = min(cap / steps, passes.shortest()) * (1 - 1e-6)
    most = rows if fleet.chargers else min(rows, sum(uav.batteries for uav in fleet.uavs))
    stop = lambda: should_stop() or time.monotonic() > deadline  # noqa: E731
    try:
        pricer = Pricer(passes, delta, floor(cap / delta))
    except PricingStopped:
        return 0.0
    silence_highs_banner()
    return _ColumnGeneration(pricer, delta, fastest, fleet.swap_time_s, rows, most).run(stop)


class _ColumnGeneration:
    def __init__(self, pricer: Pricer, delta: float, fastest: np.ndarray, swap_s: float, rows: int,
                 most: int):
        self.pricer, self.delta, self.swap_s, self.rows, self.most = pricer, delta, swap_s, rows, most
        self.master = _Master(rows)
        for r, trip in enumerate(row_trips(fastest)):   # each row alone: a real sortie, a feasible start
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

    def run(self, stop: Callable[[], bool]) -> float:
        bound, center = 0.0, None
        for _ in range(MAX_ROUNDS):
            if stop():
                break
            duals = self.master.solve()
            points = [duals] if center is None else [SMOOTHING * center + (1 - SMOOTHING) * duals, duals]
            added = False
            for point in points:
                try:
                    least, tables, grid = self.reduced(point, stop)
                except PricingStopped:
                    return bound
                value = float(point.sum()) + self.most * min(0.0, least)                 # eq. 50
                if value > bound:
                    bound, center = value, point
                added = self._add_columns(point, tables, grid)
                if added:
                    break
            if not added:
                break
        return bound

    def _add_columns(self, prize: np.ndarray, tables, grid: np.ndarray) -> bool:
        """The walks of most negative reduced cost at ``prize`` into the master; False when none is."""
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
    """min Σ cost·λ s.t. every row covered once (equality), λ ≥ 0; its row duals are the prizes."""

    def __init__(self, rows: int):
        # mypy narrowing, not a check: sortie_work_bound returns before a master is made without highspy
        assert highspy is not None  # nosec B101
        self.highs, self.rows, self.infinity = highspy.Highs(), rows, highspy.kHighsInf
        self.highs.setOptionValue("output_flag", False)
        none_i, none_v = np.empty(0, dtype=np.int32), np.empty(0)
        for _ in range(rows):
            self.highs.addRow(1.0, 1.0, 0, none_i, none_v)

    def add(self, visits: np.ndarray, cost: float) -> None:
        where = np.nonzero(visits)[0]
        self.highs.addCol(cost, 0.0, self.infinity, len(where), where.astype(np.int32), visits[where])

    def solve(self) -> np.ndarray:
        self.highs.run()
        return np.array(self.highs.getSolution().row_dual)[:self.rows]
