"""An independent check of the crew's schedule of a plan of sorties (issue 17, point 5), from the plan's
routes and tasks and the fleet alone: nothing here comes from the scheduler (:mod:`..sorties.schedule`).

- Every sortie (UAV k, sortie s) has one preparing task — the setup (t_s) when s = 1, a swap (t_w) after —
  by an operator 1 … O, starting no sooner than the UAV landed from sortie s − 1 (eq. 31), and its take-off
  no sooner than that task ends (eq. 32); the take-off and landing tasks say when the route does.
- No operator does two tasks at once; no charger charges two batteries at once.
- Batteries (eqs. 33–34): sortie s flies battery ((s − 1) mod B_k) + 1; without chargers no UAV flies more
  sorties than it has batteries; with chargers, a battery flown again in sortie s was charged for t_c on a
  charger 1 … C, from no sooner than the landing of the sortie that spent it (s − B_k) to no later than the
  start of the swap that puts it in (before sortie s).
- Take-offs are at least Δ_L apart (eq. 32).
"""
from __future__ import annotations

from collections.abc import Callable, Sequence

from ..i18n import tr
from ..iterate import pairwise
from .fleet import Fleet
from .plan import CHARGE, LANDING, SETUP, SWAP, TAKEOFF, MissionPlan, Task

TOLERANCE_S = 1e-6


def _late(a: float, b: float) -> bool:
    """``a`` is later than ``b`` beyond rounding."""
    return a > b + TOLERANCE_S * max(1.0, abs(b))


def _overlapping(tasks: Sequence[Task]) -> Task | None:
    """The first task that starts before the one before it (in start order) ends, if any."""
    ordered = sorted(tasks, key=lambda task: (task.start_s, task.end_s))
    return next((b for a, b in pairwise(ordered) if _late(a.end_s, b.start_s)), None)


def check_crew(plan: MissionPlan, fleet: Fleet, say: Callable[[str], None]) -> None:
    """Say every way the plan's tasks break the module docstring's rules."""
    tasks = {(task.kind, task.uav, task.sortie): task for task in plan.tasks}
    if len(tasks) != len(plan.tasks):
        say(tr("The crew's schedule lists a task twice."))
    routes = {(route.launch_order, route.sortie): route for route in plan.routes}
    for (k, s), route in routes.items():
        _check_sortie(k, s, route, tasks, routes, fleet, say)
    for operator in range(1, fleet.operators + 1):
        clash = _overlapping([t for t in plan.tasks if t.kind in (SETUP, SWAP) and t.operator == operator])
        if clash is not None:
            say(tr("Operator {operator} starts a task for UAV {k} at {minute:.2f} min before finishing the "
                   "one before.").format(operator=operator, k=clash.uav, minute=clash.start_s / 60))
    if any(t.kind in (SETUP, SWAP) and not 1 <= (t.operator or 0) <= fleet.operators for t in plan.tasks):
        say(tr("A setup or swap has no operator 1 … {count}.").format(count=fleet.operators))
    _check_batteries(plan, tasks, routes, fleet, say)
    takeoffs = sorted(route.launch_s for route in plan.routes)
    if any(b - a < fleet.launch_interval_s * (1 - 1e-9) - TOLERANCE_S for a, b in pairwise(takeoffs)):
        say(tr("Two take-offs are less than {interval:g} s apart.").format(interval=fleet.launch_interval_s))


def _check_sortie(k: int, s: int, route, tasks: dict, routes: dict, fleet: Fleet,
                  say: Callable[[str], None]) -> None:
    kind, duration = (SETUP, fleet.setup_time_s) if s == 1 else (SWAP, fleet.swap_time_s)
    task = tasks.get((kind, k, s))
    if task is None:
        say(tr("UAV {k}, sortie {s}: no {task} before it.").format(k=k, s=s, task=kind))
        return
    if abs(task.end_s - task.start_s - duration) > TOLERANCE_S * max(1.0, duration):
        say(tr("UAV {k}, sortie {s}: the {task} takes {took:.1f} s, not {duration:.1f} s.").format(
            k=k, s=s, task=kind, took=task.end_s - task.start_s, duration=duration))
    previous = routes.get((k, s - 1))
    if s > 1 and previous is not None and _late(previous.land_s, task.start_s):
        say(tr("UAV {k}: the swap before sortie {s} starts before it has landed.").format(k=k, s=s))
    if _late(task.end_s, route.launch_s):
        say(tr("UAV {k}, sortie {s} takes off before its {task} is done.").format(k=k, s=s, task=kind))
    for when, what in ((route.launch_s, TAKEOFF), (route.land_s, LANDING)):
        marker = tasks.get((what, k, s))
        if marker is None or abs(marker.start_s - when) > TOLERANCE_S * max(1.0, when):
            say(tr("UAV {k}, sortie {s}: the schedule's {task} is not the route's.").format(
                k=k, s=s, task=what))


def _check_batteries(plan: MissionPlan, tasks: dict, routes: dict, fleet: Fleet,
                     say: Callable[[str], None]) -> None:
    uav_of = {route.launch_order: route.uav for route in plan.routes}
    for k, uav in uav_of.items():
        count = sum(1 for (number, _) in routes if number == k)
        if not fleet.chargers and count > uav.batteries:
            say(tr("UAV {k} flies {count} sorties with {batteries} batteries and no charger.").format(
                k=k, count=count, batteries=uav.batteries))
        for s in range(1, count + 1):
            flown = tasks.get((TAKEOFF, k, s))
            if flown is not None and flown.battery != (s - 1) % uav.batteries + 1:
                say(tr("UAV {k}, sortie {s} flies battery {battery}, not its turn's.").format(
                    k=k, s=s, battery=flown.battery))
            if s <= uav.batteries or not fleet.chargers:
                continue
            reused = s - uav.batteries
            charge = tasks.get((CHARGE, k, reused))
            spent = routes.get((k, reused))
            installed = tasks.get((SWAP, k, s))
            if charge is None or spent is None or installed is None:
                say(tr("UAV {k}, sortie {s} flies a battery that was never charged.").format(k=k, s=s))
                continue
            if abs(charge.end_s - charge.start_s - fleet.charge_time_s) > TOLERANCE_S * fleet.charge_time_s \
                    or _late(spent.land_s, charge.start_s) or _late(charge.end_s, installed.start_s) \
                    or not 1 <= (charge.charger or 0) <= fleet.chargers:
                say(tr("UAV {k}, sortie {s}: its battery is not charged between its landing and its "
                       "swap.").format(k=k, s=s))
    for charger in range(1, fleet.chargers + 1):
        clash = _overlapping([t for t in plan.tasks if t.kind == CHARGE and t.charger == charger])
        if clash is not None:
            say(tr("Charger {charger} charges two batteries at once.").format(charger=charger))
