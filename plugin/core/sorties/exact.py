"""The exact search for small jobs: every way to cut the rows into sorties, every crew schedule of them.

For one kind of UAV (the same travel times, battery and batteries), no field charger and no launch
interval, with at most :data:`MAX_EXACT_ROWS` rows:

1. every set of rows one sortie can fly within L, with its least flight (the Held–Karp table of
   :func:`..routing.held_karp.tour_table`): the best sortie over a set of rows is the quickest tour over
   it, and a quicker sortie never lands anybody later;
2. every partition of the rows into such sets (the set holding the lowest row not yet covered, in turn),
   pruned by eq. 37 with the flights chosen so far and, for the rows left, their least share of a sortie
   (ρ_r, the least flight/size over the sets holding r: any set T flies at least Σ_{r∈T} ρ_r);
3. for each partition, every serial task list (:mod:`.schedule`: complete for these jobs, its docstring
   proves it): which sortie goes next, on a new UAV or after which UAV's last landing; identical sorties and
   identical UAV states are tried once, and a state already reached with an earlier last landing is cut.

It returns the best plan when the whole search ends before the deadline, proving it optimal; None when cut
short. Tests check it against brute force over every partition, assignment and task order.
"""
from __future__ import annotations

import time
from collections.abc import Callable
from math import ceil

import numpy as np

from ..errors import SolveCancelled
from ..routing.held_karp import TooManyTours, tour_table
from .schedule import pick_operator
from .search import SAME, SortieCosts, SortiePlan, canonical_slots

MAX_EXACT_ROWS = 12
_CHECK_EVERY = 2000


class _OutOfTime(Exception):
    pass


def exact_applies(costs: SortieCosts) -> bool:
    """The jobs the exact search proves (module docstring): few rows, one kind of UAV, no charger, no
    launch interval."""
    fleet, times = costs.fleet, costs.instance.times
    same_times = all(np.array_equal(times[0], times[k]) for k in range(fleet.size))
    return costs.rows <= MAX_EXACT_ROWS and not fleet.chargers and fleet.launch_interval_s == 0 and same_times


def exact_plan(costs: SortieCosts, incumbent: SortiePlan | None, deadline: float,
               should_stop: Callable[[], bool]) -> SortiePlan | None:
    """The optimal plan (``incumbent`` itself when nothing beats it), or None when the jobs are not
    small enough (module docstring), the search does not end by ``deadline``, or, without an incumbent,
    no plan exists."""
    instance = costs.instance
    if not exact_applies(costs):
        return None
    try:
        table = tour_table(instance.times[0], costs.rows, instance.avoid_diagonals, costs.cap(0),
                           should_stop=lambda: time.monotonic() > deadline or should_stop())
    except TooManyTours:
        if should_stop():
            raise SolveCancelled() from None
        return None
    if int(np.bitwise_or.reduce(table.masks, initial=0)) != (1 << costs.rows) - 1:
        return incumbent                        # a row no sortie within the battery can fly: no plan exists
    search = _Search(costs, table.masks.tolist(), table.flights.tolist(),
                     costs.key(incumbent)[0] if incumbent is not None else float("inf"), deadline,
                     should_stop)
    try:
        search.covers(0, [], 0.0)
    except _OutOfTime:
        if should_stop():
            raise SolveCancelled() from None
        return None
    return incumbent if search.best_plan is None else search.plan(search.best_plan)


