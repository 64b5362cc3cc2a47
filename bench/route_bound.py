"""Benchmark of issue 20: the route LP bound (plugin/core/routing/route_bound.py) against today's
combinatorial bound (bounds.mission_lower_bound), per instance of bench/instances/.

A script, not a test: ``.venv/bin/python bench/route_bound.py [--limit S] [--heuristic S] [--only NAME…]
[--pipeline S] [--turn-aware]``. For every instance (loaded as bench/run.py loads them: Euclidean times,
eqs. 13–14 on):

- **plan**: the heuristic's plan after ``--heuristic`` seconds (seed 0), and the best known V: the lower
  of that plan's V and the "ours V" of bench/REPORT.md (the pipeline at 60 s; a plan validated there);
- **comb.**: bounds.mission_lower_bound and its time;
- **route**: route_bound_details searched up to the best known V, stopped at ``--limit`` seconds, on
  instances of up to 40 rows (branch_price.BRANCH_PRICE_MAX_ROWS) with the walks in seconds of eq. 59
  (with a landing interval the finer grids of eq. 58) as the pipeline searches them; its time, trials,
  certified trials, columns, and whether the bisection ended (and whether in seconds, or on how many finer
  grids);
- **pipeline** (with ``--pipeline S``, on the instances above 20 rows): solve_by_pipeline at S seconds,
  its V, bound and gap, which now include the route bound stage.

Gaps are (best known V − bound) / best known V. Writes bench/REPORT-bound.md.

With ``--turn-aware`` it measures the turn-aware instances of bench/turn_aware.py instead (the bench
instances of 40–109 rows re-costed with the realistic fixed-wing model, and survey-40x7: 40 rows, at most
7 UAVs) and writes bench/REPORT-bound-turn.md, leaving bench/REPORT-bound.md as it is. There bench/REPORT.md
has no V to borrow, so with ``--pipeline S`` the pipeline runs first (on every instance) and the best known V
is the lower of the heuristic's and the pipeline's; the route bound is then searched up to it. Beside the
columns above it reports each instance's battery factor (bench/turn_aware.py), the pipeline's status and
UAVs launched, and from its ``on_progress`` reports the seconds to its final plan and to its final bound.
The headline counts the instances meeting issue 20's targets at S seconds: the pipeline's proven gap ≤ 2 %
on every instance up to 100 rows × 10 UAVs, and survey-40x7 (40 rows × 7 UAVs) proven optimal.
"""
from __future__ import annotations

import argparse
import contextlib
import datetime
import os
import platform
import runpy
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
RUN = runpy.run_path(str(REPO / "bench" / "run.py"))  # load(), and the staged package `uavcoverage`

from uavcoverage.plugin.core.routing.backends import silence_highs_banner
from uavcoverage.plugin.core.routing.bounds import mission_lower_bound
from uavcoverage.plugin.core.routing.branch_price import BRANCH_PRICE_MAX_ROWS
from uavcoverage.plugin.core.routing.heuristic import heuristic_tours
from uavcoverage.plugin.core.routing.pipeline import PipelineSettings, solve_by_pipeline
from uavcoverage.plugin.core.routing.route_bound import route_bound_details

INSTANCES = REPO / "bench" / "instances"
OUT = REPO / "bench" / "REPORT-bound.md"
OUT_TURN = REPO / "bench" / "REPORT-bound-turn.md"
TARGET_GAP = 0.02
TARGET_ROWS, TARGET_UAVS = 100, 10


def report_values() -> dict[str, float]:
    """name → "ours V" of the per-instance table of bench/REPORT.md."""
    values = {}
    path = REPO / "bench" / "REPORT.md"
    for line in path.read_text(encoding="utf-8").splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) > 6 and (INSTANCES / f"{cells[0]}.json").exists():
            with contextlib.suppress(ValueError):
                values[cells[0]] = float(cells[5])
    return values


def measure(path: Path, limit: float, heuristic_s: float, reported: dict[str, float]) -> dict:
    _, rows, _, _, _, instance = RUN["load"](path)
    record = planned(path.stem, len(rows), instance, heuristic_s)
    bounded(record, min(record["plan"], reported.get(path.stem, float("inf"))), limit)
    return record


