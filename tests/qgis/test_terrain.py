"""Issue 18, points 3 and 5: plans over a DEM made here (a Gaussian hill, a slope, a ridge, as GeoTIFFs in
UTM 23S), checked on the output layers and the KML against the ground recomputed from the same formulas."""

import math
import xml.etree.ElementTree as ET  # nosec B405  # parses the KML this test wrote

import numpy as np
import processing
import pytest
from osgeo import gdal, osr
from plan_check import KML, PAPER_CAMERA, memory_polygon
from pymavlink import mavwp
from pyproj import Transformer
from qgis.core import QgsProcessingException, QgsVectorLayer

CRS = "EPSG:32723"
X0, Y0 = 500000.0, 7400000.0
SIZE = 600.0
CELL = 5.0
BASE_GROUND = 700.0
HILL = 40.0
SIGMA = 150.0
ALTITUDE = 60.0
SPACING = 20.0


def hill(x, y):
    """Ground of the hill DEM, metres above sea level: a Gaussian hill on the area's centre."""
    r2 = (np.asarray(x) - X0 - SIZE / 2) ** 2 + (np.asarray(y) - Y0 - SIZE / 2) ** 2
    return BASE_GROUND + HILL * np.exp(-r2 / (2 * SIGMA ** 2))


def slope(x, y, grade=0.1):
    """Flat at the base's level west of the area, then rising ``grade`` m per m eastwards across it (and level
    again east of it)."""
    return BASE_GROUND + grade * np.clip(np.asarray(x) - X0, 0.0, SIZE) + 0.0 * np.asarray(y)


def ridge(x, y):
    """Flat ground at the base's level with an 80 m wall, 100 m thick, between the base and the area."""
    x = np.asarray(x)
    return BASE_GROUND + np.where((x > X0 - 250) & (x < X0 - 150), 80.0, 0.0) + 0.0 * np.asarray(y)


def write_dem(path, ground, margin=1500.0):
    """A Float32 GeoTIFF of ``ground`` sampled at the cell centres, ``margin`` m around the area."""
    left, top = X0 - margin, Y0 + SIZE + margin
    cells = int((SIZE + 2 * margin) / CELL)
    xs = left + CELL * (np.arange(cells) + 0.5)
    ys = top - CELL * (np.arange(cells) + 0.5)
    grid = ground(xs[None, :], ys[:, None]).astype(np.float32)
    dataset = gdal.GetDriverByName("GTiff").Create(str(path), cells, cells, 1, gdal.GDT_Float32)
    dataset.SetGeoTransform((left, CELL, 0.0, top, 0.0, -CELL))
    reference = osr.SpatialReference()
    reference.ImportFromEPSG(32723)
    dataset.SetProjection(reference.ExportToWkt())
    dataset.GetRasterBand(1).WriteArray(grid)
    dataset.GetRasterBand(1).SetNoDataValue(-9999.0)
    dataset.FlushCache()
    del dataset
    return str(path)


def area():
    return memory_polygon(f"POLYGON(({X0} {Y0}, {X0 + SIZE} {Y0}, {X0 + SIZE} {Y0 + SIZE}, {X0} {Y0 + SIZE}, "
                          f"{X0} {Y0}))")


BASE = f"{X0 - 100},{Y0 - 100} [{CRS}]"
MULTIROTOR = {"VEHICLE_TYPE": 1, "SPEED": 12, "MAX_UAVS": 2, "OPERATORS": 2, "SETUP_TIME": 2,
              "MAX_FLIGHT_TIME": 40, "TIME_LIMIT": 10}
FIXED_WING = {"VEHICLE_TYPE": 0, "SPEED": 15, "TURN_RADIUS": 40, "MAX_UAVS": 2, "OPERATORS": 2,
              "SETUP_TIME": 2, "MAX_FLIGHT_TIME": 40, "TIME_LIMIT": 10}


def plan(out, dem, mode, fleet, **extra):
    params = {"INPUT": area(), "BASE": BASE, **PAPER_CAMERA, "ALTITUDE": ALTITUDE, "SENSOR_HEIGHT": 4.55,
              "SWEEP_ANGLE": 0, "SEPARATION_MODE": 0, **fleet, "DEM": dem, "TERRAIN_MODE": mode,
              "TERRAIN_SPACING": SPACING,
              "OUTPUT_ROUTES": str(out / "routes.gpkg"), "OUTPUT_WAYPOINTS": str(out / "waypoints.gpkg"),
              "OUTPUT_ROWS": str(out / "rows.gpkg"), "OUTPUT_KML": str(out / "plan.kml"), **extra}
    result = processing.run("uavcoverage:planmission", params)
    routes, waypoints = (QgsVectorLayer(result[name], name, "ogr") for name in ("OUTPUT_ROUTES",
                                                                                 "OUTPUT_WAYPOINTS"))
    return result, routes, waypoints


