"""The most prized walks of one slot within a flight cap counted in seconds, not on a grid (eq. 59).

Notation as in :mod:`.route_bound`: passes p = 2r + o, ``start[p]`` the leg from the base into p plus p,
``step[p', p]`` the leg from the end of p' into p plus p, ``home[p]`` the leg from the end of p to the base;
a pass prize π_row(p); δ a grid's unit and ``within[τ, p]`` the best prize of a walk without 2-cycles that
ends with p within τ units (the route bound's DP table, its running maximum over τ).

**The walks priced.** Ω_k^s(c) holds the *elementary* walks (no row twice) of flight ≤ c seconds. A plan's
tour flies each of its rows once, so Ω_k^s(c_k(T)) holds every tour of slot k within c_k(T), and the
certificate of :mod:`.route_bound` holds with price_k(π) taken over Ω_k^s. It is a subset of the grid's
Ω_k (no rounding lets a walk through that is over its cap, and no row is flown twice), so its prices are
never higher and its certificate proves every T the grid's does, and more: the grid's floors let a walk of n
steps through up to n·δ over its cap, which holds a grid's LP threshold below the optimum.

**The search.** Walks are built from their end: a partial walk is a suffix S that begins with pass p, its
seconds s(S) those flown after p's own leg (the legs and passes after p, then home), its prize Π(S) that of
its rows. Every walk ω ∈ Ω_k^s(c) that ends with S is a prefix ending with p (its legs up to and including
p's) followed by the rest of S; the prefix flies at most c − s(S) seconds, so on any grid its units, a sum
of floors, are at most ⌊(c − s(S))/δ⌋; and it has no 2-cycle (ω has none). Therefore

    Π(ω) ≤ Π(S) − π_row(p) + within[⌊(c − s(S))/δ⌋, p]                                       (eq. 59)

and a suffix whose bound is at most the least prize still wanted is dropped with no walk above that prize
lost. A suffix closes into a walk (base → p → … → home) when start[p] + s(S) ≤ c. The search is depth
first, the most promising extension first, and keeps the best few walks found; the least prize wanted is the
caller's floor, raised to the worst of those kept once there are enough of them.

Past :data:`NODE_LIMIT` suffixes, or when told to stop, the search gives up and says so; the caller then
prices on the grid (an upper bound on Ω_k^s's price as well), so a proof is never claimed from a search that
did not end.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from math import inf
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from .route_bound import Passes

NODE_LIMIT = 20_000
"""Suffixes searched per slot and pricing, at most (survey-40x7 at its optimum: about 900 on average)."""
STOP_EVERY = 512
"""Suffixes between two looks at the caller's stop."""
_ROUNDING = 1e-9
"""Relative amount added to the units left before flooring, so that a sum of floors computed apart (each
rounded down on the grid) never counts more than the units left."""

Walk = tuple[float, tuple[int, ...], float]
"""(prize, passes in flight order, flight in seconds)."""


@dataclass(frozen=True)
class PrizedWalks:
    """What :func:`prized_walks` found."""

    complete: bool
    """The search ended: no elementary walk within the cap has a prize above the floor that is not in
    ``walks``' reach (``best`` is then the highest prize within the cap, or the floor)."""
    best: float
    """The highest prize found (the floor when none is above it)."""
    walks: list[Walk]
    """The best walks found, best first; each elementary and within the cap."""
    suffixes: int
    """Suffixes searched."""


def prized_walks(passes: Passes, within: np.ndarray, delta: float, prize: np.ndarray, cap_s: float,
                 floor: float, keep: int, stop: Callable[[], bool]) -> PrizedWalks:
    """The search of the module docstring: the ``keep`` best elementary walks of prize above ``floor``
    within ``cap_s`` seconds. ``within`` is (τ = 0 … limit, P) the best prize of a walk ending with p
    within τ units of ``delta``; ``prize`` is per pass. Looked at every :data:`STOP_EVERY` suffixes,
    ``stop()`` true ends the search as not complete."""
    limit, count = within.shape[0] - 1, len(prize)
    into = np.ascontiguousarray(passes.step.T)               # into[p, p'] = step[p', p]
    passes_of = np.arange(count)
    scale = (1 + _ROUNDING) / delta

    def bound(seconds_left: np.ndarray) -> np.ndarray:
        """within[⌊left/δ⌋, p] for each pass p, −inf where nothing is left (eq. 59 without Π(S) − π)."""
        fits = seconds_left >= 0
        units = np.floor(np.where(fits, seconds_left, 0.0) * scale).astype(np.int64)
        return np.where(fits, within[np.minimum(units, limit), passes_of], -inf)

    best: list[Walk] = []
    least = floor
    last = bound(cap_s - passes.home)
    stack: list[tuple[float, int, float, float, tuple[int, ...]]] = [
        (float(last[p]), int(p), float(passes.home[p]), float(prize[p]), (int(p),))
        for p in np.argsort(last) if last[p] > floor]
    suffixes = 0
    while stack:
        promise, p, after, gained, suffix = stack.pop()
        if promise <= least:
            continue
        suffixes += 1
        if suffixes > NODE_LIMIT or (suffixes % STOP_EVERY == 0 and stop()):
            return PrizedWalks(False, best[0][0] if best else floor, best, suffixes)
        flight = float(passes.start[p]) + after
        if flight <= cap_s and gained > least:
            best = sorted([*best, (gained, suffix, flight)], key=lambda walk: -walk[0])[:keep]
            least = max(floor, best[-1][0]) if len(best) >= keep else floor
        later = after + into[p]
        promises = gained + bound(cap_s - later)
        flown = np.asarray(suffix)
        promises[flown], promises[flown ^ 1] = -inf, -inf     # elementary: no row of the suffix again
        ahead = np.nonzero(promises > least)[0]
        stack += [(float(promises[q]), int(q), float(later[q]), gained + float(prize[q]), (int(q), *suffix))
                  for q in ahead[np.argsort(promises[ahead])]]
    return PrizedWalks(True, best[0][0] if best else floor, best, suffixes)
