"""Coverage a surveyor can check (issue 18, point 4): what the rows' strips leave out, recomputed here.

Every figure is checked against the test's own computation: the strips as shapely rectangles built from the
rows, and the covered share of points sampled on a grid (a point is photographed when some row passes
within L/2 of it across the track, between the row's ends along it).
"""

import math

import numpy as np
import pytest
import shapely
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString, Polygon, box
from uavcoverage.plugin.core.errors import PlanningError
from uavcoverage.plugin.core.geometry.coverage import Coverage, coverage_of, footprint_strips
from uavcoverage.plugin.core.geometry.decomposition import decompose, minimum_width, uncovered_area
from uavcoverage.plugin.core.geometry.rows import Decomposition


def l_shape(leg_width, leg=600.0):
    """An L of two ``leg`` m legs ``leg_width`` m wide, corner at the origin; inner edges x, y = leg_width."""
    w = leg_width
    return Polygon([(0, 0), (leg, 0), (leg, w), (w, w), (w, leg), (0, leg)])


def own_strips(rows, footprint):
    """The test's strips: for each row, the rectangle ±L/2 across it between its ends."""
    rects = []
    for r in rows:
        (ax, ay), (bx, by) = r.start, r.end
        length = math.hypot(bx - ax, by - ay)
        nx, ny = -(by - ay) / length * footprint / 2, (bx - ax) / length * footprint / 2
        corners = [(ax + nx, ay + ny), (bx + nx, by + ny), (bx - nx, by - ny), (ax - nx, ay - ny)]
        rects.append(Polygon(corners))
    return shapely.union_all(rects)


def sampled_coverage_pct(area, rows, footprint, step):
    """Percent of grid points (``step`` m apart) inside ``area`` that lie in some row's strip."""
    x0, y0, x1, y1 = area.bounds
    xs, ys = np.meshgrid(np.arange(x0 + step / 2, x1, step), np.arange(y0 + step / 2, y1, step))
    points = np.column_stack([xs.ravel(), ys.ravel()])
    points = points[shapely.contains_xy(area, points[:, 0], points[:, 1])]
    covered = np.zeros(len(points), dtype=bool)
    for r in rows:
        a, b = np.array(r.start), np.array(r.end)
        u = (b - a) / np.linalg.norm(b - a)
        rel = points - a
        along, across = rel @ u, rel @ np.array([-u[1], u[0]])
        covered |= (np.abs(across) <= footprint / 2) & (along >= 0) & (along <= np.linalg.norm(b - a))
    return 100.0 * covered.mean()


def assert_valid_rows(area, d):
    """Rows as rows.py wants them: ids 1..n, inside the area (or on its border), start at the low end."""
    assert [r.row_id for r in d.rows] == list(range(1, len(d.rows) + 1))
    u = np.array([math.sin(math.radians(d.row_heading_deg)), math.cos(math.radians(d.row_heading_deg))])
    inside = area.buffer(1e-6)
    for r in d.rows:
        assert inside.covers(LineString([r.start, r.end]))
        assert np.dot(r.start, u) < np.dot(r.end, u)
        assert 1 <= r.line_index <= d.line_count


def unrepaired_rows_uncovered(area, d):
    """Uncovered m² of the plain eq.-4 rows (lines clipped to the area), heading 90° only: by shapely here."""
    assert d.row_heading_deg == 90.0
    y_min = area.bounds[1]
    strips = []
    for i in range(d.line_count):
        y = y_min + (i + 0.5) * d.row_spacing
        x0, _, x1, _ = area.bounds
        pieces = area.intersection(LineString([(x0 - 1, y), (x1 + 1, y)]))
        for piece in getattr(pieces, "geoms", [pieces]):
            strips.append(piece.buffer(d.footprint_width / 2, cap_style="flat"))
    return area.difference(shapely.union_all(strips)).area


# --- the L-shape of the issue: the inner edge runs along the rows ----------------------------------------

