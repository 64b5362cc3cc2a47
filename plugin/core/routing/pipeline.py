"""The solve behind ``FORMULATION=strong``: a pipeline of solvers, each tried in turn within one deadline.

A solve runs these stages, all of them sharing one :class:`.budget.Deadline` and one
:class:`PipelineSettings`; the first stage that can answer ends it:

1. :func:`_bound` — the bound of :mod:`.bounds`; no plan when it proves none can exist.
2. :func:`_quick_partition` — the exact set partitioning of :mod:`.set_partition` against the
   heuristic's first plan, for a moment: small instances are proven here.
3. :func:`_heuristic` — the local search of :mod:`.heuristic`; its plan, or the caller's
   ``initial_tours`` when faster, is the best plan so far, and proven optimal when it meets the bound.
4. :func:`_partition` — the set partitioning over every tour that could beat the best plan, when
   those tours are few enough to list within :data:`.budget.PARTITION_SHARE` of the time limit: the
   proof of most instances up to 20 rows, so it comes before the route bound, which would only delay it.
5. :func:`_route_bound` — the route LP bound of :mod:`.route_bound` (the set-partitioning master's LP
   over relaxed tours, searched over V up to the best plan), for a share of the time left: a higher
   bound, and the end of the solve when the best plan meets it.
6. :func:`_branch_and_price` — where the route bound stops short of the best plan, the branch-and-price
   of :mod:`.branch_price` on its LP (up to :data:`.branch_price.BRANCH_PRICE_MAX_ROWS` rows), for a share
   of the time left: a proof that the best plan is optimal within the gap, or a better plan.
7. :func:`_regions` — on instances small enough for the MILP, the latest UAV's regions re-solved
   exactly (:mod:`.region_search`).
8. :func:`_search` — the heuristic's local search goes on from the best plan while it gains.
9. :func:`_strong_milp` — the MILP of :mod:`.strong_model` for the time left, started from the
   best plan (the solver's first incumbent, so its cutoff). Instances whose leg count exceeds
   :data:`.budget.MAX_LEGS` are not handed to it (building and solving them would not finish in a
   useful time), nor those whose MILP would have less than its least time
   (:data:`.budget.MILP_SECONDS_PER_LEG`) after stage 8: stage 8 then gets all of the time left, and its
   plan comes back with its gap.

Stages 2, 4, 6, 7 and 8 serve the min-max objective (eq. 5) only (stage 5's bound on V holds for every
objective; it proves a plan optimal for min-max only). The pipeline never returns a plan
slower than the best one it knew, reports every better plan and the bound to ``on_progress``, and
says "infeasible" only when that is proven and no plan is known.

Status and bound: the bound returned is always one on the mission time V (the combinatorial bound
of :mod:`.bounds` raised by the route LP bound of :mod:`.route_bound`, or the MILP's bound on the
objective turned into one on V by :func:`.paper_model.bound_on_mission_time`, whichever is higher).
"optimal" means the objective that was solved is proven optimal (within ``mip_gap``): for a weighted
objective of §3.2 that is V + ρ·m or V + ρ·mean(T_k), not V, so the gap on V beside it may stay above 0
(the caller decides what to call such a plan: the planner does not call it optimal). A weighted solve
stopped by the time limit stays "time limit" even when its plan meets the bound on V: the weighted
objective is still unproven.

Landing slots (:attr:`.instance.RoutingInstance.spaced`, :mod:`.landing`): every stage plans with the
delays that hold the landing offsets (eq. 53), but only the bounds that count the landings themselves
(eqs. 55 and 57: stages 1 and 5) prove anything about the spaced mission. An exact stage's optimum (2, 4, the
MILP's) then only makes its plan the best one and stops the search for a better one; its bound is not used,
the branch-and-price does not run, and "optimal" is said only where the best plan meets those bounds.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from math import isfinite
from typing import Any

import numpy as np

from ..errors import SolveCancelled
from .backends import ProgressHook, make_solver, silence_highs_banner
from .bounds import count_bounds
from .branch_price import BRANCH_PRICE_MAX_ROWS, BRANCH_PRICE_MAX_S, BRANCH_PRICE_SHARE, branch_and_price
from .budget import (
    HEURISTIC_MAX_S,
    HEURISTIC_SHARE,
    MAX_LEGS,
    MILP_MIN_S,
    MILP_SECONDS_PER_LEG,
    PARTITION_MAX_S,
    PARTITION_SHARE,
    QUICK_MAX_S,
    QUICK_SHARE,
    REGION_SHARE,
    SEARCH_MARGIN_S,
    SEARCH_SHARE,
    TOLERANCE,
    Deadline,
)
from .graph import path_time, position_of, row_count
from .heuristic import heuristic_tours
from .instance import (
    DEFAULT_RHO,
    INFEASIBLE,
    NO_SOLUTION,
    OBJECTIVES,
    OPTIMAL,
    TIME_LIMIT,
    RoutingInstance,
    RoutingResult,
)
from .paper_model import bound_on_mission_time
from .region_search import improve_regions
from .route_bound import ROUTE_BOUND_MAX_S, ROUTE_BOUND_SHARE, route_lower_bound
from .set_partition import solve_by_partition
from .strong_model import canonical_tours, leg_count, solve_strong_milp

Tours = tuple[tuple[int, ...], ...]


@dataclass(frozen=True)
class PipelineSettings:
    """How to solve, the same for every stage."""

    solver_name: str
    """"highs" or "cbc" (:func:`.backends.make_solver`)."""
    mip_gap: float
    """Relative gap at which a solver may stop, and at which a plan meeting the bound is optimal."""
    is_canceled: Callable[[], bool]
    """Polled by every stage; a cancel raises :class:`.SolveCancelled`."""
    objective: str = "minmax"
    """One of :data:`.instance.OBJECTIVES`: eq. 5 or a weighted variant of §3.2."""
    rho: float = DEFAULT_RHO
    """Weight of the second term of the weighted objectives."""
    on_progress: ProgressHook | None = None
    """Hears (best mission time, bound) as either improves."""
    max_legs: int = MAX_LEGS
    """Largest strong model (leg binaries, :func:`.strong_model.leg_count`) handed to the MILP."""
    seed: int = 0
    """Seed of the heuristic (:func:`.heuristic.heuristic_tours`) in every stage that runs it; the
    same instance, settings and seed give the same plan whenever no stage is cut short by the clock."""

    def __post_init__(self):
        if self.objective not in OBJECTIVES:
            raise ValueError(f"objective must be one of {OBJECTIVES}, got {self.objective!r}")

    @property
    def minmax(self) -> bool:
        """The objective is eq. 5 alone, the one the set partitioning and the local search serve."""
        return self.objective == "minmax"


@dataclass
class _Solve:
    """What the stages of one solve share, and what they have learnt so far."""

    instance: RoutingInstance
    settings: PipelineSettings
    deadline: Deadline
    solver: Any
    """The MILP's solver, made first: :func:`.backends.make_solver` checks the inputs."""
    candidates: list[Tours | None]
    """Plans that may start the MILP (the caller's, the quick partitioning's, the heuristic's)."""
    bounds: list[float] = field(default_factory=list)
    """B(1) … B(M) of :mod:`.bounds`."""
    lower: float = 0.0
    """The best proven lower bound on V so far."""
    start: Tours | None = None
    """The best plan so far, in canonical order (:func:`.strong_model.canonical_tours`)."""
    settled: bool = False
    """With landing slots (:attr:`.instance.RoutingInstance.spaced`): an exact stage proved the best plan
    optimal for the delays with their landing offsets (eq. 53); that is no proof for the spaced mission,
    but no later stage can better the plan."""

    @property
    def milp_fits(self) -> bool:
        """The strong model of this instance is small enough to be built and solved."""
        return leg_count(self.instance) <= self.settings.max_legs

    @property
    def milp_least_s(self) -> float:
        """The least time the strong MILP must have left to be started
        (:data:`.budget.MILP_SECONDS_PER_LEG`)."""
        return max(MILP_MIN_S, MILP_SECONDS_PER_LEG * leg_count(self.instance))

    @property
    def solver_progress(self) -> ProgressHook | None:
        """The hook for the MILP solvers' own (best, bound) reports. Min-max, it passes on the best plan and
        bound of the solve where the solver's are worse (its bound starts at its root LP, below the route
        LP's), so neither ever goes back in the log; with landing slots always the solve's bound (the
        solver's is about the offset delays only); a weighted objective's reports as they are."""
        hook = self.settings.on_progress
        if hook is None or not (self.settings.minmax or self.instance.spaced):
            return hook

        def hear(best: float, bound: float) -> None:
            if self.settings.minmax and self.start is not None:
                best = min(best, self.instance.mission_time(self.start))
            hook(best, self.lower if self.instance.spaced else max(bound, self.lower))
        return hear

    def report(self, mission: float) -> None:
        """Tell ``on_progress`` of a plan with this mission time, and of the bound."""
        if self.settings.on_progress is not None:
            self.settings.on_progress(mission, self.lower)

    def news(self, known: list[Tours | None]) -> Callable[[float], None] | None:
        """A hook for the heuristic: report its plans as it finds them, those better than ``known`` only."""
        if self.settings.on_progress is None:
            return None
        best = min((self.instance.mission_time(tours) for tours in known if tours), default=float("inf"))

        def hear(mission: float) -> None:
            if mission < best:
                self.report(mission)

        return hear

    def result(self, tours: Tours, status: str, bound: float | None) -> RoutingResult:
        """``tours`` with their mission time, ``bound`` (on V) and ``status``; min-max, "optimal" once the
        gap on V is closed (a weighted objective is not proven by a closed gap on V); :meth:`announced`."""
        mission = self.instance.mission_time(tours)
        if bound is None or not isfinite(bound):
            return RoutingResult(tours, mission, None, status)
        result = self.announced(RoutingResult(tours, mission, min(bound, mission), status))
        closed = result.gap is not None and result.gap <= TOLERANCE
        if self.settings.minmax and status == TIME_LIMIT and closed:
            return RoutingResult(tours, mission, result.lower_bound_s, OPTIMAL)
        return result

    def announced(self, result: RoutingResult) -> RoutingResult:
        """``result``, its bound reported with its plan when higher than the one reported so far (the
        stage that proved it may not have said so)."""
        if result.objective_s is not None and result.lower_bound_s is not None and \
                result.lower_bound_s > self.lower:
            self.lower = result.lower_bound_s
            self.report(result.objective_s)
        return result

    def with_bound(self, result: RoutingResult) -> RoutingResult:
        """``result`` with the bound so far when that one is higher."""
        if not result.tours:
            return result
        if result.lower_bound_s is not None and result.lower_bound_s >= self.lower:
            return self.announced(result)
        return self.result(result.tours, result.status, self.lower)

    def exact(self, result: RoutingResult) -> RoutingResult | None:
        """An exact stage's ``result`` (an optimum, or a plan and bound at the time limit), which ends the
        solve; with landing slots its proof is about the offset delays only (eq. 53): its plan becomes the
        best when faster, it settles the search when optimal, and the solve goes on to the bound."""
        if not self.instance.spaced:
            return self.with_bound(result)
        mission = self.instance.mission_time
        if result.tours and (self.start is None or mission(result.tours) <= mission(self.start)):
            self.start = canonical_tours(self.instance, result.tours)
            self.report(mission(self.start))
        self.settled = self.settled or result.status == OPTIMAL
        return None

    def fall_back(self, status: str = NO_SOLUTION) -> RoutingResult:
        """The best plan so far, "time limit" with its gap; without one, no plan and ``status``."""
        if self.start is None:
            return RoutingResult((), None, None, status)
        return self.result(self.start, TIME_LIMIT, self.lower)


