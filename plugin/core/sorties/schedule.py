"""The crew's timeline for a list of tasks: eqs. 30–34 made concrete.

A plan of sorties fixes, per UAV slot, the flight time of each of its sorties (eq. 29, holds included) and
one *task list*: the order in which the operators take up the tasks that prepare the sorties (the setup of a
UAV's first sortie, the swap before each later one). The list is served as crews work (a serial schedule):
each task in turn goes to an operator, as soon as its UAV has landed (eq. 31), its next battery is charged
(eq. 33) and an operator is free — the free operator who became free last, so the others stay free for tasks
that are ready sooner; the UAV takes off when the task is done, and no sooner than Δ_L after the take-off
before it in the list (eq. 32); a spent battery that will fly again goes to the charger free first when its
UAV lands (eq. 34).

Every schedule of eqs. 30–35 with Δ_L = 0 and no charger is matched or beaten by the list of its tasks in
the order they start: taken in that order, each task starts no later than it did (its UAV lands no later, by
induction, and one of the O operators, all busy until then only with tasks started before it, is free by
then). So searching task lists loses nothing there; with Δ_L > 0 the take-offs keep the order of the list.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from ..mission.fleet import Fleet
from ..mission.plan import CHARGE, LANDING, SETUP, SWAP, TAKEOFF, TASK_KINDS, Task

FlightKey = tuple[int, int]
"""(UAV slot in the fleet table, sortie 1 … n_k)."""


@dataclass(frozen=True)
class Timeline:
    takeoffs: dict[FlightKey, float]
    landings: dict[FlightKey, float]
    tasks: tuple[Task, ...]
    """Setups, swaps, take-offs, landings and charges, in time order."""

    @property
    def mission_s(self) -> float:
        """V of eq. 35: the last landing."""
        return max(self.landings.values(), default=0.0)


def battery_of(sortie: int, batteries: int) -> int:
    """The UAV's battery (1 … B_k) flown in ``sortie``: its batteries in turn (eq. 33)."""
    return (sortie - 1) % batteries + 1


def pick_operator(free: list[float], ready: float, served: list[int]) -> int:
    """The operator for a task ready at ``ready``: of those free by then, the one free last (then the one
    who has served fewest tasks, as eq. 7 hands UAV k to operator (k − 1) mod O + 1); else the one free
    first."""
    idle = [index for index, at in enumerate(free) if at <= ready]
    if idle:
        return max(idle, key=lambda index: (free[index], -served[index], -index))
    return min(range(len(free)), key=lambda index: (free[index], served[index], index))


def check_order(flights: Mapping[int, Sequence[float]], order: Sequence[FlightKey]) -> None:
    """Raise ValueError unless ``order`` lists every sortie of ``flights`` once, each UAV's in turn."""
    expected = {(slot, s) for slot, sorties in flights.items() for s in range(1, len(sorties) + 1)}
    if len(order) != len(expected) or set(order) != expected:
        raise ValueError(f"the task list {list(order)} does not list the sorties {sorted(expected)} once")
    seen: dict[int, int] = {}
    for slot, sortie in order:
        if sortie != seen.get(slot, 0) + 1:
            raise ValueError(f"sortie {sortie} of slot {slot} is listed before sortie {sortie - 1}")
        seen[slot] = sortie


@dataclass(frozen=True)
class _Placement:
    operator: int
    start_s: float
    end_s: float
    takeoff_s: float


