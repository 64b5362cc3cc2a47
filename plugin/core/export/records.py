"""Plain WGS84 records the export writers read, and the file rules every writer shares.

The QGIS side reads the route and waypoint layers of a plan (§3.2: one closed tour per launched UAV,
base → rows → base, as flown: :data:`..mission.plan.MARK_KINDS`) and builds these records; the writers
never see a QGIS layer. Longitudes and latitudes are degrees (EPSG:4326), altitudes metres above the launch
point, times minutes from mission start (t = 0 when the operators begin the first setup, eq. 7).
"""
from __future__ import annotations

import os
import re
import secrets
import unicodedata
from collections.abc import Callable
from contextlib import suppress
from dataclasses import dataclass
from math import isfinite
from pathlib import Path
from typing import BinaryIO

from ..errors import PlanningError
from ..flight.vehicle import FIXED_WING, VEHICLE_TYPES
from ..i18n import tr
from ..mission.plan import (
    APPROACH,
    BASE,
    CLIMB,
    HOLD,
    LEAD_IN,
    LEAD_OUT,
    MARK_KINDS,
    ROW_END,
    ROW_START,
    TERRAIN,
)
from .palette import is_hex_color

LonLat = tuple[float, float]
LonLatAlt = tuple[float, float, float]

OUTPUT_PARAMETER = "OUTPUT"
"""The Processing parameter blamed when a file cannot be written."""


def _check_lon_lat(lon: float, lat: float) -> None:
    if not (isfinite(lon) and isfinite(lat) and -180 <= lon <= 180 and -90 <= lat <= 90):
        raise PlanningError(
            tr("Point ({lon}, {lat}) is not a WGS84 longitude/latitude in degrees: "
               "reproject to EPSG:4326 before exporting.").format(lon=lon, lat=lat))


def _positive_or_none(value: float | None) -> bool:
    return value is None or (isfinite(value) and value > 0)


@dataclass(frozen=True)
class ExportWaypoint:
    seq: int
    lon: float
    lat: float
    alt_m: float
    """Altitude relative to the launch point (ground), metres."""
    kind: str
    """One of :data:`..mission.plan.MARK_KINDS`: ``"base"``, ``"climb"``, ``"lead_in"``, ``"row_start"``
    (camera on), ``"row_end"`` (camera off), ``"lead_out"`` or ``"approach"``."""
    row_id: int | None
    """The row a row_start or row_end (and, when given, a lead_in or lead_out) belongs to."""
    eta_min: float

    def __post_init__(self):
        if self.kind not in MARK_KINDS:
            raise PlanningError(
                tr("Waypoint {seq} is of kind {kind}; it must be one of {kinds}.").format(
                    seq=self.seq, kind=self.kind, kinds=", ".join(MARK_KINDS)))
        if self.kind in (ROW_START, ROW_END) and self.row_id is None:
            raise PlanningError(
                tr("Waypoint {seq} starts or ends a row but names no row.").format(seq=self.seq))
        _check_lon_lat(self.lon, self.lat)
        if not isfinite(self.alt_m):
            raise PlanningError(tr("Waypoint {seq} has no valid altitude.").format(seq=self.seq))