def solve_by_pipeline(instance: RoutingInstance, settings: PipelineSettings, time_limit_s: float,
                      initial_tours: Tours | None = None) -> RoutingResult:
    """Solve ``instance`` by the stages of the module docstring within ``time_limit_s``; the same
    contract as :func:`.paper_model.solve_paper_model`.

    The heuristic plan (or ``initial_tours`` when feasible and faster) starts the solve; its value
    and the bound of :mod:`.bounds` reach ``on_progress`` first. When the MILP finds nothing better
    within the limit, that plan is returned with status "time limit" and its gap; "infeasible"
    only when the solver proves it and no plan is known.
    """
    deadline = Deadline(time_limit_s)
    feasible = initial_tours is not None and _feasible(instance, initial_tours)
    run = _Solve(instance, settings, deadline, None, [initial_tours] if feasible else [])
    run.solver = make_solver(settings.solver_name, time_limit_s, settings.mip_gap, settings.is_canceled,
                             run.solver_progress, deadline=Deadline.at(time_limit_s))  # checks the inputs
    for stage in _OPENING:
        answer = stage(run)
        if answer is not None:
            return answer
    return _strong_milp(run)


def _bound(run: _Solve) -> RoutingResult | None:
    """The bound B(m) of :mod:`.bounds` for every launch count m allowed; ends the solve as
    infeasible when none is finite (no count of UAVs can fly every row)."""
    instance = run.instance
    run.bounds = count_bounds(instance)
    allowed = [run.bounds[instance.uav_count - 1]] if instance.uav_count is not None else run.bounds
    run.lower = min(allowed)
    if not isfinite(run.lower):
        return RoutingResult((), None, None, INFEASIBLE)
    return None


