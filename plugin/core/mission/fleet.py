"""The UAV team: speeds, batteries, operators and the cumulative setup time of eq. 7.

Times are seconds, speeds metres per second. UAV ``k`` (1-based) is the k-th launched; with
``O`` operators its launch waits ``d_k = t_s·ceil(k/O)`` (eq. 7).
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from math import ceil, isfinite

from ..errors import PlanningError
from ..flight.vehicle import PAPER_MODEL, FlightModel
from ..i18n import tr


@dataclass(frozen=True)
class Uav:
    name: str
    speed_ms: float
    """V^k: ground speed along every edge, m/s."""
    max_flight_s: float
    """Battery endurance, seconds of flight (setup excluded)."""
    flight: FlightModel = PAPER_MODEL
    """How it flies (turns, lead-ins, climb, landing); the paper's straight lines by default."""
    reserve_fraction: float = 0.0
    """Share of the endurance never planned (``BATTERY_RESERVE`` / 100)."""
    batteries: int = 1
    """B_k: charged batteries at the base for this UAV (``BATTERIES``), one per sortie (eq. 33)."""

    @property
    def kind(self) -> tuple:
        """What makes two UAVs fly a plan differently: speed, flight model (its altitudes aside: a layer is
        the launch rank's, issue 16), usable battery and batteries."""
        return (self.speed_ms, replace(self.flight, altitude_m=0.0, transit_altitude_m=None),
                self.usable_flight_s, self.batteries)

    @property
    def usable_flight_s(self) -> float:
        """L_k of eq. 8: the endurance less the reserve, L_k = (1 − reserve)·endurance (eq. 18)."""
        return self.max_flight_s * (1.0 - self.reserve_fraction)


@dataclass(frozen=True)
class Fleet:
    uavs: tuple[Uav, ...]
    """In launch order: ``uavs[k-1]`` is UAV k."""
    operators: int
    setup_time_s: float
    launch_interval_s: float = 0.0
    """Least time between two take-offs from the base (``LAUNCH_INTERVAL``); 0: the paper's eq. 7."""
    swap_time_s: float = 180.0
    """t_w: one operator lands-checks a UAV, swaps its battery and relaunches it (``SWAP_TIME``, eq. 30)."""
    chargers: int = 0
    """C: field chargers, each charging one battery at a time (``CHARGERS``); 0: no charging (eq. 33)."""
    charge_time_s: float = 0.0
    """t_c: time to charge one spent battery (``CHARGE_TIME``, eq. 34)."""

    def __post_init__(self):
        if not self.uavs:
            raise PlanningError(tr("The fleet is empty: give at least one UAV."), "MAX_UAVS")
        if self.operators < 1:
            raise PlanningError(tr("OPERATORS must be at least 1 (the people preparing UAVs)."), "OPERATORS")
        if not isfinite(self.setup_time_s) or self.setup_time_s < 0:
            raise PlanningError(tr("SETUP_TIME must be zero or more minutes."), "SETUP_TIME")
        if not isfinite(self.launch_interval_s) or self.launch_interval_s < 0:
            raise PlanningError(tr("LAUNCH_INTERVAL must be zero or more seconds."), "LAUNCH_INTERVAL")
        if not isfinite(self.swap_time_s) or self.swap_time_s < 0:
            raise PlanningError(tr("SWAP_TIME must be zero or more minutes."), "SWAP_TIME")
        if self.chargers < 0:
            raise PlanningError(tr("CHARGERS must be zero or more."), "CHARGERS")
        if not isfinite(self.charge_time_s) or self.charge_time_s < 0 or \
                (self.chargers > 0 and self.charge_time_s <= 0):
            raise PlanningError(tr("CHARGE_TIME must be more than 0 minutes when there are CHARGERS."),
                                "CHARGE_TIME")
        for uav in self.uavs:
            _check_uav(uav)

    @property
    def size(self) -> int:
        """M: the number of UAVs available."""
        return len(self.uavs)

    def max_sorties(self, k: int) -> int | None:
        """How many sorties UAV ``k`` (0-based, table order) may fly: its batteries, or None (no limit)
        when field chargers recharge spent batteries (eq. 33)."""
        return None if self.chargers > 0 else self.uavs[k].batteries

    @property
    def one_kind(self) -> bool:
        """Every UAV flies alike (:attr:`Uav.kind`): which one launches k-th does not matter."""
        return len({uav.kind for uav in self.uavs}) == 1

    @property
    def single_sortie(self) -> bool:
        """True when every UAV flies one sortie at most: the paper's problem (eqs. 5–16)."""
        return self.chargers == 0 and all(uav.batteries == 1 for uav in self.uavs)

    def setup_delay(self, k: int) -> float:
        """Take-off time of the k-th launched UAV, seconds: d_k = t_s·ceil(k/O) (eq. 7), generalised so that
        two take-offs from the base are at least Δ_L = ``launch_interval_s`` apart:

            d_1 = t_s·ceil(1/O),   d_k = max(t_s·ceil(k/O), d_(k−1) + Δ_L)          (eq. 26)

        With Δ_L = 0 this is eq. 7; with Δ_L > 0 several operators' UAVs ready at once leave one by one.
        """
        delay = 0.0
        for rank in range(1, k + 1):
            ready = self.setup_time_s * ceil(rank / self.operators)
            delay = ready if rank == 1 else max(ready, delay + self.launch_interval_s)
        return delay

    @classmethod
    def uniform(cls, count: int, speed_ms: float, max_flight_s: float, operators: int,
                setup_time_s: float, flight: FlightModel = PAPER_MODEL,
                reserve_fraction: float = 0.0, launch_interval_s: float = 0.0, batteries: int = 1,
                swap_time_s: float = 180.0, chargers: int = 0, charge_time_s: float = 0.0) -> Fleet:
        """``count`` identical UAVs named "UAV 1" … "UAV M"."""
        if count < 1:
            raise PlanningError(tr("MAX_UAVS must be at least 1."), "MAX_UAVS")
        uavs = tuple(Uav(f"UAV {k}", speed_ms, max_flight_s, flight, reserve_fraction, batteries)
                     for k in range(1, count + 1))
        return cls(uavs, operators, setup_time_s, launch_interval_s, swap_time_s, chargers, charge_time_s)


def _check_uav(uav: Uav) -> None:
    """Refuse a UAV whose speed, endurance, batteries or reserve cannot fly."""
    if not isfinite(uav.speed_ms) or uav.speed_ms <= 0:
        raise PlanningError(
            tr("Speed of {name} must be more than 0 m/s.").format(name=uav.name), "SPEED")
    if not isfinite(uav.max_flight_s) or uav.max_flight_s <= 0:
        raise PlanningError(
            tr("Maximum flight time of {name} must be more than 0 min.").format(name=uav.name),
            "MAX_FLIGHT_TIME")
    if uav.batteries < 1:
        raise PlanningError(
            tr("{name} needs at least one charged battery (BATTERIES, or the fleet table's "
               "batteries column).").format(name=uav.name), "BATTERIES")
    if not (isfinite(uav.reserve_fraction) and 0 <= uav.reserve_fraction < 1):
        raise PlanningError(
            tr("BATTERY_RESERVE of {name} must be from 0 % to less than 100 %.").format(
                name=uav.name), "BATTERY_RESERVE")
