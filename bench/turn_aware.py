"""Turn-aware routing instances for the bound bench (issue 20, point 5): bench/route_bound.py --turn-aware.

Not a benchmark of its own: ``.venv/bin/python bench/turn_aware.py`` only lists the instances (rows, UAVs,
battery factor, today's combinatorial bound). Every instance's leg times come from the realistic
fixed-wing model of bench/flight_model.py (``realistic(speed)``: turn radius from a 30° bank, the default
lead-in and lead-out, climb 3 m/s and descent 2 m/s to and from 120 m) through the core's
``flight_times``: asymmetric, with every turn between rows flown as a Dubins path. Deterministic: no
clock and no random numbers.

- **Re-costed bench instances**: the bench/instances/*.json of 40 to 109 rows (:data:`RECOSTED`), loaded
  as bench/flight_model.py loads them (their rows, base, fleet, setups and operators, no reserve). Their
  batteries were sized for straight legs (bench/instances.py), so several are too short once the turns
  count: each battery is raised as bench/instances.py sizes them, by 5 % steps until back-and-forth
  blocks of rows fit (``paper_model.contiguous_tours``), from the instance's own (factor 1 where that
  fits already). The factor is reported.
- **survey-40x7**: the sample field's shape (resources/sample/field.gpkg, drawn by scripts/make_sample.py:
  900 m × 1600 m, one corner cut) in its own axes, its launch point, and the rows ``planmission`` lays out
  there with a 6.17 mm sensor behind a 23 mm lens at 120 m and 30 % side overlap: exactly 40 rows,
  22.5 m apart. Seven identical fixed wings at 15 m/s (``uav_count`` None: the plan may launch 1 … 7),
  30 min batteries less a 20 % reserve (planmission's default), one operator and a 2 min setup per UAV:
  the setups make each later launch cost time and the batteries make few UAVs too few, so the best plan
  launches most of the seven (the report says how many). Unlike planmission's default (full separation
  layers) every UAV flies at 120 m, so the seven are interchangeable.
- **survey-40x7-slots**: survey-40x7 with planmission's default spacing, take-offs and landings 30 s apart
  (``LAUNCH_INTERVAL``, ``LANDING_INTERVAL``) as the planner hands them to the routing: eq. 26's delays
  plus the landing offsets k·30 s of eq. 53 (routing/landing.py). Its V is the routing's (offset delays),
  its bound the spaced mission's (eqs. 55, 57).
"""
from __future__ import annotations

import runpy
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from shapely.geometry import Polygon

REPO = Path(__file__).resolve().parents[1]
FLIGHT = runpy.run_path(str(REPO / "bench" / "flight_model.py"))  # realistic(), load(); stages `uavcoverage`

from uavcoverage.plugin.core.flight.legs import flight_times
from uavcoverage.plugin.core.geometry.camera import Camera, footprint_width
from uavcoverage.plugin.core.geometry.decomposition import decompose
from uavcoverage.plugin.core.geometry.rows import Row
from uavcoverage.plugin.core.mission.fleet import Fleet
from uavcoverage.plugin.core.routing.bounds import mission_lower_bound
from uavcoverage.plugin.core.routing.instance import RoutingInstance
from uavcoverage.plugin.core.routing.landing import landing_offsets
from uavcoverage.plugin.core.routing.paper_model import contiguous_tours

INSTANCES = REPO / "bench" / "instances"
RECOSTED = ("rect-40", "convex-50", "concave-45", "tri-60", "convex-80", "rect-100", "concave-100")
"""The bench instances of 40–109 rows, fewest rows first (concave-45 has 55 rows, concave-100 109)."""
BATTERY_STEP = 1.05

SURVEY = "survey-40x7"
FIELD = ((-450.0, -800.0), (450.0, -800.0), (450.0, 640.0), (330.0, 800.0), (-450.0, 800.0))
FIELD_BASE = (-200.0, -950.0)
"""scripts/make_sample.py's field and launch point, in the field's own axes (metres)."""
SURVEY_CAMERA = Camera(sensor_width_mm=6.17, focal_length_mm=23.0)
SURVEY_ALTITUDE_M, SURVEY_OVERLAP = 120.0, 0.30
SURVEY_UAVS, SURVEY_SPEED_MS, SURVEY_BATTERY_S, SURVEY_RESERVE = 7, 15.0, 30 * 60.0, 0.20
SURVEY_OPERATORS, SURVEY_SETUP_S = 1, 2 * 60.0
SLOTTED = "survey-40x7-slots"
SLOT_INTERVAL_S = 30.0


