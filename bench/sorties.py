"""Benchmark of issue 17, point 6: several sorties per UAV against the two plans a crew makes without us.

A script, not a test: ``.venv/bin/python bench/sorties.py [--time-limit S] [--only NAME…]``
(``make bench-sorties``; launched like bench/flight_model.py, it stages the package through bench/run.py).
Writes bench/REPORT-sorties.md (not with --only: then the report is printed).

Every instance is a rectangle of parallel rows flown by a uniform fleet of multirotors under one realistic
flight model (:data:`MODEL`: lead-in 20 m, climb 2.5 m/s, descent 1.5 m/s, 2.5 m/s² stops, 60 m), a 20 %
battery reserve, no chargers. Three plans of each, timed by the same crew rules
(:func:`plugin.core.sorties.schedule.timeline`: a setup before a UAV's first sortie, a swap before each
later one, each task of the list to an operator as soon as its UAV has landed):

- **ours**: :func:`plan_mission` with ``SolveOptions(time_limit_s=60)``, in this process; the wall time to
  its result, its status, its proven lower bound and gap.
- **(a) one UAV, resume mission** (QGroundControl / Mission Planner): the fleet's first UAV flies every row
  in sweep order, boustrophedon (each row entered at the end nearest the previous row's exit, the first at
  the end nearest the base; the directions are the whole survey's, kept across battery swaps as a resumed
  mission keeps them), each sortie the longest run of the next rows whose flight (``path_time`` on the
  flight-model leg times, base → rows → base) fits the usable battery. It may use the whole fleet's
  batteries (Σ B_k); if it needs more, it is given them and labelled.
- **(b) equal strips**: the rows cut into M contiguous strips of equal row counts (as equal as possible,
  the first strips one row longer), UAV k flies strip k as (a) flies the whole area, its own boustrophedon
  from the base. The operators serve the UAVs in turn: the task list is ordered by when each task becomes
  ready — the setups first, in UAV order, then every swap as its UAV lands — built by simulating the crew
  (at each step the pending task ready first, ties by UAV). A strip that needs more sorties than its UAV's
  batteries gets the batteries it needs, labelled.

Every plan is checked: ours by :func:`validate_plan` (plan_mission runs it too) with the flight-model leg
times and the flown lines; each baseline is built into a MissionPlan by the planner's own plan builder from
its tours and task list, validated the same way, and its mission time recomputed from its own timeline.
"""
from __future__ import annotations

import argparse
import datetime
import importlib.util
import math
import os
import platform
import statistics
import subprocess  # nosec B404: git, to name the code measured
import sys
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("bench_run", REPO / "bench" / "run.py")
bench_run = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bench_run)  # stages the package `uavcoverage` (tests/conftest.py)

from uavcoverage.plugin.core.errors import InfeasibleMission
from uavcoverage.plugin.core.flight.legs import flight_times
from uavcoverage.plugin.core.flight.vehicle import FlightModel
from uavcoverage.plugin.core.geometry.rows import Row
from uavcoverage.plugin.core.mission.fleet import Fleet
from uavcoverage.plugin.core.mission.plan import BASE
from uavcoverage.plugin.core.mission.validate import validate_plan
from uavcoverage.plugin.core.plan_builder import build_sortie_plan
from uavcoverage.plugin.core.planner import SolveOptions, plan_mission
from uavcoverage.plugin.core.routing.backends import silence_highs_banner
from uavcoverage.plugin.core.routing.bounds import flight_lower_bounds
from uavcoverage.plugin.core.routing.graph import end_node, path_time, row_trips, start_node
from uavcoverage.plugin.core.routing.instance import RoutingInstance
from uavcoverage.plugin.core.sorties.schedule import Crew, timeline

MODEL = FlightModel(vehicle_type="multirotor", lead_in_m=20.0, climb_rate_ms=2.5, descent_rate_ms=1.5,
                    acceleration_ms2=2.5, altitude_m=60.0)
