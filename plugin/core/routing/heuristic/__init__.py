"""A fast plan for the routing problem of §3.2: balanced blocks of rows, then local search.

Pure Python and numpy, seconds at 100 rows × 10 UAVs. It is the warm start and the upper
bound of the MILPs, and the plan returned when a MILP finds nothing within its time limit.

A route is a sequence of rows (0-based positions in the instance's row order, which is the
sweep order); the direction of each row is not stored but chosen optimally for the sequence
by a two-state dynamic programme (forward = start → end, reversed = end → start). With
``avoid_diagonals`` (eqs. 13–14) a row flown forward ends on the ``end`` side, so the next row
is entered from its ``end``: consecutive rows alternate direction, and the programme only
links passes that alternate. Route times follow eq. 6 (setup delay d_k plus Σ C_ij/V^k),
batteries eq. 8, and UAV k launches only if UAV k − 1 does, as in :mod:`.milp`.

1. Construction: every split of a row order into m contiguous blocks, one per launched
   UAV, for every m ≤ M (or the forced m), by dynamic programming on "first j rows covered,
   so many UAVs of each operator batch used" minimising the latest landing (which batch flies
   which block is free: the last batch, launched latest, takes the rows nearest the base,
   wherever they are in the order). Two orders are cut, the sweep order and a nearest-row
   chain (in concave areas the sweep alternates between the pieces of a sweep line, the chain
   follows one piece); the search starts from the better split of the best m, or from a
   best-fit insertion when no block split fits the batteries.
2. Local search on the true times, each accepted move lowering the larger of the two landing
   times it changes (or, at equal larger one, their sum), so the sorted vector of landing
   times falls lexicographically and the search ends: relocate a block of 1–3 rows to another
   route (or to the next UAV, launching it), swap one or two rows between routes, exchange the tails
   of two routes of identical UAVs, or-opt and 2-opt inside a route (direction flips come free
   with every evaluation). Moves between routes only create legs between near rows (a
   granular neighbourhood), and a pair of routes found without an improving move is not
   searched again until one of them changes. When a route flies (nearly) its whole battery,
   the plan is then compacted: moves between any two routes that lower their total flight,
   no landing rising to the latest one, so that the next descent finds room for the latest
   routes' rows (with tight batteries the mission time is a packing of the batteries, and
   spare flight anywhere is what lowers it). Then ruin and recreate (take 2–8 neighbouring
   rows out, often around the latest route, and put them back one by one or in pairs where
   they add the least flight without landing after the best plan's mission time; descend
   again; threshold acceptance) while time allows.
3. Batteries too tight for any block split and for best-fit insertion: the best split without
   batteries is repaired by the same local search with a heavy price on every second of
   flight over a battery, until every battery holds.
"""
from __future__ import annotations

import random
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..graph import BASE_NODE, end_node, row_count, start_node
from ..instance import RoutingInstance

_INF = float("inf")
_EPS = 1e-9
_SEGMENT_LENGTHS = (1, 2, 3)
_SWAP_LENGTHS = (1, 2)
_REPAIR_PENALTY = 1e6
_STALE_ROUNDS = 3
"""Ruin-and-recreate rounds without gain, per row, before the search stops early."""
_THRESHOLD = 0.003
"""Ruin and recreate goes on from plans whose latest landing is at most 0.3 % above the best."""
_SOURCES = 3
"""Routes, latest landing first, that moves between routes start from (moves among the earlier
ones only shorten routes that do not set the mission time)."""
_NEAR = 10
"""Rows counted as near a row: moves between routes only create legs between near rows."""
_MAX_BATCH_STATES = 4096
"""Largest number of (UAVs used per batch) states of :func:`_batch_splits`."""
_BOUND_SHARE = 0.98
"""A route flying this share of its battery or more is battery-bound (:meth:`_Search.compact`)."""
_CEILING_MARGIN = 0.005
"""While compacting, no landing may rise within this share of the latest one (more routes
landing together at the mission time would leave the next descent unable to lower it)."""


def _never() -> bool:
    return False


class _Times:
    """The instance's travel times regrouped by row pass, as nested lists (fast to index).

    Pass (r, o): row r (0-based) flown forward (o = 0, start → end) or reversed (o = 1).
    ``enter[k][r][o]`` base → first node of the pass, ``back[k][r][o]`` last node → base,
    ``row[k][r][o]`` along the row, ``link[k][r][o][q][p]`` from pass (r, o) to pass (q, p).
    Slots with equal times share one set of lists (``group[k]``).
    """

    def __init__(self, instance: RoutingInstance):
        times = np.asarray(instance.times, dtype=float)
        rows = row_count(instance.node_count)
        starts = np.array([start_node(r) for r in range(1, rows + 1)])
        ends = np.array([end_node(r) for r in range(1, rows + 1)])
        first = np.stack([starts, ends], axis=1)          # (R, 2): entry node of each pass
        last = np.stack([ends, starts], axis=1)           # (R, 2): exit node of each pass
        self.rows = rows
        self.group: list[int] = []
        self.enter, self.back, self.row, self.link = [], [], [], []
        seen: list[np.ndarray] = []
        for k in range(times.shape[0]):
            same = next((g for g, other in enumerate(seen) if np.array_equal(other, times[k])), None)
            if same is not None:
                self.group.append(same)
                continue
            own = times[k]
            seen.append(own)
            self.group.append(len(seen) - 1)
            self.enter.append(own[BASE_NODE, first].tolist())
            self.back.append(own[last, BASE_NODE].tolist())
            self.row.append(own[first, last].tolist())
            self.link.append(own[last[:, :, None, None], first[None, None, :, :]].tolist())
        self.alternate = bool(instance.avoid_diagonals)
        """Whether consecutive rows alternate direction (eqs. 13–14)."""
        self.closeness = np.array(self.link[0]).min(axis=(1, 3))
        """(R, R): the least leg from row to row at the first UAV's times (inf on the diagonal)."""
        np.fill_diagonal(self.closeness, np.inf)
        self.nearest = np.argsort(self.closeness, axis=1)[:, :_NEAR].tolist()
        """The rows nearest each row."""
        self.near = [frozenset(row) for row in self.nearest]

    @property
    def after(self) -> tuple[tuple[int, ...], tuple[int, ...]]:
        """Directions the next row may take after a row flown in direction o."""
        return ((1,), (0,)) if self.alternate else ((0, 1), (0, 1))