class Crew:
    """The state of the serial schedule as tasks are served one by one (module docstring): appending a task
    at the end of the list never moves the ones before it, so plans are built and extended in place."""

    def __init__(self, fleet: Fleet, record: bool = True):
        self.fleet = fleet
        self.record = record
        self.operators = [0.0] * fleet.operators
        self.served = [0] * fleet.operators
        self.chargers = [0.0] * fleet.chargers
        self.charged: dict[FlightKey, float] = {}
        self.takeoffs: dict[FlightKey, float] = {}
        self.landings: dict[FlightKey, float] = {}
        self.tasks: list[Task] = []
        self.previous_takeoff: float | None = None

    def ready(self, slot: int, sortie: int) -> float | None:
        """When the task before ``sortie`` of ``slot`` may start (eqs. 31, 33); None without a battery."""
        ready = 0.0 if sortie == 1 else self.landings[(slot, sortie - 1)]
        batteries = self.fleet.uavs[slot].batteries
        if sortie > batteries:
            charged = self.charged.get((slot, sortie - batteries))
            if charged is None:
                return None
            ready = max(ready, charged)
        return ready

    def place(self, slot: int, sortie: int, not_before: float = 0.0) -> _Placement | None:
        """Where the task before ``sortie`` would go if served next, and when the UAV would take off."""
        ready = self.ready(slot, sortie)
        if ready is None:
            return None
        who = pick_operator(self.operators, ready, self.served)
        start = max(self.operators[who], ready)
        end = start + (self.fleet.setup_time_s if sortie == 1 else self.fleet.swap_time_s)
        takeoff = max(end, not_before)
        if self.previous_takeoff is not None and self.fleet.launch_interval_s > 0:
            takeoff = max(takeoff, self.previous_takeoff + self.fleet.launch_interval_s)
        return _Placement(who, start, end, takeoff)

    def serve(self, slot: int, sortie: int, flight_s: float, recharge: bool,
              not_before: float = 0.0) -> float:
        """Serve the task before ``sortie`` of ``slot`` (flying ``flight_s``); with ``recharge`` the battery
        it flies goes on a charger once it lands (eq. 34). Returns the landing time; ValueError without a
        battery."""
        placed = self.place(slot, sortie, not_before)
        if placed is None:
            raise ValueError(f"sortie {sortie} of slot {slot} has no charged battery")
        self.operators[placed.operator] = placed.end_s
        self.served[placed.operator] += 1
        batteries = self.fleet.uavs[slot].batteries
        self.previous_takeoff = self.takeoffs[(slot, sortie)] = placed.takeoff_s
        landing = self.landings[(slot, sortie)] = placed.takeoff_s + flight_s
        if recharge and self.chargers:
            charger = min(range(len(self.chargers)), key=lambda index: (self.chargers[index], index))
            begin = max(landing, self.chargers[charger])
            self.charged[(slot, sortie)] = self.chargers[charger] = begin + self.fleet.charge_time_s
            if self.record:
                self.tasks.append(Task(CHARGE, slot, sortie, begin, begin + self.fleet.charge_time_s,
                                       charger=charger + 1, battery=battery_of(sortie, batteries)))
        if self.record:
            battery = battery_of(sortie, batteries)
            self.tasks.append(Task(SETUP if sortie == 1 else SWAP, slot, sortie, placed.start_s, placed.end_s,
                                   operator=placed.operator + 1, battery=battery))
            self.tasks.append(Task(TAKEOFF, slot, sortie, placed.takeoff_s, placed.takeoff_s,
                                   battery=battery))
            self.tasks.append(Task(LANDING, slot, sortie, landing, landing, battery=battery))
        return landing

    def result(self) -> Timeline:
        tasks = sorted(self.tasks, key=lambda task: (task.start_s, TASK_KINDS.index(task.kind), task.uav,
                                                     task.sortie))
        return Timeline(dict(self.takeoffs), dict(self.landings), tuple(tasks))


def timeline(fleet: Fleet, flights: Mapping[int, Sequence[float]], order: Sequence[FlightKey],
             not_before: Mapping[FlightKey, float] | None = None, record: bool = True) -> Timeline:
    """The take-offs, landings and tasks of the sorties ``flights`` (slot → flight seconds of its sorties in
    turn, eq. 29) served in ``order`` (module docstring); a battery is recharged only when a later sortie
    flies it again. ``not_before`` holds a take-off back (the separation of :mod:`..plan_builder`). Without
    ``record`` the tasks are not listed (the search needs the landings only). Raises ValueError for a sortie
    without a charged battery (no charger, more sorties than batteries)."""
    check_order(flights, order)
    not_before = not_before or {}
    crew = Crew(fleet, record)
    for slot, sortie in order:
        reused = sortie + fleet.uavs[slot].batteries <= len(flights[slot])
        crew.serve(slot, sortie, flights[slot][sortie - 1], reused, not_before.get((slot, sortie), 0.0))
    return crew.result()
