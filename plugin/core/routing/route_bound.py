"""A lower bound on the mission time V that sees routes: the LP of the set-partitioning master over
(relaxed) tours, priced by a dynamic programme over rows and directions, searched over V by bisection.

Notation as in :mod:`.bounds` and :mod:`.set_partition`: UAV slot k lands at T_k = d_k + f_k,
f_k ≤ L_k, V = max_k T_k. A *pass* is a row flown in one direction (o = 0 from its ``start``,
o = 1 from its ``end``; entering a row at one end fixes the direction, and every cost is read off
``times[k]`` in that direction, so asymmetric times need nothing special). A tour is: a leg from the
base into a pass, the pass, then any number of (leg to the next pass + that pass), then the leg home;
:func:`.bounds.pass_links` gives the legs between passes (eqs. 13–14 when asked).

**The relaxation at a trial time T.** If a plan has V ≤ T, its slot k (when launched) flies one tour
of flight f_k ≤ c_k(T) = min(L_k, T − d_k), and the tours fly every row exactly once. Let Ω_k(T) be
any set of walks of slot k that contains every such tour; column ω ∈ Ω_k(T) covers row r a_rω
times (0, 1, or more for a walk that repeats rows). Then the plan gives a 0/1 point of

    P(T):  Σ_{k, ω} a_rω λ_kω = 1  for every row r,    Σ_ω λ_kω ≤ 1  for every slot k,   λ ≥ 0,

so P(T) empty ⇒ no plan has V ≤ T ⇒ V > T. (The caps are taken 1 + :data:`.budget.TOLERANCE` wider, as
the pipeline accepts a battery that much over: wider caps only enlarge Ω_k. A forced UAV count m keeps
slots 1 … m only: a plan launches exactly those. The launch order is not imposed: fewer constraints, a
weaker bound.) Emptiness is certified by the phase-one LP
``min Σ_r u_r  s.t.  Σ a_rω λ_kω + u_r = 1,  Σ_ω λ_kω ≤ 1,  λ, u ≥ 0`` having a positive optimum. Its
dual is ``max Σ_r π_r + Σ_k μ_k  s.t.  π_r ≤ 1,  μ_k ≤ 0,  Σ_r a_rω π_r + μ_k ≤ 0 (every ω ∈ Ω_k)``.
For *any* π with π_r ≤ 1, μ_k = −max(0, max_{ω ∈ Ω_k} Σ_r a_rω π_r) is dual feasible, so by weak duality

    Σ_r π_r − Σ_k max(0, price_k(π)) > 0   ⇒   P(T) is empty   ⇒   V > T,

where price_k(π) is the largest prize Σ a_rω π_r of a walk in Ω_k(T). Only this inequality is trusted:
the π come from HiGHS's duals of a restricted master (column generation adds the walks of best
price), but whatever their accuracy the certificate is recomputed from our own pricing.

**Pricing (the relaxed Ω_k).** Time is measured in units of δ > 0, each leg-plus-pass rounded *down*:
u(step) = ⌊t(step)/δ⌋. A tour of flight ≤ c has Σ u ≤ ⌊c/δ⌋ (the sum of floors is at most the floor of
the sum), so Ω_k(T) = {walks from the base through passes, consecutive passes of different rows, home,
with Σ u ≤ ⌊c_k(T)/δ⌋} contains every tour within c_k(T). Walks may revisit a row (not elementary),
which only enlarges Ω_k: the bound gets weaker, never invalid. A second search prices walks without
2-cycles (no row r, then q, then r again: :class:`PairPricer`), a smaller Ω_k that still holds every
tour, so a stronger bound, as valid; it starts from the first one's bound. δ is at most the shortest
step, so every step has u ≥ 1 and the longest-prize walk is a DP over (units used, last pass):

    best(u(start p), p) ∋ π_row(p);   best(τ, p) = π_row(p) + max_{p'} best(τ − u(p' → p), p');
    price_k(π) = max_{p, τ ≤ ⌊c_k/δ⌋ − u(home p)} best(τ, p).

**Search over T.** Every T the certificate proves gives V > T, so the highest such T is a lower bound,
whatever the search. With δ fixed for the whole search (from the caps at the upper end), Ω_k(T') ⊆
Ω_k(T) and P(T') ⊆ P(T) for T' ≤ T, so the LP has one threshold and bisection between the combinatorial
bound of :mod:`.bounds` (proven) and a known plan's V homes in on it (to :data:`BISECTION_GAP`, or as far
as the time allows). The answer is the larger of the two bounds, so it is never weaker than
:func:`.bounds.mission_lower_bound`, and never above the optimum. How the duals are chosen (column
generation, Wentges smoothing, walks kept from earlier trials) changes the speed only: no step of the
proof depends on them.

**Grid refinement (eq. 58).** The floors let through a walk of n steps whose flight exceeds its cap by up
to n·δ, so the LP's threshold can sit a few δ below the optimum, and so can every node's LP of a
branch-and-price on that grid. With ``refine``, once both bisections have ended, the search goes on over
grids of δ' = δ/4 and δ/16 (:data:`REFINE_FACTOR`, while the DP stays within :data:`FINE_CELLS`), each
bisecting from the bound proven so far up to the plan. Every grid's certificate is the one above, so each
T it proves is a valid bound. Where the caps set the grids (δ = 4δ'), a finer grid is never weaker:

    Σ ⌊t/δ⌋ = Σ ⌊⌊t/δ'⌋/4⌋ ≤ ⌊Σ ⌊t/δ'⌋/4⌋ ≤ ⌊⌊c/δ'⌋/4⌋ = ⌊c/δ⌋,                              (eq. 58)

so a walk within the cap on δ' is within it on δ: Ω_k(T) on δ' ⊆ Ω_k(T) on δ. The walks found on the
coarser grid are handed on with their units counted again on the finer one.

**Walks in seconds (eq. 59).** No grid removes the floors' slack; after the finest grid (without a landing
interval: the landing positions of eq. 57 are priced on grids only) the search goes on with the walks of
:mod:`.exact_walks`: elementary, each within its cap in seconds, found by a search that the finest grid's
DP only bounds (eq. 59). That Ω_k holds every tour and is a subset of every grid's, so its certificate is
the one above and no weaker. Its first trial is T = V*/(1 + :data:`.budget.TOLERANCE`) for the plan's V*:
proven, the plan is optimal. Else it bisects from the bound proven so far up to there, to
:data:`REFINED_BISECTION_GAP`. A slot whose search does not end (:data:`.exact_walks.NODE_LIMIT`) is priced
on that grid, an upper bound on its price in seconds as well.

**Landing slots (eq. 57).** With a landing interval Δ (:mod:`.landing`) the caps use d_k without its
landing offset, and the LP is solved for each count m of UAVs apart (the count bound B(m) of :mod:`.bounds`
skips those it already rules out). A plan of m UAVs lands them Δ apart and the last by T, so its j-th
landing (j = 0 … m − 1 in landing order) is by T − (m − 1 − j)Δ, and the UAV landing j-th flies at most

    c_kj(T) = min(L_k, T − d_k − (m − 1 − j)Δ).                                              (eq. 57)

A plan is then an assignment of its m slots to the m landing positions with one tour each: columns
(k, j, ω) for the walks ω ∈ Ω_kj(T) of slot k within c_kj(T), every row covered once, every slot and every
position exactly once. The landing order is the LP's to choose: any assignment the plan lands in is a 0/1
point. Summed over any set S of slots, the positions give Σ_{k ∈ S} (d_k + f_k) ≤ |S|·T − Δ|S|(|S| − 1)/2,
every row of eq. 54, so this LP is at least as strong as those rows.

The caps rise with j, so a walk fits the positions j ≥ e(ω), its earliest, a suffix. By Hall's theorem
(max-flow min-cut, for a fractional point as well) the walks' weights can be spread over the positions, each
filled once, exactly when Σ_ω λ_ω = m and, for t = 1 … m − 1, at most m − t of the weight lands no earlier
than position t:  Σ_{ω: e(ω) ≥ t} λ_ω ≤ m − t  (the walks of any set fit the positions from the least e
among them on). The master holds these m − 1 rows, one column per walk, instead of a column per walk and
position: the same LP. Its phase one is ``min Σ_r u_r + Σ_k v_k`` with the slot rows Σ_ω λ_kω + v_k = 1.
The duals μ_k ≤ 1 of the slot rows are free below, ζ_t ≤ 0 those of Hall's rows, and the dual constraint
of a walk of slot k is Σ_r a_rω π_r + μ_k + Z_e(ω) ≤ 0 with Z_j = ζ_1 + … + ζ_j (Z_0 = 0). Z falls with
j, and a walk within c_kj has e(ω) ≤ j, so max_ω (Σ_r a_rω π_r + Z_e(ω)) = max_j (price_kj(π) + Z_j) with
price_kj(π) the best prize within ⌊c_kj(T)/δ⌋ units: one DP table per times class serves every position.
Then μ_k = min(1, −max_j (price_kj(π) + Z_j)) is feasible for any π ≤ 1 and ζ ≤ 0, and

    Σ_r π_r + Σ_t (m − t)·ζ_t + Σ_{k ≤ m} min(1, −max_j (price_kj(π) + Z_j)) > 0  ⇒  no plan of m UAVs, V ≤ T.

Each c_kj grows with T, so the monotony in T, and the search, are unchanged. Then V ≥ min_m (the highest T
so proven for m): every plan launches some m.

Pure numpy plus highspy (no pulp); without highspy the combinatorial bound is returned as it is.
"""
from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from math import floor, inf, isfinite
from types import ModuleType

