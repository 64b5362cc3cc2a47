"""The moves of the local search, each priced in O(1) from the routes' partial sums.

Between two routes a and b the generators yield candidate moves as (a, flight of a, rows of
a, b, flight of b, rows of b); :mod:`.local_search` picks among them. They only create legs
between near rows (a granular neighbourhood), and with a forced UAV count none empties a
route. Within one route, :func:`or_opt` and :func:`two_opt` return the first change that
shortens it. Direction flips come free with every evaluation (:meth:`._Routes.join`).
"""
from __future__ import annotations

from collections.abc import Iterator

from ..budget import TOLERANCE
from .times import _Route, _Routes

_SEGMENT_LENGTHS = (1, 2, 3)
"""Lengths of the blocks of consecutive rows that relocations and or-opt move."""
_SWAP_LENGTHS = (1, 2)
"""Lengths of the blocks of consecutive rows that swaps exchange."""

_Move = tuple[int, float, list[int], int, float, list[int]]
"""(a, flight of route a, rows of route a, b, flight of route b, rows of route b) after a move."""
_Removal = tuple[list[int], list[int], float]
"""(block of rows taken out of a route, the rows left, their flight)."""


def both_orders(piece: list[int]) -> tuple[list[int], ...]:
    """The orders a moved block of rows may take: as it is and, beyond one row, reversed."""
    return (piece, piece[::-1]) if len(piece) > 1 else (piece,)


def removals(routes: _Routes, forced: int | None, a: int, ra: _Route) -> list[_Removal]:
    """(block, rest, flight of the rest) for every block of 1–3 consecutive rows of route a."""
    n, out = len(ra.seq), []
    for length in _SEGMENT_LENGTHS:
        for i in range(n - length + 1):
            rest = ra.seq[:i] + ra.seq[i + length:]
            if not rest and forced is not None:
                continue
            out.append((ra.seq[i:i + length], rest, routes.join(a, ra.left(i), None, ra.right(i + length))))
    return out


def relocations(routes: _Routes, a: int, removed: list[_Removal], b: int, rb: _Route) -> Iterator[_Move]:
    """Move a block of 1–3 consecutive rows of route a (one of its :func:`removals`), in either
    order, into route b, beside a row near one of the block's ends (anywhere into an empty b)."""
    near = routes.times.near
    for block, rest, fa in removed:
        close = near[block[0]] | near[block[-1]]
        spots = [g for g in range(len(rb.seq) + 1)
                 if not rb.seq or (g > 0 and rb.seq[g - 1] in close)
                 or (g < len(rb.seq) and rb.seq[g] in close)]
        if not spots:
            continue
        for piece in both_orders(block):
            middle = routes.middle(b, piece)
            for g in spots:
                fb = routes.join(b, rb.left(g), middle, rb.right(g))
                yield (a, fa, rest, b, fb, rb.seq[:g] + piece + rb.seq[g:])


def swaps(routes: _Routes, a: int, ra: _Route, b: int, rb: _Route) -> Iterator[_Move]:
    """Exchange a block of :data:`_SWAP_LENGTHS` rows of route a with an equally long block
    of near rows of route b, each put in in its better order (equal counts keep both
    routes' parity, which matters with eqs. 13–14)."""
    near = routes.times.near
    for length in _SWAP_LENGTHS:
        for i in range(len(ra.seq) - length + 1):
            x = ra.seq[i:i + length]
            for j in range(len(rb.seq) - length + 1):
                y = rb.seq[j:j + length]
                if y[0] not in near[x[0]] and y[-1] not in near[x[-1]]:
                    continue
                fa, ya = _best_piece(routes, a, ra, i, i + length, y)
                fb, xb = _best_piece(routes, b, rb, j, j + length, x)
                yield (a, fa, ra.seq[:i] + ya + ra.seq[i + length:],
                       b, fb, rb.seq[:j] + xb + rb.seq[j + length:])


def _best_piece(routes: _Routes, k: int, route: _Route, i: int, j: int,
                piece: list[int]) -> tuple[float, list[int]]:
    """Flight of route k with rows i … j − 1 replaced by ``piece`` in its better order."""
    return min(((routes.join(k, route.left(i), routes.middle(k, p), route.right(j)), p)
                for p in both_orders(piece)), key=lambda item: item[0])


def tail_exchanges(routes: _Routes, forced: int | None, a: int, ra: _Route, b: int,
                   rb: _Route) -> Iterator[_Move]:
    """Route a keeps its first i rows and takes route b's rows from j on, and vice versa
    (only between UAVs with identical travel times, whose partial sums are exchangeable)."""
    near = routes.times.near
    if routes.times.group[a] != routes.times.group[b]:
        return
    for i in range(len(ra.seq) + 1):
        for j in range(len(rb.seq) + 1):
            sa, sb = ra.seq[:i] + rb.seq[j:], rb.seq[:j] + ra.seq[i:]
            if (not sa or not sb) and forced is not None:
                continue
            if i > 0 and j < len(rb.seq) and rb.seq[j] not in near[ra.seq[i - 1]] \
                    and j > 0 and i < len(ra.seq) and ra.seq[i] not in near[rb.seq[j - 1]]:
                continue
            fa = routes.join(a, ra.left(i), None, rb.right(j))
            fb = routes.join(b, rb.left(j), None, ra.right(i))
            yield (a, fa, sa, b, fb, sb)


def or_opt(routes: _Routes, k: int, route: _Route) -> list[int] | None:
    """Route k's rows with a block of 1–3 rows moved elsewhere in the route, in either order:
    the first such change that shortens its flight, None if none does."""
    seq, n = route.seq, len(route.seq)
    shorter = route.flight - TOLERANCE * max(1.0, route.flight)
    for length in _SEGMENT_LENGTHS:
        for i in range(n - length + 1):
            block, rest = seq[i:i + length], seq[:i] + seq[i + length:]
            if not rest:
                continue
            remaining = routes.route(k, rest)
            for piece in both_orders(block):
                middle = routes.middle(k, piece)
                for g in range(len(rest) + 1):
                    if routes.join(k, remaining.left(g), middle, remaining.right(g)) < shorter:
                        return rest[:g] + piece + rest[g:]
    return None


def two_opt(routes: _Routes, k: int, route: _Route) -> list[int] | None:
    """Route k's rows with a stretch of them reversed: the first such change that shortens
    its flight, None if none does."""
    seq, n = route.seq, len(route.seq)
    shorter = route.flight - TOLERANCE * max(1.0, route.flight)
    for i in range(n - 1):
        for j in range(i + 1, n):
            piece = seq[i:j + 1][::-1]
            if routes.join(k, route.left(i), routes.middle(k, piece), route.right(j + 1)) < shorter:
                return seq[:i] + piece + seq[j + 1:]
    return None
