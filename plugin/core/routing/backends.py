"""The MILP solvers behind PuLP: HiGHS in-process and CBC as a subprocess, both cancellable.

Runs on PuLP 2.8 to 4 through PuLP's public API only: ``pulp.HiGHS``, ``pulp.LpSolver``,
``LpProblem.writeMPS`` / ``assignVarsVals`` and the status names of the installed release (a unit test
fails if any module of the plugin imports a private PuLP module or name). Facts this module relies on
(PuLP 2.8.0, 3.3.2 and 4.3.1, highspy 1.16, the CBC 2.10.3 PuLP 2.8–3 bundle and cbcbox 2.929's):

- PuLP 4 changed what a solve reports: ``LpProblem.solve`` returns an ``LpSolveStats`` and the problem
  keeps no ``status`` / ``sol_status``, where PuLP 2.8–3 set those and return the status code (a time
  limit there reads ``LpStatus == "Optimal"`` with ``sol_status == 2``). So our words (optimal / time
  limit / infeasible / no solution) and the bound are read off the solvers themselves: highspy's model
  status and info, CBC's solution file and log; PuLP is told the result in the form the installed
  release expects (:func:`_report`).
- HiGHS runs in this process and releases the GIL while it solves; its interrupt callbacks
  (simplex, IPM, MIP) stop it once ``is_canceled()`` turns true, or a second after its time
  limit (HiGHS 1.16 overran a 20 s limit by minutes on a 16-row, one-UAV paper model).
- HiGHS 1.16 can hang for good, no callback firing, right after "Restarting search from the
  root node" (the 16-row, one-UAV paper model at a 60 s limit: log silent from 14 s on, still
  running after 12 minutes; with restarts off it stopped at 60 s). Restarts are off for every solve.
- PuLP's HiGHS puts column j of the highspy model for ``problem.variables()[j]`` in every release
  (2.8–3: ``var.index``, 4: ``var.id``, both the position in that list). PuLP 2.8 leaves HiGHS's log on
  with ``msg=False``: ``output_flag`` is switched off as a HiGHS option.
- CBC: PuLP 4 bundles no CBC program (its ``cbc`` extra brings cbcbox's; PuLP 2.8–3 ship one) and its
  CBC wrapper starts the process with no hook to stop it. The CBC class here is a plain ``pulp.LpSolver``
  that runs CBC itself: it writes the model with ``writeMPS``, starts the program with the command line
  PuLP's wrapper uses, polls it, terminates it when ``is_canceled()`` turns true, and reads the solution
  file back. Nothing of PuLP is replaced. Each solve works in its own temporary folder (model, MIP
  start, solution and log files), removed afterwards even when cancelled; the log gives CBC's lower
  bound after a time limit.
- CBC solves minimisations only here: PuLP 3 and 4 write a maximisation's MPS objective with opposite
  signs (4 negates it, 3 leaves ``-max`` to its wrapper) and neither CBC reads an OBJSENSE section.
  Every model of the plugin minimises.
- Variables with a value (``setInitialValue``) are a MIP start: handed to highspy with
  ``setSolution`` (PuLP 2.8–3's HiGHS has no warm start), to CBC as its ``-mips`` file.
- HiGHS's MIP callbacks carry the incumbent's objective and the dual bound; an optional
  ``on_progress(best, bound)`` hears them while the solve runs (objective units; ``best`` is
  inf before the first incumbent).
- The first ``highspy.Highs()`` of a process prints a banner on C-level stdout, which breaks
  ``qgis_process --json``: :func:`silence_highs_banner` swallows it.
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess  # nosec B404
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from math import isfinite
from types import ModuleType
from typing import Any

import numpy as np
import pulp

from ..errors import PlanningError, SolveCancelled
from ..i18n import tr
from .instance import INFEASIBLE, NO_SOLUTION, OPTIMAL, TIME_LIMIT

highspy: ModuleType | None
try:
    import highspy
except ImportError:  # keep no exception object: its traceback would pin the importing frame
    highspy = None

ProgressHook = Callable[[float, float], None]
"""``on_progress(best objective so far, proven bound)`` while a MIP solve runs."""

_WATCH_INTERVAL_S = 0.1
_OVERRUN_S = 1.0
_READ_BACK = 0.5
_MOST_RESERVED = 0.25
"""HiGHS's own time limit ends before the one asked for, by _OVERRUN_S plus _READ_BACK × the time building
the model took (at most _MOST_RESERVED of the limit), and a solve still running when the limit asked for
ends is interrupted from its callbacks: HiGHS has been seen to overrun its limit, and the values are read
back into the model after it, in about a third of the time building took (the strong MILP of a 60-row
instance: 4.1 s to build, 1.4 s to read back; the 60 s pipeline ran 2.1 s over without the reserve)."""
_TERMINATE_GRACE_S = 2.0
_CBC_OVERRUN_S = 1.0
"""Seconds past its time limit after which a CBC run is terminated: CBC 2.10 checks ``-sec`` only
between phases (on the 116-row, 10-UAV paper model it was still in its root LP after 150 s of a 5 s
limit)."""

_PULP_REPORTS_STATS = hasattr(pulp, "LpSolveStats")
"""PuLP 4: a solver's ``actualSolve`` returns ``buildStats(…)``; PuLP 2.8–3: it sets the problem's status."""

_banner_lock = threading.Lock()
_banner_silenced = False


def new_variable(problem: pulp.LpProblem, name: str, low: float | None = None, up: float | None = None,
                 category: str = pulp.LpContinuous):
    """A variable of ``problem``: ``add_variable`` where PuLP has it (3.3 and later; the only way in 4),
    else ``LpVariable`` (2.8)."""
    add = getattr(problem, "add_variable", None)
    if add is not None:
        return add(name, low, up, category)
    return pulp.LpVariable(name, low, up, category)


def weighted_sum(coefficients: dict) -> pulp.LpAffineExpression:
    """Σ coefficient · variable over ``coefficients`` (variable → number): ``from_dict`` in PuLP 4, the
    dictionary constructor before it."""
    from_dict = getattr(pulp.LpAffineExpression, "from_dict", None)
    return from_dict(coefficients) if from_dict is not None else pulp.LpAffineExpression(coefficients)


def silence_highs_banner() -> None:
    """Create the process's first ``Highs()`` with fd 1 sent to the null device (idempotent)."""
    global _banner_silenced
    if highspy is None:
        return
    with _banner_lock:
        if _banner_silenced:
            return
        sys.stdout.flush()
        try:
            saved = os.dup(1)
        except OSError:  # no stdout at all (e.g. pythonw): nothing to protect
            highspy.Highs()
        else:
            try:
                with open(os.devnull, "w") as sink:
                    os.dup2(sink.fileno(), 1)
                    highspy.Highs()
            finally:
                os.dup2(saved, 1)
                os.close(saved)
        _banner_silenced = True


