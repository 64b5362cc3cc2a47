"""Pass times and route costs: what a route of rows costs with its best row directions.

A route is a sequence of rows (0-based positions in the instance's row order, which is the
sweep order); the direction of each row is not stored but chosen optimally for the sequence
by a two-state dynamic programme (forward = start → end, reversed = end → start). With
``avoid_diagonals`` (eqs. 13–14) a row flown forward ends on the ``end`` side, so the next row
is entered from its ``end``: consecutive rows alternate direction, and the programme only
links passes that alternate. Route times follow eq. 6 (setup delay d_k plus Σ C_ij/V^k),
batteries eq. 8. The prefix and suffix states of a route, kept with it (:class:`_Route`),
price a move's change of the route in O(1) (:meth:`_Routes.join`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..budget import TOLERANCE
from ..graph import BASE_NODE, end_node, pass_nodes, row_count, start_node
from ..instance import RoutingInstance

_INF = float("inf")
_NEAR = 10
"""Rows counted as near a row: moves between routes only create legs between near rows."""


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
        first, last = pass_nodes(rows)                    # (R, 2): entry and exit node of each pass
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

Segment = tuple[tuple[float, float], tuple[float, float]]
"""M[a][b]: least time through a stretch of rows, first row in direction a, last in direction b."""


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
        g, alternate = self.times.group[k], self.times.alternate
        enter, row, link = self.times.enter[g], self.times.row[g], self.times.link[g]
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
        g, alternate = self.times.group[k], self.times.alternate
        back, row, link = self.times.back[g], self.times.row[g], self.times.link[g]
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

    def segment(self, k: int, seq: list[int]) -> Segment:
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

    def middle(self, k: int, piece: list[int]) -> tuple[int, int, Segment]:
        """``piece`` as the ``middle`` of :meth:`join`: its first row, last row and :meth:`segment`."""
        return piece[0], piece[-1], self.segment(k, piece)

    def join(self, k: int, left, middle, right) -> float:
        """Flight time of ``left`` + ``middle`` + ``right``.

        ``left`` is (last row, prefix state) or None (start at the base); ``right`` is (first
        row, suffix state) or None (end at the base); ``middle`` is (first row, last row,
        segment matrix) or None. An empty route flies 0.
        """
        g, alternate = self.times.group[k], self.times.alternate
        enter, back, link = self.times.enter[g], self.times.back[g], self.times.link[g]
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
        """Flight time of ``seq`` for slot k with its best directions (Σ C_ij/V^k of eq. 6)."""
        return self.join(k, None, None, (seq[0], self.suffix(k, seq)[0])) if seq else 0.0

    def land(self, k: int, flight: float, seq: list[int]) -> float:
        """T_k of eq. 6 (plus the repair penalty); 0 for a UAV that stays home."""
        if not seq:
            return 0.0
        return self.delays[k] + flight + self.penalty * max(0.0, flight - self.batteries[k])

    def fits(self, k: int, flight: float) -> bool:
        """Whether slot k may fly ``flight``: within its battery, or anything while repairing."""
        return self.penalty > 0 or self.within_battery(k, flight)

    def within_battery(self, k: int, flight: float) -> bool:
        """Whether ``flight`` is within slot k's battery L_k (eq. 8)."""
        return flight <= self.batteries[k] * (1 + TOLERANCE)

    def route(self, k: int, seq: list[int]) -> _Route:
        """``seq`` as a route of slot k, with its partial sums, flight and landing time."""
        prefix, suffix = self.prefix(k, seq), self.suffix(k, seq)
        flight = self.join(k, None, None, (seq[0], suffix[0])) if seq else 0.0
        return _Route(seq, prefix, suffix, flight, self.land(k, flight, seq))

    def tour(self, k: int, seq: list[int]) -> tuple[int, ...]:
        """The node tour of ``seq`` for slot k with its best directions (the node numbering of
        :mod:`..graph`)."""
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
    """A route of one slot as the search keeps it: its rows, the :meth:`_Routes.prefix` and
    :meth:`_Routes.suffix` states, its flight time and its landing time T_k (eq. 6)."""

    seq: list[int]
    prefix: list[State]
    suffix: list[State]
    flight: float
    land: float

    def left(self, i: int) -> tuple[int, State] | None:
        """Rows seq[0 … i − 1] as the ``left`` part of :meth:`_Routes.join` (None: from the base)."""
        return (self.seq[i - 1], self.prefix[i - 1]) if i > 0 else None

    def right(self, i: int) -> tuple[int, State] | None:
        """Rows seq[i …] as the ``right`` part of :meth:`_Routes.join` (None: back to the base)."""
        return (self.seq[i], self.suffix[i]) if i < len(self.seq) else None
