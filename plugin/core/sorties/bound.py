"""A proven lower bound on the mission time of any plan of sorties (eqs. 36–39 and 56).

Let a plan launch m UAVs that fly S sorties in all (m ≤ S ≤ N rows: each sortie flies a row at least). Times
are the fastest UAV's legs (``times`` min over k), so they bound every UAV's.

**Work** (eq. 36). S sorties are S tours that fly every row between them, so they fly at least the F(S) of
:mod:`..routing.bounds` in total (the S legs out of the base to S different rows, every row end to end, and
each row left once, S of them towards the base; or the same over the legs into each row):

    W(S) = F(S)                                                                                      (eq. 36)

**UAVs** (eq. 37). A UAV lands last at V ≥ τ_k1 + Σ_s F_ks + (n_k − 1)·t_w (its sorties and swaps after its
first take-off). The r-th first take-off is no sooner than t_s·ceil(r/O) (r setups by O operators) nor than
t_s + (r − 1)·Δ_L (take-offs Δ_L apart, the first after a setup); summed over the m UAVs:

    m·V ≥ Σ_{r=1}^{m} max(t_s·ceil(r/O), t_s + (r − 1)·Δ_L) + W(S) + (S − m)·t_w                (eq. 37)

**Operators and rows** (eq. 38). The O operators do m setups and S − m swaps, one at a time; after the last
one ends, a sortie still flies, at least the shortest sortie F_min (min over rows of base → row → base by the
quickest paths). And every row r is flown by a sortie F_r long at least, which takes off after a setup:

    V ≥ (m·t_s + (S − m)·t_w) / O + F_min,     V ≥ t_s + max_r F_r                                (eq. 38)

**Rows are indivisible** (eq. 39). A sortie of j rows flies at least φ(j), the least flight of a tour of j
rows of :func:`..routing.bounds.least_flights` (least over the UAVs), and only j with φ(j) ≤ L_max fit a
battery. So n sorties flying t rows in all, with their n − 1 swaps, take at least

    g(t) = min over n ≤ B_max (any n with chargers) and j_1 + … + j_n = t of Σ_i φ(j_i) + (n − 1)·t_w,

and the UAV that takes off first at d_r (as in eq. 37) flies at most R_r(V) = max{t : g(t) ≤ V − d_r} rows
by V. Every row is flown:

    Σ_{r=1}^{m} R_r(V) ≥ N                                                                            (eq. 39)

**Each UAV's batteries** (eq. 56). UAV r flying n_r sorties flies at most n_r·L_max, and, swaps between them,
at most V − d_r − (n_r − 1)·t_w; together the sorties fly at least W(S) (eq. 36, or the lines of eq. 50 less
S·t_w when they are given, whichever is higher), so for some n_1 … n_m ≥ 1 (each at most B_max; any number
with chargers) with Σ_r n_r = S

    Σ_{r=1}^{m} min(n_r·L_max, V − d_r − (n_r − 1)·t_w) ≥ W(S).                                     (eq. 56)

Without the first term this is eq. 37; with it, a UAV launched late or with few sorties cannot take the
work of the others (:func:`most_flown` finds the largest left side for every S at once).

Each sortie fits a battery: W(S) ≤ S·L_max (and the lines of eq. 50 at most S·(L_max + t_w)); without
chargers S ≤ the m largest B_k together. The bound is the least, over every m allowed, of the largest of eq.
39's least V and the least V at which some allowed S meets eqs. 37, 38, 51 (of :mod:`.work_bound`) and 56:
no plan beats it.
"""
from __future__ import annotations

from collections.abc import Callable
from math import isfinite

import numpy as np

from ..mission.fleet import Fleet
from ..routing.bounds import flight_lower_bounds, least_flights
from ..routing.budget import TOLERANCE
from ..routing.graph import row_trips
from ..routing.instance import RoutingInstance
from .work_bound import WorkLines

ROUNDING_S = 1e-6
"""Seconds of slack in eqs. 39's and 56's comparisons: a sum in another order may differ in its last bits."""
LEVEL_PRECISION_S = 1e-3
"""The bisections of eqs. 39 and 56 stop this close (seconds) below the least V that meets them."""