def _quick_partition(run: _Solve) -> RoutingResult | None:
    """The set partitioning of :mod:`.set_partition` against the heuristic's first plan (its
    construction and one descent, a few milliseconds), within :data:`.budget.QUICK_SHARE` of the
    limit: small instances are proven here before the heuristic's longer search would even end.
    Min-max only; ends the solve when it proves optimality, else keeps its plan and bound."""
    if not run.settings.minmax:
        return None
    instance, settings = run.instance, run.settings
    seconds = run.deadline.share(QUICK_SHARE, QUICK_MAX_S)
    first = heuristic_tours(instance, 0.0, settings.is_canceled, seed=settings.seed)
    if first is None:
        return None
    first = canonical_tours(instance, first)
    run.report(instance.mission_time(first))
    quick = solve_by_partition(instance, first, settings.solver_name, run.deadline.at(seconds), seconds,
                               settings.mip_gap, settings.is_canceled, run.solver_progress)
    if quick is not None and quick.status == OPTIMAL:
        return run.exact(quick)
    if quick is not None and quick.tours:
        run.candidates.append(quick.tours)
        if not instance.spaced:
            run.lower = max(run.lower, quick.lower_bound_s or 0.0)
    return None


def _heuristic(run: _Solve) -> RoutingResult | None:
    """The local search of :mod:`.heuristic` for :data:`.budget.HEURISTIC_SHARE` of the limit (at
    most :data:`.budget.HEURISTIC_MAX_S`), stopping at the bound; the fastest plan known so far
    becomes the best plan. Ends the solve (min-max) when that plan meets the bound within the gap."""
    instance, settings = run.instance, run.settings
    budget = run.deadline.share(HEURISTIC_SHARE, HEURISTIC_MAX_S)
    run.candidates.append(heuristic_tours(instance, budget, settings.is_canceled, target_s=run.lower,
                                          on_plan=run.news(run.candidates), seed=settings.seed))
    start = min((tours for tours in [*run.candidates, run.start] if tours is not None and any(tours)),
                key=instance.mission_time, default=None)
    if start is None:
        return None
    run.start = canonical_tours(instance, start)
    mission = instance.mission_time(run.start)
    run.report(mission)
    if settings.minmax and mission <= run.lower * (1 + max(settings.mip_gap, TOLERANCE)):
        return run.result(run.start, OPTIMAL, run.lower)
    return None