import numpy as np

from .bounds import count_bounds, mission_lower_bound
from .budget import TOLERANCE
from .exact_walks import prized_walks
from .graph import row_count
from .held_karp import PassLegs
from .instance import RoutingInstance
from .landing import counted_interval

highspy: ModuleType | None
try:
    import highspy
except ImportError:  # keep no exception object: its traceback would pin the importing frame
    highspy = None

ROUTE_BOUND_SHARE = 0.4
ROUTE_BOUND_MAX_S = 30.0
"""Of the time left, at most this long: the route bound of the pipeline, after its first plans (it never
delays them) and before the searches that only improve the plan."""
GRID_STEPS = 2000
"""Time units of the largest cap (δ = cap / GRID_STEPS unless the shortest step is shorter)."""
MAX_GRID = 20_000
"""No bound above this many time units (rows so short that δ would be tiny): the DP would not end in time."""
REFINE_FACTOR = 4
"""Each finer grid of a refined search (``refine``) has this many times the units of the one before."""
REFINEMENTS = 2
"""Finer grids of a refined search, at most (on survey-40x7 a third, 100 000 units, proved no higher T)."""
FINE_CELLS = 2_600_000
"""A finer grid only while its units times the passes stay within this (the pair DP keeps three tables of
twice that many cells with their padding, 8 bytes each: at most about 125 MB, while the DP runs)."""
REFINED_BISECTION_GAP = 1e-5
"""Relative width at which the bisection of a finer grid stops."""
MAX_CELLS = 4_000_000
"""Gathered (τ, p', p) values per DP block (8 bytes each)."""
CERTIFY = 1e-6
"""The dual value must exceed this to count as positive (far above the rounding of R sums of duals)."""
BISECTION_GAP = 1e-4
"""Relative width at which the bisection over T stops."""
MAX_ROUNDS = 400
"""Column-generation rounds at one T before it is given up as not certified."""
COLUMNS_PER_SLOT = 12
"""Walks added to the master per slot and round (the best of distinct last passes)."""
SMOOTHING = 0.5
"""Weight of the best duals so far in the duals priced (Wentges smoothing: fewer rounds; any π is valid
for the certificate, so this changes the speed only)."""
_FLOOR = 1e-9
"""Relative amount taken off t/δ before flooring, so that rounding never turns a unit up."""