def _executable(path: str | None) -> str | None:
    """``path`` (a file, or a bare name looked up on the PATH) as an absolute program path when it can
    run, else None."""
    if not path:
        return None
    found = path if os.path.dirname(path) else shutil.which(path)
    if found and os.path.isfile(found) and os.access(found, os.X_OK):
        return os.path.realpath(found)
    return None


def _cbc_path() -> str | None:
    """The CBC program PuLP comes with, else a ``cbc`` on the PATH, else None.

    PuLP 2.8–3 bundle one (``PULP_CBC_CMD.pulp_cbc_path``); PuLP 4's ``COIN_CMD`` finds cbcbox's
    (the ``pulp[cbc]`` extra) or a ``cbc`` on the PATH.
    """
    bundled = _executable(getattr(getattr(pulp, "PULP_CBC_CMD", None), "pulp_cbc_path", None))
    if bundled is not None:
        return bundled
    try:
        default = pulp.COIN_CMD(msg=False).path
    except Exception:  # a broken optional CBC package must not break the plugin: fall back to the PATH
        default = None
    return _executable(default) or _executable("cbc")


def available_solvers() -> list[str]:
    """Which of "highs" and "cbc" can run here, in that order."""
    names = []
    if highspy is not None:
        names.append("highs")
    if _cbc_path() is not None:
        names.append("cbc")
    return names


@dataclass(frozen=True)
class SolveOutcome:
    status: str
    """:data:`OPTIMAL`, :data:`TIME_LIMIT`, :data:`INFEASIBLE` or :data:`NO_SOLUTION`."""
    bound: float | None
    """Best proven lower bound on the (minimised) objective, None when the solver gives none."""


