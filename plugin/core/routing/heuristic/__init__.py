"""A fast plan for the routing problem of §3.2: balanced blocks of rows, then local search.

Pure Python and numpy, seconds at 100 rows × 10 UAVs. It is the warm start and the upper
bound of the MILPs, and the plan returned when a MILP finds nothing within its time limit.
Routes are sequences of rows whose directions are chosen optimally for the sequence; route
times follow eq. 6, batteries eq. 8, eqs. 13–14 when diagonals are avoided.

- :mod:`.times` — the travel times by row pass and what a route of rows costs with its best
  row directions (a dynamic programme over directions), in O(1) per move from partial sums;
- :mod:`.construction` — the start: splits of the sweep order and of a nearest-row chain into
  contiguous blocks, one per UAV, by dynamic programming; else best-fit insertion; else the
  best split without batteries, repaired by the search;
- :mod:`.moves` — the moves between two routes (relocations, swaps, tail exchanges) and within
  one (or-opt, 2-opt);
- :mod:`.local_search` — the descent with those moves to a local optimum, and the compaction
  of plans whose routes fly their whole battery;
- :mod:`.ruin_recreate` — rounds of ruin and recreate, each followed by a descent, while time
  allows;
- here, :func:`heuristic_tours`, the entry that runs them in that order.
"""
from __future__ import annotations

import random
import time
from collections.abc import Callable

from ..budget import TOLERANCE
from ..graph import position_of
from ..instance import RoutingInstance
from .construction import _start
from .local_search import _LocalSearch
from .ruin_recreate import _RuinAndRecreate
from .times import _INF, _Routes, _Times

__all__ = ["heuristic_tours"]


def _never() -> bool:
    """The default ``is_canceled``: never cancelled."""
    return False


def heuristic_tours(instance: RoutingInstance, time_budget_s: float = 2.0,
                    is_canceled: Callable[[], bool] = _never,
                    target_s: float = 0.0,
                    on_plan: Callable[[float], None] | None = None,
                    initial_tours: tuple[tuple[int, ...], ...] | None = None,
                    persist: bool = False, seed: int = 0) -> tuple[tuple[int, ...], ...] | None:
    """A feasible plan for ``instance`` (one tour per slot, :mod:`..graph` numbering, () when a
    UAV stays home), or None when no block split, best-fit insertion or battery repair fits
    the batteries. ``time_budget_s`` bounds the local search (the construction always runs);
    it also stops once the mission time reaches ``target_s`` (pass a proven lower bound).
    ``on_plan`` hears the mission time of each better plan as the search finds it. Given
    feasible ``initial_tours``, the search goes on from them instead. With ``persist`` it
    goes on past the rounds without gain that end it otherwise, to the end of the budget.
    ``seed`` seeds the randomised parts (ruin and recreate, and the battery repair): the same instance,
    budget and seed give the same plan, unless the budget itself cuts the search (it stops on the
    clock); a different seed gives another, equally valid plan. 0, the default, is the random stream of
    the releases before the seed was a parameter (``SolveOptions.seed`` of the planner)."""
    deadline = time.monotonic() + time_budget_s
    rng = random.Random(seed)  # nosec B311  # seeds the heuristic's search (reproducible plans), not security
    times = _Times(instance)
    routes = _Routes(instance, times)
    slots, forced = instance.slot_count, instance.uav_count
    seqs: list[list[int]] | None
    if initial_tours is not None:
        seqs = [[position_of(node) - 1 for node in tour[1:-1:2]] for tour in initial_tours]
    else:
        seqs = _start(routes, slots, forced, time_budget_s, is_canceled, rng)
    if seqs is None:
        return None
    heard = [_INF]

    def better_plan(mission: float) -> None:
        """Pass a new best mission time on to ``on_plan`` when it beats the last one heard."""
        if on_plan is not None and mission < heard[0] * (1 - TOLERANCE):
            heard[0] = mission
            on_plan(mission)

    search = _LocalSearch(routes, slots, forced, deadline, is_canceled)
    search.load(seqs)
    rounds = _RuinAndRecreate(search)
    rounds.run(rng, target=target_s, on_best=better_plan)
    above_target = target_s * (1 + TOLERANCE)
    while persist and times.rows > 1 and not search.out_of_time() and search.key()[0] > above_target:
        rounds.run(rng, target=target_s, on_best=better_plan)      # past the stale limit: more rounds
    return tuple(routes.tour(k, route.seq) for k, route in enumerate(search.plan))


