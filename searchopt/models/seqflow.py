"""Sequence flow: the sequence bound of :mod:`searchopt.models.seqbound` written as a compact
extended formulation, for the route-fixed problems of route branching (models/README.md,
"Sequence flow").

An agent's aim sequences on one route are the source-sink paths of a DAG over its tasks
(slot, aim); the path polytope of a DAG is integral, so adding the path flow f to the
route-fixed model convexifies every agent's slew (as the Dantzig-Wolfe columns do) in one LP,
with no column generation. Per route of agent a (nodes: its tasks T_c, hubs F_i, source, sink):

    out(source) = 1;   in(T_c) = out(T_c) = x_c;   in(F_i) = out(F_i)            (eq F1)
    arcs: T_k -> T_c when slot(c) is EXPLICIT (= 1) period after slot(k) and the slew allows
          it; T_k -> F_i, i the first slot more than EXPLICIT periods later; F_i -> F_{i+1},
          F_i -> T_c for c at slot i; source -> T_c when last_aim allows c; T_k -> sink;
          source -> sink (no task).

The hub arcs allow every move over a longer gap; the moves the slew forbids there stay cut by
the J7 rows (pairwise, :func:`_far_pairs`), so F1 only adds valid rows. With x integral each
chosen task has throughput 1 and the unit flow is the path through the agent's tasks in epoch
order (each task's predecessor is the previous task), so F2 below holds for every plan.

Entry rows (README "Sequence bound"): the first look at g is a task covering g whose previous
task does not, so for the groups g with look variables u

    u_g1 <= sum_{c covers g} x_c - sum_{explicit arcs k -> c, both cover g} f_kc      (eq F2)

(a hub arc counts as an entry whatever the previous task covered, which only loosens F2).
paper-4a-h3-slew-rate, first Dinkelbach master, coupled plan's routes: F2's LP 0.0052230 =
the entry master's bound (compact LP 0.006545, leaf optimum 0.005041), with 29 434 columns at
EXPLICIT = 1 (55 163 at 2, the same bound); HiGHS's interior point solves it in 3.6 s, its
dual simplex not in 60 s (degenerate on the flow).
"""

from __future__ import annotations

import math

import numpy as np
import scipy.sparse as sp
from numpy.typing import ArrayLike

from .jointmodel import ModelData, Row, U

Array = np.ndarray
EXPLICIT = 1  # gaps (periods) with explicit arcs; larger gaps go through the hubs
FLOW, J4, F2, J7 = 0, 1, 2, 3  # row kinds of a LeafFlow: F1 (incl. the source), the couplings


def group_cover(md: ModelData) -> tuple[sp.csr_matrix, list[int]]:
    """(cands x groups) 0/1 cover matrix of the groups with look variables u, and their u_g1."""
    gs = [(c, j) for c, _, j, _ in md.groups if j >= 0 and md.kind[j] == U]
    sizes = [len(c) for c, _ in gs]
    rows = np.concatenate([np.zeros(0, int), *(c for c, _ in gs)])
    cols = np.repeat(np.arange(len(gs)), sizes)
    gc = sp.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(md.lt.n_cands, len(gs)))
    return gc, [j for _, j in gs]


RouteArcs = tuple[Array, Array, Array, int, int, int]
FarPair = tuple[int, int, Array]


def _route_arcs(md: ModelData, leaf: int) -> RouteArcs:
    """(tail, head, task candidates, n_tasks, source, sink) of one route's DAG; nodes are
    tasks 0..n-1 (their candidates in the third array), hubs n..n+L-1, source, sink."""
    pr, lt = md.problem, md.lt
    a = int(md.leaf_agent[leaf])
    slots = lt.route_slots(a, int(md.leaf_route[leaf]))
    cs = [np.arange(lt.slot_ptr[s], lt.slot_ptr[s + 1]) for s in slots]
    cs = [c[md.ub[c] > 0] for c in cs]
    flat = np.concatenate([np.zeros(0, int), *cs]).astype(int)
    off = np.concatenate([[0], np.cumsum([len(c) for c in cs])]).astype(int)
    ep = np.array([int(lt.slot_epoch[s]) for s in slots], int)
    n, n_s = len(flat), len(slots)
    src, snk = n + n_s, n + n_s + 1
    sensor, last = pr.sensor, pr.agents[a].last_aim
    q = lt.cand_aim[flat]
    tails: list[Array] = []
    heads: list[Array] = []

    def arcs(t: ArrayLike, h: ArrayLike) -> None:
        tails.append(np.asarray(t, int))
        heads.append(np.asarray(h, int))

    start = sensor.slew_ok(
        q, None if last is None else np.asarray(last), ep.repeat(np.diff(off)) + 1
    )
    arcs(np.full(int(start.sum()), src), np.flatnonzero(start))
    arcs([src], [snk])
    arcs(np.arange(n), np.full(n, snk))
    for i in range(n_s):
        lo, hi = off[i], off[i + 1]
        if hi > lo:
            arcs(np.full(hi - lo, n + i), np.arange(lo, hi))  # F_i -> its tasks
        if i + 1 < n_s:
            arcs([n + i], [n + i + 1])
        for i2 in range(i + 1, n_s):
            g = ep[i2] - ep[i]
            lo2, hi2 = off[i2], off[i2 + 1]
            if g > EXPLICIT:
                if hi > lo:
                    arcs(np.arange(lo, hi), np.full(hi - lo, n + i2))
                break
            ok = sensor.slew_ok(q[lo:hi, None], q[None, lo2:hi2], g)
            k, c = np.nonzero(ok)
            arcs(lo + k, lo2 + c)
    return np.concatenate(tails), np.concatenate(heads), flat, n, src, snk