def rows_flown(routes, waypoints):
    """Per UAV: the route's vertices (x, y, Z) and, per row, its (start, end) waypoints' positions."""
    marks = {}
    for point in waypoints.getFeatures():
        marks.setdefault(point["uav"], []).append(point)
    for route in routes.getFeatures():
        line = np.array([(p.x(), p.y(), p.z()) for p in route.geometry().constGet().points()])
        points = sorted(marks[route["uav"]], key=lambda m: m["seq"])
        starts = [m for m in points if m["kind"] == "row_start"]
        ends = [m for m in points if m["kind"] == "row_end"]
        yield line, [((a.geometry().constGet().x(), a.geometry().constGet().y()),
                      (b.geometry().constGet().x(), b.geometry().constGet().y()))
                     for a, b in zip(starts, ends)]


def heights_along(line, a, b, step=5.0):
    """Samples every ``step`` m from ``a`` to ``b`` (a row of the line) and the line's Z there, linear
    between its vertices on that row."""
    a, b = np.asarray(a), np.asarray(b)
    length = float(np.hypot(*(b - a)))
    direction = (b - a) / length
    along = (line[:, :2] - a) @ direction
    off = np.abs((line[:, :2] - a) @ np.array([-direction[1], direction[0]]))
    on = (off < 1e-3) & (along > -1e-3) & (along < length + 1e-3)
    order = np.argsort(along[on])
    s = np.arange(0.0, length + 1e-9, step)
    z = np.interp(s, along[on][order], line[on][order, 2])
    xy = a + s[:, None] * direction
    return xy, z


@pytest.fixture(scope="module")
def hill_follow(plugin, tmp_path_factory):
    out = tmp_path_factory.mktemp("hill_follow")
    dem = write_dem(out / "hill.tif", hill)
    return (out, *plan(out, dem, 2, MULTIROTOR))  # transit layers (SEPARATION_MODE 0): every row at ALTITUDE


def test_terrain_following_keeps_altitude_above_the_dem_at_every_sampled_point(hill_follow):
    _, _, routes, waypoints = hill_follow
    count = 0
    for line, rows in rows_flown(routes, waypoints):
        for a, b in rows:
            xy, z = heights_along(line, a, b)
            assert z - hill(xy[:, 0], xy[:, 1]) == pytest.approx(np.full(len(z), ALTITUDE), abs=1.0)
            count += len(z)
    assert count > 500


def test_terrain_waypoints_are_at_most_terrain_spacing_apart_and_above_sea_level(hill_follow):
    _, _, _, waypoints = hill_follow
    points = sorted(waypoints.getFeatures(), key=lambda m: (m["uav"], m["seq"]))
    on_rows = [m for m in points if m["kind"] in ("row_start", "terrain", "row_end")]
    base_ground = float(hill(X0 - 100, Y0 - 100))  # the ground at BASE, from the hill's formula
    assert sum(1 for m in on_rows if m["kind"] == "terrain") > 50
    for m in on_rows:
        p = m.geometry().constGet()
        assert p.z() - float(hill(p.x(), p.y())) == pytest.approx(ALTITUDE, abs=1.0)
        assert p.z() == pytest.approx(m["alt_m"] + base_ground, abs=1e-3)  # alt_m: above the base
    for a, b in zip(on_rows, on_rows[1:]):
        if a["kind"] != "row_end":
            pa, pb = a.geometry().constGet(), b.geometry().constGet()
            assert math.hypot(pb.x() - pa.x(), pb.y() - pa.y()) <= SPACING + 1e-6
    base = next(m for m in points if m["kind"] == "base").geometry().constGet()
    assert base.z() == pytest.approx(base_ground, abs=1e-3)  # home elevation from the DEM


