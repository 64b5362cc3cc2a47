"""A proven lower bound on the mission time V of eqs. 5–16, from the work and setup structure.

Notation: a plan launches UAVs 1 … m (the launch order of :mod:`.paper_model`); UAV k flies
f_k seconds and lands at T_k = d_k + f_k (eqs. 6–7), f_k ≤ L_k (eq. 8), and V = max_k T_k.

**Work.** The legs of m tours that fly all R rows split into three disjoint sets: the m
legs leaving the base (towards m *different* rows), the R row traversals, and the R legs
leaving the rows' second ends, of which exactly m go home and R − m go to another row (with
eqs. 13–14 only to an end on the same side). Every leg costs at least its time at the fastest
UAV. With, for each row r, g_r the least "row + leg to another row" and h_r the least "row +
leg home" over both directions, and e_r the least leg from the base into r,

    Σ_k f_k ≥ F(m) = (sum of the m smallest e_r) + Σ_r g_r + (sum of the m smallest h_r − g_r),

since the rows whose exit leg goes home are m distinct rows. The mirror argument on the legs
*entering* each row gives a second bound F'(m); :func:`flight_lower_bound` is the larger.

**Each UAV.** A launched UAV flies at least one row, so f_k ≥ s_k, the least flight of a
tour of its own with one row, or with two or more rows (first row from the base, last row
home, and at least one leg between rows).

**Rows are indivisible.** A tour of UAV k with n rows flies at least φ_k(n) = (least leg
from the base) + (least "row + leg home") + (the n − 1 smallest a_r), a_r the least "row +
leg on to another row" at UAV k's times (its first n − 1 rows each leave for a row, its last
goes home). So UAV k flies at most n_k(v) = max{n : φ_k(n) ≤ min(L_k, v − d_k)} rows when it
must land by v, and Σ_{k≤m} n_k(V) ≥ R. With eqs. 13–14 φ_k(n) also counts the side the
tour comes home from, which depends on the parity of n (see :func:`_by_side`); then the least
max_k (d_k + φ_k(n_k)) over row counts n_k ≥ 1 adding up to R is found by dynamic programming.

**Setup.** Hence for exactly m launched UAVs, V ≥ B(m), the least v with v ≥ d_k + s_k for
every k ≤ m, Σ_{k≤m} min(L_k, v − d_k) ≥ F(m) (each f_k is at most min(L_k, V − d_k) and
they add up to F(m)), and Σ_{k≤m} n_k(v) ≥ R: all three are necessary, so the larger of the
least v meeting the first two and the least v meeting the third is a lower bound. B(m) = +inf
when even Σ L_k < F(m), or s_k > L_k, or m > R (a launched UAV flies at least one row). This
dominates both max(d_m + s_m, …) and the mean bound (Σ_{k≤m} d_k + F(m)) / m. Finally
V ≥ min over the allowed m of B(m) (:func:`mission_lower_bound`), which never exceeds the
optimum of the instance.

**Landing slots.** With a landing interval Δ (:mod:`.landing`) every B(m) counts it: d_k is the take-off
delay without the landing offset, the second condition reads Σ_k min(L_k, v − d_k − o*_k) ≥ F(m) (eq. 55)
and the first v ≥ max_k (d_k + s_k + o_k) with the offsets handed out against d_k + s_k; both hold for any
plan whose landings are Δ apart, and for the plans of eq. 53. With Δ = 0 they are the conditions above.
"""

from math import inf, isfinite

import numpy as np

from .budget import ROUNDING
from .graph import BASE_NODE, pass_nodes, row_count
from .instance import RoutingInstance
from .landing import counted_interval, offsets_against


def pass_links(times_k: np.ndarray, rows: int, avoid_diagonals: bool) -> np.ndarray:
    """(R, 2, R, 2) time from pass (r, o) to pass (q, p); inf where not allowed (q = r, or a
    diagonal under eqs. 13–14: the next row must be flown in the other direction)."""
    first, last = pass_nodes(rows)
    link = times_k[last[:, :, None, None], first[None, None, :, :]].astype(float)
    link[np.arange(rows), :, np.arange(rows), :] = np.inf
    if avoid_diagonals:
        link[:, 0, :, 0] = np.inf
        link[:, 1, :, 1] = np.inf
    return link