def _report(solver, lp, status: str, has_solution: bool, started: tuple[float, float],
            bound: float | None):
    """What ``actualSolve`` hands back to the installed PuLP for our ``status`` word."""
    if _PULP_REPORTS_STATS:
        codes = pulp.LpSolveStatus
        code = {OPTIMAL: codes.Optimal, INFEASIBLE: codes.Infeasible,
                TIME_LIMIT: codes.TimeLimit}.get(status, codes.NotSolved)
        return solver.buildStats(lp, code, has_solution, start=started, best_bound=bound)
    status_code, solution_code = {
        OPTIMAL: (pulp.LpStatusOptimal, pulp.LpSolutionOptimal),
        TIME_LIMIT: (pulp.LpStatusOptimal, pulp.LpSolutionIntegerFeasible),
        INFEASIBLE: (pulp.LpStatusInfeasible, pulp.LpSolutionInfeasible),
    }.get(status, (pulp.LpStatusNotSolved, pulp.LpSolutionNoSolutionFound))
    lp.assignStatus(status_code, solution_code)
    return status_code


def seconds_left(time_limit_s: float, deadline: float | None) -> float:
    """A solver's time limit cut to what is left before ``deadline`` (``time.monotonic()``), when given."""
    if deadline is None:
        return time_limit_s
    return min(time_limit_s, deadline - time.monotonic())


def _clocks() -> tuple[float, float]:
    """Wall-clock and CPU seconds (children included) now: the start PuLP 4's ``buildStats`` wants."""
    times = os.times()
    return time.time(), times.user + times.system + times.children_user + times.children_system


_HIGHS_STOPPED_EARLY = ("kTimeLimit", "kInterrupt", "kIterationLimit", "kSolutionLimit", "kMemoryLimit",
                        "kObjectiveBound", "kObjectiveTarget")
"""highspy model statuses of a solve stopped before its proof: a time limit when it has an incumbent."""


def _highspy() -> ModuleType:
    """highspy, which every HiGHS solve has: :func:`make_solver` builds those only when it imports."""
    if highspy is None:
        raise RuntimeError("highspy is not installed")
    return highspy


def highs_status(model_status, has_incumbent: bool) -> str:
    """Our status word for a highspy ``HighsModelStatus`` and whether HiGHS holds a feasible solution."""
    statuses = _highspy().HighsModelStatus
    if model_status in (statuses.kInfeasible, statuses.kUnboundedOrInfeasible):
        return INFEASIBLE
    if not has_incumbent:
        return NO_SOLUTION
    if model_status == statuses.kOptimal:
        return OPTIMAL
    stopped_early = [getattr(statuses, name) for name in _HIGHS_STOPPED_EARLY if hasattr(statuses, name)]
    return TIME_LIMIT if model_status in stopped_early else NO_SOLUTION


class _CancellableHighs(pulp.HiGHS):
    """PuLP's in-process HiGHS, stopped by its interrupt callbacks when ``is_canceled()``."""

    label = "HiGHS"

    def __init__(self, is_canceled: Callable[[], bool], time_limit_s: float, mip_gap: float,
                 on_progress: ProgressHook | None = None, presolve: bool = True,
                 deadline: float | None = None):
        options: dict[str, Any] = {"output_flag": False}
        if not presolve:
            options["presolve"] = "off"
        super().__init__(mip=True, msg=False, timeLimit=time_limit_s, gapRel=mip_gap, **options)
        self.is_canceled = is_canceled
        self.on_progress = on_progress
        self.deadline = deadline
        self.build_s = 0.0
        """Seconds the last model took to build (part of what reading its values back will take)."""

    def buildSolverModel(self, lp):
        started = time.monotonic()
        super().buildSolverModel(lp)
        self.build_s = time.monotonic() - started
        start = [(column, float(v.varValue)) for column, v in enumerate(lp.variables())
                 if v.varValue is not None]
        if start:  # hand the values to highspy as a MIP start (PuLP 2.8–3's HiGHS has no warm start)
            index, value = zip(*start)
            lp.solverModel.setSolution(len(start), np.array(index, dtype=np.int32),
                                       np.array(value, dtype=float))

    def callSolver(self, lp, *args, **kwargs):  # PuLP 4 passes keywords (changes=…) that we need not
        model = lp.solverModel
        model.setOptionValue("mip_allow_restart", False)   # see the module docstring
        left = max(seconds_left(self.timeLimit, self.deadline), 0.01)   # what building the model left
        reserve = min(_OVERRUN_S + _READ_BACK * self.build_s, _MOST_RESERVED * left)
        model.setOptionValue("time_limit", float(max(left - reserve, 0.01)))
        deadline = time.monotonic() + left

        def stop_if_canceled(event):  # the deadline too: HiGHS has been seen to overrun its time limit
            if self.is_canceled() or time.monotonic() > deadline:
                event.interrupt()

        for hook in (model.cbSimplexInterrupt, model.cbIpmInterrupt, model.cbMipInterrupt):
            hook.subscribe(stop_if_canceled)
        on_progress = self.on_progress
        if on_progress is not None:
            last: list[tuple[float, float] | None] = [None]

            def tell(event):
                figures = (event.data_out.mip_primal_bound, event.data_out.mip_dual_bound)
                if figures != last[0]:
                    last[0] = figures
                    on_progress(*figures)

            model.cbMipInterrupt.subscribe(tell)
            model.cbMipImprovingSolution.subscribe(tell)
        model.run()

    def findSolutionValues(self, lp, *args, **kwargs):
        try:
            return super().findSolutionValues(lp, *args, **kwargs)
        except KeyError:  # a status PuLP 2.8–3 do not map (interrupt, memory or solution limit …)
            return pulp.LpStatusNotSolved, pulp.LpSolutionNoSolutionFound   # ours: see outcome()

    def outcome(self, lp) -> tuple[str, float | None]:
        """Our status word and HiGHS's dual bound (None when not finite), read off highspy."""
        model = lp.solverModel
        info = model.getInfo()
        feasible = info.primal_solution_status == _highspy().SolutionStatus.kSolutionStatusFeasible
        bound = info.mip_dual_bound
        return highs_status(model.getModelStatus(), feasible), (bound if isfinite(bound) else None)


