"""Separation in space and time between the UAVs of one plan (issue 16): where and when two come too close.

Each route is a 3-D line whose vertices carry their time (:attr:`.plan.FlownPath.times`), so between two
consecutive vertices a UAV moves in a straight line at constant velocity. Two UAVs *conflict* when, both in
the air, they are less than ``separation_m`` apart horizontally while less than ``altitude_step_m`` apart
vertically (eq. 27). For a pair, the times of both lines' vertices and a grid of ``step_s`` seconds over the
time both are airborne cut the window into intervals on each of which both move linearly: the relative
horizontal position is linear, so its closest approach on the interval has a closed form, and the vertical
gap is read at that instant. A UAV on the ground (before its take-off, after its landing) is not checked:
launches and landings are spaced by ``LAUNCH_INTERVAL`` and ``LANDING_INTERVAL`` instead.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .plan import UavRoute

SAMPLE_STEP_S = 1.0
"""The grid between vertex times: fine enough that a conflict's start and end are known to a second."""
MODES = ("transit_layers", "full_layers", "off")
"""``SEPARATION_MODE``: each UAV's transits on its own layer; everything on its own layer; no spacing."""


@dataclass(frozen=True)
class SeparationRules:
    """What a plan's UAVs keep between each other (issue 16); launch spacing is the fleet's (eq. 26)."""

    separation_m: float = 50.0
    """Least horizontal distance between two UAVs less than ``altitude_step_m`` apart vertically."""
    altitude_step_m: float = 10.0
    """Vertical distance between two altitude layers."""
    landing_interval_s: float = 30.0
    """Least time between two landings at the base: a UAV arriving sooner holds at its hold point."""
    resolve: bool = True
    """Space the landings and delay take-offs until no conflict is left; False only reports them."""


@dataclass(frozen=True)
class Conflict:
    """Two UAVs too close: from ``start_s`` to ``end_s``, closest at ``closest_s``."""

    uav_a: int
    uav_b: int
    """Launch orders, a < b."""
    start_s: float
    end_s: float
    closest_s: float
    distance_m: float
    """Horizontal distance at the closest moment."""
    xy: tuple[float, float]
    """Midway between the two at the closest moment."""
    alt_a_m: float
    alt_b_m: float
    sortie_a: int = 1
    sortie_b: int = 1
    """Which sortie of each UAV (issue 17)."""


@dataclass(frozen=True)
class SeparationReport:
    conflicts: tuple[Conflict, ...]
    min_separation_m: float | None
    """The least horizontal distance between two airborne UAVs less than the altitude step apart; None
    when no two ever are."""

    @property
    def safe(self) -> bool:
        return not self.conflicts


def _track(route: UavRoute) -> tuple[np.ndarray, np.ndarray]:
    times = np.asarray(route.flown.times, dtype=float)
    points = np.asarray(route.flown.points, dtype=float)
    if len(times) != len(points) or len(times) < 2:
        raise ValueError(f"route of UAV {route.launch_order} has no vertex times")
    return times, points


def _position(times: np.ndarray, points: np.ndarray, at: np.ndarray) -> np.ndarray:
    """(len(at), 3) positions by linear interpolation in time (vertices at one time: the last one)."""
    return np.stack([np.interp(at, times, points[:, axis]) for axis in range(3)], axis=1)


def _runs(flags: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) index of each run of consecutive True in ``flags``."""
    edges = np.diff(np.concatenate(([0], flags.astype(int), [0])))
    return list(zip(np.flatnonzero(edges == 1).tolist(), (np.flatnonzero(edges == -1) - 1).tolist()))


def _pair(a: UavRoute, b: UavRoute, separation_m: float, altitude_step_m: float, step_s: float):
    """(conflicts, least same-band distance or inf) of two routes."""
    (ta, pa), (tb, pb) = _track(a), _track(b)
    begin, end = max(ta[0], tb[0]), min(ta[-1], tb[-1])
    if end <= begin:
        return [], np.inf
    cuts = np.concatenate((np.arange(begin, end, step_s), ta[(ta > begin) & (ta < end)],
                           tb[(tb > begin) & (tb < end)], [end]))
    cuts = np.unique(cuts)
    # the last vertex at a repeated time is where the UAV is after it: sample just inside each interval
    da = _position(ta, pa, cuts[:-1]) - _position(tb, pb, cuts[:-1])
    db = _position(ta, pa, cuts[1:]) - _position(tb, pb, cuts[1:])
    rel0, change = da[:, :2], (db - da)[:, :2]
    span = np.einsum("ij,ij->i", change, change)
    fraction = np.where(span > 0, np.clip(-np.einsum("ij,ij->i", rel0, change) / np.where(span > 0, span, 1),
                                          0, 1), 0.0)
    closest = rel0 + fraction[:, None] * change
    horizontal = np.hypot(closest[:, 0], closest[:, 1])
    vertical = np.abs(da[:, 2] + fraction * (db - da)[:, 2])
    same_band = vertical < altitude_step_m
    least = float(horizontal[same_band].min()) if same_band.any() else np.inf
    conflicts = []
    for index, last in _runs(same_band & (horizontal < separation_m)):
        worst = index + int(np.argmin(horizontal[index:last + 1]))
        when = cuts[worst] + fraction[worst] * (cuts[worst + 1] - cuts[worst])
        where_a, where_b = _position(ta, pa, np.array([when]))[0], _position(tb, pb, np.array([when]))[0]
        middle = (where_a + where_b) / 2
        conflicts.append(Conflict(a.launch_order, b.launch_order, float(cuts[index]), float(cuts[last + 1]),
                                  float(when), float(horizontal[worst]), (float(middle[0]), float(middle[1])),
                                  float(where_a[2]), float(where_b[2]), a.sortie, b.sortie))
    return conflicts, least


def separation_report(routes: Sequence[UavRoute], separation_m: float, altitude_step_m: float,
                      step_s: float = SAMPLE_STEP_S) -> SeparationReport:
    """Every conflict between two routes of one plan (eq. 27), in time order, and the least separation."""
    conflicts: list[Conflict] = []
    least = np.inf
    ordered = sorted(routes, key=lambda route: (route.launch_order, route.sortie))
    for i, a in enumerate(ordered):
        for b in ordered[i + 1:]:
            if a.launch_order == b.launch_order:
                continue                        # one UAV's sorties never fly at once
            found, closest = _pair(a, b, separation_m, altitude_step_m, step_s)
            conflicts.extend(found)
            least = min(least, closest)
    conflicts.sort(key=lambda conflict: (conflict.start_s, conflict.uav_a, conflict.uav_b))
    return SeparationReport(tuple(conflicts), None if not np.isfinite(least) else float(least))
