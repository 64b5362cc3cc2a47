"""The local metric frame: which CRS the core plans in, and that the rows do not depend on the layer's CRS."""

import numpy as np
import pyproj
import pytest
import shapely
from shapely import affinity
from shapely.geometry import Point, Polygon, box
from uavcoverage.plugin.core.errors import PlanningError
from uavcoverage.plugin.core.geometry.crs import LocalFrame, local_frame_for, utm_crs_for
from uavcoverage.plugin.core.geometry.decomposition import decompose

UTM_23S = "EPSG:32723"   # Minas Gerais, Brazil: 48° W to 42° W, south
# The paper's 900 m × 1600 m field (§5), turned 25° and placed near Belo Horizonte.
FIELD_UTM = affinity.rotate(box(610_000, 7_800_000, 611_600, 7_800_900), 25, origin="centroid")


def _lonlat(geom, crs):
    to_wgs84 = pyproj.Transformer.from_crs(crs, "EPSG:4326", always_xy=True)
    return shapely.transform(geom, lambda xy: np.column_stack(to_wgs84.transform(xy[:, 0], xy[:, 1])))


def _square_around(lon, lat, crs="EPSG:4326"):
    """A 0.02° square around (lon, lat), given in ``crs``."""
    square = Point(lon, lat).buffer(0.01, cap_style="square")
    to_crs = pyproj.Transformer.from_crs("EPSG:4326", crs, always_xy=True)
    return shapely.transform(square, lambda xy: np.column_stack(to_crs.transform(xy[:, 0], xy[:, 1])))


def test_the_same_field_in_wgs84_and_in_utm_gives_the_same_rows_within_a_centimetre():
    field_wgs84 = _lonlat(FIELD_UTM, UTM_23S)
    from_utm = local_frame_for(FIELD_UTM, UTM_23S)
    from_wgs84 = local_frame_for(field_wgs84, "EPSG:4326")
    assert from_utm.local_crs == from_wgs84.local_crs == UTM_23S   # one frame: compare there
    rows_utm = decompose(from_utm.to_local(FIELD_UTM), 148.08, 0.3).rows
    rows_wgs84 = decompose(from_wgs84.to_local(field_wgs84), 148.08, 0.3).rows
    assert len(rows_utm) == len(rows_wgs84) == 9
    for a, b in zip(rows_utm, rows_wgs84):
        assert np.hypot(*np.subtract(a.start, b.start)) < 0.01
        assert np.hypot(*np.subtract(a.end, b.end)) < 0.01


def test_a_projected_metre_crs_is_kept_as_given():
    wkt = pyproj.CRS(UTM_23S).to_wkt()
    assert local_frame_for(FIELD_UTM, UTM_23S).local_crs == UTM_23S
    frame = local_frame_for(FIELD_UTM, wkt)
    assert frame.local_crs == frame.source_crs == wkt
    assert frame.to_local(FIELD_UTM).equals_exact(FIELD_UTM, 1e-9)   # rows match the layer exactly


@pytest.mark.parametrize(("lon", "lat", "crs", "zone"), [
    (-43.94, -19.92, "EPSG:4326", "EPSG:32723"),   # Belo Horizonte: south, 48° W–42° W
    (13.40, 52.52, "EPSG:4326", "EPSG:32633"),     # Berlin: north, 12° E–18° E
    (-73.98, 40.75, "EPSG:2263", "EPSG:32618"),    # New York in US survey feet: north, 78° W–72° W
])
def test_geographic_and_non_metre_crs_get_the_utm_zone_of_the_area(lon, lat, crs, zone):
    assert local_frame_for(_square_around(lon, lat, crs), crs).local_crs == zone


@pytest.mark.parametrize(("lon", "lat", "zone"), [
    (-180.0, 0.0, "EPSG:32601"), (179.99, -0.01, "EPSG:32760"), (0.0, 10.0, "EPSG:32631"),
    (-0.01, -10.0, "EPSG:32730"), (-45.0, -23.5, "EPSG:32723"),
])
def test_utm_zone_edges(lon, lat, zone):
    assert utm_crs_for(lon, lat) == zone


def test_web_mercator_is_replaced_where_it_stretches_distances():
    # Web Mercator scales by 1/cos(lat): 6 % at 20° S, far too much for a footprint width.
    assert local_frame_for(_square_around(-43.94, -19.92, "EPSG:3857"), "EPSG:3857").local_crs == UTM_23S
    # Next to the equator (0.004 % at 0.5° N) it is as good as any metre CRS and is kept.
    assert local_frame_for(_square_around(-43.94, 0.5, "EPSG:3857"), "EPSG:3857").local_crs == "EPSG:3857"


@pytest.mark.parametrize("crs", ["EPSG:999999", "not a coordinate system"])
def test_an_invalid_crs_names_input(crs):
    with pytest.raises(PlanningError) as info:
        local_frame_for(FIELD_UTM, crs)
    assert info.value.parameter == "INPUT"


def test_an_empty_area_names_input():
    with pytest.raises(PlanningError) as info:
        local_frame_for(Polygon(), "EPSG:4326")
    assert info.value.parameter == "INPUT"


def test_coordinates_the_crs_cannot_transform_name_input():
    frame = LocalFrame("EPSG:4326", UTM_23S)
    with pytest.raises(PlanningError) as info:
        frame.to_local(box(-44, 91, -43, 92))   # latitude beyond the pole
    assert info.value.parameter == "INPUT"


def test_wgs84_of_the_utm_origin():
    # By definition of UTM zone 23 south: the central meridian 45° W at the equator is (500 000, 10 000 000).
    lon, lat = LocalFrame("EPSG:4326", UTM_23S).point_to_wgs84((500_000.0, 10_000_000.0))
    assert lon == pytest.approx(-45.0, abs=1e-9)
    assert lat == pytest.approx(0.0, abs=1e-9)


def test_round_trips_between_source_and_local():
    field_wgs84 = _lonlat(FIELD_UTM, UTM_23S)
    frame = local_frame_for(field_wgs84, "EPSG:4326")
    assert frame.to_source(frame.to_local(field_wgs84)).equals_exact(field_wgs84, 1e-10)
    corner = tuple(field_wgs84.exterior.coords[0])
    assert frame.point_to_source(frame.point_to_local(corner)) == pytest.approx(corner, abs=1e-10)
    assert frame.point_to_wgs84(frame.point_to_local(corner)) == pytest.approx(corner, abs=1e-10)
