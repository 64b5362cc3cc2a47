"""Issue 17, "done when": the 600 ha job (3 km × 2 km, a Phantom-class camera at 60 m, 70 % side overlap,
10 m/s, 25-minute batteries, 10 UAVs, 3 operators) with BATTERIES=4 plans within a 60 s limit, and its
output layers, read back here, show every sortie within 25 × 0.8 min, no operator at two tasks at once,
every row flown once, each UAV within its batteries; the mission files and the KML are per sortie.

Everything is recomputed from the layers (the routes' M, the schedule's rows, the rows' geometry): no code
of the plugin's is used to check it.
"""
import math
import xml.etree.ElementTree as ET  # nosec B405  # parses the KML this test wrote
from collections import defaultdict

import processing
import pytest
from plan_check import KML, memory_polygon
from pymavlink import mavwp
from qgis.core import QgsVectorLayer

X0, Y0 = 500000.0, 7400000.0
JOB = {"SENSOR_WIDTH": 13.2, "FOCAL_LENGTH": 8.8, "ALTITUDE": 60, "SIDE_OVERLAP": 70, "SPEED": 10,
       "MAX_FLIGHT_TIME": 25, "MAX_UAVS": 10, "OPERATORS": 3, "SETUP_TIME": 4, "BATTERIES": 4, "SWAP_TIME": 3,
       "VEHICLE_TYPE": "multirotor", "TIME_LIMIT": 60}
USABLE_MIN = 25 * 0.8
"""A battery's 25 min less the default 20 % reserve."""
BASE = f"{X0 + 1500},{Y0 + 1010} [EPSG:32723]"
"""The crew on a farm track through the middle of the field."""
TOLERANCE_MIN = 1e-6


@pytest.fixture(scope="module")
def job(plugin, tmp_path_factory):
    out = tmp_path_factory.mktemp("job600")
    area = memory_polygon(f"POLYGON(({X0} {Y0}, {X0 + 3000} {Y0}, {X0 + 3000} {Y0 + 2000}, {X0} {Y0 + 2000}, "
                          f"{X0} {Y0}))")
    names = ("OUTPUT_ROUTES", "OUTPUT_WAYPOINTS", "OUTPUT_ROWS", "OUTPUT_SCHEDULE")
    params = {"INPUT": area, "BASE": BASE, **JOB, **{name: str(out / f"{name}.gpkg") for name in names},
              "OUTPUT_KML": str(out / "job.kml")}
    result = processing.run("uavcoverage:planmission", params)
    layers = {name: QgsVectorLayer(result[name], name, "ogr") for name in names}
    assert all(layer.isValid() for layer in layers.values())
    return out, result, layers


def test_every_sortie_fits_its_battery_less_the_reserve(job):
    _, result, layers = job
    sorties = list(layers["OUTPUT_ROUTES"].getFeatures())
    assert len(sorties) > result["UAVS_USED"] > 1, "the job needs several sorties per UAV"
    for route in sorties:
        points = route.geometry().constGet().points()
        flown_min = points[-1].m() - points[0].m()              # the line's own clock, minutes
        length = sum(math.hypot(b.x() - a.x(), b.y() - a.y()) for a, b in zip(points, points[1:]))
        assert flown_min <= USABLE_MIN + TOLERANCE_MIN
        assert route["flight_min"] == pytest.approx(flown_min, abs=1e-6)
        assert length / JOB["SPEED"] / 60 <= flown_min + TOLERANCE_MIN     # never faster than the speed
        assert route["battery_pct"] == pytest.approx(100 * flown_min / 25, abs=1e-4)
        assert points[0].m() == pytest.approx(route["launch_min"]) and points[-1].m() == pytest.approx(
            route["land_min"])
    assert result["MISSION_TIME"] == pytest.approx(max(r["land_min"] for r in sorties), abs=1e-6)


