"""Benchmark of issue 6: our default solver vs the paper's own formulation vs OR-Tools routing.

A script, not a test: ``.venv/bin/python bench/run.py [--quick] [--time-limit S] [--only NAME…]``
(``make bench`` / ``make bench-quick``). For every instance of bench/instances/ (see
instances.py) it solves the routing problem of eqs. 5–16 (mission time V, eqs. 13–14 on, HiGHS,
gap 0) three ways, one after the other, ours and the paper formulation with the same time limit
(OR-Tools with the same one up to 20 s, the "5–20 s" of the target; --ortools-limit):

- **ours**: :func:`solve_by_pipeline` (heuristic start, bounds, exact set partitioning over the
  tours that could beat the heuristic plan where they can be listed, else the strong model), the solver
  behind ``FORMULATION=strong``, the plugin's default;
- **paper**: :func:`solve_paper_model` with ``valid_inequalities=False``, eqs. 5–16 as the paper
  writes them, exactly what ``FORMULATION=paper`` runs (same MIP start from the block split);
- **OR-Tools**: its routing solver, rows as pairs of directed visits (a disjunction per row),
  setup delays on the depot legs, batteries as vehicle capacities, min-max through the global
  span, guided local search for the whole limit (bench-only dependency, bench/requirements.txt).

This is the first solve of ``plan_mission`` (its V and its proof); the balancing rounds that
follow only shorten the other routes. Each solve runs in a child process, killed 30 s past its limit
(reported "killed", no plan). Every plan is built into a MissionPlan and checked by the
independent validator. Times are wall-clock from the call: first plan and final plan from the
solvers' incumbent callbacks, proof when the solve ends proven. Writes bench/REPORT.md (or
bench/REPORT-quick.md with --quick).

The report also holds issue 20's targets for the lower bound: the first on these instances (ours' own
proven gap at the limit, and the seconds until it was ≤ 2 %), then the headline of
bench/REPORT-bound-turn.md quoted (its turn-aware instances of 40–109 rows and the 40-row, 7-UAV survey;
``bench/route_bound.py --turn-aware`` writes it).
"""
from __future__ import annotations

import argparse
import datetime
import json
import multiprocessing
import os
import platform
import runpy
import statistics
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
runpy.run_path(str(REPO / "tests" / "conftest.py"))  # stages the package `uavcoverage`

from uavcoverage.plugin.core.geometry.rows import Row
from uavcoverage.plugin.core.mission.fleet import Fleet
from uavcoverage.plugin.core.mission.plan import BASE
from uavcoverage.plugin.core.mission.validate import validate_plan
from uavcoverage.plugin.core.plan_builder import build_plan
from uavcoverage.plugin.core.routing.backends import silence_highs_banner
from uavcoverage.plugin.core.routing.graph import (
    EuclideanTransit,
    end_node,
    node_points,
    start_node,
    travel_times,
)
from uavcoverage.plugin.core.routing.instance import RoutingInstance
from uavcoverage.plugin.core.routing.paper_model import solve_paper_model
from uavcoverage.plugin.core.routing.pipeline import PipelineSettings, solve_by_pipeline

INSTANCES = REPO / "bench" / "instances"
FIVE_S = 5.0
TARGET_GAP = 0.02
TARGET_ROWS, TARGET_UAVS = 100, 10
"""Issue 20's first target: a proven gap ≤ 2 % at 60 s on every instance up to 100 rows × 10 UAVs."""
TURN_AWARE_REPORT = "REPORT-bound-turn.md"
OVERRUN_S = 30.0
TOLERANCE = 1e-6


def never() -> bool:
    return False


def load(path: Path):
    data = json.loads(path.read_text(encoding="utf-8"))
    rows = tuple(Row(int(r[0]), (r[1], r[2]), (r[3], r[4]), int(r[5])) for r in data["rows"])
    base = tuple(data["base"])
    fleet = Fleet.uniform(data["uavs"], data["speed_ms"], data["battery_s"], data["operators"],
                          data["setup_s"])
    if "given_times" in data:
        given = data["given_times"]
        size = 2 * len(rows) + 1
        times = np.full((fleet.size, size, size), float(given["other_legs_seconds"]))
        for r, seconds in enumerate(given["row_seconds"], start=1):
            times[:, start_node(r), end_node(r)] = times[:, end_node(r), start_node(r)] = seconds
        for k in range(fleet.size):
            np.fill_diagonal(times[k], 0.0)
    else:
        times = travel_times(node_points(base, rows), fleet, EuclideanTransit())
    delays = np.array([fleet.setup_delay(k) for k in range(1, fleet.size + 1)])
    batteries = np.array([uav.max_flight_s for uav in fleet.uavs])
    return data, rows, base, fleet, times, RoutingInstance(times, delays, batteries)


