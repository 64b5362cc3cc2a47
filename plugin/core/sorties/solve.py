"""The pipeline for plans of sorties (issue 17): bound, constructions, local search, the exact search.

1. The bound of eqs. 36–39 and 56 (:mod:`.bound`); no (m, S) allowed: infeasible. After the constructions,
   when the best is not proven, the LP work bound of :mod:`.work_bound` (eqs. 50–51) raises it, priced at the
   count of sorties the bound rests on.
2. Constructions (:func:`.search.construct`) for every number of UAVs m and each fill factor, along the
   sweep and far rows first (:func:`.search.far_first`), and the given seed plans (the single-sortie plan
   of :mod:`..routing.pipeline`, when one exists); the best few go on.
3. The local search (:class:`.search.LocalSearch`) on each in turn, then ruin and recreate kicks
   (:mod:`.perturb`) from the best, until the limit's share or a plan meets the bound within the gap.
4. For small jobs (:data:`.exact.MAX_EXACT_ROWS` rows, one kind of UAV) the exact search of :mod:`.exact`
   with the time left: when it ends, the plan is proven optimal.
"""
from __future__ import annotations

import random
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from ..errors import SolveCancelled
from ..mission.fleet import Fleet
from ..routing.budget import TOLERANCE
from ..routing.instance import OPTIMAL, TIME_LIMIT, RoutingInstance
from .bound import SortiesBound
from .exact import exact_applies, exact_plan
from .perturb import RuinRecreate
from .schedule import FlightKey
from .search import (
    FILLS,
    LocalSearch,
    SortieCosts,
    SortiePlan,
    canonical_slots,
    construct,
    construct_by_deadline,
    far_first,
)
from .work_bound import WorkLines, sortie_work_bound

SEARCH_SHARE = 0.25
"""Share of the time limit for the local search when the exact search may follow."""
STARTS = 3
"""Constructions taken on to the local search."""
START_SHARE = 0.3
"""Of the time limit, the constructions' share (at least one is always made)."""
WORK_BOUND_SHARE = 0.5
WORK_BOUND_MAX_S = 30.0
"""Of the time left after the constructions, at most this share and this long: the LP work bound (eq. 50;
on the bench's jobs of 100–250 rows it settles in 11–30 s, and the search has stopped improving by 10 s)."""
PROGRESS_EVERY_S = 2.0
"""While the LP work bound rises, the progress hears of it at most this often."""
RUNNERS_UP = 2
RUNNER_UP_SHARE = 0.01
"""Other plans the search found, at most this many and this much slower than the best: the spacing after the
routing (:mod:`..plan_builder`) may land one of them sooner."""


Candidate = tuple[dict[FlightKey, tuple[int, ...]], list[FlightKey]]
"""A plan as the solvers hand it over: tours by (slot, sortie) in node indices, and the crew's task list."""


@dataclass(frozen=True)
class SortieResult:
    tours: dict[FlightKey, tuple[int, ...]]
    """(slot, sortie) → its tour in node indices of :mod:`..routing.graph`."""
    order: list[FlightKey]
    """The crew's task list (:mod:`.schedule`)."""
    mission_s: float
    status: str
    lower_bound_s: float
    runners_up: tuple[Candidate, ...] = ()
    """Other plans (tours, task list) within :data:`RUNNER_UP_SHARE` of ``mission_s``, the best first (none
    when the best is proven optimal)."""


def solve_sorties(instance: RoutingInstance, fleet: Fleet, sweep: Sequence[int], time_limit_s: float,
                  mip_gap: float, should_stop: Callable[[], bool],
                  on_progress: Callable[[float, float], None] | None = None,
                  seeds: Sequence[SortiePlan] = (), seed: int = 0) -> SortieResult | None:
    """The best plan of sorties found within ``time_limit_s`` (module docstring), or None when there is
    none (the bound is infinite, or no construction fits the batteries). ``seed`` seeds the kicks: the same
    input and seed give the same plan whenever the clock cuts no stage short."""
    deadline = time.monotonic() + time_limit_s
    bounds = SortiesBound(instance, fleet)
    bound = bounds.least()[0]
    if bound == float("inf"):
        return None
    costs = SortieCosts(instance, fleet)
    starts = _starts(costs, sweep, seeds, bound, time.monotonic() + time_limit_s * START_SHARE, should_stop)
    if not starts and exact_applies(costs):        # no construction fits: a small job may still have a plan
        proven = exact_plan(costs, None, deadline, should_stop)
        starts = [proven] if proven is not None else []
    if not starts:
        return None
    hear = on_progress or (lambda mission, lower: None)
    hear(costs.key(starts[0])[0], bound)
    if costs.key(starts[0])[0] > bound * (1 + max(mip_gap, TOLERANCE)):
        work_end = time.monotonic() + min(WORK_BOUND_MAX_S, (deadline - time.monotonic()) * WORK_BOUND_SHARE)
        steering = _Steering(bounds, costs.key(starts[0])[0], max(mip_gap, TOLERANCE), bound, hear)
        lines = sortie_work_bound(instance, fleet, work_end, should_stop, steering)
        if should_stop():
            raise SolveCancelled()
        bound = max(bound, bounds.least(lines)[0])
        hear(costs.key(starts[0])[0], bound)
    target = bound * (1 + max(mip_gap, TOLERANCE))
    exact_possible = exact_applies(costs)
    share = SEARCH_SHARE if exact_possible else 1.0
    shortlist = _Shortlist(costs)
    best = _searched(costs, starts, time.monotonic() + (deadline - time.monotonic()) * share, target,
                     should_stop, lambda mission: hear(mission, bound), seed, shortlist)
    mission = costs.key(best)[0]
    status = OPTIMAL if mission <= target else TIME_LIMIT
    if status != OPTIMAL and exact_possible:
        proven = exact_plan(costs, best, deadline, should_stop)
        if proven is not None:
            best, status = proven, OPTIMAL
            mission = bound = costs.key(proven)[0]
    hear(mission, bound)
    others = () if status == OPTIMAL else tuple((_tours(costs, plan), list(plan.order))
                                                for plan in shortlist.behind(best))
    return SortieResult(_tours(costs, best), list(best.order), mission, status, min(bound, mission), others)


