"""Landing slots: how the routing plans for ``LANDING_INTERVAL`` and how its bounds count it (eqs. 53–55).

Notation of :mod:`.bounds`: slot k (0-based, the (k + 1)-th launched) takes off at d_k, flies f_k ≤ L_k and
lands at l_k ≥ d_k + f_k; Δ is the least time between two landings at the base; V = max_k l_k.

**Planning (eq. 53).** Slot k is timed as if it took off at d_k + o_k, with the landing offset o_k = k·Δ:

    T'_k = d_k + o_k + f_k,    V' = max_k T'_k.                                                  (eq. 53)

The offsets do not depend on how many UAVs launch, so every solver minimises V' as it minimised V. A plan
with V' ≤ T lands spaced within T: its arrivals a_k = d_k + f_k are at most T − o_k. Landed in the order they
arrive, each at least Δ after the one before, the j-th lands at max_{i ≤ j} (a_(i) + (j − i)Δ); the i-th
arrival is the earliest of m − i + 1 arrivals whose offsets are distinct multiples of Δ, the largest of them
at least (m − i)Δ, so a_(i) ≤ T − (m − i)Δ and every landing is by T. (The post-step of
:mod:`..plan_builder` lands them so, a fixed wing's hold whole turns of its circle and the rest of a turn on
the ground before take-off.)

**Bounding (eqs. 54–55, 57).** Any plan whose m landings are Δ apart and by T lands any k of its UAVs in k
distinct slots, the latest by T, so their landings add up to at most k·T − Δ·k(k − 1)/2. Hence for every set
S of its launched UAVs, with the shift (|S| − 1)Δ that keeps the right-hand side non-negative:

    Σ_{k ∈ S} (d_k + f_k − T + (|S| − 1)Δ) ≤ Δ·|S|(|S| − 1)/2.                                  (eq. 54)

The set of all m UAVs gives Σ_k (d_k + f_k) ≤ m·T − Δ·m(m − 1)/2. The route LP of :mod:`.route_bound` is
stronger: it assigns each UAV the landing position it lands in, the j-th by T − (m − 1 − j)Δ (eq. 57), which
implies every row of eq. 54.

The UAV landing i-th has f_k ≤ min(L_k, T − d_k − (m − i)Δ), so the flight m UAVs can fly by T is at
most the largest Σ_k min(L_k, T − d_k − o_a(k)) over the assignments a handing out the offsets 0, Δ, …,
(m − 1)Δ. An offset o costs min(L_k, T − d_k) − min(L_k, T − d_k − o) = (o − s_k)⁺ with the slack
s_k = max(0, T − d_k − L_k), convex in o − s_k; so the largest sum gives the largest offsets to the largest
slacks, that is to the smallest d_k + L_k, the same assignment whatever T (rearrangement):

    Σ_k f_k ≤ Σ_k min(L_k, T − d_k − o*_k),   o* the offsets handed out against d_k + L_k.          (eq. 55)

Likewise each launched UAV flies at least s_k (:func:`.bounds.sortie_lower_bound`), so T ≥ min_a max_k
(d_k + s_k + o_a(k)), reached with the largest offset on the smallest d_k + s_k. The plans of eq. 53 land in
such slots (at T − o_k), so every bound here holds for the routing's own problem as well.
"""
from __future__ import annotations

import numpy as np

SLOT_SLACK_S = 1e-5
"""Taken off Δ in the bounds: the post-step spaces landings to within a micro-second of Δ."""


def landing_offsets(slots: int, interval_s: float) -> np.ndarray:
    """(slots,) o_k = k·Δ of eq. 53, seconds."""
    return np.arange(slots, dtype=float) * float(interval_s)


def counted_interval(interval_s: float) -> float:
    """The Δ the bounds count: the interval less :data:`SLOT_SLACK_S` (never below 0)."""
    return max(0.0, float(interval_s) - SLOT_SLACK_S)


def offsets_against(keys: np.ndarray, interval_s: float) -> np.ndarray:
    """The offsets 0, Δ, …, (m − 1)Δ handed out to the m UAVs of ``keys``, the largest to the smallest key
    (eq. 55 with d_k + L_k, the sortie bound with d_k + s_k)."""
    keys = np.asarray(keys, dtype=float)
    offsets = np.empty(len(keys))
    offsets[np.argsort(keys, kind="stable")] = np.arange(len(keys))[::-1] * float(interval_s)
    return offsets