class Timeline:
    """Incumbents and bounds as the solver reports them, with their times."""

    def __init__(self):
        self.start = time.monotonic()
        self.points: list[tuple[float, float, float]] = []

    def __call__(self, best: float, bound: float) -> None:
        self.points.append((time.monotonic() - self.start, best, bound))

    def first_plan(self) -> float | None:
        return next((t for t, best, _ in self.points if np.isfinite(best)), None)

    def reached(self, value: float) -> float | None:
        return next((t for t, best, _ in self.points if best <= value * (1 + TOLERANCE)), None)

    def within(self, gap: float) -> float | None:
        """Seconds until the best plan was first proven within ``gap`` (relative) of the bound."""
        return next((t for t, best, bound in self.points
                     if np.isfinite(best) and best - bound <= gap * best * (1 + TOLERANCE)), None)

    def best_by(self, seconds: float) -> float | None:
        values = [best for t, best, _ in self.points if t <= seconds and np.isfinite(best)]
        return min(values) if values else None


def check(rows, base, fleet, times, tours, status, bound, geometric: bool) -> tuple[float | None, list[str]]:
    """Build the plan of ``tours`` and validate it with ``times``; (mission time, problems). The flown line is
    checked against the flight times only where those come from the geometry (``geometric``): the paper's
    worked examples give their own times, which no line flies."""
    launched = {slot: tour for slot, tour in enumerate(tours) if tour}
    if not launched:
        return None, ["no plan"]
    plan = build_plan(rows, base, fleet, times, launched, status, bound)
    slot_of = {route.launch_order: slot for route, slot in zip(plan.routes, sorted(launched))}
    position = {row.row_id: p for p, row in enumerate(rows, start=1)}

    def node(waypoint):
        if waypoint.kind == BASE:
            return 0
        p = position[waypoint.row_id]
        return start_node(p) if waypoint.xy == rows[p - 1].start else end_node(p)

    def leg_time(route, a, b):
        return float(times[slot_of[route.launch_order], node(a), node(b)])

    report = validate_plan(plan, rows, fleet, leg_time, check_flown=geometric)
    return report.mission_time_s, list(report.problems)


def run_milp(solver, instance, limit: float) -> dict:
    timeline = Timeline()
    result = solver(instance, timeline)
    elapsed = time.monotonic() - timeline.start
    out = {"tours": result.tours, "status": result.status, "bound": result.lower_bound_s, "gap": result.gap,
           "elapsed": elapsed, "first": timeline.first_plan(), "five": timeline.best_by(FIVE_S)}
    out["final"] = timeline.reached(result.objective_s) if result.objective_s is not None else None
    out["proof"] = elapsed if result.status == "optimal" else None
    closed = result.gap is not None and result.gap <= TARGET_GAP + 1e-12
    heard = timeline.within(TARGET_GAP)
    out["to_target_gap"] = heard if heard is not None else (elapsed if closed else None)
    return out


def ours(instance, limit):
    return run_milp(lambda inst, hook: solve_by_pipeline(inst, PipelineSettings("highs", 0.0, never,
                                                                                on_progress=hook), limit),
                    instance, limit)


def paper(instance, limit):
    return run_milp(lambda inst, hook: solve_paper_model(inst, "highs", limit, 0.0, never,
                                                         valid_inequalities=False, on_progress=hook),
                    instance, limit)


def _ortools_matrices(instance, entry, exit_) -> list[list[list[int]]]:
    """Per slot, the cost in ms of each OR-Tools arc (node 0 the base): the leg to the next visit plus
    that visit's row, the setup delay on the legs out of the base."""
    times = np.asarray(instance.times, dtype=float)
    visits = len(entry)
    matrices = []
    for k in range(instance.slot_count):
        own = times[k]
        cost = np.zeros((visits + 1, visits + 1))
        for b in range(visits):
            cost[0, b + 1] = instance.setup_delays[k] + own[0, entry[b]] + own[entry[b], exit_[b]]
            cost[b + 1, 0] = own[exit_[b], 0]
            for a in range(visits):
                cost[a + 1, b + 1] = own[exit_[a], entry[b]] + own[entry[b], exit_[b]]
        matrices.append(np.rint(cost * 1000).astype(np.int64).tolist())
    return matrices


