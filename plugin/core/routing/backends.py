"""The MILP solvers behind PuLP: HiGHS in-process and CBC as a subprocess, both cancellable.

Facts this module relies on (pulp 3.3.2, highspy 1.16):

- After a time limit (or an interrupt) pulp reports ``LpStatus == "Optimal"`` with
  ``prob.sol_status == 2`` (integer-feasible, not proven); a proven optimum has
  ``sol_status == 1``. :func:`solve` maps this to our own status words.
- HiGHS runs in this process and releases the GIL while it solves; its interrupt callbacks
  (simplex, IPM, MIP) stop it once ``is_canceled()`` turns true, or a second after its time
  limit (HiGHS 1.16 overran a 20 s limit by minutes on a 16-row, one-UAV paper model).
- HiGHS 1.16 can hang for good, no callback firing, right after "Restarting search from the
  root node" (the 16-row, one-UAV paper model at a 60 s limit: log silent from 14 s on, still
  running after 12 minutes; with restarts off it stopped at 60 s). Restarts are off for every solve.
- CBC runs as a child process that pulp starts and waits for, with no hook to stop it.
  Inside pulp's CBC wrapper the ``subprocess`` module is replaced, once, by a stand-in that
  hands the started process to the solve running in the same thread; a watcher thread then
  terminates it when ``is_canceled()`` turns true, and the solve never leaves a ``cbc`` behind.
- Variables with a value (``setInitialValue``) are a MIP start: handed to highspy with
  ``setSolution`` (pulp's HiGHS ignores ``warmStart``), to CBC as its ``-mips`` file.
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
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from math import isfinite
from types import ModuleType

import numpy as np
import pulp
from pulp.apis import coin_api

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
"""Seconds past its time limit after which a HiGHS solve is interrupted from its callbacks."""
_TERMINATE_GRACE_S = 2.0

_banner_lock = threading.Lock()
_banner_silenced = False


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


def _cbc_path() -> str | None:
    """The CBC program bundled with pulp, else a ``cbc`` on the PATH, else None."""
    bundled_solver = getattr(pulp, "PULP_CBC_CMD", None)
    bundled = getattr(bundled_solver, "pulp_cbc_path", None)
    if bundled and os.path.isfile(bundled) and os.access(bundled, os.X_OK):
        return os.path.realpath(bundled)
    return shutil.which("cbc")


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


class _CancellableHighs(pulp.HiGHS):
    """pulp's in-process HiGHS, stopped by its interrupt callbacks when ``is_canceled()``."""

    label = "HiGHS"

    def __init__(self, is_canceled: Callable[[], bool], time_limit_s: float, mip_gap: float,
                 on_progress: ProgressHook | None = None, presolve: bool = True):
        options = {} if presolve else {"presolve": "off"}
        super().__init__(mip=True, msg=False, timeLimit=time_limit_s, gapRel=mip_gap, **options)
        self.is_canceled = is_canceled
        self.on_progress = on_progress

    def buildSolverModel(self, lp):
        super().buildSolverModel(lp)
        start = [(v.index, float(v.varValue)) for v in lp.variables() if v.varValue is not None]
        if start:  # pulp's HiGHS has no warm start: hand the values to highspy as a MIP start
            index, value = zip(*start)
            lp.solverModel.setSolution(len(start), np.array(index, dtype=np.int32),
                                       np.array(value, dtype=float))

    def callSolver(self, lp):
        model = lp.solverModel
        model.setOptionValue("mip_allow_restart", False)   # see the module docstring

        deadline = time.monotonic() + self.timeLimit + _OVERRUN_S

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

    def findSolutionValues(self, lp):
        try:
            return super().findSolutionValues(lp)
        except KeyError:  # a status pulp 3.3.2 does not map (memory or solution limit …)
            if self.has_incumbent(lp):
                return pulp.LpStatusOptimal, pulp.LpSolutionIntegerFeasible
            return pulp.LpStatusNotSolved, pulp.LpSolutionNoSolutionFound

    def has_incumbent(self, lp) -> bool:
        assert highspy is not None  # make_solver builds this class only when highspy imports
        feasible = highspy.SolutionStatus.kSolutionStatusFeasible
        return lp.solverModel.getInfo().primal_solution_status == feasible

    def best_bound(self, lp) -> float | None:
        bound = lp.solverModel.getInfo().mip_dual_bound
        return bound if isfinite(bound) else None


class _ThreadSpawnHook(threading.local):
    on_spawn: Callable[[subprocess.Popen], None] | None = None


_spawn_hook = _ThreadSpawnHook()
_install_lock = threading.Lock()