RESERVE = 0.2
TOLERANCE = 1e-6
GAP_TARGET = 0.05
MINUTE = 60.0
SHORT_S = 10.0
"""A second, shorter plan of each instance: how much the last 50 s of the 60 s bring."""


@dataclass(frozen=True)
class Instance:
    name: str
    rows: int
    length_m: float
    spacing_m: float
    base: tuple[float, float]
    uavs: int
    operators: int
    batteries: int
    speed_ms: float = 10.0
    battery_min: float = 25.0
    setup_min: float = 4.0
    swap_min: float = 3.0
    where: str = ""

    def row_list(self) -> tuple[Row, ...]:
        """Rows along x from 0 to ``length_m``, ``spacing_m`` apart, the first half a spacing above y = 0."""
        ys = [self.spacing_m * (i + 0.5) for i in range(self.rows)]
        return tuple(Row(i + 1, (0.0, y), (self.length_m, y), i + 1) for i, y in enumerate(ys))

    def fleet(self) -> Fleet:
        return Fleet.uniform(self.uavs, self.speed_ms, self.battery_min * MINUTE, self.operators,
                             self.setup_min * MINUTE, flight=MODEL, reserve_fraction=RESERVE,
                             batteries=self.batteries, swap_time_s=self.swap_min * MINUTE)

    @property
    def area_ha(self) -> float:
        return self.length_m * self.rows * self.spacing_m / 1e4


# The 600 ha job: 3 km × 2 km, 13.2 mm sensor behind an 8.8 mm lens at 60 m with 70 % side overlap:
# rows 13.2 / 8.8 · 60 · (1 − 0.7) = 27 m apart, 74 of them 3 km long (y = 13.5 + 27 i).
JOB_SPACING_M = 13.2 / 8.8 * 60.0 * (1 - 0.7)
INSTANCES = (
    Instance("job-600ha", 74, 3000.0, JOB_SPACING_M, (1500.0, 1010.0), 10, 3, 4,
             where="centre, 2.5 m off row 38's line"),
    Instance("r100-m2-o1-b6", 100, 600.0, 25.0, (300.0, 1240.0), 2, 1, 6, battery_min=30.0,
             where="centre"),
    Instance("r120-m3-o2-b5", 120, 1000.0, 20.0, (-30.0, 1195.0), 3, 2, 5, battery_min=30.0,
             where="west edge, 30 m out, mid-height"),
    Instance("r150-m4-o2-b4", 150, 700.0, 20.0, (350.0, -25.0), 4, 2, 4, speed_ms=12.0,
             where="south edge, 25 m out, mid-length"),
    Instance("r180-m6-o3-b3", 180, 900.0, 15.0, (450.0, 1345.0), 6, 3, 3, speed_ms=12.0,
             where="centre"),
    Instance("r200-m8-o4-b2", 200, 500.0, 20.0, (-20.0, -20.0), 8, 4, 2, speed_ms=12.0, battery_min=30.0,
             where="south-west corner, 20 m out"),
    Instance("r250-m10-o2-b2", 250, 700.0, 15.0, (350.0, 1880.0), 10, 2, 2, speed_ms=12.0,
             battery_min=30.0, where="centre"),
    Instance("r300-m10-o4-b1", 300, 300.0, 12.0, (150.0, 1795.0), 10, 4, 1, speed_ms=8.0,
             battery_min=45.0, setup_min=3.0, where="centre"),
)


# ---------------------------------------------------------------------------------------------- baselines

def boustrophedon(rows: tuple[Row, ...], positions: list[int], base) -> list[tuple[int, int]]:
    """(entry node, exit node) of each row of ``positions`` (1-based) in turn, each entered at the end
    nearest the previous row's exit (the first: nearest the base)."""
    here, out = base, []
    for p in positions:
        row = rows[p - 1]
        if math.dist(here, row.start) <= math.dist(here, row.end):
            out.append((start_node(p), end_node(p)))
            here = row.end
        else:
            out.append((end_node(p), start_node(p)))
            here = row.start
    return out