class SortiesBound:
    """The bound of the module docstring for one job (with eq. 51, when the lines of eq. 50 are given)."""

    def __init__(self, instance: RoutingInstance, fleet: Fleet):
        fastest = np.min(np.asarray(instance.times, dtype=float), axis=0)
        self.fleet = fleet
        self.trips = row_trips(fastest)
        self.work = flight_lower_bounds(instance)
        self.counts = np.arange(len(self.work))
        battery = max(uav.usable_flight_s for uav in fleet.uavs)
        self.battery = battery * (1 + TOLERANCE)
        self.most_per_sortie = self.battery + fleet.swap_time_s
        self.flyable = float(self.trips.max()) <= battery * (1 + 1e-9)   # every row fits a battery alone
        self.fits = self.work <= self.counts * battery * (1 + 1e-9)
        self.batteries = np.sort([uav.batteries for uav in fleet.uavs])[::-1]
        self.rows_by = _rows_by(instance, fleet, battery) if self.flyable else np.zeros(0)
        self.takeoffs = _first_takeoffs(fleet, min(fleet.size, len(self.trips)))
        self.most_sorties_per_uav = len(self.trips) if fleet.chargers else int(self.batteries[0])

    def least(self, sortie_work: WorkLines | None = None) -> tuple[float, int | None]:
        """(the least mission time any plan of sorties of the fleet over the rows can have, seconds, inf when
        no (m, S) is allowed; the count of sorties S at which it is reached, None then). ``sortie_work``, the
        lines of eq. 50 (:mod:`.work_bound`), adds eq. 51 for each (m, S)."""
        if not self.flyable:
            return float("inf"), None
        fleet, counts, takeoffs = self.fleet, self.counts, self.takeoffs
        setup, swap, operators = fleet.setup_time_s, fleet.swap_time_s, fleet.operators
        row_bound = setup + float(self.trips.max())
        lined = sortie_work.at(counts) if sortie_work is not None else np.zeros(len(counts))
        best, binding = float("inf"), None
        for m in range(1, len(takeoffs) + 1):
            sorties = counts[m:]
            allowed = self.fits[m:].copy()
            if fleet.chargers == 0:
                allowed &= sorties <= int(self.batteries[:m].sum())
            allowed &= lined[m:] <= sorties * self.most_per_sortie        # S sorties cost S·(L + t_w) at most
            if not allowed.any():
                continue
            swaps = sorties - m
            flight = np.maximum(self.work[m:], lined[m:] - sorties * swap)                  # eqs. 36 and 50
            uav_bound = (takeoffs[:m].sum() + flight + swaps * swap) / m                    # eqs. 37 and 51
            crew_bound = np.maximum((m * setup + swaps * swap) / operators + float(self.trips.min()),
                                    row_bound)                                              # eq. 38
            low = float(np.maximum(uav_bound, crew_bound)[allowed].min())
            if low >= best:
                continue
            level, at = self._capacity_level(takeoffs[:m], flight, crew_bound, allowed, low)
            if level < best:
                level = max(level, _row_level(self.rows_by, takeoffs[:m], len(self.trips), level))
            if level < best:
                best, binding = level, None if at is None else m + at
        return best, binding

    def _capacity_level(self, takeoffs: np.ndarray, flight: np.ndarray, crew_bound: np.ndarray,
                        allowed: np.ndarray, low: float) -> tuple[float, int | None]:
        """The least V ≥ ``low`` at which some allowed count S = m + i meets eq. 38 and eq. 56, by bisection
        (both only get easier as V grows), and the first such i; (inf, None) when none ever does."""
        most, swap = self.most_sorties_per_uav, self.fleet.swap_time_s

        def met(v: float) -> np.ndarray:
            flown = most_flown(takeoffs, v, self.battery, swap, most, len(flight))
            return allowed & (crew_bound <= v) & (flown + ROUNDING_S >= flight)

        longest = float(takeoffs.max()) + most * (self.battery + swap)
        high = max(float(crew_bound[allowed].max()), longest) + 1.0
        level, reached = _least_met(lambda v: bool(met(v).any()), low, high)
        return (level, int(np.flatnonzero(met(reached))[0])) if isfinite(level) else (level, None)


