"""KML 2.2 and KMZ for Google Earth: the plan of §3.2 drawn as one folder per launched UAV.

Each folder holds the UAV's closed tour as a line — the line it flies, turns, lead-ins, climb and approach
included, when the route carries it (:attr:`.records.ExportRoute.path`), else straight between its
waypoints — and its waypoints as points, at their height above the launch point (``relativeToGround``), or
in metres above sea level (``absolute``) when the mission carries the launch point's elevation from a DEM,
in the UAV's colour: the row ends as circles, the other commanded points (end of the climb, lead-ins,
lead-outs, start of the approach) as smaller diamonds. The survey area and the
base sit outside the folders, on the ground.
"""
from __future__ import annotations

import os
import xml.etree.ElementTree as ET  # nosec B405  # used only to WRITE KML; the plugin parses no XML with it
import zipfile
from collections.abc import Iterable
from pathlib import Path
from typing import BinaryIO

from ..flight.vehicle import FIXED_WING
from ..i18n import tr
from ..mission.plan import APPROACH, BASE, CLIMB, HOLD, LEAD_IN, LEAD_OUT, ROW_END, ROW_START, TERRAIN
from .palette import kml_color
from .records import (
    ExportMission,
    ExportRoute,
    ExportWaypoint,
    LonLat,
    write_atomically,
)

NS = "http://www.opengis.net/kml/2.2"
ET.register_namespace("", NS)

FLIGHT_ALTITUDE_MODE = "relativeToGround"
ABSOLUTE_ALTITUDE_MODE = "absolute"
"""With a DEM (:attr:`.records.ExportMission.home_amsl_m`): the flight in metres above sea level."""
GROUND_ALTITUDE_MODE = "clampToGround"
ROUTE_WIDTH = "3"
AREA_WIDTH = "2"
AREA_COLOR = "#ffffff"
WAYPOINT_ICON = "http://maps.google.com/mapfiles/kml/shapes/placemark_circle.png"
TRANSIT_ICON = "http://maps.google.com/mapfiles/kml/shapes/open-diamond.png"
"""Icon of the commanded points off the rows (climb, lead-in, lead-out, approach): the camera is off."""
ROW_KINDS = (BASE, ROW_START, ROW_END)
BASE_ICON = "http://maps.google.com/mapfiles/kml/shapes/airports.png"
BASE_STYLE = "base"
AREA_STYLE = "area"
KMZ_DOCUMENT = "doc.kml"

Coordinate = tuple[float, float, float]


def _sub(parent: ET.Element, tag: str, text: str | None = None, **attrib: str) -> ET.Element:
    element = ET.SubElement(parent, f"{{{NS}}}{tag}", attrib)
    element.text = text
    return element


def _coordinates(points: Iterable[Coordinate]) -> str:
    """KML's ``lon,lat,alt`` tuples: 8 decimals of a degree (about 1 mm), altitude to the millimetre."""
    return " ".join(f"{lon:.8f},{lat:.8f},{alt:.3f}" for lon, lat, alt in points)


def _style_id(route: ExportRoute, kind: str = ROW_START) -> str:
    """``uav<k>`` for the route line and the row ends, ``uav<k>-transit`` for the other waypoints."""
    return f"uav{route.uav}" if kind in ROW_KINDS else f"uav{route.uav}-transit"


def _point_style(document: ET.Element, style_id: str, colour: str, icon: str, icon_scale: str,
                 label_scale: str) -> ET.Element:
    """A shared style for one UAV's points: its icon and label in the UAV's colour."""
    style = _sub(document, "Style", id=style_id)
    icon_style = _sub(style, "IconStyle")
    _sub(icon_style, "color", colour)
    _sub(icon_style, "scale", icon_scale)
    _sub(_sub(icon_style, "Icon"), "href", icon)
    label_style = _sub(style, "LabelStyle")
    _sub(label_style, "color", colour)
    _sub(label_style, "scale", label_scale)
    return style


