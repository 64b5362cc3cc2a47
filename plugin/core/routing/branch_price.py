"""Branch-and-price on the route LP of :mod:`.route_bound`: a proof that the best plan is optimal (within
the gap), or a better plan.

Notation as in :mod:`.route_bound`: P(T) is the LP over walks of slot k within c_k(T) = min(L_k, T − d_k),
every row covered once, at most one walk per slot. When the best plan known has V* and the route bound
stops short of it, the LP at T = V*/(1 + g) (g the accepted gap) has a point, and only branching can
tell whether a plan has V ≤ T.

**Row arcs.** A walk's row arcs are (b, r) for the row r it flies first (b = the base), (r, q) for each row q
flown right after row r, and (r, ⌂) for the row r it flies last (⌂ = home). In a plan every row is flown
once, so each row has exactly one successor (a row or ⌂) over the whole plan, and exactly one predecessor
(a row or b). The flow of an arc at
a point λ of P(T) is x_a = Σ_ω (times ω uses a) λ_ω.

**Nodes.** A node is a pair (F⁺, F⁻) of forced and forbidden row arcs. Its plans are those that use every
arc of F⁺ and none of F⁻. Forcing (r, q) is the same as forbidding every other successor of r (⌂ included)
and every other predecessor of q (b included); forcing (r, ⌂) forbids every row after r, forcing (b, q)
every row before q. So a
node's walks are those of Ω_k(T) with some legs removed, priced by the same DP (:class:`.route_bound.
PairPricer`) over costs where those legs are infinite (:meth:`Branching.edit`), and every tour of a plan of
the node is such a walk. The walks priced are those in seconds of eq. 59 (:mod:`.exact_walks`: elementary,
within their caps in seconds, searched under that DP's bound), so the grid's floors do not weaken a node's
LP. The certificate of :mod:`.route_bound` at the node's LP therefore proves that the node has no plan with
V ≤ T: the node is closed.

**Branching (eq. 52).** At a node whose LP has a point λ:

- some arc has a fractional flow 0 < x_a < 1: two children, (F⁺ ∪ {a}, F⁻) and (F⁺, F⁻ ∪ {a}), which
  split the node's plans by whether they use a;
- every flow is 0 or 1: the arcs of flow 1, A, give each row one predecessor and one successor (the
  covering rows sum to one per row), so they fix the chains of rows from b to ⌂, if they make any (a
  cycle of rows makes none). A plan that uses every arc of a chain flies that chain as one tour. Whether
  the chains land by T is decided exactly, in seconds and not on the DP's grid: each chain flown in its
  quickest directions, matched to the slots 1 … m (m the number of chains, launched in order, eq. 16) by
  augmenting paths. If a matching lands every chain by T, that is a plan with V ≤ T, better than V*. If
  not, a set C of the chains no plan can fly together is named: the rows of a cycle; else, for UAVs with
  the same times (caps falling with the launch), the i + 1 longest chains when the i-th longest does not
  fit the i-th cap; else all of them. No plan of the node uses all of the arcs of C, so its plans are
  split by the first arc of C's arcs not in F⁺, {a₁ … a_n}, they do not use: children
  (F⁺ ∪ {a₁ … a_{i−1}}, F⁻ ∪ {a_i}) for i = 1 … n (eq. 52).

Every child adds an arc to F⁺ or F⁻ that was in neither (a forced arc has flow 1, a forbidden one 0), so
the tree is finite, and its leaves partition the plans of the root. When every node is closed, no plan has
V ≤ T, so V > T = V*/(1 + g): the best plan is optimal within g. A better plan found restarts the search
at its own V. A node whose column generation can neither prove nor find a point (out of rounds) ends the
search with no proof: nothing is claimed that was not shown.
"""
from __future__ import annotations

import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from math import inf, isfinite

import numpy as np

from .budget import TOLERANCE
from .graph import BASE_NODE, pass_nodes
from .instance import RoutingInstance
from .route_bound import (
    POINT,
    PROVEN,
    Passes,
    PricingStopped,
    RestrictedMaster,
    Walks,
    WalkSearch,
    generate_columns,
    highspy,
    price_walks,
)

