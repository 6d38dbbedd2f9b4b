"""Valid rows beside the joint model, opt-in for CP-SAT (``CpsatBackend(first_looks=True)``).

**First-look rows (J10).** J9 says the first look at group g needs a route that sees g, summed
over all agents: u_g1 <= sum_{leaves (a, r) : K_gar >= 1} z_ar. Its weakness is the mixing of
one agent's routes while another agent, who could look at g, does not: agent 0 half on a route
that looks at g twice and half on one that never sees g, agent 1 not looking at g, gives
n_g = 1 and u_g1 = 1 in the LP (the pure plans' average is u_g1 = 1/2). Per agent a the first
look it can give g is at most one, at most its own looks at g and at most its routes that see g:

    u_g1 <= sum_a f_ag,   f_ag <= sum_{c in C_g of agent a} x_c,   f_ag <= sum_{r : K_gar >= 1} z_ar

with f_ag in [0, 1] (Boolean in CP-SAT). Valid: for a plan, f_ag = 1 when agent a looks at g
(then both right-hand sides are >= 1), else 0; u_g1 = [n_g >= 1] <= the number of agents that
look at g. Where agent a sees g on every route, its second row is f_ag <= 1 and f_ag is replaced
by its looks (u_g1 <= 1 makes min(1, X) and X the same in the row). Written for groups with a
u variable that two or more agents can look at, and at least one of them not on every route
(otherwise the row is J4 summed). The MILP's rows are unchanged; for varying P_D the groups'
t_g are left as they are.

Root LP of the first Dinkelbach master (HiGHS as a measurement, not used by the backend):
paper-2a-h3-rate 0.0071040 -> 0.0067822 (optimum 0.0066540), paper-4a-h3-rate 0.010212 ->
0.010132 (0.009825); small-2a-h2-rate unchanged (its root is the optimum already). CP-SAT is
slower with them (deterministic time on paper-2a 0.40 -> 1.12: its dives branch on the f), so
they are off by default (benchmarks/results/exact-tried.md, "fourth session").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .jointmodel import ModelData, Row, U, route_looks

Array = np.ndarray


@dataclass(frozen=True)
class FirstLooks:
    """The J10 rows over the joint model's variables and ``n_f`` new ones (indices md.n ..)."""

    n_f: int
    rows: list[Row]
    f_cands: list[Array]  # candidates whose look sets f_ag = 1 (for hints)

    def fill(self, v: Array) -> Array:
        """The f values of a plan's (integral) joint-model vector ``v``: 1 where the agent looks."""
        return np.array([float(v[c].sum() >= 0.5) for c in self.f_cands])


def first_look_rows(md: ModelData) -> FirstLooks:
    """The J10 rows of ``md`` (module docstring)."""
    lt, pr = md.lt, md.problem
    gs = [(c, j) for c, _, j, k in md.groups if j >= 0 and md.kind[j] == U and k >= 2]
    if pr.n_agents < 2 or not gs:
        return FirstLooks(0, [], [])
    sees = route_looks(lt, [c for c, _ in gs], md.leaf_agent, md.leaf_route) > 0
    cand_agent = lt.slot_agent[lt.cand_slot]
    leaves = [np.flatnonzero(md.leaf_agent == a) for a in range(pr.n_agents)]
    rows: list[Row] = []
    f_cands: list[Array] = []
    nxt = md.n
    for gi, (cands, j) in enumerate(gs):
        own = [cands[cand_agent[cands] == a] for a in range(pr.n_agents)]
        if sum(len(o) > 0 for o in own) < 2:
            continue
        partial = [a for a in range(pr.n_agents) if len(own[a]) and not sees[gi, leaves[a]].all()]
        if not partial:
            continue
        idx, coef = [np.array([j])], [np.ones(1)]
        for a in range(pr.n_agents):
            if not len(own[a]):
                continue
            if a not in partial:
                idx.append(own[a])
                coef.append(-np.ones(len(own[a])))
                continue
            zs = md.z0 + leaves[a][sees[gi, leaves[a]]]
            rows.append((np.r_[nxt, own[a]], np.r_[1.0, -np.ones(len(own[a]))], -np.inf, 0.0))
            rows.append((np.r_[nxt, zs], np.r_[1.0, -np.ones(len(zs))], -np.inf, 0.0))
            idx.append(np.array([nxt]))
            coef.append(-np.ones(1))
            f_cands.append(own[a])
            nxt += 1
        rows.append((np.concatenate(idx), np.concatenate(coef), -np.inf, 0.0))
    return FirstLooks(nxt - md.n, rows, f_cands)