def _add_styles(document: ET.Element, mission: ExportMission) -> None:
    """Two shared styles per UAV (``uav<k>``, ``uav<k>-transit``), one for the base and one for the area."""
    for route in mission.routes:
        colour = kml_color(route.color)
        style = _point_style(document, _style_id(route), colour, WAYPOINT_ICON, "0.8", "0.7")
        line_style = _sub(style, "LineStyle")
        _sub(line_style, "color", colour)
        _sub(line_style, "width", ROUTE_WIDTH)
        _point_style(document, _style_id(route, LEAD_IN), colour, TRANSIT_ICON, "0.6", "0.6")
    base = _sub(document, "Style", id=BASE_STYLE)
    base_icon = _sub(base, "IconStyle")
    _sub(base_icon, "scale", "1.2")
    _sub(_sub(base_icon, "Icon"), "href", BASE_ICON)
    area = _sub(document, "Style", id=AREA_STYLE)
    area_line = _sub(area, "LineStyle")
    _sub(area_line, "color", kml_color(AREA_COLOR))
    _sub(area_line, "width", AREA_WIDTH)
    area_fill = _sub(area, "PolyStyle")
    _sub(area_fill, "fill", "0")
    _sub(area_fill, "outline", "1")


def _placemark(parent: ET.Element, name: str, style: str, description: str | None = None) -> ET.Element:
    placemark = _sub(parent, "Placemark")
    _sub(placemark, "name", name)
    if description is not None:
        _sub(placemark, "description", description)
    _sub(placemark, "styleUrl", f"#{style}")
    return placemark


def _route_description(route: ExportRoute) -> str:
    """HTML lines (escaped by the XML writer, as KML allows) with the schedule of eqs. 6–8."""
    rows = ", ".join(str(row_id) for row_id in route.row_ids)
    return "<br>".join((
        tr("Launch: {minutes:.1f} min after the start of the mission").format(minutes=route.launch_min),
        tr("Landing: {minutes:.1f} min").format(minutes=route.land_min),
        tr("Flight time: {minutes:.1f} min").format(minutes=route.flight_min),
        tr("Battery use: {percent:.0f} %").format(percent=route.battery_pct),
        tr("Length: {km:.2f} km").format(km=route.length_m / 1000),
        tr("Vehicle: {vehicle}").format(
            vehicle=tr("fixed-wing") if route.vehicle_type == FIXED_WING else tr("multirotor")),
        *((tr("Speed: {speed:.1f} m/s").format(speed=route.speed_ms),) if route.speed_ms is not None else ()),
        tr("Rows in flight order: {rows}").format(rows=rows),
    ))


def _waypoint_what(waypoint: ExportWaypoint) -> str:
    row = waypoint.row_id
    if waypoint.kind == ROW_START:
        return tr("Row {row} start, camera on").format(row=row)
    if waypoint.kind == ROW_END:
        return tr("Row {row} end, camera off").format(row=row)
    if waypoint.kind == TERRAIN:
        return tr("Along row {row}, following the ground, camera on").format(row=row)
    if waypoint.kind == LEAD_IN:
        return (tr("Lead-in to row {row}, camera off").format(row=row) if row is not None
                else tr("Lead-in to the next row, camera off"))
    if waypoint.kind == LEAD_OUT:
        return (tr("Lead-out of row {row}, camera off").format(row=row) if row is not None
                else tr("Lead-out of the row, camera off"))
    if waypoint.kind == CLIMB:
        return tr("End of the take-off climb")
    if waypoint.kind == APPROACH:
        return tr("Start of the landing approach")
    if waypoint.kind == HOLD:
        return tr("Hold for the landing slot")
    return tr("Base")


def _waypoint_description(waypoint: ExportWaypoint) -> str:
    what = _waypoint_what(waypoint)
    return "<br>".join((
        what,
        tr("ETA: {minutes:.1f} min").format(minutes=waypoint.eta_min),
        tr("Altitude: {metres:.1f} m above the launch point").format(metres=waypoint.alt_m),
    ))


def _flight_geometry(placemark: ET.Element, tag: str, points: Iterable[Coordinate], extrude: bool,
                     home_amsl_m: float | None = None) -> None:
    """The flight's line or point: heights above the launch point (``relativeToGround``), or, with the
    launch point's elevation, metres above sea level (``absolute``)."""
    geometry = _sub(placemark, tag)
    _sub(geometry, "extrude", "1" if extrude else "0")
    if tag == "LineString":
        _sub(geometry, "tessellate", "0")
    _sub(geometry, "altitudeMode", FLIGHT_ALTITUDE_MODE if home_amsl_m is None else ABSOLUTE_ALTITUDE_MODE)
    lift = home_amsl_m or 0.0
    _sub(geometry, "coordinates", _coordinates((lon, lat, alt + lift) for lon, lat, alt in points))


