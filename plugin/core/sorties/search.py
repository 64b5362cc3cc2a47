"""Plans of sorties: a construction and a local search (issue 17, point 3).

A sortie is a list of *passes* (row, direction) as in :mod:`..routing.held_karp`, flown base → passes → base;
its flight is ``start + Σ step + home`` over the pass coefficients of :class:`..routing.held_karp.PassLegs`
(eqs. 6, 12–14 for one tour), so it obeys eq. 29 when it is at most L_k.

**Construction** (:func:`construct`). The rows in sweep order (across the area, line by line) are cut into
sorties the way a crew flies a large field, strip after strip: the next sortie goes to the UAV of the m used
that would take off first (:class:`.schedule.Crew`), and flies the longest run of the next rows it can
within ``fill``·L_k, each row in the better direction (a dynamic programme over the directions). Several m
and fill factors are tried, and the plan a crew would make by hand: the area in equal strips, one per UAV.
*Far rows first* (:func:`far_first`): the sweep cut at the row nearest the base, each part flown from its
far end in, the next sortie taking the part whose next row is farther: the long transits go to the first
sorties, which have a whole battery, and the last sorties, cut short by the landing time, fly the rows
near the base (8 % sooner on bench/sorties.py's long field with the base at one end, r200-m8-o4-b2).

**Local search** (:class:`LocalSearch`). On the UAV that lands last: move one of its rows into another
sortie (best place and direction), hand its last sortie to another UAV or to one not yet used, merge two
of its sorties, take a task earlier in the crew's list, and re-order a changed sortie's rows exactly
(:func:`..routing.held_karp.quickest_tour`, up to :data:`EXACT_TOUR_ROWS` rows). A move is kept when the
mission time V falls, or V stays and the UAVs land sooner in total. The result never depends on the order
of the fleet table: UAVs are taken in a fixed order of their own (fastest, longest battery, most batteries,
then name).
"""
from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from ..mission.fleet import Fleet
from ..routing.graph import BASE_NODE, row_count, row_trips
from ..routing.held_karp import PassLegs, quickest_tour
from ..routing.instance import RoutingInstance
from .schedule import Crew, FlightKey, timeline

Pass = tuple[int, int]
"""(0-based row position, direction o: 0 forward, 1 reversed)."""
EXACT_TOUR_ROWS = 8
FILLS = (1.0, 0.9, 0.8)
BISECTIONS = 30
SAME = 1e-9


@dataclass
class SortiePlan:
    """Per UAV slot its sorties in flight order (each a list of passes), and the crew's task list."""

    sorties: dict[int, list[list[Pass]]]
    order: list[FlightKey] = field(default_factory=list)

    def copy(self) -> SortiePlan:
        return SortiePlan({slot: [list(s) for s in sorties] for slot, sorties in self.sorties.items()},
                          list(self.order))


def canonical_slots(fleet: Fleet) -> list[int]:
    """The fleet's slots in the search's own order: fastest, longest battery, most batteries, name."""
    return sorted(range(fleet.size), key=lambda k: (-fleet.uavs[k].speed_ms, -fleet.uavs[k].usable_flight_s,
                                                    -fleet.uavs[k].batteries, fleet.uavs[k].name, k))


