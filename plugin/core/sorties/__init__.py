"""Several sorties per UAV, with battery swaps and the crew's tasks scheduled (issue 17).

The paper flies each UAV once (§6 leaves "land, recharge and take off again" as future work). Here UAV k may
fly n_k ≥ 1 *sorties* s = 1 … n_k, each a tour of eqs. 6–14 from the base to the base. Notation beside the
paper's: t_w the swap time, B_k the charged batteries of UAV k, C the field chargers, t_c the charge time,
O the operators, Δ_L the launch interval (eq. 26).

    F_ks = Σ over the legs (i, j) of sortie s of C_ij / V^k  ≤  L_k                                (eq. 29)

Each sortie is prepared by one operator task: the *setup* of UAV k before its first sortie (t_s), a *swap*
(land-check, battery swap, relaunch) before every later one (t_w):

    p_k1 = t_s,   p_ks = t_w (s ≥ 2)                                                                (eq. 30)

A task starts a_ks once its UAV has landed from the sortie before and a charged battery is there; an operator
does one task at a time (for two tasks i, j of one operator: a_i + p_i ≤ a_j or a_j + p_j ≤ a_i):

    a_ks ≥ λ_k,s−1 (s ≥ 2),   a_ks ≥ ρ_ks                                                           (eq. 31)

The UAV takes off once its task is done, at least Δ_L after any other take-off, and lands F_ks later:

    τ_ks ≥ a_ks + p_ks,   |τ_ks − τ_k's'| ≥ Δ_L,   λ_ks = τ_ks + F_ks                              (eq. 32)

Batteries: without chargers (C = 0) UAV k flies at most its B_k batteries, ρ_ks = 0 and n_k ≤ B_k; with
chargers the battery of sortie s is flown again in sortie s + B_k (the UAV's batteries in turn):

    ρ_ks = 0 (s ≤ B_k),   ρ_ks = e_k,s−B_k (s > B_k)                                                (eq. 33)

A spent battery comes out of its UAV when it lands and goes on a charger; a charger charges one battery at
a time (disjunctive, as the operators), for t_c:

    g_ks ≥ λ_ks,   e_ks = g_ks + t_c                                                                 (eq. 34)

The mission ends when the last UAV lands; every row is flown once, in one sortie of one UAV (eqs. 9–10 over
all sorties):

    minimise V,   V ≥ λ_ks for every sortie                                                          (eq. 35)

With B_k = 1 and C = 0 each UAV flies one sortie, the tasks are the setups alone, and the earliest take-offs
are d_k of eq. 26 (eq. 7 when Δ_L = 0): eqs. 29–35 are the paper's eqs. 5–16.

Modules: :mod:`.schedule` (the timeline of a list of tasks: eqs. 30–34), :mod:`.bound` (a proven lower
bound, eqs. 36–38), :mod:`.search` (construction and local search), :mod:`.exact` (an exact search for small
jobs), :mod:`.solve` (the pipeline).
"""
