"""An independent check of the line a route flies (issue 15), from its vertices and the UAV's model alone.

It shares no code with :mod:`..flight`: the length is the sum of the chords, the time the flight model
applied afresh to the line (a fixed-wing: horizontal length / v, its climb and descent flown along it;
a multirotor: every straight run between two corners flown stop to stop, eq. 22, plus its vertical climb
and descent, eq. 23, and on a sloped chord the seconds its climb or descent rate adds, eq. 43), each turn's
radius the circle through three consecutive vertices. Arcs are drawn
as chords, which fall short of the arc by less than :data:`CHORD_TOLERANCE` of the length flown.
"""
from __future__ import annotations

from collections.abc import Callable
from math import hypot, sqrt

from ..i18n import tr
from ..iterate import pairwise
from .plan import LEAD_IN, LEAD_OUT, ROW_END, ROW_START, TERRAIN, UavRoute

CHORD_TOLERANCE = 1e-4
"""Relative: a densified arc (a vertex every 2°) is shorter than the arc flown by < 5.1·10⁻⁵."""
EXACT = 1e-6
RADIUS_ROUNDING_M = 1e-5
"""Absolute slack on a turn's radius: the circle through three vertices a few centimetres apart on a 1 m
turn, at coordinates of 10⁶ m, is off by about 10⁻⁶ m."""
SAME_POINT_M = 1e-6


def _run_time(length_m: float, speed: float, acceleration: float | None) -> float:
    if acceleration is None:
        return length_m / speed
    if length_m * acceleration >= speed ** 2:
        return length_m / speed + speed / acceleration
    return 2.0 * sqrt(length_m / acceleration)


def _horizontal_runs(points, stops: frozenset[int] = frozenset()) -> list[float]:
    """Lengths of the straight horizontal runs of the line, split where it changes direction (a turn or
    a reversal), stops to climb or descend, or at the vertices ``stops`` (a commanded waypoint it stops at,
    even when the way on is straight ahead)."""
    runs, current, previous = [], 0.0, None
    for index, (a, b) in enumerate(pairwise(points)):
        dx, dy = b[0] - a[0], b[1] - a[1]
        step = hypot(dx, dy)
        if step <= SAME_POINT_M:
            if current > 0:
                runs.append(current)
            current, previous = 0.0, None
            continue
        direction = (dx / step, dy / step)
        turned = previous is not None and (
            abs(direction[0] * previous[1] - direction[1] * previous[0]) > 1e-9
            or direction[0] * previous[0] + direction[1] * previous[1] < 0)
        if previous is not None and (turned or index in stops):
            runs.append(current)
            current = 0.0
        current, previous = current + step, direction
    if current > 0:
        runs.append(current)
    return runs


def _stops(route: UavRoute) -> frozenset[int]:
    """The line's vertices where the route's multirotor stops: every mark but a row's terrain marks and,
    with a lead-in, the row's two ends (lead-in, row and lead-out are one segment at speed, eq. 22)."""
    indices = _vertex_indices(route)
    if indices is None:
        return frozenset()
    through = (TERRAIN, ROW_START, ROW_END) if route.uav.flight.lead_in_m > 0 else (TERRAIN,)
    return frozenset(i for i, mark in zip(indices, route.flown.marks) if mark.kind not in through)


def time_from_line(route: UavRoute) -> float:
    """Seconds to fly the route's line under its UAV's model, recomputed from the vertices."""
    model, speed, points = route.uav.flight, route.uav.speed_ms, route.flown.points
    if model.vehicle_type == "fixed_wing":
        return sum(hypot(b[0] - a[0], b[1] - a[1]) for a, b in pairwise(points)) / speed
    acceleration = model.acceleration_ms2
    seconds = sum(_run_time(run, speed, acceleration) for run in _horizontal_runs(points, _stops(route)))
    times = route.flown.times or (0.0,) * len(points)
    for (a, b), (t_a, t_b) in zip(pairwise(points), pairwise(times)):
        rate = model.climb_rate_ms if b[2] > a[2] else model.descent_rate_ms
        step = hypot(b[0] - a[0], b[1] - a[1])
        if step > SAME_POINT_M:
            if b[2] != a[2] and rate:
                seconds += max(abs(b[2] - a[2]) / rate - step / speed, 0.0)
            continue
        if b[2] != a[2]:
            seconds += abs(b[2] - a[2]) / rate if rate else 0.0
        else:
            seconds += t_b - t_a  # hovering for a landing slot
    return seconds


