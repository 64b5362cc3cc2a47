"""UAV colours: distinct, cycling, bright enough for satellite imagery, and KML's aabbggrr order."""

import colorsys
from itertools import combinations

import pytest
from uavcoverage.plugin.core.errors import PlanningError
from uavcoverage.plugin.core.export.palette import PALETTE, is_hex_color, kml_color, uav_color


def _rgb(hex_color: str) -> tuple[float, float, float]:
    return tuple(int(hex_color[i:i + 2], 16) / 255 for i in (1, 3, 5))


def _lab(hex_color: str) -> tuple[float, float, float]:
    """CIE L*a*b* (D65) of an sRGB colour, computed from the published formulas."""
    linear = [c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4 for c in _rgb(hex_color)]
    r, g, b = linear
    xyz = (0.4124 * r + 0.3576 * g + 0.1805 * b,
           0.2126 * r + 0.7152 * g + 0.0722 * b,
           0.0193 * r + 0.1192 * g + 0.9505 * b)
    white = (0.95047, 1.0, 1.08883)
    f = [t ** (1 / 3) if t > (6 / 29) ** 3 else t / (3 * (6 / 29) ** 2) + 4 / 29
         for t in (v / w for v, w in zip(xyz, white))]
    return 116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])


def test_first_ten_uavs_get_ten_distinct_colours():
    colours = [uav_color(k) for k in range(1, 11)]
    assert len({c.lower() for c in colours}) == 10
    assert all(is_hex_color(c) for c in colours)


def test_colours_are_far_apart_perceptually():
    for a, b in combinations([uav_color(k) for k in range(1, 11)], 2):
        delta_e = sum((x - y) ** 2 for x, y in zip(_lab(a), _lab(b))) ** 0.5
        assert delta_e >= 20, (a, b, delta_e)


def test_colours_are_bright_and_saturated():
    """Dark greens and browns disappear over vegetation and soil: every colour is light and vivid."""
    for colour in PALETTE:
        _, saturation, value = colorsys.rgb_to_hsv(*_rgb(colour))
        assert value >= 0.85 and saturation >= 0.45, colour


def test_palette_cycles():
    size = len(PALETTE)
    assert size >= 10
    for k in range(1, size + 1):
        assert uav_color(k + size) == uav_color(k)
        assert uav_color(k + 3 * size) == uav_color(k)


def test_uav_numbers_start_at_one():
    with pytest.raises(ValueError):
        uav_color(0)


def test_kml_color_is_alpha_blue_green_red():
    assert kml_color("#e41a1c") == "ff1c1ae4"
    assert kml_color("#E41A1C") == "ff1c1ae4"
    assert kml_color("#102030", alpha=0x80) == "80302010"
    assert kml_color("#00ff00", alpha=0) == "0000ff00"


@pytest.mark.parametrize("bad", ["e41a1c", "#e41a1", "#e41a1cf", "#gg1a1c", "red", ""])
def test_kml_color_rejects_malformed_colours(bad):
    with pytest.raises(PlanningError, match="#rrggbb"):
        kml_color(bad)


@pytest.mark.parametrize("alpha", [-1, 256])
def test_kml_color_rejects_alpha_out_of_range(alpha):
    with pytest.raises(PlanningError):
        kml_color("#e41a1c", alpha)