State = tuple[float, float]
"""Least time so far with the current row flown forward / reversed."""


def _arrive(alternate: bool, s0: float, s1: float, from0: list, from1: list) -> State:
    """Least time into the next row in each direction, from a row left in state (s0, s1):
    ``from0[p]`` / ``from1[p]`` is the leg to the next row's pass p after a pass 0 / 1
    (with ``alternate``, eqs. 13–14, a pass 0 is only followed by a pass 1 and vice versa)."""
    if alternate:
        return s1 + from1[0], s0 + from0[1]
    return min(s0 + from0[0], s1 + from1[0]), min(s0 + from0[1], s1 + from1[1])


def _depart(alternate: bool, to0: list, to1: list, n0: float, n1: float) -> State:
    """Least time from the end of a row in each direction o through the next row, whose
    suffix state is (n0, n1): ``to0[p]`` / ``to1[p]`` the leg from pass 0 / 1 to its pass p."""
    if alternate:
        return to0[1] + n1, to1[0] + n0
    return min(to0[0] + n0, to0[1] + n1), min(to1[0] + n0, to1[1] + n1)


class _Routes:
    """Route times and the partial sums that make a move's time cost O(1)."""

    def __init__(self, instance: RoutingInstance, times: _Times):
        self.times = times
        self.delays = [float(d) for d in instance.setup_delays]
        self.batteries = [float(b) for b in instance.batteries]
        self.batches = instance.interchangeable_batches()
        self.penalty = 0.0
        """When > 0, batteries may be exceeded at this many seconds of landing time per second
        over (the repair phase); 0: every battery is a hard limit."""

    # --- dynamic programme over directions -------------------------------------------------
    def prefix(self, k: int, seq: list[int]) -> list[State]:
        """P[i][o]: base → rows seq[0..i], row i in direction o, its row time included."""
        g = self.times.group[k]
        enter, row, link, alternate = self.times.enter[g], self.times.row[g], self.times.link[g], self.times.alternate
        if not seq:
            return []
        r = seq[0]
        s0, s1 = enter[r][0] + row[r][0], enter[r][1] + row[r][1]
        out: list[State] = [(s0, s1)]
        for q, r in zip(seq, seq[1:]):
            a0, a1 = _arrive(alternate, s0, s1, link[q][0][r], link[q][1][r])
            s0, s1 = a0 + row[r][0], a1 + row[r][1]
            out.append((s0, s1))
        return out

    def suffix(self, k: int, seq: list[int]) -> list[State]:
        """S[i][o]: rows seq[i..] → base, row i in direction o, its row time included."""
        g = self.times.group[k]
        back, row, link, alternate = self.times.back[g], self.times.row[g], self.times.link[g], self.times.alternate
        if not seq:
            return []
        r = seq[-1]
        n0, n1 = row[r][0] + back[r][0], row[r][1] + back[r][1]
        out: list[State] = [(n0, n1)]
        for i in range(len(seq) - 2, -1, -1):
            r = seq[i]
            d0, d1 = _depart(alternate, link[r][0][seq[i + 1]], link[r][1][seq[i + 1]], n0, n1)
            n0, n1 = row[r][0] + d0, row[r][1] + d1
            out.append((n0, n1))
        out.reverse()
        return out

    def segment(self, k: int, seq: list[int]) -> tuple[tuple[float, float], tuple[float, float]]:
        """M[a][b]: fly ``seq`` with its first row in direction a and its last in direction b."""
        g = self.times.group[k]
        row, link, alternate = self.times.row[g], self.times.link[g], self.times.alternate
        first = row[seq[0]]
        matrix = [(first[0], _INF), (_INF, first[1])]
        for q, r in zip(seq, seq[1:]):
            from0, from1, along = link[q][0][r], link[q][1][r], row[r]
            for a in (0, 1):
                a0, a1 = _arrive(alternate, *matrix[a], from0, from1)
                matrix[a] = (a0 + along[0], a1 + along[1])
        return matrix[0], matrix[1]

    def join(self, k: int, left, middle, right) -> float:
        """Flight time of ``left`` + ``middle`` + ``right``.

        ``left`` is (last row, prefix state) or None (start at the base); ``right`` is (first
        row, suffix state) or None (end at the base); ``middle`` is (first row, last row,
        segment matrix) or None. An empty route flies 0.
        """
        g = self.times.group[k]
        enter, back, link, alternate = self.times.enter[g], self.times.back[g], self.times.link[g], self.times.alternate
        if middle is None:
            if left is None and right is None:
                return 0.0
            if left is None:
                q, (n0, n1) = right
                return min(enter[q][0] + n0, enter[q][1] + n1)
            r, (s0, s1) = left
            if right is None:
                return min(s0 + back[r][0], s1 + back[r][1])
            q, (n0, n1) = right
            a0, a1 = _arrive(alternate, s0, s1, link[r][0][q], link[r][1][q])
            return min(a0 + n0, a1 + n1)
        first, last, (m0, m1) = middle
        if left is None:
            i0, i1 = enter[first]
        else:
            r, (s0, s1) = left
            i0, i1 = _arrive(alternate, s0, s1, link[r][0][first], link[r][1][first])
        if right is None:
            o0, o1 = back[last]
        else:
            q, (n0, n1) = right
            o0, o1 = _depart(alternate, link[last][0][q], link[last][1][q], n0, n1)
        return min(i0 + m0[0] + o0, i0 + m0[1] + o1, i1 + m1[0] + o0, i1 + m1[1] + o1)

    def flight(self, k: int, seq: list[int]) -> float:
        return self.join(k, None, None, (seq[0], self.suffix(k, seq)[0])) if seq else 0.0

    def land(self, k: int, flight: float, seq: list[int]) -> float:
        """T_k of eq. 6 (plus the repair penalty); 0 for a UAV that stays home."""
        if not seq:
            return 0.0
        return self.delays[k] + flight + self.penalty * max(0.0, flight - self.batteries[k])

    def fits(self, k: int, flight: float) -> bool:
        return self.penalty > 0 or self.within_battery(k, flight)

    def within_battery(self, k: int, flight: float) -> bool:
        return flight <= self.batteries[k] * (1 + _EPS)

    def tour(self, k: int, seq: list[int]) -> tuple[int, ...]:
        """The node tour of ``seq`` for slot k with its best directions (milp numbering)."""
        if not seq:
            return ()
        prefix = self.prefix(k, seq)
        g = self.times.group[k]
        back, link, after = self.times.back[g], self.times.link[g], self.times.after
        o = min((0, 1), key=lambda d: prefix[-1][d] + back[seq[-1]][d])
        directions = [o]
        for i in range(len(seq) - 1, 0, -1):
            r, q = seq[i], seq[i - 1]
            o = min((d for d in (0, 1) if directions[-1] in after[d]),
                    key=lambda d: prefix[i - 1][d] + link[q][d][r][directions[-1]])
            directions.append(o)
        directions.reverse()
        nodes = [BASE_NODE]
        for r, o in zip(seq, directions):
            s, e = start_node(r + 1), end_node(r + 1)
            nodes.extend((s, e) if o == 0 else (e, s))
        return (*nodes, BASE_NODE)