@dataclass(frozen=True)
class Passes:
    """One slot's costs between passes (p = 2r + o), in seconds."""

    start: np.ndarray
    """(P,) base → entry of p, plus p."""
    step: np.ndarray
    """(P, P) from the end of p' to p's entry, plus p; inf where not allowed."""
    home: np.ndarray
    """(P,) end of p → base."""

    @classmethod
    def of(cls, times_k: np.ndarray, rows: int, avoid_diagonals: bool) -> Passes:
        """Held–Karp's leg coefficients (:class:`.held_karp.PassLegs`), one index per pass."""
        legs = PassLegs.of(times_k, rows, avoid_diagonals)
        return cls(legs.start.reshape(-1), legs.step.reshape(2 * rows, 2 * rows), legs.home.reshape(-1))

    def shortest(self) -> float:
        return float(min(self.start.min(), self.step[np.isfinite(self.step)].min(initial=inf)))


def _units(seconds: np.ndarray, delta: float, missing: int) -> np.ndarray:
    """⌊t/δ⌋ (never rounded up), ``missing`` where t is inf."""
    finite = np.isfinite(seconds)
    units = np.floor(np.where(finite, seconds, 0.0) / delta * (1 - _FLOOR)).astype(np.int64)
    return np.where(finite, np.maximum(units, 0), missing)