def _ortools_forbid_diagonals(routing, manager, visits: int) -> None:
    """Eqs. 13–14: after a row flown forward, the next one is flown reversed (visits of equal parity
    are the same direction)."""
    for a in range(visits):
        for b in range(visits):
            if a // 2 != b // 2 and a % 2 == b % 2:
                routing.NextVar(manager.NodeToIndex(a + 1)).RemoveValue(manager.NodeToIndex(b + 1))


def _ortools_tours(routing, manager, solution, entry, exit_, slots: int) -> list[tuple[int, ...]]:
    """The launched vehicles' tours in our nodes (base 0 at both ends)."""
    tours = []
    for k in range(slots):
        index, nodes = routing.Start(k), [0]
        index = solution.Value(routing.NextVar(index))
        while not routing.IsEnd(index):
            b = manager.IndexToNode(index) - 1
            nodes.extend((entry[b], exit_[b]))
            index = solution.Value(routing.NextVar(index))
        if len(nodes) > 1:
            tours.append((*nodes, 0))
    return tours


def ortools(instance, limit) -> dict:
    """OR-Tools routing: node 2r + 1 / 2r + 2 = row r flown forward / reversed (r 0-based)."""
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    rows, slots = (instance.node_count - 1) // 2, instance.slot_count
    entry = [start_node(r + 1) if o == 0 else end_node(r + 1) for r in range(rows) for o in (0, 1)]
    exit_ = [end_node(r + 1) if o == 0 else start_node(r + 1) for r in range(rows) for o in (0, 1)]
    count = 2 * rows + 1
    matrices = _ortools_matrices(instance, entry, exit_)
    manager = pywrapcp.RoutingIndexManager(count, slots, 0)
    routing = pywrapcp.RoutingModel(manager)
    callbacks = []
    for k in range(slots):
        matrix = matrices[k]

        def transit(i, j, matrix=matrix):
            return matrix[manager.IndexToNode(i)][manager.IndexToNode(j)]

        callbacks.append(routing.RegisterTransitCallback(transit))
        routing.SetArcCostEvaluatorOfVehicle(callbacks[-1], k)
    capacity = [int((instance.setup_delays[k] + instance.batteries[k]) * 1000) for k in range(slots)]
    routing.AddDimensionWithVehicleTransitAndCapacity(callbacks, 0, capacity, True, "time")
    dimension = routing.GetDimensionOrDie("time")
    dimension.SetGlobalSpanCostCoefficient(100)
    for r in range(rows):
        routing.AddDisjunction([manager.NodeToIndex(2 * r + 1), manager.NodeToIndex(2 * r + 2)], 10 ** 12, 1)
    if instance.avoid_diagonals:
        _ortools_forbid_diagonals(routing, manager, 2 * rows)
    timeline = Timeline()

    def seen():
        value = max(dimension.CumulVar(routing.End(k)).Value() for k in range(slots)) / 1000.0
        timeline(value, -np.inf)

    routing.AddAtSolutionCallback(seen)
    parameters = pywrapcp.DefaultRoutingSearchParameters()
    parameters.first_solution_strategy = routing_enums_pb2.FirstSolutionStrategy.PATH_CHEAPEST_ARC
    parameters.local_search_metaheuristic = routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
    parameters.time_limit.FromMilliseconds(int(limit * 1000))
    solution = routing.SolveWithParameters(parameters)
    elapsed = time.monotonic() - timeline.start
    tours = [] if solution is None else _ortools_tours(routing, manager, solution, entry, exit_, slots)
    tours += [()] * (slots - len(tours))  # used vehicles take the first launch slots (identical UAVs)
    found = [best for _, best, _ in timeline.points]
    last = timeline.reached(min(found)) if found else None
    return {"tours": tuple(tours), "status": "feasible" if solution else "no solution", "bound": None,
            "gap": None, "elapsed": elapsed, "first": timeline.first_plan(), "final": last,
            "five": timeline.best_by(FIVE_S), "proof": None}