class _ObservedSubprocess:
    """Stands in for ``subprocess`` inside pulp's coin_api: reports each ``Popen`` to the
    solve running in the calling thread (threads without a solve see plain ``subprocess``)."""

    def __getattr__(self, name):
        return getattr(subprocess, name)

    @staticmethod
    def Popen(*args, **kwargs):
        process = subprocess.Popen(*args, **kwargs)
        if _spawn_hook.on_spawn is not None:
            _spawn_hook.on_spawn(process)
        return process


def _observe_cbc_processes() -> None:
    with _install_lock:
        if not isinstance(coin_api.subprocess, _ObservedSubprocess):
            coin_api.subprocess = _ObservedSubprocess()


def _terminate(process: subprocess.Popen) -> None:
    process.terminate()
    try:
        process.wait(_TERMINATE_GRACE_S)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait()


def _watch(process: subprocess.Popen, is_canceled: Callable[[], bool]) -> None:
    while process.poll() is None:
        if is_canceled():
            _terminate(process)
            return
        time.sleep(_WATCH_INTERVAL_S)


_CBC_LOWER_BOUND = re.compile(r"^Lower bound:\s*(\S+)", re.MULTILINE)


class _CancellableCbc(pulp.COIN_CMD):
    """CBC as a child process, terminated by a watcher thread when ``is_canceled()``.

    Each solve works in its own temporary folder (model, solution and log files), removed
    afterwards even when cancelled; the log gives CBC's lower bound after a time limit.
    """

    label = "CBC"

    def __init__(self, is_canceled: Callable[[], bool], time_limit_s: float, mip_gap: float, path: str,
                 presolve: bool = True):
        super().__init__(mip=True, msg=False, timeLimit=time_limit_s, gapRel=mip_gap, path=path,
                         presolve=None if presolve else False)
        self.is_canceled = is_canceled
        self._log_bound: float | None = None

    def actualSolve(self, lp, **kwargs):
        _observe_cbc_processes()
        started: list[subprocess.Popen] = []

        def on_spawn(process: subprocess.Popen) -> None:
            started.append(process)
            threading.Thread(target=_watch, args=(process, self.is_canceled), daemon=True).start()

        workdir = tempfile.mkdtemp(prefix="uavcoverage-cbc-")
        log_path = os.path.join(workdir, "cbc.log")
        self.tmpDir = workdir
        self.optionsDict["logPath"] = log_path
        self.optionsDict["warmStart"] = any(v.varValue is not None for v in lp.variables())
        self._log_bound = None
        _spawn_hook.on_spawn = on_spawn
        try:
            return super().actualSolve(lp, **kwargs)
        finally:
            _spawn_hook.on_spawn = None
            for process in started:
                if process.poll() is None:
                    _terminate(process)
            self._log_bound = _read_lower_bound(log_path)
            shutil.rmtree(workdir, ignore_errors=True)

    def has_incumbent(self, lp) -> bool:
        return lp.sol_status in (pulp.LpSolutionOptimal, pulp.LpSolutionIntegerFeasible)

    def best_bound(self, lp) -> float | None:
        if self._log_bound is not None:
            return self._log_bound
        if lp.sol_status == pulp.LpSolutionOptimal:
            return pulp.value(lp.objective)
        return None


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
                on_progress: ProgressHook | None = None, presolve: bool = True):
    """A pulp solver for ``name`` ("highs" or "cbc"), silent, stopped by ``is_canceled()``.

    ``presolve=False`` skips the solver's presolve (on a set-partitioning model with tens of
    thousands of columns HiGHS 1.16 spent 13 s in presolve and 0.6 s solving).

    ``on_progress`` hears the incumbent and the bound as they improve (HiGHS only: CBC runs
    as a separate program and says nothing until it ends).

    ``time_limit_s`` is the solver's wall-clock limit, ``mip_gap`` the relative gap at which
    it may stop. Unknown or missing solvers raise :class:`PlanningError` naming SOLVER.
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
        return _CancellableHighs(is_canceled, time_limit_s, mip_gap, on_progress, presolve)
    if key == "cbc":
        path = _cbc_path()
        if path is None:
            raise PlanningError(
                tr("The CBC solver was not found: install PuLP with its bundled CBC (pip install pulp) "
                   "or put a cbc program on the PATH, or choose the highs SOLVER."), "SOLVER")
        return _CancellableCbc(is_canceled, time_limit_s, mip_gap, path, presolve)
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
    status = _status(problem, solver)
    bound = solver.best_bound(problem) if status in (OPTIMAL, TIME_LIMIT) else None
    return SolveOutcome(status, bound)


def _status(problem: pulp.LpProblem, solver) -> str:
    if problem.status == pulp.LpStatusInfeasible:
        return INFEASIBLE
    if not solver.has_incumbent(problem):
        return NO_SOLUTION
    if problem.sol_status == pulp.LpSolutionOptimal:
        return OPTIMAL
    if problem.sol_status == pulp.LpSolutionIntegerFeasible:
        return TIME_LIMIT
    return NO_SOLUTION