class _Steering:
    """What the LP work bound prices next (:func:`.work_bound.sortie_work_bound`): the count of sorties the
    bound rests on, or None once it proves ``best`` within ``gap``; a bound that rose is told to ``hear`` at
    most every :data:`PROGRESS_EVERY_S` seconds."""

    def __init__(self, bounds: SortiesBound, best: float, gap: float, bound: float,
                 hear: Callable[[float, float], None]):
        self.bounds, self.best, self.gap, self.hear = bounds, best, gap, hear
        self.told, self.told_at = bound, time.monotonic()

    def __call__(self, lines: WorkLines) -> int | None:
        level, count = self.bounds.least(lines)
        if level > self.told and time.monotonic() - self.told_at >= PROGRESS_EVERY_S:
            self.hear(self.best, level)
            self.told, self.told_at = level, time.monotonic()
        return None if self.best <= level * (1 + self.gap) else count


def _tours(costs: SortieCosts, plan: SortiePlan) -> dict[FlightKey, tuple[int, ...]]:
    return {(slot, index + 1): costs.nodes(slot, passes)
            for slot, sorties in plan.sorties.items() for index, passes in enumerate(sorties)}


class _Shortlist:
    """The best distinct plans offered (by :meth:`SortieCosts.key`), for :attr:`SortieResult.runners_up`."""

    def __init__(self, costs: SortieCosts):
        self.costs = costs
        self.plans: dict[tuple[float, float], SortiePlan] = {}

    def offer(self, plan: SortiePlan) -> None:
        self.plans.setdefault(self.costs.key(plan), plan)
        for key in sorted(self.plans)[RUNNERS_UP + 1:]:
            del self.plans[key]

    def behind(self, best: SortiePlan) -> list[SortiePlan]:
        """The plans other than ``best``, best first, within :data:`RUNNER_UP_SHARE` of its mission time."""
        first = self.costs.key(best)
        return [self.plans[key] for key in sorted(self.plans)
                if key != first and key[0] <= first[0] * (1 + RUNNER_UP_SHARE)][:RUNNERS_UP]


def _starts(costs: SortieCosts, sweep: Sequence[int], seeds: Sequence[SortiePlan], low: float, end: float,
            should_stop: Callable[[], bool]) -> list[SortiePlan]:
    """The feasible seeds and the constructions for every m, the whole fleet first — along the sweep and far
    rows first, each fill and cut to land by the least mission time reached (bisection from the bound
    ``low``), and equal strips — best first; no new m is begun after ``end`` once there is a plan."""
    slots = canonical_slots(costs.fleet)
    starts = [plan for plan in seeds if costs.feasible(plan)]
    stop = lambda: should_stop() or time.monotonic() > end  # noqa: E731
    arrangements = (None, far_first(costs, sweep))
    for m in range(costs.fleet.size, 0, -1):
        if starts and time.monotonic() > end:
            break
        for lanes in arrangements:
            made = [plan for plan in (construct(costs, slots[:m], sweep, fill, lanes=lanes) for fill in FILLS)
                    if plan]
            if should_stop():
                raise SolveCancelled()
            if made:
                high = min(costs.key(plan)[0] for plan in made)
                timed = construct_by_deadline(costs, slots[:m], sweep, low, high, stop, lanes)
                starts += made + ([timed] if timed is not None else [])
        strips = construct(costs, slots[:m], sweep, 1.0, strips=True)
        starts += [strips] if strips is not None else []
    return sorted(starts, key=costs.key)


def _searched(costs: SortieCosts, starts: list[SortiePlan], end: float, target: float,
              should_stop: Callable[[], bool], on_better: Callable[[float], None], seed: int,
              shortlist: _Shortlist) -> SortiePlan:
    """The best plan found by ``end``: the local search on the first :data:`STARTS` starts, then, from the
    best, ruin and recreate kicks (:mod:`.perturb`) each followed by the local search, a kick kept when its
    plan is no worse. Every start's local optimum and every kept kick is offered to ``shortlist``."""
    best = starts[0]
    shortlist.offer(best)
    heard = [costs.key(best)[0]]

    def on_best(mission: float) -> None:
        """Pass on a start's descent only where it beats every plan so far (the log says "Best plan")."""
        if mission < heard[0]:
            heard[0] = mission
            on_better(mission)

    for start in starts[:STARTS]:
        if costs.key(best)[0] <= target or time.monotonic() >= end:
            break
        improved = LocalSearch(costs, end, should_stop, on_best).improve(start)
        if should_stop():
            raise SolveCancelled()
        shortlist.offer(improved)
        if costs.key(improved) < costs.key(best):
            best = improved
    current, kicks = best, RuinRecreate(costs, random.Random(seed))  # nosec B311  # search kicks, not secrets
    search = LocalSearch(costs, end, should_stop)
    while time.monotonic() < end and costs.key(best)[0] > target:
        if should_stop():
            raise SolveCancelled()
        kicked = kicks.kick(current, search.critical(current))
        if kicked is None or not costs.feasible(kicked):
            continue
        kicked = search.improve(kicked)
        if costs.key(kicked) <= costs.key(current):
            current = kicked
            shortlist.offer(current)
            if costs.key(current) < costs.key(best):
                best = current
                on_best(costs.key(best)[0])
    return best