def _far_pairs(md: ModelData, leaf: int) -> list[FarPair]:
    """Pairs (k, c) of the route's candidates more than EXPLICIT periods apart that the slew
    forbids as consecutive tasks, with the candidates of the slots between them (J7)."""
    pr, lt = md.problem, md.lt
    slots = lt.route_slots(int(md.leaf_agent[leaf]), int(md.leaf_route[leaf]))
    cs = [np.arange(lt.slot_ptr[s], lt.slot_ptr[s + 1]) for s in slots]
    cs = [c[md.ub[c] > 0] for c in cs]
    ep = [int(lt.slot_epoch[s]) for s in slots]
    out: list[tuple[int, int, Array]] = []
    for i in range(len(slots)):
        for i2 in range(i + 1, len(slots)):
            g = ep[i2] - ep[i]
            if g <= EXPLICIT or not len(cs[i]) or not len(cs[i2]):
                continue
            q, q2 = lt.cand_aim[cs[i]], lt.cand_aim[cs[i2]]
            bad = ~pr.sensor.slew_ok(q[:, None], q2[None, :], g)
            mid = np.concatenate([np.zeros(0, int), *cs[i + 1 : i2]])
            for k, c in zip(*np.nonzero(bad), strict=True):
                out.append((int(cs[i][k]), int(cs[i2][c]), mid))
    return out


