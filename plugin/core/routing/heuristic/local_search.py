"""Local search on the true times: descend with the moves of :mod:`.moves` to a local optimum.

Each accepted move lowers the larger of the two landing times it changes (or, at equal larger
one, their sum), so the sorted vector of landing times falls lexicographically and the search
ends: relocate a block of 1–3 rows to another route (or to the next UAV, launching it), swap
one or two rows between routes, exchange the tails of two routes of identical UAVs, or-opt and
2-opt inside a route. A pair of routes found without an improving move is not searched again
until one of them changes. When a route flies (nearly) its whole battery, the plan is then
compacted: moves between any two routes that lower their total flight, no landing rising to
the latest one, so that the next descent finds room for the latest routes' rows (with tight
batteries the mission time is a packing of the batteries, and spare flight anywhere is what
lowers it). UAV k launches only if UAV k − 1 does, as in :mod:`..paper_model`.
"""
from __future__ import annotations

import time
from collections.abc import Callable

from ..budget import SUM_TOLERANCE, TOLERANCE
from .moves import _Move, _Removal, or_opt, relocations, removals, swaps, tail_exchanges, two_opt
from .times import _Route, _Routes

_SOURCES = 3
"""Routes, latest landing first, that moves between routes start from (moves among the earlier
ones only shorten routes that do not set the mission time)."""
_BOUND_SHARE = 0.98
"""A route flying this share of its battery or more is battery-bound (:meth:`_LocalSearch.compact`)."""
_CEILING_MARGIN = 0.005
"""While compacting, no landing may rise within this share of the latest one (more routes
landing together at the mission time would leave the next descent unable to lower it)."""


def _better(new: tuple[float, float], old: tuple[float, float]) -> bool:
    """Whether the (latest, sum of) landing times ``new`` beat ``old``: a lower latest landing,
    or the same one and a lower sum (the lexicographic order the search descends in)."""
    if new[0] < old[0] - TOLERANCE * max(1.0, old[0]):
        return True
    same_latest = new[0] <= old[0] + TOLERANCE * max(1.0, old[0])
    return same_latest and new[1] < old[1] - SUM_TOLERANCE * max(1.0, old[1])


def _flown_first(seqs: list[list[int]], slots: int) -> list[list[int]]:
    """The routes of ``seqs`` that fly, in their order, on the first slots, then empty ones up
    to ``slots`` (when a UAV stays home, the later ones launch earlier)."""
    flown = [seq for seq in seqs if seq]
    return flown + [[] for _ in range(slots - len(flown))]