class Pricer:
    """The DP of the module docstring for one slot's times at one grid δ, up to ``limit`` units.

    The table has ``limit + 2`` rows of −inf (walks of negative units) above the rows τ = 0 … limit, so
    that every predecessor (τ − u) reads a row; a step longer than ``limit`` reads the padding."""

    def __init__(self, passes: Passes, delta: float, limit: int):
        self.passes, self.delta, self.limit, self.pad = passes, delta, limit, limit + 2
        self.start = _units(passes.start, delta, limit + 1)
        self.step = np.minimum(_units(passes.step, delta, limit + 1), limit + 1)       # (P', P)
        self.home = _units(passes.home, delta, limit + 1)
        count = len(self.start)
        allowed = self.step <= limit
        width = max(1, int(allowed.sum(axis=0).max()))
        # per pass p, its allowed predecessors p' first (padded with p' = 0 at a step reading the padding)
        order = np.argsort(~allowed, axis=0, kind="stable")[:width].T                    # (P, D)
        self.came_from = order
        self.units_from = np.where(np.take_along_axis(allowed.T, order, axis=1),
                                   np.take_along_axis(self.step.T, order, axis=1), limit + 1)
        self.offsets = (self.pad - self.units_from) * count + order      # (P, D): flat index at τ = 0
        self.block = max(1, min(int(self.units_from.min()), MAX_CELLS // max(1, self.offsets.size)))

    def table(self, prize: np.ndarray, should_stop: Callable[[], bool]) -> tuple[np.ndarray, ...]:
        """((pad + limit + 1, P) best prize,): row pad + τ for τ units."""
        count, limit, pad = len(prize), self.limit, self.pad
        best = np.full((pad + limit + 1, count), -inf)
        fits = self.start <= limit
        best[self.start[fits] + pad, np.nonzero(fits)[0]] = prize[fits]
        flat = best.reshape(-1)
        for first in range(int(self.start.min()) + 1, limit + 1, self.block):
            if should_stop():
                raise PricingStopped()
            taus = np.arange(first, min(first + self.block, limit + 1))
            reach = flat.take(taus[:, None, None] * count + self.offsets[None]).max(axis=2)   # (b, P)
            rows = best[taus + pad]
            np.maximum(rows, reach + prize[None, :], out=rows)
            best[taus + pad] = rows
        return (best,)

    def units_of(self, passes: tuple[int, ...]) -> int:
        """Σ u of the walk over ``passes``: its units on this grid (above ``limit`` when it does not fit)."""
        route = np.asarray(passes, dtype=np.int64)
        return int(self.start[route[0]] + self.step[route[:-1], route[1:]].sum() + self.home[route[-1]])

    def seconds_of(self, passes: tuple[int, ...]) -> float:
        """The flight of the walk over ``passes``, in seconds."""
        route, legs = np.asarray(passes, dtype=np.int64), self.passes
        return float(legs.start[route[0]] + legs.step[route[:-1], route[1:]].sum() + legs.home[route[-1]])

    def walks(self, tables: tuple[np.ndarray, ...], cap_units: int,
              prize: np.ndarray) -> list[tuple[tuple[int, ...], float]]:
        """[(passes in flight order, units)] of the best walks by distinct last pass within ``cap_units``
        (their prize is :meth:`prices`' business)."""
        best, ends = tables[0], cap_units - self.home
        found = []
        for p in np.nonzero(ends >= 0)[0]:
            column = best[self.pad:self.pad + ends[p] + 1, p]
            tau = int(np.argmax(column))
            if isfinite(column[tau]):
                found.append((float(column[tau]), tau, int(p)))
        found.sort(reverse=True)
        return [(self.walk(tables, tau, p, prize), tau + int(self.home[p]))
                for _, tau, p in found[:COLUMNS_PER_SLOT]]

    def within(self, tables: tuple[np.ndarray, ...]) -> np.ndarray:
        """(limit + 1, P) the best prize of a walk ending with pass p within τ units."""
        return np.maximum.accumulate(tables[0][self.pad:], axis=0)

    def prices(self, tables: tuple[np.ndarray, ...], caps: np.ndarray) -> np.ndarray:
        """(len(caps),) the best prize of a walk within each of these caps in units (−inf: none)."""
        best = self.within(tables)
        ends = np.asarray(caps)[:, None] - self.home[None, :]
        read = best[np.clip(ends, 0, self.limit), np.arange(len(self.home))[None, :]]
        return np.where(ends >= 0, read, -inf).max(axis=1, initial=-inf)

    def trace(self, tables: tuple[np.ndarray, ...], tau: int, p: int, prize: np.ndarray,
              rows: int) -> np.ndarray:
        """The rows of a walk achieving best(τ, p): how often it flies each."""
        return visits_of(self.walk(tables, tau, p, prize), rows)

    def walk(self, tables: tuple[np.ndarray, ...], tau: int, p: int, prize: np.ndarray) -> tuple[int, ...]:
        """The passes of a walk achieving best(τ, p), in flight order, followed back through the table."""
        best, passes = tables[0], [p]
        while tau >= 0 and (tau != self.start[p] or best[tau + self.pad, p] != prize[p]):
            value = best[tau + self.pad, p] - prize[p]
            earlier = best[tau - self.units_from[p] + self.pad, self.came_from[p]]
            j = int(np.argmin(np.abs(earlier - value)))
            tau, p = tau - int(self.units_from[p, j]), int(self.came_from[p, j])
            passes.append(p)
        return tuple(reversed(passes))


class PairPricer(Pricer):
    """The DP without 2-cycles: no walk flies row r, then row q, then row r again (every tour is such a
    walk, so Ω_k is still a relaxation, a smaller one). Per (τ, p) it keeps the best prize and the row
    flown before p, and the best prize of a walk with another row before p; a walk on to a pass of row
    r reads the first unless that row is r (the classic 2-cycle elimination)."""

    def __init__(self, passes: Passes, delta: float, limit: int):
        super().__init__(passes, delta, limit)
        self.row_from = self.came_from // 2                                  # (P, D)
        self.row_of = np.arange(len(self.start)) // 2
        self.block = max(1, self.block // 3)

    def table(self, prize: np.ndarray, should_stop: Callable[[], bool]) -> tuple[np.ndarray, ...]:
        """(best, row before it: −1 the base, −2 none, second best with another row before)."""
        count, limit, pad = len(prize), self.limit, self.pad
        best = np.full((pad + limit + 1, count), -inf)
        second = np.full_like(best, -inf)
        before = np.full(best.shape, -2, dtype=np.int64)
        fits = np.nonzero(self.start <= limit)[0]
        best[self.start[fits] + pad, fits], before[self.start[fits] + pad, fits] = prize[fits], -1
        flats = best.reshape(-1), before.reshape(-1), second.reshape(-1)
        passes = np.arange(count)[None, :]
        for first in range(int(self.start.min()) + 1, limit + 1, self.block):
            if should_stop():
                raise PricingStopped()
            taus = np.arange(first, min(first + self.block, limit + 1))
            index = taus[:, None, None] * count + self.offsets[None]                # (b, P, D)
            reach = np.where(flats[1].take(index) == self.row_of[None, :, None], flats[2].take(index),
                             flats[0].take(index))
            top = reach.argmax(axis=2)                                              # (b, P)
            value = np.take_along_axis(reach, top[..., None], axis=2)[..., 0] + prize[None, :]
            row = self.row_from[passes, top]
            other = np.where(self.row_from[None] == row[..., None], -inf, reach).max(axis=2) + prize[None, :]
            here, came = best[taus + pad], before[taus + pad]          # only walks starting here so far
            from_base = here >= value
            best[taus + pad] = np.where(from_base, here, value)
            before[taus + pad] = np.where(from_base, came, row)
            second[taus + pad] = np.where(from_base, value, np.maximum(other, here))
        return best, before, second

    def walk(self, tables: tuple[np.ndarray, ...], tau: int, p: int, prize: np.ndarray) -> tuple[int, ...]:
        best, before, second = tables
        passes, first = [p], True                  # first: the walk of best(τ, p), else second's
        while tau >= 0:
            here = (best if first else second)[tau + self.pad, p]
            if tau == self.start[p] and here == prize[p] and (first == (before[tau + self.pad, p] == -1)):
                return tuple(reversed(passes))
            at = tau - self.units_from[p] + self.pad
            came = self.came_from[p]
            reach = np.where(before[at, came] == p // 2, second[at, came], best[at, came])
            if not first:
                reach = np.where(self.row_from[p] == before[tau + self.pad, p], -inf, reach)
            j = int(np.argmin(np.abs(reach - (here - prize[p]))))
            first = bool(before[at[j], came[j]] != p // 2)
            tau, p = tau - int(self.units_from[p, j]), int(came[j])
            passes.append(p)
        return tuple(reversed(passes))           # not reached: a finite value has a way back


def visits_of(passes: tuple[int, ...], rows: int) -> np.ndarray:
    """(R,) how often a walk of these passes (p = 2r + o) flies each row."""
    return np.bincount(np.asarray(passes, dtype=np.int64) // 2, minlength=rows).astype(float)


def earliest(caps: list[int], units: int) -> int:
    """The first landing position j whose cap (⌊c_kj/δ⌋, rising with j) ``units`` fit; len(caps) if none."""
    return int(np.searchsorted(np.asarray(caps), units, side="left"))


class PricingStopped(Exception):
    """The caller asked to stop, or the time is up."""


Walks = list[tuple[int, tuple[int, ...], np.ndarray, float]]
"""Walks found: (slot index, passes in flight order, visits per row, size: units on the grid, or seconds
(:attr:`WalkSearch.in_seconds`))."""


class RestrictedMaster:
    """The restricted phase-one master at one T: rows r = 0 … R − 1 (covered once), then one row per slot
    (at most one walk; with ``exact`` exactly one), then with ``positions`` (eq. 57) the rows t = 1 … m − 1
    of Hall's condition (at most m − t walks land no earlier than position t); the columns u_r first, then
    (``exact``) one artificial per slot row, then the walks found."""

    def __init__(self, rows: int, slots: int, exact: bool = False, positions: list[list[int]] | None = None):
        # mypy narrowing, not a check: route_bound_details returns before a master is made without highspy
        assert highspy is not None  # nosec B101
        self.rows, self.slots, self.highs, self.unbounded = rows, slots, highspy.Highs(), highspy.kHighsInf
        self.positions = positions
        """Per slot, ⌊c_kj/δ⌋ of each landing position j (eq. 57), rising with j; None: no positions."""
        exact = exact or positions is not None          # a plan of m UAVs fills every position
        self.highs.setOptionValue("output_flag", False)
        none_i, none_v = np.empty(0, dtype=np.int32), np.empty(0)
        for _ in range(rows):
            self.highs.addRow(1.0, 1.0, 0, none_i, none_v)
        for _ in range(slots):
            self.highs.addRow(1.0 if exact else -self.unbounded, 1.0, 0, none_i, none_v)
        for late in range(1, 0 if positions is None else slots):
            self.highs.addRow(-self.unbounded, float(slots - late), 0, none_i, none_v)
        self.first_walk = rows + (slots if exact else 0)
        for r in range(self.first_walk):
            self.highs.addCol(1.0, 0.0, self.unbounded, 1, np.array([r], dtype=np.int32), np.ones(1))

    def add(self, walks: Walks) -> None:
        """These walks (slot index, passes, visits per row, units), one column each, in one call to HiGHS."""
        starts, indices, values = [], [], []
        filled = 0
        for slot, _, visits, units in walks:
            where = np.nonzero(visits)[0]
            first_late = self.rows + self.slots
            late = [] if self.positions is None else \
                range(first_late, first_late + earliest(self.positions[slot], int(units)))
            index = np.concatenate((where, [self.rows + slot], late)).astype(np.int32)
            starts.append(filled)
            indices.append(index)
            values.append(np.concatenate((visits[where], np.ones(len(index) - len(where)))))
            filled += len(index)
        if starts:
            count = len(starts)
            self.highs.addCols(count, np.zeros(count), np.zeros(count), np.full(count, self.unbounded),
                               filled, np.array(starts, dtype=np.int32), np.concatenate(indices),
                               np.concatenate(values))

    def dual_point(self, duals: np.ndarray) -> np.ndarray:
        """The certificate's point nearest the master's duals: π_r = min(y_r, 1), then ζ_t = min(y_t, 0) of
        the rows of Hall's condition."""
        return np.concatenate((np.minimum(duals[:self.rows], 1.0),
                               np.minimum(duals[self.rows + self.slots:], 0.0)))

    def solve(self) -> tuple[float, np.ndarray]:
        """The restricted optimum of the artificials and the row duals (HiGHS: reduced cost = c − Aᵀy)."""
        self.highs.run()
        duals = np.array(self.highs.getSolution().row_dual)
        return float(self.highs.getInfo().objective_function_value), duals

    def walk_values(self) -> np.ndarray:
        """λ of the walk columns, in the order they were added (after :meth:`solve`)."""
        return np.array(self.highs.getSolution().col_value)[self.first_walk:]


PROVEN, POINT, UNDECIDED = "proven", "point", "undecided"
"""What :func:`generate_columns` ends with: the certificate proves P(T) empty; the master found a point of
P(T) (over the walks priced); neither (out of rounds, or no walk to add without a proof)."""

PriceAt = Callable[[np.ndarray, np.ndarray, np.ndarray], tuple[float, Walks]]
"""(the point (π, ρ) to price at, the master's point (:meth:`RestrictedMaster.dual_point`), all its duals) →
(certificate value at the point, walks of positive reduced cost at the master's duals)."""


def generate_columns(master: RestrictedMaster, price: PriceAt, stop: Callable[[], bool],
                     found: Callable[[Walks], None]) -> str:
    """Column generation on ``master`` (its walks added as ``price`` finds them, each batch also handed
    to ``found``) until the certificate of the module docstring proves P(T) empty (:data:`PROVEN`), the
    master reaches a point of P(T) (:data:`POINT`), or neither can be had (:data:`UNDECIDED`)."""
    center, best = None, -inf                     # the duals of the best certificate value so far
    for _ in range(MAX_ROUNDS):
        if stop():
            raise PricingStopped()
        restricted, duals = master.solve()
        if restricted <= CERTIFY:
            return POINT
        prize = master.dual_point(duals)
        points = [prize] if center is None else [SMOOTHING * center + (1 - SMOOTHING) * prize, prize]
        for point in points:                      # smoothed duals first; the master's own if they add none
            value, walks = price(point, prize, duals)
            if value > best:
                center, best = point, value
            if value > CERTIFY:
                return PROVEN
            if walks:
                break
        if not walks:
            return UNDECIDED
        master.add(walks)
        found(walks)
    return UNDECIDED


@dataclass(frozen=True)
class RouteBound:
    """What :func:`route_bound_details` found."""

    bound: float
    """The lower bound on V: the larger of the two below."""
    combinatorial: float
    """:func:`.bounds.mission_lower_bound` (or the caller's ``lower_s``)."""
    trials: int
    """Trial mission times T tested."""
    certified: int
    """Of them, proven V > T."""
    columns: int
    """Walks generated, over every trial."""
    complete: bool
    """Both bisections ran to :data:`BISECTION_GAP` (False: stopped, or out of grid)."""
    two_cycle_free: bool
    """The bound is that of the walks without 2-cycles (:class:`PairPricer`), not only the plain walks'."""
    refined: int = 0
    """Finer grids (``refine``) whose bisection ended."""
    in_seconds: bool = False
    """The search in seconds (``refine``, eq. 59) ended: at the best plan, or by its bisection."""


def route_lower_bound(instance: RoutingInstance, upper_s: float, lower_s: float | None = None,
                      should_stop: Callable[[], bool] | None = None, until: float | None = None,
                      on_bound: Callable[[float], None] | None = None, refine: bool = False) -> float:
    """A lower bound on V, never below :func:`.bounds.mission_lower_bound` (or ``lower_s``, a bound the
    caller has proven), from the route LP of the module docstring, searched up to ``upper_s`` (a known
    plan's V). Stops early, with the best bound so far, once ``should_stop()`` turns true or
    :func:`time.monotonic` passes ``until``; ``on_bound`` hears each higher bound as it is proven. With
    ``refine``, the search goes on over finer grids while the time allows (the module docstring's grid
    refinement)."""
    return route_bound_details(instance, upper_s, lower_s, should_stop, until, on_bound, refine).bound


def route_bound_details(instance: RoutingInstance, upper_s: float, lower_s: float | None = None,
                        should_stop: Callable[[], bool] | None = None, until: float | None = None,
                        on_bound: Callable[[float], None] | None = None, refine: bool = False) -> RouteBound:
    """:func:`route_lower_bound` with the figures of its search."""
    known = mission_lower_bound(instance) if lower_s is None else float(lower_s)
    if highspy is None or not isfinite(known) or not isfinite(upper_s) or upper_s <= known:
        return RouteBound(known, known, 0, 0, 0, True, False)

    def stop() -> bool:
        return (should_stop is not None and should_stop()) or (until is not None and time.monotonic() > until)

    figures = [known, 0, 0, 0, 0]                 # bound, trials, certified, columns, phases ended
    counts = _counts(instance) if counted_interval(instance.landing_interval_s) > 0 else None
    in_seconds = False
    try:
        for pairs in (False, True):               # the plain walks first (quicker), then without 2-cycles
            search = WalkSearch(instance, float(upper_s), stop, pairs)
            _bisect(search, figures, float(upper_s), on_bound, counts)
            figures[4] += 1
        steps = GRID_STEPS
        for steps in _finer_grids(search.rows) if refine else ():
            search = WalkSearch(instance, float(upper_s), stop, True, steps, search.pool)
            _bisect(search, figures, float(upper_s), on_bound, counts, REFINED_BISECTION_GAP)
            figures[4] += 1
        if refine and counts is None:
            _search_in_seconds(WalkSearch(instance, float(upper_s), stop, True, steps, search.pool,
                                          in_seconds=True), figures, float(upper_s), on_bound)
            in_seconds = True
    except PricingStopped:
        pass
    bound, trials, certified, columns, phases = figures
    return RouteBound(max(bound, known), known, int(trials), int(certified), int(columns), phases >= 2,
                      phases >= 2, max(0, int(phases) - 2), in_seconds)


def _search_in_seconds(search: WalkSearch, figures: list, upper: float,
                       on_bound: Callable[[float], None] | None) -> None:
    """The LP over the walks of eq. 59: first at T = ``upper``/(1 + :data:`.budget.TOLERANCE`), which proves
    the plan of V = ``upper`` optimal; else bisected from ``figures[0]`` up to there, to
    :data:`REFINED_BISECTION_GAP`."""
    top = upper / (1 + TOLERANCE)
    if top > figures[0] and not _tried(search, figures, top, on_bound, None):
        _bisect(search, figures, top, on_bound, None, REFINED_BISECTION_GAP)


def _finer_grids(rows: int) -> list[int]:
    """The units of the largest cap on each finer grid: :data:`GRID_STEPS` times the first
    :data:`REFINEMENTS` powers of :data:`REFINE_FACTOR`, within :data:`FINE_CELLS` over the 2·``rows``
    passes."""
    grids: list[int] = []
    steps = GRID_STEPS * REFINE_FACTOR
    while steps * 2 * rows <= FINE_CELLS and len(grids) < REFINEMENTS:
        grids.append(steps)
        steps *= REFINE_FACTOR
    return grids


def _counts(instance: RoutingInstance) -> dict[int, float]:
    """The UAV counts m a plan may launch, each with the bound B(m) of :mod:`.bounds` already proven."""
    bounds = count_bounds(instance)
    allowed = [instance.uav_count] if instance.uav_count is not None else range(1, instance.slot_count + 1)
    return {m: bounds[m - 1] for m in allowed}


def _bisect(search: WalkSearch, figures: list, high: float, on_bound: Callable[[float], None] | None,
            counts: dict[int, float] | None = None, width: float = BISECTION_GAP) -> None:
    """Bisect over T from ``figures[0]`` (proven) up to ``high``, to the relative ``width``, raising
    ``figures[0]`` at each proof; with ``counts`` (m → the T proven for plans of m UAVs, raised as it goes) T
    is proven when it is for each m."""
    while high - figures[0] > width * high:
        trial = 0.5 * (figures[0] + high)
        if not _tried(search, figures, trial, on_bound, counts):
            high = trial


def _tried(search: WalkSearch, figures: list, trial: float, on_bound: Callable[[float], None] | None,
           counts: dict[int, float] | None) -> bool:
    """Whether V > ``trial`` is proven (:func:`_certified`), counted in ``figures``, whose bound it raises
    (and ``on_bound`` hears) when it is."""
    figures[1] += 1
    columns = search.columns
    proven = _certified(search, trial, counts)
    figures[3] += search.columns - columns
    if proven:
        figures[0], figures[2] = trial, figures[2] + 1
        if on_bound is not None:
            on_bound(trial)
    return proven


def _certified(search: WalkSearch, trial: float, counts: dict[int, float] | None) -> bool:
    """V > ``trial`` proven: by the LP over every count, or (``counts``) by each count's own LP, the one
    proven least far tried first."""
    if counts is None:
        return search.certified(trial)
    for m in sorted(counts, key=counts.__getitem__):
        if counts[m] >= trial:
            continue
        if not search.certified(trial, m):
            return False
        counts[m] = trial
    return True


class WalkSearch:
    """The column generation of one instance at any trial T ≤ ``upper``: one grid δ per times class (set
    by the largest cap at ``upper``, so a walk keeps its units from trial to trial) and one pool of the
    walks found, each handed to the master of every later trial whose cap it fits. With ``in_seconds``
    the walks priced are those of eq. 59 (elementary, within their caps in seconds: the grid only bounds
    their search), and a walk's size in the pool is its flight in seconds instead of its units."""

    def __init__(self, instance: RoutingInstance, upper: float, stop: Callable[[], bool], pairs: bool,
                 steps: int = GRID_STEPS, seed: Walks | None = None, in_seconds: bool = False):
        self.instance, self.stop, self.columns, self.pairs = instance, stop, 0, pairs
        self.in_seconds = in_seconds
        self.rows = row_count(instance.node_count)
        count = instance.uav_count if instance.uav_count is not None else instance.slot_count
        self.slots = list(range(count))
        leader = instance.same_times_as()
        times = np.asarray(instance.times, dtype=float)
        self.leader = [leader[k] for k in self.slots]
        self.passes: dict[int, Passes] = {}
        """By times class (its leader slot), the costs between passes."""
        self.grid: dict[int, tuple[float, int]] = {}
        """By times class, δ and the DP's limit in units."""
        self._set_grids(times, self._caps(upper), steps)
        self.pricers = self.pricers_with(lambda passes: passes)
        self.pool: Walks = [(slot, passes, visits, self.size_of(slot, passes))
                            for slot, passes, visits, _ in seed or ()]
        """(slot index, passes, visits per row, size: :meth:`size_of`) of every walk found so far
        (``seed``'s walks first, their sizes counted again by this search)."""

    def size_of(self, slot: int, passes: tuple[int, ...]) -> float:
        """What a walk of ``slot`` over ``passes`` holds of its cap: its units on this search's grid, or
        ``in_seconds`` its flight."""
        pricer = self.pricers[self.leader[slot]][0]
        return pricer.seconds_of(passes) if self.in_seconds else pricer.units_of(passes)

    def limits(self, trial: float) -> list[float]:
        """Per slot index, the cap c_k(T) at T = ``trial`` on the measure of :meth:`size_of` (−1: the slot
        flies nothing)."""
        if not self.in_seconds:
            return [float(units) for units in self.cap_units(trial)]
        return [cap if leader in self.pricers and cap > 0 else -1.0
                for cap, leader in zip(self._caps(trial), self.leader)]

    def _caps(self, trial: float) -> list[float]:
        inst = self.instance
        delays = inst.takeoff_delays
        return [min(float(inst.batteries[k]) * (1 + TOLERANCE), trial - float(delays[k]))
                * (1 + TOLERANCE) for k in self.slots]

    def _set_grids(self, times: np.ndarray, caps: list[float], steps: int) -> None:
        """Per times class that flies at ``caps``, its costs between passes and its grid of ``steps`` units
        over its largest cap (fewer when its shortest step is shorter)."""
        most = MAX_GRID if steps <= GRID_STEPS else FINE_CELLS // (2 * self.rows)
        for leader in set(self.leader):
            passes = Passes.of(times[leader], self.rows, self.instance.avoid_diagonals)
            biggest = max(c for c, k in zip(caps, self.leader) if k == leader)
            if biggest <= 0:
                continue
            delta = min(biggest / steps, passes.shortest()) * (1 - 1e-6)
            if delta <= 0 or biggest / delta > most:
                raise PricingStopped()
            self.passes[leader], self.grid[leader] = passes, (delta, floor(biggest / delta * (1 + _FLOOR)))

    def pricers_with(self, edit: Callable[[Passes], Passes]) -> dict[int, tuple[Pricer, float]]:
        """By times class, the pricer (and its δ) of the walks over ``edit``'s costs between passes (the
        same grid: a walk keeps its units)."""
        kind = PairPricer if self.pairs else Pricer
        return {leader: (kind(edit(passes), *self.grid[leader]), self.grid[leader][0])
                for leader, passes in self.passes.items()}

    def cap_units(self, trial: float) -> list[int]:
        """Per slot index, ⌊c_k(T)/δ⌋ at T = ``trial`` (−1: the slot flies nothing)."""
        return self._cap_units(self._caps(trial))

    def _cap_units(self, caps: list[float]) -> list[int]:
        """Per slot index, ⌊c_k/δ⌋ (−1: the slot flies nothing at this trial)."""
        return [floor(cap / self.pricers[leader][1] * (1 + _FLOOR)) if leader in self.pricers and cap > 0
                else -1 for cap, leader in zip(caps, self.leader)]

    def position_units(self, trial: float, count: int | None) -> list[list[int]] | None:
        """Per slot index of a plan of exactly ``count`` UAVs, ⌊c_kj(T)/δ⌋ of each landing position j (eq. 57)
        at T = ``trial``, when the instance has a landing interval; else None."""
        interval = counted_interval(self.instance.landing_interval_s)
        if count is None or count < 2 or interval <= 0:
            return None
        by_position = [self.cap_units(trial - (count - 1 - j) * interval)[:count] for j in range(count)]
        return [list(caps) for caps in zip(*by_position)]

    def certified(self, trial: float, count: int | None = None) -> bool:
        """Whether the certificate of the module docstring proves V > ``trial``; with ``count``, for the
        plans of exactly that many UAVs."""
        exact = count is not None
        used_slots = len(self.slots) if count is None else count
        units, positions = self.limits(trial)[:used_slots], self.position_units(trial, count)
        if positions is not None and self.in_seconds:
            raise ValueError("landing positions (eq. 57) are priced on the grid only")
        master = RestrictedMaster(self.rows, used_slots, exact, positions)
        master.add([walk for walk in self.pool if walk[0] < used_slots and walk[3] <= units[walk[0]]])

        def price(point: np.ndarray, prize: np.ndarray, duals: np.ndarray) -> tuple[float, Walks]:
            return price_walks(self.pricers, self.leader[:used_slots], units, point, prize, duals, self.stop,
                               exact, positions, self.in_seconds)

        def keep(walks: Walks) -> None:
            self.pool += walks
            self.columns += len(walks)

        return generate_columns(master, price, self.stop, keep) == PROVEN


def price_walks(pricers: dict[int, tuple[Pricer, float]], leaders: list[int], units: list[float],
                point: np.ndarray, prize: np.ndarray, duals: np.ndarray, stop: Callable[[], bool],
                exact: bool = False, positions: list[list[int]] | None = None,
                in_seconds: bool = False) -> tuple[float, Walks]:
    """The certificate's value Σ π − Σ max(0, price_k) (with ``exact``, every slot flying,
    − Σ max(−1, price_k); with ``positions`` (eq. 57), Σ π + Σ_t (m − t)ζ_t
    − Σ max(−1, max_j (price_kj + Z_j)), Z_j = ζ_1 + … + ζ_j) at the point ``point`` = (π, ζ),
    and the walks best there of positive reduced cost at the master's duals (its point ``prize``,
    ``duals``): (slot index, passes, visits, size). ``pricers`` by times class (its leader slot),
    ``leaders`` and ``units`` (⌊c_k/δ⌋, or ``in_seconds`` c_k in seconds (eq. 59); −1 for none) per slot
    index, ``positions`` per slot index each position's units."""
    late = 0 if positions is None else len(units) - 1
    rows = len(point) - late
    pi, value, found = point[:rows], float(point[:rows].sum()), []
    charge, master_charge = np.zeros(1), np.zeros(1)     # Z_j = ζ_1 + … + ζ_j, Z_0 = 0, at each position j
    if positions is not None:
        value += float(np.arange(late, 0, -1) @ point[rows:])
        charge = np.concatenate(([0.0], np.cumsum(point[rows:])))
        master_charge = np.concatenate(([0.0], np.cumsum(duals[rows + len(units):])))
    per_pass = np.repeat(pi, 2)
    tables = {leader: pricer.table(per_pass, stop) for leader, (pricer, _) in pricers.items()}
    least = -1.0 if exact or positions is not None else 0.0     # the largest −μ_k: 1 if the slot must fly
    for index, (cap, leader) in enumerate(zip(units, leaders)):
        if cap < 0:
            value -= least
            continue
        pricer = pricers[leader][0]
        if in_seconds:
            gain, walks = _priced_in_seconds(pricer, tables[leader], per_pass, cap, least, stop)
        else:
            caps = [int(cap)] if positions is None else positions[index]
            gains = pricer.prices(tables[leader], np.array(caps)) + charge
            gain = float(gains.max())
            walks = pricer.walks(tables[leader], int(caps[int(np.argmax(gains))]), per_pass)
        value -= max(least, gain)
        for passes, size in walks:
            visits = visits_of(passes, rows)
            reduced = float(visits @ prize[:rows]) + duals[rows + index] + \
                float(master_charge[0 if positions is None else earliest(positions[index], int(size))])
            if reduced > CERTIFY:
                found.append((index, passes, visits, size))
    return value, found


def _priced_in_seconds(pricer: Pricer, tables: tuple[np.ndarray, ...], prize: np.ndarray, cap_s: float,
                       least: float, stop: Callable[[], bool]
                       ) -> tuple[float, list[tuple[tuple[int, ...], float]]]:
    """(price_k over the walks of eq. 59 within ``cap_s`` seconds (or an upper bound on it: the grid's, when
    the search in seconds did not end), those best walks with their flights) at the pass prizes ``prize``."""
    search = prized_walks(pricer.passes, pricer.within(tables), pricer.delta, prize, cap_s, least,
                          COLUMNS_PER_SLOT, stop)
    walks = [(passes, flight) for _, passes, flight in search.walks]
    if search.complete:
        return search.best, walks
    if stop():
        raise PricingStopped()
    units = floor(cap_s / pricer.delta * (1 + _FLOOR))
    return float(pricer.prices(tables, np.array([units]))[0]), walks
