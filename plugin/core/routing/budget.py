"""The time budget of one planning run: every share, cap and tolerance of :mod:`.pipeline`, of the
models it builds and of the planner's balancing rounds, named together, and the :class:`Deadline`
that hands the time out.

Shares are of the whole time limit unless said "of the time left". Pure Python: no pulp.
"""
from __future__ import annotations

import time
from math import inf

QUICK_SHARE = 0.02
QUICK_MAX_S = 0.3
"""First set partitioning, against the heuristic's first plan: the small instances it proves take
milliseconds, the others would spend it all listing tours in vain."""
HEURISTIC_SHARE = 0.15
HEURISTIC_MAX_S = 4.0
"""The heuristic's local search: long enough to find a good plan, capped so that its best plan is
known within 5 s at any limit."""
PARTITION_SHARE = 0.4
PARTITION_MAX_S = 5.0
"""Listing the tours that could beat the heuristic plan (:mod:`.set_partition`): a listing that
needs more grows beyond memory anyway."""
REGION_SHARE = 0.5
"""Of the time left: re-solving the latest UAV's region (:mod:`.region_search`) before the MILP;
the MILP still gets at least the other half, as it alone can prove."""
SEARCH_SHARE = 0.5
"""Of the time left after that: the local search from the best plan until it stops gaining, before
the MILP; instances too large for the MILP, or whose MILP would not get its least time
(:data:`MILP_SECONDS_PER_LEG`) after the search, give the search all of the time left."""
SEARCH_MARGIN_S = 0.05
"""The local search stops this early: its last step and the answer must still end within the limit."""
MILP_MIN_S = 0.05
"""With no more time left the MILP is not built: HiGHS would stop before its presolve ends."""
MILP_SECONDS_PER_LEG = 6e-4
"""Least time, per leg binary, the strong MILP must have left to be worth starting: what it takes before
HiGHS can stop. On the turn-aware tri-60 (58 560 legs, 830 k nonzeros, this 2-core machine) building took
3.0 s, presolve 5.2 s and the root node's analytic centre 24.1 s (an IPM that neither HiGHS's time limit
nor its callbacks stop): 5.5e-4 s per leg; rect-40 of the bench, 4.1e-4. Started with less left, the MILP
found no plan and only overran the limit (a 60 s pipeline ended at 65.7 s)."""
MAX_LEGS = 60_000
"""Largest number of leg binaries handed to the MILP (M·R·(R − 1)·2 with eqs. 13–14): a larger model
would not even be built, let alone solved, in a useful time."""
TOLERANCE = 1e-9
"""Relative slack of comparisons between sums of leg times (battery fits, plan meets bound, gap is
0): far above their rounding error, far below any difference a plan can make."""
SUM_TOLERANCE = 1e-7
"""Relative margin by which a sum of landing times must fall to count as lower (looser than
:data:`TOLERANCE`: a sum carries the rounding of every route in it)."""
ROUNDING = 1e-12
"""Relative slack of a cap on one sum of leg times: the same sum added in another order may differ in its
last bits, and must still fit."""
REGION_STEP_MAX_S = 1.0
"""At most this long for one region re-solve (:mod:`.region_search`), so many regions get their turn."""
BINARY_ON = 0.5
"""A binary the solver returns above this is 1: its values are within its own tolerance of 0 or 1."""

FIRST_ROUND_SHARE = 0.7
"""Of the time left: the first round of the planner's iterative balancing (§3.2), which fixes the
mission time; the later rounds only balance the routes below it."""
LATER_ROUND_SHARE = 0.5
"""Of the time left: each later balancing round, so that every later UAV still gets a round."""
POLISH_SHARE = 0.25
"""Of the time left: re-solving one UAV's own rows alone after balancing (its route made optimal)."""
MIN_ROUND_S = 0.05
"""No balancing round gets less: below it the solvers would stop before their first plan."""
ROUND_WORSE = 1e-6
"""Relative margin by which a later round's plan must be slower than the last to be refused (rounding
of sums of leg times, not a real difference)."""


class Deadline:
    """The wall-clock end of a solve, ``time_limit_s`` from now, and the shares of it each stage gets."""

    def __init__(self, time_limit_s: float):
        self.time_limit_s = time_limit_s
        self.started = time.monotonic()

    def remaining(self) -> float:
        """Seconds left (negative once past the end)."""
        return self.time_limit_s - (time.monotonic() - self.started)

    def expired(self, margin_s: float = 0.0) -> bool:
        """No more than ``margin_s`` seconds left."""
        return self.remaining() <= margin_s

    def share(self, fraction: float, cap_s: float = inf) -> float:
        """Seconds: ``fraction`` of the whole time limit, at most ``cap_s``."""
        return min(fraction * self.time_limit_s, cap_s)

    def share_of_rest(self, fraction: float) -> float:
        """Seconds: ``fraction`` of the time left."""
        return fraction * self.remaining()

    @staticmethod
    def at(seconds: float) -> float:
        """The :func:`time.monotonic` instant ``seconds`` from now (the deadlines of the stages' solvers)."""
        return time.monotonic() + seconds


SEED_SHARE = 0.3
"""Share of the limit a plan of sorties gives the paper's plan (one sortie per UAV) it starts from."""