def _check_times(route: UavRoute, say: Callable[[str], None]) -> None:
    """The line's vertex times (its M): one per vertex, never going back, from take-off to landing, and
    each mark at the time of its vertex."""
    k, times = route.launch_order, route.flown.times
    if len(times) != len(route.flown.points):
        say(tr("UAV {k}: its line has {times} vertex times for {points} vertices.").format(
            k=k, times=len(times), points=len(route.flown.points)))
        return
    if any(b < a - EXACT for a, b in pairwise(times)) or abs(times[0] - route.launch_s) > EXACT * max(
            route.launch_s, 1.0) or abs(times[-1] - route.land_s) > EXACT * max(route.land_s, 1.0):
        say(tr("UAV {k}: the times along its line do not run from take-off to landing.").format(k=k))
    indices = _vertex_indices(route)
    if indices is not None and any(abs(times[i] - mark.eta_s) > EXACT * max(mark.eta_s, 1.0)
                                   for i, mark in zip(indices, route.flown.marks)):
        say(tr("UAV {k}: a waypoint's time is not its line's time there.").format(k=k))


def tightest_turn(points) -> float:
    """The smallest radius of the circle through three consecutive horizontal vertices (inf if none)."""
    flat = [(p[0], p[1]) for p in points]
    distinct = [p for p, q in zip(flat, [None, *flat]) if q is None or hypot(p[0] - q[0], p[1] - q[1]) > 1e-6]
    tightest = float("inf")
    for a, b, c in zip(distinct, distinct[1:], distinct[2:]):
        cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
        if abs(cross) <= 1e-9 * max(1.0, hypot(c[0] - a[0], c[1] - a[1])) ** 2:
            continue
        sides = hypot(b[0] - a[0], b[1] - a[1]) * hypot(c[0] - b[0], c[1] - b[1]) * hypot(c[0] - a[0],
                                                                                         c[1] - a[1])
        tightest = min(tightest, sides / (2.0 * abs(cross)))
    return tightest


def _vertex_indices(route: UavRoute) -> list[int] | None:
    """The index in the line of each mark, walking both in flight order; None when a mark is off it."""
    indices, cursor, points = [], 0, route.flown.points

    times = route.flown.times

    def at_mark(index: int, mark) -> bool:
        """The vertex is where the mark is (and, when the line is timed, when it is: a UAV may circle
        back over a point, e.g. to change layers)."""
        here = hypot(points[index][0] - mark.xy[0], points[index][1] - mark.xy[1]) <= 1e-6
        return here and (not times or abs(times[index] - mark.eta_s) <= EXACT * max(mark.eta_s, 1.0))

    for mark in route.flown.marks:
        while cursor < len(points) and not at_mark(cursor, mark):
            cursor += 1
        if cursor == len(points):
            return None
        # over one spot a UAV may climb, hover or descend: the vertex at the mark's own height
        same_spot = cursor
        while same_spot < len(points) and at_mark(same_spot, mark):
            if abs(points[same_spot][2] - mark.alt_m) <= 1e-6:
                cursor = same_spot
                break
            same_spot += 1
        indices.append(cursor)
        cursor += 1
    return indices


