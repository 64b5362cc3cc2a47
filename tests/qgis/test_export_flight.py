"""``exportmission`` and ``exportkml`` on flown plans (issue 15): layers built by hand, in UTM, with the
flight model's waypoint kinds and route fields, and layers of older versions without them.

The files are read back by pymavlink (the .waypoints) and MAVSDK (the .plan), and the KML validated against
the OGC KML 2.2 schema, as in tests/unit/test_mission_readers.py; here the point is the QGIS side: fields
read, reprojection, the AUTOPILOT parameter, and refusals in words.
"""
from __future__ import annotations

import io
import json
from pathlib import Path

import fastkml
import processing
import pytest
from lxml import etree
from mavsdk.component_type import ComponentType
from mavsdk.mavsdk import Configuration, Mavsdk
from mavsdk.plugins.mission_raw.mission_raw import MissionRaw
from pymavlink import mavwp
from pymavlink.dialects.v20 import common as mavlink2
from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsCoordinateTransform,
    QgsFeature,
    QgsGeometry,
    QgsLineString,
    QgsPoint,
    QgsPointXY,
    QgsProcessingException,
    QgsProject,
    QgsVectorLayer,
)
from uavcoverage.plugin.processing.fields import (
    FLIGHT_MODEL_ROUTE_FIELDS,
    ROUTE_FIELDS,
    WAYPOINT_FIELDS,
    make_fields,
)

CRS = "EPSG:32723"
BASE_XY = (610_000.0, 7_845_000.0)
ALTITUDE = 100.0
SPEED = 17.0
TRIGGER = 33.0


def _marks(climb: bool, leads: bool, approach: bool):
    """(kind, row, x, y, alt) in flight order around BASE_XY."""
    x0, y0 = BASE_XY
    marks = [("base", None, x0, y0, 0.0)]
    if climb:
        marks.append(("climb", None, x0, y0 + 600, ALTITUDE))
    for index, row in enumerate((4, 5)):
        y = y0 + 700 + 50 * index
        west, east = (x0 - 250, x0 + 250) if index == 0 else (x0 + 250, x0 - 250)
        lead = 35 if index == 0 else -35
        if leads:
            marks.append(("lead_in", row, west - lead, y, ALTITUDE))
        marks.append(("row_start", row, west, y, ALTITUDE))
        marks.append(("row_end", row, east, y, ALTITUDE))
        if leads:
            marks.append(("lead_out", row, east + lead, y, ALTITUDE))
    if approach:
        marks.append(("approach", None, x0, y0 - 760, ALTITUDE))
    marks.append(("base", None, x0, y0, 0.0))
    return marks


def _layers(vehicle: str | None = "fixed_wing", climb=True, leads=True, approach=True, speed=SPEED,
            old=False, trigger=TRIGGER, marks=None):
    """A routes layer (LineStringZ through the marks, z = height) and its waypoints layer, in memory.

    ``old``: the layers of a version before the flight model: no vehicle/speed/turn/reserve/trigger fields,
    a 2D line.
    """
    marks = marks if marks is not None else _marks(climb, leads, approach)
    newer = (*FLIGHT_MODEL_ROUTE_FIELDS, "trigger_m", "sortie")
    spec = [f for f in ROUTE_FIELDS if not old or f[0] not in newer]
    routes = QgsVectorLayer(f"{'LineString' if old else 'LineStringZ'}?crs={CRS}", "flown", "memory")
    routes.dataProvider().addAttributes(list(make_fields(spec)))
    routes.updateFields()
    values = {"uav": 1, "sortie": 1, "name": "UAV 1", "setup_min": 2.0, "launch_min": 2.0, "flight_min": 12.0,
              "land_min": 14.0, "length_m": 12_240.0, "rows": 2, "battery_pct": 60.0, "trigger_m": trigger,
              "vehicle": vehicle, "speed_ms": speed, "turn_radius_m": 40.0, "reserve_pct": 20.0}
    feature = QgsFeature(routes.fields())
    for name, _ in spec:
        feature[name] = values[name]
    if old:
        feature.setGeometry(QgsGeometry.fromPolylineXY([QgsPointXY(x, y) for _, _, x, y, _ in marks]))
    else:
        feature.setGeometry(QgsGeometry(QgsLineString([QgsPoint(x, y, z) for _, _, x, y, z in marks])))
    assert routes.dataProvider().addFeatures([feature])
    waypoints = QgsVectorLayer(f"Point?crs={CRS}", "flown waypoints", "memory")
    waypoints.dataProvider().addAttributes(list(make_fields(WAYPOINT_FIELDS)))
    waypoints.updateFields()
    points = []
    for seq, (kind, row, x, y, alt) in enumerate(marks, start=1):
        point = QgsFeature(waypoints.fields())
        for name, value in (("uav", 1), ("sortie", 1), ("seq", seq), ("kind", kind), ("row_id", row),
                            ("alt_m", alt), ("eta_min", 2.0 + seq / 3)):
            point[name] = value
        point.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(x, y)))
        points.append(point)
    assert waypoints.dataProvider().addFeatures(points)
    return routes, waypoints