def planned(name: str, rows: int, instance, heuristic_s: float) -> dict:
    """The record of an instance with the heuristic's plan after ``heuristic_s`` (seed 0)."""
    tours = heuristic_tours(instance, heuristic_s)
    plan = instance.mission_time(tours) if tours else float("inf")
    return {"name": name, "rows": rows, "uavs": instance.slot_count, "plan": plan, "instance": instance}


def bounded(record: dict, best: float, limit: float) -> None:
    """Both bounds of the record's instance, the route bound searched up to ``best`` for ``limit`` s."""
    instance = record["instance"]
    started = time.monotonic()
    comb = mission_lower_bound(instance)
    comb_s = time.monotonic() - started
    started = time.monotonic()
    refine = record["rows"] <= BRANCH_PRICE_MAX_ROWS
    details = route_bound_details(instance, best, until=started + limit, refine=refine)
    record.update(best=best, comb=comb, comb_s=comb_s, route=details.bound,
                  route_s=time.monotonic() - started, details=details, limit=limit)


def pipeline(record: dict, seconds: float) -> None:
    heard: list[tuple[float, float, float]] = []
    started = time.monotonic()

    def hear(best: float, bound: float) -> None:
        heard.append((time.monotonic() - started, best, bound))

    settings = PipelineSettings("highs", 0.0, lambda: False, on_progress=hear)
    result = solve_by_pipeline(record["instance"], settings, seconds)
    record["pipe"] = (result.objective_s, result.lower_bound_s, result.gap, time.monotonic() - started)
    record["pipe_2pct"] = next((t for t, best, bound in heard
                                if best < float("inf") and (best - bound) <= TARGET_GAP * best), None)
    record.update(pipe_status=result.status, pipe_uavs=sum(1 for tour in result.tours if tour),
                  pipe_heard=heard)


def gap(best: float, bound: float) -> float:
    return (best - bound) / best if best > 0 else 0.0


def row(record: dict) -> str:
    cells = bound_cells(record)
    if "pipe" in record:
        cells += pipe_cells(record)
    elif any("pipe" in r for r in RECORDS):
        cells += ["", "", "", "", ""]
    return "| " + " | ".join(cells) + " |"


def bound_cells(record: dict) -> list[str]:
    """instance … ended: the plan, both bounds and their gaps to the best known V."""
    d, best = record["details"], record["best"]
    return [record["name"], str(record["rows"]), str(record["uavs"]), f"{record['plan']:.1f}",
            f"{best:.1f}", f"{record['comb']:.1f}", f"{100 * gap(best, record['comb']):.2f} %",
            f"{record['comb_s']:.3f}", f"{record['route']:.1f}", f"{100 * gap(best, record['route']):.2f} %",
            f"{record['route_s']:.2f}", f"{d.trials}/{d.certified}", str(d.columns),
            ("yes" if d.complete else "no") + (f", {d.refined} finer" if d.refined else "")
            + (", in seconds" if d.in_seconds else "")]


def pipe_cells(record: dict) -> list[str]:
    """The pipeline's V, bound, gap (its own), wall seconds and seconds to its gap ≤ 2 %."""
    v, lb, g, s = record["pipe"]
    to_2 = record["pipe_2pct"]
    return [fmt(v), fmt(lb), "–" if g is None else f"{100 * g:.2f} %", f"{s:.1f}",
            "–" if to_2 is None else f"{to_2:.1f}"]


def fmt(value: float | None) -> str:
    return "–" if value is None else f"{value:.1f}"


RECORDS: list[dict] = []


