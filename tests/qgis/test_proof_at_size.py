"""A proven gap at a real size through ``planmission``: the sample field's 40 rows and 7 UAVs (issue 20's
survey), with the gap it proves checked against the mission time recomputed from the routes layer."""

import math

import processing
import pytest
from qgis.core import QgsCoordinateReferenceSystem, QgsCoordinateTransform, QgsProject, QgsVectorLayer
from test_plan_mission_alg import base_text, utm_of

SURVEY = {"SENSOR_WIDTH": 6.17, "FOCAL_LENGTH": 23, "ALTITUDE": 120, "SIDE_OVERLAP": 30, "MAX_UAVS": 7,
          "OPERATORS": 1, "SETUP_TIME": 2, "MAX_FLIGHT_TIME": 30, "SPEED": 15, "FLIGHT_MODEL": 0,
          "SEPARATION_MODE": 2, "TIME_LIMIT": 60, "MIP_GAP": 0.5}
"""40 rows 22.5 m apart, seven fixed wings, one operator; no separation layers or landing slots (their
spacing comes after the routing and is not in its bound: README, Solving). MIP_GAP 0.5 %, well inside the
2 % asked: the combinatorial bound alone proves 1.4 % here (bench/REPORT-bound-turn.md), the route LP bound
0.04 %."""


def test_forty_rows_and_seven_uavs_are_proven_within_half_a_percent(plugin, sample_gpkg, tmp_path):
    base = QgsVectorLayer(f"{sample_gpkg}|layername=base", "base", "ogr")
    result = processing.run("uavcoverage:planmission", {
        "INPUT": f"{sample_gpkg}|layername=field", "BASE": base_text(base), **SURVEY,
        "OUTPUT_ROUTES": str(tmp_path / "routes.gpkg"), "OUTPUT_WAYPOINTS": "TEMPORARY_OUTPUT",
        "OUTPUT_ROWS": str(tmp_path / "rows.gpkg")})
    routes = QgsVectorLayer(result["OUTPUT_ROUTES"], "routes", "ogr")
    assert QgsVectorLayer(result["OUTPUT_ROWS"], "rows", "ogr").featureCount() == 40
    to_metres = QgsCoordinateTransform(routes.crs(), QgsCoordinateReferenceSystem(utm_of(routes)),
                                       QgsProject.instance())
    lands = []
    for route in routes.getFeatures():      # a fixed wing flies its line at its speed, climb and descent too
        line = [to_metres.transform(p.x(), p.y()) for p in route.geometry().constGet().points()]
        metres = sum(math.dist((a.x(), a.y()), (b.x(), b.y())) for a, b in zip(line, line[1:]))
        launch_min = SURVEY["SETUP_TIME"] * math.ceil(route["uav"] / SURVEY["OPERATORS"])
        lands.append(launch_min + metres / SURVEY["SPEED"] / 60)
    assert len(lands) == result["UAVS_USED"] >= 5
    assert max(lands) == pytest.approx(result["MISSION_TIME"], rel=1e-3)
    assert result["LOWER_BOUND"] <= result["MISSION_TIME"]
    gap = 100 * (result["MISSION_TIME"] - result["LOWER_BOUND"]) / result["MISSION_TIME"]
    assert result["GAP"] == pytest.approx(gap, abs=1e-6) and gap <= SURVEY["MIP_GAP"]