@pytest.mark.parametrize(("leg_width", "footprint", "overlap", "repair_rows"), [
    # L = 75 m, s = 20 %: 10 lines 60 m apart at y = 30 … 570; line 4's strip reaches 210 + 37.5 = 247.5,
    # 6 m short of the inner edge at 253.5. The side overlap leaves 15 m of slack: line 4 moves up 6 m.
    (253.5, 75.0, 0.2, 10),
    # L = 60 m, s = 0: line 4's strip reaches 240, 6 m short of 246, and no slack: a short row is added.
    (246.0, 60.0, 0.0, 11),
])
@pytest.mark.parametrize("heading", [90.0, None])
def test_l_shape_slice_along_the_inner_edge_is_repaired_to_100_pct(leg_width, footprint, overlap,
                                                                   repair_rows, heading):
    area = l_shape(leg_width)
    d = decompose(area, footprint, overlap, row_heading_deg=heading)
    assert d.row_heading_deg in (0.0, 90.0) and d.line_count == 10 and len(d.rows) == repair_rows
    if d.row_heading_deg == 90.0:
        # Without the repair the rows leave the 6 m slice along the inner edge, beyond the other leg.
        assert unrepaired_rows_uncovered(area, d) == pytest.approx(6.0 * (600.0 - leg_width))
    cover = coverage_of(area, d)
    assert isinstance(cover, Coverage)
    assert cover.coverage_pct == pytest.approx(100.0) and cover.uncovered.is_empty
    assert area.difference(own_strips(d.rows, footprint)).area == pytest.approx(0.0, abs=1e-6)
    assert sampled_coverage_pct(area, d.rows, footprint, 1.5) == 100.0
    assert uncovered_area(area, d) == 0.0
    assert_valid_rows(area, d)


def test_l_shape_repairs_shift_within_the_band_or_add_a_short_row_on_the_slice():
    shifted = decompose(l_shape(253.5), 75.0, 0.2, row_heading_deg=90.0)
    expected_y = [30, 90, 150, 216, 270, 330, 390, 450, 510, 570]
    assert [r.start[1] for r in shifted.rows] == pytest.approx(expected_y)
    added = decompose(l_shape(246.0), 60.0, 0.0, row_heading_deg=90.0)
    extra = [r for r in added.rows if r.start[1] == pytest.approx(216.0)]
    assert len(extra) == 1 and extra[0].line_index == 4
    assert extra[0].start == pytest.approx((246.0, 216.0)) and extra[0].end == pytest.approx((600.0, 216.0))


# --- the direction choice --------------------------------------------------------------------------------

def test_l_shape_direction_takes_whole_rows_over_a_narrower_hull_that_saves_no_row():
    # Legs 240 m wide: the hull is 840/√2 = 594 m across its diagonal edge (135°), 600 m along the legs.
    # With L = 60 m, s = 0 both need 10 lines, but at 135° the notch splits them into 14 rows.
    area = l_shape(240.0)
    width, paper_heading = minimum_width(area)
    assert width == pytest.approx(840 / math.sqrt(2)) and paper_heading == pytest.approx(135.0)
    old = decompose(area, 60.0, 0.0, row_heading_deg=paper_heading)
    assert old.line_count == 10 and len(old.rows) == 14
    old_pct = sampled_coverage_pct(area, old.rows, 60.0, 2.0)
    assert old_pct < 99.0
    assert coverage_of(area, old).coverage_pct == pytest.approx(old_pct, abs=0.3)
    new = decompose(area, 60.0, 0.0)
    assert new.row_heading_deg in (0.0, 90.0) and new.line_count == 10 and len(new.rows) == 10
    assert coverage_of(area, new).coverage_pct == pytest.approx(100.0)
    assert sampled_coverage_pct(area, new.rows, 60.0, 2.0) == 100.0
    assert_valid_rows(area, new)
    # Hull mode keeps the paper's direction.
    assert decompose(area, 60.0, 0.0, mode="hull").row_heading_deg == pytest.approx(135.0)


def test_fewer_lines_still_win_over_fewer_pieces():
    # Legs 150 m wide: across the diagonal (750/√2 = 530 m) 9 lines of 60 m, along the legs 10: 135° stays.
    d = decompose(l_shape(150.0), 60.0, 0.0)
    assert d.row_heading_deg == pytest.approx(135.0) and d.line_count == 9


# --- simple shapes ---------------------------------------------------------------------------------------

def test_a_rectangle_is_covered_100_pct():
    area = box(0, 0, 1600, 900)
    d = decompose(area, 148.08, 0.3)
    cover = coverage_of(area, d)
    assert cover.coverage_pct == 100.0 and cover.uncovered.is_empty
    assert sampled_coverage_pct(area, d.rows, 148.08, 5.0) == 100.0