@dataclass(frozen=True)
class TurnAware:
    """One instance of the turn-aware bench: its rows, base, fleet and routing instance."""

    name: str
    rows: tuple[Row, ...]
    base: tuple[float, float]
    fleet: Fleet
    instance: RoutingInstance
    battery_factor: float
    """The batteries of ``instance`` ÷ the fleet's usable flight time (1: the fleet's own)."""


def costed(name: str, rows: tuple[Row, ...], base: tuple[float, float], fleet: Fleet) -> TurnAware:
    """The routing instance of ``fleet`` flying ``rows`` from ``base`` with its flight model's leg times,
    every battery raised by 5 % steps until blocks of rows fit (see the module docstring)."""
    times = flight_times(base, rows, fleet)
    delays = np.array([fleet.setup_delay(k) for k in range(1, fleet.size + 1)], dtype=float)
    usable = np.array([uav.usable_flight_s for uav in fleet.uavs], dtype=float)
    factor = 1.0
    while contiguous_tours(RoutingInstance(times, delays, usable * factor)) is None:
        factor *= BATTERY_STEP
    return TurnAware(name, tuple(rows), base, fleet, RoutingInstance(times, delays, usable * factor), factor)


def recosted(name: str) -> TurnAware:
    """The bench instance ``name`` with the realistic fleet of bench/flight_model.py."""
    _, rows, base, _, real = FLIGHT["load"](INSTANCES / f"{name}.json")
    return costed(name, rows, base, real)


def survey() -> TurnAware:
    """survey-40x7 (module docstring)."""
    footprint = footprint_width(SURVEY_CAMERA, SURVEY_ALTITUDE_M)
    rows = decompose(Polygon(FIELD), footprint, SURVEY_OVERLAP).rows
    fleet = Fleet.uniform(SURVEY_UAVS, SURVEY_SPEED_MS, SURVEY_BATTERY_S, SURVEY_OPERATORS, SURVEY_SETUP_S,
                          flight=FLIGHT["realistic"](SURVEY_SPEED_MS), reserve_fraction=SURVEY_RESERVE)
    return costed(SURVEY, tuple(rows), FIELD_BASE, fleet)


def slotted_survey() -> TurnAware:
    """survey-40x7-slots (module docstring): its batteries fit (factor 1), as survey-40x7's do."""
    plain = survey()
    fleet = Fleet.uniform(SURVEY_UAVS, SURVEY_SPEED_MS, SURVEY_BATTERY_S, SURVEY_OPERATORS, SURVEY_SETUP_S,
                          flight=FLIGHT["realistic"](SURVEY_SPEED_MS), reserve_fraction=SURVEY_RESERVE,
                          launch_interval_s=SLOT_INTERVAL_S)
    delays = np.array([fleet.setup_delay(k) for k in range(1, fleet.size + 1)], dtype=float)
    offsets = landing_offsets(fleet.size, SLOT_INTERVAL_S)
    instance = RoutingInstance(plain.instance.times, delays + offsets, plain.instance.batteries,
                               landing_offsets=offsets, landing_interval_s=SLOT_INTERVAL_S)
    return TurnAware(SLOTTED, plain.rows, plain.base, fleet, instance, plain.battery_factor)


def instances(names: list[str] | None = None) -> list[TurnAware]:
    """The turn-aware instances (all, survey-40x7 and its slotted twin first, then by rows; or those named,
    in that order)."""
    wanted = names or [SURVEY, SLOTTED, *RECOSTED]
    makers = {SURVEY: survey, SLOTTED: slotted_survey}
    return [makers[name]() if name in makers else recosted(name) for name in wanted]


def main() -> None:
    for item in instances(sys.argv[1:]):
        print(f"{item.name}: {len(item.rows)} rows, M = {item.instance.slot_count}, battery × "
              f"{item.battery_factor:.3f} ({item.instance.batteries[0] / 60:.1f} min), "
              f"comb. bound {mission_lower_bound(item.instance):.1f} s")


if __name__ == "__main__":
    main()