def isolated(method, instance, limit: float) -> dict:
    """``method(instance, limit)`` in a child process, killed :data:`OVERRUN_S` after the limit
    (HiGHS 1.16 has been seen to run on for many minutes past its time limit, callbacks silent)."""
    context = multiprocessing.get_context("fork")
    receive, send = context.Pipe(duplex=False)
    child = context.Process(target=lambda: send.send(method(instance, limit)), daemon=True)
    started = time.monotonic()
    child.start()
    ready = receive.poll(limit + OVERRUN_S)
    outcome = receive.recv() if ready else None
    child.join(1.0)
    if child.is_alive():
        child.kill()
        child.join()
    if outcome is not None:
        return outcome
    return {"tours": (), "status": "killed", "bound": None, "gap": None,
            "elapsed": time.monotonic() - started, "first": None, "five": None, "final": None, "proof": None,
            "to_target_gap": None}


def solve_all(paths, limit: float, ortools_limit: float) -> list[dict]:
    records = []
    for path in paths:
        data, rows, base, fleet, times, instance = load(path)
        record = {"name": data["name"], "family": data["family"], "rows": len(rows), "uavs": fleet.size,
                  "operators": fleet.operators, "setup_min": fleet.setup_time_s / 60,
                  "battery_min": data["battery_s"] / 60}
        for label, method, seconds in (("ours", ours, limit), ("paper", paper, limit),
                                       ("ortools", ortools, ortools_limit)):
            outcome = isolated(method, instance, seconds)
            mission, problems = check(rows, base, fleet, times, outcome["tours"], outcome["status"],
                                      outcome["bound"], geometric="given_times" not in data)
            outcome.pop("tours")
            outcome.update(mission=mission, problems=problems)
            record[label] = outcome
            print(f"{data['name']:>18} {label:>8}: {outcome['status']:<11} V={fmt(mission, 1)} s "
                  f"gap={pct(outcome['gap'])} proof={fmt(outcome['proof'], 2)} s "
                  f"{'INVALID ' + '; '.join(problems) if problems else 'valid'}", file=sys.stderr, flush=True)
        records.append(record)
    return records


def fmt(value, digits=2) -> str:
    return "–" if value is None else f"{value:.{digits}f}"


def pct(value) -> str:
    return "–" if value is None else f"{100 * value:.2f} %"


def ratio(a, b) -> str:
    return "–" if a is None or b is None or b == 0 else f"{a / b:.3f}"


