"""A proven lower bound on the mission time of any plan of sorties (eqs. 36–38).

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

Each sortie fits a battery: W(S) ≤ S·L_max; without chargers S ≤ the m largest B_k together. The bound is the
least, over every m allowed, of the largest of eq. 39's least V and, least over S, of eqs. 37–38: no plan
beats it.
"""
from __future__ import annotations

import numpy as np

from ..mission.fleet import Fleet
from ..routing.bounds import flight_lower_bounds, least_flights
from ..routing.graph import row_trips
from ..routing.instance import RoutingInstance

ROUNDING_S = 1e-6
"""Seconds of slack in eq. 39's comparisons: a sum in another order may differ in its last bits."""


def sorties_lower_bound(instance: RoutingInstance, fleet: Fleet, sortie_work_s: float = 0.0) -> float:
    """The least mission time any plan of sorties of ``fleet`` over the rows of ``instance`` (its times and
    eqs. 13–14) can have (module docstring), seconds; inf when no (m, S) is allowed. ``sortie_work_s``, a
    proven least Σ (F + t_w) over the sorties (:mod:`.work_bound`, eq. 50), adds eq. 51 for each m."""
    fastest = np.min(np.asarray(instance.times, dtype=float), axis=0)
    trips = row_trips(fastest)
    work = flight_lower_bounds(instance)
    counts = np.arange(len(work))
    battery = max(uav.usable_flight_s for uav in fleet.uavs)
    if float(trips.max()) > battery * (1 + 1e-9):
        return float("inf")                     # a row no battery can fly there and back
    fits = work <= counts * battery * (1 + 1e-9)
    batteries = np.sort([uav.batteries for uav in fleet.uavs])[::-1]
    setup, swap, operators = fleet.setup_time_s, fleet.swap_time_s, fleet.operators
    row_bound = setup + float(trips.max())
    rows_by = _rows_by(instance, fleet, battery)
    best = float("inf")
    takeoffs = _first_takeoffs(fleet, min(fleet.size, len(trips)))
    for m in range(1, len(takeoffs) + 1):
        sorties = counts[m:]
        allowed = fits[m:].copy()
        if fleet.chargers == 0:
            allowed &= sorties <= int(batteries[:m].sum())
        if not allowed.any():
            continue
        swaps = sorties - m
        uav_bound = (takeoffs[:m].sum() + work[m:] + swaps * swap) / m                 # eq. 37
        crew_bound = (m * setup + swaps * swap) / operators + float(trips.min())        # eq. 38
        bounds = np.maximum(np.maximum(uav_bound, crew_bound), row_bound)
        least = float(bounds[allowed].min())
        least = max(least, (takeoffs[:m].sum() + sortie_work_s - m * swap) / m)             # eq. 51
        if least < best:
            best = min(best, max(least, _row_level(rows_by, takeoffs[:m], len(trips), least)))
    return best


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
    """The least V ≥ ``low`` with Σ_r R_r(V) ≥ N (eq. 39), by bisection (R_r grows with V)."""
    def enough(v: float) -> bool:
        budgets = v - takeoffs
        flown = sum(int(np.flatnonzero(rows_by <= budget + ROUNDING_S).max(initial=0)) for budget in budgets)
        return flown >= rows

    high = float(takeoffs.max() + rows_by[np.isfinite(rows_by)].max()) + ROUNDING_S
    if not np.isfinite(high) or not enough(high):
        return float("inf")
    if enough(low):
        return low
    while high - low > max(1e-3, 1e-7 * high):
        middle = (low + high) / 2
        low, high = (low, middle) if enough(middle) else (middle, high)
    return high
