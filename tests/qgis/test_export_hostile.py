"""Hostile layers given to ``exportkml`` and ``exportmission``: a real plan's layers altered in memory (a
text ``uav``, a waypoint without geometry, a NULL ``eta_min``, MultiPoint waypoints, a point layer as
AREA). Each is refused in words naming the parameter, nothing written, never a traceback; what can be
read safely (digits as text, a MultiPoint of one point) is exported."""

import processing
import pytest
from plan_check import PAPER_CAMERA, small_square
from qgis.core import (
    QgsFeature,
    QgsField,
    QgsGeometry,
    QgsPointXY,
    QgsProcessingException,
    QgsVectorLayer,
    QgsWkbTypes,
)
from uavcoverage.plugin.processing.compat import FIELD_STRING

FLEET = {"MAX_UAVS": 2, "OPERATORS": 1, "SETUP_TIME": 4, "MAX_FLIGHT_TIME": 20, "SPEED": 15, "TIME_LIMIT": 2}


@pytest.fixture(scope="module")
def plan(plugin, tmp_path_factory):
    """The routes and waypoints layers of a real ``planmission`` run on ``small_square()``."""
    out = tmp_path_factory.mktemp("hostile_plan")
    result = processing.run("uavcoverage:planmission", {
        "INPUT": small_square(), "BASE": "-50,-50 [EPSG:32723]", **PAPER_CAMERA, **FLEET,
        "OUTPUT_ROUTES": str(out / "routes.gpkg"), "OUTPUT_WAYPOINTS": str(out / "waypoints.gpkg"),
        "OUTPUT_ROWS": str(out / "rows.gpkg")})
    routes = QgsVectorLayer(result["OUTPUT_ROUTES"], "routes", "ogr")
    waypoints = QgsVectorLayer(result["OUTPUT_WAYPOINTS"], "waypoints", "ogr")
    assert routes.isValid() and waypoints.isValid() and waypoints.featureCount() > 2
    return routes, waypoints


def copy(layer, geometry_type=None, text_fields=(), alter=None):
    """A memory copy of ``layer``: as ``geometry_type`` (a WKB name), with ``text_fields`` as String,
    and ``alter(index, attributes, geometry)`` returning each feature's (attributes, geometry)."""
    geometry_type = geometry_type or QgsWkbTypes.displayString(layer.wkbType())
    result = QgsVectorLayer(f"{geometry_type}?crs={layer.crs().authid()}", layer.name(), "memory")
    fields = [f for f in layer.fields() if f.name() != "fid"]
    result.dataProvider().addAttributes([QgsField(f.name(), FIELD_STRING) if f.name() in text_fields
                                         else QgsField(f) for f in fields])
    result.updateFields()
    features = []
    for index, source in enumerate(layer.getFeatures()):
        attributes = [source[f.name()] for f in fields]
        attributes = [str(v) if f.name() in text_fields else v for f, v in zip(fields, attributes)]
        geometry = QgsGeometry(source.geometry())
        if alter is not None:
            attributes, geometry = alter(index, attributes, geometry)
        feature = QgsFeature(result.fields())
        feature.setAttributes(attributes)
        feature.setGeometry(geometry)
        features.append(feature)
    assert result.dataProvider().addFeatures(features)
    return result


def column(layer, name):
    return [f.name() for f in layer.fields() if f.name() != "fid"].index(name)


def export(algorithm, routes, waypoints, tmp_path, area=None):
    if algorithm == "uavcoverage:exportkml":
        params = {"ROUTES": routes, "WAYPOINTS": waypoints, "OUTPUT": str(tmp_path / "plan.kml")}
        if area is not None:
            params["AREA"] = area
    else:
        params = {"ROUTES": routes, "WAYPOINTS": waypoints, "FORMAT": 2,
                  "OUTPUT_FOLDER": str(tmp_path / "missions")}
    return processing.run(algorithm, params)


def refused(algorithm, routes, waypoints, tmp_path, *words, area=None):
    with pytest.raises(QgsProcessingException) as caught:
        export(algorithm, routes, waypoints, tmp_path, area)
    message = str(caught.value)
    assert "Traceback" not in message
    for word in words:
        assert word in message
    assert list(tmp_path.iterdir()) == []
    return message


ALGORITHMS = ["uavcoverage:exportkml", "uavcoverage:exportmission"]


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_text_uav_that_is_no_number_is_refused(plan, tmp_path, algorithm):
    routes, waypoints = plan
    uav = column(routes, "uav")

    def name_it(index, attributes, geometry):
        attributes[uav] = f"UAV {attributes[uav]}"
        return attributes, geometry

    bad = copy(routes, text_fields=("uav",), alter=name_it)
    message = refused(algorithm, bad, waypoints, tmp_path, "ROUTES", "'uav'", '"UAV 1"')
    assert "not a whole number" in message


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_text_uav_holding_digits_is_read(plan, tmp_path, algorithm):
    routes, waypoints = plan
    export(algorithm, copy(routes, text_fields=("uav",)), copy(waypoints, text_fields=("uav", "seq")),
           tmp_path)
    assert list(tmp_path.iterdir())


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_waypoint_without_geometry_is_refused(plan, tmp_path, algorithm):
    routes, waypoints = plan
    bad = copy(waypoints, alter=lambda i, a, g: (a, QgsGeometry() if i == 2 else g))
    message = refused(algorithm, routes, bad, tmp_path, "WAYPOINTS", "feature 3", "no geometry")
    assert "one point per waypoint" in message


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_null_eta_is_refused(plan, tmp_path, algorithm):
    routes, waypoints = plan
    eta = column(waypoints, "eta_min")

    def drop_eta(index, attributes, geometry):
        if index == 1:
            attributes[eta] = None
        return attributes, geometry

    refused(algorithm, routes, copy(waypoints, alter=drop_eta), tmp_path, "WAYPOINTS", "'eta_min'", "NULL",
            "feature 2")


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_multipoint_waypoints_of_one_point_are_read(plan, tmp_path, algorithm):
    routes, waypoints = plan
    multi = copy(waypoints, "MultiPointZ", alter=lambda i, a, g: (a, QgsGeometry.collectGeometry([g])))
    assert QgsWkbTypes.isMultiType(multi.wkbType())
    assert next(multi.getFeatures()).geometry().isMultipart()
    export(algorithm, routes, multi, tmp_path)
    assert list(tmp_path.iterdir())


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_multipoint_waypoint_of_two_points_is_refused(plan, tmp_path, algorithm):
    routes, waypoints = plan

    def two_points(index, attributes, geometry):
        point = geometry.asPoint()
        parts = [geometry] if index != 4 else [geometry, QgsGeometry.fromPointXY(
            QgsPointXY(point.x() + 10, point.y()))]
        return attributes, QgsGeometry.collectGeometry(parts)

    bad = copy(waypoints, "MultiPoint", alter=two_points)
    refused(algorithm, routes, bad, tmp_path, "WAYPOINTS", "feature 5", "2 points")


def test_point_layer_as_area_is_refused(plan, tmp_path):
    routes, waypoints = plan
    message = refused("uavcoverage:exportkml", routes, waypoints, tmp_path, "AREA", "polygon",
                      area=copy(waypoints))
    assert "Point" in message
