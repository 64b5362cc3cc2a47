"""A mission plan: who flies which rows in which order, and when (the result of §3.2).

Pure data, metres and seconds. The launch schedule follows eq. 7: the operators start
preparing at t = 0, UAV k (the k-th launched) takes off at ``d_k`` and lands at ``d_k`` plus
its flight time; the mission time is the latest landing (the ``V`` of eqs. 5–6).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..geometry.rows import Point
from ..units import relative_gap
from .fleet import Uav

if TYPE_CHECKING:
    from .separation import SeparationReport

BASE = "base"
ROW_START = "row_start"
ROW_END = "row_end"
CLIMB = "climb"
"""Fixed-wing: where the take-off climb reaches the flight altitude (straight ahead from the base)."""
LEAD_IN = "lead_in"
"""Start of the straight run-in before a row, outside the area, camera still off."""
LEAD_OUT = "lead_out"
"""End of the straight run-out after a row, outside the area, camera already off."""
HOLD = "hold"
"""Where a UAV waits for its landing slot (``LANDING_INTERVAL``): a fixed wing circles, a multirotor hovers,
at its own altitude; the next mark (the approach, or the base) is where and when the wait ends."""
APPROACH = "approach"
"""Fixed-wing: start of the landing descent, at flight altitude, on the approach line to the base."""
TERRAIN = "terrain"
"""Along a row flown over terrain (issue 18, ``TERRAIN_MODE`` follow): a point of its height profile, camera
on, between its row_start and its row_end."""
MARK_KINDS = (BASE, CLIMB, LEAD_IN, ROW_START, TERRAIN, ROW_END, LEAD_OUT, HOLD, APPROACH)
"""Every kind of waypoint a flown route carries, in the order they can appear: base, [climb], then per row
[lead_in] row_start [terrain …] row_end [lead_out], then [hold], [approach], base."""


SETUP, SWAP, CHARGE, TAKEOFF, LANDING = "setup", "swap", "charge", "takeoff", "landing"
TASK_KINDS = (SETUP, SWAP, CHARGE, TAKEOFF, LANDING)


@dataclass(frozen=True)
class Task:
    """One line of the crew's schedule: seconds from mission start."""

    kind: str
    """One of :data:`TASK_KINDS`."""
    uav: int
    """The UAV: its launch order in a plan (its slot in the fleet table inside :mod:`..sorties.schedule`)."""
    sortie: int
    """The sortie the task prepares (setup, swap), flies (take-off, landing) or recharges the battery of."""
    start_s: float
    end_s: float
    operator: int | None = None
    """1 … O for setups and swaps; None for the rest."""
    charger: int | None = None
    """1 … C for charges."""
    battery: int | None = None
    """1 … B_k: the UAV's battery flown in the sortie (or charged)."""


@dataclass(frozen=True)
class Waypoint:
    kind: str
    """``"base"``, ``"row_start"`` (camera on) or ``"row_end"`` (camera off)."""
    xy: Point
    row_id: int | None
    eta_s: float
    """Seconds from mission start (t = 0 when the operators begin the first setup)."""
    alt_m: float = 0.0
    """Height above the base, metres (the base itself: 0, on the ground)."""


@dataclass(frozen=True)
class RowVisit:
    row_id: int
    reversed: bool
    """True when flown from the row's ``end`` (odd node) to its ``start`` (even node)."""


@dataclass(frozen=True)
class FlownPath:
    """What the UAV flies, turns and all: the line and the waypoints its mission file commands."""

    points: tuple[tuple[float, float, float], ...]
    """(x, y, height above the base) along the flight, arcs densified: the route line of the outputs."""
    marks: tuple[Waypoint, ...]
    """Every commanded point in flight order (kinds of :data:`MARK_KINDS`), with its ETA and height."""
    times: tuple[float, ...] = ()
    """Seconds from mission start at each vertex of :attr:`points` (the routes' M); empty when unknown."""

    @classmethod
    def straight_through(cls, waypoints: tuple[Waypoint, ...], altitude_m: float = 0.0) -> FlownPath:
        """The paper's flight: straight lines through ``waypoints`` at ``altitude_m``, each a mark."""
        return cls(tuple((wp.xy[0], wp.xy[1], altitude_m) for wp in waypoints), waypoints,
                   tuple(wp.eta_s for wp in waypoints))


@dataclass(frozen=True)
class UavRoute:
    launch_order: int
    """k: this UAV is the k-th launched (1-based)."""
    uav: Uav
    operator: int
    """Which operator (1..O) prepares it: ``(k - 1) mod O + 1``."""
    setup_start_s: float
    """When its operator starts preparing it: ``t_s·(ceil(k/O) − 1)``."""
    setup_delay_s: float
    """d_k = t_s·ceil(k/O): take-off time (eq. 7)."""
    flight_time_s: float
    """Σ C_ij / V^k over the route (the flight part of eq. 6; bounded by L_k in eq. 8), the flight
    model's leg times (:mod:`..flight.legs`)."""
    length_m: float
    """Horizontal length of the line flown (:attr:`flown`), turns, lead-ins, climb and approach included."""
    rows: tuple[RowVisit, ...]
    waypoints: tuple[Waypoint, ...]
    """The node sequence of §3.1: base, then a start and an end for each row in flight order, then base."""
    flown: FlownPath
    hold_s: float = 0.0
    """Seconds held at the hold point for a landing slot (``LANDING_INTERVAL``), in the flight time."""
    sortie: int = 1
    """Which of its UAV's sorties this is (1 … n_k, issue 17); one route per sortie."""

    @property
    def launch_s(self) -> float:
        return self.setup_delay_s

    @property
    def land_s(self) -> float:
        """T_k of eq. 6: setup delay plus flight time."""
        return self.setup_delay_s + self.flight_time_s

    @property
    def battery_fraction(self) -> float:
        """Share of the whole endurance used (at most 1 − the reserve)."""
        return self.flight_time_s / self.uav.max_flight_s


@dataclass(frozen=True)
class MissionPlan:
    base: Point
    routes: tuple[UavRoute, ...]
    """One per sortie of the launched UAVs, by launch order then sortie."""
    status: str
    """``"optimal"`` (the mission time proven: the gap is 0, or within the solve's mip_gap), ``"time limit"``
    (best plan found, not proven) or ``"feasible"`` (a valid plan whose mission time is not proven, e.g. a
    weighted objective of §3.2 proven optimal while its mission time stays above the bound)."""
    lower_bound_s: float | None
    """A proven lower bound on the mission time, seconds, when the solver gives one."""
    separation: SeparationReport | None = None
    """The space-time check of the routes (issue 16), None when not asked for."""
    unspaced_mission_s: float | None = None
    """The mission time before the landing slots and take-off delays that keep the UAVs apart."""
    tasks: tuple[Task, ...] = ()
    """The crew's schedule (issue 17): setups, swaps, charges, take-offs and landings in time order, UAVs
    by launch order."""

    @property
    def gap(self) -> float | None:
        """Relative gap between the plan and the proven lower bound (0 when optimal), None without a bound."""
        return relative_gap(self.mission_time_s, self.lower_bound_s)

    @property
    def mission_time_s(self) -> float:
        return max((route.land_s for route in self.routes), default=0.0)

    @property
    def uavs_used(self) -> int:
        return len({route.launch_order for route in self.routes})

    @property
    def sorties(self) -> int:
        return len(self.routes)
