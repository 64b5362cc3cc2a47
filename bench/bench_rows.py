"""Time decompose() (eqs. 2–4) on large concave areas and write bench/ROWS_REPORT.md.

A script, not a test: ``.venv/bin/python bench/bench_rows.py``. The area is a five-petal
"flower" field about 6 km across (concave, a little jagged), with 1 000, 10 000 and 100 000
vertices; the camera is the paper's (L = 148.08 m at 120 m, s = 30 %, §5). Each figure is the
median of 5 runs. As a side-by-side reference, the same sweep lines are also clipped with
shapely's vectorised ``intersection`` (one GEOS overlay per line), the obvious alternative to the
scanline pass decompose() uses.
"""

import datetime
import os
import platform
import runpy
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import shapely

REPO = Path(__file__).resolve().parents[1]
runpy.run_path(str(REPO / "tests" / "conftest.py"))  # stages the package `uavcoverage` (see there)

from uavcoverage.plugin.core.geometry.decomposition import decompose, uncovered_area

FOOTPRINT_M = 148.08
SIDE_OVERLAP = 0.3
RUNS = 5
SIZES = (1_000, 10_000, 100_000)
REPORT = REPO / "bench" / "ROWS_REPORT.md"


def flower(vertices: int, seed: int = 1) -> shapely.Polygon:
    """A concave field: radius 3 km ± 30 % in five petals, plus 0.2 % jitter so no two edges align."""
    rng = np.random.default_rng(seed)
    angle = np.linspace(0, 2 * np.pi, vertices, endpoint=False)
    radius = 3000 * (1 + 0.3 * np.sin(5 * angle)) * (1 + 0.002 * rng.standard_normal(vertices))
    return shapely.Polygon(np.column_stack([radius * np.cos(angle), radius * np.sin(angle)]))


def median_seconds(work) -> float:
    times = []
    for _ in range(RUNS):
        start = time.perf_counter()
        work()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def shapely_clip(area: shapely.Polygon, decomposition) -> None:
    """The reference: the decomposition's own sweep lines, each clipped to the area by a GEOS overlay."""
    heading = np.radians(decomposition.row_heading_deg)
    u, n = np.array([np.sin(heading), np.cos(heading)]), np.array([-np.cos(heading), np.sin(heading)])
    across = shapely.get_coordinates(area) @ n
    offsets = across.min() + (np.arange(decomposition.line_count) + 0.5) * decomposition.row_spacing
    reach = 10 * np.ptp(across) + 1
    lines = shapely.linestrings([[o * n - reach * u, o * n + reach * u] for o in offsets])
    shapely.intersection(lines, area)


def measure(size: int) -> tuple:
    """(vertices, lines, exact rows, hull rows, median seconds by task) for a flower of ``size`` vertices."""
    area = flower(size)
    exact = decompose(area, FOOTPRINT_M, SIDE_OVERLAP)
    hull = decompose(area, FOOTPRINT_M, SIDE_OVERLAP, mode="hull")
    figures = {
        "exact": median_seconds(lambda: decompose(area, FOOTPRINT_M, SIDE_OVERLAP)),
        "hull": median_seconds(lambda: decompose(area, FOOTPRINT_M, SIDE_OVERLAP, mode="hull")),
        "shapely": median_seconds(lambda: shapely_clip(area, exact)),
        "uncovered": median_seconds(lambda: uncovered_area(area, exact)),
    }
    return size, exact.line_count, len(exact.rows), len(hull.rows), figures


def main() -> int:
    table = []
    for size in SIZES:
        table.append(measure(size))
        print(*table[-1][:4], {task: f"{seconds * 1000:.1f} ms" for task, seconds in table[-1][4].items()})
    write_report(table)
    print(f"wrote {REPORT.relative_to(REPO)}")
    return 0


def write_report(table) -> None:
    machine = (f"Run {datetime.date.today().isoformat()} on {platform.platform()}, {os.cpu_count()} CPUs, "
               f"Python {platform.python_version()}, numpy {np.__version__}, shapely {shapely.__version__} "
               f"(GEOS {shapely.geos_version_string}).")
    setup = (f"Area: concave five-petal field about 6 km across (bench_rows.flower). L = {FOOTPRINT_M} m, "
             f"s = {SIDE_OVERLAP:.0%}. Median of {RUNS} runs, milliseconds.")
    header = ("| vertices | lines N_l | rows exact | rows hull | decompose exact | decompose hull "
              "| clip by shapely.intersection (reference) | uncovered_area |")
    reading = ("decompose covers everything: validation, minimum width, eqs. 2–4 and clipping. The "
               "reference column clips the same lines only (no validation, no width search), one GEOS "
               "overlay per line, so it grows with lines × vertices; the scanline pass in decompose grows "
               "with vertices plus crossings.")
    lines = ["# Coverage rows benchmark (bench/bench_rows.py)", "", machine, "", setup, "", header,
             "|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for size, line_count, exact_rows, hull_rows, f in table:
        lines.append(f"| {size:,} | {line_count} | {exact_rows} | {hull_rows} | {f['exact'] * 1000:.1f} "
                     f"| {f['hull'] * 1000:.1f} | {f['shapely'] * 1000:.1f} | {f['uncovered'] * 1000:.1f} |")
    lines += ["", reading, ""]
    REPORT.write_text("\n".join(lines), encoding="utf-8")


if __name__ == "__main__":
    sys.exit(main())