def test_the_kml_is_in_metres_above_sea_level(hill_follow):
    out, *_ = hill_follow
    root = ET.parse(out / "plan.kml").getroot()  # nosec B314
    to_utm = Transformer.from_crs("EPSG:4326", CRS, always_xy=True)
    placemarks = [p for p in root.iter(f"{KML}Placemark") if p.find(f"{KML}Point") is not None]
    modes = {p.find(f"{KML}Point/{KML}altitudeMode").text for p in placemarks
             if p.find(f"{KML}styleUrl").text.startswith("#uav")}
    assert modes == {"absolute"}
    lines = [p.find(f"{KML}LineString") for p in root.iter(f"{KML}Placemark")
             if p.find(f"{KML}LineString") is not None]
    assert lines and {line.find(f"{KML}altitudeMode").text for line in lines} == {"absolute"}
    checked = 0
    for p in placemarks:
        text = p.find(f"{KML}description")
        if text is None or "camera on" not in (text.text or ""):
            continue
        lon, lat, alt = map(float, p.find(f"{KML}Point/{KML}coordinates").text.split(","))
        x, y = to_utm.transform(lon, lat)
        assert alt - float(hill(x, y)) == pytest.approx(ALTITUDE, abs=1.0)
        checked += 1
    assert checked > 50


@pytest.fixture(scope="module")
def hill_dem(plugin, tmp_path_factory):
    out = tmp_path_factory.mktemp("hill")
    return out, write_dem(out / "hill.tif", hill)


def test_one_altitude_per_row_is_altitude_above_the_highest_ground_under_its_footprint(hill_dem):
    out, dem = hill_dem
    result, routes, waypoints = plan(out, dem, 1, MULTIROTOR)
    width = ALTITUDE * PAPER_CAMERA["SENSOR_WIDTH"] / PAPER_CAMERA["FOCAL_LENGTH"]  # eq. 1 at ALTITUDE
    assert result["FOOTPRINT_WIDTH"] == pytest.approx(width)
    spacing = next(QgsVectorLayer(result["OUTPUT_ROWS"], "rows", "ogr").getFeatures())["spacing_m"]
    assert spacing <= width * (1 - PAPER_CAMERA["SIDE_OVERLAP"] / 100) + 1e-9
    for line, rows in rows_flown(routes, waypoints):
        for a, b in rows:
            _, z = heights_along(line, a, b)
            assert np.ptp(z) == pytest.approx(0.0, abs=1e-6)  # level
            across = np.linspace(-width / 2, width / 2, 41)
            ys = np.linspace(a[1], b[1], 121)
            highest = hill(a[0] + across[None, :], ys[:, None]).max()
            # the footprint at the highest ground is the nominal one: the overlap holds there
            assert z[0] - highest == pytest.approx(ALTITUDE, abs=0.5)
            assert z[0] - highest >= ALTITUDE - 0.5


def test_flat_mode_spaces_the_rows_for_the_least_height_above_the_ground(hill_dem):
    _, dem = hill_dem
    params = {"INPUT": area(), "BASE": BASE, **PAPER_CAMERA, "ALTITUDE": 120, "SWEEP_ANGLE": 0, "DEM": dem,
              "TERRAIN_MODE": 0, "OUTPUT": "memory:"}
    plain = processing.run("uavcoverage:coveragerows", {**params, "DEM": None})
    over = processing.run("uavcoverage:coveragerows", params)
    base_ground = float(hill(X0 - 100, Y0 - 100))
    least = 120 + base_ground - (BASE_GROUND + HILL)  # the hill's top is under the middle rows
    ratio = PAPER_CAMERA["SENSOR_WIDTH"] / PAPER_CAMERA["FOCAL_LENGTH"]
    assert over["FOOTPRINT_WIDTH"] == pytest.approx(least * ratio, rel=2e-3)
    assert plain["FOOTPRINT_WIDTH"] == pytest.approx(120 * ratio)
    assert over["ROW_SPACING"] <= least * ratio * 0.7 + 1e-6 < plain["ROW_SPACING"]
    assert over["ROW_COUNT"] > plain["ROW_COUNT"]
    assert over["TRIGGER_DISTANCE"] < plain["TRIGGER_DISTANCE"]


def test_flat_mode_too_low_over_the_hill_names_min_clearance(hill_dem):
    out, dem = hill_dem
    with pytest.raises(QgsProcessingException, match=r"MIN_CLEARANCE.*ALTITUDE|ALTITUDE.*MIN_CLEARANCE"):
        plan(out, dem, 0, MULTIROTOR)  # 60 m above the base, 20 m above the hill's top


