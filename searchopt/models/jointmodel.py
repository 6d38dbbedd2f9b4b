"""The joint model of one planning instant (models/README.md, "Joint model").

The joint problem of one planning instant is written once, as a sparse linear model over

* ``x_c``  binary, candidate task c (LookTable) is flown;
* ``z_ar`` binary, agent a flies route r (one leaf of its route tree; the node selection
  z_n = sum of the leaves below n, so z_root = 1 and exactly one leaf per agent);
* ``y_s``  slot activity, y_s = sum_{c in s} x_c <= z_node(s) (at most one task per slot);
* ``u_gm`` (constant P_D) the m-th look at element group g, sum_m u_gm <= sum_{c covers g} x_c,
  reward W_g P_D (1 - P_D)^(m-1): exact because the increments fall with m (README, proof 1);
* ``t_g``  (varying P_D) the detected mass of group g, t_g <= W_g (1 - exp(-sum_c l_c x_c)),
  l_c = -log(1 - p_c), enforced by tangent cuts added at the incumbent (README, OA loop).

Elements with identical covering candidate sets are merged into one group (weights summed);
groups that at most one look can cover fold into the x_c objective (w P_D, exact). Slew rows
follow README "Slew". :class:`ModelData` holds the model and maps plans to variable values and
back; the solve loop over it is :mod:`searchopt.models.common`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..looks import LookTable, build_looks
from ..plan import AgentPlan, Plan
from ..problem import HorizonProblem

Array = np.ndarray
X, Z, Y, U, T = 0, 1, 2, 3, 4  # variable kinds
Row = tuple[Array, Array, float, float]  # (indices, coefficients, lo, hi)


@dataclass
class ModelData:
    """The joint linear model (maximise c_reward.v - lambda * c_time.v subject to rows)."""

    lt: LookTable
    kind: Array
    ub: Array
    c_reward: Array
    c_time: Array
    rows: list[Row]
    leaf_agent: Array
    leaf_route: Array
    groups: list[tuple[Array, float, int, int]]  # (covering cands, weight, first var or -1, k)
    t_min: float
    t_max: float
    total_w: float
    cuts: int = 0
    n_slew_rows: int = 0
    meta: dict[str, float] = field(default_factory=dict)

    @property
    def problem(self) -> HorizonProblem:
        return self.lt.problem

    @property
    def n(self) -> int:
        return len(self.kind)

    @property
    def z0(self) -> int:
        return self.lt.n_cands

    @property
    def y0(self) -> int:
        return self.lt.n_cands + len(self.leaf_agent)

    @property
    def rate(self) -> bool:
        return self.problem.objective == "rate"

    # ---- plans <-> variable values -------------------------------------------------------
    def decode(self, v: Array) -> Plan:
        """The plan of a (near-)integral solution vector."""
        lt, pr = self.lt, self.problem
        agents = []
        for a in range(pr.n_agents):
            leaves = np.flatnonzero(self.leaf_agent == a)
            r = int(self.leaf_route[leaves[np.argmax(v[self.z0 + leaves])]])
            aims: list[tuple[float, float] | None] = []
            for s in lt.route_slots(a, r):
                lo, hi = int(lt.slot_ptr[s]), int(lt.slot_ptr[s + 1])
                j = lo + int(np.argmax(v[lo:hi])) if hi > lo else -1
                aims.append(
                    None
                    if j < 0 or v[j] < 0.5
                    else (float(lt.cand_aim[j, 0]), float(lt.cand_aim[j, 1]))
                )
            agents.append(AgentPlan(pr.routes(a)[r].path, tuple(aims)))
        return Plan(tuple(agents))

    def encode(self, plan: Plan) -> Array | None:
        """Variable values of a plan built from this LookTable's candidates (None if not)."""
        lt, pr = self.lt, self.problem
        v = np.zeros(self.n)
        for a, ap in enumerate(plan.agents):
            r = next((i for i, rt in enumerate(pr.routes(a)) if rt.path == tuple(ap.path)), -1)
            leaf = np.flatnonzero((self.leaf_agent == a) & (self.leaf_route == r))
            if r < 0 or len(leaf) != 1:
                return None
            v[self.z0 + leaf[0]] = 1.0
            for s, q in zip(lt.route_slots(a, r), ap.aims, strict=True):
                if q is None:
                    continue
                lo, hi = int(lt.slot_ptr[s]), int(lt.slot_ptr[s + 1])
                d = np.linalg.norm(lt.cand_aim[lo:hi] - np.asarray(q), axis=1) if hi > lo else []
                if len(d) == 0 or float(np.min(d)) > 1e-9:
                    return None
                v[lo + int(np.argmin(d))] = 1.0
                v[self.y0 + s] = 1.0
        xs = v[: lt.n_cands]
        for cands, w, j, k in self.groups:
            if j < 0:
                continue
            if self.kind[j] == U:
                v[j : j + min(int(xs[cands].sum()), k)] = 1.0
            else:
                z = float(np.dot(_logq(lt.cand_pd[cands]), xs[cands]))
                v[j] = w * -math.expm1(-z)
        return v

    # ---- outer approximation (varying P_D) -----------------------------------------------
    def oa_cuts(self, v: Array, rel_gap: float) -> list[Row]:
        """Tangent cuts t_g <= W(1 - e^-z0) + W e^-z0 (z - z0) violated at the solution v.

        A group counts as violated when t_g exceeds its true value by more than a thousandth of
        the relative gap tolerance of its weight (smaller overshoots cannot open the gap).
        """
        out: list[Row] = []
        xs = np.round(v[: self.lt.n_cands])
        for cands, w, j, _ in self.groups:
            if j < 0 or self.kind[j] != T:
                continue
            lg = _logq(self.lt.cand_pd[cands])
            z = float(np.dot(lg, xs[cands]))
            f = w * -math.expm1(-z)
            if v[j] > f + 1e-3 * rel_gap * max(w, 1e-12):
                slope = w * math.exp(-z)
                idx = np.concatenate([[j], cands])
                out.append(
                    (
                        idx,
                        np.concatenate([[1.0], -slope * lg]),
                        -math.inf,
                        w * (1.0 - math.exp(-z) * (1.0 + z)),
                    )
                )
        self.cuts += len(out)
        return out

    def rate_bound(self, lam: float, b: float) -> float:
        """Upper bound on R/T from max (R - lam T) <= b: lam + b / T_min (b >= 0), b / T_max."""
        return lam + (b / self.t_min if b >= 0 else b / self.t_max)