@dataclass
class _Route:
    seq: list[int]
    prefix: list[State]
    suffix: list[State]
    flight: float
    land: float


class _Search:
    """Local search over the routes of slots 0 … M − 1 (see the module docstring)."""

    def __init__(self, routes: _Routes, slots: int, forced: int | None, deadline: float,
                 is_canceled: Callable[[], bool]):
        self.r = routes
        self.slots = slots
        self.forced = forced
        self.deadline = deadline
        self.is_canceled = is_canceled
        self.plan: list[_Route] = []
        self.settled: set[tuple[int, tuple[int, ...], int, tuple[int, ...], float | None]] = set()
        """(a, rows of a, b, rows of b, ceiling) known to have no improving move out of a involving b:
        a move's value depends on those two routes only, so the pair stays settled."""
        self.tight: set[tuple[int, tuple[int, ...]]] = set()
        """(times group, rows) of routes no or-opt or 2-opt move shortens."""
        self.ceiling: float | None = None
        """While compacting (:meth:`compact`): the latest landing any route may reach; moves then
        need only lower the sum of the two landing times."""

    def load(self, seqs: list[list[int]]) -> None:
        self.plan = [self.make(k, seq) for k, seq in enumerate(seqs)]

    def make(self, k: int, seq: list[int]) -> _Route:
        prefix, suffix = self.r.prefix(k, seq), self.r.suffix(k, seq)
        flight = self.r.join(k, None, None, (seq[0], suffix[0])) if seq else 0.0
        return _Route(seq, prefix, suffix, flight, self.r.land(k, flight, seq))

    def out_of_time(self) -> bool:
        return self.is_canceled() or time.monotonic() > self.deadline

    def key(self) -> tuple[float, float]:
        lands = [route.land for route in self.plan]
        return max(lands), sum(lands)

    def launched(self) -> int:
        return sum(1 for route in self.plan if route.seq)

    # --- moves -------------------------------------------------------------------------------
    @staticmethod
    def _better(new: tuple[float, float], old: tuple[float, float]) -> bool:
        if new[0] < old[0] - _EPS * max(1.0, old[0]):
            return True
        return new[0] <= old[0] + _EPS * max(1.0, old[0]) and new[1] < old[1] - 1e-7 * max(1.0, old[1])

    def _pair(self, a: int, fa: float, sa: list[int], b: int, fb: float, sb: list[int]):
        """(max, sum) of the two landing times after a move, None if a battery breaks."""
        if not (self.r.fits(a, fa) and self.r.fits(b, fb)):
            return None
        la, lb = self.r.land(a, fa, sa), self.r.land(b, fb, sb)
        if self.ceiling is None:
            return max(la, lb), la + lb
        if not sa or not sb or max(la, lb) > self.ceiling:
            return None
        return 0.0, la + lb

    @staticmethod
    def _left(route: _Route, i: int):
        return (route.seq[i - 1], route.prefix[i - 1]) if i > 0 else None

    @staticmethod
    def _right(route: _Route, i: int):
        return (route.seq[i], route.suffix[i]) if i < len(route.seq) else None

    def _targets(self, a: int) -> list[int]:
        """Slots a move from route a may go to: the other launched ones and the next one."""
        launched = [k for k, route in enumerate(self.plan) if route.seq and k != a]
        count = self.launched()
        if self.forced is None and count < self.slots:
            launched.append(count)
        return launched

    def removals(self, a: int) -> list[tuple[list[int], list[int], float]]:
        """(block, rest, flight of the rest) for every block of 1–3 consecutive rows of route a."""
        ra = self.plan[a]
        n, out = len(ra.seq), []
        for length in _SEGMENT_LENGTHS:
            for i in range(n - length + 1):
                rest = ra.seq[:i] + ra.seq[i + length:]
                if not rest and self.forced is not None:
                    continue
                out.append((ra.seq[i:i + length], rest,
                            self.r.join(a, self._left(ra, i), None, self._right(ra, i + length))))
        return out

    def relocations(self, a: int, b: int, removals):
        """Move a block of 1–3 consecutive rows of route a, in either order, into route b."""
        rb, near = self.plan[b], self.r.times.near
        for block, rest, fa in removals:
            close = near[block[0]] | near[block[-1]]
            spots = [g for g in range(len(rb.seq) + 1)
                     if not rb.seq or (g > 0 and rb.seq[g - 1] in close) or (g < len(rb.seq) and rb.seq[g] in close)]
            if not spots:
                continue
            for piece in ((block, block[::-1]) if len(block) > 1 else (block,)):
                middle = (piece[0], piece[-1], self.r.segment(b, piece))
                for g in spots:
                    fb = self.r.join(b, self._left(rb, g), middle, self._right(rb, g))
                    yield (a, fa, rest, b, fb, rb.seq[:g] + piece + rb.seq[g:])

    def swaps(self, a: int, b: int):
        """Exchange a block of :data:`_SWAP_LENGTHS` rows of route a with an equally long block
        of near rows of route b, each put in in its better order (equal counts keep both
        routes' parity, which matters with eqs. 13–14)."""
        ra, rb, near = self.plan[a], self.plan[b], self.r.times.near
        for length in _SWAP_LENGTHS:
            for i in range(len(ra.seq) - length + 1):
                x = ra.seq[i:i + length]
                for j in range(len(rb.seq) - length + 1):
                    y = rb.seq[j:j + length]
                    if y[0] not in near[x[0]] and y[-1] not in near[x[-1]]:
                        continue
                    fa, ya = self._best_piece(a, ra, i, i + length, y)
                    fb, xb = self._best_piece(b, rb, j, j + length, x)
                    yield (a, fa, ra.seq[:i] + ya + ra.seq[i + length:], b, fb, rb.seq[:j] + xb + rb.seq[j + length:])

    def _best_piece(self, k: int, route: _Route, i: int, j: int, piece: list[int]) -> tuple[float, list[int]]:
        """Flight of route k with rows i … j − 1 replaced by ``piece`` in its better order."""
        options = (piece, piece[::-1]) if len(piece) > 1 else (piece,)
        return min(((self.r.join(k, self._left(route, i), (p[0], p[-1], self.r.segment(k, p)), self._right(route, j)), p)
                    for p in options), key=lambda item: item[0])

    def tail_exchanges(self, a: int, b: int):
        """Route a keeps its first i rows and takes route b's rows from j on, and vice versa
        (only between UAVs with identical travel times, whose partial sums are exchangeable)."""
        ra, rb, near = self.plan[a], self.plan[b], self.r.times.near
        if self.r.times.group[a] != self.r.times.group[b]:
            return
        for i in range(len(ra.seq) + 1):
            for j in range(len(rb.seq) + 1):
                sa, sb = ra.seq[:i] + rb.seq[j:], rb.seq[:j] + ra.seq[i:]
                if (not sa or not sb) and self.forced is not None:
                    continue
                if 0 < i and j < len(rb.seq) and rb.seq[j] not in near[ra.seq[i - 1]] \
                        and 0 < j and i < len(ra.seq) and ra.seq[i] not in near[rb.seq[j - 1]]:
                    continue
                fa = self.r.join(a, self._left(ra, i), None, self._right(rb, j))
                fb = self.r.join(b, self._left(rb, j), None, self._right(ra, i))
                yield (a, fa, sa, b, fb, sb)

    def _best_between(self, a: int, b: int, removals):
        """The best move out of route a involving route b that lowers their (max, sum) of
        landing times (while compacting: their sum, below the ceiling), or None; pairs of routes
        already found without one are skipped."""
        ra, rb = self.plan[a], self.plan[b]
        pair = (a, tuple(ra.seq), b, tuple(rb.seq), self.ceiling)
        if pair in self.settled:
            return None
        old = (max(ra.land, rb.land) if self.ceiling is None else 0.0, ra.land + rb.land)
        moves = [self.relocations(a, b, removals)]
        if rb.seq:
            moves += [self.swaps(a, b), self.tail_exchanges(a, b)]
        best, best_key = None, None
        for generator in moves:
            for move in generator:
                key = self._pair(*move)
                if key is not None and self._better(key, old) and (best_key is None or self._better(key, best_key)):
                    best, best_key = move, key
        if best is None and not self.out_of_time():
            self.settled.add(pair)
        return None if best is None else (best_key, best)

    def between_routes(self) -> bool:
        """Apply the best improving move out of the latest-landing route, else out of the next
        latest, up to the :data:`_SOURCES` latest (any route while compacting); True if one was applied."""
        order = sorted((k for k, route in enumerate(self.plan) if route.seq), key=lambda k: -self.plan[k].land)
        if self.ceiling is None:
            order = order[:_SOURCES]
        for a in order:
            removals = self.removals(a)
            best = None
            for b in self._targets(a):
                found = self._best_between(a, b, removals)
                if found is not None and (best is None or self._better(found[0], best[0])):
                    best = found
                if self.out_of_time():
                    break
            if best is not None and self._apply(best[1]):
                return True
            if self.out_of_time():
                return False
        return False

    def _apply(self, move) -> bool:
        a, _, sa, b, _, sb = move
        seqs = [route.seq for route in self.plan]
        seqs[a], seqs[b] = sa, sb
        if not sa or not sb:  # a UAV stays home: the later ones launch earlier (compact the slots)
            flown = [seq for seq in seqs if seq]
            seqs = flown + [[] for _ in range(self.slots - len(flown))]
            old = self.key()
            trial = [self.make(k, seq) for k, seq in enumerate(seqs)]
            if not all(self.r.fits(k, route.flight) for k, route in enumerate(trial)):
                return False
            lands = [route.land for route in trial]
            if not self._better((max(lands), sum(lands)), old):
                return False
            self.plan = trial
            return True
        self.plan[a], self.plan[b] = self.make(a, sa), self.make(b, sb)
        return True

    def within_routes(self) -> bool:
        """Or-opt (move a block of 1–3 rows elsewhere in its route) and 2-opt (reverse a stretch)."""
        improved = False
        for k, route in enumerate(self.plan):
            while route.seq and not self.out_of_time():
                known = (self.r.times.group[k], tuple(route.seq))
                if known in self.tight:
                    break
                better = self._or_opt(k, route) or self._two_opt(k, route)
                if better is None:
                    if not self.out_of_time():
                        self.tight.add(known)
                    break
                route = self.plan[k] = self.make(k, better)
                improved = True
        return improved

    def _or_opt(self, k: int, route: _Route) -> list[int] | None:
        seq, n = route.seq, len(route.seq)
        for length in _SEGMENT_LENGTHS:
            for i in range(n - length + 1):
                block, rest = seq[i:i + length], seq[:i] + seq[i + length:]
                if not rest:
                    continue
                prefix, suffix = self.r.prefix(k, rest), self.r.suffix(k, rest)
                for piece in ((block, block[::-1]) if length > 1 else (block,)):
                    middle = (piece[0], piece[-1], self.r.segment(k, piece))
                    for g in range(len(rest) + 1):
                        left = (rest[g - 1], prefix[g - 1]) if g > 0 else None
                        right = (rest[g], suffix[g]) if g < len(rest) else None
                        if self.r.join(k, left, middle, right) < route.flight - _EPS * max(1.0, route.flight):
                            return rest[:g] + piece + rest[g:]
        return None

    def _two_opt(self, k: int, route: _Route) -> list[int] | None:
        seq, n = route.seq, len(route.seq)
        for i in range(n - 1):
            for j in range(i + 1, n):
                piece = seq[i:j + 1][::-1]
                middle = (piece[0], piece[-1], self.r.segment(k, piece))
                if self.r.join(k, self._left(route, i), middle, self._right(route, j + 1)) \
                        < route.flight - _EPS * max(1.0, route.flight):
                    return seq[:i] + piece + seq[j + 1:]
        return None

    def descend(self) -> None:
        """Local search to a local optimum, then :meth:`compact` and again while that gains."""
        while not self.out_of_time():
            self._descend_once()
            before = self.key()
            if not self.compact():
                return
            self._descend_once()
            if not self._better(self.key(), before):
                return

    def _descend_once(self) -> None:
        while not self.out_of_time():
            inside = self.within_routes()
            if not self.between_routes() and not inside:
                return

    def compact(self) -> bool:
        """Lower the total flight without any landing passing the latest one (moves between any
        two routes; none empties a route): slack for the next descent to take rows from the
        latest routes into. True if it lowered the total."""
        if not any(route.flight >= _BOUND_SHARE * self.r.batteries[k] for k, route in enumerate(self.plan)):
            return False
        self.ceiling = self.key()[0] * (1 - _CEILING_MARGIN)
        moved = False
        try:
            while not self.out_of_time() and self.between_routes():
                moved = True
        finally:
            self.ceiling = None
        return moved

    def feasible(self) -> bool:
        return all(self.r.within_battery(k, route.flight) for k, route in enumerate(self.plan))

    def run(self, rng: random.Random, until_feasible: bool = False, target: float = 0.0,
            on_best: Callable[[float], None] = lambda _: None) -> None:
        """Descend, then ruin and recreate: take 2–8 neighbouring rows out of their routes
        (:meth:`_ruined`), put them back (:meth:`_pieces`, :meth:`_reinsert`), descend again; go on from the
        result if its latest landing is within :data:`_THRESHOLD` of the best one (a threshold
        acceptance that lets the search leave a local optimum), and keep the best plan seen.
        Stops at the deadline, after :data:`_STALE_ROUNDS` rounds per row without a new best,
        when the latest landing reaches ``target`` (a proven bound), or, with
        ``until_feasible``, once every battery holds. ``on_best`` hears each new best latest
        landing."""
        self.descend()
        rows = self.r.times.rows
        best, best_key = [route.seq for route in self.plan], self.key()
        on_best(best_key[0])
        stale = 0
        while not self.out_of_time() and rows > 1 and stale < _STALE_ROUNDS * rows:
            if (until_feasible and self.feasible()) or best_key[0] <= target * (1 + _EPS):
                break
            stale += 1
            saved = [route.seq for route in self.plan]
            taken = self._ruined(rng)
            seqs = [[r for r in seq if r not in taken] for seq in saved]
            if self.forced is not None and sum(1 for seq in seqs if seq) < self.forced:
                continue
            flown = [seq for seq in seqs if seq]
            self.load(flown + [[] for _ in range(self.slots - len(flown))])
            if not all(self._reinsert(piece, best_key[0]) for piece in self._pieces(taken, rng)):
                self.load(saved)
                continue
            self.descend()
            key = self.key()
            if self._better(key, best_key):
                best, best_key, stale = [route.seq for route in self.plan], key, 0
                on_best(key[0])
            elif key[0] > best_key[0] * (1 + _THRESHOLD):
                self.load(saved)
        self.load(best)

    def _ruined(self, rng: random.Random) -> set[int]:
        """2–8 rows to take out: a stretch of the sweep order, or a row and its nearest rows,
        from a row of the latest-landing route half the time (only its landing sets the
        mission time), else from any row."""
        rows, size = self.r.times.rows, rng.randint(2, 8)
        if rng.random() < 0.5:
            seed = rng.choice(max(self.plan, key=lambda route: route.land).seq)
        else:
            seed = rng.randrange(rows)
        if rng.random() < 0.5:
            return set(range(seed, min(rows, seed + size)))
        return {seed, *self.r.times.nearest[seed][:size - 1]}

    @staticmethod
    def _pieces(taken: set[int], rng: random.Random) -> list[list[int]]:
        """The rows taken out, to put back one by one or, half the time, as pairs of rows
        neighbouring in the sweep (a route keeps its parity: with eqs. 13–14 a route of an odd
        number of rows ends on the far side), in random order."""
        order = sorted(taken)
        if rng.random() < 0.5:
            pieces = [[r] for r in order]
        else:
            pieces = [order[i:i + 2] for i in range(0, len(order), 2)]
        rng.shuffle(pieces)
        return pieces

    def _reinsert(self, piece: list[int], ceiling: float) -> bool:
        """Put ``piece`` (rows, in either order) where it adds the least flight among the places
        that keep the route's landing below ``ceiling``, else where the landing is least (a new
        UAV if allowed)."""
        best = None
        for b in self._targets(-1):
            rb = self.plan[b]
            for rows in ((piece, piece[::-1]) if len(piece) > 1 else (piece,)):
                middle = (rows[0], rows[-1], self.r.segment(b, rows))
                for g in range(len(rb.seq) + 1):
                    flight = self.r.join(b, self._left(rb, g), middle, self._right(rb, g))
                    seq = rb.seq[:g] + rows + rb.seq[g:]
                    if self.r.fits(b, flight):
                        land = self.r.land(b, flight, seq)
                        value = (0, flight - rb.flight) if land < ceiling else (1, land)
                        if best is None or value < best[0]:
                            best = (value, b, seq)
        if best is None:
            return False
        self.plan[best[1]] = self.make(best[1], best[2])
        return True