def _route_order_error(route_name: str, waypoints: tuple[ExportWaypoint, ...]) -> str | None:
    """Why ``waypoints`` is not a flown tour, in words; ``None`` when it is.

    A tour is: base, [climb], then for each row [lead_in] row_start [terrain …] row_end [lead_out] (the
    terrain marks follow the ground along a terrain-following row, issue 18; the lead-in and
    lead-out, when they name a row, name that row), then [hold], [approach], base.
    """
    kinds = [waypoint.kind for waypoint in waypoints]
    if len(kinds) < 2 or kinds[0] != BASE or kinds[-1] != BASE:
        return tr("The route of {name} must start and end at the base.").format(name=route_name)
    inner = list(waypoints[1:-1])
    if inner and inner[0].kind == CLIMB:
        inner.pop(0)
    if inner and inner[-1].kind == APPROACH:
        inner.pop()
    if inner and inner[-1].kind == HOLD:
        inner.pop()
    for waypoint in inner:
        if waypoint.kind in (BASE, CLIMB, HOLD, APPROACH):
            where = {BASE: tr("only at the start and the end"), CLIMB: tr("only right after the take-off"),
                     HOLD: tr("only right before the landing"),
                     APPROACH: tr("only right before the landing")}[waypoint.kind]
            return tr("The route of {name} has a {kind} waypoint ({seq}) among its rows: a {kind} waypoint "
                      "comes {where}.").format(name=route_name, kind=waypoint.kind, seq=waypoint.seq,
                                               where=where)
    index = 0
    while index < len(inner):
        lead_in = inner[index] if inner[index].kind == LEAD_IN else None
        index += lead_in is not None
        along = index + 1
        while along < len(inner) and inner[along].kind == TERRAIN:
            along += 1
        pair = [inner[index], inner[along]] if along < len(inner) else []
        if (len(pair) < 2 or pair[0].kind != ROW_START or pair[1].kind != ROW_END
                or pair[0].row_id != pair[1].row_id):
            return tr("The route of {name} must fly each row from its row_start straight to its "
                      "row_end.").format(name=route_name)
        index = along + 1
        lead_out = inner[index] if index < len(inner) and inner[index].kind == LEAD_OUT else None
        index += lead_out is not None
        for lead in (lead_in, lead_out):
            if lead is not None and lead.row_id is not None and lead.row_id != pair[0].row_id:
                return tr("The route of {name}: {kind} waypoint {seq} names row {other}, but leads into or "
                          "out of row {row}.").format(name=route_name, kind=lead.kind, seq=lead.seq,
                                                      other=lead.row_id, row=pair[0].row_id)
    return None


@dataclass(frozen=True)
class ExportRoute:
    uav: int
    """k: launch order (1-based), as in eq. 7."""
    name: str
    color: str
    """``"#rrggbb"``."""
    waypoints: tuple[ExportWaypoint, ...]
    """In flight order: base, [climb], then per row [lead_in] row_start row_end [lead_out], then [approach],
    base again (the kinds in brackets are there or not per plan; the paper's model has none of them)."""
    launch_min: float
    land_min: float
    flight_min: float
    battery_pct: float
    length_m: float
    vehicle_type: str = FIXED_WING
    """``"fixed_wing"`` or ``"multirotor"`` (:data:`..flight.vehicle.VEHICLE_TYPES`)."""
    speed_ms: float | None = None
    """The planned speed of this UAV, m/s; ``None`` when unknown (a layer written before the flight model)."""
    path: tuple[LonLatAlt, ...] = ()
    """The line flown, turns and all: (lon, lat, metres above the launch point); empty when unknown."""
    sortie: int = 1
    """Which of its UAV's sorties this route is (issue 17): one mission file per sortie."""

    def __post_init__(self):
        if self.uav < 1:
            raise PlanningError(tr("UAV numbers start at 1, got {k}.").format(k=self.uav))
        if not is_hex_color(self.color):
            raise PlanningError(
                tr("Colour {colour} of {name} is not of the form #rrggbb.").format(colour=self.color,
                                                                                   name=self.name))
        if self.vehicle_type not in VEHICLE_TYPES:
            raise PlanningError(
                tr('{name} is of vehicle type "{vehicle}": it must be fixed_wing or multirotor.').format(
                    name=self.name, vehicle=self.vehicle_type), "VEHICLE_TYPE")
        if not _positive_or_none(self.speed_ms):
            raise PlanningError(tr("The speed of {name} must be more than 0 m/s, got {value}.").format(
                name=self.name, value=self.speed_ms), "SPEED")
        for lon, lat, alt in self.path:
            _check_lon_lat(lon, lat)
            if not isfinite(alt):
                raise PlanningError(tr("The flown line of {name} has a point without a valid height.").format(
                    name=self.name))
        problem = _route_order_error(self.name, self.waypoints)
        if problem is not None:
            raise PlanningError(problem)

    @property
    def row_ids(self) -> tuple[int, ...]:
        """The rows in the order this UAV flies them."""
        # A row_start always names its row (__post_init__); the `is not None` tells mypy so.
        return tuple(waypoint.row_id for waypoint in self.waypoints
                     if waypoint.kind == ROW_START and waypoint.row_id is not None)

    @property
    def altitude_m(self) -> float:
        """Flight altitude above the launch point: the highest waypoint (the base may be given at 0 m)."""
        return max(waypoint.alt_m for waypoint in self.waypoints)

    def marks(self, kind: str) -> tuple[ExportWaypoint, ...]:
        """The waypoints of ``kind``, in flight order."""
        return tuple(waypoint for waypoint in self.waypoints if waypoint.kind == kind)