def write(limit: float, heuristic_s: float, pipeline_s: float | None) -> None:
    import highspy
    version = highspy.Highs().version()
    big = [r for r in RECORDS if r["rows"] > 20]
    comb_gaps = [gap(r["best"], r["comb"]) for r in big] or [0.0]
    route_gaps = [gap(r["best"], r["route"]) for r in big] or [0.0]
    lines = [
        "# Route LP bound — issue 20", "",
        run_line(version, f"--limit {limit:g} --heuristic {heuristic_s:g}"
                 + (f" --pipeline {pipeline_s:g}" if pipeline_s else "")), "",
        "## Headline (instances above 20 rows)", "",
        f"- instances: {len(big)}; route-bound bisections ended within {limit:g} s: "
        f"{sum(r['details'].complete for r in big)} of {len(big)}",
        f"- gap to the best known V, today's bound: median {median(comb_gaps):.2%}, max {max(comb_gaps):.2%}",
        f"- gap to the best known V, route bound: median {median(route_gaps):.2%}, "
        f"max {max(route_gaps):.2%}; "
        f"within 2 %: {sum(g <= 0.02 for g in route_gaps)} of {len(big)}",
        f"- route bound time: median {median([r['route_s'] for r in big]):.1f} s, "
        f"max {max((r['route_s'] for r in big), default=0):.1f} s",
        f"- never below today's bound: {all(r['route'] >= r['comb'] for r in RECORDS)} on all {len(RECORDS)}",
        *pipeline_lines(big),
        "", "## Per instance", "",
        "plan = heuristic V after the heuristic's seconds; "
        "best = lower of plan and bench/REPORT.md's ours V; "
        "comb. = bounds.mission_lower_bound; route = route_bound_details up to best (to 40 rows with the "
        "walks in seconds of eq. 59, with landing slots the finer grids of eq. 58); trials/cert. = trial "
        "times tested / proven V > T; gaps against best; times in s.", "",
    ]
    head = ["instance", "R", "M", "plan V", "best V", "comb.", "comb. gap", "comb. s", "route", "route gap",
            "route s", "trials/cert.", "columns", "ended"]
    if pipeline_s:
        head += [f"pipeline V ({pipeline_s:g} s)", "pipeline LB", "pipeline gap", "pipeline s",
                 "pipeline s to gap ≤ 2 %"]
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += [row(r) for r in RECORDS]
    OUT.write_text("\n".join(lines) + "\n", encoding="utf-8")


def run_line(version: str, options: str) -> str:
    return (f"Run {datetime.datetime.now().isoformat(timespec='seconds')} on {platform.machine()} "
            f"({os.cpu_count()} cores), Python {platform.python_version()}, highspy {version}. "
            f"Produced by `bench/route_bound.py {options}`; see its docstring for the method.")


def pipeline_lines(big: list[dict]) -> list[str]:
    """The headline of the pipeline runs (their own plan and bound, gap = their GAP)."""
    runs = [r for r in big if "pipe" in r and r["pipe"][2] is not None]
    if not runs:
        return []
    gaps = [r["pipe"][2] for r in runs]
    reached = [r["pipe_2pct"] for r in runs if r["pipe_2pct"] is not None]
    return [f"- pipeline (its own plan and bound): gap median {median(gaps):.2%}, max {max(gaps):.2%}; "
            f"gap ≤ 2 % reached on {len(reached)} of {len(runs)}"
            + (f", after median {median(reached):.1f} s" if reached else "")]


def median(values: list[float]) -> float:
    values = sorted(values)
    if not values:
        return 0.0
    middle = len(values) // 2
    return values[middle] if len(values) % 2 else 0.5 * (values[middle - 1] + values[middle])


# --turn-aware: bench/turn_aware.py's instances, bench/REPORT-bound-turn.md


def measure_turn(item, limit: float, heuristic_s: float, pipeline_s: float | None) -> dict:
    """Heuristic, pipeline (first: its V is the best known), then both bounds up to the best known V."""
    load = os.getloadavg()[0]
    record = planned(item.name, len(item.rows), item.instance, heuristic_s)
    record.update(factor=item.battery_factor, load=load)
    best = record["plan"]
    if pipeline_s:
        pipeline(record, pipeline_s)
        if record["pipe"][0] is not None:
            best = min(best, record["pipe"][0])
    bounded(record, best, limit)
    return record


def first_time(heard: list[tuple[float, float, float]], reached) -> float | None:
    return next((t for t, best, bound in heard if reached(best, bound)), None)


