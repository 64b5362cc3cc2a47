"""``uavcoverage:planmission`` through Processing: outputs checked against their own geometry."""

import math
import threading
import xml.etree.ElementTree as ET

import processing
import pytest
from flight_check import check_fixed_wing_layers
from plan_check import KML, PAPER_CAMERA, check_plan_layers, fleet_table, small_square
from qgis.core import (
    QgsCategorizedSymbolRenderer,
    QgsProcessingException,
    QgsProcessingFeedback,
    QgsProject,
    QgsVectorLayer,
)

FLEET = {"MAX_UAVS": 3, "OPERATORS": 1, "SETUP_TIME": 4, "MAX_FLIGHT_TIME": 20, "SPEED": 15, "TIME_LIMIT": 30}


def base_text(layer) -> str:
    point = next(layer.getFeatures()).geometry().asPoint()
    return f"{point.x()},{point.y()} [{layer.crs().authid()}]"


def layers(result, *keys):
    return [QgsVectorLayer(result[key], key, "ogr") if isinstance(result[key], str) else result[key]
            for key in keys]


@pytest.fixture(scope="module")
def sample_plan(plugin, tmp_path_factory, sample_gpkg):
    out = tmp_path_factory.mktemp("plan")
    base = QgsVectorLayer(f"{sample_gpkg}|layername=base", "base", "ogr")
    params = {"INPUT": f"{sample_gpkg}|layername=field", "BASE": base_text(base), **PAPER_CAMERA, **FLEET,
              "SENSOR_HEIGHT": 4.55, "FRONT_OVERLAP": 70,
              "OUTPUT_ROUTES": str(out / "routes.gpkg"), "OUTPUT_WAYPOINTS": str(out / "waypoints.gpkg"),
              "OUTPUT_ROWS": str(out / "rows.gpkg"), "OUTPUT_SCHEDULE": str(out / "schedule.gpkg"),
              "OUTPUT_KML": str(out / "plan.kml")}
    return params, processing.run("uavcoverage:planmission", params)


@pytest.fixture(scope="module")
def paper_sample_plan(plugin, tmp_path_factory, sample_gpkg):
    """The sample field under the paper's flight model (FLIGHT_MODEL 1): straight lines at one speed."""
    out = tmp_path_factory.mktemp("paper")
    base = QgsVectorLayer(f"{sample_gpkg}|layername=base", "base", "ogr")
    params = {"INPUT": f"{sample_gpkg}|layername=field", "BASE": base_text(base), **PAPER_CAMERA, **FLEET,
              "SENSOR_HEIGHT": 4.55, "FRONT_OVERLAP": 70, "FLIGHT_MODEL": "paper",
              "OUTPUT_ROUTES": str(out / "routes.gpkg"), "OUTPUT_WAYPOINTS": str(out / "waypoints.gpkg"),
              "OUTPUT_ROWS": str(out / "rows.gpkg")}
    return params, processing.run("uavcoverage:planmission", params)


def utm_of(layer) -> str:
    """The WGS84 UTM zone of a layer in degrees (where the planner flies a geographic area)."""
    centre = layer.extent().center()
    zone = math.floor((centre.x() + 180) / 6) % 60 + 1
    return f"EPSG:{326 if centre.y() >= 0 else 327}{zone:02d}"


def test_sample_plan_flies_as_the_flight_model_says(sample_plan):
    params, result = sample_plan
    routes, waypoints = layers(result, "OUTPUT_ROUTES", "OUTPUT_WAYPOINTS")
    speed = params["SPEED"]
    radius = speed ** 2 / (9.80665 * math.tan(math.radians(30)))  # the default 30° bank
    check_fixed_wing_layers(routes, waypoints, speed=speed, setup_min=params["SETUP_TIME"],
                            operators=params["OPERATORS"], battery_min=params["MAX_FLIGHT_TIME"],
                            reserve_pct=20, turn_radius=radius, lead_in=max(30.0, 3 * speed), altitude=120,
                            metric_crs=utm_of(routes))
    for feature in routes.getFeatures():
        assert (feature["vehicle"], feature["speed_ms"], feature["reserve_pct"]) == ("fixed_wing", speed, 20)
        assert feature["turn_radius_m"] == pytest.approx(radius)


def test_sample_plan_numbers_match_the_geometry(paper_sample_plan):
    params, result = paper_sample_plan
    routes, waypoints, rows = layers(result, "OUTPUT_ROUTES", "OUTPUT_WAYPOINTS", "OUTPUT_ROWS")
    assert routes.featureCount() == result["UAVS_USED"] >= 1
    assert rows.featureCount() == 9
    check_plan_layers(routes, waypoints, rows, speed=params["SPEED"], setup_min=params["SETUP_TIME"],
                      operators=params["OPERATORS"], battery_min=params["MAX_FLIGHT_TIME"],
                      mission_min=result["MISSION_TIME"])
    assert result["SOLVER_STATUS"] in ("optimal", "time limit")
    assert result["LOWER_BOUND"] <= result["MISSION_TIME"] + 1e-9
    gap = 100.0 * (result["MISSION_TIME"] - result["LOWER_BOUND"]) / result["MISSION_TIME"]
    assert result["GAP"] == pytest.approx(gap, abs=1e-6)
    if result["SOLVER_STATUS"] == "optimal":
        assert result["LOWER_BOUND"] == pytest.approx(result["MISSION_TIME"], rel=1e-6)
    for feature in routes.getFeatures():
        assert all(p.z() == pytest.approx(120.0) for p in feature.geometry().constGet().points())
        assert feature["trigger_m"] == pytest.approx(120 * 4.55 / 5.0 * 0.3)
        assert feature["reserve_pct"] == 0  # the paper plans batteries to the full


