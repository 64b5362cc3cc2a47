"""The travel time of every leg of §3.1's graph under one UAV's flight model: the matrix C_ij / V^k grown
into the time the aircraft takes (issue 15).

The nodes stay the paper's (base, each row's two ends), so every formulation, bound and heuristic works
unchanged; only the times change, and they become asymmetric: entering a row at one end fixes the heading
the aircraft must have there, leaving it fixes the heading it has.

- **Row pass** (start → end or back): the row at speed v (camera on).
- **Lead-in / lead-out**: L_in metres straight along the row before its first end and after its second,
  outside the area, camera off, counted in the transit legs around the row.
- **Fixed-wing transit** (row i's second end → row j's first end): lead-out, the shortest Dubins path of
  radius r (eq. 19) from the lead-out end, heading along row i, to the lead-in start, heading along row j,
  then the lead-in; time = length / v.
- **Fixed-wing take-off**: a straight climb along the take-off heading θ (the landing heading: launch and
  recovery face the same wind) to the flight altitude H, c = v·H / w_c metres of ground at climb rate w_c
  (eq. 20), then a Dubins path to the first lead-in. **Landing**: a Dubins path to the approach start, a
  = v·H / w_d metres before the base against θ, then the straight descent at w_d to the base (eq. 21).
- **Multirotor**: straight segments, each flown from a stop to a stop with acceleration and braking a: a
  segment of D metres takes D / v + v / a when D ≥ v² / a, else 2·√(D / a) (eq. 22). Lead-in, row and
  lead-out are one such segment (the camera runs at full speed when L_in ≥ v² / 2a); the take-off climbs H at
  w_c over the base and the landing descends H at w_d (eq. 23).
- **Transit layer** (issue 16): the climb, the way to the first row, the way home, the hold and the approach
  at the UAV's own height H_t ≥ H; between the layer and the rows a fixed wing descends at w_d over the
  first v·(H_t − H)/w_d metres of the way to its first row and climbs at w_c over the first v·(H_t − H)/w_c
  of the way home, circling whole turns of radius r where the way is shorter; a multirotor descends and
  climbs vertically at the row's lead-in start and lead-out end (eq. 28).

- **Terrain** (issue 18, :mod:`..terrain`): each row flown at its own heights (eq. 40; a fixed wing's
  raised to its climb envelope, eq. 42), its lead-in and lead-out level at its ends' heights. Every leg
  between two heights changes them as the transit layer does (eq. 41, eq. 28's rule on any leg): a fixed
  wing over v·|Δz| / w metres, whole turns where the way is shorter, a multirotor |Δz| / w on the spot; a
  multirotor's row takes its climbs too (eq. 43).

With :data:`.vehicle.PAPER_MODEL` every term vanishes: r = 0, L_in = 0, no climb, descent or stops, and the
times are the paper's straight-line C_ij / V^k exactly.
"""
from __future__ import annotations

from collections.abc import Sequence
from math import atan2, cos, sin, sqrt

import numpy as np

from ..errors import PlanningError
from ..geometry.rows import Point, Row
from ..i18n import tr
from ..mission.fleet import Fleet, Uav
from ..terrain.profile import climb_delays, row_heights
from .dubins import dubins_lengths
from .vehicle import FIXED_WING, FlightModel


def stop_to_stop_time(distance_m, speed_ms: float, acceleration_ms2: float | None):
    """Seconds to fly ``distance_m`` from a stop to a stop (eq. 22): D / v + v / a once the UAV reaches v
    (D ≥ v² / a), 2·√(D / a) when it brakes before; D / v without an acceleration. Vectorised."""
    distance = np.asarray(distance_m, dtype=float)
    if acceleration_ms2 is None:
        return distance / speed_ms
    cruise = distance / speed_ms + speed_ms / acceleration_ms2
    short = 2.0 * np.sqrt(np.maximum(distance, 0.0) / acceleration_ms2)
    return np.where(distance >= speed_ms ** 2 / acceleration_ms2, cruise, short)


def time_into_segment(travelled_m: float, length_m: float, speed_ms: float,
                      acceleration_ms2: float | None) -> float:
    """Seconds from the stop at the start of a stop-to-stop segment of ``length_m`` until ``travelled_m``
    along it (the profile of eq. 22: accelerate at a, cruise at v, brake at a)."""
    if acceleration_ms2 is None:
        return travelled_m / speed_ms
    a, v = acceleration_ms2, speed_ms
    top = min(v, sqrt(a * length_m))
    ramp = top ** 2 / (2 * a)
    if travelled_m <= ramp:
        return sqrt(2 * travelled_m / a)
    if travelled_m <= length_m - ramp:
        return top / a + (travelled_m - ramp) / top
    left = max(length_m - travelled_m, 0.0)
    return 2 * top / a + (length_m - 2 * ramp) / top - sqrt(2 * left / a)


def row_heading(row: Row) -> float:
    """Math angle of the row flown forward (start → end), radians."""
    return atan2(row.end[1] - row.start[1], row.end[0] - row.start[0])