def targets(records: list[dict], limit: float) -> list[str]:
    lines = []
    small = [r for r in records if r["rows"] <= 20 and r["uavs"] <= 4]
    proven = [r for r in small if r["ours"]["proof"] is not None]
    proof_times = [r["ours"]["proof"] if r["ours"]["proof"] is not None else float("inf") for r in small]
    median = statistics.median(proof_times) if proof_times else None
    both = [r for r in small if r["ours"]["proof"] is not None and r["paper"]["proof"] is not None]
    speedups = [r["paper"]["proof"] / max(r["ours"]["proof"], 1e-3) for r in both]
    met1 = (len(proven) == len(small) and median is not None and median < 5
            and all(s >= 20 for s in speedups))
    speedup = (f"min {min(speedups):.1f}×, median {statistics.median(speedups):.1f}×" if speedups else "–")
    lines.append(f"1. **Up to 20 rows and 4 UAVs: proven optimal, median under 5 s, ≥ 20× faster than the "
                 f"paper formulation where it proves** — {'MET' if met1 else 'NOT MET'}: {len(proven)} of "
                 f"{len(small)} proven within {limit:g} s; median time to proof {fmt(median)} s (unproven "
                 f"counted as ∞); the paper formulation proves {len(both)} of them, speed-up to the same "
                 f"proof {speedup}.")
    no_worse = [r for r in records if r["ours"]["five"] is not None and r["ortools"]["mission"] is not None
                and r["ours"]["five"] <= r["ortools"]["mission"] * (1 + TOLERANCE)]
    compared = [r for r in records if r["ortools"]["mission"] is not None]
    small_gaps = [r["ours"]["gap"] for r in records if r["rows"] <= 20]
    large_gaps = [r["ours"]["gap"] for r in records if r["rows"] > 20]
    small_ok = all(g is not None and g <= 0.02 + 1e-12 for g in small_gaps)
    large_median = (statistics.median(g if g is not None else 1.0 for g in large_gaps) if large_gaps
                    else None)
    met2 = len(no_worse) == len(compared) and small_ok and large_median is not None and large_median <= 0.05
    worst_small = max((g for g in small_gaps if g is not None), default=None)
    within_2 = sum(1 for g in small_gaps if g is not None and g <= 0.02)
    lines.append(f"2. **Within 5 s a plan no worse than OR-Tools' after its full limit; proven gap ≤ 2 % "
                 f"up to 20 rows and median ≤ 5 % beyond, within 60 s** — {'MET' if met2 else 'NOT MET'} "
                 f"(time limit {limit:g} s{'' if limit >= 60 else ', less than the 60 s of the target'}): "
                 f"at 5 s ours is no worse than OR-Tools' final plan on {len(no_worse)} of {len(compared)} "
                 f"instances; largest gap up to 20 rows {pct(worst_small)} ({within_2} of "
                 f"{len(small_gaps)} within 2 %); median gap beyond 20 rows {pct(large_median)}.")
    worse = [r["name"] for r in records if r["paper"]["mission"] is not None
             and (r["ours"]["mission"] is None
                  or r["ours"]["mission"] > r["paper"]["mission"] * (1 + TOLERANCE))]
    lines.append(f"3. **On no instance worse than the paper formulation under the same limit** — "
                 f"{'MET' if not worse else 'NOT MET'}: worse on {len(worse)} of {len(records)}"
                 f"{' (' + ', '.join(worse) + ')' if worse else ''}.")
    proven_both = [r for r in records if r["ours"]["proof"] is not None and r["paper"]["proof"] is not None]
    differ = [r["name"] for r in proven_both
              if abs(r["ours"]["mission"] - r["paper"]["mission"]) > TOLERANCE * r["paper"]["mission"]]
    lines.append(f"4. **The same optimum as the paper formulation wherever both prove optimality** — "
                 f"{'MET' if not differ else 'NOT MET'}: both prove {len(proven_both)} instances, optima "
                 f"differ on {len(differ)}{' (' + ', '.join(differ) + ')' if differ else ''}; also a unit "
                 f"test (tests/unit/test_strong_model.py) against the paper model and brute force.")
    invalid = [f"{r['name']} ({label})" for r in records for label in ("ours", "paper", "ortools")
               if r[label]["problems"] and r[label]["problems"] != ["no plan"]]
    lines.append(f"\nEvery plan was checked by the independent validator: {len(invalid)} invalid"
                 f"{' (' + ', '.join(invalid) + ')' if invalid else ''}.")
    return lines


def bound_targets(records: list[dict], limit: float) -> list[str]:
    """Issue 20's targets: the first on these instances (ours, its own plan and bound at ``limit``), and the
    headline of the turn-aware report, which holds its other instances and the second target."""
    sized = [r for r in records if r["rows"] <= TARGET_ROWS and r["uavs"] <= TARGET_UAVS]
    met = [r for r in sized if r["ours"]["gap"] is not None and r["ours"]["gap"] <= TARGET_GAP + 1e-12]
    missed = [f"{r['name']} {pct(r['ours']['gap'])}" for r in sized if r not in met]
    beyond = [f"{r['name']} ({r['rows']} rows × {r['uavs']}: {pct(r['ours']['gap'])})" for r in records
              if r not in sized]
    times = [r["ours"]["to_target_gap"] for r in met]
    lines = [f"1. **Proven gap ≤ 2 % at 60 s on every instance up to {TARGET_ROWS} rows × {TARGET_UAVS} "
             f"UAVs** (these instances, straight legs) — "
             f"{'MET' if not missed and limit <= 60 else 'NOT MET'} "
             f"(time limit {limit:g} s): {len(met)} of {len(sized)}"
             + (f"; not met: {', '.join(missed)}" if missed else "")
             + (f"; seconds to a gap ≤ 2 %: median {fmt(statistics.median(times))}, max {fmt(max(times))}"
                if times else "")
             + (f". Beyond that size, shown but not counted: {', '.join(beyond)}" if beyond else "") + "."]
    turn = REPO / "bench" / TURN_AWARE_REPORT
    if turn.exists():
        text = turn.read_text(encoding="utf-8").splitlines()
        run = next((line for line in text if line.startswith("Run ")), "")
        quoted = [line for line in text if line.startswith("- **Target")]
        lines.append(f"\nThe turn-aware instances of 40–109 rows and survey-40x7 (40 rows × 7 UAVs), from "
                     f"bench/{TURN_AWARE_REPORT} ({run.split(' on ')[0].removeprefix('Run ')}):\n")
        lines += quoted
    return lines