def test_corners_under_a_slanted_border_are_reported_not_repaired():
    # Right triangle, L = 100, s = 0: each of the 10 rows misses a 50 m × 50 m corner (1250 m²) beyond its
    # end; a strip along a slanted border is no slice along a border that runs with the rows.
    area = Polygon([(0, 0), (1000, 0), (0, 1000)])
    d = decompose(area, 100.0, 0.0, row_heading_deg=90.0)
    assert len(d.rows) == 10
    cover = coverage_of(area, d)
    assert cover.uncovered.area == pytest.approx(10 * 1250.0)
    assert cover.coverage_pct == pytest.approx(100.0 * (1 - 12500.0 / 500000.0))
    assert len(shapely.get_parts(cover.uncovered)) == 10
    assert sampled_coverage_pct(area, d.rows, 100.0, 2.0) == pytest.approx(cover.coverage_pct, abs=0.2)
    # Photos known to reach 50 m beyond the rows' ends cover the corners.
    assert coverage_of(area, d, along_track_margin=50.0).coverage_pct == pytest.approx(100.0)


def test_footprint_strips_are_flat_capped_rectangles_lengthened_by_the_margin():
    strips = footprint_strips(np.array([[0.0, 0.0]]), np.array([[100.0, 0.0]]), 20.0, along_track_margin=5.0)
    assert strips[0].equals(box(-5, -10, 105, 10))
    assert len(footprint_strips(np.empty((0, 2)), np.empty((0, 2)), 20.0)) == 0


def test_no_rows_cover_nothing_and_a_negative_margin_is_refused():
    area = box(0, 0, 100, 100)
    empty = Decomposition((), 10.0, line_count=1, row_spacing=10.0, min_width=100.0, row_heading_deg=90.0,
                          area_mode="exact")
    cover = coverage_of(area, empty)
    assert cover.coverage_pct == 0.0 and cover.uncovered.equals(area)
    with pytest.raises(ValueError, match="along_track_margin"):
        coverage_of(area, decompose(area, 10.0, 0.0), along_track_margin=-1.0)


# --- properties ------------------------------------------------------------------------------------------

@st.composite
def box_unions(draw):
    """Unions of 2–4 axis-aligned boxes: concave areas with borders along the rows (at 90°) everywhere."""
    boxes = []
    for _ in range(draw(st.integers(2, 4))):
        x, y = draw(st.floats(0, 800)), draw(st.floats(0, 800))
        boxes.append(box(x, y, x + draw(st.floats(30, 600)), y + draw(st.floats(30, 600))))
    return shapely.union_all(boxes)


def _vertex_ys(area) -> set[float]:
    return {y for polygon in getattr(area, "geoms", [area])
            for ring in (polygon.exterior, *polygon.interiors) for _, y in ring.coords}


@settings(max_examples=60, deadline=None, derandomize=True)
@given(box_unions(), st.floats(20, 150), st.floats(0, 0.6))
def test_repair_never_leaves_more_uncovered_and_keeps_rows_valid(area, footprint, overlap):
    """Derandomised (the same examples on every run). A union whose boxes all fall between the sweep lines is
    refused in words; a sweep line exactly on a border along the rows is left out: there the rows stop at
    the border's end (eq. 4's half-open crossings) while shapely's clip here keeps the border itself, a
    coincidence of measure zero on which the two may differ by a sliver."""
    try:
        d = decompose(area, footprint, overlap, row_heading_deg=90.0)
    except PlanningError as refusal:
        assert "No sweep line crosses the area" in str(refusal)
        return
    lines = [area.bounds[1] + (i + 0.5) * d.row_spacing for i in range(d.line_count)]
    assume(not any(abs(y - v) < 1e-9 for y in lines for v in _vertex_ys(area)))
    assert_valid_rows(area, d)
    y_min = area.bounds[1]
    for r in d.rows:   # every row in its line's band, so lines keep their order
        assert abs(r.start[1] - (y_min + (r.line_index - 0.5) * d.row_spacing)) <= d.row_spacing / 2 + 1e-6
    cover = coverage_of(area, d)
    assert cover.uncovered.area <= unrepaired_rows_uncovered(area, d) + 1e-6 * area.area
    assert cover.uncovered.area == pytest.approx(area.difference(own_strips(d.rows, footprint)).area,
                                                 abs=1e-6 * area.area)
    assert cover.coverage_pct == pytest.approx(100 * (1 - cover.uncovered.area / area.area))