def sorties_lower_bound(instance: RoutingInstance, fleet: Fleet,
                        sortie_work: WorkLines | None = None) -> float:
    """The least mission time any plan of sorties of ``fleet`` over the rows of ``instance`` (its times and
    eqs. 13–14) can have (module docstring), seconds; inf when no (m, S) is allowed. ``sortie_work``, the
    lines of eq. 50 (:mod:`.work_bound`), adds eq. 51 for each (m, S)."""
    return SortiesBound(instance, fleet).least(sortie_work)[0]


def most_flown(takeoffs: np.ndarray, v: float, battery: float, swap: float, most_per_uav: int,
               counts: int) -> np.ndarray:
    """(counts,) the left side of eq. 56: the most the m UAVs first taking off at ``takeoffs`` can fly by
    V = ``v`` in S = m + i sorties in all (i = 0 … counts − 1), each UAV 1 … ``most_per_uav`` sorties of at
    most ``battery`` with a ``swap`` between two; −inf where S needs more sorties than they have. UAV r's
    flight min(n·L, V − d_r − (n − 1)·t_w) is concave in its count n, so taking the largest gains of one
    more sortie first is optimal for every S at once."""
    n = np.arange(1, most_per_uav + 1)
    flights = np.minimum(n[None, :] * battery, v - takeoffs[:, None] - (n[None, :] - 1) * swap)   # (m, n)
    gains = np.sort(np.diff(flights, axis=1).ravel())[::-1]
    reachable = np.concatenate(([0.0], np.cumsum(gains))) + float(flights[:, 0].sum())
    capacity = np.full(counts, -np.inf)
    capacity[:min(counts, len(reachable))] = reachable[:counts]
    return capacity


def _first_takeoffs(fleet: Fleet, count: int) -> np.ndarray:
    """(count,) the r-th first take-off is no sooner than max(t_s·ceil(r/O), t_s + (r − 1)·Δ_L)."""
    ranks = np.arange(1, count + 1)
    return np.maximum(fleet.setup_time_s * np.ceil(ranks / fleet.operators),
                      fleet.setup_time_s + (ranks - 1) * fleet.launch_interval_s)


def _rows_by(instance: RoutingInstance, fleet: Fleet, battery: float) -> np.ndarray:
    """(N + 1,) g(t) of eq. 39: the least time n sorties flying t rows in all take, swaps between."""
    least = np.min([least_flights(instance, k) for k in range(fleet.size)], axis=0)      # φ(j), j = 1 … N
    rows = len(least)
    phi = np.where(least <= battery * (1 + 1e-9), least, np.inf)
    most = rows if fleet.chargers else max(uav.batteries for uav in fleet.uavs)
    current = np.full(rows + 1, np.inf)
    current[1:] = phi                                   # n = 1
    best = current.copy()
    for _ in range(1, min(most, rows)):
        grown = np.full(rows + 1, np.inf)
        for j in range(1, rows + 1):
            if np.isfinite(phi[j - 1]):
                grown[j:] = np.minimum(grown[j:], current[:rows + 1 - j] + phi[j - 1] + fleet.swap_time_s)
        current = grown
        best = np.minimum(best, current)
    best[0] = 0.0
    return best


def _row_level(rows_by: np.ndarray, takeoffs: np.ndarray, rows: int, low: float) -> float:
    """The least V ≥ ``low`` with Σ_r R_r(V) ≥ N (eq. 39), as :func:`_least_met` finds it (R_r grows with
    V)."""
    def enough(v: float) -> bool:
        budgets = v - takeoffs
        flown = sum(int(np.flatnonzero(rows_by <= budget + ROUNDING_S).max(initial=0)) for budget in budgets)
        return flown >= rows

    high = float(takeoffs.max() + rows_by[np.isfinite(rows_by)].max()) + ROUNDING_S
    return _least_met(enough, low, high)[0] if isfinite(high) else float("inf")


def _least_met(met: Callable[[float], bool], low: float, high: float) -> tuple[float, float]:
    """For a condition that only gets easier as V grows: (a lower bound on the least V ≥ ``low`` that meets
    it, within :data:`LEVEL_PRECISION_S` of it, and a V that meets it). ``low`` itself when it meets it, else
    a V that does not (so the least is above it); (inf, inf) when not even ``high`` does."""
    if not met(high):
        return float("inf"), float("inf")
    if met(low):
        return low, low
    while high - low > max(LEVEL_PRECISION_S, 1e-7 * high):
        middle = (low + high) / 2
        low, high = (low, middle) if met(middle) else (middle, high)
    return low, high
