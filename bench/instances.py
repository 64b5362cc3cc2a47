"""Generate the benchmark instances of issue 6 into bench/instances/*.json (deterministic, kept in git).

A script, not a test: ``.venv/bin/python bench/instances.py``. Each file holds the rows (metres,
local frame), the base, the fleet (M, O, setup, battery, speed) and, for the worked example of
§3.2, the given travel times. Families:

- the paper's scenarios: §3.2's example (8 rows of 2.5 min, negligible transit, t_s = 10 min;
  M = 3, O = 1 and M = 5, O = 2) and the field test of §5 (900 m × 1600 m, 9 rows 100 m
  apart, 15 m/s, 30 min batteries) with 1 and 2 UAVs and setups of 8 and 2 min;
- rectangles, triangles, random convex and random concave (star-shaped) areas laid out by the
  plugin's own decomposition (eqs. 2–4, exact mode), from 5 to 100 rows, M 1–10, O 1–4,
  setup 0–10 min, batteries from tight to loose.
"""

import json
import runpy
import sys
from pathlib import Path

import numpy as np
import shapely

REPO = Path(__file__).resolve().parents[1]
runpy.run_path(str(REPO / "tests" / "conftest.py"))  # stages the package `uavcoverage`

from uavcoverage.plugin.core.geometry.decomposition import decompose, minimum_width
from uavcoverage.plugin.core.geometry.rows import Row
from uavcoverage.plugin.core.mission.fleet import Fleet
from uavcoverage.plugin.core.routing.graph import EuclideanTransit, node_points, travel_times
from uavcoverage.plugin.core.routing.instance import RoutingInstance
from uavcoverage.plugin.core.routing.paper_model import contiguous_tours

OUT = REPO / "bench" / "instances"
SPEED = 15.0
MINUTE = 60.0
OVERLAP = 0.3

# name, shape, target sweep lines, M, O, setup min, battery class, quick subset
GENERATED = [
    ("rect-05", "rectangle", 5, 2, 1, 4, "loose", False),
    ("rect-10", "rectangle", 10, 3, 1, 6, "medium", True),
    ("rect-20", "rectangle", 20, 4, 2, 5, "medium", False),
    ("rect-40", "rectangle", 40, 6, 2, 3, "tight", True),
    ("rect-100", "rectangle", 100, 10, 4, 2, "medium", True),
    ("tri-08", "triangle", 8, 2, 2, 0, "loose", False),
    ("tri-15", "triangle", 15, 4, 1, 3, "tight", True),
    ("tri-30", "triangle", 30, 5, 3, 8, "loose", False),
    ("tri-60", "triangle", 60, 8, 4, 10, "medium", False),
    ("convex-06", "convex", 6, 3, 3, 1, "tight", False),
    ("convex-12", "convex", 12, 4, 2, 2, "loose", False),
    ("convex-20", "convex", 20, 4, 4, 10, "medium", True),
    ("convex-50", "convex", 50, 7, 2, 5, "tight", True),
    ("convex-80", "convex", 80, 9, 3, 4, "loose", False),
    ("concave-10", "concave", 10, 3, 2, 2, "medium", False),
    ("concave-20", "concave", 20, 4, 1, 7, "loose", True),
    ("concave-45", "concave", 45, 6, 4, 0, "medium", False),
    ("concave-100", "concave", 100, 10, 2, 6, "tight", False),
    ("rect-16-m1", "rectangle", 16, 1, 1, 5, "loose", False),
    ("tri-25-o4", "triangle", 25, 4, 4, 1, "medium", False),
]


def area(shape: str, rng: np.random.Generator) -> shapely.Polygon:
    """A field of the given family, about 0.5–2 km across, in metres."""
    if shape == "rectangle":
        return shapely.box(0.0, 0.0, rng.uniform(800, 1600), rng.uniform(600, 1400))
    if shape == "triangle":
        w, h = rng.uniform(900, 1600), rng.uniform(700, 1400)
        return shapely.Polygon([(0, 0), (w, 0), (rng.uniform(0.2, 0.8) * w, h)])
    angles = np.sort(rng.uniform(0, 2 * np.pi, 14))
    if shape == "convex":
        points = np.column_stack([np.cos(angles), np.sin(angles)]) * rng.uniform(500, 900, (14, 1))
        return shapely.convex_hull(shapely.MultiPoint(points))
    radius = rng.uniform(350, 900, 14)
    points = np.column_stack([radius * np.cos(angles), radius * np.sin(angles)])
    return shapely.Polygon(points).buffer(0)


def rows_for(polygon, lines: int) -> list[list[float]]:
    """Rows of ``polygon`` with ``lines`` sweep lines (footprint chosen to give that N_l, eq. 2)."""
    width = minimum_width(polygon)[0]
    footprint = width / ((lines - 0.5) * (1 - OVERLAP))
    decomposition = decompose(polygon, footprint, OVERLAP)
    return [[row.row_id, *row.start, *row.end, row.line_index] for row in decomposition.rows]


