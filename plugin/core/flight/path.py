"""The line a UAV flies along its tour and the waypoints its mission commands, from :mod:`.legs`' poses.

The line is what the outputs draw (route layer, KML): take-off climb, Dubins arcs (densified, vertices on
the circles), lead-ins, rows, lead-outs, approach and descent, with the height above the base; a row over
terrain (issue 18) has a vertex and a ``terrain`` mark at each sample of its heights (eqs. 40, 42). The marks
are the mission's waypoints (:data:`..mission.plan.MARK_KINDS`) with their times: row ends at the node
times of the plan, lead-in and lead-out ends and the climb and approach points from the same leg model.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from math import hypot

import numpy as np

from ..iterate import pairwise
from ..mission.plan import (
    APPROACH,
    BASE,
    CLIMB,
    HOLD,
    LEAD_IN,
    LEAD_OUT,
    ROW_END,
    ROW_START,
    TERRAIN,
    FlownPath,
    Waypoint,
)
from .dubins import Piece, dubins_pieces, trace
from .legs import LegModel, time_into_segment

XYZ = tuple[float, float, float]


@dataclass
class _Drawing:
    """The line, its vertex times and the marks as they grow, and the exact horizontal length flown."""

    points: list[XYZ] = field(default_factory=list)
    times: list[float] = field(default_factory=list)
    marks: list[Waypoint] = field(default_factory=list)
    length_m: float = 0.0

    def vertex(self, xy, z: float, t: float) -> None:
        """A vertex reached at ``t`` seconds (no length: a vertical move, a hover, or an arc's own)."""
        self.points.append((float(xy[0]), float(xy[1]), float(z)))
        self.times.append(float(t))

    def line_to(self, xy, z: float, t: float) -> None:
        last = self.points[-1]
        self.length_m += hypot(xy[0] - last[0], xy[1] - last[1])
        self.vertex(xy, z, t)

    def mark(self, kind: str, row_id: int | None, alt_m: float) -> None:
        """A mission waypoint at the last vertex, at its time."""
        x, y, _ = self.points[-1]
        self.marks.append(Waypoint(kind, (float(x), float(y)), row_id, float(self.times[-1]), float(alt_m)))


def _is_entry_leg(a: int, b: int) -> bool:
    """Whether the leg a → b leads into a row (not the pass along one, nor the way home)."""
    return b != 0 and (a == 0 or (a + 1) // 2 != (b + 1) // 2)


class _PathBuilder:
    def __init__(self, legs: LegModel, tour: Sequence[int], node_etas: np.ndarray, hold_s: float):
        self.legs, self.tour, self.etas = legs, tuple(tour), tuple(node_etas)
        model = legs.model
        self.transit = model.transit_m
        self.lead = model.lead_in_m
        self.lead_times = legs.lead_time()
        climb, descent = legs.vertical_times()
        self.climbs = bool(legs.climb_m > 0 or climb > 0)
        self.multirotor_climb, self.multirotor_descent = climb, descent
        self.hold_s = hold_s
        self.drawing = _Drawing()

    def row_of(self, node: int):
        return self.legs.rows[(node + 1) // 2 - 1]

    def lead_time_of(self, node: int) -> float:
        return float(self.lead_times[(node + 1) // 2 - 1])

    def connect(self, exit_node: int, entry_node: int, arrive_s: float) -> None:
        """Fly from the exit pose of one node to the entry pose of the next, arriving at ``arrive_s``: from
        the one's height to the other's (the transit layer and the rows', eq. 28, or two rows', eq. 41); on a
        Dubins path every vertex at its own time (constant speed) and height (constant climb or descent)."""
        legs = self.legs
        z_from, z_to = float(legs.node_z[exit_node]), float(legs.node_z[entry_node])
        change = float(legs.height_change(z_to - z_from))
        if legs.model.turns_on_arcs:
            self._arcs(exit_node, entry_node, arrive_s, (z_from, z_to, change), z_to > z_from)
        else:
            self._straight(entry_node, arrive_s, z_from, z_to, change)

    def _straight(self, entry_node: int, arrive_s: float, z_from: float, z_to: float,
                  vertical_s: float) -> None:
        """A straight way; a multirotor changes layer on the spot: climbing before it, descending after."""
        drawing, end = self.drawing, self.legs.entry_xy[entry_node]
        if z_to > z_from:
            drawing.vertex(drawing.points[-1], z_to, drawing.times[-1] + vertical_s)
            drawing.line_to(end, z_to, arrive_s)
        elif z_to < z_from:
            drawing.line_to(end, z_from, arrive_s - vertical_s)
            drawing.vertex(end, z_to, arrive_s)
        else:
            drawing.line_to(end, z_to, arrive_s)

    def _arcs(self, exit_node: int, entry_node: int, arrive_s: float, profile, loiter_first: bool) -> None:
        """The Dubins way, with whole turns on the spot where it is too short for the layer change."""
        legs, drawing = self.legs, self.drawing
        z_from, z_to, change = profile
        start, end = legs.exit_xy[exit_node], legs.entry_xy[entry_node]
        radius, heading = legs.model.turn_radius_m, float(legs.exit_heading[exit_node])
        pieces = list(dubins_pieces(start, heading, end, legs.entry_heading[entry_node], radius))
        turns = float(legs.loiter_turns(sum(piece.length for piece in pieces), change))
        if turns:
            loiter = Piece(1, 2 * np.pi * radius * turns)
            pieces = [loiter, *pieces] if loiter_first else [*pieces, loiter]
        total = sum(piece.length for piece in pieces)
        leave_s, flown = arrive_s - total / legs.speed, 0.0
        for piece in pieces:
            vertices, heading = trace(drawing.points[-1], heading, (piece,), radius,
                                      odd_steps=piece.length >= 2 * np.pi * radius)
            for step, xy in enumerate(vertices, start=1):
                along = flown + piece.length * step / len(vertices)
                height = z_to if change <= 0 else z_from + (z_to - z_from) * min(1.0, along / change)
                drawing.vertex(xy, height, leave_s + along / legs.speed)
            flown += piece.length
        drawing.points[-1] = (float(end[0]), float(end[1]), z_to)
        drawing.times[-1] = float(arrive_s)
        drawing.length_m += total

    def take_off(self) -> None:
        legs, drawing, launch = self.legs, self.drawing, self.etas[0]
        base = legs.base
        drawing.vertex(base, 0.0 if self.climbs else self.transit, launch)
        drawing.mark(BASE, None, 0.0)
        if self.multirotor_climb > 0:
            drawing.vertex(base, self.transit, launch + self.multirotor_climb)
        if legs.climb_m > 0:
            drawing.line_to(legs.exit_xy[0], self.transit, launch + legs.climb_m / legs.speed)
            drawing.mark(CLIMB, None, self.transit)

    def enter(self, node: int, eta_s: float) -> None:
        """Lead-in to the row end ``node`` (its first end), level at its height, and switch the camera on
        there."""
        row, height = self.row_of(node), float(self.legs.node_z[node])
        if self.lead > 0:
            self.drawing.mark(LEAD_IN, row.row_id, height)
            self.drawing.line_to(row.start if node % 2 == 1 else row.end, height, eta_s)
        self.drawing.mark(ROW_START, row.row_id, height)

    def along(self, first: int, second: int, leave_s: float, arrive_s: float) -> None:
        """The row from its end ``first`` to its end ``second``, camera on: a vertex and a ``terrain`` mark
        at each inner sample of its heights, timed by the flight model (constant speed; a multirotor's
        stop-to-stop run, eq. 22, and its climbs, eq. 43), then the row end."""
        legs, row = self.legs, self.row_of(first)
        index, reverse = (first + 1) // 2 - 1, first % 2 == 0
        distances, heights = legs.profiles[index]
        if reverse:
            distances, heights = distances[-1] - distances[::-1], heights[::-1]
        delays = np.concatenate(([0.0], np.cumsum(legs.climb_delays(index, reverse))))
        direction = (np.asarray(row.end) - np.asarray(row.start)) / max(row.length, 1e-12)
        origin = np.asarray(row.end if reverse else row.start, dtype=float)
        sign = -1.0 if reverse else 1.0
        model = legs.model
        for along, height, delay in zip(distances[1:-1], heights[1:-1], delays[1:-1]):
            if model.stops_at_corners:
                run = row.length + 2 * self.lead
                seconds = time_into_segment(self.lead + along, run, legs.speed, model.acceleration_ms2) \
                    - time_into_segment(self.lead, run, legs.speed, model.acceleration_ms2)
            else:
                seconds = along / legs.speed
            self.drawing.line_to(origin + sign * along * direction, float(height), leave_s + seconds + delay)
            self.drawing.mark(TERRAIN, row.row_id, float(height))
        self.drawing.line_to(row.start if second % 2 == 1 else row.end, float(heights[-1]), arrive_s)
        self.drawing.mark(ROW_END, row.row_id, float(heights[-1]))

    def leave(self, node: int, eta_s: float) -> None:
        """Lead-out from the row end ``node`` (its second end), level at its height, camera off."""
        if self.lead > 0:
            height = float(self.legs.node_z[node])
            self.drawing.line_to(self.legs.exit_xy[node], height, eta_s + self.lead_time_of(node))
            self.drawing.mark(LEAD_OUT, self.row_of(node).row_id, height)

    def hold(self, until_s: float) -> None:
        """Wait for the landing slot at the hold point, on the UAV's transit layer: a fixed wing circles
        (whole turns of its turn radius, left, from the approach start), a multirotor hovers."""
        legs, drawing = self.legs, self.drawing
        drawing.mark(HOLD, None, self.transit)
        radius, (x, y, z) = legs.model.turn_radius_m, drawing.points[-1]
        if legs.model.turns_on_arcs:
            turns = round(self.hold_s * legs.speed / (2 * np.pi * radius))
            begin = drawing.times[-1]
            vertices, _ = trace((x, y), legs.runway_heading, [Piece(1, 2 * np.pi * radius * turns)], radius,
                                odd_steps=True)
            for step, xy in enumerate(vertices, start=1):
                drawing.vertex(xy, z, begin + (until_s - begin) * step / len(vertices))
            drawing.points[-1] = (x, y, z)
            drawing.length_m += 2 * np.pi * radius * turns
        else:
            drawing.vertex((x, y), z, until_s)

    def land(self, eta_s: float) -> None:
        """From the approach start (fixed-wing) or over the base (multirotor) down to the base."""
        legs, drawing = self.legs, self.drawing
        base = legs.base
        if legs.approach_m > 0:
            drawing.mark(APPROACH, None, self.transit)
            drawing.line_to(base, 0.0, eta_s)
        elif self.multirotor_descent > 0:
            drawing.vertex(base, 0.0, eta_s)
        drawing.mark(BASE, None, 0.0)

    def home(self, node: int, leave_s: float, land_s: float) -> None:
        """Lead-out, the way to the approach start or over the base, the hold if any, the landing."""
        legs = self.legs
        self.leave(node, leave_s)
        final = legs.approach_m / legs.speed + self.multirotor_descent
        self.connect(node, 0, land_s - self.hold_s - final)
        if self.hold_s > 0:
            self.hold(land_s - final)
        self.land(land_s)

    def build(self) -> tuple[FlownPath, float]:
        tour, etas = self.tour, self.etas
        self.take_off()
        for index, (a, b) in enumerate(pairwise(tour)):
            arrival = etas[index + 1]
            if _is_entry_leg(a, b):
                if a != 0:
                    self.leave(a, etas[index])
                self.connect(a, b, arrival - self.lead_time_of(b))
                self.enter(b, arrival)
            elif b != 0:
                self.along(a, b, etas[index], arrival)
            else:
                self.home(a, etas[index], arrival)
        drawing = self.drawing
        return FlownPath(tuple(drawing.points), tuple(drawing.marks), tuple(drawing.times)), drawing.length_m


def flown_path(legs: LegModel, tour: Sequence[int], node_etas,
               hold_s: float = 0.0) -> tuple[FlownPath, float]:
    """The line (with each vertex's time) and marks of ``tour`` (nodes base → … → base) and its exact
    horizontal length, metres.

    ``node_etas`` are the seconds from mission start at each node of the tour (launch, each row end,
    landing), from the leg times of :meth:`.LegModel.times`; the landing's includes ``hold_s``, the wait
    for the landing slot at the hold point (for a fixed wing a whole number of turns of its circle).
    """
    return _PathBuilder(legs, tour, np.asarray(node_etas, dtype=float), hold_s).build()