def cbc_status(first_line: str) -> tuple[str, bool]:
    """Our status word for the first line of a CBC solution file, and whether a solution follows.

    CBC writes e.g. "Optimal - objective value 6", "Optimal (within gap tolerance) - …",
    "Infeasible - …", "Integer infeasible - …", "Stopped on time - objective value -1234" (its
    incumbent) or "Stopped on time (no integer solution - continuous used) - …".
    """
    line = first_line.strip()
    if line.startswith("Optimal"):
        return OPTIMAL, True
    if line.startswith(("Infeasible", "Integer infeasible")):
        return INFEASIBLE, False
    if line.startswith("Stopped") and "objective value" in line and "no integer solution" not in line:
        return TIME_LIMIT, True
    return NO_SOLUTION, False


if sys.platform == "win32":
    _NO_CONSOLE_WINDOW = subprocess.CREATE_NO_WINDOW
    """Keeps a console window from flashing up when QGIS (a GUI program) starts CBC."""
else:
    _NO_CONSOLE_WINDOW = 0

_CBC_LOWER_BOUND = re.compile(r"^Lower bound:\s*(\S+)", re.MULTILINE)
_MODEL, _START, _SOLUTION, _LOG = "model.mps", "start.mst", "solution.txt", "cbc.log"


class _CancellableCbc(pulp.LpSolver):
    """CBC as a child process that this class starts, polls and terminates when ``is_canceled()``."""

    label = "CBC"
    name = "uavcoverage_CBC"   # not PuLP's "COIN_CMD": PuLP 4 would read the log it does not know of

    def __init__(self, is_canceled: Callable[[], bool], time_limit_s: float, mip_gap: float, path: str,
                 presolve: bool = True, deadline: float | None = None):
        super().__init__(mip=True, msg=False, timeLimit=time_limit_s)
        self.path, self.mip_gap, self.presolve = path, mip_gap, presolve
        self.is_canceled, self.deadline = is_canceled, deadline
        self._outcome: tuple[str, float | None] = (NO_SOLUTION, None)

    def available(self) -> bool:
        return _executable(self.path) is not None

    def actualSolve(self, lp, **kwargs):
        if lp.sense != pulp.LpMinimize:
            raise ValueError("the CBC backend solves minimisations only (see the module docstring)")
        started = _clocks()
        self._outcome = (NO_SOLUTION, None)
        workdir = tempfile.mkdtemp(prefix="uavcoverage-cbc-")
        try:
            status, has_solution, bound = self._run(lp, workdir)
        finally:
            shutil.rmtree(workdir, ignore_errors=True)
        self._outcome = (status, bound)
        return _report(self, lp, status, has_solution, started, bound)

    def _command(self, with_start: bool, time_limit_s: float) -> list[str]:
        """CBC's arguments, as PuLP's own wrapper writes them, for the files of :meth:`_run`."""
        arguments = [self.path, _MODEL]
        if with_start:
            arguments += ["-mips", _START]
        arguments += ["-sec", f"{time_limit_s:.3f}", "-timeMode", "elapsed", "-ratio", str(self.mip_gap)]
        if not self.presolve:
            arguments += ["-presolve", "off"]
        return [*arguments, "-solve", "-printingOptions", "all", "-solution", _SOLUTION]

    def _run(self, lp, workdir: str) -> tuple[str, bool, float | None]:
        lp.writeMPS(os.path.join(workdir, _MODEL))
        variables = lp.variables()
        with_start = any(v.varValue is not None for v in variables)
        if with_start:
            _write_start(os.path.join(workdir, _START), variables)
        left = seconds_left(self.timeLimit, self.deadline)   # writing the files took some of the limit
        if left <= 0:
            return NO_SOLUTION, False, None
        stop_at = time.monotonic() + left + _CBC_OVERRUN_S
        returncode = self._wait(self._command(with_start, left), workdir, stop_at)
        if returncode is None:  # cancelled (solve() raises SolveCancelled) or terminated past its limit
            return NO_SOLUTION, False, None
        solution = os.path.join(workdir, _SOLUTION)
        if returncode != 0 or not os.path.isfile(solution):
            raise pulp.PulpSolverError(f"CBC stopped with exit code {returncode} and no solution file")
        status, has_solution, values = _read_solution(solution, _mps_row_count(os.path.join(workdir, _MODEL)))
        if has_solution:
            lp.assignVarsVals(values)
        bound = _read_lower_bound(os.path.join(workdir, _LOG))
        if bound is None and status == OPTIMAL:
            bound = pulp.value(lp.objective)
        return status, has_solution, bound

    def _wait(self, command: list[str], workdir: str, stop_at: float) -> int | None:
        """Run CBC in ``workdir`` to its end (its exit code), or until ``is_canceled()`` or past
        ``stop_at`` (``time.monotonic()``; CBC may overrun its ``-sec``), then terminate it (None)."""
        # bandit B404/B603, on purpose: a fixed argument list, no shell (the CBC that PuLP or the PATH
        # gives, our own file names, numbers).
        with open(os.path.join(workdir, _LOG), "w") as log:
            process = subprocess.Popen(command, cwd=workdir, stdin=subprocess.DEVNULL,  # nosec B603
                                       stdout=log, stderr=subprocess.STDOUT, creationflags=_NO_CONSOLE_WINDOW)
        try:
            while True:
                try:
                    return process.wait(_WATCH_INTERVAL_S)
                except subprocess.TimeoutExpired:
                    if self.is_canceled() or time.monotonic() > stop_at:
                        _terminate(process)
                        return None
        finally:
            if process.poll() is None:  # an exception (KeyboardInterrupt …): leave no cbc behind
                _terminate(process)

    def outcome(self, lp) -> tuple[str, float | None]:
        """Our status word and CBC's lower bound (from its log; the objective when optimal)."""
        return self._outcome


