"""Shorter plans for large instances: re-solve the latest UAV's region exactly, with its neighbours.

A plan's mission time is set by its latest-landing UAV c (eq. 5). Take c's rows together with
the rows of one or two UAVs flying nearby, at most :data:`REGION_ROWS` rows: on those rows and
those UAVs alone (their own setup delays and batteries, all of them launched) the min-max
problem is small enough for the exact set partitioning of :mod:`.set_partition`. Its optimum
is never later than the routes they fly now; when it lands them all earlier than c does now,
the plan takes it. Each accepted step removes one UAV from those landing at the plan's latest
time without adding any, so the sorted landing times fall lexicographically and the search
ends: when no neighbourhood of the latest UAV improves, at the deadline, or on cancel.

This is a large-neighbourhood search (Shaw 1998) whose neighbourhoods are solved to optimality;
it proves nothing about the whole instance.
"""
from __future__ import annotations

import time
from collections.abc import Callable
from itertools import combinations

import numpy as np

from .budget import REGION_STEP_MAX_S, TOLERANCE
from .graph import BASE_NODE, position_of
from .instance import RoutingInstance
from .set_partition import solve_by_partition

REGION_ROWS = 14
"""Most rows re-solved at once (the tour listing stays well under a second)."""
NEIGHBOURS = 3
"""UAVs nearest the latest one that may join its region (one or two at a time)."""


def _rows_of(tour: tuple[int, ...]) -> list[int]:
    """0-based rows of a tour (:mod:`.graph` numbering)."""
    return sorted({position_of(node) - 1 for node in tour if node != BASE_NODE})


def _nearest_slots(instance: RoutingInstance, tours, critical: int) -> list[int]:
    """Launched slots other than ``critical``, nearest first: least leg between any end of one
    of their rows and any end of one of ``critical``'s rows."""
    times = np.asarray(instance.times[critical], dtype=float)
    own = [node for node in tours[critical] if node != BASE_NODE]
    distance = {}
    for k, tour in enumerate(tours):
        if k != critical and tour:
            theirs = [node for node in tour if node != BASE_NODE]
            distance[k] = float(times[np.ix_(own, theirs)].min())
    return sorted(distance, key=distance.__getitem__)


def _regions(instance: RoutingInstance, tours, critical: int) -> list[tuple[int, ...]]:
    """Slot groups to re-solve: the latest UAV with one, then two of its nearest neighbours."""
    nearest = _nearest_slots(instance, tours, critical)[:NEIGHBOURS]
    groups = [(critical, *pick) for size in (1, 2, 0) for pick in combinations(nearest, size)]
    return [tuple(sorted(group)) for group in groups
            if sum(len(_rows_of(tours[k])) for k in group) <= REGION_ROWS]


def _resolve(instance: RoutingInstance, tours, slots: tuple[int, ...], solver_name: str, seconds: float,
             is_canceled: Callable[[], bool]):
    """The optimal tours of ``slots`` over their own rows (full numbering), or None."""
    rows = sorted(r for k in slots for r in _rows_of(tours[k]))
    region, nodes = instance.restricted(list(slots), [r + 1 for r in rows], uav_count=len(slots))
    local = {node: index for index, node in enumerate(nodes)}
    known = tuple(tuple(local[node] for node in tours[k]) for k in slots)
    found = solve_by_partition(region, known, solver_name, time.monotonic() + seconds, seconds, 0.0,
                               is_canceled)
    if found is None or not found.tours:
        return None
    return {k: tuple(nodes[i] for i in tour) for k, tour in zip(slots, found.tours)}


def improve_regions(instance: RoutingInstance, tours: tuple[tuple[int, ...], ...], solver_name: str,
                    deadline: float, is_canceled: Callable[[], bool],
                    on_progress: Callable[[float], None] | None = None) -> tuple[tuple[int, ...], ...]:
    """``tours`` with the latest UAV's regions re-solved while that lands it earlier (see above);
    never slower. ``on_progress(mission time)`` hears every improvement."""
    current = list(tours)
    while time.monotonic() < deadline and not is_canceled():
        lands = [instance.land_time(k, tour) for k, tour in enumerate(current)]
        latest = max(lands)
        critical = max(range(len(current)), key=lambda k: (lands[k], k))
        for slots in _regions(instance, current, critical):
            seconds = min(REGION_STEP_MAX_S, deadline - time.monotonic())
            if seconds <= 0 or is_canceled():
                break
            better = _resolve(instance, current, slots, solver_name, seconds, is_canceled)
            if better is not None and instance.mission_time(better) < latest * (1 - TOLERANCE):
                for k, tour in better.items():
                    current[k] = tour
                if on_progress is not None:
                    on_progress(instance.mission_time(current))
                break
        else:
            break
    return tuple(current)