class LegModel:
    """One UAV's flight model laid over one graph: the poses at every node and the time of every leg."""

    def __init__(self, base: Point, rows: Sequence[Row], uav: Uav):
        self.base = np.asarray(base, dtype=float)
        self.rows = tuple(rows)
        self.uav = uav
        model = uav.flight
        self.model = model
        self.speed = uav.speed_ms
        lead = model.lead_in_m
        headings = np.array([row_heading(row) for row in self.rows])
        starts = np.array([row.start for row in self.rows], dtype=float).reshape(-1, 2)
        ends = np.array([row.end for row in self.rows], dtype=float).reshape(-1, 2)
        unit = np.stack([np.cos(headings), np.sin(headings)], axis=1)
        self.row_lengths = np.hypot(*(ends - starts).T)
        count = 2 * len(self.rows) + 1
        # Node k's entry pose (where the lead-in starts, heading into the row) and exit pose (where the
        # lead-out ends, heading out of it); the base's are filled by the take-off and landing below.
        self.entry_xy, self.exit_xy = np.zeros((count, 2)), np.zeros((count, 2))
        self.entry_heading, self.exit_heading = np.zeros(count), np.zeros(count)
        self.entry_xy[1::2], self.entry_heading[1::2] = starts - lead * unit, headings
        self.entry_xy[2::2], self.entry_heading[2::2] = ends + lead * unit, headings + np.pi
        self.exit_xy[2::2], self.exit_heading[2::2] = ends + lead * unit, headings
        self.exit_xy[1::2], self.exit_heading[1::2] = starts - lead * unit, headings + np.pi
        self.field_heading = float(headings[0]) if len(headings) else 0.0
        self._base_poses(model)
        self._heights(model)

    def _base_poses(self, model: FlightModel) -> None:
        """The take-off's end pose and the landing approach's start pose (eqs. 20–21)."""
        heading = model.landing_heading_rad if model.landing_heading_rad is not None else self.field_heading
        self.runway_heading = heading
        direction = np.array([cos(heading), sin(heading)])
        fixed_wing = model.vehicle_type == FIXED_WING
        self.climb_m = self.speed * model.transit_m / model.climb_rate_ms \
            if fixed_wing and model.climb_rate_ms else 0.0
        self.approach_m = self.speed * model.transit_m / model.descent_rate_ms \
            if fixed_wing and model.descent_rate_ms else 0.0
        self.exit_xy[0], self.exit_heading[0] = self.base + self.climb_m * direction, heading
        self.entry_xy[0], self.entry_heading[0] = self.base - self.approach_m * direction, heading

    def climb_slope(self) -> float | None:
        """The steepest slope a fixed wing flies a row at, either way: min(w_c, w_d) / v (eq. 42); None for
        a multirotor (it slows down instead, eq. 43) or without both rates."""
        model = self.model
        if model.vehicle_type != FIXED_WING or not (model.climb_rate_ms and model.descent_rate_ms):
            return None
        return min(model.climb_rate_ms, model.descent_rate_ms) / self.speed

    def _heights(self, model: FlightModel) -> None:
        """Each row's heights (eq. 40, 42) and each node's entry and exit height: a row end's, or the
        transit layer at the base (the climb's top and the approach's start)."""
        self.profiles = tuple(row_heights(row, model.altitude_m, self.climb_slope()) for row in self.rows)
        first = np.array([heights[0] for _, heights in self.profiles])
        last = np.array([heights[-1] for _, heights in self.profiles])
        self.node_z = np.full(2 * len(self.rows) + 1, model.transit_m)
        self.node_z[1::2], self.node_z[2::2] = first, last
        changes = self.node_z[None, :] != self.node_z[:, None]
        if model.vehicle_type == FIXED_WING and not model.turns_on_arcs and np.any(changes) and (
                model.climb_rate_ms or model.descent_rate_ms):
            raise PlanningError(tr("Rows at several heights need the fixed wing's TURN_RADIUS (more than "
                                   "0 m): it circles to climb or descend where the way between them is too "
                                   "short."),
                                "TURN_RADIUS")

    def height_change(self, rise_m):
        """What a change of ``rise_m`` metres of height takes (eqs. 28, 41): for a fixed wing the metres of
        ground it flies while climbing at w_c or descending at w_d; for a multirotor the seconds of a
        vertical climb or descent on the spot; 0 for a rate not given. Vectorised."""
        model, rise = self.model, np.asarray(rise_m, dtype=float)
        up = rise / model.climb_rate_ms if model.climb_rate_ms else np.zeros_like(rise)
        down = -rise / model.descent_rate_ms if model.descent_rate_ms else np.zeros_like(rise)
        seconds = np.where(rise > 0, up, np.where(rise < 0, down, 0.0))
        return self.speed * seconds if model.vehicle_type == FIXED_WING else seconds

    def leg_rise(self) -> np.ndarray:
        """(N, N) metres of height from each node's exit to each node's entry."""
        return self.node_z[None, :] - self.node_z[:, None]

    def lead_time(self) -> np.ndarray:
        """(R,) seconds of each row's lead-in (= its lead-out): L_in / v, or the accelerating part of the
        lead-in, row and lead-out segment of a multirotor (eq. 22)."""
        lead, model = self.model.lead_in_m, self.model
        if not model.stops_at_corners:
            return np.full(len(self.rows), lead / self.speed)
        return np.array([time_into_segment(lead, length + 2 * lead, self.speed, model.acceleration_ms2)
                         for length in self.row_lengths])

    def pass_time(self, reverse: bool = False) -> np.ndarray:
        """(R,) seconds over each row itself, end to end (from its end to its start with ``reverse``): L / v,
        a multirotor's part of its stop-to-stop run (eq. 22) and the seconds its climbs add (eq. 43)."""
        lead, model = self.model.lead_in_m, self.model
        if not model.stops_at_corners:
            return self.row_lengths / self.speed
        total = stop_to_stop_time(self.row_lengths + 2 * lead, self.speed, model.acceleration_ms2)
        return np.asarray(total) - 2 * self.lead_time() + np.array(
            [self.climb_delays(index, reverse).sum() for index in range(len(self.rows))])

    def climb_delays(self, index: int, reverse: bool) -> np.ndarray:
        """A multirotor's seconds beyond Δs / v on each piece of row ``index`` (0-based) flown forward or
        back (eq. 43); zeros for a fixed wing, whose heights follow its envelope (eq. 42)."""
        distances, heights = self.profiles[index]
        if reverse:
            distances, heights = distances[-1] - distances[::-1], heights[::-1]
        if self.model.vehicle_type == FIXED_WING:
            return np.zeros(len(distances) - 1)
        model = self.model
        return climb_delays(distances, heights, self.speed, model.climb_rate_ms, model.descent_rate_ms)

    def vertical_times(self) -> tuple[float, float]:
        """Seconds of a multirotor's climb over the base and descent onto it (eq. 23); 0 for a fixed-wing,
        whose climb and descent are flown along its path (eqs. 20–21)."""
        model = self.model
        if model.vehicle_type == FIXED_WING:
            return 0.0, 0.0
        climb = model.transit_m / model.climb_rate_ms if model.climb_rate_ms else 0.0
        descent = model.transit_m / model.descent_rate_ms if model.descent_rate_ms else 0.0
        return climb, descent

    def loiter_turns(self, length_m, ground_m: float):
        """Whole turns a fixed wing circles where a way of ``length_m`` is too short for ``ground_m`` of
        climb or descent (eq. 28); vectorised."""
        turn = 2 * np.pi * self.model.turn_radius_m
        short = np.maximum(ground_m - np.asarray(length_m, dtype=float), 0.0)
        return np.where(short > 1e-9, np.ceil(short / turn - 1e-12), 0.0)

    def connection_times(self) -> np.ndarray:
        """(N, N) seconds from each node's exit pose to each node's entry pose (no lead, no vertical)."""
        model = self.model
        exit_xy, entry_xy = self.exit_xy[:, None, :], self.entry_xy[None, :, :]
        if model.turns_on_arcs:
            length = dubins_lengths(np.broadcast_to(exit_xy, (len(self.exit_xy), len(self.entry_xy), 2)),
                                    self.exit_heading[:, None], np.broadcast_to(entry_xy, (
                                        len(self.exit_xy), len(self.entry_xy), 2)),
                                    self.entry_heading[None, :], model.turn_radius_m)
            turn = 2 * np.pi * model.turn_radius_m
            length += turn * self.loiter_turns(length, self.height_change(self.leg_rise()))
            return length / self.speed
        delta = entry_xy - exit_xy
        return np.asarray(stop_to_stop_time(np.hypot(delta[..., 0], delta[..., 1]), self.speed,
                                            model.acceleration_ms2 if model.stops_at_corners else None))

    def times(self) -> np.ndarray:
        """(N, N) seconds of every leg from node i to node j: the flight model's C_ij / V^k."""
        times = self.connection_times()
        lead = np.concatenate(([0.0], np.repeat(self.lead_time(), 2)))
        climb, descent = self.vertical_times()
        lead_out = lead + np.where(np.arange(len(lead)) == 0, climb + self.climb_m / self.speed, 0.0)
        lead_in = lead + np.where(np.arange(len(lead)) == 0, descent + self.approach_m / self.speed, 0.0)
        times = times + lead_out[:, None] + lead_in[None, :]
        if self.model.vehicle_type != FIXED_WING:
            times += self.height_change(self.leg_rise())
        for index, (forward, back) in enumerate(zip(self.pass_time(), self.pass_time(reverse=True))):
            start, end = 2 * index + 1, 2 * index + 2
            times[start, end], times[end, start] = forward, back
        np.fill_diagonal(times, 0.0)
        return times


def flight_times(base: Point, rows: Sequence[Row], fleet: Fleet) -> np.ndarray:
    """(M, N, N) seconds: each UAV's leg times under its own flight model (the coefficients of eqs. 6, 8).

    UAVs with the same speed and model share one computation."""
    cache: dict[tuple, np.ndarray] = {}
    layers = []
    for uav in fleet.uavs:
        key = (uav.speed_ms, uav.flight)
        if key not in cache:
            cache[key] = LegModel(base, rows, uav).times()
        layers.append(cache[key])
    return np.stack(layers)