class _Search:
    def __init__(self, costs: SortieCosts, masks: list[int], flights: list[float], best: float,
                 deadline: float, should_stop: Callable[[], bool]):
        self.costs, self.fleet = costs, costs.fleet
        self.masks, self.flights = masks, flights
        self.best, self.deadline, self.should_stop = best, deadline, should_stop
        self.best_plan: tuple[list[int], list[tuple[int, int]]] | None = None
        rows = costs.rows
        self.full = (1 << rows) - 1
        self.holding = [[i for i in np.argsort(flights).tolist() if masks[i] >> r & 1] for r in range(rows)]
        sizes = [bin(mask).count("1") for mask in masks]
        self.largest = max(sizes)
        self.share = [min(flights[i] / sizes[i] for i in self.holding[r]) for r in range(rows)]
        self.steps = 0
        batteries = self.fleet.uavs[0].batteries
        self.uavs = min(self.fleet.size, rows)
        self.batteries = batteries

    def tick(self) -> None:
        self.steps += 1
        if self.steps % _CHECK_EVERY == 0 and (time.monotonic() > self.deadline or self.should_stop()):
            raise _OutOfTime()

    def work_bound(self, chosen: int, flown: float, covered: int) -> float:
        """Eq. 37 over the sorties chosen and the least rest (module docstring), least over m."""
        left = [r for r in range(self.costs.rows) if not covered >> r & 1]
        work = flown + sum(self.share[r] for r in left)
        least = chosen + ceil(len(left) / self.largest)
        fleet, best, first = self.fleet, float("inf"), 0.0
        for m in range(1, self.uavs + 1):          # S ≥ m sorties: eq. 37 grows with S, so S = max(least, m)
            first += fleet.setup_time_s * ceil(m / fleet.operators)
            sorties = max(least, m)
            if sorties > m * self.batteries:
                continue
            best = min(best, (first + work + (sorties - m) * fleet.swap_time_s) / m)
        return best

    def covers(self, covered: int, chosen: list[int], flown: float) -> None:
        """Every partition of the rows not yet ``covered`` (module docstring, step 2)."""
        self.tick()
        if covered == self.full:
            self.schedules(chosen)
            return
        if self.work_bound(len(chosen), flown, covered) >= self.best - SAME:
            return
        lowest = (~covered & (covered + 1)).bit_length() - 1
        for index in self.holding[lowest]:
            if not self.masks[index] & covered:
                chosen.append(index)
                self.covers(covered | self.masks[index], chosen, flown + self.flights[index])
                chosen.pop()

    def schedules(self, chosen: list[int]) -> None:
        """Every serial task list of the sorties ``chosen`` (module docstring, step 3)."""
        seen: dict[tuple, float] = {}
        order: list[tuple[int, int]] = []
        remaining = sorted(chosen, key=lambda index: self.flights[index])
        self._lists(remaining, [], [0.0] * self.fleet.operators, 0.0, order, seen, chosen)

    def _lists(self, remaining: list[int], uavs: list[tuple[float, int]], operators: list[float],
               last: float, order: list[tuple[int, int]], seen: dict, chosen: list[int]) -> None:
        self.tick()
        if not remaining:
            if last < self.best - SAME:
                self.best, self.best_plan = last, (list(chosen), list(order))
            return
        fleet = self.fleet
        setup, swap = fleet.setup_time_s, fleet.swap_time_s
        quickest = min(setup, swap)
        if max(last, min(operators) + quickest + self.flights[remaining[-1]],
               (sum(operators) + len(remaining) * quickest) / len(operators)
               + self.flights[remaining[0]]) >= self.best - SAME:
            return
        state = (tuple(self.flights[i] for i in remaining), tuple(sorted(uavs)), tuple(sorted(operators)))
        if seen.get(state, float("inf")) <= last + SAME:
            return
        seen[state] = last
        tried_flights = set()
        for position, index in enumerate(remaining):
            flight = self.flights[index]
            if flight in tried_flights:
                continue
            tried_flights.add(flight)
            rest = remaining[:position] + remaining[position + 1:]
            choices: list[tuple[int | None, float]] = [(None, 0.0)] if len(uavs) < self.uavs else []
            choices += [(u, land) for u, (land, count) in enumerate(uavs) if count < self.batteries]
            tried_states: set[tuple[float, int]] = set()
            for uav, ready in choices:
                if uav is not None and uavs[uav] in tried_states:
                    continue
                if uav is not None:
                    tried_states.add(uavs[uav])
                who = pick_operator(operators, ready, [0] * len(operators))
                end = max(operators[who], ready) + (setup if uav is None else swap)
                landing = end + flight
                saved = operators[who]
                operators[who] = end
                if uav is None:
                    uavs.append((landing, 1))
                    order.append((len(uavs) - 1, index))
                else:
                    before = uavs[uav]
                    uavs[uav] = (landing, before[1] + 1)
                    order.append((uav, index))
                self._lists(rest, uavs, operators, max(last, landing), order, seen, chosen)
                order.pop()
                if uav is None:
                    uavs.pop()
                else:
                    uavs[uav] = before
                operators[who] = saved

    def plan(self, found: tuple[list[int], list[tuple[int, int]]]) -> SortiePlan:
        """The plan of the best partition and task list: UAV u of the search flies as the u-th slot."""
        _, order = found
        slots = canonical_slots(self.fleet)
        plan = SortiePlan({})
        for uav, index in order:
            slot = slots[uav]
            rows = [r for r in range(self.costs.rows) if self.masks[index] >> r & 1]
            plan.sorties.setdefault(slot, []).append(self.costs.quickest(slot, rows))
            plan.order.append((slot, len(plan.sorties[slot])))
        return plan