def _logq(p: Array) -> Array:
    return -np.log1p(-np.minimum(p, 1.0 - 1e-15))


def build_model(problem: HorizonProblem, lt: LookTable | None = None) -> ModelData:
    """The joint model of ``problem`` (README "Joint model", equations J1-J7)."""
    lt = build_looks(problem) if lt is None else lt
    pr = problem
    nc, ns = lt.n_cands, len(lt.slot_epoch)
    la, lr, lt_time = [], [], []
    for a in range(pr.n_agents):
        for r, route in enumerate(pr.routes(a)):
            la.append(a)
            lr.append(r)
            lt_time.append(route.length_km / pr.speed)
    leaf_agent, leaf_route = np.asarray(la, int), np.asarray(lr, int)
    nl = len(la)
    z0, y0 = nc, nc + nl
    kinds = [np.full(nc, X), np.full(nl, Z), np.full(ns, Y)]
    ubs = [np.ones(nc), np.ones(nl), (np.diff(lt.slot_ptr) > 0).astype(float)]
    cr = [np.zeros(nc), np.zeros(nl), np.zeros(ns)]
    rows: list[Row] = []
    one = np.ones(1)
    # J1: one route per agent
    for a in range(pr.n_agents):
        leaves = z0 + np.flatnonzero(leaf_agent == a)
        rows.append((leaves, np.ones(len(leaves)), 1.0, 1.0))
    # J2: y_s = sum_c x_c ;  J3: y_s <= z_node(s) = sum of the leaves below the node
    below = [
        [np.flatnonzero([n in rt.nodes for rt in pr.routes(a)]) for n in range(len(nd))]
        for a, nd in enumerate(pr.nodes(a) for a in range(pr.n_agents))
    ]
    base = np.concatenate([[0], np.cumsum([len(pr.routes(a)) for a in range(pr.n_agents)])])
    for s in range(ns):
        lo, hi = int(lt.slot_ptr[s]), int(lt.slot_ptr[s + 1])
        if hi == lo:
            continue
        rows.append(
            (
                np.concatenate([[y0 + s], np.arange(lo, hi)]),
                np.concatenate([one, -np.ones(hi - lo)]),
                0.0,
                0.0,
            )
        )
        a, n = int(lt.slot_agent[s]), int(lt.slot_node[s])
        if n != 0:
            lv = z0 + base[a] + below[a][n]
            rows.append(
                (
                    np.concatenate([[y0 + s], lv]),
                    np.concatenate([one, -np.ones(len(lv))]),
                    -math.inf,
                    0.0,
                )
            )
    # element groups: identical covering sets merged, k = max looks in any plan
    groups, nxt = [], y0 + ns
    ev_kind, ev_ub, ev_c = [], [], []
    cov_c = np.repeat(np.arange(nc), np.diff(lt.cov_ptr))
    order = np.lexsort((cov_c, lt.cov_el))
    el_s, c_s = lt.cov_el[order], cov_c[order]
    starts = np.flatnonzero(np.r_[True, el_s[1:] != el_s[:-1]]) if len(el_s) else np.zeros(0, int)
    sig: dict[bytes, tuple[Array, float]] = {}
    for i0, i1 in zip(starts, np.r_[starts[1:], len(el_s)][: len(starts)], strict=True):
        cands = c_s[i0:i1]
        key = cands.tobytes()
        old = sig.get(key)
        sig[key] = (cands, (old[1] if old else 0.0) + float(lt.w[el_s[i0]]))
    klook = route_looks(lt, [g[0] for g in sig.values()], leaf_agent, leaf_route)
    kmax = [
        int(min(sum(klook[g, leaf_agent == a].max() for a in range(pr.n_agents)), len(c)))
        for g, (c, _) in enumerate(sig.values())
    ]
    const = pr.sensor.constant_pd
    c_x = cr[0]
    for gi, ((cands, w), k) in enumerate(zip(sig.values(), kmax, strict=True)):
        if w <= 0:
            continue
        if k <= 1:
            c_x[cands] += w * lt.cand_pd[cands]
            groups.append((cands, w, -1, k))
            continue
        groups.append((cands, w, nxt, k))
        # J9: the first look at g needs a route that can see g (routes of no agent see g on
        # all of its routes, else the row is implied by u, t <= their upper bounds)
        sees = klook[gi] > 0
        if not any(sees[leaf_agent == a].all() for a in range(pr.n_agents)):
            lv = z0 + np.flatnonzero(sees)
            scale = 1.0 if const else w
            rows.append(
                (
                    np.concatenate([[nxt], lv]),
                    np.concatenate([one, np.full(len(lv), -scale)]),
                    -math.inf,
                    0.0,
                )
            )
        if const:
            p = pr.sensor.p_detect
            ev_kind.append(np.full(k, U))
            ev_ub.append(np.ones(k))
            ev_c.append(w * p * (1.0 - p) ** np.arange(k))
            rows.append(
                (
                    np.concatenate([np.arange(nxt, nxt + k), cands]),
                    np.concatenate([np.ones(k), -np.ones(len(cands))]),
                    -math.inf,
                    0.0,
                )
            )
            nxt += k
        else:
            ev_kind.append(np.full(1, T))
            ev_ub.append(np.full(1, w))
            ev_c.append(np.ones(1))
            rows.append(
                (
                    np.concatenate([[nxt], cands]),
                    np.concatenate([one, -w * lt.cand_pd[cands]]),
                    -math.inf,
                    0.0,
                )
            )
            nxt += 1
    kind = np.concatenate(kinds + ev_kind)
    ub = np.concatenate(ubs + ev_ub)
    c_reward = np.concatenate(cr + ev_c)
    c_time = np.zeros(len(kind))
    c_time[z0 : z0 + nl] = lt_time
    # J8: identical agents (same state) are interchangeable: order their route indices
    for a in range(1, pr.n_agents):
        if pr.agents[a] == pr.agents[a - 1]:
            la_, lb_ = np.flatnonzero(leaf_agent == a - 1), np.flatnonzero(leaf_agent == a)
            rows.append(
                (
                    z0 + np.concatenate([la_, lb_]),
                    np.concatenate([leaf_route[la_], -leaf_route[lb_]]).astype(float),
                    -math.inf,
                    0.0,
                )
            )
    n_before = len(rows)
    rows.extend(_slew_rows(lt, y0, ub))
    t_ag = [[t for t, a2 in zip(lt_time, la, strict=True) if a2 == a] for a in range(pr.n_agents)]
    return ModelData(
        lt,
        kind,
        ub,
        c_reward,
        c_time,
        rows,
        leaf_agent,
        leaf_route,
        groups,
        t_min=max(sum(min(t) for t in t_ag), 1e-9),
        t_max=max(sum(max(t) for t in t_ag), 1e-9),
        total_w=float(sum(g[1] for g in groups)),
        n_slew_rows=len(rows) - n_before,
    )