def _route_bound(run: _Solve) -> RoutingResult | None:
    """The route LP bound of :mod:`.route_bound`, searched up to the best plan's V, for
    :data:`.route_bound.ROUTE_BOUND_SHARE` of the time left (at most :data:`.route_bound.ROUTE_BOUND_MAX_S`):
    after the first plans, so it never delays them. Up to :data:`.branch_price.BRANCH_PRICE_MAX_ROWS` rows,
    where a proof is within reach, it goes on with the walks in seconds (eq. 59; with a landing interval over
    finer grids, eq. 58) while its time lasts. Raises the
    bound of the solve (never lowers it) and ends the solve (min-max) when the best plan meets it within
    the gap, or, with landing slots, when an exact stage has settled the plan (:attr:`_Solve.settled`:
    nothing later would better it)."""
    if run.start is None:
        return None
    instance, settings = run.instance, run.settings
    mission = instance.mission_time(run.start)
    seconds = min(run.deadline.share_of_rest(ROUTE_BOUND_SHARE), ROUTE_BOUND_MAX_S)
    if seconds <= 0:
        return None
    closing = mission / (1 + max(settings.mip_gap, TOLERANCE)) if settings.minmax else float("inf")

    def hear(bound: float) -> None:
        if bound > run.lower:
            run.lower = bound
            run.report(mission)

    def stop() -> bool:
        return settings.is_canceled() or run.lower >= closing

    silence_highs_banner()
    refine = row_count(instance.node_count) <= BRANCH_PRICE_MAX_ROWS
    hear(route_lower_bound(instance, mission, run.lower, stop, run.deadline.at(seconds), hear, refine))
    if settings.is_canceled():
        raise SolveCancelled()
    if settings.minmax and mission <= run.lower * (1 + max(settings.mip_gap, TOLERANCE)):
        return run.result(run.start, OPTIMAL, run.lower)
    return run.fall_back() if run.settled else None