class _LocalSearch:
    """The routes of slots 0 … M − 1 and the descent that improves them (see the module docstring)."""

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
        """Make ``seqs`` (rows per slot) the plan."""
        self.plan = [self.r.route(k, seq) for k, seq in enumerate(seqs)]

    def seqs(self) -> list[list[int]]:
        """The rows of the plan, per slot."""
        return [route.seq for route in self.plan]

    def out_of_time(self) -> bool:
        """Whether the search is cancelled or past its deadline."""
        return self.is_canceled() or time.monotonic() > self.deadline

    def key(self) -> tuple[float, float]:
        """(latest landing, sum of landings): the mission time V of eq. 5, then the sum."""
        lands = [route.land for route in self.plan]
        return max(lands), sum(lands)

    def launched(self) -> int:
        """The number of UAVs that fly."""
        return sum(1 for route in self.plan if route.seq)

    def feasible(self) -> bool:
        """Whether every route is within its battery (eq. 8)."""
        return all(self.r.within_battery(k, route.flight) for k, route in enumerate(self.plan))

    def targets(self, a: int) -> list[int]:
        """Slots a move from route a may go to: the other launched ones and the next one."""
        launched = [k for k, route in enumerate(self.plan) if route.seq and k != a]
        count = self.launched()
        if self.forced is None and count < self.slots:
            launched.append(count)
        return launched

    # --- descent -------------------------------------------------------------------------------
    def descend(self) -> None:
        """Local search to a local optimum, then :meth:`compact` and again while that gains."""
        while not self.out_of_time():
            self._descend_once()
            before = self.key()
            if not self.compact():
                return
            self._descend_once()
            if not _better(self.key(), before):
                return

    def _descend_once(self) -> None:
        """Apply improving moves within and between routes until none is left."""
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

    # --- moves within routes -------------------------------------------------------------------
    def within_routes(self) -> bool:
        """Or-opt (move a block of 1–3 rows elsewhere in its route) and 2-opt (reverse a stretch)."""
        improved = False
        for k, route in enumerate(self.plan):
            while route.seq and not self.out_of_time():
                known = (self.r.times.group[k], tuple(route.seq))
                if known in self.tight:
                    break
                shorter = or_opt(self.r, k, route) or two_opt(self.r, k, route)
                if shorter is None:
                    if not self.out_of_time():
                        self.tight.add(known)
                    break
                route = self.plan[k] = self.r.route(k, shorter)
                improved = True
        return improved

    # --- moves between routes ------------------------------------------------------------------
    def between_routes(self) -> bool:
        """Apply the best improving move out of the latest-landing route, else out of the next
        latest, up to the :data:`_SOURCES` latest (any route while compacting); True if one was applied."""
        order = sorted((k for k, route in enumerate(self.plan) if route.seq),
                       key=lambda k: -self.plan[k].land)
        if self.ceiling is None:
            order = order[:_SOURCES]
        for a in order:
            removed = removals(self.r, self.forced, a, self.plan[a])
            best = None
            for b in self.targets(a):
                found = self._best_between(a, b, removed)
                if found is not None and (best is None or _better(found[0], best[0])):
                    best = found
                if self.out_of_time():
                    break
            if best is not None and self._apply(best[1]):
                return True
            if self.out_of_time():
                return False
        return False

    def _best_between(self, a: int, b: int,
                      removed: list[_Removal]) -> tuple[tuple[float, float], _Move] | None:
        """The best move out of route a involving route b that lowers their (max, sum) of
        landing times (while compacting: their sum, below the ceiling), or None; pairs of routes
        already found without one are skipped."""
        ra, rb = self.plan[a], self.plan[b]
        pair = (a, tuple(ra.seq), b, tuple(rb.seq), self.ceiling)
        if pair in self.settled:
            return None
        old = (max(ra.land, rb.land) if self.ceiling is None else 0.0, ra.land + rb.land)
        candidates = [relocations(self.r, a, removed, b, rb)]
        if rb.seq:
            candidates += [swaps(self.r, a, ra, b, rb), tail_exchanges(self.r, self.forced, a, ra, b, rb)]
        best: tuple[tuple[float, float], _Move] | None = None
        for generator in candidates:
            for move in generator:
                key = self._pair(*move)
                if key is not None and _better(key, old) and (best is None or _better(key, best[0])):
                    best = (key, move)
        if best is None and not self.out_of_time():
            self.settled.add(pair)
        return best

    def _pair(self, a: int, fa: float, sa: list[int], b: int, fb: float,
              sb: list[int]) -> tuple[float, float] | None:
        """(max, sum) of the two landing times after a move, None if a battery breaks."""
        if not (self.r.fits(a, fa) and self.r.fits(b, fb)):
            return None
        la, lb = self.r.land(a, fa, sa), self.r.land(b, fb, sb)
        if self.ceiling is None:
            return max(la, lb), la + lb
        if not sa or not sb or max(la, lb) > self.ceiling:
            return None
        return 0.0, la + lb

    def _apply(self, move: _Move) -> bool:
        """Make ``move`` part of the plan; when it empties a route, only if the whole plan, its
        UAVs launched anew, still fits the batteries and improves. True if applied."""
        a, _, sa, b, _, sb = move
        seqs = self.seqs()
        seqs[a], seqs[b] = sa, sb
        if not sa or not sb:  # a UAV stays home: the later ones launch earlier (compact the slots)
            old = self.key()
            trial = [self.r.route(k, seq) for k, seq in enumerate(_flown_first(seqs, self.slots))]
            if not all(self.r.fits(k, route.flight) for k, route in enumerate(trial)):
                return False
            lands = [route.land for route in trial]
            if not _better((max(lands), sum(lands)), old):
                return False
            self.plan = trial
            return True
        self.plan[a], self.plan[b] = self.r.route(a, sa), self.r.route(b, sb)
        return True