def route_looks(
    lt: LookTable, cand_sets: list[Array], leaf_agent: Array, leaf_route: Array
) -> Array:
    """K[g, leaf]: the route slots of that leaf (agent a, route r) that hold a candidate covering
    group g, i.e. the most looks agent a can put on g when it flies r."""
    slot = lt.cand_slot
    gs = [np.unique(slot[c]) for c in cand_sets]
    g_of = np.repeat(np.arange(len(gs)), [len(s) for s in gs])
    s_of = np.concatenate(gs) if gs else np.zeros(0, int)
    out = np.zeros((len(gs), len(leaf_agent)), int)
    for j, (a, r) in enumerate(zip(leaf_agent, leaf_route, strict=True)):
        inr = np.zeros(len(lt.slot_epoch), bool)
        inr[lt.route_slots(int(a), int(r))] = True
        out[:, j] = np.bincount(g_of[inr[s_of]], minlength=len(gs))
    return out


def chain_maps(lt: LookTable, a: int) -> list[dict[int, int]]:
    """[node] -> {epoch: slot} over the node and its ancestors (the slots before it in time)."""
    nodes = lt.problem.nodes(a)
    maps: list[dict[int, int]] = []
    for n, nd in enumerate(nodes):
        m = dict(maps[nd.parent]) if nd.parent >= 0 else {}
        m.update({int(lt.slot_epoch[s]): int(s) for s in lt.node_slots[a][n]})
        maps.append(m)
    return maps


