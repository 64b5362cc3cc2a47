"""Numbers of the core reach QGIS as Python numbers: QGIS takes a numpy scalar for an object, so a feature
attribute "Could not convert value ()" and the run stopped, and qgis_process printed a number output empty."""

from dataclasses import replace

import numpy as np
import processing
import pytest
from plan_check import PAPER_CAMERA, small_square
from qgis.core import QgsVectorLayer
from uavcoverage.plugin.processing import engine

PLAN = {"BASE": "-50,-50 [EPSG:32723]", **PAPER_CAMERA, "MAX_UAVS": 2, "SETUP_TIME": 1, "MAX_FLIGHT_TIME": 30,
        "SPEED": 15, "TIME_LIMIT": 10}


def test_numpy_times_and_bounds_are_written_and_reported_as_numbers(plugin, tmp_path, monkeypatch):
    planned = engine.planner.plan_mission

    def with_numpy_numbers(*args, **kwargs):
        plan = planned(*args, **kwargs)
        routes = tuple(replace(route, setup_delay_s=np.float64(route.setup_delay_s),
                               flight_time_s=np.float64(route.flight_time_s)) for route in plan.routes)
        return replace(plan, routes=routes, lower_bound_s=np.float64(0.9 * plan.mission_time_s))

    monkeypatch.setattr(engine.planner, "plan_mission", with_numpy_numbers)
    result = processing.run("uavcoverage:planmission", {"INPUT": small_square(400), **PLAN,
                                                        "OUTPUT_ROUTES": str(tmp_path / "routes.gpkg"),
                                                        "OUTPUT_WAYPOINTS": "TEMPORARY_OUTPUT",
                                                        "OUTPUT_ROWS": "TEMPORARY_OUTPUT"})
    assert type(result["LOWER_BOUND"]) is float and type(result["GAP"]) is float
    assert result["GAP"] == pytest.approx(10.0)
    assert result["LOWER_BOUND"] == pytest.approx(0.9 * result["MISSION_TIME"])
    routes = QgsVectorLayer(result["OUTPUT_ROUTES"], "routes", "ogr")
    launches = sorted(feature["launch_min"] for feature in routes.getFeatures())
    assert routes.featureCount() == result["UAVS_USED"] and all(isinstance(t, float) for t in launches)
