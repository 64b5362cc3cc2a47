"""The clearance check (eq. 44): every flown line, sampled against the DEM, keeps MIN_CLEARANCE."""
from __future__ import annotations

from collections.abc import Sequence
from math import ceil, hypot

import numpy as np

from ..errors import PlanningError
from ..i18n import tr
from ..iterate import pairwise
from ..mission.plan import UavRoute
from .dem import Terrain

TOLERANCE_M = 1e-6


def sampled_line(points, times, spacing_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(n, 3) points along the line through ``points`` (x, y, height), at most ``spacing_m`` apart on each
    chord, both ends included, their times (linear along each chord) and the index of the chord each lies
    on (0 for the first point)."""
    samples, stamps = [np.asarray(points[:1], dtype=float)], [np.asarray(times[:1], dtype=float)]
    chords = [np.zeros(1, dtype=int)]
    for index, ((a, b), (t_a, t_b)) in enumerate(zip(pairwise(points), pairwise(times))):
        count = max(ceil(hypot(b[0] - a[0], b[1] - a[1]) / spacing_m - 1e-9), 1)
        fraction = np.arange(1, count + 1) / count
        samples.append(np.asarray(a, dtype=float) + fraction[:, None] * (np.asarray(b) - np.asarray(a)))
        stamps.append(t_a + fraction * (t_b - t_a))
        chords.append(np.full(count, index))
    return np.concatenate(samples), np.concatenate(stamps), np.concatenate(chords)


def required_clearance(points, chords: np.ndarray, clearance_m: float) -> np.ndarray:
    """What eq. 44 asks at each sample: ``clearance_m``, but only to stay above the ground (0) on the
    take-off climb and the landing descent — the first chord when the line starts on the ground at the
    base, the last when it ends there (their lane is the pilot's to check)."""
    need = np.full(len(chords), float(clearance_m))
    if points and points[0][2] == 0.0:
        need[chords == 0] = 0.0
    if len(points) > 1 and points[-1][2] == 0.0:
        need[(chords == len(points) - 2) & (np.arange(len(chords)) > 0)] = 0.0
    return need


def commanded_line(route: UavRoute) -> tuple[list, list]:
    """The line the mission files command, with its times: the flown line's vertical climb over the base
    (a multirotor's take-off), then straight from each commanded waypoint to the next at the altitudes an
    autopilot interpolates between them, then the vertical descent onto the base. It differs from the
    flown line where the plan changes height early on a way (eqs. 28, 41) and the autopilot spreads the
    change over the whole leg."""
    flown, marks = route.flown, route.flown.marks
    points, times = list(flown.points), list(flown.times or (0.0,) * len(flown.points))

    def over_base(order):
        run = []
        for index in order:
            if hypot(points[index][0] - points[0][0], points[index][1] - points[0][1]) > 1e-6:
                break
            run.append(index)
        return run

    climb, descent = over_base(range(len(points))), over_base(range(len(points) - 1, -1, -1))[::-1]
    line = [points[i] for i in climb] + [(*mark.xy, mark.alt_m) for mark in marks[1:-1]] + \
        [points[i] for i in descent]
    stamps = [times[i] for i in climb] + [mark.eta_s for mark in marks[1:-1]] + [times[i] for i in descent]
    return line, stamps


def _check_line(route: UavRoute, line, stamps, terrain: Terrain, what: str) -> float:
    """Raise where ``line`` (x, y, height; timed by ``stamps``) is lower than eq. 44 allows, naming
    MIN_CLEARANCE (``what`` says which line), or where the DEM has no elevation; else its least height above
    the ground off the take-off and the landing."""
    points, times, chords = sampled_line(line, stamps, terrain.spacing_m)
    ground = terrain.relative(points[:, 0], points[:, 1])
    if not np.all(np.isfinite(ground)):
        index = int(np.argmax(~np.isfinite(ground)))
        raise PlanningError(tr("The DEM has no elevation under the flight of UAV {k} at minute "
                               "{minute:.1f} (at {x:.0f}, {y:.0f} in the area's metric frame): give a "
                               "DEM that covers the base, the area and the way between them.").format(
            k=route.launch_order, minute=times[index] / 60, x=points[index, 0], y=points[index, 1]), "DEM")
    above = points[:, 2] - ground
    need = required_clearance(line, chords, terrain.min_clearance_m)
    short = above < need - TOLERANCE_M
    if np.any(short):
        index = int(np.argmax(short))
        raise PlanningError(tr("UAV {k} would pass {above:.1f} m above the ground at minute {minute:.1f} "
                               "(at {x:.0f}, {y:.0f} in the area's metric frame, {what}), less than "
                               "MIN_CLEARANCE {clearance:g} m: raise ALTITUDE, choose TERRAIN_MODE row or "
                               "follow, or a BASE with clear ground around it and on the way to the "
                               "area.").format(
            k=route.launch_order, above=above[index], minute=times[index] / 60, x=points[index, 0],
            y=points[index, 1], what=what, clearance=terrain.min_clearance_m), "MIN_CLEARANCE")
    return float(above[need > 0].min()) if np.any(need > 0) else float("inf")


def check_clearance(routes: Sequence[UavRoute], terrain: Terrain) -> float:
    """The least height above the ground on the routes' lines off the take-off and the landing, metres;
    raise a PlanningError naming MIN_CLEARANCE at the first point lower than eq. 44 allows
    (:func:`required_clearance`) on the line flown or on the line its mission commands
    (:func:`commanded_line`), or naming DEM where the DEM has no elevation."""
    least = float("inf")
    for route in routes:
        flown = route.flown
        times = flown.times or tuple(0.0 for _ in flown.points)
        least = min(least, _check_line(route, flown.points, times, terrain, tr("on the line planned")),
                    _check_line(route, *commanded_line(route), terrain,
                                tr("between two waypoints of its mission")))
    return least