Tours = tuple[tuple[int, ...], ...]
HOME = -1
"""The successor of the row a walk flies last."""
BASE = -2
"""The predecessor of the row a walk flies first."""
INTEGRAL = 1e-6
"""A flow within this of 0 or 1 counts as integral."""
BRANCH_PRICE_SHARE = 0.3
BRANCH_PRICE_MAX_S = 15.0
"""Of the time left after the route bound, at most this long: the branch-and-price of the pipeline."""
BRANCH_PRICE_MAX_ROWS = 40
"""No branch-and-price above this many rows (it is meant for mid-size surveys): above, its nodes did not close
within a pipeline's time, and its seconds are better spent by the local search (convex-50, turn-aware: V
1759.0 s without it, 1769.8 s with it, bench/REPORT-bound-turn.md)."""

Arc = tuple[int, int]


def row_arcs(passes: Iterable[int]) -> list[Arc]:
    """The row arcs of a walk over ``passes`` (p = 2r + o): the base to the first row, each row to the
    next, the last to ⌂."""
    rows = [BASE, *(p // 2 for p in passes)]
    return [*zip(rows, rows[1:]), (rows[-1], HOME)]


@dataclass(frozen=True)
class Branching:
    """A node of the tree: the row arcs its plans must use and must not use."""

    forced: frozenset[Arc] = frozenset()
    forbidden: frozenset[Arc] = frozenset()

    def allows(self, passes: tuple[int, ...]) -> bool:
        """Whether a walk over ``passes`` is one of the node's (every forced arc kept, none forbidden)."""
        arcs = row_arcs(passes)
        if any(arc in self.forbidden for arc in arcs):
            return False
        after = {r: q for r, q in self.forced if r != BASE}
        before = {q: r for r, q in self.forced if q != HOME}
        return all(after.get(r, q) == q and before.get(q, r) == r for r, q in arcs)

    def edit(self, passes: Passes) -> Passes:
        """The costs between passes with the legs the node excludes made infinite."""
        rows = len(passes.start) // 2
        step_ok, home_ok, start_ok = np.ones((rows, rows), bool), np.ones(rows, bool), np.ones(rows, bool)
        for r, q in self.forbidden:
            if q == HOME:
                home_ok[r] = False
            elif r == BASE:
                start_ok[q] = False
            else:
                step_ok[r, q] = False
        for r, q in self.forced:
            if r == BASE:
                step_ok[:, q] = False                      # q is flown first
                continue
            kept = step_ok[r, q] if q != HOME else False
            step_ok[r, :] = False                          # after r, q only (⌂ only)
            if q != HOME:
                home_ok[r], start_ok[q] = False, False
                step_ok[:, q] = False                      # before q, r only
                step_ok[r, q] = kept
        return Passes(np.where(start_ok.repeat(2), passes.start, inf),
                      np.where(step_ok.repeat(2, axis=0).repeat(2, axis=1), passes.step, inf),
                      np.where(home_ok.repeat(2), passes.home, inf))

    def children(self, arc: Arc) -> tuple[Branching, Branching]:
        """(forbid, force) ``arc``: the node's plans that do not use it, and those that do."""
        return Branching(self.forced, self.forbidden | {arc}), Branching(self.forced | {arc}, self.forbidden)

    def excluding(self, arcs: list[Arc]) -> list[Branching]:
        """Eq. 52: the plans of the node that do not use every one of ``arcs`` (none forced yet), split by
        the first of them they do not use."""
        return [Branching(self.forced | set(arcs[:i]), self.forbidden | {arcs[i]}) for i in range(len(arcs))]


@dataclass(frozen=True)
class Proof:
    """What :func:`branch_and_price` found."""

    bound: float
    """A lower bound on V: V*/(1 + g) when the tree closed, else the caller's."""
    tours: Tours
    """The best plan: the caller's, or a better one found."""
    nodes: int
    """Nodes solved, over every search."""
    closed: bool
    """The tree closed: the plan is optimal within the gap."""


def branch_and_price(instance: RoutingInstance, tours: Tours, lower_s: float, gap: float,
                     should_stop: Callable[[], bool] | None = None, until: float | None = None,
                     on_plan: Callable[[Tours], None] | None = None,
                     on_bound: Callable[[float], None] | None = None) -> Proof:
    """The search of the module docstring from the plan ``tours`` (its V*) and a proven bound ``lower_s``,
    at the relative ``gap`` g (at least :data:`.budget.TOLERANCE`). Stops, with what it has, once
    ``should_stop()`` turns true or :func:`time.monotonic` passes ``until``; ``on_plan`` hears each better
    plan, ``on_bound`` the bound when the tree closes."""
    gap = max(gap, TOLERANCE)

    def stop() -> bool:
        return (should_stop is not None and should_stop()) or (until is not None and time.monotonic() > until)

    mission = instance.mission_time(tours)
    if highspy is None or not isfinite(mission) or mission <= lower_s * (1 + gap):
        return Proof(lower_s, tours, 0, mission <= lower_s * (1 + gap))
    nodes = [0]
    try:
        search = WalkSearch(instance, mission, stop, pairs=True, in_seconds=True)
        while True:
            trial = mission / (1 + gap)
            better = _tree(search, trial, stop, nodes)
            if better is None:
                if on_bound is not None:
                    on_bound(trial)
                return Proof(max(lower_s, trial), tours, nodes[0], True)
            tours, mission = better, instance.mission_time(better)
            if on_plan is not None:
                on_plan(tours)
            if mission <= lower_s * (1 + gap):
                return Proof(lower_s, tours, nodes[0], True)
    except (PricingStopped, _Undecided):
        return Proof(lower_s, tours, nodes[0], False)


class _Undecided(Exception):
    """A node whose LP could neither be proven empty nor given a point."""


def _tree(search: WalkSearch, trial: float, stop: Callable[[], bool], solved: list[int]) -> Tours | None:
    """Depth first over the nodes at T = ``trial``: a plan with V ≤ T, or None when every node closed
    (``solved[0]`` counts the nodes solved)."""
    units = search.limits(trial)
    stack = [Branching()]
    while stack:
        node = stack.pop()
        solved[0] += 1
        flows = _node_flows(search, node, units, stop)
        if flows is None:
            continue                                      # closed by the certificate
        fractional = [(min(f, 1 - f), arc) for arc, f in flows.items() if INTEGRAL < f < 1 - INTEGRAL]
        if fractional:
            stack += node.children(max(fractional)[1])    # forcing it is searched first
            continue
        chosen = sorted(arc for arc, f in flows.items() if f >= 1 - INTEGRAL)
        plan, clash = _plan_of(search, chosen, trial)
        if plan is not None:
            return plan
        stack += reversed(node.excluding([arc for arc in clash if arc not in node.forced]))
    return None


def _node_flows(search: WalkSearch, node: Branching, units: list[float],
                stop: Callable[[], bool]) -> dict[Arc, float] | None:
    """The row-arc flows of a point of the node's LP, or None when the certificate proves it empty."""
    pricers = search.pricers_with(node.edit)
    master = RestrictedMaster(search.rows, len(search.slots))
    columns = [walk for walk in search.pool if walk[3] <= units[walk[0]] and node.allows(walk[1])]
    master.add(columns)

    def price(point: np.ndarray, prize: np.ndarray, duals: np.ndarray) -> tuple[float, Walks]:
        return price_walks(pricers, search.leader, units, point, prize, duals, stop,
                           in_seconds=search.in_seconds)

    def keep(walks: Walks) -> None:
        columns.extend(walks)
        search.pool += walks
        search.columns += len(walks)

    outcome = generate_columns(master, price, stop, keep)
    if outcome == PROVEN:
        return None
    if outcome != POINT:
        raise _Undecided()
    flows: dict[Arc, float] = {}
    for value, (_, passes, _, _) in zip(master.walk_values(), columns):
        if value > INTEGRAL / len(columns):
            for arc in row_arcs(passes):
                flows[arc] = flows.get(arc, 0.0) + float(value)
    return flows


def _plan_of(search: WalkSearch, chosen: list[Arc], trial: float) -> tuple[Tours | None, list[Arc]]:
    """(The plan of the chains ``chosen`` fixes when one lands by ``trial``, else None; the arcs of a set
    of chains no plan flies together): the module docstring's integral case."""
    instance = search.instance
    after = {r: q for r, q in chosen if r != BASE}
    heads = sorted(q for r, q in chosen if r == BASE)
    chains = []
    for head in heads:
        chain = [head]
        while after.get(chain[-1], HOME) != HOME and len(chain) <= search.rows:
            chain.append(after[chain[-1]])
        chains.append(chain)
    flown_rows = {r for chain in chains for r in chain}
    if len(flown_rows) != search.rows:                    # a cycle of rows no walk from the base reaches
        return None, [(r, q) for r, q in chosen if r not in flown_rows]
    count = len(chains)
    if count > len(search.slots) or instance.uav_count not in (None, count):
        return None, _arcs_of(chains)                     # as many tours as chains: not that many UAVs
    flown = [[_quickest(search, chain, k) for k in range(count)] for chain in chains]
    fits = [[k for k in range(count) if _lands_by(instance, k, flown[i][k][0], trial)] for i in range(count)]
    slot_of = _matching(fits)
    if slot_of is None:
        return None, _arcs_of([chains[i] for i in _clashing(search, flown, fits)])
    tours: list[tuple[int, ...]] = [()] * instance.slot_count
    for i, k in enumerate(slot_of):
        tours[k] = flown[i][k][1]
    return tuple(tours), []


def _clashing(search: WalkSearch, flown: list[list[tuple[float, tuple[int, ...]]]],
              fits: list[list[int]]) -> list[int]:
    """Chains that cannot all be flown: the module docstring's set C (as indices of ``flown``)."""
    count, instance = len(flown), search.instance
    delays = np.asarray(instance.setup_delays[:count], dtype=float)
    if len(set(search.leader[:count])) == 1 and \
            len(set(np.asarray(instance.batteries[:count]).tolist())) == 1 and \
            bool(np.all(np.diff(delays) >= 0)):
        longest = sorted(range(count), key=lambda i: -flown[i][0][0])
        for place, i in enumerate(longest):
            if place not in fits[i]:
                return longest[:place + 1]
    return list(range(count))


def _arcs_of(chains: list[list[int]]) -> list[Arc]:
    return [arc for chain in chains for arc in zip([BASE, *chain], [*chain, HOME])]


def _lands_by(instance: RoutingInstance, slot: int, flight: float, trial: float) -> bool:
    return flight <= float(instance.batteries[slot]) * (1 + TOLERANCE) and \
        float(instance.setup_delays[slot]) + flight <= trial


def _quickest(search: WalkSearch, chain: list[int], slot: int) -> tuple[float, tuple[int, ...]]:
    """(flight in seconds, tour) of ``chain``'s rows in order, each its quickest way round, for ``slot``."""
    passes = search.passes.get(search.leader[slot])
    if passes is None:
        return inf, ()
    cost = passes.start[[2 * chain[0], 2 * chain[0] + 1]].astype(float)
    came: list[np.ndarray] = []
    for r, q in zip(chain, chain[1:]):
        links = cost[:, None] + passes.step[2 * r:2 * r + 2, 2 * q:2 * q + 2]
        came.append(links.argmin(axis=0))
        cost = links.min(axis=0)
    total = cost + passes.home[[2 * chain[-1], 2 * chain[-1] + 1]]
    way = [int(total.argmin())]
    for back in reversed(came):
        way.append(int(back[way[-1]]))
    first, last = pass_nodes(search.rows)
    nodes = [BASE_NODE]
    for r, o in zip(chain, reversed(way)):
        nodes += [int(first[r, o]), int(last[r, o])]
    return float(total.min()), (*nodes, BASE_NODE)


def _matching(fits: list[list[int]]) -> list[int] | None:
    """A slot for every chain among those it fits, no slot twice (augmenting paths), or None."""
    holder: dict[int, int] = {}

    def place(chain: int, seen: set[int]) -> bool:
        for slot in fits[chain]:
            if slot not in seen:
                seen.add(slot)
                if slot not in holder or place(holder[slot], seen):
                    holder[slot] = chain
                    return True
        return False

    if not all(place(chain, set()) for chain in range(len(fits))):
        return None
    slot_of = [0] * len(fits)
    for slot, chain in holder.items():
        slot_of[chain] = slot
    return slot_of