def test_no_operator_does_two_tasks_at_once_and_each_sortie_waits_for_its_own(job):
    _, _, layers = job
    routes = {(r["uav"], r["sortie"]): r for r in layers["OUTPUT_ROUTES"].getFeatures()}
    tasks = list(layers["OUTPUT_SCHEDULE"].getFeatures())
    by_operator = defaultdict(list)
    for task in tasks:
        if task["task"] in ("setup", "swap"):
            assert 1 <= task["operator"] <= JOB["OPERATORS"]
            minutes = JOB["SETUP_TIME"] if task["task"] == "setup" else JOB["SWAP_TIME"]
            assert task["end_min"] - task["start_min"] == pytest.approx(minutes, abs=1e-6)
            assert (task["task"] == "setup") == (task["sortie"] == 1)
            by_operator[task["operator"]].append((task["start_min"], task["end_min"]))
            route = routes[(task["uav"], task["sortie"])]
            assert task["end_min"] <= route["launch_min"] + TOLERANCE_MIN          # prepared, then off
            if task["sortie"] > 1:
                landed = routes[(task["uav"], task["sortie"] - 1)]["land_min"]
                assert task["start_min"] >= landed - TOLERANCE_MIN
        else:
            assert task["operator"] is None or str(task["operator"]) == "NULL"
    for spans in by_operator.values():
        spans.sort()
        assert all(b[0] >= a[1] - TOLERANCE_MIN for a, b in zip(spans, spans[1:])), "one task at a time"
    assert len([t for t in tasks if t["task"] in ("setup", "swap")]) == len(routes)
    assert {(t["uav"], t["sortie"]) for t in tasks if t["task"] == "takeoff"} == set(routes)


def test_every_row_is_flown_once_by_the_sortie_the_rows_layer_names(job):
    _, _, layers = job
    lines = {(r["uav"], r["sortie"]): r.geometry().constGet().points()
             for r in layers["OUTPUT_ROUTES"].getFeatures()}
    starts = [p["row_id"] for p in layers["OUTPUT_WAYPOINTS"].getFeatures() if p["kind"] == "row_start"]
    rows = list(layers["OUTPUT_ROWS"].getFeatures())
    assert sorted(starts) == sorted(row["row_id"] for row in rows), "each row started once"
    for row in rows:
        a, b = row.geometry().asPolyline()
        vertices = lines[(row["uav"], row["sortie"])]
        for end in (a, b):
            assert min(math.hypot(v.x() - end.x(), v.y() - end.y()) for v in vertices) < 1e-6


def test_each_uav_flies_no_more_sorties_than_its_batteries(job):
    _, _, layers = job
    sorties = defaultdict(list)
    for route in layers["OUTPUT_ROUTES"].getFeatures():
        sorties[route["uav"]].append(route["sortie"])
    for numbers in sorties.values():
        assert sorted(numbers) == list(range(1, len(numbers) + 1)) and len(numbers) <= JOB["BATTERIES"]


def test_one_mission_file_per_sortie_and_a_kml_folder_per_uav_with_one_per_sortie(job, tmp_path):
    out, _, layers = job
    keys = {(r["uav"], r["sortie"]) for r in layers["OUTPUT_ROUTES"].getFeatures()}
    processing.run("uavcoverage:exportmission", {"ROUTES": str(out / "OUTPUT_ROUTES.gpkg"),
                                                 "WAYPOINTS": str(out / "OUTPUT_WAYPOINTS.gpkg"),
                                                 "FORMAT": "waypoints", "OUTPUT_FOLDER": str(tmp_path)})
    files = sorted(tmp_path.glob("*.waypoints"))
    assert {path.name for path in files} == {f"OUTPUT_ROUTES_uav{k}_s{s}.waypoints" for k, s in keys}
    loader = mavwp.MAVWPLoader()
    loader.load(str(files[0]))
    assert loader.count() > 3
    root = ET.parse(out / "job.kml").getroot()  # nosec B314
    document = root.find(f"{KML}Document")
    uav_folders = document.findall(f"{KML}Folder")
    assert len(uav_folders) == len({k for k, _ in keys})
    assert sum(len(folder.findall(f"{KML}Folder")) for folder in uav_folders) == len(keys)