def _rows_straight(route: UavRoute, say: Callable[[str], None]) -> None:
    """Each row flown straight from its lead-in start to its lead-out end, with no vertex in between but
    the row's two ends and its terrain marks, and lead-ins of the model's length."""
    k, marks, lead = route.launch_order, route.flown.marks, route.uav.flight.lead_in_m
    indices = _vertex_indices(route)
    if indices is None:
        say(tr("UAV {k}: a waypoint of its mission is not on the line it flies.").format(k=k))
        return
    before = 1 if lead > 0 else 0
    for i, mark in enumerate(marks):
        if mark.kind != ROW_START:
            continue
        inner = next((j for j in range(i + 1, len(marks)) if marks[j].kind != TERRAIN), len(marks)) - i - 1
        expected = [LEAD_IN] * before + [ROW_START] + [TERRAIN] * inner + [ROW_END] + [LEAD_OUT] * before
        first, last = i - before, i - before + len(expected) - 1
        run = [m.kind for m in marks[max(first, 0):last + 1]]
        span = route.flown.points[indices[first]:indices[last] + 1] if run == expected else ()
        if len(span) != len(expected) or tightest_turn(span) != float("inf"):
            say(tr("UAV {k}: row {row} is not flown straight from its lead-in to its lead-out.").format(
                k=k, row=mark.row_id))
        elif lead > 0 and any(abs(hypot(q[0] - p[0], q[1] - p[1]) - lead) > EXACT * max(lead, 1.0)
                              for p, q in ((span[0], span[1]), (span[-2], span[-1]))):
            say(tr("UAV {k}: a lead-in or lead-out of row {row} is not {lead:.1f} m long.").format(
                k=k, row=mark.row_id, lead=lead))


def check_flown_route(route: UavRoute, say: Callable[[str], None]) -> None:
    """Recompute the route's length and flight time from its line, check its turns, its rows and its
    marks; ``say`` each problem in words."""
    k, model, points = route.launch_order, route.uav.flight, route.flown.points
    tolerance = CHORD_TOLERANCE if model.turns_on_arcs else EXACT
    length = sum(hypot(b[0] - a[0], b[1] - a[1]) for a, b in pairwise(points))
    if abs(length - route.length_m) > tolerance * max(route.length_m, 1.0):
        say(tr("UAV {k}: length is {reported:.3f} m, its line measures {measured:.3f} m.").format(
            k=k, reported=route.length_m, measured=length))
    seconds = time_from_line(route)
    if abs(seconds - route.flight_time_s) > tolerance * max(route.flight_time_s, 1.0):
        say(tr("UAV {k}: flight time is {reported:.3f} s, its line takes {measured:.3f} s.").format(
            k=k, reported=route.flight_time_s, measured=seconds))
    if model.turns_on_arcs and tightest_turn(points) < model.turn_radius_m * (1 - EXACT) - RADIUS_ROUNDING_M:
        say(tr("UAV {k} turns on a radius of {radius:.1f} m, tighter than its {limit:.1f} m.").format(
            k=k, radius=tightest_turn(points), limit=model.turn_radius_m))
    etas = [mark.eta_s for mark in route.flown.marks]
    if any(b < a - EXACT for a, b in pairwise(etas)):
        say(tr("UAV {k}: the times of its waypoints go backwards.").format(k=k))
    planned = [w for w in route.waypoints if w.kind in (ROW_START, ROW_END)]
    commanded = [w for w in route.flown.marks if w.kind in (ROW_START, ROW_END)]
    if len(planned) != len(commanded) or any(
            (a.kind, a.row_id) != (b.kind, b.row_id) or abs(a.eta_s - b.eta_s) > EXACT * max(a.eta_s, 1.0)
            or hypot(a.xy[0] - b.xy[0], a.xy[1] - b.xy[1]) > SAME_POINT_M
            for a, b in zip(planned, commanded)):
        say(tr("UAV {k}: the row ends of its mission are not those of its plan.").format(k=k))
    _rows_straight(route, say)
    if route.flown.times:
        _check_times(route, say)