def turn_row(record: dict) -> str:
    cells = bound_cells(record)
    cells.insert(3, f"{record['factor']:.3f}")
    if "pipe" in record:
        v, lb, _, _ = record["pipe"]
        heard = record["pipe_heard"]
        to_plan = None if v is None else first_time(heard, lambda best, _: best <= v * (1 + 1e-9))
        to_bound = None if lb is None else first_time(heard, lambda _, bound: bound >= lb * (1 - 1e-9))
        cells += [*pipe_cells(record), record["pipe_status"], str(record["pipe_uavs"]), fmt(to_plan),
                  fmt(to_bound)]
    return "| " + " | ".join(cells) + " |"


def target_lines(pipeline_s: float) -> list[str]:
    """Issue 20's two targets, and how many instances meet them."""
    runs = [r for r in RECORDS if "pipe" in r]
    sized = [r for r in runs if r["rows"] <= TARGET_ROWS and r["uavs"] <= TARGET_UAVS]
    met = [r for r in sized if r["pipe"][2] is not None and r["pipe"][2] <= TARGET_GAP + 1e-12]
    missed = [f"{r['name']} {fmt_gap(r['pipe'][2])} ({lp_reason(r)})"
              for r in sized if r not in met]
    beyond = [f"{r['name']} ({r['rows']} rows × {r['uavs']}: {fmt_gap(r['pipe'][2])})" for r in runs
              if r not in sized]
    survey = [r for r in runs if r["name"] == "survey-40x7"]
    lines = [f"- **Target 1**, proven gap ≤ 2 % at {pipeline_s:g} s on every instance up to {TARGET_ROWS} "
             f"rows × {TARGET_UAVS} UAVs (the pipeline's own plan and bound): met on {len(met)} of "
             f"{len(sized)}" + (f"; not met: {', '.join(missed)}" if missed else "")
             + (f". Beyond that size, shown but not counted: {', '.join(beyond)}" if beyond else "") + "."]
    for r in survey:
        proven = r["pipe_status"] == "optimal"
        lines.append(f"- **Target 2**, 40 rows × 7 UAVs proven optimal at {pipeline_s:g} s: "
                     f"{'met' if proven else 'not met'} on survey-40x7 (status {r['pipe_status']}, gap "
                     f"{fmt_gap(r['pipe'][2])}, {r['pipe_uavs']} UAVs launched"
                     + ("" if proven else f"; {lp_reason(r)}") + ").")
    over = [f"{r['name']} {r['pipe'][3]:.1f} s" for r in runs if r["pipe"][3] > pipeline_s + 1.0]
    lines.append(f"- pipeline wall time over its {pipeline_s:g} s limit by more than 1 s: "
                 + (", ".join(over) if over else "none"))
    return lines


def lp_reason(record: dict) -> str:
    """Why the proof stops where it does: the route LP's own gap to the best plan, and whether its
    bisection ended (then the relaxation, not the time, is the limit)."""
    short = fmt_gap(gap(record["best"], record["route"]))
    if record["details"].complete:
        return f"the route LP alone ended {short} below the best plan: the relaxation, not the time, stops it"
    return f"the route LP alone stopped at its {record['limit']:g} s limit {short} below the best plan"


def fmt_gap(value: float | None) -> str:
    return "–" if value is None else f"{100 * value:.2f} %"


