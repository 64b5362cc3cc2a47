"""The routing data model of §3.1–3.2, shared by every solver: what a solve is given and what it returns.

Pure Python and numpy, no pulp: the heuristic, the bounds and the Held–Karp tours build on it without
the MILP back-ends. Nodes use the 0-based numbering of :mod:`.graph` (0 = base, row r: start 2r − 1,
end 2r); UAV slots are 0-based, slot k − 1 being the paper's UAV k.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..units import relative_gap
from .graph import BASE_NODE, end_node, path_time, row_count, start_node

OPTIMAL = "optimal"
TIME_LIMIT = "time limit"
INFEASIBLE = "infeasible"
NO_SOLUTION = "no solution"
"""The statuses of a :class:`RoutingResult` (and of a plan): proven optimal, stopped by the time limit
with a plan, proven infeasible, stopped without a plan."""

OBJECTIVES = ("minmax", "minmax+count", "minmax+mean")
DEFAULT_RHO = 0.01
"""Weight of the second term of the §3.2 heuristic objectives: seconds per launched UAV for
``V + ρ·m``, a plain factor for ``V + ρ·mean(T_k)`` (small: V stays the main aim)."""


@dataclass(frozen=True)
class RoutingInstance:
    times: np.ndarray
    """(M, N, N) seconds: travel time of UAV k from node i to node j, C_ij / V_ij^k."""
    setup_delays: np.ndarray
    """(M,) seconds: d_k when UAV k is launched, t_s·ceil(k/O) (eq. 7), plus its landing offset o_k when
    ``landing_offsets`` are given (eq. 53): every solver times slot k's tour from here."""
    batteries: np.ndarray
    """(M,) seconds: L_k (eq. 8)."""
    avoid_diagonals: bool = True
    """Add eqs. 13–14 (legs between rows join ends on the same side of the area)."""
    uav_count: int | None = None
    """Force m (eq. 15) to this value; None lets the model choose m ≤ M."""
    enforce_row_traversal: bool = True
    """Eq. 12; False only to show what the model does without it (Fig. 6a)."""
    landing_offsets: np.ndarray | None = None
    """(M,) seconds: o_k, the landing slot reserved for slot k (:mod:`.landing`, eq. 53), already in
    ``setup_delays``; None: no landing spacing (the paper)."""
    landing_interval_s: float = 0.0
    """Δ_A: least time between two landings (``LANDING_INTERVAL``), which the bounds count (eq. 54)."""

    def __post_init__(self):
        times = np.asarray(self.times, dtype=float)
        if times.ndim != 3 or times.shape[1] != times.shape[2]:
            raise ValueError(f"times must be (M, N, N), got shape {times.shape}")
        row_count(times.shape[1])
        slots = times.shape[0]
        if np.shape(self.setup_delays) != (slots,) or np.shape(self.batteries) != (slots,):
            raise ValueError("setup_delays and batteries need one value per UAV slot of times")
        if self.landing_offsets is not None and np.shape(self.landing_offsets) != (slots,):
            raise ValueError("landing_offsets need one value per UAV slot of times")
        if self.uav_count is not None and not 1 <= self.uav_count <= slots:
            raise ValueError(f"uav_count must be 1 … {slots}, got {self.uav_count}")

    @property
    def slot_count(self) -> int:
        """M: the UAV slots of the model."""
        return int(np.shape(self.times)[0])

    @property
    def node_count(self) -> int:
        """N = 2R + 1."""
        return int(np.shape(self.times)[1])

    @property
    def spaced(self) -> bool:
        """The routing plans with landing slots: its delays hold the offsets of eq. 53, so a proof about
        this instance's own delays (an exact optimum, a MILP bound) is not one about the spaced mission."""
        return self.landing_offsets is not None and self.landing_interval_s > 0

    @property
    def takeoff_delays(self) -> np.ndarray:
        """(M,) seconds: d_k itself, the setup delay without the landing offset: what the bounds use."""
        delays = np.asarray(self.setup_delays, dtype=float)
        return delays if self.landing_offsets is None else delays - np.asarray(self.landing_offsets)

    def restricted(self, slots: list[int], positions: list[int],
                   uav_count: int | None = None) -> tuple[RoutingInstance, list[int]]:
        """The instance of these UAV slots and the rows at these 1-based positions only, and the
        node of this instance behind each of its nodes (base first, then each row's start, end)."""
        nodes = [BASE_NODE] + [node for p in positions for node in (start_node(p), end_node(p))]
        times = np.asarray(self.times)[np.ix_(slots, nodes, nodes)]
        offsets = None if self.landing_offsets is None else np.asarray(self.landing_offsets)[slots]
        return RoutingInstance(times, np.asarray(self.setup_delays)[slots], np.asarray(self.batteries)[slots],
                               self.avoid_diagonals, uav_count, self.enforce_row_traversal, offsets,
                               self.landing_interval_s), nodes

    def same_times_as(self) -> list[int]:
        """For each slot, the first slot with the same travel times (UAVs of one type)."""
        times = np.asarray(self.times)
        return [next(j for j in range(k + 1) if np.array_equal(times[j], times[k]))
                for k in range(self.slot_count)]

    def interchangeable_batches(self) -> list[list[int]]:
        """Runs of consecutive slots with the same travel times, battery and setup delay: UAVs
        of one type launched in one operator batch, whose routes any plan may swap."""
        leader = self.same_times_as()
        batches: list[list[int]] = []
        for k in range(self.slot_count):
            last = batches[-1][-1] if batches else None
            if last is not None and leader[k] == leader[last] and self.batteries[k] == self.batteries[last] \
                    and self.setup_delays[k] == self.setup_delays[last]:
                batches[-1].append(k)
            else:
                batches.append([k])
        return batches

    def land_time(self, slot: int, tour: tuple[int, ...]) -> float:
        """T_k of eq. 6 for ``tour`` flown by ``slot``: setup delay plus flight; 0 if not launched."""
        if not tour:
            return 0.0
        return float(self.setup_delays[slot]) + path_time(np.asarray(self.times[slot]), tour)

    def mission_time(self, tours) -> float:
        """V of eq. 5: the latest landing of one tour per slot (a sequence, or a dict by slot)."""
        items = tours.items() if isinstance(tours, dict) else enumerate(tours)
        return max(self.land_time(k, tour) for k, tour in items)


@dataclass(frozen=True)
class RoutingResult:
    tours: tuple[tuple[int, ...], ...]
    """Per slot k: node indices base → … → base, () if UAV k is not launched."""
    objective_s: float | None
    """Mission time V of these tours (max_k T_k), whatever the objective; None without tours."""
    lower_bound_s: float | None
    """Proven lower bound on V, None when the solver gave none."""
    status: str
    """:data:`OPTIMAL`, :data:`TIME_LIMIT`, :data:`INFEASIBLE` or :data:`NO_SOLUTION`."""

    @property
    def gap(self) -> float | None:
        """(V − lower bound) / V, None without a plan or a bound."""
        return relative_gap(self.objective_s, self.lower_bound_s)