def _wgs84(x: float, y: float) -> tuple[float, float]:
    transform = QgsCoordinateTransform(QgsCoordinateReferenceSystem(CRS), QgsCoordinateReferenceSystem(
        "EPSG:4326"), QgsProject.instance())
    point = transform.transform(QgsPointXY(x, y))
    return point.x(), point.y()


def _export(routes, waypoints, folder: Path, autopilot=None, file_format=2):
    params = {"ROUTES": routes, "WAYPOINTS": waypoints, "FORMAT": file_format, "OUTPUT_FOLDER": str(folder)}
    if autopilot is not None:
        params["AUTOPILOT"] = autopilot
    return processing.run("uavcoverage:exportmission", params)


def _waypoints_items(path: Path) -> list:
    loader = mavwp.MAVWPLoader()
    loader.load(str(path))
    return [loader.wp(index) for index in range(1, loader.count())]


@pytest.fixture(scope="module")
def mission_raw():
    """MAVSDK's MissionRaw on a system of one ArduPilot fixed-wing heartbeat (see test_mission_readers)."""
    configuration = Configuration.create_with_component_type(ComponentType.GROUND_STATION)
    instance = Mavsdk(configuration)
    assert int(instance.add_any_connection("raw://")) == 0
    mav = mavlink2.MAVLink(io.BytesIO(), srcSystem=1, srcComponent=1)
    instance.pass_received_raw_bytes(mav.heartbeat_encode(
        mavlink2.MAV_TYPE_FIXED_WING, mavlink2.MAV_AUTOPILOT_ARDUPILOTMEGA, 0, 0, 0).pack(mav))
    system = instance.first_autopilot(5.0)
    assert system is not None
    plugin = MissionRaw(system)
    yield plugin
    plugin.destroy()
    instance.destroy()
    configuration.destroy()


@pytest.mark.parametrize("autopilot, firmware", [(None, 3), ("ardupilot", 3), (0, 3), ("px4", 12), (1, 12)])
def test_fixed_wing_flown_plan_per_autopilot(plugin, tmp_path, mission_raw, autopilot, firmware):
    routes, waypoints = _layers()
    result = _export(routes, waypoints, tmp_path, autopilot)
    assert result["FILE_COUNT"] == 2
    plan_path = next(tmp_path.glob("*_uav1.plan"))
    plan = json.loads(plan_path.read_text())["mission"]
    assert plan["firmwareType"] == firmware and plan["vehicleType"] == 1
    assert plan["cruiseSpeed"] == pytest.approx(SPEED)
    marks = _marks(True, True, True)
    climb, approach = marks[1], marks[-2]
    px4 = firmware == 12
    imported = mission_raw.import_qgroundcontrol_mission(str(plan_path)).mission_items[1:]  # after home
    from_file = _waypoints_items(next(tmp_path.glob("*_uav1.waypoints")))
    for items, scale in ((imported, 1e7), (from_file, 1.0)):
        commands = [item.command for item in items]
        rows = [16, 16, 206, 16, 206, 16] * 2
        expected = ([22, 178] + ([] if px4 else [16]) + rows + [189, 16, 21])
        assert commands == expected
        takeoff = items[0]
        where = _wgs84(*(climb[2:4] if px4 else BASE_XY))  # PX4 climbs towards the take-off item
        assert (takeoff.y / scale, takeoff.x / scale) == pytest.approx(where, abs=2e-7)
        assert takeoff.z == pytest.approx(ALTITUDE)
        speed = items[1]
        assert (speed.param1, speed.param2, speed.param3) == pytest.approx((0.0, SPEED, -1.0))  # airspeed
        land_start = items[commands.index(189)]
        if px4:  # the approach's position, as QGroundControl writes it for PX4
            assert land_start.frame == 3
            assert (land_start.y / scale, land_start.x / scale) == pytest.approx(_wgs84(*approach[2:4]),
                                                                                 abs=2e-7)
        else:
            assert land_start.frame != 3 and (land_start.x, land_start.y) == (0, 0)
        final = items[commands.index(189) + 1]
        assert (final.y / scale, final.x / scale) == pytest.approx(_wgs84(*approach[2:4]), abs=2e-7)
        assert final.z == pytest.approx(ALTITUDE)
        land = items[-1]
        assert (land.y / scale, land.x / scale, land.z) == pytest.approx((*_wgs84(*BASE_XY), 0.0), abs=2e-7)
        cameras = [item.param1 for item in items if item.command == 206]
        assert cameras == pytest.approx([TRIGGER, 0.0, TRIGGER, 0.0])


def test_multirotor_plan_has_ground_speed_and_a_plain_landing(plugin, tmp_path, mission_raw):
    routes, waypoints = _layers("multirotor", climb=False, approach=False)
    _export(routes, waypoints, tmp_path, "px4")
    plan_path = next(tmp_path.glob("*_uav1.plan"))
    plan = json.loads(plan_path.read_text())["mission"]
    assert plan["firmwareType"] == 12 and plan["vehicleType"] == 2
    assert plan["hoverSpeed"] == pytest.approx(SPEED)
    items = mission_raw.import_qgroundcontrol_mission(str(plan_path)).mission_items[1:]
    commands = [item.command for item in items]
    assert commands == [22, 178] + [16, 16, 206, 16, 206, 16] * 2 + [21]
    assert (items[0].y / 1e7, items[0].x / 1e7) == pytest.approx(_wgs84(*BASE_XY), abs=2e-7)  # straight up
    assert (items[1].param1, items[1].param2) == pytest.approx((1.0, SPEED))  # ground speed