def _block_splits(routes: _Routes, slots: int, order: list[int], batteries: bool = True) -> tuple[np.ndarray, dict]:
    """best[k, j]: least latest landing when UAVs 1 … k fly the first j rows of ``order`` in k
    contiguous non-empty blocks, UAV k the k-th block; ``cut[k, j]`` where the k-th block starts."""
    length = len(order)
    best = np.full((slots + 1, length + 1), np.inf)
    best[0, 0] = 0.0
    cut: dict[tuple[int, int], int] = {}
    flights: dict[int, np.ndarray] = {}
    for k in range(1, slots + 1):
        g = routes.times.group[k - 1]
        if g not in flights:
            flights[g] = _block_flights(routes, k - 1, order)
        flight = flights[g]                                 # flight[i, j]: rows i … j of the order, one UAV
        land = routes.delays[k - 1] + flight
        if batteries:
            land[flight > routes.batteries[k - 1] * (1 + _EPS)] = np.inf
        for j in range(1, length + 1):
            candidates = np.maximum(best[k - 1, :j], land[:j, j - 1])
            i = int(np.argmin(candidates))
            if np.isfinite(candidates[i]):
                best[k, j], cut[k, j] = candidates[i], i
    return best, cut


def _batch_splits(routes: _Routes, slots: int, order: list[int],
                  batteries: bool = True) -> dict[int, tuple[float, list[list[int]]]] | None:
    """Per number m of launched UAVs, the least latest landing of ``order`` cut into m
    contiguous blocks, each flown by a UAV of any batch (the first m slots launch; which
    batch flies which block is free, unlike :func:`_block_splits`), with the blocks per slot.
    A dynamic programme over (UAVs used per batch, rows covered); None when those states
    exceed :data:`_MAX_BATCH_STATES`."""
    batches = routes.batches
    sizes = [len(b) for b in batches]
    radix = np.cumprod([1] + [n + 1 for n in sizes[:-1]]).tolist()
    count = int(np.prod([n + 1 for n in sizes]))
    if count > _MAX_BATCH_STATES:
        return None
    n = len(order)
    flights: dict[int, np.ndarray] = {}
    lands = []
    for batch in batches:
        g = routes.times.group[batch[0]]
        if g not in flights:
            flights[g] = _block_flights(routes, batch[0], order)
        land = np.full((n + 1, n + 1), np.inf)
        land[:n, 1:] = routes.delays[batch[0]] + flights[g]       # land[i, j]: rows i … j − 1
        if batteries:
            land[:n, 1:][flights[g] > routes.batteries[batch[0]] * (1 + _EPS)] = np.inf
        lands.append(land)
    best = np.full((count, n + 1), np.inf)
    best[0, 0] = 0.0
    came = np.full((count, n + 1), -1, dtype=np.int64)           # batch of the last block
    cut = np.zeros((count, n + 1), dtype=np.int64)
    used = [[(state // radix[c]) % (sizes[c] + 1) for c in range(len(sizes))] for state in range(count)]
    for state in sorted(range(1, count), key=lambda s_: sum(used[s_])):
        for c, u in enumerate(used[state]):
            if u == 0:
                continue
            previous = best[state - radix[c]]
            if not np.isfinite(previous).any():
                continue
            candidates = np.maximum(previous[:, None], lands[c])
            at = candidates.argmin(axis=0)
            value = candidates[at, np.arange(n + 1)]
            better = value < best[state]
            best[state][better], came[state][better], cut[state][better] = value[better], c, at[better]
    out = {}
    for m in range(1, slots + 1):
        state, left = 0, m
        for c, size in enumerate(sizes):
            state += radix[c] * min(size, left)
            left -= min(size, left)
        if left or not np.isfinite(best[state, n]):
            continue
        seqs: list[list[int]] = [[] for _ in range(slots)]
        j, here = n, state
        while j > 0:
            c, i = int(came[here, j]), int(cut[here, j])
            seqs[batches[c][used[here][c] - 1]] = order[i:j]
            here, j = here - radix[c], i
        out[m] = (float(best[state, n]), seqs)
    return out


def _block_flights(routes: _Routes, k: int, order: list[int]) -> np.ndarray:
    """(n, n) flight time of rows order[i … j] (i ≤ j) in that order for slot k, best
    directions; inf below the diagonal."""
    t = routes.times
    g = t.group[k]
    n = len(order)
    enter, back = np.array(t.enter[g])[order], np.array(t.back[g])[order]
    row = np.array(t.row[g])[order]
    link = np.array(t.link[g])
    out = np.full((n, n), np.inf)
    state = np.full((n, 2), np.inf)                        # state[i, o]: rows i … j − 1, last one in o
    for j in range(n):
        step = np.full((n, 2), np.inf)
        if j > 0:
            leg = link[order[j - 1], :, order[j], :]
            for o in (0, 1):
                for p in t.after[o]:
                    step[:, p] = np.minimum(step[:, p], state[:, o] + leg[o, p] + row[j, p])
        step[j] = enter[j] + row[j]
        state = step
        out[:, j] = np.min(state + back[j][None, :], axis=1)
    return out


def _blocks(cut: dict, m: int, order: list[int]) -> list[list[int]]:
    """The m blocks of ``order`` that ``cut`` marks."""
    seqs: list[list[int]] = [[] for _ in range(m)]
    last = len(order)
    for k in range(m, 0, -1):
        first = cut[k, last]
        seqs[k - 1] = order[first:last]
        last = first
    return seqs


def _chain(times: _Times) -> list[int]:
    """The rows as a nearest-row chain: from the row farthest from the base, each next row
    the one with the least leg from the last. Where sweep lines cross a concave area more than
    once, the sweep order alternates between the pieces; the chain follows one piece along."""
    home = [min(enter) + min(back) for enter, back in zip(times.enter[0], times.back[0])]
    here = max(range(times.rows), key=home.__getitem__)
    order, left = [here], np.ones(times.rows, dtype=bool)
    left[here] = False
    for _ in range(times.rows - 1):
        legs = np.where(left, times.closeness[here], np.inf)
        here = int(np.argmin(legs))
        order.append(here)
        left[here] = False
    return order


def _splits(routes: _Routes, slots: int, batteries: bool = True) -> dict[int, tuple[float, list[list[int]]]]:
    """Per number m of launched UAVs, the least latest landing of a row order cut into m
    contiguous blocks and the blocks per slot, the better of the sweep order and the
    :func:`_chain`: :func:`_batch_splits`, or :func:`_block_splits` when the batches are too
    many for it."""
    rows = routes.times.rows
    best: dict[int, tuple[float, list[list[int]]]] = {}
    for order in (list(range(rows)), _chain(routes.times)):
        splits = _batch_splits(routes, slots, order, batteries)
        if splits is None:
            landings, cut = _block_splits(routes, slots, order, batteries)
            splits = {m: (float(landings[m, rows]), _blocks(cut, m, order) + [[] for _ in range(slots - m)])
                      for m in range(1, min(slots, rows) + 1) if np.isfinite(landings[m, rows])}
        for m, split in splits.items():
            if m not in best or split[0] < best[m][0]:
                best[m] = split
    return best


def _best_fit(routes: _Routes, slots: int, forced: int | None) -> list[list[int]] | None:
    """Insert rows, longest first, where they raise the latest landing least within the batteries."""
    rows = routes.times.rows
    seqs: list[list[int]] = [[] for _ in range(slots)]
    lengths = [min(routes.times.row[routes.times.group[0]][r]) for r in range(rows)]
    for r in sorted(range(rows), key=lambda q: -lengths[q]):
        best = None
        launched = sum(1 for seq in seqs if seq)
        limit = forced if forced is not None else slots
        for k in range(min(launched + 1, limit)):
            for g in range(len(seqs[k]) + 1):
                trial = seqs[k][:g] + [r] + seqs[k][g:]
                flight = routes.flight(k, trial)
                if routes.fits(k, flight):
                    land = routes.land(k, flight, trial)
                    if best is None or land < best[0]:
                        best = (land, k, trial)
        if best is None:
            return None
        seqs[best[1]] = best[2]
    if forced is not None and sum(1 for seq in seqs if seq) != forced:
        return None
    return seqs


def _repaired(routes: _Routes, slots: int, forced: int | None, deadline: float,
              is_canceled: Callable[[], bool], rng: random.Random) -> list[list[int]] | None:
    """When no block split fits the batteries: the best split without batteries, then local
    search with every second over a battery costing :data:`_REPAIR_PENALTY` s of landing
    time, until all fit; None if they still do not."""
    rows = routes.times.rows
    m = forced if forced is not None else min(slots, rows)
    splits = _splits(routes, slots, batteries=False)
    if m not in splits:
        return None
    search = _Search(routes, slots, forced, deadline, is_canceled)
    search.load(splits[m][1])
    routes.penalty = _REPAIR_PENALTY
    try:
        search.run(rng, until_feasible=True)
    finally:
        routes.penalty = 0.0
    return [route.seq for route in search.plan] if search.feasible() else None


def heuristic_tours(instance: RoutingInstance, time_budget_s: float = 2.0,
                    is_canceled: Callable[[], bool] = _never,
                    target_s: float = 0.0,
                    on_plan: Callable[[float], None] | None = None,
                    initial_tours: tuple[tuple[int, ...], ...] | None = None,
                    persist: bool = False) -> tuple[tuple[int, ...], ...] | None:
    """A feasible plan for ``instance`` (one tour per slot, :mod:`.milp` numbering, () when a
    UAV stays home), or None when no block split, best-fit insertion or battery repair fits
    the batteries. ``time_budget_s`` bounds the local search (the construction always runs);
    it also stops once the mission time reaches ``target_s`` (pass a proven lower bound).
    ``on_plan`` hears the mission time of each better plan as the search finds it. Given
    feasible ``initial_tours``, the search goes on from them instead. With ``persist`` it
    goes on past the rounds without gain that end it otherwise, to the end of the budget.
    Deterministic for a given instance and budget (seeded ruin and recreate)."""
    deadline = time.monotonic() + time_budget_s
    rng = random.Random(0)
    times = _Times(instance)
    routes = _Routes(instance, times)
    slots, forced = instance.slot_count, instance.uav_count
    if initial_tours is not None:
        seqs = [[(node + 1) // 2 - 1 for node in tour[1:-1:2]] for tour in initial_tours]
    else:
        seqs = _start(routes, slots, forced, time_budget_s, is_canceled, rng)
    if seqs is None:
        return None
    heard = [_INF]

    def better_plan(mission: float) -> None:
        if on_plan is not None and mission < heard[0] * (1 - _EPS):
            heard[0] = mission
            on_plan(mission)

    search = _Search(routes, slots, forced, deadline, is_canceled)
    search.load(seqs)
    search.run(rng, target=target_s, on_best=better_plan)
    while persist and times.rows > 1 and not search.out_of_time() and search.key()[0] > target_s * (1 + _EPS):
        search.run(rng, target=target_s, on_best=better_plan)      # past the stale limit: more rounds
    return tuple(routes.tour(k, route.seq) for k, route in enumerate(search.plan))


def _start(routes: _Routes, slots: int, forced: int | None, time_budget_s: float,
           is_canceled: Callable[[], bool], rng: random.Random) -> list[list[int]] | None:
    """The plan the local search starts from: the block split of the number of UAVs with the
    least latest landing, else best-fit insertion, else the battery repair; None when all fail."""
    splits = _splits(routes, slots)
    counts = [m for m in splits if forced is None or m == forced]
    if counts:
        return splits[min(counts, key=lambda m: splits[m][0])][1]
    fallback = _best_fit(routes, slots, forced)
    if fallback is None:
        fallback = _repaired(routes, slots, forced, time.monotonic() + time_budget_s / 2, is_canceled, rng)
    return fallback