def _add_route_folder(document: ET.Element, route: ExportRoute, extrude: bool,
                      home_amsl_m: float | None = None, sortie: bool = False) -> None:
    """The route's line and waypoints in a folder: the UAV's own, or (``sortie``) one inside it per sortie."""
    folder = _sub(document, "Folder")
    if sortie:
        _sub(folder, "name", tr("Sortie {s}: {start:.1f}–{end:.1f} min").format(
            s=route.sortie, start=route.launch_min, end=route.land_min))
    else:
        _sub(folder, "name", tr("UAV {k} — {name}").format(k=route.uav, name=route.name))
    style = _style_id(route)
    line = _placemark(folder, tr("Route of {name}").format(name=route.name), style, _route_description(route))
    flown = route.path or tuple((w.lon, w.lat, w.alt_m) for w in route.waypoints)
    _flight_geometry(line, "LineString", flown, extrude, home_amsl_m)
    for waypoint in route.waypoints:
        point = _placemark(folder, str(waypoint.seq), _style_id(route, waypoint.kind),
                           _waypoint_description(waypoint))
        _flight_geometry(point, "Point", [(waypoint.lon, waypoint.lat, waypoint.alt_m)], extrude, home_amsl_m)


def _closed(ring: tuple[LonLat, ...]) -> tuple[LonLat, ...]:
    return ring if ring[0] == ring[-1] else ring + ring[:1]


def _add_area(document: ET.Element, rings: tuple[tuple[LonLat, ...], ...]) -> None:
    """The area outline on the ground: ``rings[0]`` as the outer boundary, the others as holes."""
    polygon = _sub(_placemark(document, tr("Survey area"), AREA_STYLE), "Polygon")
    _sub(polygon, "tessellate", "1")
    _sub(polygon, "altitudeMode", GROUND_ALTITUDE_MODE)
    for index, ring in enumerate(rings):
        boundary = _sub(polygon, "outerBoundaryIs" if index == 0 else "innerBoundaryIs")
        _sub(_sub(boundary, "LinearRing"), "coordinates",
             _coordinates((lon, lat, 0.0) for lon, lat in _closed(ring)))


def _add_base(document: ET.Element, base: LonLat) -> None:
    point = _sub(_placemark(document, tr("Base"), BASE_STYLE), "Point")
    _sub(point, "altitudeMode", GROUND_ALTITUDE_MODE)
    _sub(point, "coordinates", _coordinates([(base[0], base[1], 0.0)]))


def build_kml(mission: ExportMission, extrude: bool = False) -> ET.Element:
    """The ``<kml>`` element of the whole mission (see :func:`write_kml`)."""
    root = ET.Element(f"{{{NS}}}kml")
    document = _sub(root, "Document")
    _sub(document, "name", mission.title)
    mission_min = max((route.land_min for route in mission.routes), default=0.0)
    summary = tr("{count} UAV(s), mission time {minutes:.1f} min. UAV Coverage Planner.")
    _sub(document, "description", summary.format(count=len(mission.routes), minutes=mission_min))
    _add_styles(document, mission)
    if mission.area_rings:
        _add_area(document, mission.area_rings)
    _add_base(document, mission.base)
    if not mission.has_sorties:
        for route in mission.routes:
            _add_route_folder(document, route, extrude, mission.home_amsl_m)
    for uav in mission.uavs if mission.has_sorties else ():
        sorties = sorted((route for route in mission.routes if route.uav == uav), key=lambda r: r.sortie)
        folder = _sub(document, "Folder")
        _sub(folder, "name", tr("UAV {k} — {name}").format(k=uav, name=sorties[0].name))
        for route in sorties:
            _add_route_folder(folder, route, extrude, mission.home_amsl_m, sortie=True)
    ET.indent(root)
    return root


def _kml_bytes(root: ET.Element) -> bytes:
    return ET.tostring(root, encoding="UTF-8", xml_declaration=True) + b"\n"


def _write_kml_stream(stream: BinaryIO, root: ET.Element) -> None:
    stream.write(_kml_bytes(root))


def _write_kmz_stream(stream: BinaryIO, root: ET.Element) -> None:
    with zipfile.ZipFile(stream, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        archive.writestr(KMZ_DOCUMENT, _kml_bytes(root))


def write_kml(mission: ExportMission, path: str | os.PathLike, extrude: bool = False) -> None:
    """Write the mission as KML 2.2, or as KMZ (``doc.kml`` zipped, deflated) when ``path`` ends in ``.kmz``.

    ``extrude`` draws a wall from the flight path down to the ground, which helps judge height in 3D.
    The file appears only once complete (:func:`.records.write_atomically`).
    """
    root = build_kml(mission, extrude)
    write = _write_kmz_stream if Path(path).suffix.lower() == ".kmz" else _write_kml_stream
    write_atomically(path, lambda stream: write(stream, root))