def tour_of(passes: list[tuple[int, int]]) -> tuple[int, ...]:
    return (0, *(node for pair in passes for node in pair), 0)


def cut_sorties(times_k: np.ndarray, passes: list[tuple[int, int]], cap: float) -> list[tuple[int, ...]]:
    """The survey ``passes`` flown in order, each sortie the longest run of the next passes within ``cap``."""
    tours, first = [], 0
    while first < len(passes):
        last = first + 1
        if path_time(times_k, tour_of(passes[first:last])) > cap * (1 + TOLERANCE):
            raise InfeasibleMission(f"a row alone does not fit a battery ({passes[first]})")
        while last < len(passes) and \
                path_time(times_k, tour_of(passes[first:last + 1])) <= cap * (1 + TOLERANCE):
            last += 1
        tours.append(tour_of(passes[first:last]))
        first = last
    return tours


def strips(count: int, parts: int) -> list[list[int]]:
    """1-based positions 1 … count cut into ``parts`` contiguous strips of as equal row counts."""
    return [[int(p) + 1 for p in chunk] for chunk in np.array_split(np.arange(count), parts)]


def in_turn(fleet: Fleet, flights: dict[int, list[float]]) -> list[tuple[int, int]]:
    """The task list of operators serving the UAVs in turn: each next task the one ready first (setups at
    0 in UAV order, then each swap when its UAV lands), simulated with the crew's own serial schedule."""
    crew = Crew(fleet, record=False)
    done = dict.fromkeys(flights, 0)
    order = []
    while any(done[slot] < len(flights[slot]) for slot in flights):
        ready = [(crew.ready(slot, done[slot] + 1), slot) for slot in sorted(flights)
                 if done[slot] < len(flights[slot])]
        _, slot = min(ready)
        done[slot] += 1
        crew.serve(slot, done[slot], flights[slot][done[slot] - 1], recharge=False)
        order.append((slot, done[slot]))
    return order


def baseline(rows, base, fleet: Fleet, times: np.ndarray, surveys: dict[int, list[int]],
             allowed: dict[int, int]) -> dict:
    """The plan of ``surveys`` (slot → row positions flown in order, boustrophedon, longest-run sorties)
    served in turn; ``allowed`` the batteries each slot has. Built, validated, its time recomputed."""
    cap = fleet.uavs[0].usable_flight_s
    tours = {slot: cut_sorties(times[slot], boustrophedon(rows, survey, base), cap)
             for slot, survey in surveys.items()}
    needed = {slot: len(t) for slot, t in tours.items()}
    uavs = tuple(replace(fleet.uavs[slot], batteries=max(allowed[slot], needed[slot])) for slot in surveys)
    own = replace(fleet, uavs=uavs)                                       # slots 0 … len(surveys) − 1
    flights = {slot: [path_time(times[slot], tour) for tour in t] for slot, t in tours.items()}
    order = in_turn(own, flights)
    line = timeline(own, flights, order)
    keyed = {(slot, s + 1): tour for slot, t in tours.items() for s, tour in enumerate(t)}
    plan, slot_of = build_sortie_plan(rows, base, own, times[:len(surveys)], keyed, order, "baseline", None)
    report = validate_plan(plan, rows, own, leg_timer(rows, times, slot_of), check_flown=True)
    landed = max(takeoff + flights[slot][s - 1] for (slot, s), takeoff in line.takeoffs.items())
    problems = list(report.problems)
    for what, value in (("built plan", plan.mission_time_s), ("validator", report.mission_time_s),
                        ("take-off + flight", landed)):
        if abs(value - line.mission_s) > TOLERANCE * max(1.0, line.mission_s):
            problems.append(f"{what} {value:.3f} s ≠ timeline {line.mission_s:.3f} s")
    extra = {slot: needed[slot] - allowed[slot] for slot in surveys if needed[slot] > allowed[slot]}
    return {"mission": line.mission_s, "sorties": sum(needed.values()), "needed": needed, "extra": extra,
            "longest_flight": max(max(f) for f in flights.values()), "problems": problems,
            "order": order}