class SortieCosts:
    """Flight of a sortie (eq. 29) and mission time of a plan (eq. 35), per UAV slot."""

    def __init__(self, instance: RoutingInstance, fleet: Fleet):
        self.instance, self.fleet = instance, fleet
        self.rows = row_count(instance.node_count)
        self.legs: dict[int, PassLegs] = {}
        self._kind: dict[int, int] = {}
        for k in range(fleet.size):
            same = next((j for j in self._kind if np.array_equal(instance.times[j], instance.times[k])), k)
            self._kind[k] = same
            if same == k:
                self.legs[k] = PassLegs.of(np.asarray(instance.times[k], dtype=float), self.rows,
                                           instance.avoid_diagonals)
        self._tours: dict[tuple[int, frozenset], list[Pass]] = {}
        self.trips = row_trips(np.min(np.asarray(instance.times, dtype=float), axis=0))
        """(R,) per row position, its trip alone (:func:`..routing.graph.row_trips`) by the quickest UAV."""

    def of(self, slot: int) -> PassLegs:
        return self.legs[self._kind[slot]]

    def cap(self, slot: int) -> float:
        return float(self.instance.batteries[slot])

    def flight(self, slot: int, passes: Sequence[Pass]) -> float:
        legs = self.of(slot)
        total = float(legs.start[passes[0]]) + float(legs.home[passes[-1]])
        for (j, o), (q, p) in zip(passes, passes[1:]):
            total += float(legs.step[2 * j + o, q, p])
        return total

    def nodes(self, slot: int, passes: Sequence[Pass]) -> tuple[int, ...]:
        legs = self.of(slot)
        inner = [int(node) for j, o in passes for node in (legs.first[j, o], legs.last[j, o])]
        return (BASE_NODE, *inner, BASE_NODE)

    def passes_of(self, slot: int, tour: Sequence[int]) -> list[Pass]:
        legs = self.of(slot)
        return [(int((a + 1) // 2 - 1), 0 if legs.first[(a + 1) // 2 - 1, 0] == a else 1)
                for a in tour[1:-1:2]]

    def insertion(self, slot: int, passes: Sequence[Pass], row: int) -> tuple[float, list[Pass]]:
        """The quickest way to fly ``passes`` with ``row`` added (any place, either way): (flight, passes)."""
        best_time, best = np.inf, list(passes)
        for index in range(len(passes) + 1):
            for direction in (0, 1):
                trial = [*passes[:index], (row, direction), *passes[index:]]
                flight = self.flight(slot, trial)
                if flight < best_time:
                    best_time, best = flight, trial
        return best_time, best

    def ordered(self, slot: int, passes: Sequence[Pass]) -> list[Pass]:
        """``passes`` re-ordered exactly (Held–Karp) when small enough and quicker, else as they are."""
        if not 2 <= len(passes) <= EXACT_TOUR_ROWS:
            return list(passes)
        exact = self.quickest(slot, [row for row, _ in passes])
        return exact if self.flight(slot, exact) < self.flight(slot, passes) - SAME else list(passes)

    def quickest(self, slot: int, rows: Sequence[int]) -> list[Pass]:
        """The quickest sortie over ``rows`` (Held–Karp: exponential in their number)."""
        key = (self._kind[slot], frozenset(rows))
        if key not in self._tours:
            tour = quickest_tour(self.instance.times[slot], sorted(key[1]), self.instance.avoid_diagonals)
            self._tours[key] = self.passes_of(slot, tour)
        return self._tours[key]

    def run(self, slot: int, rows: Sequence[int]) -> tuple[float, list[Pass]]:
        """``rows`` flown in the given order, each in the better direction (dynamic programme)."""
        legs = self.of(slot)
        cost = legs.start[rows[0]].astype(float).copy()
        choice: list[np.ndarray] = []
        for previous, row in zip(rows, rows[1:]):
            step = legs.step[[2 * previous, 2 * previous + 1], row, :]      # (2 from, 2 to)
            total = cost[:, None] + step
            choice.append(np.argmin(total, axis=0))
            cost = total.min(axis=0)
        final = cost + legs.home[rows[-1]]
        direction = int(np.argmin(final))
        passes = [(rows[-1], direction)]
        for index in range(len(rows) - 2, -1, -1):
            direction = int(choice[index][direction])
            passes.append((rows[index], direction))
        return float(final.min()), passes[::-1]

    def flights(self, plan: SortiePlan) -> dict[int, list[float]]:
        return {slot: [self.flight(slot, s) for s in sorties]
                for slot, sorties in plan.sorties.items() if sorties}

    def key(self, plan: SortiePlan) -> tuple[float, float]:
        """(V, Σ of each UAV's last landing): smaller is better."""
        landings = timeline(self.fleet, self.flights(plan), plan.order, record=False).landings
        last: dict[int, float] = {}
        for (slot, _), land in landings.items():
            last[slot] = max(last.get(slot, 0.0), land)
        return max(last.values()), sum(last.values())

    def add_sortie(self, plan: SortiePlan, slot: int, passes: list[Pass]) -> None:
        """Append ``passes`` as ``slot``'s new last sortie, its task placed in the list where the crew would
        take it up: a first setup after the other setups, a swap before the first task that starts after
        the UAV lands (a task late in the serial list never fills an earlier gap)."""
        sorties = plan.sorties.setdefault(slot, [])
        sorties.append(passes)
        key = (slot, len(sorties))
        if len(sorties) == 1:
            setups = [i for i, (_, sortie) in enumerate(plan.order) if sortie == 1]
            plan.order.insert(setups[-1] + 1 if setups else 0, key)
            return
        line = timeline(self.fleet, self.flights(_without(plan, slot)), _renumbered(plan.order, *key))
        ready = line.landings[(slot, key[1] - 1)]
        starts = {(task.uav, task.sortie): task.start_s for task in line.tasks if task.operator is not None}
        after = plan.order.index((slot, key[1] - 1)) + 1
        later = (i for i in range(after, len(plan.order)) if starts[plan.order[i]] > ready)
        plan.order.insert(next(later, len(plan.order)), key)

    def feasible(self, plan: SortiePlan) -> bool:
        for slot, sorties in plan.sorties.items():
            limit = self.fleet.max_sorties(slot)
            if limit is not None and len(sorties) > limit:
                return False
            if any(not s or self.flight(slot, s) > self.cap(slot) * (1 + SAME) for s in sorties):
                return False
        return True


def sweep_order(rows: int, lines: Sequence[int] | None) -> list[int]:
    """Row positions (0-based) line by line across the area (``lines``: each row's sweep line)."""
    if lines is None:
        return list(range(rows))
    return sorted(range(rows), key=lambda r: (lines[r], r))


def far_first(costs: SortieCosts, sweep: Sequence[int]) -> list[list[int]]:
    """The sweep cut at its row nearest the base (:attr:`SortieCosts.trips`), that row the last of the longer
    part, each part from its far end in: the lanes of the far-rows-first construction (module docstring)."""
    cut = int(np.argmin([costs.trips[row] for row in sweep]))
    before, after = list(sweep[:cut]), list(sweep[cut + 1:])
    if len(before) > len(after):
        before.append(sweep[cut])
    else:
        after.insert(0, sweep[cut])
    return [part for part in (before, after[::-1]) if part]


def construct(costs: SortieCosts, slots: Sequence[int], sweep: Sequence[int], fill: float,
              land_by: float | None = None, strips: bool = False,
              lanes: Sequence[Sequence[int]] | None = None) -> SortiePlan | None:
    """Strip after strip (module docstring) with the UAVs ``slots``; with ``land_by`` every sortie is cut to
    land by then (a UAV that cannot fly the next row in time is done); with ``strips`` the rows are first
    split into one run of equal row counts per UAV, each UAV flying its own (the plan a crew makes by hand);
    with ``lanes`` (:func:`far_first`) each sortie flies on from the lane whose next row is the farthest from
    the base, instead of along ``sweep``. None when the rows are not all flown (batteries run out, or nobody
    can land by ``land_by``)."""
    fleet = costs.fleet
    crew = Crew(fleet, record=False)
    plan = SortiePlan({slot: [] for slot in slots})
    shared = [list(lane) for lane in lanes] if lanes is not None else [list(sweep)]
    queues = dict.fromkeys(slots, shared)
    if strips:
        cuts = np.linspace(0, len(sweep), len(slots) + 1).round().astype(int)
        queues = {slot: [list(sweep[cuts[i]:cuts[i + 1]])] for i, slot in enumerate(slots)}
    trips = costs.trips

    def lane_of(slot: int) -> list[int]:
        """The slot's lane with the farthest next row (an empty list when all its lanes are flown)."""
        return max(queues[slot], key=lambda lane: trips[lane[0]] if lane else -np.inf)

    done: set[int] = set()
    while any(lane for own in queues.values() for lane in own):
        options = []
        for slot in slots:
            sortie = len(plan.sorties[slot]) + 1
            limit = fleet.max_sorties(slot)
            spent = slot in done or not lane_of(slot) or (limit is not None and sortie > limit)
            placed = None if spent else crew.place(slot, sortie)
            if placed is not None:
                options.append((placed.takeoff_s, sortie, slots.index(slot), slot))
        if not options:
            return None
        takeoff, *_, slot = min(options)
        cap = costs.cap(slot) * fill
        if land_by is not None:
            cap = min(cap, land_by - takeoff)
        lane = lane_of(slot)
        flight, passes = _longest_run(costs, slot, lane, cap)
        if not passes:
            done.add(slot)
            continue
        del lane[:len(passes)]
        plan.sorties[slot].append(passes)
        plan.order.append((slot, len(plan.sorties[slot])))
        crew.serve(slot, len(plan.sorties[slot]), flight, recharge=True)
    plan.sorties = {slot: s for slot, s in plan.sorties.items() if s}
    return plan


def _longest_run(costs: SortieCosts, slot: int, remaining: Sequence[int],
                 cap: float) -> tuple[float, list[Pass]]:
    """The longest run of the next ``remaining`` rows one sortie of ``slot`` flies within ``cap``."""
    flight, passes = 0.0, []
    for count in range(1, len(remaining) + 1):
        trial_flight, trial = costs.run(slot, remaining[:count])
        if trial_flight > cap * (1 + SAME):
            break
        flight, passes = trial_flight, trial
    return flight, passes


def construct_by_deadline(costs: SortieCosts, slots: Sequence[int], sweep: Sequence[int], low: float,
                          high: float, should_stop: Callable[[], bool],
                          lanes: Sequence[Sequence[int]] | None = None) -> SortiePlan | None:
    """The construction (with ``lanes`` as :func:`construct`'s) with ``land_by`` at the least mission time it
    reaches, by bisection between ``low`` (a lower bound) and ``high``: sorties are cut so that everybody
    lands by then."""
    best = None
    for _ in range(BISECTIONS):
        if should_stop() or high - low <= max(1.0, low * 1e-4):
            break
        middle = (low + high) / 2
        plan = construct(costs, slots, sweep, 1.0, middle, lanes=lanes)
        if plan is None:
            low = middle
        else:
            best, high = plan, costs.key(plan)[0]
    return best


class LocalSearch:
    """Improves a plan of sorties until no move helps or ``deadline`` (time.monotonic()) passes."""

    def __init__(self, costs: SortieCosts, deadline: float, should_stop: Callable[[], bool],
                 on_better: Callable[[float], None] | None = None):
        self.costs, self.deadline, self.should_stop = costs, deadline, should_stop
        self.on_better = on_better or (lambda mission: None)

    def out_of_time(self) -> bool:
        return time.monotonic() >= self.deadline or self.should_stop()

    def improve(self, plan: SortiePlan) -> SortiePlan:
        best, best_key = plan, self.costs.key(plan)
        while not self.out_of_time():
            for candidate in self.moves(best):
                if self.out_of_time():
                    break
                if not self.costs.feasible(candidate):
                    continue
                key = self.costs.key(candidate)
                if _better(key, best_key):
                    best, best_key = candidate, key
                    self.on_better(key[0])
                    break
            else:
                break
        return best

    def critical(self, plan: SortiePlan) -> int:
        landings = timeline(self.costs.fleet, self.costs.flights(plan), plan.order, record=False).landings
        return max(landings, key=lambda flight: (landings[flight], flight))[0]

    def moves(self, plan: SortiePlan):
        """Candidate plans, the likeliest first (module docstring)."""
        slot = self.critical(plan)
        yield from self.merges(plan, slot)
        yield from self.handovers(plan, slot)
        yield from self.relocations(plan, slot)
        yield from self.earlier_tasks(plan, slot)

    def merges(self, plan: SortiePlan, slot: int):
        sorties = plan.sorties[slot]
        for index in range(len(sorties) - 1, 0, -1):
            merged = self.costs.ordered(slot, sorties[index - 1] + sorties[index])
            if self.costs.flight(slot, merged) <= self.costs.cap(slot):
                new = plan.copy()
                new.sorties[slot][index - 1:index + 1] = [merged]
                new.order = _renumbered(new.order, slot, len(sorties))
                yield new

    def handovers(self, plan: SortiePlan, slot: int):
        """The critical UAV's last sortie flown by another UAV instead, after its own sorties."""
        last = plan.sorties[slot][-1]
        for other in canonical_slots(self.costs.fleet):
            if other == slot:
                continue
            new = plan.copy()
            new.sorties[slot].pop()
            new.order.remove((slot, len(plan.sorties[slot])))
            if not new.sorties[slot]:
                del new.sorties[slot]
            self.costs.add_sortie(new, other, self.costs.ordered(other, last))
            yield new

    def relocations(self, plan: SortiePlan, slot: int):
        """One row of the critical UAV (its last sorties first) moved into another UAV's sortie, or into a new
        sortie after another UAV's last."""
        for index in range(len(plan.sorties[slot]) - 1, -1, -1):
            sortie = plan.sorties[slot][index]
            for position, (row, _) in enumerate(sortie):
                rest = sortie[:position] + sortie[position + 1:]
                for other in canonical_slots(self.costs.fleet):
                    if other == slot:
                        continue
                    sorties = plan.sorties.get(other, [])
                    for target, passes in [*enumerate(sorties), (len(sorties), [])]:
                        flight, grown = self.costs.insertion(other, passes, row)
                        if flight > self.costs.cap(other):
                            continue
                        yield self._moved(plan, (slot, index, rest), (other, target, grown))

    def _moved(self, plan: SortiePlan, source: tuple[int, int, list[Pass]],
               target: tuple[int, int, list[Pass]]) -> SortiePlan:
        """``plan`` with sortie ``index`` of ``slot`` become ``rest`` (gone when empty) and sortie ``target``
        of ``other`` become ``grown`` (a new last sortie when it is one past the last)."""
        (slot, index, rest), (other, number, grown) = source, target
        new = plan.copy()
        if number == len(new.sorties.get(other, [])):
            self.costs.add_sortie(new, other, grown)
        else:
            new.sorties[other][number] = grown
        if rest:
            new.sorties[slot][index] = rest
        else:
            del new.sorties[slot][index]
            new.order = _renumbered(new.order, slot, len(plan.sorties[slot]))
            if not new.sorties[slot]:
                del new.sorties[slot]
        return new

    def earlier_tasks(self, plan: SortiePlan, slot: int):
        """A task of the critical UAV one place earlier in the crew's list (each UAV's sorties in turn)."""
        for index in range(1, len(plan.order)):
            flight, before = plan.order[index], plan.order[index - 1]
            if flight[0] == slot and before[0] != slot:
                new = plan.copy()
                new.order[index - 1], new.order[index] = flight, before
                yield new


def _better(new: tuple[float, float], old: tuple[float, float]) -> bool:
    """V lower, or V the same and the landings sooner in total."""
    return new[0] < old[0] - SAME or (new[0] <= old[0] + SAME and new[1] < old[1] - SAME)


def _without(plan: SortiePlan, slot: int) -> SortiePlan:
    """``plan`` without ``slot``'s last sortie."""
    trimmed = plan.copy()
    trimmed.sorties[slot].pop()
    if not trimmed.sorties[slot]:
        del trimmed.sorties[slot]
    return trimmed


def _renumbered(order: list[FlightKey], slot: int, count: int) -> list[FlightKey]:
    """The task list once ``slot``'s ``count`` sorties became count − 1: its last task dropped."""
    return [flight for flight in order if flight != (slot, count)]