def test_schedule_follows_the_operators(sample_plan):
    """One sortie per UAV: the crew's table has each UAV's setup by operator (k − 1) mod O + 1 from
    t_s·(ceil(k/O) − 1), then its take-off at t_s·ceil(k/O) (eq. 7), or later when it waits on the ground for
    its landing slot, as its route says, and its landing when its route lands."""
    params, result = sample_plan
    (schedule,) = layers(result, "OUTPUT_SCHEDULE")
    (routes,) = layers(result, "OUTPUT_ROUTES")
    landings = {f["uav"]: f["land_min"] for f in routes.getFeatures()}
    launches = {f["uav"]: f["launch_min"] for f in routes.getFeatures()}
    tasks = {(row["task"], row["uav"]): row for row in schedule.getFeatures()}
    assert sorted(kind for kind, _ in tasks) == sorted(["setup", "takeoff", "landing"] * len(landings))
    for k, land in landings.items():
        batch = math.ceil(k / params["OPERATORS"])
        setup, takeoff, landing = tasks[("setup", k)], tasks[("takeoff", k)], tasks[("landing", k)]
        assert setup["operator"] == (k - 1) % params["OPERATORS"] + 1
        assert setup["start_min"] == pytest.approx(params["SETUP_TIME"] * (batch - 1))
        assert setup["end_min"] == pytest.approx(params["SETUP_TIME"] * batch)
        assert takeoff["start_min"] >= params["SETUP_TIME"] * batch - 1e-9
        assert takeoff["start_min"] == pytest.approx(launches[k])
        assert landing["start_min"] == pytest.approx(land)
        assert takeoff["operator"] is None or str(takeoff["operator"]) == "NULL"
        assert {setup["sortie"], takeoff["sortie"], landing["sortie"]} == {1}


def test_geopackage_outputs_carry_their_uav_style(sample_plan):
    _, result = sample_plan
    (routes,) = layers(result, "OUTPUT_ROUTES")
    assert isinstance(routes.renderer(), QgsCategorizedSymbolRenderer)
    assert routes.renderer().classAttribute() == "uav"


def test_kml_written_in_the_same_run_matches_the_waypoints(sample_plan):
    params, result = sample_plan
    root = ET.parse(params["OUTPUT_KML"]).getroot()
    assert root.tag == f"{KML}kml"
    folders = list(root.iter(f"{KML}Folder"))
    assert len(folders) == result["UAVS_USED"]
    (waypoints,) = layers(result, "OUTPUT_WAYPOINTS")
    assert sum(len(folder.findall(f"{KML}Placemark")) - 1 for folder in folders) == waypoints.featureCount()


def test_toolbox_loading_styles_the_layers(plugin, sample_field, sample_base_layer, qgis_new_project,
                                           monkeypatch):
    # QGIS 3.40+ loads results into iface.layerTreeView() when there is an iface (3.44 hands it to C++,
    # which refuses pytest-qgis's MagicMock); with none it loads them into the project, as a script does.
    from processing.gui import Postprocessing

    monkeypatch.setattr(Postprocessing, "iface", None, raising=False)
    params = {"INPUT": sample_field, "BASE": base_text(sample_base_layer), **PAPER_CAMERA, **FLEET,
              "TIME_LIMIT": 10, "OUTPUT_ROUTES": "TEMPORARY_OUTPUT", "OUTPUT_WAYPOINTS": "TEMPORARY_OUTPUT",
              "OUTPUT_ROWS": "TEMPORARY_OUTPUT", "OUTPUT_SCHEDULE": "TEMPORARY_OUTPUT"}
    processing.runAndLoadResults("uavcoverage:planmission", params)
    loaded = {layer.name(): layer for layer in QgsProject.instance().mapLayers().values()}
    styled = [layer for layer in loaded.values() if layer.geometryType() in (0, 1)]
    assert len(styled) == 3
    assert all(layer.renderer().type() in ("categorizedSymbol", "RuleRenderer") for layer in styled)