def _terminate(process: subprocess.Popen) -> None:
    process.terminate()
    try:
        process.wait(_TERMINATE_GRACE_S)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait()


def _write_start(path: str, variables) -> None:
    """A CBC MIP-start file (the solution-file layout CBC reads back by name): unset values are 0."""
    with open(path, "w", encoding="utf-8") as start:
        start.write("Stopped on time - objective value 0\n")
        for index, variable in enumerate(variables):
            value = float(variable.varValue) if variable.varValue is not None else 0.0
            start.write(f"{index:>7} {variable.name} {value!r:>15} {0:>23}\n")


def _mps_row_count(path: str) -> int:
    """The constraints in an MPS file: the rows of its ROWS section but the objective (N)."""
    rows, in_rows = 0, False
    with open(path, encoding="utf-8", errors="replace") as model:
        for line in model:
            if not line[:1].isspace():          # a section header (or a comment) starts in column 1
                if in_rows and not line.startswith("*"):
                    break
                in_rows = in_rows or line.startswith("ROWS")
            elif in_rows and line.split()[:1] != ["N"]:
                rows += 1
    return rows


def _read_solution(path: str, row_count: int) -> tuple[str, bool, dict[str, float]]:
    """Status word, whether there is a solution, and the column values of a CBC solution file.

    With ``-printingOptions all`` CBC lists the ``row_count`` rows first, then the columns, each line
    "index name value reduced-cost", flagged "**" when infeasible. Only the first listing is read.
    """
    values: dict[str, float] = {}
    with open(path, encoding="utf-8", errors="replace") as solution:
        status, has_solution = cbc_status(solution.readline())
        for number, line in enumerate(solution):
            fields = line.split()
            if fields[:1] == ["**"]:
                fields = fields[1:]
            if len(fields) < 3 or not fields[0].isdigit():
                break
            if number >= row_count:
                values[fields[1]] = float(fields[2])
    return status, has_solution, values