def test_layers_of_older_versions_still_export(plugin, tmp_path):
    """No vehicle, speed, turn radius, reserve or trigger fields and a 2D line: a fixed-wing at length / time,
    without camera commands (exportmission warns), and a KML drawn straight between the waypoints."""
    routes, waypoints = _layers(old=True, climb=False, leads=False, approach=False)
    _export(routes, waypoints, tmp_path)
    plan = json.loads(next(tmp_path.glob("*_uav1.plan")).read_text())["mission"]
    assert plan["vehicleType"] == 1 and plan["firmwareType"] == 3
    assert plan["cruiseSpeed"] == pytest.approx(12_240.0 / (12.0 * 60))
    commands = [item["command"] for item in plan["items"]]
    assert commands == [22, 178, 16, 16, 16, 16, 189, 21]
    kml = tmp_path / "old.kml"
    processing.run("uavcoverage:exportkml", {"ROUTES": routes, "WAYPOINTS": waypoints, "OUTPUT": str(kml)})
    ns = {"k": "http://www.opengis.net/kml/2.2"}
    line = etree.parse(str(kml)).find(".//k:Folder/k:Placemark/k:LineString/k:coordinates", ns)
    assert len(line.text.split()) == waypoints.featureCount()


def test_kml_of_a_flown_plan_is_valid_and_follows_the_line(plugin, tmp_path):
    routes, waypoints = _layers()
    path = tmp_path / "flown.kml"
    processing.run("uavcoverage:exportkml", {"ROUTES": routes, "WAYPOINTS": waypoints, "OUTPUT": str(path)})
    schema = etree.XMLSchema(etree.parse(str(Path(fastkml.__file__).parent / "schema" / "ogckml22.xsd")))
    document = etree.parse(str(path))
    assert schema.validate(document), schema.error_log
    ns = {"k": "http://www.opengis.net/kml/2.2"}
    text = document.find(".//k:Folder/k:Placemark/k:LineString/k:coordinates", ns).text
    got = [tuple(float(v) for v in token.split(",")) for token in text.split()]
    marks = _marks(True, True, True)
    assert len(got) == len(marks)
    for (lon, lat, alt), (_, _, x, y, z) in zip(got, marks):
        assert (lon, lat) == pytest.approx(_wgs84(x, y), abs=1e-7)
        assert alt == pytest.approx(z)
    placemarks = document.findall(".//k:Folder/k:Placemark", ns)
    styles = [p.findtext("k:styleUrl", namespaces=ns) for p in placemarks]
    assert styles.count("#uav1-transit") == sum(kind in ("climb", "lead_in", "lead_out", "approach")
                                                 for kind, *_ in marks)


def _refused(routes, waypoints, tmp_path, *words, autopilot=None):
    with pytest.raises(QgsProcessingException) as caught:
        _export(routes, waypoints, tmp_path / "out", autopilot)
    message = str(caught.value)
    assert "Traceback" not in message
    for word in words:
        assert word in message, message
    assert not (tmp_path / "out").exists() or list((tmp_path / "out").iterdir()) == []


def test_unknown_autopilot_is_refused_naming_the_parameter(plugin, tmp_path):
    routes, waypoints = _layers()
    _refused(routes, waypoints, tmp_path, "AUTOPILOT", "ardupilot", "px4", autopilot="dji")


@pytest.mark.parametrize("field, value, words", [
    ("vehicle", "helicopter", ("ROUTES", "vehicle", "helicopter", "fixed_wing or multirotor")),
    ("speed_ms", 0.0, ("ROUTES", "speed_ms", "more than 0 m/s")),
])
def test_bad_flight_model_fields_are_refused_in_words(plugin, tmp_path, field, value, words):
    routes, waypoints = _layers()
    index = routes.fields().indexOf(field)
    feature = next(routes.getFeatures())
    assert routes.dataProvider().changeAttributeValues({feature.id(): {index: value}})
    _refused(routes, waypoints, tmp_path, *words)


def test_waypoints_out_of_flight_order_are_refused_in_words(plugin, tmp_path):
    marks = _marks(True, True, True)
    marks[2], marks[3] = marks[3], marks[2]  # the first row's start before its lead-in
    routes, waypoints = _layers(marks=marks)
    _refused(routes, waypoints, tmp_path, "UAV 1", "row_start", "row_end")


def test_a_climb_among_the_rows_is_refused_in_words(plugin, tmp_path):
    marks = _marks(True, True, True)
    marks.insert(5, marks.pop(1))
    routes, waypoints = _layers(marks=marks)
    _refused(routes, waypoints, tmp_path, "UAV 1", "climb", "right after the take-off")