def report(records: list[dict], limit: float, ortools_limit: float, quick: bool) -> str:
    from importlib.metadata import version

    import ortools
    import pulp

    header = (f"Run {datetime.datetime.now().isoformat(timespec='seconds')} on {platform.machine()} "
              f"({os.cpu_count()} cores), Python {platform.python_version()}, PuLP {pulp.__version__}, "
              f"highspy {version('highspy')}, OR-Tools {ortools.__version__}. Time limit {limit:g} s "
              f"per instance for ours and the paper formulation, {ortools_limit:g} s for OR-Tools; "
              f"eqs. 13–14 on; HiGHS, gap 0. Produced by "
              f"`bench/run.py{' --quick' if quick else ''} --time-limit {limit:g}`; see its docstring "
              f"for the method.")
    legend = ("V = mission time (s) of the validated plan; LB = proven lower bound (s); times in s from "
              "the call: first plan / final plan / proof, to 2 % = until ours proved a gap ≤ 2 %; ours at "
              "5 s = the best plan ours had found 5 s "
              "into the call. Ratios: V ours ÷ V paper, V ours ÷ V OR-Tools, ours at 5 s ÷ V OR-Tools, "
              "proof time paper ÷ ours.")
    columns = ("| instance | R | M | O | t_s min | ours V | LB | gap | first | final | proof | to 2 % "
               "| ours at 5 s | paper V | paper gap | paper first | paper final | paper proof "
               "| OR-Tools V | OR-Tools final | ours/paper | ours/OR | 5 s/OR | proof speed-up |")
    out = [f"# Routing benchmark{' (quick subset)' if quick else ''} — issue 6", "", header, "",
           "## Against the targets of the issue", ""]
    out += targets(records, limit)
    out += ["", "## Against the targets of issue 20 (the lower bound)", ""]
    out += bound_targets(records, limit)
    out += ["", "## Per instance", "", legend, "", columns,
            "|---|" + "---:|" * 23]
    for r in records:
        o, p, g = r["ours"], r["paper"], r["ortools"]
        speedup = ratio(p["proof"], o["proof"]) if p["proof"] is not None and o["proof"] is not None else "–"
        out.append(f"| {r['name']} | {r['rows']} | {r['uavs']} | {r['operators']} | {r['setup_min']:g} | "
                   f"{fmt(o['mission'], 1)} | {fmt(o['bound'], 1)} | {pct(o['gap'])} | {fmt(o['first'])} | "
                   f"{fmt(o['final'])} | {fmt(o['proof'])} | {fmt(o.get('to_target_gap'))} | "
                   f"{fmt(o['five'], 1)} | "
                   f"{fmt(p['mission'], 1)} | "
                   f"{pct(p['gap'])} | "
                   f"{fmt(p['first'])} | {fmt(p['final'])} | {fmt(p['proof'])} | {fmt(g['mission'], 1)} | "
                   f"{fmt(g['final'])} | {ratio(o['mission'], p['mission'])} | "
                   f"{ratio(o['mission'], g['mission'])} | {ratio(o['five'], g['mission'])} | {speedup} |")
    return "\n".join(out) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="only the instances marked quick")
    parser.add_argument("--time-limit", type=float, default=None, help="seconds per solver (20, quick 8)")
    parser.add_argument("--only", nargs="*", help="instance names to run")
    parser.add_argument("--ortools-limit", type=float, default=None,
                        help="seconds for OR-Tools (default: the time limit, at most 20 s, the target's "
                             "5–20 s)")
    args = parser.parse_args()
    limit = args.time_limit or (8.0 if args.quick else 20.0)
    ortools_limit = args.ortools_limit or min(limit, 20.0)
    paths = sorted(INSTANCES.glob("*.json"),
                   key=lambda p: (json.loads(p.read_text())["rows"].__len__(), p.name))
    if args.quick:
        paths = [p for p in paths if json.loads(p.read_text())["quick"]]
    if args.only:
        paths = [p for p in paths if p.stem in args.only]
    # once, before the solves fork: the plugin pays it once per QGIS session, not per solve
    silence_highs_banner()
    records = solve_all(paths, limit, ortools_limit)
    target = REPO / "bench" / ("REPORT-quick.md" if args.quick else "REPORT.md")
    if not args.only:
        target.write_text(report(records, limit, ortools_limit, args.quick), encoding="utf-8")
        print(f"wrote {target}", file=sys.stderr)
    else:
        print(report(records, limit, ortools_limit, args.quick))


if __name__ == "__main__":
    main()