def _slew_rows(lt: LookTable, y0: int, ub: Array) -> list[Row]:
    """README "Slew": x_c + sum_{far c'} x_c' - sum_{slots between} y <= 1 (and vs last_aim)."""
    pr = lt.problem
    sensor = pr.sensor
    rows: list[Row] = []
    if sensor.slew_km is None:
        return rows
    for a in range(pr.n_agents):
        maps = chain_maps(lt, a)
        last = pr.agents[a].last_aim
        for n in range(len(pr.nodes(a))):
            cm = maps[n]
            for s in lt.node_slots[a][n]:
                e = int(lt.slot_epoch[s])
                lo, hi = int(lt.slot_ptr[s]), int(lt.slot_ptr[s + 1])
                if hi == lo:
                    continue
                if last is not None:
                    ok = sensor.slew_ok(lt.cand_aim[lo:hi], np.asarray(last), e + 1)
                    before = y0 + np.array([cm[k] for k in range(e) if k in cm], int)
                    for j in np.flatnonzero(~ok):
                        if len(before) == 0:
                            ub[lo + j] = 0.0
                        else:
                            rows.append(
                                (
                                    np.concatenate([[lo + j], before]),
                                    np.concatenate([[1.0], -np.ones(len(before))]),
                                    -math.inf,
                                    0.0,
                                )
                            )
                for g in range(1, e + 1):
                    sp = cm.get(e - g)
                    if sp is None:
                        continue
                    lo2, hi2 = int(lt.slot_ptr[sp]), int(lt.slot_ptr[sp + 1])
                    if hi2 == lo2:
                        continue
                    far = ~sensor.slew_ok(lt.cand_aim[lo:hi, None], lt.cand_aim[None, lo2:hi2], g)
                    if not far.any():
                        continue
                    mid = y0 + np.array([cm[k] for k in range(e - g + 1, e) if k in cm], int)
                    for j in np.flatnonzero(far.any(axis=1)):
                        fj = lo2 + np.flatnonzero(far[j])
                        rows.append(
                            (
                                np.concatenate([[lo + j], fj, mid]),
                                np.concatenate([np.ones(1 + len(fj)), -np.ones(len(mid))]),
                                -math.inf,
                                1.0,
                            )
                        )
    return rows
