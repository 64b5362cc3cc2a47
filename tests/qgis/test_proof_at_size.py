"""A proven gap at a real size through ``planmission``: the sample field's 40 rows and 7 UAVs (issue 20's
survey) with landing slots, the gap it proves checked against the mission time and the landing spacing
recomputed from the routes layer."""

import math

import processing
import pytest
from qgis.core import QgsCoordinateReferenceSystem, QgsCoordinateTransform, QgsProject, QgsVectorLayer
from test_plan_mission_alg import base_text, utm_of

SURVEY = {"SENSOR_WIDTH": 6.17, "FOCAL_LENGTH": 23, "ALTITUDE": 120, "SIDE_OVERLAP": 30, "MAX_UAVS": 7,
          "OPERATORS": 1, "SETUP_TIME": 2, "MAX_FLIGHT_TIME": 30, "SPEED": 15, "FLIGHT_MODEL": 0,
          "TIME_LIMIT": 60}
"""40 rows 22.5 m apart, seven fixed wings, one operator, the defaults otherwise: full altitude layers,
take-offs and landings 30 s apart (LAUNCH_INTERVAL, LANDING_INTERVAL), which the routing plans and its bound
counts (README, Solving). Issue 20 asks for a gap of at most 2 % here."""
LANDING_INTERVAL_MIN = 0.5


def test_forty_rows_and_seven_uavs_with_landing_slots_are_proven_within_two_percent(plugin, sample_gpkg,
                                                                                       tmp_path):
    base = QgsVectorLayer(f"{sample_gpkg}|layername=base", "base", "ogr")
    result = processing.run("uavcoverage:planmission", {
        "INPUT": f"{sample_gpkg}|layername=field", "BASE": base_text(base), **SURVEY,
        "OUTPUT_ROUTES": str(tmp_path / "routes.gpkg"), "OUTPUT_WAYPOINTS": "TEMPORARY_OUTPUT",
        "OUTPUT_ROWS": str(tmp_path / "rows.gpkg")})
    routes = QgsVectorLayer(result["OUTPUT_ROUTES"], "routes", "ogr")
    assert QgsVectorLayer(result["OUTPUT_ROWS"], "rows", "ogr").featureCount() == 40
    to_metres = QgsCoordinateTransform(routes.crs(), QgsCoordinateReferenceSystem(utm_of(routes)),
                                       QgsProject.instance())
    lands, ready = [], 0.0
    for route in sorted(routes.getFeatures(), key=lambda f: f["uav"]):
        # eq. 26: one operator, setups 2 min apart, take-offs at least 30 s apart; a UAV may wait longer on
        # the ground for its landing slot. It flies its line (holds included) at its speed.
        ready = max(SURVEY["SETUP_TIME"] * math.ceil(route["uav"] / SURVEY["OPERATORS"]), ready + 0.5)
        assert route["launch_min"] >= ready - 1e-6
        line = [to_metres.transform(p.x(), p.y()) for p in route.geometry().constGet().points()]
        metres = sum(math.dist((a.x(), a.y()), (b.x(), b.y())) for a, b in zip(line, line[1:]))
        lands.append(route["launch_min"] + metres / SURVEY["SPEED"] / 60)
    assert len(lands) == result["UAVS_USED"] >= 5
    assert all(b - a >= LANDING_INTERVAL_MIN - 1e-4 for a, b in zip(sorted(lands), sorted(lands)[1:]))
    assert max(lands) == pytest.approx(result["MISSION_TIME"], rel=1e-3)
    assert result["LOWER_BOUND"] <= result["MISSION_TIME"]
    gap = 100 * (result["MISSION_TIME"] - result["LOWER_BOUND"]) / result["MISSION_TIME"]
    assert result["GAP"] == pytest.approx(gap, abs=1e-6) and gap <= 2.0