def leg_timer(rows, times: np.ndarray, slot_of: dict[int, int]):
    position = {row.row_id: p for p, row in enumerate(rows, start=1)}

    def node(waypoint) -> int:
        if waypoint.kind == BASE:
            return 0
        p = position[waypoint.row_id]
        return start_node(p) if waypoint.xy == rows[p - 1].start else end_node(p)

    def leg_time(route, a, b) -> float:
        return float(times[slot_of[route.launch_order], node(a), node(b)])

    return leg_time


# ------------------------------------------------------------------------------------------------ ours

def ours(rows, base, fleet: Fleet, times: np.ndarray, limit: float) -> dict:
    started = time.monotonic()
    try:
        plan = plan_mission(rows, base, fleet, SolveOptions(time_limit_s=limit))
    except InfeasibleMission as error:
        return {"status": "infeasible", "message": str(error), "elapsed": time.monotonic() - started}
    elapsed = time.monotonic() - started
    # A uniform fleet: every slot flies the same legs, so any UAV number's times are times[0].
    assert np.allclose(times, times[0])  # nosec B101
    report = validate_plan(plan, rows, fleet, leg_timer(rows, times, dict.fromkeys(
        {route.launch_order for route in plan.routes}, 0)), check_flown=True)
    return {"status": plan.status, "mission": plan.mission_time_s, "bound": plan.lower_bound_s,
            "gap": plan.gap, "elapsed": elapsed, "uavs": plan.uavs_used, "sorties": plan.sorties,
            "per_uav": max(r.sortie for r in plan.routes), "problems": list(report.problems),
            "longest_flight": max(r.flight_time_s for r in plan.routes),
            "flown": sum(r.flight_time_s for r in plan.routes)}


def run_instance(instance: Instance, limit: float) -> dict:
    rows, base, fleet = instance.row_list(), instance.base, instance.fleet()
    times = flight_times(base, rows, fleet)
    total = sum(uav.batteries for uav in fleet.uavs)
    record = {"instance": instance,
              "a": baseline(rows, base, fleet, times, {0: list(range(1, len(rows) + 1))}, {0: total}),
              "b": baseline(rows, base, fleet, times, dict(enumerate(strips(len(rows), fleet.size))),
                            {k: uav.batteries for k, uav in enumerate(fleet.uavs)}),
              "ours": ours(rows, base, fleet, times, limit),
              "short": ours(rows, base, fleet, times, SHORT_S) if limit > SHORT_S else None}
    o, a, b = record["ours"], record["a"], record["b"]
    instance_ = RoutingInstance(times, np.array([fleet.setup_delay(k) for k in range(1, fleet.size + 1)]),
                                np.array([uav.usable_flight_s for uav in fleet.uavs]))
    if "sorties" in o:
        record["work"] = float(flight_lower_bounds(instance_)[o["sorties"]])
    record["far_trip"] = float(row_trips(times[0]).max()) / fleet.uavs[0].usable_flight_s
    print(f"{instance.name:>16}: ours {fmt(o.get('mission'), 1)} s {o['status']} gap {pct(o.get('gap'))} "
          f"in {o['elapsed']:.1f} s | (a) {a['mission']:.1f} s, {a['sorties']} sorties | (b) "
          f"{b['mission']:.1f} s, {b['sorties']} sorties | problems "
          f"{len(o.get('problems', [])) + len(a['problems']) + len(b['problems'])}",
          file=sys.stderr, flush=True)
    return record


# ---------------------------------------------------------------------------------------------- report

fmt, pct = bench_run.fmt, bench_run.pct


def mins(seconds) -> str:
    return "–" if seconds is None else f"{seconds / MINUTE:.1f}"