@pytest.mark.parametrize("change, words", [
    ({"MAX_UAVS": 0}, "MAX_UAVS"), ({"OPERATORS": 0}, "OPERATORS"), ({"SETUP_TIME": -1}, "SETUP_TIME"),
    ({"SPEED": 0}, "SPEED"), ({"MAX_FLIGHT_TIME": 0}, "MAX_FLIGHT_TIME"),
    ({"MAX_FLIGHT_TIME": 0.2}, "battery"),
])
def test_bad_fleet_input_is_refused_in_words(plugin, change, words, tmp_path):
    out = tmp_path / "routes.gpkg"
    params = {"INPUT": small_square(), "BASE": "-50,-50 [EPSG:32723]", **PAPER_CAMERA, **FLEET, **change,
              "OUTPUT_ROUTES": str(out), "OUTPUT_WAYPOINTS": "TEMPORARY_OUTPUT",
              "OUTPUT_ROWS": "TEMPORARY_OUTPUT"}
    with pytest.raises(QgsProcessingException, match=words):
        processing.run("uavcoverage:planmission", params)
    assert not out.exists()



@pytest.mark.parametrize("table, words", [
    (fleet_table([("name", "string"), ("speed_ms", "double"), ("max_flight_min", "double")], []),
     "FLEET is empty"),
    (fleet_table([("name", "string"), ("speed_ms", "double")], [("A", 15.0)]), "max_flight_min"),
])
def test_bad_fleet_table_is_refused_in_words(plugin, table, words):
    params = {"INPUT": small_square(), "BASE": "-50,-50 [EPSG:32723]", **PAPER_CAMERA, **FLEET,
              "FLEET": table, "OUTPUT_ROUTES": "TEMPORARY_OUTPUT", "OUTPUT_WAYPOINTS": "TEMPORARY_OUTPUT",
              "OUTPUT_ROWS": "TEMPORARY_OUTPUT"}
    with pytest.raises(QgsProcessingException, match=words):
        processing.run("uavcoverage:planmission", params)


def test_fleet_table_sets_names_speeds_and_batteries(plugin):
    table = fleet_table([("name", "string"), ("speed_ms", "double"), ("max_flight_min", "double")],
                        [("Harpia", 12.0, 25.0), ("Carcara", 18.0, 15.0)])
    params = {"INPUT": small_square(600), "BASE": "-50,-50 [EPSG:32723]", **PAPER_CAMERA, **FLEET,
              "FLEET": table, "SETUP_TIME": 0.5, "OUTPUT_ROUTES": "TEMPORARY_OUTPUT",
              "OUTPUT_WAYPOINTS": "TEMPORARY_OUTPUT", "OUTPUT_ROWS": "TEMPORARY_OUTPUT"}
    result = processing.run("uavcoverage:planmission", params)
    speeds = {"Harpia": 12.0, "Carcara": 18.0}
    for feature in result["OUTPUT_ROUTES"].getFeatures():
        length, speed = feature.geometry().length(), speeds[feature["name"]]
        # a fixed wing's time is its line's length / speed; the line draws arcs as chords (< 5.1e-5 short)
        assert feature["flight_min"] == pytest.approx(length / speed / 60, rel=1e-4)
        # each UAV turns on the radius of its own speed at the default 30° bank
        assert feature["turn_radius_m"] == pytest.approx(speed ** 2 / (9.80665 * math.tan(math.pi / 6)))


def test_cancel_stops_the_solver_within_seconds(plugin):
    import time

    feedback = QgsProcessingFeedback()
    big = small_square(2500)
    params = {"INPUT": big, "BASE": "-50,-50 [EPSG:32723]", **PAPER_CAMERA, **FLEET, "MAX_UAVS": 4,
              "MAX_FLIGHT_TIME": 60, "TIME_LIMIT": 120, "OUTPUT_ROUTES": "TEMPORARY_OUTPUT",
              "OUTPUT_WAYPOINTS": "TEMPORARY_OUTPUT", "OUTPUT_ROWS": "TEMPORARY_OUTPUT"}
    timer = threading.Timer(2.0, feedback.cancel)
    started = time.monotonic()
    timer.start()
    with pytest.raises(QgsProcessingException, match="Cancel"):
        processing.run("uavcoverage:planmission", params, feedback=feedback)
    assert time.monotonic() - started < 2.0 + 5.0


def test_rendered_picture_shows_every_uav_colour(sample_plan, tmp_path):
    from qgis.PyQt.QtGui import QColor, QImage
    from uavcoverage.plugin.core.export.palette import uav_color
    from uavcoverage.plugin.processing.render import render_layers

    _, result = sample_plan
    plan = layers(result, "OUTPUT_WAYPOINTS", "OUTPUT_ROUTES", "OUTPUT_ROWS")
    path = str(tmp_path / "plan.png")
    render_layers(plan, path, width=600, height=450)
    image = QImage(path)
    assert not image.isNull() and (image.width(), image.height()) == (600, 450)
    counts = {}
    for y in range(0, image.height(), 2):
        for x in range(0, image.width(), 2):
            rgb = image.pixelColor(x, y).getRgb()[:3]
            counts[rgb] = counts.get(rgb, 0) + 1
    assert len(counts) > 10, "the picture is blank"
    for k in range(1, result["UAVS_USED"] + 1):
        target = QColor(uav_color(k)).getRgb()[:3]
        near = sum(n for rgb, n in counts.items() if max(abs(a - b) for a, b in zip(rgb, target)) <= 12)
        assert near >= 50, f"UAV {k}'s colour {uav_color(k)} is missing from the picture"