def _smallest_sums(values: np.ndarray) -> np.ndarray:
    """(R + 1,) the sum of the m smallest ``values`` for m = 0 … R."""
    return np.concatenate(([0.0], np.cumsum(np.sort(values))))


def flight_lower_bounds(instance: RoutingInstance) -> np.ndarray:
    """(R + 1,) F(m) for m = 0 … R tours (see above; F(0) is inf: no tour flies no row)."""
    rows = row_count(instance.node_count)
    fastest = np.min(np.asarray(instance.times, dtype=float), axis=0)
    first, last = pass_nodes(rows)
    along = fastest[first, last]                                  # (R, 2)
    out_of_base = fastest[BASE_NODE, first]                       # (R, 2)
    home = fastest[last, BASE_NODE]                               # (R, 2)
    if rows == 1:
        return np.array([inf, float(np.min(out_of_base + along + home))])
    link = pass_links(fastest, rows, instance.avoid_diagonals)
    to_next = link.min(axis=(2, 3))                               # (R, 2): cheapest leg on to a row
    from_previous = link.min(axis=(0, 1))                         # (R, 2): cheapest leg in from a row
    exits = _work(along + to_next, along + home, out_of_base.min(axis=1))
    entries = _work(along + from_previous, along + out_of_base, home.min(axis=1))
    bounds = np.maximum(exits, entries)
    bounds[0] = inf
    return bounds


def flight_lower_bound(instance: RoutingInstance, launched: int) -> float:
    """F(m): total flight any ``launched`` tours covering every row need, at least (see above)."""
    rows = row_count(instance.node_count)
    return inf if launched > rows else float(flight_lower_bounds(instance)[launched])


def _work(onward: np.ndarray, terminal: np.ndarray, base_legs: np.ndarray) -> np.ndarray:
    """Σ_r g_r + (m smallest h_r − g_r) + (m smallest base legs) for m = 0 … R, g and h minimised
    over o."""
    g, h = onward.min(axis=1), terminal.min(axis=1)
    return float(g.sum()) + _smallest_sums(h - g) + _smallest_sums(base_legs)


def sortie_lower_bound(instance: RoutingInstance, slot: int) -> float:
    """s_k: the least flight of any tour of ``slot`` that flies at least one row."""
    own = np.asarray(instance.times[slot], dtype=float)
    rows = row_count(instance.node_count)
    first, last = pass_nodes(rows)
    along, out_of_base, home = own[first, last], own[BASE_NODE, first], own[last, BASE_NODE]
    alone = float(np.min(out_of_base + along + home))
    if rows == 1:
        return alone
    between = float(pass_links(own, rows, instance.avoid_diagonals).min())
    return min(alone, float(np.min(out_of_base + along)) + between + float(np.min(along + home)))


def count_bounds(instance: RoutingInstance) -> list[float]:
    """[B(1), …, B(M)]: the lower bound on V when exactly UAVs 1 … m launch (inf: impossible)."""
    delays = instance.takeoff_delays
    batteries = np.asarray(instance.batteries, dtype=float)
    sorties = np.array([sortie_lower_bound(instance, k) for k in range(instance.slot_count)])
    least = [least_flights(instance, k) for k in range(instance.slot_count)]
    rows = row_count(instance.node_count)
    interval = counted_interval(instance.landing_interval_s)
    bounds = []
    for m in range(1, instance.slot_count + 1):
        d, battery, sortie = delays[:m], batteries[:m], sorties[:m]
        if np.any(sortie > battery):
            bounds.append(inf)
            continue
        level = float(np.max(d + sortie + offsets_against(d + sortie, interval)))
        fluid = _water_level(d + offsets_against(d + battery, interval), battery, level,
                             flight_lower_bound(instance, m))
        bounds.append(max(fluid, _row_count_level(d, battery, least[:m], rows)))
    return bounds