@dataclass(frozen=True)
class ExportMission:
    title: str
    base: LonLat
    routes: tuple[ExportRoute, ...]
    area_rings: tuple[tuple[LonLat, ...], ...] = ()
    """The survey area: the outer ring first, then its holes; optional."""
    trigger_distance_m: float | None = None
    """Along-track photo spacing (front overlap); ``None`` when unknown."""
    cruise_speed_ms: float | None = None
    home_amsl_m: float | None = None
    """The launch point's ground elevation above sea level (from a DEM, issue 18): the writers then give
    altitudes above sea level, each the height above the launch point plus this; ``None``: heights above
    the launch point."""

    def __post_init__(self):
        _check_lon_lat(*self.base)
        for ring in self.area_rings:
            if len(set(ring)) < 3:
                raise PlanningError(tr("An area ring needs at least three distinct corners."))
            for lon, lat in ring:
                _check_lon_lat(lon, lat)
        if not _positive_or_none(self.trigger_distance_m):
            raise PlanningError(tr("The photo trigger distance must be more than 0 m, got {value}.").format(
                value=self.trigger_distance_m), "FRONT_OVERLAP")
        if self.home_amsl_m is not None and not isfinite(self.home_amsl_m):
            raise PlanningError(tr("The launch point's elevation must be a number of metres, got {value}.")
                                .format(value=self.home_amsl_m), "DEM")
        if not _positive_or_none(self.cruise_speed_ms):
            raise PlanningError(tr("The cruise speed must be more than 0 m/s, got {value}.").format(
                value=self.cruise_speed_ms), "SPEED")

    @property
    def has_sorties(self) -> bool:
        """Some UAV flies more than one sortie (issue 17): files and folders are named per sortie."""
        return any(route.sortie > 1 for route in self.routes)

    @property
    def uavs(self) -> list[int]:
        """The UAV numbers, in order."""
        return sorted({route.uav for route in self.routes})


_UNSAFE = re.compile(r"[^A-Za-z0-9_-]+")


def _safe_name(text: str) -> str:
    """``text`` in letters, digits, ``-`` and ``_`` only: accents dropped, other runs become one ``_``."""
    decomposed = unicodedata.normalize("NFKD", text)
    plain = "".join(char for char in decomposed if not unicodedata.combining(char))
    return _UNSAFE.sub("_", plain).strip("_-")


def mission_file_name(title: str, route: ExportRoute, ext: str, sorties: bool = False) -> str:
    """``"<safe title>_uav<k>.<ext>"``: ("Fazenda São João", UAV 2, "plan") → ``Fazenda_Sao_Joao_uav2.plan``;
    with ``sorties`` (a plan where some UAV flies several) ``Fazenda_Sao_Joao_uav2_s3.plan`` for its third.

    The title keeps letters, digits, ``-`` and ``_``; an empty result falls back to "mission".
    """
    extension = ext.lstrip(".")
    if not extension or _safe_name(extension) != extension:
        raise ValueError(f"not a file extension: {ext!r}")
    stem = _safe_name(title) or _safe_name(tr("mission"))
    sortie = f"_s{route.sortie}" if sorties else ""
    return f"{stem}_uav{route.uav}{sortie}.{extension}"


def _cannot_write(target: Path, error: OSError) -> PlanningError:
    return PlanningError(
        tr("Could not write {path} ({reason}). Choose a folder that exists and that you may "
           "write to.").format(path=target, reason=error.strerror or error), OUTPUT_PARAMETER)


def write_atomically(path: str | os.PathLike, write: Callable[[BinaryIO], object]) -> None:
    """Let ``write`` fill a new temporary file beside ``path``, then move it over ``path`` in one step.

    A failure at any point removes the temporary file, so ``path`` is either the complete new file or
    whatever it was before. Errors of the file system become a :class:`PlanningError` on ``OUTPUT``.
    """
    target = Path(path)
    temp = target.with_name(f".uavcoverage-{secrets.token_hex(8)}.tmp")
    created = False
    try:
        with open(temp, "xb") as stream:
            created = True
            write(stream)
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(temp, target)
        created = False
    except OSError as error:
        raise _cannot_write(target, error) from error
    finally:
        if created:
            with suppress(OSError):
                temp.unlink()