def _branch_and_price(run: _Solve) -> RoutingResult | None:
    """The branch-and-price of :mod:`.branch_price` from the best plan, for
    :data:`.branch_price.BRANCH_PRICE_SHARE` of the time left (at most
    :data:`.branch_price.BRANCH_PRICE_MAX_S`). Min-max, with a plan, up to
    :data:`.branch_price.BRANCH_PRICE_MAX_ROWS` rows only. Reports each better plan it finds; ends the solve
    when its tree closes (the best plan optimal within the gap)."""
    instance, settings = run.instance, run.settings
    if not settings.minmax or run.start is None or instance.spaced or \
            row_count(instance.node_count) > BRANCH_PRICE_MAX_ROWS:
        return None
    seconds = min(run.deadline.share_of_rest(BRANCH_PRICE_SHARE), BRANCH_PRICE_MAX_S)
    if seconds <= 0:
        return None

    def better(tours: Tours) -> None:
        run.start = canonical_tours(instance, tours)
        run.report(instance.mission_time(run.start))

    def hear(bound: float) -> None:
        run.lower = max(run.lower, bound)
        run.report(instance.mission_time(run.start))

    silence_highs_banner()
    proof = branch_and_price(instance, run.start, run.lower, settings.mip_gap, settings.is_canceled,
                             run.deadline.at(seconds), better, hear)
    if settings.is_canceled():
        raise SolveCancelled()
    if proof.closed:
        return run.result(run.start, OPTIMAL, run.lower)
    return None


def _partition(run: _Solve) -> RoutingResult | None:
    """The exact set partitioning of :mod:`.set_partition` over every tour that could beat the best
    plan, listed within :data:`.budget.PARTITION_SHARE` of the limit (at most
    :data:`.budget.PARTITION_MAX_S`) and solved in the time left. Min-max only; ends the solve
    whenever the tours could be listed (an optimum, or a plan and bound at the time limit)."""
    if not run.settings.minmax or run.settled:
        return None
    settings = run.settings
    listing = run.deadline.share(PARTITION_SHARE, PARTITION_MAX_S)
    exact = solve_by_partition(run.instance, run.start, settings.solver_name, run.deadline.at(listing),
                               run.deadline.remaining(), settings.mip_gap, settings.is_canceled,
                               run.solver_progress)
    return None if exact is None else run.exact(exact)


def _regions(run: _Solve) -> None:
    """The latest UAV's regions re-solved exactly (:mod:`.region_search`) for
    :data:`.budget.REGION_SHARE` of the time left. Min-max, with a plan, on instances small enough
    for the MILP only (the others give all of their time to :func:`_search`); never ends the solve."""
    if not run.settings.minmax or run.start is None or not run.milp_fits:
        return
    settings = run.settings
    hear = None if settings.on_progress is None else run.report
    until = run.deadline.at(run.deadline.share_of_rest(REGION_SHARE))
    improved = improve_regions(run.instance, run.start, settings.solver_name, until, settings.is_canceled,
                               hear)
    run.start = canonical_tours(run.instance, improved)