def test_a_ridge_on_the_way_to_the_area_is_refused_naming_min_clearance(plugin, tmp_path):
    dem = write_dem(tmp_path / "ridge.tif", ridge)
    base = f"{X0 - 400},{Y0 + 300} [{CRS}]"
    with pytest.raises(QgsProcessingException, match="MIN_CLEARANCE") as error:
        plan(tmp_path, dem, 2, MULTIROTOR, BASE=base)
    assert "BASE" in str(error.value) and "ALTITUDE" in str(error.value)
    assert not (tmp_path / "plan.kml").exists()


def test_terrain_mode_without_a_dem_names_dem(plugin, tmp_path):
    with pytest.raises(QgsProcessingException, match="DEM"):
        plan(tmp_path, None, 2, MULTIROTOR)


def test_a_dem_that_misses_the_area_names_dem(plugin, tmp_path):
    far = lambda x, y: hill(np.asarray(x) + 50000, y)  # noqa: E731
    dataset_path = write_dem(tmp_path / "far.tif", far, margin=100)
    dataset = gdal.Open(dataset_path, gdal.GA_Update)
    left, cell, _, top, _, _ = dataset.GetGeoTransform()
    dataset.SetGeoTransform((left + 50000, cell, 0.0, top, 0.0, -cell))
    del dataset
    with pytest.raises(QgsProcessingException, match="DEM"):
        plan(tmp_path, dataset_path, 2, MULTIROTOR)


@pytest.mark.parametrize("grade", [0.1, 0.16])
def test_a_fixed_wing_follows_a_slope_it_can_climb_and_flies_its_envelope_over_a_steeper_one(
        plugin, tmp_path, grade):
    dem = write_dem(tmp_path / "slope.tif", lambda x, y: slope(x, y, grade))
    # rows up the slope; take-off and landing northwards, on the flat ground west of the area
    _, routes, waypoints = plan(tmp_path, dem, 2, FIXED_WING, SWEEP_ANGLE=90, MIN_CLEARANCE=20,
                                BASE=f"{X0 - 150},{Y0 + 300} [{CRS}]", LANDING_HEADING=0)
    limit = 2.0 / 15.0  # min(climb 3, descent 2 m/s) / 15 m/s: the steepest a row is flown either way
    for line, rows in rows_flown(routes, waypoints):
        for a, b in rows:
            xy, z = heights_along(line, a, b)
            above = z - slope(xy[:, 0], xy[:, 1], grade)
            if grade < limit:
                assert above == pytest.approx(np.full(len(z), ALTITUDE), abs=1.0)
            else:
                assert above.min() >= ALTITUDE - 0.5  # the 5 m cells round the slope's top corner
                assert np.abs(np.diff(z) / 5.0).max() <= limit + 1e-6
                assert above.max() > ALTITUDE + 10  # it does fly higher, over the low end


def test_full_layers_fly_each_uav_its_own_step_above_the_ground(hill_dem):
    out, dem = hill_dem
    _, routes, waypoints = plan(out, dem, 2, {**MULTIROTOR, "MAX_UAVS": 3, "OPERATORS": 3}, SEPARATION_MODE=1,
                                ALTITUDE_STEP=10)
    layers = set()
    for k, (line, rows) in enumerate(rows_flown(routes, waypoints), start=1):
        for a, b in rows:
            xy, z = heights_along(line, a, b)
            above = z - hill(xy[:, 0], xy[:, 1])
            assert above == pytest.approx(np.full(len(z), ALTITUDE + 10 * (k - 1)), abs=1.0)
            layers.add(k)
    assert len(layers) >= 2


def write_geographic_dem(path, ground, margin=1500.0):
    """The same ground as a Float32 GeoTIFF in EPSG:4326 (cells of about 5 m), sampled at its cells' centres
    through their UTM positions."""
    to_lonlat = Transformer.from_crs(CRS, "EPSG:4326", always_xy=True)
    to_utm = Transformer.from_crs("EPSG:4326", CRS, always_xy=True)
    (west, east), (south, north) = (np.array(v) for v in to_lonlat.transform(
        [X0 - margin, X0 + SIZE + margin], [Y0 - margin, Y0 + SIZE + margin]))
    cell = 5e-5
    cols, rows = int((east - west) / cell), int((north - south) / cell)
    lon = west + cell * (np.arange(cols) + 0.5)
    lat = north - cell * (np.arange(rows) + 0.5)
    x, y = to_utm.transform(*np.meshgrid(lon, lat))
    dataset = gdal.GetDriverByName("GTiff").Create(str(path), cols, rows, 1, gdal.GDT_Float32)
    dataset.SetGeoTransform((west, cell, 0.0, north, 0.0, -cell))
    reference = osr.SpatialReference()
    reference.ImportFromEPSG(4326)
    dataset.SetProjection(reference.ExportToWkt())
    dataset.GetRasterBand(1).WriteArray(ground(x, y).astype(np.float32))
    del dataset
    return str(path)