class LeafFlow:
    """The route-fixed problem of one route per agent (a leaf of route branching) as a MIP over
    the routes' tasks x, the look variables u (J4) and the path flows f (F1, F2). The slot rows
    J2-J3 and the slew rows J7 of gaps up to EXPLICIT are implied by the flow (arcs only where
    the slew allows, forward in time); the longer-gap J7 rows are kept (:func:`_far_pairs`)."""

    def __init__(
        self,
        md: ModelData,
        combo: tuple[int, ...],
        cache: dict[int, tuple[RouteArcs, list[FarPair]]] | None = None,
    ) -> None:
        """``cache``: leaf -> (:func:`_route_arcs`, :func:`_far_pairs`) of its route, shared by
        the leaves of one solve (they differ in one or two routes: paper-4a-h3-slew-rate's ten
        flow leaves have seven routes in all; 0.28 of 1.05 s to build them)."""
        self.md, self.combo = md, combo
        if cache is None:
            cache = {}
        for lf in combo:
            if lf not in cache:
                cache[lf] = (_route_arcs(md, lf), _far_pairs(md, lf))
        gc, u1 = group_cover(md)
        k_of = {j: k for _, _, j, k in md.groups if j >= 0}
        routes = [cache[lf][0] for lf in combo]
        cands = np.unique(np.concatenate([np.zeros(0, int), *(r[2] for r in routes)]))
        self.cands = cands
        pos = np.full(md.lt.n_cands, -1)
        pos[cands] = np.arange(len(cands))
        sub = gc[cands].tocsc()
        touched = np.flatnonzero(np.diff(sub.indptr) > 0)
        ks = [k_of[u1[g]] for g in touched]
        nx = len(cands)
        ubase = nx + np.concatenate([[0], np.cumsum(ks)]).astype(int)
        self.u_glob = np.concatenate(
            [np.zeros(0, int), *(u1[g] + np.arange(k) for g, k in zip(touched, ks, strict=True))]
        ).astype(int)
        rows: list[Row] = []
        # per row: its kind (FLOW for F1, else the coupling row it is) and a key that names it
        # across leaves (the group's u_g1, or n_cands k + c of a J7 pair): flowlagr.py
        kinds: list[int] = []
        keys: list[int] = []
        for t, (g, k) in enumerate(zip(touched, ks, strict=True)):  # J4 on the leaf's tasks
            c = sub.indices[sub.indptr[g] : sub.indptr[g + 1]]
            idx = np.concatenate((ubase[t] + np.arange(k), c))  # (not np.r_: 8 000 rows)
            coef = np.ones(len(idx))
            coef[k:] = -1.0
            rows.append((idx, coef, -math.inf, 0.0))
            kinds.append(J4)
            keys.append(int(u1[g]))
        base = int(ubase[-1])
        into: dict[int, list[int]] = {}  # local x -> flow variables entering its task node
        ov_rows: list[sp.csc_matrix] = []  # per route: (explicit arc x group) overlaps
        ov_vars: list[Array] = []
        self.paths: list[tuple[Array, Array, Array, Array, int, int]] = []
        for tail, head, flat, n, src, snk in routes:
            nv = len(tail)
            var = base + np.arange(nv)
            a = sp.csr_matrix(
                (np.r_[np.ones(nv), -np.ones(nv)], (np.r_[head, tail], np.r_[var, var] - base)),
                shape=(snk + 1, nv),
            )
            for node in range(src):  # F1: in = out at tasks and hubs
                lo, hi = a.indptr[node], a.indptr[node + 1]
                if hi > lo:
                    rows.append((var[a.indices[lo:hi]], a.data[lo:hi].copy(), 0.0, 0.0))
                    kinds.append(FLOW)
                    keys.append(-1)
            out = var[tail == src]  # one unit leaves the source (the route is flown)
            rows.append((out, np.ones(len(out)), 1.0, 1.0))
            kinds.append(FLOW)
            keys.append(-1)
            xh = np.full(nv, -1)  # the local x of the arc's head task (-1: hub or sink)
            xh[head < n] = pos[flat[head[head < n]]]
            self.paths.append((tail, head, var, xh, n, src))  # (sink = src + 1)
            for j, v in zip(head[head < n], var[head < n], strict=True):
                into.setdefault(int(pos[flat[j]]), []).append(int(v))
            ex = (tail < n) & (head < n)
            ov_rows.append(gc[flat[tail[ex]]].multiply(gc[flat[head[ex]]]).tocsc())
            ov_vars.append(var[ex])
            base += nv
        self.n = base
        for x, vs in into.items():  # F1: in(T_c) = x_c
            coef = np.ones(len(vs) + 1)
            coef[-1] = -1.0
            rows.append((np.array([*vs, x]), coef, 0.0, 0.0))
            kinds.append(FLOW)
            keys.append(-1)
        for t, g in enumerate(touched):  # F2 where an explicit arc covers g twice
            fv = [
                vb[ov.indices[ov.indptr[g] : ov.indptr[g + 1]]]
                for ov, vb in zip(ov_rows, ov_vars, strict=True)
            ]
            f = np.concatenate(fv)
            if not len(f):
                continue
            c = sub.indices[sub.indptr[g] : sub.indptr[g + 1]]
            idx = np.concatenate(([ubase[t]], c, f))
            coef = np.ones(len(idx))
            coef[1 : 1 + len(c)] = -1.0
            rows.append((idx, coef, -math.inf, 0.0))
            kinds.append(F2)
            keys.append(int(u1[g]))
        nc = md.lt.n_cands
        for lf in combo:  # J7 beyond EXPLICIT periods: x_k + x_c - tasks between <= 1
            for k, c, mid in cache[lf][1]:
                m = pos[mid]
                coef = -np.ones(len(m) + 2)
                coef[:2] = 1.0
                rows.append((np.concatenate(([pos[k], pos[c]], m)), coef, -math.inf, 1.0))
                kinds.append(J7)
                keys.append(nc * k + c)
        self.rows = rows
        self.kinds, self.keys = np.array(kinds, int), np.array(keys, np.int64)
        self.nx, self.nu = nx, len(self.u_glob)

    def cost(self, c: Array) -> tuple[Array, float]:
        """Local costs of the objective c of the joint model, and its constant (the z part)."""
        out = np.zeros(self.n)
        out[: self.nx] = c[self.cands]
        out[self.nx : self.nx + self.nu] = c[self.u_glob]
        return out, float(c[self.md.z0 + np.asarray(self.combo, int)].sum())

    def values(self, xloc: Array) -> Array:
        """Joint-model values of the plan whose tasks are ``xloc`` > 1/2 (u by proof 1)."""
        md = self.md
        v = np.zeros(md.n)
        v[md.z0 + np.asarray(self.combo, int)] = 1.0
        on = self.cands[xloc > 0.5]
        v[on] = 1.0
        v[md.y0 + md.lt.cand_slot[on]] = 1.0
        out = md.encode(md.decode(v))
        assert out is not None
        return out