def worse(record: dict, key: str) -> bool:
    mission = record["ours"].get("mission")
    return mission is None or mission > record[key]["mission"] * (1 + TOLERANCE)


def instance_table(records: list[dict]) -> list[str]:
    out = ["| instance | rows | area | UAVs M | operators O | batteries B | speed | battery (usable) "
           "| setup / swap | base |",
           "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for r in records:
        i = r["instance"]
        out.append(f"| {i.name} | {i.rows} | {i.length_m / 1000:g} km × "
                   f"{i.rows * i.spacing_m / 1000:.3g} km = {i.area_ha:.0f} ha | {i.uavs} | "
                   f"{i.operators} | {i.batteries} | {i.speed_ms:g} m/s | "
                   f"{i.battery_min:g} min ({i.battery_min * (1 - RESERVE):g}) | {i.setup_min:g} / "
                   f"{i.swap_min:g} min | {i.where} ({i.base[0]:g}, {i.base[1]:g}) |")
    return out


def results_table(records: list[dict]) -> list[str]:
    out = ["| instance | ours (min) | status | time to result | lower bound (min) | gap "
           "| sorties (UAVs, most per UAV) | (a) (min) | (a) sorties | (b) (min) | (b) sorties | "
           "ours / (a) | ours / (b) | worse? "
           "| valid |",
           "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|"]
    for r in records:
        o, a, b, i = r["ours"], r["a"], r["b"], r["instance"]
        clean = not (o.get("problems") or a["problems"] or b["problems"])
        valid = "yes" if clean and "mission" in o else "NO"
        flags = [name for name, key in (("(a)", "a"), ("(b)", "b")) if worse(r, key)]
        a_label = f" ‡{sum(a['extra'].values())}" if a["extra"] else ""
        b_label = f" ‡{sum(b['extra'].values())}" if b["extra"] else ""
        out.append(f"| {i.name} | {mins(o.get('mission'))} | {o['status']} | {o['elapsed']:.1f} s | "
                   f"{mins(o.get('bound'))} | {pct(o.get('gap'))} | "
                   f"{o.get('sorties', '–')} ({o.get('uavs', '–')}, {o.get('per_uav', '–')}) | "
                   f"{mins(a['mission'])} | {a['sorties']}{a_label} | {mins(b['mission'])} | "
                   f"{b['sorties']} (≤ {max(b['needed'].values())} per UAV){b_label} | "
                   f"{ratio(o.get('mission'), a['mission'])} | {ratio(o.get('mission'), b['mission'])} | "
                   f"{'WORSE than ' + ' and '.join(flags) if flags else 'no'} | {valid} |")
    return out


def gap_table(records: list[dict], limit: float) -> list[str]:
    out = [f"| instance | ours at {SHORT_S:g} s (min) | ours {limit:g} s / {SHORT_S:g} s | Σ flight "
           "of ours (min) | W(S) (min) "
           "| Σ flight / W(S) | farthest row's trip / L |",
           "|---|---:|---:|---:|---:|---:|---:|"]
    for r in records:
        o, short = r["ours"], r.get("short") or {}
        out.append(f"| {r['instance'].name} | {mins(short.get('mission'))} | "
                   f"{ratio(o.get('mission'), short.get('mission'))} | {mins(o.get('flown'))} | "
                   f"{mins(r.get('work'))} | {ratio(o.get('flown'), r.get('work'))} | "
                   f"{r['far_trip']:.2f} |")
    return out


def ratio(a, b) -> str:
    return "–" if a is None or not b else f"{a / b:.3f}"


def summary(records: list[dict], limit: float) -> list[str]:
    solved = [r for r in records if "mission" in r["ours"]]
    vs_a = [r["ours"]["mission"] / r["a"]["mission"] for r in solved]
    vs_b = [r["ours"]["mission"] / r["b"]["mission"] for r in solved]
    gaps = [r["ours"]["gap"] if r["ours"]["gap"] is not None else math.inf for r in solved]
    worst_b = max(solved, key=lambda r: r["ours"]["mission"] / r["b"]["mission"])
    best_b = min(solved, key=lambda r: r["ours"]["mission"] / r["b"]["mission"])
    worst_a = max(solved, key=lambda r: r["ours"]["mission"] / r["a"]["mission"])
    worse_any = [r["instance"].name for r in records if worse(r, "a") or worse(r, "b")]
    within = sum(1 for g in gaps if g <= GAP_TARGET + 1e-12)
    median_gap = statistics.median(gaps) if gaps else math.inf
    invalid = [r["instance"].name for r in records
               if r["ours"].get("problems") or r["a"]["problems"] or r["b"]["problems"]]
    unsolved = [r["instance"].name for r in records if "mission" not in r["ours"]]
    out = [f"- Instances: {len(records)}; planned by ours: {len(solved)}"
           + (f" (no plan: {', '.join(unsolved)})" if unsolved else "") + "; every plan reported (ours, (a), "
           "(b)) passed `validate_plan`, and each baseline's mission time matches its own timeline"
           + ("." if not invalid else f" — EXCEPT {', '.join(invalid)} (see below)."),
           f"- **ours / (b)**: median **{statistics.median(vs_b):.3f}**, worst **{max(vs_b):.3f}** "
           f"({worst_b['instance'].name}), best {min(vs_b):.3f} ({best_b['instance'].name}); mean saving "
           f"{100 * (1 - statistics.mean(vs_b)):.1f} % of (b)'s mission time.",
           f"- **ours / (a)**: median **{statistics.median(vs_a):.3f}**, worst **{max(vs_a):.3f}** "
           f"({worst_a['instance'].name}), best {min(vs_a):.3f}.",
           f"- **Gap** against the proven lower bound: median **{pct(median_gap)}**, "
           f"{within} of {len(solved)} instances within {100 * GAP_TARGET:g} %; by instance "
           + ", ".join(f"{r['instance'].name} {pct(r['ours']['gap'])}" for r in solved) + ".",
           f"- Time to result: {min(r['ours']['elapsed'] for r in solved):.1f}–"
           f"{max(r['ours']['elapsed'] for r in solved):.1f} s for a {limit:g} s limit; status "
           + ", ".join(f"{s} × {sum(1 for r in solved if r['ours']['status'] == s)}"
                       for s in sorted({r['ours']['status'] for r in solved})) + ".",
           "",
           "Targets (issue 17, point 6, at a 60 s limit):" if limit == 60 else
           f"Targets (issue 17, point 6, stated at 60 s; this run used {limit:g} s):",
           "",
           f"- Never worse than either baseline: **{'met' if not worse_any and not unsolved else 'NOT met'}**"
           + (f" (worse on {', '.join(worse_any)})." if worse_any else
              f" (ours ≤ (a) and ≤ (b) on all {len(records)})."),
           f"- Median mission time against (b), with the worst case: reported above (median "
           f"{statistics.median(vs_b):.3f}, worst {max(vs_b):.3f}).",
           "- Proven gap ≤ 5 % on the median instance: "
           f"**{'met' if median_gap <= GAP_TARGET + 1e-12 else 'NOT met'}** (median gap {pct(median_gap)}).",
           ]
    return out


def notes(records: list[dict]) -> list[str]:
    out = []
    for r in records:
        for key, label in (("a", "(a)"), ("b", "(b)")):
            base = r[key]
            if base["extra"]:
                have = r["instance"].batteries * (r["instance"].uavs if key == "a" else 1)
                out.append(f"- ‡ {r['instance'].name} {label}: needs {max(base['needed'].values())} sorties "
                           f"on a UAV against {have} batteries allowed; given "
                           f"{sum(base['extra'].values())} more in all (a crew would bring them), "
                           "so this baseline is flown with more batteries than ours may use.")
        for key, label in (("ours", "ours"), ("short", "ours at 10 s"), ("a", "(a)"), ("b", "(b)")):
            for problem in (r.get(key) or {}).get("problems", []):
                out.append(f"- INVALID {r['instance'].name} {label}: {problem}")
        if "message" in r["ours"]:
            out.append(f"- {r['instance'].name}: plan_mission raised InfeasibleMission: "
                       f"{r['ours']['message']}")
    return out


def provenance() -> str:
    """The commit measured, and whether plugin/ differs from it (other work in the same tree)."""
    def git(*args: str) -> str:
        done = subprocess.run(["git", "-C", str(REPO), *args], capture_output=True, text=True,  # nosec
                              check=False)
        return done.stdout.strip() if done.returncode == 0 else ""

    commit = git("rev-parse", "--short", "HEAD")
    if not commit:
        return "not a git checkout"
    dirty = [line[3:] for line in git("status", "--porcelain", "--", "plugin").splitlines()]
    return f"commit {commit}, " + (f"plugin/ with uncommitted changes in {', '.join(dirty)}" if dirty
                                   else "plugin/ as committed")


def report(records: list[dict], limit: float, elapsed: float, command: str, source: str) -> str:
    from importlib.metadata import version

    out = ["# Several sorties per UAV against the crew's own plans — issue 17, point 6", "",
           f"Run {datetime.datetime.now().isoformat(timespec='seconds')} on {platform.node() or 'a machine'} "
           f"({platform.machine()}, {os.cpu_count()} cores, {platform.system()} {platform.release()}), "
           f"Python {platform.python_version()}, numpy {np.__version__}, highspy {version('highspy')}; "
           f"{elapsed / 60:.1f} min in all. Command: `{command}` (see its docstring). Plans run in this "
           f"process, one after the other; times are wall-clock. Code measured: {source}.",
           "",
           "## Set-up",
           "",
           "Every instance: a rectangle of parallel rows (row i at y = spacing·(i − ½), from x = 0 to the "
           "length), a uniform fleet of multirotors flying `FlightModel(vehicle_type=\"multirotor\", "
           "lead_in_m=20, climb_rate_ms=2.5, descent_rate_ms=1.5, acceleration_ms2=2.5, altitude_m=60)` "
           "(a stop at every row end, climb and descent at the base), "
           f"a {100 * RESERVE:g} % battery reserve, no chargers, no launch interval, no separation. "
           "The first instance is the issue's 600 ha job: "
           f"3 km × 2 km, a Phantom-class camera (13.2 mm sensor, 8.8 mm lens) at 60 m with 70 % side "
           f"overlap, so rows {JOB_SPACING_M:g} m apart (74 rows 3 km long, the first half a spacing in), "
           "10 m/s, 25 min batteries, 10 UAVs, 3 operators, setup 4 min, swap 3 min, 4 batteries each; its "
           "base is at the field's centre, 2.5 m off row 38's line (y = 1012.5), not on it.",
           "",
           *instance_table(records),
           "",
           "The three plans, all timed by the planner's own crew rules (`sorties.schedule.timeline`: a "
           "setup before each UAV's first sortie, a swap before each later one, each task in the list's "
           "order to an operator as soon as its UAV has landed and an operator is free):",
           "",
           f"- **ours**: `plan_mission(rows, base, fleet, SolveOptions(time_limit_s={limit:g}))`; *time to "
           "result* is the wall time of that call (leg times, checks, building and validating included).",
           "- **(a) one UAV, resume mission** (QGroundControl / Mission Planner): the fleet's first UAV "
           "flies rows 1, 2, 3 … in sweep order, boustrophedon (each row entered at the end nearest the "
           "previous row's exit, row 1 at the end nearest the base; the directions are those of the whole "
           "survey, kept across swaps as a resumed mission keeps them); each sortie is the longest "
           "run of the next rows "
           "whose flight base → rows → base (`path_time` on the flight-model leg times) fits the usable "
           "battery. It may use **all the fleet's batteries, Σ B_k = M·B**, not just the first UAV's B.",
           "- **(b) equal strips**: the rows cut into M contiguous strips of equal row counts (sizes "
           "differ by one at most, the longer strips first), UAV k flies strip k as (a) flies the "
           "area (its own "
           "boustrophedon from the base, longest-run sorties), with its own B batteries. The operators serve "
           "the UAVs in turn: the task list is ordered by when each task becomes ready — the M setups first "
           "in UAV order (all ready at 0), then each swap when its UAV lands — built by simulating the crew "
           "(`sorties.schedule.Crew`: at each step the pending task that is ready first, ties by UAV number) "
           "and then re-timed by `timeline` from that list.",
           "- A baseline that needs more sorties on a UAV than it has batteries is **given the batteries it "
           "needs** (a crew would bring them) and marked ‡ with the number of extra batteries; ours never "
           "gets more than B per UAV.",
           "- Validation: ours by `validate_plan(plan, rows, fleet, leg_time, check_flown=True)` with the "
           "flight-model leg times (plan_mission runs it too); each baseline is built into a `MissionPlan` "
           "by the planner's plan builder (`build_sortie_plan`) from its tours and task list, checked by the "
           "same `validate_plan` (coverage, batteries, crew schedule, flown lines), and its mission time "
           "recomputed three ways (the built plan, the validator, take-off + flight of every sortie of its "
           "own timeline), all of which must agree with the timeline.",
           "",
           "## Results",
           "",
           "Times in minutes. *sorties*: in all (UAVs used, most sorties flown by one UAV). A ratio below 1 "
           "means ours is shorter.",
           "",
           *results_table(records),
           "",
           "## Summary",
           "",
           *summary(records, limit),
           "",
           "## Reading the gaps",
           "",
           f"*ours at {SHORT_S:g} s*: the same instance planned with `time_limit_s={SHORT_S:g}` "
           "(validated too). "
           "*W(S)*: the work term of the lower bound (eq. 36, `routing.bounds.flight_lower_bounds`) at "
           "the number of sorties S that ours flies — the least total flight of S tours that the bound "
           "assumes (each tour's leg out of the base to the nearest row ends, every row end to end, the "
           "cheapest leg out of each row); *Σ flight*: what our sorties fly in total. *farthest row's "
           "trip / L*: base → farthest row → base (flown alone) over the usable battery L: the share of a "
           "battery that the transit to the far rows takes. A gap alone cannot tell a weak bound from a "
           "weak plan; where Σ flight / W(S) is well above 1, the bound counts far less transit than our "
           f"sorties fly (whether a plan could fly that little is not known), and where {limit:g} s "
           f"/ {SHORT_S:g} s is 1 "
           f"the search had stopped improving within {SHORT_S:g} s.",
           "",
           *gap_table(records, limit),
           ]
    extra = notes(records)
    if extra:
        out += ["", "## Notes", "", *extra]
    return "\n".join(out) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--time-limit", type=float, default=60.0, help="seconds per plan_mission call (60)")
    parser.add_argument("--only", nargs="*", help="instance names to run (prints the report, writes nothing)")
    args = parser.parse_args()
    started = time.monotonic()
    source = provenance()
    chosen = [i for i in INSTANCES if not args.only or i.name in args.only]
    silence_highs_banner()
    records = [run_instance(instance, args.time_limit) for instance in chosen]
    command = ".venv/bin/python bench/sorties.py" + ("" if args.time_limit == 60 else
                                                     f" --time-limit {args.time_limit:g}")
    text = report(records, args.time_limit, time.monotonic() - started, command, source)
    if args.only:
        print(text)
    else:
        target = REPO / "bench" / "REPORT-sorties.md"
        target.write_text(text, encoding="utf-8")
        print(f"wrote {target}", file=sys.stderr)


if __name__ == "__main__":
    main()
