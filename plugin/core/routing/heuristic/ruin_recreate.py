"""Ruin and recreate: rounds that lead the local search out of its local optima while time allows.

Each round takes 2–8 neighbouring rows out, often around the latest route, and puts them back
one by one or in pairs where they add the least flight without landing after the best plan's
mission time; the local search (:mod:`.local_search`) then descends again, and the search goes
on from the result if it is not much worse than the best plan (threshold acceptance).

A search that has gone two rounds per row without a new best widens (:data:`_WIDE_AFTER`): its ruins
take out up to two routes' worth of rows and it goes on from plans up to :data:`_WIDE_THRESHOLD` above
the best. Small ruins cannot leave a plan whose UAVs each fly a region of their own when a better plan
redraws the regions (convex-80 of bench/turn_aware.py: 1686.2 s for 260 s without a gain; widened,
1666–1669 s on the seeds where it escapes). Not sooner: widened after one round per row, the 4-s plan of
the straight-leg concave-45 (55 rows) was 762.6 s where the narrow search finds 741.3 s, above OR-Tools'
751.8 s after 20 s; after two, it finds 741.3 s again, and convex-80 (turn-aware) plans 1667.9 s at 60 s.
"""
from __future__ import annotations

import random
from collections.abc import Callable

from ..budget import TOLERANCE
from .local_search import _better, _flown_first, _LocalSearch
from .moves import both_orders

_STALE_ROUNDS = 3
"""Ruin-and-recreate rounds without gain, per row, before the search stops early."""
_THRESHOLD = 0.003
"""Ruin and recreate goes on from plans whose latest landing is at most 0.3 % above the best."""
_WIDE_AFTER = 2
"""Rounds without gain, per row, after which the search widens (of :data:`_STALE_ROUNDS` in all)."""
_WIDE_THRESHOLD = 0.009
"""The threshold of a widened search: plans landing at most 0.9 % above the best."""


class _RuinAndRecreate:
    """Ruin-and-recreate rounds on the plan of ``search``, which descends after each round."""

    def __init__(self, search: _LocalSearch):
        self.search = search

    def run(self, rng: random.Random, until_feasible: bool = False, target: float = 0.0,
            on_best: Callable[[float], None] = lambda _: None) -> None:
        """Descend, then ruin and recreate: take 2–8 neighbouring rows out of their routes
        (:meth:`_ruined`), put them back (:meth:`_pieces`, :meth:`_reinsert`), descend again; go on from the
        result if its latest landing is within :data:`_THRESHOLD` of the best one (a threshold
        acceptance that lets the search leave a local optimum; wider ruins and :data:`_WIDE_THRESHOLD` after
        :data:`_WIDE_AFTER` rounds per row without gain), and keep the best plan seen.
        Stops at the deadline, after :data:`_STALE_ROUNDS` rounds per row without a new best,
        when the latest landing reaches ``target`` (a proven bound), or, with
        ``until_feasible``, once every battery holds. ``on_best`` hears each new best latest
        landing."""
        search = self.search
        search.descend()
        rows = search.r.times.rows
        best, best_key = search.seqs(), search.key()
        on_best(best_key[0])
        stale = 0
        while not search.out_of_time() and rows > 1 and stale < _STALE_ROUNDS * rows:
            if (until_feasible and search.feasible()) or best_key[0] <= target * (1 + TOLERANCE):
                break
            stale += 1
            saved = search.seqs()
            wide = stale > _WIDE_AFTER * rows
            taken = self._ruined(rng, wide)
            seqs = [[r for r in seq if r not in taken] for seq in saved]
            if search.forced is not None and sum(1 for seq in seqs if seq) < search.forced:
                continue
            search.load(_flown_first(seqs, search.slots))
            if not all(self._reinsert(piece, best_key[0]) for piece in self._pieces(taken, rng)):
                search.load(saved)
                continue
            search.descend()
            key = search.key()
            if _better(key, best_key):
                best, best_key, stale = search.seqs(), key, 0
                on_best(key[0])
            elif key[0] > best_key[0] * (1 + (_WIDE_THRESHOLD if wide else _THRESHOLD)):
                search.load(saved)
        search.load(best)

    def _ruined(self, rng: random.Random, wide: bool) -> set[int]:
        """2–8 rows to take out (``wide``: up to twice the rows per launched UAV, if more): a stretch of
        the sweep order, or a row and its nearest rows, from a row of the latest-landing route half the
        time (only its landing sets the mission time), else from any row."""
        times = self.search.r.times
        rows = times.rows
        most = max(8, 2 * rows // max(1, self.search.launched())) if wide else 8
        size = rng.randint(2, most)
        if rng.random() < 0.5:
            seed = rng.choice(max(self.search.plan, key=lambda route: route.land).seq)
        else:
            seed = rng.randrange(rows)
        if rng.random() < 0.5:
            return set(range(seed, min(rows, seed + size)))
        return {seed, *times.nearest[seed][:size - 1]}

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
        search, routes = self.search, self.search.r
        best = None
        for b in search.targets(-1):
            rb = search.plan[b]
            for rows in both_orders(piece):
                middle = routes.middle(b, rows)
                for g in range(len(rb.seq) + 1):
                    flight = routes.join(b, rb.left(g), middle, rb.right(g))
                    seq = rb.seq[:g] + rows + rb.seq[g:]
                    if routes.fits(b, flight):
                        land = routes.land(b, flight, seq)
                        value = (0, flight - rb.flight) if land < ceiling else (1, land)
                        if best is None or value < best[0]:
                            best = (value, b, seq)
        if best is None:
            return False
        search.plan[best[1]] = routes.route(best[1], best[2])
        return True