def battery_s(rows: list[list[float]], base: tuple[float, float], uavs: int, operators: int, setup_s: float,
              kind: str) -> float:
    """Loose: 60 min. Medium and tight: start a little (×1.8, ×1.3) above an even share of the
    row flying (never below what the farthest single row needs, base → row → base, plus 10 %)
    and raise it by 5 % steps until back-and-forth blocks of rows fit (paper_model.contiguous_tours):
    tight then means "barely enough for the simple plan", and every instance is feasible."""
    if kind == "loose":
        return 60 * MINUTE
    lengths = [np.hypot(r[3] - r[1], r[4] - r[2]) for r in rows]
    sortie = max(np.hypot(r[1] - base[0], r[2] - base[1]) + length + np.hypot(r[3] - base[0], r[4] - base[1])
                 for r, length in zip(rows, lengths))
    factor = 1.8 if kind == "medium" else 1.3
    battery = float(max(factor * sum(lengths) / uavs, 1.1 * sortie) / SPEED)
    fleet = Fleet.uniform(uavs, SPEED, battery, operators, setup_s)
    row_objects = [Row(int(r[0]), (r[1], r[2]), (r[3], r[4]), int(r[5])) for r in rows]
    times = travel_times(node_points(base, row_objects), fleet, EuclideanTransit())
    delays = np.array([fleet.setup_delay(k) for k in range(1, uavs + 1)])
    while contiguous_tours(RoutingInstance(times, delays, np.full(uavs, battery))) is None:
        battery *= 1.05
    return battery


def base_beside(polygon, rng: np.random.Generator) -> tuple[float, float]:
    """A launch point 100–400 m outside the area, on a random side."""
    minx, miny, maxx, maxy = polygon.bounds
    side = rng.integers(4)
    gap = rng.uniform(100, 400)
    if side == 0:
        return float(minx - gap), float(rng.uniform(miny, maxy))
    if side == 1:
        return float(maxx + gap), float(rng.uniform(miny, maxy))
    if side == 2:
        return float(rng.uniform(minx, maxx)), float(miny - gap)
    return float(rng.uniform(minx, maxx)), float(maxy + gap)


def paper_instances() -> list[dict]:
    example_rows = [[r, 0.0, 10.0 * r, 100.0, 10.0 * r, r] for r in range(1, 9)]
    given = {"row_seconds": [2.5 * MINUTE] * 8, "other_legs_seconds": 0.0}
    out = [
        {"name": "paper-3.2-m3-o1", "family": "paper §3.2 example", "rows": example_rows,
         "base": [-50.0, 0.0], "uavs": 3, "operators": 1, "setup_s": 10 * MINUTE, "battery_s": 60 * MINUTE,
         "speed_ms": 1.0, "given_times": given, "quick": True},
        {"name": "paper-3.2-m5-o2", "family": "paper §3.2 example", "rows": example_rows,
         "base": [-50.0, 0.0], "uavs": 5, "operators": 2, "setup_s": 10 * MINUTE, "battery_s": 60 * MINUTE,
         "speed_ms": 1.0, "given_times": given, "quick": False},
    ]
    field_rows = [[i + 1, 0.0, 50.0 + 100.0 * i, 1600.0, 50.0 + 100.0 * i, i + 1] for i in range(9)]
    for uavs in (1, 2):
        for setup in (8, 2):
            out.append({"name": f"field-{uavs}uav-{setup}min", "family": "paper §5 field test",
                        "rows": field_rows, "base": [-200.0, 450.0], "uavs": uavs, "operators": 1,
                        "setup_s": setup * MINUTE, "battery_s": 30 * MINUTE, "speed_ms": SPEED,
                        "quick": uavs == 2})
    return out


def generated_instances() -> list[dict]:
    out = []
    for index, (name, shape, lines, uavs, operators, setup, kind, quick) in enumerate(GENERATED):
        rng = np.random.default_rng(1000 + index)
        polygon = area(shape, rng)
        rows = rows_for(polygon, lines)
        base = base_beside(polygon, rng)
        out.append({"name": name, "family": shape, "rows": rows, "base": list(base), "uavs": uavs,
                    "operators": operators, "setup_s": setup * MINUTE,
                    "battery_s": battery_s(rows, base, uavs, operators, setup * MINUTE, kind),
                    "battery_kind": kind, "speed_ms": SPEED, "quick": quick})
    return out


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    for stale in OUT.glob("*.json"):
        stale.unlink()
    for instance in paper_instances() + generated_instances():
        (OUT / f"{instance['name']}.json").write_text(json.dumps(instance, indent=1) + "\n", encoding="utf-8")
        print(f"{instance['name']}: {len(instance['rows'])} rows, M = {instance['uavs']}", file=sys.stderr)


if __name__ == "__main__":
    main()
