"""KML/KMZ export: read every file back with ElementTree/zipfile and compare it with the records."""

import xml.etree.ElementTree as ET
import zipfile

import pytest
from uavcoverage.plugin.core.errors import PlanningError
from uavcoverage.plugin.core.export import (
    ExportMission,
    ExportRoute,
    ExportWaypoint,
    write_kml,
)

NS = "{http://www.opengis.net/kml/2.2}"
TITLE = "Fazenda São João"
BASE = (-47.061234567, -22.905432109)


def _route(k: int, name: str, colour: str, rows: list[tuple[int, tuple[float, float], tuple[float, float]]],
           launch: float) -> ExportRoute:
    waypoints = [ExportWaypoint(0, BASE[0], BASE[1], 0.0, "base", None, launch)]
    for row_id, start, end in rows:
        for kind, (lon, lat) in (("row_start", start), ("row_end", end)):
            seq = len(waypoints)
            waypoints.append(ExportWaypoint(seq, lon, lat, 120.0, kind, row_id, launch + seq))
    waypoints.append(ExportWaypoint(len(waypoints), BASE[0], BASE[1], 0.0, "base", None, launch + 9.5))
    return ExportRoute(k, name, colour, tuple(waypoints), launch_min=launch, land_min=launch + 9.5,
                       flight_min=9.5, battery_pct=47.5, length_m=8550.0)


def _mission() -> ExportMission:
    first = [(2, (-47.062000011, -22.901000022), (-47.052000033, -22.901000044)),
             (1, (-47.052000055, -22.902000066), (-47.062000077, -22.902000088))]
    second = [(3, (-47.062111111, -22.903222222), (-47.052333333, -22.903444444))]
    routes = (_route(1, "Águia", "#ffff00", first, 2.0), _route(2, "Beija-flor", "#e41a1c", second, 4.0))
    outer = ((-47.063, -22.900), (-47.051, -22.900), (-47.051, -22.904), (-47.063, -22.904))
    hole = ((-47.058, -22.9015), (-47.056, -22.9015), (-47.056, -22.9025))
    return ExportMission(TITLE, BASE, routes, area_rings=(outer, hole), trigger_distance_m=40.0)


def _coordinates(element: ET.Element) -> list[tuple[float, ...]]:
    tokens = element.findtext(f"{NS}coordinates").split()
    return [tuple(float(value) for value in token.split(",")) for token in tokens]


def _assert_same_point(found: tuple[float, ...], lon: float, lat: float, alt: float) -> None:
    assert len(found) == 3
    assert found[0] == pytest.approx(lon, abs=1e-7)
    assert found[1] == pytest.approx(lat, abs=1e-7)
    assert found[2] == pytest.approx(alt, abs=1e-3)


@pytest.fixture
def mission() -> ExportMission:
    return _mission()


@pytest.fixture
def document(mission, tmp_path) -> ET.Element:
    path = tmp_path / "plan.kml"
    write_kml(mission, path)
    root = ET.parse(path).getroot()
    assert root.tag == f"{NS}kml"
    return root.find(f"{NS}Document")


def test_document_is_named_and_has_one_folder_per_route(mission, document):
    assert document.findtext(f"{NS}name") == TITLE
    folders = document.findall(f"{NS}Folder")
    assert [f.findtext(f"{NS}name") for f in folders] == ["UAV 1 — Águia", "UAV 2 — Beija-flor"]


def test_each_folder_holds_the_route_line_and_one_placemark_per_waypoint(mission, document):
    for folder, route in zip(document.findall(f"{NS}Folder"), mission.routes, strict=True):
        placemarks = folder.findall(f"{NS}Placemark")
        assert len(placemarks) == len(route.waypoints) + 1
        lines = [p for p in placemarks if p.find(f"{NS}LineString") is not None]
        assert len(lines) == 1
        line = lines[0].find(f"{NS}LineString")
        assert line.findtext(f"{NS}altitudeMode") == "relativeToGround"
        assert line.findtext(f"{NS}tessellate") == "0"
        assert line.findtext(f"{NS}extrude") == "0"
        coordinates = _coordinates(line)
        assert len(coordinates) == len(route.waypoints)
        for found, waypoint in zip(coordinates, route.waypoints):
            _assert_same_point(found, waypoint.lon, waypoint.lat, waypoint.alt_m)


def test_waypoint_placemarks_are_named_by_seq_at_their_position(mission, document):
    for folder, route in zip(document.findall(f"{NS}Folder"), mission.routes, strict=True):
        points = [p for p in folder.findall(f"{NS}Placemark") if p.find(f"{NS}Point") is not None]
        assert [p.findtext(f"{NS}name") for p in points] == [str(w.seq) for w in route.waypoints]
        for placemark, waypoint in zip(points, route.waypoints):
            point = placemark.find(f"{NS}Point")
            assert point.findtext(f"{NS}altitudeMode") == "relativeToGround"
            (found,) = _coordinates(point)
            _assert_same_point(found, waypoint.lon, waypoint.lat, waypoint.alt_m)


def test_coordinates_are_written_with_eight_decimals(document):
    for element in document.iter(f"{NS}coordinates"):
        for token in element.text.split():
            lon, lat, _ = token.split(",")
            assert len(lon.split(".")[1]) >= 8 and len(lat.split(".")[1]) >= 8