def _read_lower_bound(log_path: str) -> float | None:
    try:
        with open(log_path, encoding="utf-8", errors="replace") as log:
            found = _CBC_LOWER_BOUND.findall(log.read())
    except OSError:
        return None
    try:
        bound = float(found[-1]) if found else None
    except ValueError:
        return None
    return bound if bound is not None and isfinite(bound) else None


def make_solver(name: str, time_limit_s: float, mip_gap: float, is_canceled: Callable[[], bool],
                on_progress: ProgressHook | None = None, presolve: bool = True,
                deadline: float | None = None):
    """A PuLP solver for ``name`` ("highs" or "cbc"), silent, stopped by ``is_canceled()``.

    ``presolve=False`` skips the solver's presolve (on a set-partitioning model with tens of
    thousands of columns HiGHS 1.16 spent 13 s in presolve and 0.6 s solving).

    ``on_progress`` hears the incumbent and the bound as they improve (HiGHS only: CBC runs
    as a separate program and says nothing until it ends).

    ``time_limit_s`` is the solver's wall-clock limit, ``mip_gap`` the relative gap at which
    it may stop. ``deadline`` (``time.monotonic()``), when given, cuts the limit to what is left of
    it when the solver starts (after the model was built and handed over), and CBC is terminated
    soon after it (it can overrun ``-sec`` by minutes). Unknown or missing solvers raise
    :class:`PlanningError` naming SOLVER.
    """
    if not isfinite(time_limit_s) or time_limit_s <= 0:
        raise PlanningError(tr("TIME_LIMIT must be more than 0 seconds."), "TIME_LIMIT")
    if not isfinite(mip_gap) or not 0 <= mip_gap < 1:
        raise PlanningError(tr("MIP_GAP must be from 0 to less than 100 %."), "MIP_GAP")
    key = name.strip().lower()
    if key == "highs":
        if highspy is None:
            raise PlanningError(
                tr("The HiGHS solver is not installed: install the Python package highspy "
                   "(pip install highspy), or choose the cbc SOLVER."), "SOLVER")
        silence_highs_banner()
        return _CancellableHighs(is_canceled, time_limit_s, mip_gap, on_progress, presolve, deadline)
    if key == "cbc":
        path = _cbc_path()
        if path is None:
            raise PlanningError(
                tr("The CBC solver was not found: install your distribution's CBC (Debian and Ubuntu: apt "
                   "install coinor-cbc) or PuLP's (pip install \"pulp[cbc]\" from PuLP 4 on; PuLP 3 bundles "
                   "it), or choose the highs SOLVER."), "SOLVER")
        return _CancellableCbc(is_canceled, time_limit_s, mip_gap, path, presolve, deadline)
    raise PlanningError(
        tr('Unknown SOLVER "{name}": choose highs or cbc.').format(name=name), "SOLVER")


def solve(problem: pulp.LpProblem, solver) -> SolveOutcome:
    """Run ``solver`` (from :func:`make_solver`) on ``problem`` and say what came out.

    Raises :class:`SolveCancelled` when the solver's ``is_canceled()`` is true before or
    after the run (whatever status the interrupted solver claims).
    """
    if solver.is_canceled():
        raise SolveCancelled()
    try:
        problem.solve(solver)
    except pulp.PulpSolverError as error:
        if solver.is_canceled():
            raise SolveCancelled() from None
        raise PlanningError(
            tr("The {solver} solver failed ({error}); try the other SOLVER.").format(
                solver=solver.label, error=error), "SOLVER") from None
    if solver.is_canceled():
        raise SolveCancelled()
    status, bound = solver.outcome(problem)
    return SolveOutcome(status, bound if status in (OPTIMAL, TIME_LIMIT) else None)