def _search(run: _Solve) -> None:
    """The heuristic's local search from the best plan: until it stops gaining, within
    :data:`.budget.SEARCH_SHARE` of the time left, when the MILP follows (it fits, and the rest would give it
    :attr:`_Solve.milp_least_s`); else for all of the time left. Min-max, with a plan, only; never ends the
    solve."""
    if not run.settings.minmax or run.start is None:
        return
    instance, settings = run.instance, run.settings
    milp = run.milp_fits and run.deadline.share_of_rest(1.0 - SEARCH_SHARE) >= run.milp_least_s
    seconds = run.deadline.share_of_rest(SEARCH_SHARE if milp else 1.0) - SEARCH_MARGIN_S
    if seconds <= 0:
        return
    searched = heuristic_tours(instance, seconds, settings.is_canceled, target_s=run.lower,
                               on_plan=run.news([run.start]), initial_tours=run.start, persist=not milp,
                               seed=settings.seed)
    # mypy narrowing, not a check: heuristic_tours returns None only without initial_tours
    assert searched is not None  # nosec B101
    if instance.mission_time(searched) < instance.mission_time(run.start):
        run.start = canonical_tours(instance, searched)


def _strong_milp(run: _Solve) -> RoutingResult:
    """The strong MILP (:mod:`.strong_model`) for the time left, from the best plan and, min-max, cut
    off above it. Skipped, the best plan returned with its gap, when the model is too large or
    less is left than it needs to get going (:data:`.budget.MILP_SECONDS_PER_LEG`); the solver's limit is
    what is left once the model is built. Always ends the solve, never with a slower plan."""
    if not run.milp_fits or run.deadline.expired(run.milp_least_s):
        return run.fall_back()
    instance, settings, start = run.instance, run.settings, run.start
    run.solver.timeLimit = run.deadline.remaining()
    ceiling = instance.mission_time(start) if start is not None and settings.minmax else None
    tours, outcome = solve_strong_milp(instance, settings.objective, settings.rho, run.bounds, run.solver,
                                       ceiling=ceiling, start=start)
    if tours is None:
        return run.fall_back(INFEASIBLE if outcome.status == INFEASIBLE else NO_SOLUTION)
    solved = None if instance.spaced else \
        bound_on_mission_time(outcome.bound, settings.objective, settings.rho, instance)
    bound = run.lower if solved is None else max(run.lower, solved)
    if start is not None and settings.minmax and instance.mission_time(start) < instance.mission_time(tours):
        tours = start
    status = TIME_LIMIT if instance.spaced and outcome.status == OPTIMAL else outcome.status
    return run.result(tours, status, bound)


_OPENING: tuple[Callable[[_Solve], RoutingResult | None], ...] = (
    _bound, _quick_partition, _heuristic, _partition, _route_bound, _branch_and_price, _regions, _search)
"""The stages before the MILP, in order. Each improves the best plan or the bound of the solve and
returns the answer when it ends the solve; :func:`_strong_milp` closes every solve."""


def _feasible(instance: RoutingInstance, tours: Tours) -> bool:
    """``tours`` fly every row once, end to end, launch in order and fit the batteries."""
    launched = [bool(tour) for tour in tours]
    if len(tours) != instance.slot_count or launched != sorted(launched, reverse=True):
        return False
    passes = [pair for tour in tours for pair in zip(tour[1:-1:2], tour[2:-1:2])]
    if sorted(node for pair in passes for node in pair) != list(range(1, instance.node_count)):
        return False
    if any(position_of(a) != position_of(b) for a, b in passes):
        return False
    if instance.avoid_diagonals and any(
            a % 2 != b % 2 for tour in tours for a, b in zip(tour[2:-2:2], tour[3:-1:2])):
        return False
    return all(path_time(np.asarray(instance.times[k]), tour) <= instance.batteries[k] * (1 + TOLERANCE)
               for k, tour in enumerate(tours) if tour)
