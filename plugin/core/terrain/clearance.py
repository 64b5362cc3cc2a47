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


def check_clearance(routes: Sequence[UavRoute], terrain: Terrain) -> float:
    """The least height above the ground on the routes' lines off the take-off and the landing, metres;
    raise a PlanningError naming MIN_CLEARANCE at the first point lower than eq. 44 allows
    (:func:`required_clearance`), or naming DEM where it has no elevation."""
    least = np.inf
    for route in routes:
        flown = route.flown
        times = flown.times or tuple(0.0 for _ in flown.points)
        points, stamps, chords = sampled_line(flown.points, times, terrain.spacing_m)
        ground = terrain.relative(points[:, 0], points[:, 1])
        if not np.all(np.isfinite(ground)):
            index = int(np.argmax(~np.isfinite(ground)))
            raise PlanningError(tr("The DEM has no elevation under the flight of UAV {k} at minute "
                                   "{minute:.1f} (at {x:.0f}, {y:.0f} in the area's metric frame): give a "
                                   "DEM that covers the base, the area and the way between them.").format(
                k=route.launch_order, minute=stamps[index] / 60, x=points[index, 0], y=points[index, 1]),
                "DEM")
        above = points[:, 2] - ground
        need = required_clearance(flown.points, chords, terrain.min_clearance_m)
        short = above < need - TOLERANCE_M
        if np.any(short):
            index = int(np.argmax(short))
            raise PlanningError(tr("UAV {k} would pass {above:.1f} m above the ground at minute "
                                   "{minute:.1f} (at {x:.0f}, {y:.0f} in the area's metric frame), less "
                                   "than MIN_CLEARANCE {clearance:g} m: raise ALTITUDE, choose TERRAIN_MODE "
                                   "row or follow, or a BASE with clear ground around it and on the way to "
                                   "the area.").format(
                k=route.launch_order, above=above[index], minute=stamps[index] / 60, x=points[index, 0],
                y=points[index, 1], clearance=terrain.min_clearance_m), "MIN_CLEARANCE")
        airborne = need > 0
        if np.any(airborne):
            least = min(least, float(above[airborne].min()))
    return float(least)