def test_a_dem_in_another_crs_is_sampled_through_the_transformation(plugin, tmp_path):
    dem = write_geographic_dem(tmp_path / "hill4326.tif", hill)
    _, routes, waypoints = plan(tmp_path, dem, 2, MULTIROTOR)
    for line, rows in rows_flown(routes, waypoints):
        for a, b in rows:
            xy, z = heights_along(line, a, b)
            assert z - hill(xy[:, 0], xy[:, 1]) == pytest.approx(np.full(len(z), ALTITUDE), abs=1.0)


def test_flat_mode_flies_altitude_above_the_base_in_metres_above_sea_level(hill_dem):
    out, dem = hill_dem
    result, routes, waypoints = plan(out, dem, 0, MULTIROTOR, ALTITUDE=120)
    base_ground = float(hill(X0 - 100, Y0 - 100))
    for line, rows in rows_flown(routes, waypoints):
        for a, b in rows:
            _, z = heights_along(line, a, b)
            assert z == pytest.approx(np.full(len(z), base_ground + 120.0), abs=1e-3)
    ratio = PAPER_CAMERA["SENSOR_WIDTH"] / PAPER_CAMERA["FOCAL_LENGTH"]
    assert result["FOOTPRINT_WIDTH"] == pytest.approx((120 + base_ground - BASE_GROUND - HILL) * ratio,
                                                      rel=2e-3)


def test_coverage_rows_in_flat_mode_without_a_base_names_base(hill_dem):
    _, dem = hill_dem
    with pytest.raises(QgsProcessingException, match="BASE"):
        processing.run("uavcoverage:coveragerows", {"INPUT": area(), **PAPER_CAMERA, "DEM": dem,
                                                    "TERRAIN_MODE": 0, "OUTPUT": "memory:"})
    follow = processing.run("uavcoverage:coveragerows", {"INPUT": area(), **PAPER_CAMERA, "DEM": dem,
                                                         "TERRAIN_MODE": 2, "OUTPUT": "memory:"})
    assert follow["ROW_COUNT"] > 0  # the other modes need no base


def test_exports_from_the_layers_of_a_dem_plan_keep_heights_above_sea_level(hill_follow, tmp_path):
    """exportkml and exportmission on the routes and waypoints of a DEM plan: the KML absolute and the
    .waypoints in the AMSL frame (0), each camera-on point ALTITUDE ± 1 m above the hill recomputed here."""
    _, result, _, _ = hill_follow
    layers = {"ROUTES": result["OUTPUT_ROUTES"], "WAYPOINTS": result["OUTPUT_WAYPOINTS"]}
    kml = processing.run("uavcoverage:exportkml", {**layers, "OUTPUT": str(tmp_path / "layers.kml")})
    root = ET.parse(kml["OUTPUT"]).getroot()  # nosec B314
    to_utm = Transformer.from_crs("EPSG:4326", CRS, always_xy=True)
    lines = [p.find(f"{KML}LineString") for p in root.iter(f"{KML}Placemark")
             if p.find(f"{KML}LineString") is not None]
    assert lines and {line.find(f"{KML}altitudeMode").text for line in lines} == {"absolute"}
    for line in lines:
        for text in line.find(f"{KML}coordinates").text.split():
            lon, lat, alt = map(float, text.split(","))
            x, y = to_utm.transform(lon, lat)
            assert alt >= float(hill(x, y)) - 1e-6, "the drawn line never goes under the ground"
    folder = tmp_path / "missions"
    processing.run("uavcoverage:exportmission", {**layers, "FORMAT": "waypoints",
                                                 "OUTPUT_FOLDER": str(folder)})
    checked = 0
    for path in sorted(folder.glob("*.waypoints")):
        loader = mavwp.MAVWPLoader()
        loader.load(str(path))
        items = [loader.wp(index) for index in range(1, loader.count())]
        positioned = [item for item in items if item.command == 16]  # MAV_CMD_NAV_WAYPOINT
        assert positioned and {item.frame for item in positioned} == {0}  # MAV_FRAME_GLOBAL: AMSL
        for item in positioned:
            x, y = to_utm.transform(item.y, item.x)
            if item.z - float(hill(x, y)) == pytest.approx(ALTITUDE, abs=1.0):
                checked += 1
    assert checked > 50