def write_turn(limit: float, heuristic_s: float, pipeline_s: float | None) -> None:
    import highspy
    provenance = runpy.run_path(str(REPO / "bench" / "sorties.py"))["provenance"]
    comb_gaps = [gap(r["best"], r["comb"]) for r in RECORDS] or [0.0]
    route_gaps = [gap(r["best"], r["route"]) for r in RECORDS] or [0.0]
    options = f"--turn-aware --limit {limit:g} --heuristic {heuristic_s:g}" + (
        f" --pipeline {pipeline_s:g}" if pipeline_s else "")
    lines = ["# Route LP bound on turn-aware instances — issue 20, point 5", "",
             run_line(highspy.Highs().version(), options) + f" Code measured: {provenance()}.", "",
             "Instances (bench/turn_aware.py): the bench instances of 40–109 rows re-costed with the "
             "realistic fixed-wing model (asymmetric leg times, Dubins turns, lead-ins, climb and "
             "descent), batteries raised by the *battery ×* factor where blocks of rows did not fit; "
             "survey-40x7, the sample field's 40 rows with at most 7 identical UAVs; survey-40x7-slots, "
             "the same with take-offs and landings 30 s apart (planmission's defaults), its V the routing's "
             "with the landing offsets of eq. 53, its bounds the spaced mission's (eqs. 55, 57).", "",
             "## Headline", "", *(target_lines(pipeline_s) if pipeline_s else []),
             f"- gap to the best known V, today's combinatorial bound: median {median(comb_gaps):.2%}, max "
             f"{max(comb_gaps):.2%}; route bound: median {median(route_gaps):.2%}, max "
             f"{max(route_gaps):.2%}, "
             f"within 2 % on {sum(g <= TARGET_GAP for g in route_gaps)} of {len(RECORDS)}; bisections ended "
             f"within {limit:g} s on {sum(r['details'].complete for r in RECORDS)} of {len(RECORDS)}",
             f"- route bound never below today's: {all(r['route'] >= r['comb'] for r in RECORDS)} on all "
             f"{len(RECORDS)}",
             f"- 1-min load average as each instance started (this run's own process counts for about 1; "
             f"more means other work shared the {os.cpu_count()} cores): "
             f"{min(r['load'] for r in RECORDS):.2f}–{max(r['load'] for r in RECORDS):.2f}",
             "", "## Per instance", "",
             "battery × = the batteries ÷ the instance's own; plan = heuristic V after the heuristic's "
             "seconds; best = lower of plan and the pipeline's V; comb. = bounds.mission_lower_bound; "
             "route = route_bound_details up to best (to 40 rows with the walks in seconds of eq. 59, "
             "with landing slots the finer grids of eq. 58); comb./route gaps against best; "
             "pipeline gap = its own (V − LB) / V, its GAP; s to 2 %, "
             "s to plan, s to LB = seconds from the call until its "
             "on_progress reported a gap ≤ 2 %, its final plan, its final bound; times in s.", ""]
    head = ["instance", "R", "M", "battery ×", "plan V", "best V", "comb.", "comb. gap", "comb. s", "route",
            "route gap", "route s", "trials/cert.", "columns", "ended"]
    if pipeline_s:
        head += [f"pipeline V ({pipeline_s:g} s)", "pipeline LB", "pipeline gap", "pipeline s", "s to 2 %",
                 "status", "UAVs", "s to plan", "s to LB"]
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head), *map(turn_row, RECORDS)]
    OUT_TURN.write_text("\n".join(lines) + "\n", encoding="utf-8")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--limit", type=float, default=60.0)
    parser.add_argument("--heuristic", type=float, default=2.0)
    parser.add_argument("--pipeline", type=float, default=None)
    parser.add_argument("--only", nargs="*")
    parser.add_argument("--turn-aware", action="store_true",
                        help="bench/turn_aware.py's instances; writes bench/REPORT-bound-turn.md")
    args = parser.parse_args()
    silence_highs_banner()
    if args.turn_aware:
        turn_aware = runpy.run_path(str(REPO / "bench" / "turn_aware.py"))
        for item in turn_aware["instances"](args.only):
            RECORDS.append(measure_turn(item, args.limit, args.heuristic, args.pipeline))
            print(turn_row(RECORDS[-1]), flush=True, file=sys.stderr)
            write_turn(args.limit, args.heuristic, args.pipeline)
        return
    reported = report_values()
    paths = sorted(INSTANCES.glob("*.json"))
    if args.only:
        paths = [p for p in paths if p.stem in args.only]
    for path in paths:
        record = measure(path, args.limit, args.heuristic, reported)
        if args.pipeline and record["rows"] > 20:
            pipeline(record, args.pipeline)
        RECORDS.append(record)
        print(row(record), flush=True, file=sys.stderr)
        write(args.limit, args.heuristic, args.pipeline)


if __name__ == "__main__":
    main()