def least_flights(instance: RoutingInstance, slot: int) -> np.ndarray:
    """φ_k(n) for n = 1 … R: the least flight of a tour of ``slot`` with n rows (see above),
    raised with eqs. 13–14 by the side on which a tour of n rows must come home."""
    own = np.asarray(instance.times[slot], dtype=float)
    rows = row_count(instance.node_count)
    first, last = pass_nodes(rows)
    along, out_of_base, home = own[first, last], own[BASE_NODE, first], own[last, BASE_NODE]
    ends = float(out_of_base.min()) + float((along + home).min())
    if rows == 1:
        return np.array([ends])
    link = pass_links(own, rows, instance.avoid_diagonals).min(axis=(2, 3))      # (R, 2)
    onward = np.sort((along + link).min(axis=1))
    least = ends + np.concatenate(([0.0], np.cumsum(onward[:rows - 1])))
    if instance.avoid_diagonals:
        least = np.maximum(least, _by_side(along, out_of_base, home, link, rows))
    return least


def _by_side(along, out_of_base, home, link, rows: int) -> np.ndarray:
    """φ_k(n) from the sides, with eqs. 13–14: the passes of a tour alternate direction, so a
    tour of n rows entered on one side (the rows' ``start`` or ``end`` side) comes home from the
    other side when n is odd and from the same side when n is even. Its flight is at least
    (the least such pair of base legs) + (the n shortest rows) + (the n − 1 least legs on)."""
    out_side = out_of_base.min(axis=0)            # [start side, end side]: least leg base → side
    home_side = home[:, ::-1].min(axis=0)         # least leg side → base (pass o = 1 ends on the start side)
    same = min(out_side[0] + home_side[0], out_side[1] + home_side[1])
    other = min(out_side[0] + home_side[1], out_side[1] + home_side[0])
    count = np.arange(1, rows + 1)
    legs = np.where(count % 2 == 1, other, same)
    rows_part = np.cumsum(np.sort(along.min(axis=1)))
    links_part = np.concatenate(([0.0], np.cumsum(np.sort(link.min(axis=1))[:rows - 1])))
    return legs + rows_part + links_part


def _row_count_level(delays: np.ndarray, batteries: np.ndarray, least: list[np.ndarray], rows: int) -> float:
    """Least max_k (d_k + φ_k(n_k)) over row counts n_k ≥ 1 adding up to R with φ_k(n_k) ≤ L_k
    (a dynamic programme over the UAVs; φ_k need not grow with n)."""
    best = np.full(rows + 1, np.inf)
    best[0] = 0.0
    for delay, battery, flights in zip(delays, batteries, least):
        land = np.where(flights <= battery * (1 + ROUNDING), delay + flights, np.inf)   # land[n - 1]
        nxt = np.full(rows + 1, np.inf)
        for j in range(1, rows + 1):
            nxt[j] = np.min(np.maximum(best[j - 1::-1][:j], land[:j]))
        best = nxt
    return float(best[rows])


def _water_level(delays: np.ndarray, batteries: np.ndarray, level: float, work: float) -> float:
    """Least v ≥ ``level`` with Σ min(L_k, v − d_k) ≥ work; inf when none exists."""
    if not isfinite(work) or batteries.sum() < work:
        return inf

    def capacity(v: float) -> float:
        return float(np.minimum(batteries, v - delays).sum())

    if capacity(level) >= work:
        return level
    # capacity is piecewise linear, its slope the number of UAVs not yet at their battery
    for corner in sorted(float(c) for c in delays + batteries if c > level):
        if capacity(corner) >= work:
            break
        level = corner
    active = (delays + batteries) > level
    return level + (work - capacity(level)) / max(int(active.sum()), 1)


def mission_lower_bound(instance: RoutingInstance) -> float:
    """min over the allowed m (the forced one, else 1 … M) of B(m); inf if no m can work."""
    bounds = count_bounds(instance)
    if instance.uav_count is not None:
        return bounds[instance.uav_count - 1]
    return min(bounds)
