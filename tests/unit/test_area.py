"""Input polygons become one valid area; repairs are reported, unusable input is refused in words."""

import pytest
import shapely
from shapely.geometry import LineString, Point, Polygon
from uavcoverage.plugin.core.errors import PlanningError
from uavcoverage.plugin.core.geometry.area import combine_areas, from_wkb


def test_overlapping_features_are_merged_into_one_area():
    a = Polygon([(0, 0), (10, 0), (10, 10), (0, 10)])
    b = Polygon([(5, 0), (15, 0), (15, 10), (5, 10)])
    area, notes = combine_areas([a, b])
    assert area.area == pytest.approx(150.0)
    assert notes == ()


def test_bow_tie_is_repaired_and_said_so():
    bow_tie = Polygon([(0, 0), (10, 10), (10, 0), (0, 10)])
    assert not bow_tie.is_valid
    area, notes = combine_areas([bow_tie])
    assert area.is_valid and area.area == pytest.approx(50.0)
    assert len(notes) == 1 and "repaired" in notes[0] and "Self-intersection" in notes[0]


@pytest.mark.parametrize("geometries", [[], [None], [Polygon()], [Point(0, 0)],
                                        [LineString([(0, 0), (1, 1)])], [Polygon([(0, 0), (1, 1), (2, 2)])]])
def test_nothing_polygonal_is_refused_naming_input(geometries):
    with pytest.raises(PlanningError) as info:
        combine_areas(geometries)
    assert info.value.parameter == "INPUT"


def test_wkb_with_z_comes_back_flat():
    geom = from_wkb(shapely.to_wkb(Polygon([(0, 0, 5), (1, 0, 5), (1, 1, 5)])))
    assert not geom.has_z and geom.area == pytest.approx(0.5)
