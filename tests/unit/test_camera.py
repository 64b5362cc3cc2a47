"""Eq. 1 and the photo figures, against the paper's camera (§5) and hand-computed values."""

import math

import pytest
from uavcoverage.plugin.core.errors import PlanningError
from uavcoverage.plugin.core.geometry.camera import (
    Camera,
    check_overlap,
    footprint_length,
    footprint_width,
    ground_sample_distance_cm,
    trigger_spacing,
)

# §5: Canon Powershot ELPH130, sensor 6.17 mm wide, f = 5.0 mm; its 16 MP images are 4608 × 3456 px
# on a sensor 4.55 mm high.
ELPH130 = Camera(sensor_width_mm=6.17, focal_length_mm=5.0, sensor_height_mm=4.55, image_width_px=4608)


def test_footprint_of_the_papers_field_test():
    # 120 m × 6.17 mm / 5.0 mm = 148.08 m
    assert footprint_width(ELPH130, 120.0) == pytest.approx(148.08, abs=1e-9)


def test_footprint_grows_linearly_with_altitude():
    assert footprint_width(ELPH130, 240.0) == pytest.approx(2 * 148.08)


def test_footprint_length_along_track():
    # 120 m × 4.55 mm / 5.0 mm = 109.2 m
    assert footprint_length(ELPH130, 120.0) == pytest.approx(109.2)


def test_ground_sample_distance():
    # 100 cm/m × 120 m × 6.17 mm / (5.0 mm × 4608 px) = 74040 / 23040 cm
    assert ground_sample_distance_cm(ELPH130, 120.0) == pytest.approx(74040 / 23040)


def test_trigger_spacing_from_front_overlap():
    # 109.2 m footprint, 70 % front overlap: a photo every 109.2 × 0.3 = 32.76 m
    assert trigger_spacing(ELPH130, 120.0, 0.7) == pytest.approx(32.76)
    assert trigger_spacing(ELPH130, 120.0, 0.0) == pytest.approx(109.2)


def test_unknown_sensor_height_or_image_width_gives_none():
    bare = Camera(6.17, 5.0)
    assert footprint_length(bare, 120.0) is None
    assert trigger_spacing(bare, 120.0, 0.6) is None
    assert ground_sample_distance_cm(bare, 120.0) is None


@pytest.mark.parametrize(("kwargs", "parameter"), [
    ({"sensor_width_mm": 0.0, "focal_length_mm": 5.0}, "SENSOR_WIDTH"),
    ({"sensor_width_mm": -6.17, "focal_length_mm": 5.0}, "SENSOR_WIDTH"),
    ({"sensor_width_mm": math.nan, "focal_length_mm": 5.0}, "SENSOR_WIDTH"),
    ({"sensor_width_mm": 6.17, "focal_length_mm": 0.0}, "FOCAL_LENGTH"),
    ({"sensor_width_mm": 6.17, "focal_length_mm": math.inf}, "FOCAL_LENGTH"),
    ({"sensor_width_mm": 6.17, "focal_length_mm": 5.0, "sensor_height_mm": 0.0}, "SENSOR_HEIGHT"),
    ({"sensor_width_mm": 6.17, "focal_length_mm": 5.0, "image_width_px": -1}, "IMAGE_WIDTH"),
])
def test_bad_camera_values_name_the_parameter(kwargs, parameter):
    with pytest.raises(PlanningError) as info:
        Camera(**kwargs)
    assert info.value.parameter == parameter


@pytest.mark.parametrize("altitude", [0.0, -120.0, math.nan, math.inf])
@pytest.mark.parametrize("figure", [footprint_width, footprint_length, ground_sample_distance_cm])
def test_bad_altitude_names_altitude(figure, altitude):
    with pytest.raises(PlanningError) as info:
        figure(ELPH130, altitude)
    assert info.value.parameter == "ALTITUDE"


@pytest.mark.parametrize("fraction", [0.0, 0.3, 0.999])
def test_overlap_in_range_is_returned(fraction):
    assert check_overlap(fraction, "SIDE_OVERLAP") == fraction


@pytest.mark.parametrize(("fraction", "shown"), [(1.0, "100 %"), (-0.05, "-5 %"), (math.nan, "nan %")])
def test_overlap_out_of_range_speaks_percent_and_names_the_parameter(fraction, shown):
    with pytest.raises(PlanningError) as info:
        check_overlap(fraction, "SIDE_OVERLAP")
    assert info.value.parameter == "SIDE_OVERLAP"
    assert "SIDE_OVERLAP must be from 0 to less than 100 %" in str(info.value)
    assert shown in str(info.value)


def test_bad_front_overlap_is_refused_even_without_sensor_height():
    with pytest.raises(PlanningError) as info:
        trigger_spacing(Camera(6.17, 5.0), 120.0, 1.0)
    assert info.value.parameter == "FRONT_OVERLAP"