def test_every_style_url_points_to_a_style_with_the_route_colour(mission, document):
    styles = {style.get("id"): style for style in document.findall(f"{NS}Style")}
    for url in document.iter(f"{NS}styleUrl"):
        assert url.text.startswith("#") and url.text[1:] in styles
    for folder, route in zip(document.findall(f"{NS}Folder"), mission.routes, strict=True):
        urls = {p.findtext(f"{NS}styleUrl") for p in folder.findall(f"{NS}Placemark")}
        assert urls == {f"#uav{route.uav}"}
        style = styles[f"uav{route.uav}"]
        rr, gg, bb = route.color[1:3], route.color[3:5], route.color[5:7]
        expected = f"ff{bb}{gg}{rr}"
        assert style.findtext(f"{NS}LineStyle/{NS}color") == expected
        assert float(style.findtext(f"{NS}LineStyle/{NS}width")) > 0
        assert style.findtext(f"{NS}IconStyle/{NS}color") == expected


def test_route_description_gives_schedule_battery_and_rows(mission, document):
    route = mission.routes[0]
    line = next(p for p in document.find(f"{NS}Folder").findall(f"{NS}Placemark")
                if p.find(f"{NS}LineString") is not None)
    text = line.findtext(f"{NS}description")
    assert f"{route.launch_min:.1f} min" in text
    assert f"{route.land_min:.1f} min" in text
    assert f"{route.flight_min:.1f} min" in text
    assert "48 %" in text  # 47.5 % rounded
    assert "2, 1" in text  # rows in flight order


def test_area_and_base_lie_on_the_ground_outside_the_folders(mission, document):
    placemarks = document.findall(f"{NS}Placemark")
    polygon = next(p.find(f"{NS}Polygon") for p in placemarks if p.find(f"{NS}Polygon") is not None)
    assert polygon.findtext(f"{NS}altitudeMode") == "clampToGround"
    outer = _coordinates(polygon.find(f"{NS}outerBoundaryIs/{NS}LinearRing"))
    ring = mission.area_rings[0]
    assert len(outer) == len(ring) + 1 and outer[0] == outer[-1]  # KML rings are closed
    for found, (lon, lat) in zip(outer, ring):
        _assert_same_point(found, lon, lat, 0.0)
    inner = polygon.findall(f"{NS}innerBoundaryIs/{NS}LinearRing")
    assert len(inner) == 1
    for found, (lon, lat) in zip(_coordinates(inner[0]), mission.area_rings[1]):
        _assert_same_point(found, lon, lat, 0.0)
    base = next(p.find(f"{NS}Point") for p in placemarks if p.find(f"{NS}Point") is not None)
    assert base.findtext(f"{NS}altitudeMode") == "clampToGround"
    (found,) = _coordinates(base)
    _assert_same_point(found, BASE[0], BASE[1], 0.0)


def test_no_area_writes_no_polygon(mission, tmp_path):
    path = tmp_path / "no_area.kml"
    write_kml(ExportMission(mission.title, mission.base, mission.routes), path)
    assert next(ET.parse(path).getroot().iter(f"{NS}Polygon"), None) is None


def test_extrude_flag_reaches_every_flight_geometry(mission, tmp_path):
    path = tmp_path / "walls.kml"
    write_kml(mission, path, extrude=True)
    document = ET.parse(path).getroot().find(f"{NS}Document")
    geometries = [g for folder in document.findall(f"{NS}Folder")
                  for p in folder.findall(f"{NS}Placemark")
                  for g in (p.find(f"{NS}LineString"), p.find(f"{NS}Point")) if g is not None]
    assert len(geometries) == sum(len(r.waypoints) + 1 for r in mission.routes)
    assert all(g.findtext(f"{NS}extrude") == "1" for g in geometries)


@pytest.mark.parametrize("name", ["plan.kmz", "PLAN.KMZ"])
def test_kmz_is_a_deflated_zip_with_the_same_doc_kml(mission, tmp_path, name):
    write_kml(mission, tmp_path / "plan.kml")
    write_kml(mission, tmp_path / name)
    with zipfile.ZipFile(tmp_path / name) as archive:
        assert archive.namelist() == ["doc.kml"]
        assert archive.getinfo("doc.kml").compress_type == zipfile.ZIP_DEFLATED
        assert archive.read("doc.kml") == (tmp_path / "plan.kml").read_bytes()


def test_non_ascii_names_round_trip_as_utf8(mission, tmp_path):
    path = tmp_path / "plan.kml"
    write_kml(mission, path)
    raw = path.read_bytes()
    assert raw.startswith(b"<?xml") and b"UTF-8" in raw.split(b"\n", 1)[0]
    assert "Fazenda São João".encode() in raw
    document = ET.fromstring(raw).find(f"{NS}Document")
    assert document.findtext(f"{NS}name") == "Fazenda São João"
    assert document.find(f"{NS}Folder").findtext(f"{NS}name") == "UAV 1 — Águia"


@pytest.mark.parametrize("name", ["plan.kml", "plan.kmz"])
def test_failing_serialiser_leaves_no_file_and_keeps_the_old_one(mission, tmp_path, monkeypatch, name):
    def broken(*args, **kwargs):
        raise RuntimeError("serialiser failed")

    monkeypatch.setattr(ET, "tostring", broken)            # the serialiser write_kml calls
    with pytest.raises(RuntimeError):
        write_kml(mission, tmp_path / name)
    assert list(tmp_path.iterdir()) == []

    old = tmp_path / name
    old.write_bytes(b"previous export")
    with pytest.raises(RuntimeError):
        write_kml(mission, old)
    assert list(tmp_path.iterdir()) == [old]
    assert old.read_bytes() == b"previous export"


def test_missing_folder_is_reported_on_the_output_parameter(mission, tmp_path):
    with pytest.raises(PlanningError) as caught:
        write_kml(mission, tmp_path / "no such folder" / "plan.kml")
    assert caught.value.parameter == "OUTPUT"
